// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: particle bookkeeping and time integration of the
// System (restart and diagnostics live in SystemState.cpp).

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace slurry::dem {

template<int Dim>
System<Dim>::System(const SystemConfig<Dim>& config)
    : config_(config),
      kernel_(makeForceKernel<Dim>(config.contact, config.fluidViscosity))
{
    box_.lower = config.boxLower;
    box_.upper = config.boxUpper;
    box_.periodic = config.periodic;
    for (int a = 0; a < Dim; ++a)
        if (box_.periodic[a] && !(box_.upper[a] > box_.lower[a]))
            throw std::invalid_argument("SystemConfig: a periodic axis needs boxUpper > boxLower");
}

template<int Dim> System<Dim>::~System() = default;
template<int Dim> System<Dim>::System(System&&) noexcept = default;
template<int Dim> System<Dim>& System<Dim>::operator=(System&&) noexcept = default;

template<int Dim>
Index System<Dim>::addParticle(ParticleId id, const Vector& position, const Vector& velocity,
                               double radius, double apparentRadius, double density)
{
    if (!(radius > 0.0) || !(density > 0.0))
        throw std::invalid_argument("addParticle: radius and density must be > 0");
    if (apparentRadius < radius) apparentRadius = radius;
    const double mass = density*sphereVolume(radius);
    Particles<Dim>& p = particles_;
    p.id.push_back(id);
    p.radius.push_back(radius);
    p.apparentRadius.push_back(apparentRadius);
    p.inverseMass.push_back(1.0/mass);
    p.inverseInertia.push_back(1.0/sphereInertia(mass, radius));
    Vector x = position;
    box_.wrap(x);
    p.position.push_back(x);
    p.velocity.push_back(velocity);
    p.force.push_back(Vector::Zero());
    p.angularVelocity.push_back(SpinTraits<Dim>::zero());
    p.torque.push_back(SpinTraits<Dim>::zero());
    if (p.hasFluidForces())
    {
        p.dragCoefficient.push_back(0.0);
        p.fluidVelocity.push_back(Vector::Zero());
        p.externalForce.push_back(Vector::Zero());
        p.dragImpulse.push_back(Vector::Zero());
    }
    listValid_ = false;
    forcesValid_ = false;
    return Index(p.size() - 1);
}

template<int Dim>
void System<Dim>::eraseMarked(const std::vector<char>& remove)
{
    const std::size_t n = particles_.size();
    std::vector<Index> oldToNew(n, NeighbourList<Dim>::invalidIndex);
    Index kept = 0;
    for (std::size_t i = 0; i < n; ++i)
        if (!remove[i]) oldToNew[i] = kept++;
    particles_.forEachArray([&](auto& array) {
        for (std::size_t i = 0; i < n; ++i)
            if (oldToNew[i] != NeighbourList<Dim>::invalidIndex) array[oldToNew[i]] = array[i];
        array.resize(kept);
    });
    for (Index& current : listToCurrent_)
        if (current != NeighbourList<Dim>::invalidIndex) current = oldToNew[current];
    listValid_ = false;
    forcesValid_ = false;
}

template<int Dim>
std::size_t System<Dim>::removeParticles(const std::vector<std::size_t>& indices)
{
    std::vector<char> remove(particles_.size(), 0);
    std::size_t count = 0;
    for (std::size_t i : indices)
    {
        if (i >= remove.size())
            throw std::out_of_range("removeParticles: index " + std::to_string(i)
                                    + " >= particle count " + std::to_string(remove.size()));
        if (!remove[i]) { remove[i] = 1; ++count; }
    }
    if (count > 0) eraseMarked(remove);
    return count;
}

template<int Dim>
std::size_t System<Dim>::removeParticlesById(const std::vector<ParticleId>& ids)
{
    std::vector<ParticleId> wanted(ids);
    std::sort(wanted.begin(), wanted.end());
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < particles_.size(); ++i)
        if (std::binary_search(wanted.begin(), wanted.end(), particles_.id[i])) indices.push_back(i);
    return removeParticles(indices);
}

