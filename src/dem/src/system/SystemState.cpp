// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: diagnostics and exact restart of a System.

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace slurry::dem {

namespace {

// Stretch <-> record, 2D scalar in stretch[0], 3D vector.
inline void storeStretch(double s, std::array<double, 3>& out) { out = {s, 0.0, 0.0}; }
inline void storeStretch(const Vec3& s, std::array<double, 3>& out) { out = {s.x(), s.y(), s.z()}; }
inline void loadStretch(const std::array<double, 3>& in, double& s) { s = in[0]; }
inline void loadStretch(const std::array<double, 3>& in, Vec3& s) { s = Vec3(in[0], in[1], in[2]); }

inline bool finite(double s) { return std::isfinite(s); }
inline bool finite(const Vec3& s) { return s.allFinite(); }

} // namespace

template<int Dim>
double System<Dim>::rotationalKineticEnergy() const
{
    double energy = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
        energy += 0.5*spinSquaredNorm(particles_.angularVelocity[i])/particles_.inverseInertia[i];
    return energy;
}

template<int Dim>
double System<Dim>::kineticEnergy() const
{
    double energy = rotationalKineticEnergy();
    for (std::size_t i = 0; i < size(); ++i)
        energy += 0.5*particles_.velocity[i].squaredNorm()/particles_.inverseMass[i];
    return energy;
}

template<int Dim>
typename System<Dim>::Vector System<Dim>::momentum() const
{
    Vector total = Vector::Zero();
    for (std::size_t i = 0; i < size(); ++i)
        total += particles_.velocity[i]/particles_.inverseMass[i];
    return total;
}

template<int Dim>
std::vector<int> System<Dim>::contactsPerParticle() const
{
    std::vector<int> count(size(), 0);
    if (!listValid_) return count; // no list yet: nothing has been found to touch
    const Particles<Dim>& p = particles_;
    for (std::size_t i = 0; i < size(); ++i)
        for (Index k = neighbours_.pairStart[i]; k < neighbours_.pairStart[i + 1]; ++k)
        {
            const Index j = neighbours_.pairPartner[k];
            const double touch = p.radius[i] + p.radius[j];
            if (box_.minimumImage(p.position[i] - p.position[j]).squaredNorm() < touch*touch)
            {
                ++count[i];
                ++count[j];
            }
        }
    for (std::size_t k = 0; k < neighbours_.wallParticle.size(); ++k)
    {
        const Index i = neighbours_.wallParticle[k];
        const Vector q = closestPoint(config_.walls[neighbours_.wallIndex[k]], p.position[i]);
        if ((p.position[i] - q).squaredNorm() < p.radius[i]*p.radius[i]) ++count[i];
    }
    return count;
}

template<int Dim>
ContactCounts System<Dim>::contactCounts() const
{
    ContactCounts counts;
    if (!listValid_) return counts;
    const std::vector<int> perParticle = contactsPerParticle();
    std::size_t total = 0;
    for (int c : perParticle) total += std::size_t(c);
    const Particles<Dim>& p = particles_;
    for (std::size_t k = 0; k < neighbours_.wallParticle.size(); ++k)
    {
        const Index i = neighbours_.wallParticle[k];
        const Vector q = closestPoint(config_.walls[neighbours_.wallIndex[k]], p.position[i]);
        if ((p.position[i] - q).squaredNorm() < p.radius[i]*p.radius[i]) ++counts.particleWall;
    }
    counts.particleParticle = (total - counts.particleWall)/2;
    return counts;
}

template<int Dim>
void System<Dim>::checkFinite() const
{
    const Particles<Dim>& p = particles_;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (p.position[i].allFinite() && p.velocity[i].allFinite() && p.force[i].allFinite()
            && finite(p.angularVelocity[i]))
            continue;
        std::ostringstream message;
        message << "DEM particle id " << p.id[i] << " has a non-finite state: position ("
                << p.position[i].transpose() << "), velocity (" << p.velocity[i].transpose()
                << "), force (" << p.force[i].transpose() << ") at time " << time_;
        throw NonFiniteState(message.str());
    }
}

template<int Dim>
std::size_t System<Dim>::memoryBytes() const
{
    return particles_.bytes() + neighbours_.bytes() + listToCurrent_.capacity()*sizeof(Index);
}

