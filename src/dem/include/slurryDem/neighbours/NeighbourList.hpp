// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: cell-list neighbour search with a skin.
//
// Particles are binned into cells at least one interaction reach plus skin
// wide; the System re-sorts its arrays in cell order (locality) and the
// list is rebuilt only when some particle has moved more than half the skin
// since the last build (System checks it while drifting). Pairs are stored once (j > i) in
// compressed rows, with the tangential history of each pair in a parallel flat array, and history
// is carried over to the new list by particle index mapping.

#pragma once

#include "slurryDem/contact/TangentialForce.hpp"
#include "slurryDem/core/PeriodicBox.hpp"
#include "slurryDem/particles/Particles.hpp"
#include "slurryDem/walls/Wall.hpp"

#include <array>
#include <vector>

namespace slurry::dem {

template <int Dim>
class NeighbourList
{
public:
    using History = TangentialHistory<Dim>;
    static constexpr Index invalidIndex = ~Index(0);

    // Bins the positions into cells for a reach (largest sum of apparent
    // radii plus skin); returns the particle indices in cell order.
    void bin(const std::vector<Vec<Dim>>& positions, const PeriodicBox<Dim>& box, double reach);

    const std::vector<Index>& cellOrder() const { return cellMembers_; }

    // Builds the pair and wall-pair lists from the current binning (which
    // must be of these positions, in this order), with zero history. Pairs
    // closer than reachRadius_i + reachRadius_j + skin are listed.
    // Particles from index owned on are ghosts: listed only in pairs with
    // an owned particle (their own rows stay empty), never with walls.
    void build(const Particles<Dim>& particles, const std::vector<double>& reachRadius,
               const PeriodicBox<Dim>& box, const std::vector<Wall<Dim>>& walls, double skin,
               std::size_t owned = ~std::size_t(0));

    // Copies history from a previous list; previousToCurrent maps the
    // particle indices of that list to the current ones (invalidIndex:
    // particle removed).
    void transferHistory(const NeighbourList& previous,
                         const std::vector<Index>& previousToCurrent);

    // The active subset: the pairs and wall pairs closer than
    // reachRadius_i + reachRadius_j + activeSkin now (pairs with a ghost,
    // whose moves this process does not track, and every wall pair in a
    // periodic box, where wrapped positions jump across seams, always).
    // While no particle moves more than activeSkin / 2 the others stay out
    // of reach: their force is exactly zero, so visiting only the active
    // slots gives bitwise the same forces. The others' history is zeroed
    // (out of reach it is zero). owned: as in build.
    void selectActive(const Particles<Dim>& particles, const std::vector<double>& reachRadius,
                      const PeriodicBox<Dim>& box, const std::vector<Wall<Dim>>& walls,
                      double activeSkin, std::size_t owned);

    std::size_t bytes() const;

    // Pairs of particle i: pairPartner[pairStart[i] .. pairStart[i+1]).
    std::vector<Index> pairStart;
    std::vector<Index> pairPartner;
    std::vector<History> pairHistory;

    // Particle-wall pairs, grouped by particle.
    std::vector<Index> wallParticle;
    std::vector<Index> wallIndex;
    std::vector<History> wallHistory;

    // Positions at the last build (skin criterion).
    std::vector<Vec<Dim>> referencePosition;

    // The active subset (selectActive): the pairs of particle i are
    // pairPartner[activeSlot[s]] for s in [activeStart[i], activeStart[i+1]);
    // the wall pairs are wallParticle[activeWallSlot[s]].
    std::vector<Index> activeStart;
    std::vector<Index> activeSlot;
    std::vector<Index> activeWallSlot;

private:
    std::array<int, Dim> cellCounts_{};
    Vec<Dim> cellLength_ = Vec<Dim>::Zero();
    Vec<Dim> gridLower_ = Vec<Dim>::Zero();
    std::vector<Index> cellStart_;    // into cellMembers_, size cells + 1
    std::vector<Index> cellMembers_;  // particle indices grouped by cell
    std::vector<Index> particleCell_; // cell of each particle

    std::array<int, Dim> cellCoordinates(const Vec<Dim>& x) const;
    int linearCell(const std::array<int, Dim>& c) const;
    // Distinct neighbouring cell coordinates along one axis.
    int axisNeighbours(int axis, int c, bool periodic, int out[3]) const;
    void buildWallPairs(const Particles<Dim>& particles, const std::vector<double>& reachRadius,
                        const std::vector<Wall<Dim>>& walls, double skin, std::size_t owned);
};

} // namespace slurry::dem