template<int Dim>
std::size_t System<Dim>::indexOf(ParticleId id) const
{
    const auto found = std::find(particles_.id.begin(), particles_.id.end(), id);
    return std::size_t(found - particles_.id.begin());
}

template<int Dim>
void System<Dim>::setVelocity(std::size_t i, const Vector& velocity)
{
    particles_.velocity.at(i) = velocity;
}

template<int Dim>
void System<Dim>::setAngularVelocity(std::size_t i, const Spin<Dim>& omega)
{
    particles_.angularVelocity.at(i) = omega;
}

template<int Dim>
void System<Dim>::setPosition(std::size_t i, const Vector& position)
{
    Vector x = position;
    box_.wrap(x);
    particles_.position.at(i) = x;
    listValid_ = false;
    forcesValid_ = false;
}

template<int Dim>
void System<Dim>::ensureFluidArrays()
{
    if (particles_.hasFluidForces() || particles_.size() == 0) return;
    const std::size_t n = particles_.size();
    particles_.dragCoefficient.assign(n, 0.0);
    particles_.fluidVelocity.assign(n, Vector::Zero());
    particles_.externalForce.assign(n, Vector::Zero());
    particles_.dragImpulse.assign(n, Vector::Zero());
}

template<int Dim>
void System<Dim>::setFluidForce(std::size_t i, double dragCoefficient,
                                const Vector& fluidVelocity, const Vector& externalForce)
{
    if (i >= particles_.size()) throw std::out_of_range("setFluidForce: bad index");
    if (!(dragCoefficient >= 0.0))
        throw std::invalid_argument("setFluidForce: drag coefficient must be >= 0");
    ensureFluidArrays();
    particles_.dragCoefficient[i] = dragCoefficient;
    particles_.fluidVelocity[i] = fluidVelocity;
    particles_.externalForce[i] = externalForce;
}

template<int Dim>
typename System<Dim>::Vector System<Dim>::averageDragForce(std::size_t i) const
{
    if (!particles_.hasFluidForces() || dragTime_ == 0.0) return Vector::Zero();
    return particles_.dragImpulse.at(i)/dragTime_;
}

template<int Dim>
double System<Dim>::skin() const
{
    if (config_.skin > 0.0) return config_.skin;
    double largest = 0.0;
    for (double r : particles_.apparentRadius) largest = std::max(largest, r);
    return 0.25*largest;
}

template<int Dim>
const std::vector<double>& System<Dim>::reachRadius() const
{
    return kernel_->usesApparentRadius() ? particles_.apparentRadius : particles_.radius;
}

template<int Dim>
void System<Dim>::rebuild()
{
    Particles<Dim>& p = particles_;
    const std::size_t n = p.size();
    for (Vector& x : p.position) box_.wrap(x);
    const double skinLength = skin();
    double largestReach = 0.0;
    for (double r : reachRadius())
        largestReach = std::max(largestReach, r);
    const double reach = 2.0*largestReach + skinLength;

    NeighbourList<Dim> previous = std::move(neighbours_);
    neighbours_ = NeighbourList<Dim>();
    neighbours_.bin(p.position, box_, reach);

    std::vector<Index> currentToNew(n);
    std::iota(currentToNew.begin(), currentToNew.end(), Index(0));
    if (config_.sortParticles)
    {
        const std::vector<Index>& order = neighbours_.cellOrder();
        for (std::size_t k = 0; k < n; ++k) currentToNew[order[k]] = Index(k);
        p.forEachArray([&](auto& array) {
            auto sorted = array;
            for (std::size_t k = 0; k < n; ++k) sorted[k] = array[order[k]];
            array.swap(sorted);
        });
        neighbours_.bin(p.position, box_, reach); // now the identity order
    }
    // Without lubrication contacts start at the real radius.
    neighbours_.build(p, reachRadius(), box_, config_.walls, skinLength);

    std::vector<Index> previousToNew(listToCurrent_.size(), NeighbourList<Dim>::invalidIndex);
    for (std::size_t l = 0; l < listToCurrent_.size(); ++l)
        if (listToCurrent_[l] != NeighbourList<Dim>::invalidIndex)
            previousToNew[l] = currentToNew[listToCurrent_[l]];
    neighbours_.transferHistory(previous, previousToNew);

    listToCurrent_.resize(n);
    std::iota(listToCurrent_.begin(), listToCurrent_.end(), Index(0));
    listValid_ = true;
    ++builds_;
}

