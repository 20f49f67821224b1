/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::seeding::overlapGrid

Description
    The spheres placed so far, binned in a uniform grid of cells at least one
    largest diameter wide (linked-cell list), so an overlap query looks at
    the neighbouring cells only: insertion costs O(1) per attempt.
    Query points outside the grid (periodic images) are clamped to it.

SourceFiles
    overlapGrid.C

\*---------------------------------------------------------------------------*/

#ifndef overlapGrid_H
#define overlapGrid_H

#include "boundBox.H"
#include "DynamicList.H"
#include "labelList.H"

namespace Foam
{
namespace seeding
{

class overlapGrid
{
    // Private Data

        point origin_;
        scalar cellSize_;
        FixedList<label, 3> nCells_;

        //- Largest radius inserted (bounds the neighbour search)
        scalar maxRadius_;

        //- First sphere in each grid cell, -1 if none
        labelList head_;

        //- Next sphere in the same grid cell, -1 at the end
        DynamicList<label> next_;

        DynamicList<point> centres_;
        DynamicList<scalar> radii_;


    // Private Member Functions

        label cellIndex(const label i, const label j, const label k) const
        {
            return i + nCells_[0]*(j + nCells_[1]*k);
        }

        label clampedBin(const scalar x, const direction d) const;

public:

    //- Construct for spheres of diameter up to maxDiameter in bounds
    overlapGrid(const boundBox& bounds, const scalar maxDiameter);


    // Member Functions

        //- A sphere at c of radius r would overlap one already placed
        bool overlaps(const point& c, const scalar r) const;

        //- Add a sphere
        void insert(const point& c, const scalar r);

        const DynamicList<point>& centres() const { return centres_; }

        const DynamicList<scalar>& radii() const { return radii_; }
};

} // End namespace seeding
} // End namespace Foam

#endif
