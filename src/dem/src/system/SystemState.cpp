// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: diagnostics and exact restart of a System.

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>
#include <utility>

namespace slurry::dem {

namespace {

// Stretch <-> record, 2D scalar in stretch[0], 3D vector.
inline void storeStretch(double s, std::array<double, 3>& out)
{
    out = {s, 0.0, 0.0};
}
inline void storeStretch(const Vec3& s, std::array<double, 3>& out)
{
    out = {s.x(), s.y(), s.z()};
}
inline void loadStretch(const std::array<double, 3>& in, double& s)
{
    s = in[0];
}
inline void loadStretch(const std::array<double, 3>& in, Vec3& s)
{
    s = Vec3(in[0], in[1], in[2]);
}

inline bool finite(double s)
{
    return std::isfinite(s);
}
inline bool finite(const Vec3& s)
{
    return s.allFinite();
}

} // namespace

template <int Dim>
double System<Dim>::rotationalKineticEnergy() const
{
    double energy = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        energy +=
            0.5 * spinSquaredNorm(particles_.angularVelocity[i]) / particles_.inverseInertia[i];
    return energy;
}

template <int Dim>
double System<Dim>::kineticEnergy() const
{
    double energy = rotationalKineticEnergy();
    for (std::size_t i = 0; i < size(); ++i)
        energy += 0.5 * particles_.velocity[i].squaredNorm() / particles_.inverseMass[i];
    return energy;
}

template <int Dim>
typename System<Dim>::Vector System<Dim>::momentum() const
{
    Vector total = Vector::Zero();
    for (std::size_t i = 0; i < size(); ++i)
        total += particles_.velocity[i] / particles_.inverseMass[i];
    return total;
}

template <int Dim>
template <class Visit>
void System<Dim>::forEachListedPair(Visit&& visit) const
{
    // The pairs of the last list, also after particles were added or
    // removed since (listToCurrent_ maps its indices to the current ones;
    // a particle added since takes part from the next list on)
    constexpr Index invalid = NeighbourList<Dim>::invalidIndex;
    const std::size_t rows = neighbours_.pairStart.empty() ? 0 : neighbours_.pairStart.size() - 1;
    if (rows == 0 || listToCurrent_.size() != rows) return;
    for (std::size_t a = 0; a < rows; ++a) {
        const Index i = listToCurrent_[a];
        if (i == invalid) continue;
        for (Index k = neighbours_.pairStart[a]; k < neighbours_.pairStart[a + 1]; ++k) {
            const Index j = listToCurrent_[neighbours_.pairPartner[k]];
            if (j != invalid) visit(i, j);
        }
    }
    for (std::size_t k = 0; k < neighbours_.wallParticle.size(); ++k) {
        const Index i = listToCurrent_[neighbours_.wallParticle[k]];
        if (i != invalid) visit(i, ~Index(0) - neighbours_.wallIndex[k]);
    }
}

template <int Dim>
bool System<Dim>::touchesWall(std::size_t i, std::size_t wall) const
{
    // at the particle's wrapped position, as the wall force sees it
    Vector x = particles_.position[i];
    box_.wrap(x);
    const Vector q = closestPoint(config_.walls[wall], x);
    return (x - q).squaredNorm() < particles_.radius[i] * particles_.radius[i];
}

template <int Dim>
std::vector<int> System<Dim>::contactsPerParticle() const
{
    std::vector<int> count(size(), 0);
    const Particles<Dim>& p = particles_;
    const std::size_t n = p.size();
    forEachListedPair([&](Index i, Index j) {
        if (j >= n) {
            if (touchesWall(i, ~Index(0) - j)) ++count[i];
            return;
        }
        const double touch = p.radius[i] + p.radius[j];
        if (box_.minimumImage(p.position[i] - p.position[j]).squaredNorm() < touch * touch) {
            if (i < size()) ++count[i];
            if (j < size()) ++count[j]; // not a ghost
        }
    });
    return count;
}

template <int Dim>
ContactCounts System<Dim>::contactCounts() const
{
    // A pair with a ghost is counted by the process owning the lower id,
    // so that counts summed over processes are those of the whole system
    ContactCounts counts;
    const Particles<Dim>& p = particles_;
    const std::size_t n = p.size();
    forEachListedPair([&](Index i, Index j) {
        if (j >= n) {
            if (touchesWall(i, ~Index(0) - j)) ++counts.particleWall;
            return;
        }
        const bool ghostI = i >= size(), ghostJ = j >= size();
        if (ghostI && ghostJ) return;
        if ((ghostI || ghostJ) && p.id[ghostI ? i : j] < p.id[ghostI ? j : i]) return;
        const double touch = p.radius[i] + p.radius[j];
        if (box_.minimumImage(p.position[i] - p.position[j]).squaredNorm() < touch * touch)
            ++counts.particleParticle;
    });
    return counts;
}

template <int Dim>
void System<Dim>::checkFinite() const
{
    const Particles<Dim>& p = particles_;
    for (std::size_t i = 0; i < size(); ++i) {
        if (p.position[i].allFinite() && p.velocity[i].allFinite() && p.force[i].allFinite() &&
            finite(p.angularVelocity[i]))
            continue;
        std::ostringstream message;
        message << "DEM particle id " << p.id[i] << " has a non-finite state: position ("
                << p.position[i].transpose() << "), velocity (" << p.velocity[i].transpose()
                << "), force (" << p.force[i].transpose() << ") at time " << time_;
        throw NonFiniteState(message.str());
    }
}

template <int Dim>
std::size_t System<Dim>::memoryBytes() const
{
    return particles_.bytes() + neighbours_.bytes() + listToCurrent_.capacity() * sizeof(Index);
}

template <int Dim>
std::vector<ContactHistoryRecord> System<Dim>::exportContactHistory() const
{
    // From the last list, also when particles were added or removed since
    // (listToCurrent_ maps its indices to the current ones)
    using Traits = TangentialHistoryTraits<Dim>;
    constexpr Index invalid = NeighbourList<Dim>::invalidIndex;
    std::vector<ContactHistoryRecord> records;
    const std::size_t rows = neighbours_.pairStart.empty() ? 0 : neighbours_.pairStart.size() - 1;
    if (rows == 0 || listToCurrent_.size() != rows) return records;
    const auto& ids = particles_.id;
    for (std::size_t a = 0; a < rows; ++a) {
        const Index i = listToCurrent_[a];
        if (i == invalid) continue;
        for (Index k = neighbours_.pairStart[a]; k < neighbours_.pairStart[a + 1]; ++k) {
            const Index j = listToCurrent_[neighbours_.pairPartner[k]];
            if (j == invalid || Traits::isZero(neighbours_.pairHistory[k])) continue;
            ContactHistoryRecord r{ids[i], ids[j], false, {}};
            storeStretch(neighbours_.pairHistory[k], r.stretch);
            records.push_back(r);
        }
    }
    for (std::size_t k = 0; k < neighbours_.wallParticle.size(); ++k) {
        const Index i = listToCurrent_[neighbours_.wallParticle[k]];
        if (i == invalid || Traits::isZero(neighbours_.wallHistory[k])) continue;
        ContactHistoryRecord r{ids[i], std::int64_t(neighbours_.wallIndex[k]), true, {}};
        storeStretch(neighbours_.wallHistory[k], r.stretch);
        records.push_back(r);
    }
    return records;
}

template <int Dim>
void System<Dim>::importContactHistory(const std::vector<ContactHistoryRecord>& records)
{
    if (exchange_) {
        // Partners may be ghosts that only the next rebuild brings
        pendingHistory_.insert(pendingHistory_.end(), records.begin(), records.end());
        listValid_ = false;
        return;
    }
    if (!listValid_) rebuild();
    applyHistory(records);
}

template <int Dim>
void System<Dim>::applyHistory(const std::vector<ContactHistoryRecord>& records)
{
    using Traits = TangentialHistoryTraits<Dim>;
    constexpr Index invalid = NeighbourList<Dim>::invalidIndex;
    // id -> index through a sorted table (deterministic, no hashing),
    // owned particles and ghosts
    const std::size_t n = particles_.size();
    std::vector<std::pair<ParticleId, Index>> table(n);
    for (std::size_t i = 0; i < n; ++i) table[i] = {particles_.id[i], Index(i)};
    std::sort(table.begin(), table.end());
    auto find = [&table](ParticleId id) {
        auto it = std::lower_bound(table.begin(), table.end(), std::make_pair(id, Index(0)));
        return (it != table.end() && it->first == id) ? it->second : invalid;
    };
    // Wall pairs are grouped by particle
    std::vector<Index> firstWallPair(n + 1, Index(neighbours_.wallParticle.size()));
    for (std::size_t m = neighbours_.wallParticle.size(); m-- > 0;)
        firstWallPair[neighbours_.wallParticle[m]] = Index(m);
    for (const ContactHistoryRecord& r : records) {
        const Index i = find(r.particle);
        if (i == invalid) continue;
        TangentialHistory<Dim> stretch;
        loadStretch(r.stretch, stretch);
        if (r.isWall) {
            for (std::size_t k = firstWallPair[i];
                 k < neighbours_.wallParticle.size() && neighbours_.wallParticle[k] == i; ++k)
                if (std::int64_t(neighbours_.wallIndex[k]) == r.partner)
                    neighbours_.wallHistory[k] = stretch;
            continue;
        }
        const Index j = find(r.partner);
        if (j == invalid) continue;
        const Index lo = std::min(i, j), hi = std::max(i, j);
        for (Index k = neighbours_.pairStart[lo]; k < neighbours_.pairStart[lo + 1]; ++k)
            if (neighbours_.pairPartner[k] == hi)
                neighbours_.pairHistory[k] = i < j ? stretch : Traits::swapped(stretch);
    }
}

template <int Dim>
SystemState<Dim> System<Dim>::exportState() const
{
    // Owned particles only; with ghosts (a distributed System) the list is
    // not this state's alone, so no reference positions: an import rebuilds
    const Particles<Dim>& p = particles_;
    const auto n = std::ptrdiff_t(size());
    auto owned = [n](const auto& array) {
        return std::decay_t<decltype(array)>(array.begin(), array.begin() + n);
    };
    SystemState<Dim> s;
    s.time = time_;
    s.id = owned(p.id);
    s.radius = owned(p.radius);
    s.apparentRadius = owned(p.apparentRadius);
    s.inverseMass = owned(p.inverseMass);
    s.inverseInertia = owned(p.inverseInertia);
    s.position = owned(p.position);
    s.velocity = owned(p.velocity);
    s.force = owned(p.force);
    s.angularVelocity = owned(p.angularVelocity);
    s.torque = owned(p.torque);
    // Forces are per particle: valid without the list too (an import
    // then builds a list of its own)
    const bool ownList = listValid_ && ghosts_ == 0 && !exchange_;
    s.forcesValid = forcesValid_ && (listValid_ || ghosts_ > 0);
    if (ownList) s.referencePosition = neighbours_.referencePosition;
    s.contacts = exportContactHistory();
    return s;
}

template <int Dim>
void System<Dim>::importState(const SystemState<Dim>& s)
{
    Particles<Dim>& p = particles_;
    p = Particles<Dim>();
    ghosts_ = 0;
    p.id = s.id;
    p.radius = s.radius;
    p.apparentRadius = s.apparentRadius;
    p.inverseMass = s.inverseMass;
    p.inverseInertia = s.inverseInertia;
    p.position = s.position;
    p.velocity = s.velocity;
    p.force = s.force;
    p.angularVelocity = s.angularVelocity;
    p.torque = s.torque;
    time_ = s.time;
    dragTime_ = 0.0;
    listToCurrent_.clear();
    neighbours_ = NeighbourList<Dim>();
    listValid_ = false;
    forcesValid_ = false;
    if (!exchange_ && s.referencePosition.size() == p.size() && s.forcesValid) {
        // Rebuild the list exactly as it was: from the positions it was
        // built at, in the same (already cell-sorted, so kept) order.
        p.position = s.referencePosition;
        if (config_.exactFreeFlight && !(config_.skin > 0.0)) {
            // Free flight rebuilds at every advance, from the current order:
            // keep the exported order, and list with the largest skin it
            // chooses, so every contact of the exported list is found
            flightSkin_ = 0.0;
            for (double r : p.apparentRadius) flightSkin_ = std::max(flightSkin_, r);
            rebuild(false);
        } else
            rebuild();
        p.position = s.position;
        forcesValid_ = true;
    } else if (s.forcesValid && s.referencePosition.empty() && p.size() > 0) {
        // Forces of the current positions (a distributed run's output):
        // a list of this System's own, the forces kept
        if (!exchange_) rebuild();
        forcesValid_ = true;
    }
    importContactHistory(s.contacts);
}

template class System<2>;
template class System<3>;

} // namespace slurry::dem
