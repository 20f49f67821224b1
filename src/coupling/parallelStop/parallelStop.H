/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Function
    Foam::slurry::stopTogether

Description
    A stop that every processor decides together (the caller reaches it at
    the same point on all of them, with a reduced verdict), so that all
    end through std::exit: an MPI_Abort runs no exit handler, and
    postProcessingGuard's is one. raise() builds the FatalError and exits
    through it; the processors where raiseHere is true call it. In
    parallel the master prints the message of the first processor that
    raised, every processor waits for that print (mpirun ends the job when
    the first of them exits), and all exit with 1. Serial: raise() with
    the caller's setting (the error's own exit, or its exceptions).
    Used by the runaway-grain stop (demCloudChecks.C) and the
    continuity-error stop (slurryDemFoam's continuityErrors.H).

\*---------------------------------------------------------------------------*/

#ifndef slurryParallelStop_H
#define slurryParallelStop_H

#include "error.H"
#include "OStringStream.H"
#include "Pstream.H"
#include "PstreamReduceOps.H"

#include <cstdlib>

namespace Foam
{
namespace slurry
{

template<class Raise>
void stopTogether(const bool raiseHere, Raise&& raise)
{
    if (!Pstream::parRun())
    {
        if (raiseHere) raise();
        return;
    }
    const bool threw = FatalError.throwExceptions(true);
    string message;
    try
    {
        if (raiseHere) raise();
    }
    catch (const Foam::error& e)
    {
        OStringStream os;
        os << e;
        message = os.str();
    }
    FatalError.throwExceptions(threw);
    List<string> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = message;
    Pstream::gatherList(all);
    if (Pstream::master())
    {
        for (const string& m : all)
        {
            if (m.empty()) continue;
            Perr<< nl << m.c_str() << nl << "\nFOAM parallel run exiting\n" << endl;
            break;
        }
    }
    returnReduce(true, andOp<bool>());
    std::exit(1);
}

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
