/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    A serial run of a case whose start time exists only in the processor
    directories (a decomposed run) stops with what to do, instead of
    OpenFOAM's "cannot find file ... p".

\*---------------------------------------------------------------------------*/

if (!Pstream::parRun() && !isFile(runTime.timePath()/"p"))
{
    const fileName proc0(runTime.path()/"processor0"/runTime.timeName());
    if (isDir(proc0))
    {
        FatalErrorInFunction
            << "the start time " << runTime.timeName() << " has no field p in "
            << runTime.timePath() << ", but " << proc0 << " exists: this is a"
            << " decomposed run." << nl << "    Run it in parallel (mpirun -np N"
            << " slurryDemFoam -parallel), or reconstruct the fluid fields first"
            << " (reconstructPar -time " << runTime.timeName() << "; the particles"
            << " file is already undecomposed)" << exit(FatalError);
    }
}
