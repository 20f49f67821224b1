/*---------------------------------------------------------------------------*\
  slurryFoam: CFD-DEM for dense sand-water slurries in narrow channels
  SPDX-License-Identifier: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "overlapGrid.H"

#include <cmath>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::seeding::overlapGrid::clampedBin
(
    const scalar x,
    const direction d
) const
{
    // Clamp before converting: far points must not overflow a label
    const scalar bin = std::floor((x - origin_[d])/cellSize_);
    return label(Foam::max(scalar(0), Foam::min(scalar(nCells_[d] - 1), bin)));
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::seeding::overlapGrid::overlapGrid
(
    const boundBox& bounds,
    const scalar maxDiameter
)
:
    origin_(bounds.min()),
    cellSize_(maxDiameter),
    nCells_(1),
    maxRadius_(0)
{
    // Coarsen the grid rather than hold more than ~2^26 cells (large 3D
    // meshes with small particles): correctness only needs size >= diameter
    const vector span = bounds.span();
    for (;;)
    {
        scalar total = 1;
        for (direction d = 0; d < vector::nComponents; ++d)
        {
            nCells_[d] = max(label(1), label(std::ceil(span[d]/cellSize_)));
            total *= nCells_[d];
        }
        if (total <= 67108864)
        {
            break;
        }
        cellSize_ *= 2;
    }
    head_.setSize(nCells_[0]*nCells_[1]*nCells_[2], -1);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::seeding::overlapGrid::overlaps
(
    const point& c,
    const scalar r
) const
{
    const scalar reach = r + maxRadius_;
    FixedList<label, 3> lo, hi;
    for (direction d = 0; d < vector::nComponents; ++d)
    {
        lo[d] = clampedBin(c[d] - reach, d);
        hi[d] = clampedBin(c[d] + reach, d);
    }

    for (label k = lo[2]; k <= hi[2]; ++k)
    {
        for (label j = lo[1]; j <= hi[1]; ++j)
        {
            for (label i = lo[0]; i <= hi[0]; ++i)
            {
                for
                (
                    label p = head_[cellIndex(i, j, k)];
                    p >= 0;
                    p = next_[p]
                )
                {
                    if (magSqr(c - centres_[p]) < sqr(r + radii_[p]))
                    {
                        return true;
                    }
                }
            }
        }
    }
    return false;
}


void Foam::seeding::overlapGrid::insert(const point& c, const scalar r)
{
    const label cell = cellIndex
    (
        clampedBin(c[0], 0), clampedBin(c[1], 1), clampedBin(c[2], 2)
    );
    next_.append(head_[cell]);
    head_[cell] = centres_.size();
    centres_.append(c);
    radii_.append(r);
    maxRadius_ = max(maxRadius_, r);
}
