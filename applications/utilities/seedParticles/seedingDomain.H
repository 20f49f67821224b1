/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seeding::seedingDomain

Description
    Where particles of a seeding may go: the seeding region (optional box
    `region { type box; min (..); max (..); }`, default the whole mesh)
    clipped to the mesh bounds, the mesh cells, and the boundaries they must
    keep clear of.

    - 2D meshes (one empty direction): centres lie on the mid-plane of the
      slab; the region ignores the box in the empty direction and its volume
      includes the full depth (slab convention of doc/physics.md).
    - A side of the box strictly inside the mesh bounds holds the whole
      sphere in the region; a side clipped to the mesh bounds leaves the
      boundary to the mesh patches. The region volume is the exact volume of
      the mesh inside the box (cells cut by the box are clipped as tets).
    - wall patches: distance centre-face >= radius*(1 + wallGap);
      other open patches (inlet, outlet, symmetry, rotational or
      non-conformal couples): distance >= radius, so no solid leaves the
      domain;
    - translational cyclic patches are periodic: a sphere may straddle
      them, and overlap is checked against the periodic images
      (imageShifts).

SourceFiles
    seedingDomain.C

\*---------------------------------------------------------------------------*/

#ifndef seedingDomain_H
#define seedingDomain_H

#include "polyMesh.H"
#include "boundBox.H"
#include "Random.H"
#include "indexedOctree.H"
#include "treeDataFace.H"

namespace Foam
{
namespace seeding
{

class seedingDomain
{
    // Private Data

        const polyMesh& mesh_;

        //- Empty direction of a 2D mesh, -1 for 3D
        label emptyDir_;

        //- Mesh bounds
        boundBox meshBounds_;

        //- Region box clipped to the mesh bounds
        boundBox region_;

        //- Per direction: the box's low/high side holds the whole sphere
        FixedList<bool, 3> holdLow_;
        FixedList<bool, 3> holdHigh_;

        //- Volume of the mesh inside the region [m3]
        scalar regionVolume_;

        //- Extra wall clearance (fraction of radius)
        scalar wallGap_;

        //- Faces of wall patches and of other open (non-periodic) patches
        autoPtr<indexedOctree<treeDataFace>> wallFaces_;
        autoPtr<indexedOctree<treeDataFace>> openFaces_;

        //- Non-zero shifts to every periodic image
        List<vector> imageShifts_;

        //- Patch names by role (for the log)
        DynamicList<word> wallNames_;
        DynamicList<word> openNames_;
        DynamicList<word> periodicNames_;


    // Private Member Functions

        void readRegion(const dictionary& seedDict);

        void classifyPatches();

        scalar volumeInRegion() const;

        static autoPtr<indexedOctree<treeDataFace>> faceTree
        (
            const polyMesh& mesh,
            const labelList& faces
        );

        static bool clearOf
        (
            const autoPtr<indexedOctree<treeDataFace>>& tree,
            const point& c,
            const scalar clearance
        );

public:

    //- Construct from the mesh and the seedParticlesDict (reads `region`)
    seedingDomain
    (
        const polyMesh& mesh,
        const dictionary& seedDict,
        const scalar wallGap
    );


    // Member Functions

        bool twoD() const { return emptyDir_ >= 0; }

        label emptyDir() const { return emptyDir_; }

        //- Slab thickness of a 2D mesh (mesh extent in the empty direction)
        scalar depth() const;

        const boundBox& meshBounds() const { return meshBounds_; }

        const boundBox& region() const { return region_; }

        scalar regionVolume() const { return regionVolume_; }

        //- Region area in the plane (2D): volume over depth
        scalar regionArea() const { return regionVolume_/depth(); }

        //- A uniformly random centre for a sphere of radius r in the region;
        //  false when the sphere cannot fit between held sides
        bool sampleCentre(Random& rnd, const scalar r, point& c) const;

        //- Centre inside a mesh cell
        bool insideMesh(const point& c) const;

        //- Sphere clear of walls and open patches
        bool clearOfBoundaries(const point& c, const scalar r) const;

        //- Shifts to the periodic images of a point
        const List<vector>& imageShifts() const { return imageShifts_; }

        //- An image sphere that may touch the mesh (worth checking)
        bool nearMesh(const point& c, const scalar r) const;

        //- Describe the region and the patches
        void report(Ostream& os) const;
};

} // End namespace seeding
} // End namespace Foam

#endif
