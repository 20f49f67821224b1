/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    PIMPLE's loop counts in system/fvSolution, before pimpleControl reads
    them (it stops on nCorrectors 1.5 naming no range): nOuterCorrectors 0
    solved no fluid at all, nCorrectors 0 no pressure (the flow then breaks
    continuity), and the run went on in silence.

\*---------------------------------------------------------------------------*/

{
    const dictionary pimpleDict(mesh.solutionDict().subOrEmptyDict("PIMPLE"));
    slurry::checkedDict pimpleChecked(pimpleDict);
    pimpleChecked.integer("nOuterCorrectors", 1, 1, 1000, "PIMPLE outer loops per time step");
    pimpleChecked.integer("nCorrectors", 1, 1, 1000, "pressure corrections per outer loop");
    pimpleChecked.integer
    (
        "nNonOrthogonalCorrectors", 0, 0, 1000, "non-orthogonal corrections per pressure solve"
    );
}
