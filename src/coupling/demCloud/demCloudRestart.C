/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    demCloud: the start time of a run (a restart) checked, and the hint
    that names the previous complete time (a time directory with its
    particles file). Included by demCloudImpl.C.

\*---------------------------------------------------------------------------*/

// * * * * * * * * * * * * * * * Local helpers * * * * * * * * * * * * * * //

namespace
{

// The latest time before the current one with a particles file (a
// complete time directory), or "" if none
Foam::word previousCompleteTime(const Foam::Time& runTime)
{
    const Foam::instantList times(runTime.times());
    Foam::word prev;
    for (const Foam::instant& t : times)
    {
        if
        (
            t.value() < runTime.value() - 0.5*Foam::SMALL*Foam::mag(runTime.value())
         && Foam::isFile(runTime.globalPath()/t.name()/"particles")
        )
        {
            prev = t.name();
        }
    }
    return prev;
}

Foam::string restartHint(const Foam::Time& runTime)
{
    const Foam::word prev(previousCompleteTime(runTime));
    if (prev.empty())
    {
        return "    No earlier time has a particles file: seed the particles"
            " again (seedParticles, system/seedParticlesDict).";
    }
    return "    The previous complete time is " + prev + ": remove "
        + (Foam::Pstream::parRun() ? Foam::string("processor*/" + runTime.timeName() + " and "
            + runTime.globalPath()/runTime.timeName()) : Foam::string(runTime.timePath()))
        + " to restart from it (startFrom latestTime), or"
        " set startFrom startTime; startTime " + prev + "; in system/controlDict.";
}

// Why a dictionary file of the start time does not parse ("" if it does):
// its FoamFile header (which sets the stream's format: binary fields
// parse), its entries, and for a field its internalField and boundaryField
Foam::string unreadable(const Foam::fileName& file, const Foam::Time& runTime, const bool field)
{
    const bool threw = Foam::FatalError.throwExceptions();
    const bool threwIO = Foam::FatalIOError.throwExceptions();
    Foam::string problem;
    try
    {
        Foam::IFstream is(file);
        Foam::IOobject io(file.name(), runTime.timeName(), runTime);
        if (!io.readHeader(is))
        {
            problem = "it has no FoamFile header";
        }
        else
        {
            const Foam::dictionary d(is);
            if (field && (!d.found("internalField") || !d.found("boundaryField")))
            {
                problem = "it has no internalField or no boundaryField";
            }
        }
    }
    catch (const Foam::error& e)
    {
        problem = e.message();
    }
    Foam::FatalError.throwExceptions(threw);
    Foam::FatalIOError.throwExceptions(threwIO);
    return problem;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

void Foam::slurry::demCloud::checkStartTime(const Time& runTime)
{
    // (parallel: the undecomposed <case>/<time>/particles)
    const fileName timeDir(runTime.globalPath()/runTime.timeName());
    if (!isDir(timeDir))
    {
        // timeFormat fixed or scientific names the time 0 "0.000000":
        // OpenFOAM finds the fluid fields by the time's value, the grains'
        // files are read and written by the time's name
        for (const instant& t : Time::findTimes(runTime.globalPath(), runTime.constant()))
        {
            if (t.name() != runTime.constant() && t.equal(runTime.value()) && t.name() != runTime.timeName())
            {
                FatalErrorInFunction
                    << "the start time " << runTime.value() << " is named " << runTime.timeName()
                    << " by timeFormat " << runTime.controlDict().getOrDefault<word>("timeFormat", "general")
                    << " and timePrecision (" << runTime.controlDict().name() << "), but its"
                    << " directory is " << runTime.globalPath()/t.name() << ": slurryDemFoam"
                    << " reads and writes the particles under the name the time format gives." << nl
                    << "    Rename " << t.name() << " to " << runTime.timeName()
                    << ", or set timeFormat general (the default)" << exit(FatalError);
            }
        }
    }
    const fileName file(timeDir/"particles");
    if (isFile(file, false) && isFile(file + ".gz", false))
    {
        FatalErrorInFunction
            << "the start time " << runTime.timeName() << " has both " << file << " and "
            << file << ".gz: one of them is stale (left from another run or a copy), and"
            << " which one is read is not the user's choice." << nl
            << "    Remove the one that does not belong to time " << runTime.timeName()
            << " (writeCompression in " << runTime.controlDict().name() << " says which"
            << " the solver writes)" << exit(FatalError);
    }
    if (isFile(file))
    {
        checkStartFields(runTime);
        return;
    }
    const word prev(previousCompleteTime(runTime));
    if (prev.empty())
    {
        FatalErrorInFunction
            << "no particles file " << file << " at the start time " << runTime.timeName()
            << " (the case has constant/demProperties)." << nl
            << "    Seed the particles first: seedParticles (system/seedParticlesDict)"
            << exit(FatalError);
    }
    FatalErrorInFunction
        << "time directory " << runTime.globalPath()/runTime.timeName() << " has no particles file: it is"
        << " incomplete (a run stopped while writing it; slurryDemFoam writes the"
        << " particles last, under a temporary name" << (isFile(file + ".tmp") ? ", left there" : "")
        << ")." << nl << restartHint(runTime).c_str() << exit(FatalError);
}


void Foam::slurry::demCloud::checkStartFields(const Time& runTime)
{
    // A fluid field of the start time that does not parse (truncated,
    // overwritten) stopped in OpenFOAM's reader naming the line of the
    // break, with no word of what to do
    for (const word f : {"p", "U", "porosity", "particleDragCoeff", "particleForceExplicit"})
    {
        const fileName field(runTime.timePath()/f);
        if (!isFile(field))
        {
            if (f != "p" && f != "U") continue;
            // The fluid's own fields: OpenFOAM stopped with "cannot find
            // file", the time directory incomplete (a processor's, after a
            // kill) or not decomposed (decomposePar of a parallel run's
            // output, whose case time directory holds the particles only)
            const word time(runTime.timeName());
            string decomposed;
            if (Pstream::parRun())
            {
                decomposed = isFile(runTime.globalPath()/time/f)
                    ? "    The case's own " + time + " has it: decompose again (decomposePar -force)." + nl
                    : "    If the processor directories were decomposed after a parallel run,"
                      " reconstructPar -time " + time + " first (that run's case directory "
                      + time + " holds only its particles), then decomposePar -force." + nl;
                // A later time of a parallel run (particles, no fields in
                // the case) lost by decomposing again without reconstructPar
                word later;
                for (const instant& t : Time::findTimes(runTime.globalPath(), runTime.constant()))
                {
                    const fileName d(runTime.globalPath()/t.name());
                    if (t.value() > runTime.value() && isFile(d/"particles") && !isFile(d/f))
                    {
                        later = t.name();
                    }
                }
                if (later.size())
                {
                    decomposed += "    To restart from " + later + " (its particles are in the"
                        " case, its fluid fields are not): the processor directories that"
                        " held them are needed; decomposing again needs reconstructPar -time "
                        + later + " before decomposePar -force -time " + later + "." + nl;
                }
            }
            FatalErrorInFunction
                << "the start time " << time << " has no field file " << field << ": the "
                << (Pstream::parRun() ? "processor's " : "") << "time directory is incomplete."
                << nl << decomposed.c_str()
                << (previousCompleteTime(runTime).empty()
                    ? string(decomposed.empty() ? "    Restore it." : "")
                    : restartHint(runTime)).c_str()
                << exit(FatalError);
        }
        const string problem(unreadable(field, runTime, true));
        if (problem.size())
        {
            FatalErrorInFunction
                << "cannot read the field file " << field << " of the start time "
                << runTime.timeName() << ":" << nl << "    " << problem.c_str() << nl
                << "    the file is truncated or corrupt." << nl
                << (previousCompleteTime(runTime).empty()
                    ? string("    Fix or restore it.") : restartHint(runTime)).c_str()
                << exit(FatalError);
        }
    }

    // The function objects' state (uniform/functionObjects/
    // functionObjectProperties), written by OpenFOAM's function objects at
    // the next step's execute(), after the particles file: a kill while
    // writing it left a complete-looking time whose restart stopped in
    // OpenFOAM's reader. (uniform/time is written first of all and read by
    // Time itself before this check.)
    const fileName file(runTime.timePath()/"uniform/functionObjects/functionObjectProperties");
    if (!isFile(file)) return;
    const string problem(unreadable(file, runTime, false));
    if (problem.size())
    {
        FatalErrorInFunction
            << "cannot read " << file << " of the start time " << runTime.timeName()
            << ":" << nl << "    " << problem.c_str() << nl
            << "    the file is truncated or corrupt: the time directory is incomplete"
            << " (a run stopped while writing it)." << nl
            << (previousCompleteTime(runTime).empty()
                ? string("    Fix or restore it.") : restartHint(runTime)).c_str()
            << exit(FatalError);
    }
}


// ************************************************************************* //
