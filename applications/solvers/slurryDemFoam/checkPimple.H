/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    PIMPLE's loop counts in system/fvSolution, before pimpleControl reads
    them (it stops on nCorrectors 1.5 naming no range): nOuterCorrectors 0
    solved no fluid at all, nCorrectors 0 no pressure (the flow then breaks
    continuity), and the run went on in silence. Also reads
    maxContinuityError (default 0.01, in (0, 1]): continuityErrors.H stops
    the run when a step's final pressure correction misses the volume
    balance by more (the tutorials reach 4e-4 at their step).

\*---------------------------------------------------------------------------*/

// The largest continuity error of a step's final pressure correction
// (continuityErrors.H) before the run stops: a fluid step beyond what the
// coupling can carry loses the volume balance steps before any field goes
// non-finite
scalar maxContinuityError = 0.01;
{
    const dictionary pimpleDict(mesh.solutionDict().subOrEmptyDict("PIMPLE"));
    slurry::checkedDict pimpleChecked(pimpleDict);
    pimpleChecked.integer("nOuterCorrectors", 1, 1, 1000, "PIMPLE outer loops per time step");
    pimpleChecked.integer("nCorrectors", 1, 1, 1000, "pressure corrections per outer loop");
    pimpleChecked.integer
    (
        "nNonOrthogonalCorrectors", 0, 0, 1000, "non-orthogonal corrections per pressure solve"
    );
    maxContinuityError = pimpleChecked.number
    (
        "maxContinuityError", maxContinuityError, {0, 1, true, false},
        "the largest time step continuity error, sum local, of a step's final pressure correction"
    );
}
