/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::slurry::checkParallelLaunch

Description
    Before OpenFOAM's argList (MPI not started yet): the way the solver was
    launched, checked against the case. mpirun tells its processes how many
    they are (Open MPI, MPICH and MVAPICH in their environment); OpenFOAM
    alone let these through or stopped without a remedy:

    - mpirun -np N (N > 1) without -parallel: N serial runs of the whole
      case in one folder (the case lock stops all but one, which runs on
      serially beside the processor directories);
    - -parallel with one process: OpenFOAM aborts with a stack trace;
    - -parallel with N processes: system/decomposeParDict missing, its
      numberOfSubdomains not a whole number or more than N (OpenFOAM: no
      remedy), and processor directories other than processor0 to
      processor<N-1> (a decomposition for another count: OpenFOAM stops on
      a processor patch to a rank that does not exist, or runs on part of
      the mesh).

    Every process reads the same files and decides alike, so all stop
    together before MPI starts (none waits for another); the first prints
    the message. -roots, -decomposeParDict and the collated file handler
    (processors<N>) are left to OpenFOAM's own checks.

\*---------------------------------------------------------------------------*/

#ifndef slurryParallelLaunch_H
#define slurryParallelLaunch_H

#include "IFstream.H"
#include "dictionary.H"
#include "OSspecific.H"
#include "error.H"
#include "OStringStream.H"

#include <cstdlib>
#include <initializer_list>
#include <string>

