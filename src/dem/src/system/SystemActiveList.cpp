// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the active subset of the neighbour list within an
// advance (see System.hpp, ActiveList, and NeighbourList::selectActive).
//
// The list's skin is sized for rebuilds (a sort, a binning and, distributed,
// a migration) to be rare; most of the pairs it holds are out of reach and
// each substep only tests them. The active subset holds the pairs within
// the reach plus a skin of a few substeps' motion, so the substeps visit
// those, and the subset is selected again from the list (a pass over it,
// no search, no communication) when a particle has moved half that skin.
// A pair left out is out of reach until then: its force is exactly zero,
// so the forces, their order of summation and the results are bitwise
// those of visiting every listed pair.

#include "slurryDem/system/System.hpp"

#include <algorithm>

namespace slurry::dem {

template <int Dim>
void System<Dim>::chooseActiveSkin(double dt)
{
    active_.skin = 0.0;
    if (!(config_.activeSkinSubsteps > 0.0) || !listValid_) return;
    double fastest2 = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        fastest2 = std::max(fastest2, particles_.velocity[i].squaredNorm());
    // Grains at rest still start to move (gravity, drag): a floor of a
    // hundredth of the list's skin
    const double skin =
        std::max(config_.activeSkinSubsteps * std::sqrt(fastest2) * dt, 0.01 * listSkin_);
    // Within half the list's skin the subset leaves out few pairs: unused
    if (skin < 0.5 * listSkin_) active_.skin = skin;
}

template <int Dim>
void System<Dim>::selectActive()
{
    active_.inUse = active_.skin > 0.0 && listValid_;
    if (!active_.inUse) return;
    const std::size_t n = size(); // ghosts are not integrated
    neighbours_.selectActive(particles_, reachRadius(), box_, config_.walls, active_.skin, n);
    const std::vector<Vector>& reference = neighbours_.referencePosition;
    active_.offset.resize(n);
    const bool periodic = box_.anyPeriodic();
    for (std::size_t i = 0; i < n; ++i) {
        Vector moved = particles_.position[i] - reference[i];
        if (periodic) moved = box_.minimumImage(moved);
        active_.offset[i] = moved;
    }
    active_.moved2 = 0.0;
    ++active_.selections;
    active_.visited += double(neighbours_.activeSlot.size() + neighbours_.activeWallSlot.size());
    active_.listed += double(neighbours_.pairPartner.size() + neighbours_.wallParticle.size());
}

#define SLURRY_ACTIVE_LIST_MEMBERS(D)                                                              \
    template void System<D>::chooseActiveSkin(double);                                             \
    template void System<D>::selectActive();
SLURRY_ACTIVE_LIST_MEMBERS(2)
SLURRY_ACTIVE_LIST_MEMBERS(3)
#undef SLURRY_ACTIVE_LIST_MEMBERS

} // namespace slurry::dem