namespace {

// Weight less the displaced fluid's (buoyancy off: fluid density 0).
template<int Dim>
Vec<Dim> apparentWeight(double inverseMass, double radius, double fluidDensity,
                        const Vec<Dim>& gravity)
{
    return (1.0/inverseMass - fluidDensity*sphereVolume(radius))*gravity;
}

} // namespace

template<int Dim>
typename System<Dim>::Vector System<Dim>::bodyForce(std::size_t i) const
{
    return apparentWeight<Dim>(particles_.inverseMass[i], particles_.radius[i],
                               config_.buoyancy ? config_.fluidDensity : 0.0, config_.gravity);
}

template<int Dim>
void System<Dim>::computeForces(double dt)
{
    for (std::size_t i = 0; i < particles_.size(); ++i)
    {
        particles_.force[i] = bodyForce(i);
        particles_.torque[i] = SpinTraits<Dim>::zero();
    }
    addContactForces(dt);
}

template<int Dim>
void System<Dim>::addContactForces(double dt)
{
    ForceContext<Dim> context{particles_, neighbours_, config_.walls, box_,
                              config_.contact.roughnessRatio, dt};
    kernel_->addContactForces(context);
}

template<int Dim>
void System<Dim>::prepareDragKicks(double dt)
{
    // K and the particle masses are fixed over an advance and the kicks
    // last dt or dt/2: their relaxation factors once per advance (and per
    // re-sort) instead of an expm1 per particle and kick. The same
    // expressions as before, so the results are bitwise unchanged.
    const Particles<Dim>& p = particles_;
    const std::size_t n = p.size();
    for (DragKick* kick : {&fullKick_, &halfKick_})
    {
        kick->kickTime = kick == &fullKick_ ? dt : 0.5*dt;
        kick->relaxed.resize(n);
        kick->relaxedOverRate.resize(n);
        for (std::size_t i = 0; i < n; ++i)
        {
            const double rate = p.dragCoefficient[i]*p.inverseMass[i]; // 1 / response time
            const double relaxed = rate > 0.0 ? -std::expm1(-rate*kick->kickTime) : 0.0;
            kick->relaxed[i] = relaxed;
            kick->relaxedOverRate[i] = rate > 0.0 ? relaxed/rate : 0.0;
        }
    }
}

