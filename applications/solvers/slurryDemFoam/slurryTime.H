/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::slurryTime

Description
    OpenFOAM's Time with two changes for slurryDemFoam:

    - purgeWrite removes the oldest time only after the new one is complete,
      particles included (purgeComplete(), called after the particles are
      written). OpenFOAM's own purge runs inside runTime.write(), before the
      particles are written: a run killed then lost every complete time.
    - the time controls of system/controlDict are range-checked when read
      (writeInterval > 0, an integer for writeControl timeStep; deltaT > 0;
      endTime not before startTime; purgeWrite a non-negative integer),
      where OpenFOAM would run to the end writing nothing, or exit at once;
      a run of more than maxSteps fluid steps to endTime (default 1e8; a
      tiny deltaT would make it endless) stops unless maxSteps confirms it,
      and a run whose pace after its first steps gives more than a day to
      endTime says so (reportPace()).

\*---------------------------------------------------------------------------*/

#ifndef slurryTime_H
#define slurryTime_H

#include "Time.H"
#include "FIFOStack.H"
#include "IFstream.H"
#include "OStringStream.H"
#include "HashSet.H"
#include "argList.H"
#include "checkedDict.H"

#include <chrono>
#include <cmath>

namespace Foam
{
namespace slurry
{

class slurryTime
:
    public Time
{
    //- Complete times to keep (purgeWrite), 0: all
    label keep_;

    //- Complete write times, oldest first
    FIFOStack<word> complete_;

    //- The pace of the first steps (reportPace): the wall clock at the end
    //  of the first step, and whether it was reported
    std::chrono::steady_clock::time_point paceStart_;
    bool paceDone_;

    //- The intervals and counts of a controlDict (also before Time reads
    //  it: writeInterval 0 divides by zero in Time's constructor)
    static void checkIntervals(const dictionary& dict)
    {
        checkDuplicates(dict.name());
        checkedDict c(dict);
        const word writeCtrl(dict.getOrDefault<word>("writeControl", "timeStep"));
        if (writeCtrl == "timeStep")
        {
            c.integer("writeInterval", 1, 1, labelMax, "write every N time steps (writeControl timeStep)");
        }
        else
        {
            c.number("writeInterval", 1, {0, GREAT, true, false}, "the interval between writes");
        }
        c.integer("purgeWrite", 0, 0, labelMax, "complete times kept; 0 keeps all");
        // (0 wrote the fields with one digit: a restart read other values)
        c.integer("writePrecision", 6, 1, 30, "significant digits of the written fields");
        // (100 made time directories of 60 digits)
        c.integer("timePrecision", 6, 0, 30, "significant digits of the time directories' names");
        c.number("deltaT", 1, {0, GREAT, true, false}, "the fluid time step, s");
        // (a word stopped in OpenFOAM's reader naming no range)
        c.number("startTime", 0, {-GREAT, GREAT, false, false}, "s");
        c.number("endTime", GREAT, {-GREAT, GREAT, false, false}, "s, the run ends then (stopAt endTime)");
        // The adjustable step's controls: maxCo or maxDeltaT 0 or negative
        // gave a step of 0 and a floating point exception in the first step
        c.onOff("adjustTimeStep", false, "the fluid time step set by maxCo");
        c.number("maxCo", 1, {0, 100, true, false}, "the largest Courant number (adjustTimeStep)");
        c.number("maxDeltaT", GREAT, {0, GREAT, true, false}, "the largest fluid time step, s (adjustTimeStep)");
    }

    //- Parallel, startFrom latestTime (or firstTime): every processor
    //  directory's own latest (first) time is where it starts. A run
    //  killed before every processor wrote its last time leaves them
    //  unequal, which OpenFOAM's Time refuses naming no remedy
    static void checkStartTimes(const dictionary& dict, const argList& args)
    {
        if (!Pstream::parRun()) return;
        const word startFrom(dict.getOrDefault<word>("startFrom", "latestTime"));
        if (startFrom != "latestTime" && startFrom != "firstTime") return;
        const bool latest = startFrom == "latestTime";
        // Each processor's times (firstTime skips constant, as Time does)
        List<List<instant>> times(Pstream::nProcs());
        {
            const instantList all(findTimes(args.path(), "constant"));
            const label skip = !latest && all.size() > 1 && all[0].name() == "constant" ? 1 : 0;
            times[Pstream::myProcNo()] = SubList<instant>(all, all.size() - skip, skip);
        }
        Pstream::gatherList(times);
        Pstream::scatterList(times);
        auto startOf = [&](label proci)
        {
            const List<instant>& l = times[proci];
            return l.empty() ? word("none") : (latest ? l.last() : l.first()).name();
        };
        bool same = true;
        forAll(times, proci) same = same && startOf(proci) == startOf(0);
        if (same) return;

        // The times every processor has: the one to start from
        wordHashSet common;
        for (const instant& i : times[0])
        {
            if (i.name() != "constant") common.insert(i.name());
        }
        forAll(times, proci)
        {
            wordHashSet these;
            for (const instant& i : times[proci]) these.insert(i.name());
            common &= these;
        }
        word restart;
        scalar restartValue = latest ? -GREAT : GREAT;
        for (const instant& i : times[0])
        {
            if (!common.found(i.name())) continue;
            if (latest ? i.value() > restartValue : i.value() < restartValue)
            {
                restart = i.name();
                restartValue = i.value();
            }
        }
        string each, later;
        wordHashSet caseTimes;
        forAll(times, proci)
        {
            each += (proci ? ", processor" : "processor") + Foam::name(proci) + " " + startOf(proci);
            for (const instant& i : times[proci])
            {
                if (restart.empty() || i.value() <= restartValue || common.found(i.name())) continue;
                later += (later.empty() ? "processor" : " processor") + Foam::name(proci) + "/" + i.name();
                caseTimes.insert(i.name());
            }
        }
        for (const word& t : caseTimes.sortedToc())
        {
            if (isDir(args.globalPath()/t)) later += " " + args.globalPath()/t;
        }
        string remedy;
        if (restart.empty())
        {
            remedy = "No time is in every processor directory: decompose again (decomposePar"
                " -force; after a parallel run, reconstructPar first)";
        }
        else if (latest)
        {
            remedy = "Remove the later time directories (" + later + ") to restart from "
                + restart + ", the latest time every processor has, or set startFrom"
                " startTime; startTime " + restart + "; in " + dict.name();
        }
        else
        {
            remedy = "Set startFrom startTime; startTime " + restart + "; in " + dict.name()
                + " (valid: a time every processor has; " + restart + " is the first)";
        }
        FatalIOErrorInFunction(dict)
            << "startFrom " << startFrom << " in " << dict.name() << ", but the processor"
            << " directories' " << (latest ? "latest" : "first") << " times differ ("
            << each.c_str() << "): a parallel run stopped (killed) before every processor"
            << " wrote its last time, or the processor directories come from different"
            << " runs." << nl << "    " << remedy.c_str() << exit(FatalIOError);
    }

    static const word& checkFirst(const word& ctrlDictName, const argList& args)
    {
        const fileName file(args.rootPath()/args.globalCaseName()/"system"/ctrlDictName);
        if (isFile(file))
        {
            IFstream is(file);
            dictionary dict(is);
            dict.name() = file;
            checkIntervals(dict);
            checkStartTimes(dict, args);
        }
        return ctrlDictName;
    }

    void checkControls()
    {
        checkIntervals(controlDict());
        checkedDict c(controlDict());
        const scalar end = c.number("endTime", GREAT, {-GREAT, GREAT, false, false});
        const bool toEnd = controlDict().getOrDefault<word>("stopAt", "endTime") == "endTime";
        if (toEnd && end < startTime_)
        {
            FatalIOErrorInFunction(controlDict())
                << "keyword endTime = " << end << " in " << controlDict().name()
                << " is before the start time " << startTime_ << ": the run would end"
                << " at once; valid endTime >= " << startTime_ << exit(FatalIOError);
        }
        // The fluid steps to endTime (with adjustTimeStep at least
        // (endTime - start)/maxDeltaT): a deltaT of 1e-12 s to endTime 6 is
        // no run that ends. Long runs are legal: maxSteps confirms one
        const label maxSteps = c.integer
        (
            "maxSteps", 100000000, 1, labelMax,
            "the most fluid steps from the start time to endTime; raise it to confirm a longer run"
        );
        const bool adjust = controlDict().getOrDefault<Switch>("adjustTimeStep", false);
        const word stepKey(adjust ? "maxDeltaT" : "deltaT");
        const scalar step = adjust
            ? controlDict().getOrDefault<scalar>("maxDeltaT", GREAT)
            : controlDict().get<scalar>("deltaT");
        // A step more than twice the time to endTime makes no step at all
        // (Time::run() stops when less than half a step is left): the run
        // would print End having done nothing
        if (toEnd && !adjust && end > startTime_ && step >= 2*(end - startTime_))
        {
            FatalIOErrorInFunction(controlDict())
                << "keyword deltaT = " << step << " in " << controlDict().name()
                << " is at least twice the time from the start time " << startTime_
                << " to endTime " << end << ": the run would make no fluid step." << nl
                << "    Valid deltaT < 2 (endTime - start) = " << 2*(end - startTime_)
                << " s (the tutorials use 1.2e-4 s), or a later endTime" << exit(FatalIOError);
        }
        const scalar nSteps = (end - startTime_)/step;
        if (toEnd && nSteps > maxSteps)
        {
            FatalIOErrorInFunction(controlDict())
                << "keyword " << stepKey << " = " << step << " in " << controlDict().name()
                << " gives " << nSteps << " fluid steps from the start time " << startTime_
                << " to endTime " << end << ", more than maxSteps " << maxSteps
                << ": at 10 ms a step the run would take " << 0.01*nSteps/3600
                << " h." << nl << "    Valid, " << stepKey << " >= (endTime - start)/maxSteps = "
                << (end - startTime_)/maxSteps << " s, or a lower endTime, or, for a run"
                << " that long, maxSteps (an integer in [1, " << labelMax << "], default 1e8)"
                << " at least " << std::ceil(nSteps) << " in " << controlDict().name()
                << exit(FatalIOError);
        }
    }

    void takePurge()
    {
        keep_ = purgeWrite_;
        purgeWrite_ = 0;
    }


protected:

    virtual void readDict()
    {
        Time::readDict();
        checkControls();
        takePurge();
    }


public:

    slurryTime(const word& ctrlDictName, const argList& args)
    :
        Time(checkFirst(ctrlDictName, args), args),
        keep_(0),
        paceDone_(false)
    {
        checkControls();
        takePurge();
    }

    //- Once, after the first ten steps past the first (start-up left
    //  out): when the wall time to endTime at that pace and the present
    //  deltaT exceeds a day, a warning with the step count and the time
    void reportPace()
    {
        if (paceDone_) return;
        const label done = timeIndex() - startTimeIndex_;
        const auto now = std::chrono::steady_clock::now();
        if (done <= 1)
        {
            paceStart_ = now;
            return;
        }
        if (done < 11) return;
        paceDone_ = true;
        const scalar perStep = returnReduce
        (
            std::chrono::duration<scalar>(now - paceStart_).count()/(done - 1), maxOp<scalar>()
        );
        const scalar left = (endTime_ - value())/deltaTValue();
        const scalar hours = perStep*left/3600;
        if (controlDict().getOrDefault<word>("stopAt", "endTime") == "endTime" && hours > 24)
        {
            WarningInFunction
                << "at the pace of the first " << done - 1 << " steps (" << perStep
                << " s of wall time a step) the " << left << " fluid steps left to endTime "
                << endTime_ << " (deltaT " << deltaTValue() << " s) take about " << hours
                << " h (" << hours/24 << " days)." << nl << "    If that is not meant, stop"
                << " the run and raise deltaT or lower endTime (" << controlDict().name()
                << ")" << nl << endl;
        }
    }

    //- After a write time is complete (fluid fields and particles):
    //  remove the oldest complete times beyond purgeWrite
    void purgeComplete()
    {
        if (!writeTime() || !keep_) return;
        // parallel: every processor's fields and the master's particles
        // are written before anything is removed
        returnReduce(true, andOp<bool>());
        if (complete_.empty() || complete_.top() != timeName())
        {
            complete_.push(timeName());
        }
        while (complete_.size() > keep_)
        {
            const word old(complete_.pop());
            rmDir(objectRegistry::path(old));
            if (Pstream::parRun() && Pstream::master())
            {
                rmDir(globalPath()/old);
            }
        }
    }
};

} // End namespace slurry
} // End namespace Foam

#endif
