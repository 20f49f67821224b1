/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The channel geometry the coarse-mesh wall law assumes, from the mesh:
    for every face of a wall patch, the distance W across the channel to the
    opposite wall (the nearest face of any wall patch, all processors, that
    faces it, measured along the face's normal), and the sub-grid
    plane-Poiseuille profile of a wall cell.

    Plane Poiseuille flow between walls at s = 0 and s = W (s the distance
    from the wall) has u(s) proportional to phi(s) = s (W - s). The mean of
    phi over the part a <= s <= b of the channel is
        phi_ab = W (a + b)/2 - (a^2 + a b + b^2)/3,
    so a cell whose mean velocity is U (the finite-volume value) and which
    spans [a, b] has u(s) = U phi(s)/phi_ab inside it (exact for the
    laminar profile), and the wall shear of the cell [0, Delta] is
        tau_w = mu du/ds(0) = mu U W/phi_0Delta
              = (mu U/y_P) 3 W/(3 W - 4 y_P),     y_P = Delta/2,
    the usual two-point wall gradient mu U/y_P times the factor
    3 W/(3 W - 4 y_P): 1.5 on two cells across, 1 + 4 y_P/(3 W) + ... on
    fine meshes (poiseuilleWallFvPatchVectorField).

SourceFiles
    channelWalls.C

\*---------------------------------------------------------------------------*/

#ifndef slurryChannelWalls_H
#define slurryChannelWalls_H

#include "fvMesh.H"

namespace Foam
{
namespace slurry
{
namespace channelWalls
{

//- Distance across the channel from each face of the wall patch to the
//  opposite wall (the faces of all wall patches of all processors whose
//  outward normal is within 25 degrees of the reverse of this face's, the
//  one nearest to the line along the normal through the face centre).
//  Collective: call on every processor. Stops naming the face when no wall
//  faces it.
tmp<scalarField> width(const fvPatch& patch);

//- Mean of phi(s) = s (W - s) over a <= s <= b
inline scalar meanProfile(scalar a, scalar b, scalar W)
{
    return 0.5*W*(a + b) - (a*a + a*b + b*b)/3;
}

//- phi(s)/phi_ab: the laminar profile inside a cell spanning [a, b] at
//  distance s from the wall, over its cell mean (s clipped to [a, b])
inline scalar profileRatio(scalar s, scalar a, scalar b, scalar W)
{
    s = min(max(s, a), b);
    return s*(W - s)/meanProfile(a, b, W);
}

} // End namespace channelWalls
} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
