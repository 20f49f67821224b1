// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the System's part of a domain decomposition: the
// exchange it is given, the ghost particles (drop, append, refresh, apply
// their states) and the redistribution of owned particles between
// processors (System.cpp has the particles and the time integration).

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <numeric>

namespace slurry::dem {

template <int Dim>
void System<Dim>::setDomainExchange(DomainExchange<Dim>* exchange)
{
    if (exchange && !(config_.skin > 0.0))
        throw std::invalid_argument("setDomainExchange: a distributed System needs an explicit"
                                    " skin (SystemConfig::skin > 0, the same on every process)");
    if (!exchange) dropGhosts();
    exchange_ = exchange;
    listValid_ = false;
}

template <int Dim>
void System<Dim>::dropGhosts()
{
    if (ghosts_ == 0) return;
    const std::size_t n = size();
    particles_.forEachArray([n](auto& array) { array.resize(n); });
    ghosts_ = 0;
    for (Index& current : listToCurrent_)
        if (current != NeighbourList<Dim>::invalidIndex && current >= n)
            current = NeighbourList<Dim>::invalidIndex;
    listValid_ = false;
}

template <int Dim>
void System<Dim>::appendGhost(const GhostParticle<Dim>& g)
{
    Particles<Dim>& p = particles_;
    p.forEachArray([](auto& array) { array.emplace_back(); });
    const std::size_t k = p.size() - 1;
    p.id[k] = g.id;
    p.radius[k] = g.radius;
    p.apparentRadius[k] = g.apparentRadius;
    p.inverseMass[k] = g.inverseMass;
    p.inverseInertia[k] = g.inverseInertia;
    p.position[k] = g.state.position;
    box_.wrap(p.position[k]);
    p.velocity[k] = g.state.velocity;
    p.angularVelocity[k] = g.state.angularVelocity;
    clearForces(k);
    ++ghosts_;
}

template <int Dim>
void System<Dim>::refreshGhosts()
{
    ghostStates_.resize(ghosts_);
    exchange_->updateGhosts(*this, ghostStates_);
    applyGhostStates();
}

template <int Dim>
void System<Dim>::applyGhostStates()
{
    const std::vector<GhostState<Dim>>& states = ghostStates_;
    if (states.size() != ghosts_)
        throw std::logic_error("DomainExchange::updateGhosts gave " +
                               std::to_string(states.size()) + " ghost states for " +
                               std::to_string(ghosts_) + " ghosts");
    Particles<Dim>& p = particles_;
    const std::size_t owned = size();
    for (std::size_t g = 0; g < ghosts_; ++g) {
        p.position[owned + g] = states[g].position;
        box_.wrap(p.position[owned + g]);
        p.velocity[owned + g] = states[g].velocity;
        p.angularVelocity[owned + g] = states[g].angularVelocity;
    }
}

template <int Dim>
ParticleRecord<Dim> System<Dim>::particleRecord(std::size_t i) const
{
    if (i >= size()) throw std::out_of_range("particleRecord: bad index");
    const Particles<Dim>& p = particles_;
    ParticleRecord<Dim> r;
    r.id = p.id[i];
    r.radius = p.radius[i];
    r.apparentRadius = p.apparentRadius[i];
    r.inverseMass = p.inverseMass[i];
    r.inverseInertia = p.inverseInertia[i];
    r.position = p.position[i];
    r.velocity = p.velocity[i];
    r.force = p.force[i];
    r.angularVelocity = p.angularVelocity[i];
    r.torque = p.torque[i];
    if (p.hasFluidForces()) {
        r.dragCoefficient = p.dragCoefficient[i];
        r.fluidVelocity = p.fluidVelocity[i];
        r.externalForce = p.externalForce[i];
        r.dragImpulse = p.dragImpulse[i];
    }
    return r;
}

template <int Dim>
void System<Dim>::redistribute()
{
    if (!exchange_) {
        rebuild();
        return;
    }
    // Migration keeps each particle's force (body force mid-step, the full
    // force between advances): only the list and the ghosts are new
    const bool forcesWereValid = forcesValid_;
    std::vector<ContactHistoryRecord> history = exportContactHistory();
    history.insert(history.end(), pendingHistory_.begin(), pendingHistory_.end());
    pendingHistory_.clear();
    dropGhosts();
    Particles<Dim>& p = particles_;
    for (std::size_t i = 0; i < size(); ++i) box_.wrap(p.position[i]);

    Migration<Dim> migration;
    exchange_->migrate(*this, history, migration);
    std::vector<char> remove(p.size(), 0);
    for (std::size_t i : migration.leaving) {
        if (i >= size())
            throw std::out_of_range("DomainExchange::migrate: leaving index " + std::to_string(i) +
                                    " >= particle count " + std::to_string(size()));
        remove[i] = 1;
    }
    if (!migration.leaving.empty()) eraseMarked(remove);
    for (const ParticleRecord<Dim>& r : migration.arriving) {
        const Index i = insertOwned();
        p.id[i] = r.id;
        p.radius[i] = r.radius;
        p.apparentRadius[i] = r.apparentRadius;
        p.inverseMass[i] = r.inverseMass;
        p.inverseInertia[i] = r.inverseInertia;
        p.position[i] = r.position;
        box_.wrap(p.position[i]);
        p.velocity[i] = r.velocity;
        p.force[i] = r.force;
        p.angularVelocity[i] = r.angularVelocity;
        p.torque[i] = r.torque;
        const bool fluid = r.dragCoefficient != 0.0 || r.fluidVelocity != Vector::Zero() ||
                           r.externalForce != Vector::Zero() || r.dragImpulse != Vector::Zero();
        if (fluid) ensureFluidArrays();
        if (p.hasFluidForces()) {
            p.dragCoefficient[i] = r.dragCoefficient;
            p.fluidVelocity[i] = r.fluidVelocity;
            p.externalForce[i] = r.externalForce;
            p.dragImpulse[i] = r.dragImpulse;
        }
    }
    history.insert(history.end(), migration.arrivingHistory.begin(),
                   migration.arrivingHistory.end());

    // Owned particles re-sorted in cell order before the ghosts are made:
    // the exchange keeps their indices until the next rebuild
    const double skinLength = skin();
    auto reachOf = [&] {
        double largestReach = 0.0;
        for (double r : reachRadius()) largestReach = std::max(largestReach, r);
        return 2.0 * largestReach + skinLength;
    };
    neighbours_ = NeighbourList<Dim>();
    if (config_.sortParticles && size() > 1) {
        neighbours_.bin(p.position, box_, reachOf());
        const std::vector<Index>& order = neighbours_.cellOrder();
        const std::size_t owned = size();
        p.forEachArray([&](auto& array) {
            auto sorted = array;
            for (std::size_t k = 0; k < owned; ++k) sorted[k] = array[order[k]];
            array.swap(sorted);
        });
    }

    std::vector<GhostParticle<Dim>> ghosts;
    exchange_->makeGhosts(*this, ghosts);
    for (const GhostParticle<Dim>& g : ghosts) appendGhost(g);

    // The list over owned particles and ghosts (in the exchange's order)
    const std::size_t owned = size(), n = p.size();
    neighbours_.bin(p.position, box_, reachOf());
    listSkin_ = skinLength;
    neighbours_.build(p, reachRadius(), box_, config_.walls, skinLength, owned);
    listToCurrent_.resize(n);
    std::iota(listToCurrent_.begin(), listToCurrent_.end(), Index(0));
    listValid_ = true;
    ++builds_;
    applyHistory(history);
    forcesValid_ = forcesWereValid;
}

template class System<2>;
template class System<3>;

} // namespace slurry::dem