namespace Foam
{
namespace slurry
{

namespace launch
{

//- The number (or rank) mpirun gave this process, -1 if not launched by it
inline int fromEnvironment(std::initializer_list<const char*> names)
{
    for (const char* name : names)
    {
        const char* v = std::getenv(name);
        if (v && *v) return std::atoi(v);
    }
    return -1;
}

//- One process stops: the first prints, the others end quietly
[[noreturn]] inline void stop(const int rank, const std::string& message)
{
    if (rank <= 0)
    {
        FatalErrorIn("slurryDemFoam: checkParallelLaunch")
            << message.c_str() << exit(FatalError);
    }
    std::exit(1);
}

} // End namespace launch


inline void checkParallelLaunch(int argc, char* argv[])
{
    bool parallel = false, leaveToOpenFOAM = false;
    fileName caseDir(cwd());
    for (int i = 1; i < argc; ++i)
    {
        const std::string a(argv[i]);
        if (a == "-parallel") parallel = true;
        else if (a == "-case" && i + 1 < argc)
        {
            caseDir = argv[++i];
            if (!caseDir.isAbsolute()) caseDir = cwd()/caseDir;
            caseDir.clean();
        }
        else if
        (
            a == "-roots" || a == "-decomposeParDict" || a == "-fileHandler"
         || a.compare(0, 5, "-help") == 0 || a == "-doc" || a == "-srcDoc"
        )
        {
            leaveToOpenFOAM = true;
        }
    }
    const int size = launch::fromEnvironment
        ({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MV2_COMM_WORLD_SIZE"});
    const int rank = launch::fromEnvironment
        ({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "MV2_COMM_WORLD_RANK"});
    const std::string n(std::to_string(size));

    if (!parallel)
    {
        if (size > 1)
        {
            launch::stop
            (
                rank,
                "slurryDemFoam was started by mpirun as one of " + n + " processes but"
                " without -parallel: each process would run the whole case serially in"
                " the same folder " + caseDir + ".\n    Add -parallel (mpirun -np " + n + " slurryDemFoam"
                " -parallel, after decomposePar), or run slurryDemFoam without mpirun"
            );
        }
        return;
    }
    if (size < 0 || leaveToOpenFOAM) return;
    if (size == 1)
    {
        launch::stop
        (
            rank,
            "-parallel with a single process (mpirun -np 1): a parallel run needs"
            " at least 2.\n    Run slurryDemFoam without -parallel (and without"
            " mpirun) for one processor, or mpirun -np N slurryDemFoam -parallel"
            " with N the numberOfSubdomains of system/decomposeParDict"
        );
    }

    const fileName dictFile(caseDir/"system"/"decomposeParDict");
    if (!isFile(dictFile))
    {
        launch::stop
        (
            rank,
            "-parallel with " + n + " processes, but the case has no " + dictFile
          + ".\n    Give it (numberOfSubdomains " + n + "; method scotch; or simple"
            " with coeffs { n (...); }), then decomposePar -force"
        );
    }
    // (a dictionary that does not parse: OpenFOAM's reader names the line)
    label nSub = -1;
    std::string given;
    {
        const bool threw = FatalIOError.throwExceptions();
        const bool threwFatal = FatalError.throwExceptions();
        try
        {
            IFstream is(dictFile);
            const dictionary d(is);
            if (d.found("distributed") || d.found("roots"))
            {
                leaveToOpenFOAM = true;
            }
            else if (!d.found("numberOfSubdomains"))
            {
                given = "missing";
            }
            else
            {
                const ITstream& s = d.lookup("numberOfSubdomains");
                if (s.size() == 1 && s[0].isLabel() && s[0].labelToken() >= 1)
                {
                    nSub = s[0].labelToken();
                }
                else
                {
                    OStringStream os;
                    forAll(s, i) os << (i ? " " : "") << s[i];
                    given = os.str();
                    nSub = 0;
                }
            }
        }
        catch (const Foam::error&)
        {
            leaveToOpenFOAM = true;
        }
        FatalIOError.throwExceptions(threw);
        FatalError.throwExceptions(threwFatal);
    }
    if (leaveToOpenFOAM) return;
    if (nSub < 1 || nSub > size)
    {
        launch::stop
        (
            rank,
            "keyword numberOfSubdomains in " + dictFile + " is "
          + (nSub > size ? std::to_string(nSub) : given) + ", but mpirun started "
          + n + " processes: valid numberOfSubdomains is a whole number from 1 to the"
            " number of processes, " + n + " (then decomposePar -force), or mpirun -np"
            " with the number of processor directories"
        );
    }

    // The decomposition on disk: processor0 to processor<N-1>, no more
    label nDirs = 0;
    while (isDir(caseDir/("processor" + Foam::name(nDirs)))) ++nDirs;
    if (nDirs == 0 && isDir(caseDir/("processors" + n))) return;
    if (nDirs != size)
    {
        launch::stop
        (
            rank,
            "-parallel with " + n + " processes, but the case " + caseDir + " has "
          + (nDirs == 1 ? std::string("1 processor directory (processor0)")
           : nDirs ? std::to_string(nDirs) + " processor directories (processor0 to processor"
               + std::to_string(nDirs - 1) + ")" : std::string("no processor directories"))
          + ": " + (nDirs ? "a decomposition for another number of processes" : "it is not"
               " decomposed") + ".\n    Valid: processor0 to processor" + std::to_string(size - 1)
          + ": decomposePar -force with numberOfSubdomains " + n + " in " + dictFile
          + (nDirs > 1 ? ", or mpirun -np " + std::to_string(nDirs) : std::string())
          + " (after a parallel run, reconstructPar first: the processor directories"
            " hold its fluid fields)"
        );
    }
    // Each processor's mesh where processor0 has one (OpenFOAM: "Cannot
    // find file points" with no remedy)
    const fileName mesh0(caseDir/"processor0"/"constant"/"polyMesh");
    for (label proci = 1; proci < size && isDir(mesh0); ++proci)
    {
        const fileName meshDir(caseDir/("processor" + Foam::name(proci))/"constant"/"polyMesh");
        if (!isDir(meshDir))
        {
            launch::stop
            (
                rank,
                "the case " + caseDir + " has no processor mesh " + meshDir + " beside "
              + mesh0 + ": the decomposition is incomplete.\n    Decompose again:"
                " decomposePar -force (after a parallel run, reconstructPar first)"
            );
        }
    }
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
