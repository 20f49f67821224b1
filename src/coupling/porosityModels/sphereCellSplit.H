/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::slurry::sphereCellSplit

Description
    Exact split of a sphere's volume over the cell of its centre and the
    cells across the faces it crosses: the cap beyond each crossed face
    (pi h^2 (3r - h)/3) goes to the cell across that face, the part beyond
    two crossed faces (a wedge, by a smooth quadrature) to the diagonal
    cell, and in 3D the part beyond three perpendicular faces (a corner)
    to the cell across all three, by inclusion-exclusion. The split is a smooth function of the
    centre, so the porosity changes continuously as grains cross faces and
    d(porosity)/dt in the continuity equation carries no step-to-step
    spikes (a sampled split jumps by one sample's volume at a time; the
    pressure answering such a jump scales with 1/deltaT).

    Exact on meshes of convex cells where the region beyond a crossed
    face lies in the face's neighbour (hexahedral blockMesh channels, 2D
    or 3D), across internal and cyclic faces. The caps beyond walls and
    other boundaries stay in the domain (with the centre cell, or the
    neighbour across the other face at an edge). Where these conditions
    do not hold (cells thinner than the radius, three crossed faces that
    are not perpendicular, faces split by refinement), split()
    returns false and the caller samples the sphere instead.

SourceFiles
    sphereCellSplit.C

\*---------------------------------------------------------------------------*/

#ifndef slurrySphereCellSplit_H
#define slurrySphereCellSplit_H

#include "fvMesh.H"

namespace Foam
{
namespace slurry
{

class sphereCellSplit
{
    const fvMesh& mesh_;

    //- Empty direction of a 2D mesh (its faces are no boundary to a
    //  particle), -1 in 3D
    label emptyDir_;

    //- Unit normal of each face, along its area vector (the mesh is
    //  static: computed once, not per grain and face)
    vectorField unitNormal_;

    //- Twice the smallest distance from each cell centre to its faces
    scalarField thickness_;

    //- Cell across face f from cell c, -1 for a non-coupled boundary face;
    //  with remote (parallel runs) a processor face gives remoteCode(f)
    label across(label facei, label celli, bool remote = false) const;

    //- A cell on the other side of processor boundary face f
    label remoteCode(label facei) const
    {
        return -2 - (facei - mesh_.nInternalFaces());
    }

    //- Outward unit normal of face f of cell c
    vector outwardNormal(label facei, label celli) const;

    //- Cell across cell n's face coplanar with face g of another cell
    //  (same outward normal and plane), -1 if n has no such face; sets
    //  found false if n has no coplanar face at all
    label acrossCoplanar(label n, label g, label c, bool& found, bool remote = false) const;

public:

    explicit sphereCellSplit(const fvMesh& mesh);

    //- Add the sphere (centre x, radius r, centre in cell c) to volume;
    //  false (and nothing added) where the exact split does not apply.
    //  Parallel runs pass remote (one entry per boundary face): the parts
    //  across processor faces are added there, for the cell on the other
    //  side (the processor across is assumed to have cells as thick as c;
    //  parts beyond two processor faces or needing the other side's cell
    //  faces are not split exactly: false)
    bool split
    (
        const point& x, scalar r, label c, scalarField& volume,
        scalarField* remote = nullptr
    ) const;

    //- Volume of the cap of a sphere of radius r beyond a plane at
    //  distance d from its centre (0 <= d <= r)
    static scalar capVolume(scalar r, scalar d);

    //- Volume of the part of a sphere of radius r (centre at the origin)
    //  beyond two planes n1.y > a and n2.y > b (unit normals, not parallel)
    static scalar wedgeVolume
    (
        scalar r, const vector& n1, scalar a, const vector& n2, scalar b
    );

    //- Volume of the part of a sphere of radius r beyond three mutually
    //  perpendicular planes at distances a, b, c from its centre
    static scalar cornerVolume(scalar r, scalar a, scalar b, scalar c);
};

} // End namespace slurry
} // End namespace Foam

#endif

// ************************************************************************* //