template<int Dim>
double System<Dim>::kickDrift(double kickTime, double driftTime, bool resetForces)
{
    // One pass per step over the particles (memory traffic dominates
    // outside the contact loop): kick, drift, the skin check, and the
    // reset of the forces to the body force for the next evaluation.
    Particles<Dim>& p = particles_;
    const std::size_t n = p.size();
    const bool fluid = p.hasFluidForces();
    const bool periodic = box_.anyPeriodic();
    // Settings in locals: stores into the particle arrays could alias the
    // members and would force reloads every iteration.
    const bool rotation = config_.rotation;
    const Vector gravity = config_.gravity;
    const double fluidDensity = config_.buoyancy ? config_.fluidDensity : 0.0;
    const Vector* reference = neighbours_.referencePosition.data();
    // The relaxation factors of this kick length (prepareDragKicks)
    const DragKick& kick = kickTime == fullKick_.kickTime ? fullKick_ : halfKick_;
    if (fluid && (kick.kickTime != kickTime || kick.relaxed.size() != n))
        throw std::logic_error("kickDrift: drag kicks not prepared for this step");
    const double* relaxedOf = kick.relaxed.data();
    const double* relaxedOverRateOf = kick.relaxedOverRate.data();
    double moved2 = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double inverseMass = p.inverseMass[i];
        if (fluid && p.dragCoefficient[i] > 0.0)
        {
            // Exact solution of dv/dt = a + rate (u_f - v) over the kick,
            // rate = K/m: v += a (1 - exp(-rate t))/rate + (u_f - v)(1 -
            // exp(-rate t)); the held external fluid force is added here,
            // not stored.
            const Vector acceleration = (p.force[i] + p.externalForce[i])*inverseMass;
            const double relaxed = relaxedOf[i];
            const Vector dv = acceleration*relaxedOverRateOf[i]
                            + (p.fluidVelocity[i] - p.velocity[i])*relaxed;
            p.dragImpulse[i] += (dv - acceleration*kickTime)/inverseMass;
            p.velocity[i] += dv;
        }
        else if (fluid)
        {
            p.velocity[i] += (p.force[i] + p.externalForce[i])*(inverseMass*kickTime);
        }
        else
        {
            p.velocity[i] += p.force[i]*(inverseMass*kickTime);
        }
        if (rotation) p.angularVelocity[i] += p.torque[i]*(p.inverseInertia[i]*kickTime);
        if (driftTime > 0.0)
        {
            p.position[i] += p.velocity[i]*driftTime;
            Vector moved = p.position[i] - reference[i];
            if (periodic) moved = box_.minimumImage(moved);
            moved2 = std::max(moved2, moved.squaredNorm());
        }
        if (resetForces)
        {
            p.force[i] = apparentWeight<Dim>(inverseMass, p.radius[i], fluidDensity, gravity);
            p.torque[i] = SpinTraits<Dim>::zero();
        }
    }
    return moved2;
}

template<int Dim>
TimeStepLimit System<Dim>::criticalTimeStep() const
{
    const std::size_t n = particles_.size();
    if (n == 0) return {std::numeric_limits<double>::infinity(), "no particles"};
    std::size_t lightest = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (particles_.inverseMass[i] > particles_.inverseMass[lightest]) lightest = i;
    return dem::criticalTimeStep(config_.contact, config_.timeStepGuard, config_.fluidViscosity,
                                 1.0/particles_.inverseMass[lightest], particles_.radius[lightest]);
}

template<int Dim>
void System<Dim>::advance(double dtFluid, int nSubsteps)
{
    if (!(dtFluid > 0.0) || nSubsteps < 1)
        throw std::invalid_argument("advance: need dtFluid > 0 and nSubsteps >= 1");
    const double dt = dtFluid/nSubsteps;
    const TimeStepLimit limit = criticalTimeStep();
    if (dt > limit.criticalStep) throw UnstableTimeStep(dt, limit);
    if (particles_.hasFluidForces())
        std::fill(particles_.dragImpulse.begin(), particles_.dragImpulse.end(), Vector::Zero());
    if (!listValid_) rebuild();
    const bool fluid = particles_.hasFluidForces();
    if (fluid) prepareDragKicks(dt);
    if (!forcesValid_)
    {
        computeForces(0.0); // evaluate only: the history must not advance
        forcesValid_ = true;
    }
    // Velocity Verlet with the closing half kick of one step merged into
    // the opening half kick of the next; velocities are synchronised with
    // positions again when advance returns.
    const double rebuildDistance2 = 0.25*skin()*skin();
    double moved2 = kickDrift(0.5*dt, dt, true);
    for (int s = 0; s < nSubsteps; ++s)
    {
        // The rebuild re-sorts the body forces set by kickDrift with the rest.
        if (moved2 > rebuildDistance2)
        {
            rebuild();
            if (fluid) prepareDragKicks(dt); // re-sorted
        }
        addContactForces(dt);
        time_ += dt;
        if (s + 1 < nSubsteps) moved2 = kickDrift(dt, dt, true);
        else kickDrift(0.5*dt, 0.0, false);
    }
    dragTime_ = dtFluid;
    for (Vector& x : particles_.position) box_.wrap(x);
}

template class System<2>;
template class System<3>;

} // namespace slurry::dem