template<int Dim>
std::vector<ContactHistoryRecord> System<Dim>::exportContactHistory() const
{
    using Traits = TangentialHistoryTraits<Dim>;
    std::vector<ContactHistoryRecord> records;
    if (!listValid_) return records;
    const auto& ids = particles_.id;
    for (std::size_t i = 0; i + 1 < neighbours_.pairStart.size(); ++i)
        for (Index k = neighbours_.pairStart[i]; k < neighbours_.pairStart[i + 1]; ++k)
        {
            if (Traits::isZero(neighbours_.pairHistory[k])) continue;
            ContactHistoryRecord r{ids[i], ids[neighbours_.pairPartner[k]], false, {}};
            storeStretch(neighbours_.pairHistory[k], r.stretch);
            records.push_back(r);
        }
    for (std::size_t k = 0; k < neighbours_.wallParticle.size(); ++k)
    {
        if (Traits::isZero(neighbours_.wallHistory[k])) continue;
        ContactHistoryRecord r{ids[neighbours_.wallParticle[k]],
                               std::int64_t(neighbours_.wallIndex[k]), true, {}};
        storeStretch(neighbours_.wallHistory[k], r.stretch);
        records.push_back(r);
    }
    return records;
}

template<int Dim>
void System<Dim>::importContactHistory(const std::vector<ContactHistoryRecord>& records)
{
    using Traits = TangentialHistoryTraits<Dim>;
    if (!listValid_) rebuild();
    // id -> index through a sorted table (deterministic, no hashing).
    std::vector<std::pair<ParticleId, Index>> table(size());
    for (std::size_t i = 0; i < size(); ++i) table[i] = {particles_.id[i], Index(i)};
    std::sort(table.begin(), table.end());
    auto find = [&table](ParticleId id) {
        auto it = std::lower_bound(table.begin(), table.end(), std::make_pair(id, Index(0)));
        return (it != table.end() && it->first == id) ? it->second : NeighbourList<Dim>::invalidIndex;
    };
    for (const ContactHistoryRecord& r : records)
    {
        const Index i = find(r.particle);
        if (i == NeighbourList<Dim>::invalidIndex) continue;
        TangentialHistory<Dim> stretch;
        loadStretch(r.stretch, stretch);
        if (r.isWall)
        {
            for (std::size_t k = 0; k < neighbours_.wallParticle.size(); ++k)
                if (neighbours_.wallParticle[k] == i && std::int64_t(neighbours_.wallIndex[k]) == r.partner)
                    neighbours_.wallHistory[k] = stretch;
            continue;
        }
        const Index j = find(r.partner);
        if (j == NeighbourList<Dim>::invalidIndex) continue;
        const Index lo = std::min(i, j), hi = std::max(i, j);
        for (Index k = neighbours_.pairStart[lo]; k < neighbours_.pairStart[lo + 1]; ++k)
            if (neighbours_.pairPartner[k] == hi)
                neighbours_.pairHistory[k] = i < j ? stretch : Traits::swapped(stretch);
    }
}

template<int Dim>
SystemState<Dim> System<Dim>::exportState() const
{
    const Particles<Dim>& p = particles_;
    SystemState<Dim> s;
    s.time = time_;
    s.id = p.id;
    s.radius = p.radius;
    s.apparentRadius = p.apparentRadius;
    s.inverseMass = p.inverseMass;
    s.inverseInertia = p.inverseInertia;
    s.position = p.position;
    s.velocity = p.velocity;
    s.force = p.force;
    s.angularVelocity = p.angularVelocity;
    s.torque = p.torque;
    s.forcesValid = forcesValid_ && listValid_;
    if (listValid_) s.referencePosition = neighbours_.referencePosition;
    s.contacts = exportContactHistory();
    return s;
}

template<int Dim>
void System<Dim>::importState(const SystemState<Dim>& s)
{
    Particles<Dim>& p = particles_;
    p = Particles<Dim>();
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
    if (s.referencePosition.size() == p.size() && s.forcesValid)
    {
        // Rebuild the list exactly as it was: from the positions it was
        // built at, in the same (already cell-sorted, so kept) order.
        p.position = s.referencePosition;
        rebuild();
        p.position = s.position;
        forcesValid_ = true;
    }
    importContactHistory(s.contacts);
}

template class System<2>;
template class System<3>;

} // namespace slurry::dem
