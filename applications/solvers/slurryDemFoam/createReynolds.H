/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The channel's length scale for its Reynolds number (reynoldsNumbers.H):
    the hydraulic diameter 4 V/A_wall of the mesh (V its volume, A_wall the
    area of its wall patches), 2 W for a plane channel of width W (a 2D
    mesh: the empty front and back are no walls), 4 A/P for a duct.

\*---------------------------------------------------------------------------*/

scalar wallArea = 0;
forAll(mesh.boundary(), patchi)
{
    if (isA<wallFvPatch>(mesh.boundary()[patchi]))
    {
        wallArea += sum(mesh.magSf().boundaryField()[patchi]);
    }
}
reduce(wallArea, sumOp<scalar>());
const scalar hydraulicDiameter = wallArea > 0 ? 4*gSum(mesh.V())/wallArea : 0;

// The laminar range of channel flow (plane channels and ducts by the
// hydraulic diameter): the laminar model's warning, once per run
const scalar laminarReynoldsLimit = 2300;
bool laminarRangeWarned = false;
