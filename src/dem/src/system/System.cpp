// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: particle bookkeeping and time integration of the
// System (restart and diagnostics live in SystemState.cpp, the domain
// decomposition's ghosts and migration in SystemDecomposition.cpp).

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace slurry::dem {

template <int Dim>
System<Dim>::System(const SystemConfig<Dim>& config)
    : config_(config), kernel_(makeForceKernel<Dim>(config.contact, config.fluidViscosity))
{
    box_.lower = config.boxLower;
    box_.upper = config.boxUpper;
    box_.periodic = config.periodic;
    for (int a = 0; a < Dim; ++a)
        if (box_.periodic[a] && !(box_.upper[a] > box_.lower[a]))
            throw std::invalid_argument("SystemConfig: a periodic axis needs boxUpper > boxLower");
}

template <int Dim>
System<Dim>::~System() = default;
template <int Dim>
System<Dim>::System(System&&) noexcept = default;
template <int Dim>
System<Dim>& System<Dim>::operator=(System&&) noexcept = default;

template <int Dim>
Index System<Dim>::addParticle(ParticleId id, const Vector& position, const Vector& velocity,
                               double radius, double apparentRadius, double density)
{
    if (!(radius > 0.0) || !(density > 0.0))
        throw std::invalid_argument("addParticle: radius and density must be > 0");
    if (apparentRadius < radius) apparentRadius = radius;
    const double mass = density * sphereVolume(radius);
    Particles<Dim>& p = particles_;
    const Index i = insertOwned();
    p.id[i] = id;
    p.radius[i] = radius;
    p.apparentRadius[i] = apparentRadius;
    p.inverseMass[i] = 1.0 / mass;
    p.inverseInertia[i] = 1.0 / sphereInertia(mass, radius);
    Vector x = position;
    box_.wrap(x);
    p.position[i] = x;
    p.velocity[i] = velocity;
    listValid_ = false;
    forcesValid_ = false;
    return i;
}

template <int Dim>
Index System<Dim>::insertOwned()
{
    // A zero entry at the end of every array, moved in front of the ghosts
    Particles<Dim>& p = particles_;
    const std::size_t at = size();
    p.forEachArray([&](auto& array) {
        array.emplace_back();
        std::rotate(array.begin() + at, array.end() - 1, array.end());
    });
    p.angularVelocity[at] = SpinTraits<Dim>::zero();
    clearForces(at);
    for (Index& current : listToCurrent_)
        if (current != NeighbourList<Dim>::invalidIndex && current >= at) ++current;
    return Index(at);
}

template <int Dim>
void System<Dim>::clearForces(std::size_t k)
{
    Particles<Dim>& p = particles_;
    p.force[k] = Vector::Zero();
    p.torque[k] = SpinTraits<Dim>::zero();
    if (p.hasFluidForces()) {
        p.dragCoefficient[k] = 0.0;
        p.fluidVelocity[k] = Vector::Zero();
        p.externalForce[k] = Vector::Zero();
        p.dragImpulse[k] = Vector::Zero();
    }
}

template <int Dim>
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

template <int Dim>
std::size_t System<Dim>::removeParticles(const std::vector<std::size_t>& indices)
{
    std::vector<char> remove(particles_.size(), 0);
    std::size_t count = 0;
    for (std::size_t i : indices) {
        if (i >= size())
            throw std::out_of_range("removeParticles: index " + std::to_string(i) +
                                    " >= particle count " + std::to_string(size()));
        if (!remove[i]) {
            remove[i] = 1;
            ++count;
        }
    }
    if (count > 0) eraseMarked(remove);
    return count;
}

template <int Dim>
std::size_t System<Dim>::handOverParticles(const std::vector<std::size_t>& indices)
{
    const bool forcesWereValid = forcesValid_;
    const std::size_t count = removeParticles(indices);
    forcesValid_ = forcesWereValid;
    return count;
}

template <int Dim>
std::size_t System<Dim>::removeParticlesById(const std::vector<ParticleId>& ids)
{
    std::vector<ParticleId> wanted(ids);
    std::sort(wanted.begin(), wanted.end());
    std::vector<std::size_t> indices;
    for (std::size_t i = 0; i < size(); ++i)
        if (std::binary_search(wanted.begin(), wanted.end(), particles_.id[i]))
            indices.push_back(i);
    return removeParticles(indices);
}

template <int Dim>
std::size_t System<Dim>::indexOf(ParticleId id) const
{
    const auto end = particles_.id.begin() + std::ptrdiff_t(size());
    return std::size_t(std::find(particles_.id.begin(), end, id) - particles_.id.begin());
}

template <int Dim>
void System<Dim>::setVelocity(std::size_t i, const Vector& velocity)
{
    if (i >= size()) throw std::out_of_range("setVelocity: bad index");
    particles_.velocity[i] = velocity;
}

template <int Dim>
void System<Dim>::setAngularVelocity(std::size_t i, const Spin<Dim>& omega)
{
    if (i >= size()) throw std::out_of_range("setAngularVelocity: bad index");
    particles_.angularVelocity[i] = omega;
}

template <int Dim>
void System<Dim>::setPosition(std::size_t i, const Vector& position)
{
    if (i >= size()) throw std::out_of_range("setPosition: bad index");
    Vector x = position;
    box_.wrap(x);
    particles_.position[i] = x;
    listValid_ = false;
    forcesValid_ = false;
}

template <int Dim>
double System<Dim>::displace(std::size_t i, const Vector& dx, const Vector& dv)
{
    if (i >= size()) throw std::out_of_range("displace: bad index");
    const Vector start = particles_.position[i];
    Vector x = start + dx;
    // Walls see positions wrapped (particles drift past periodic seams
    // unwrapped between list builds), so does the check
    Vector from = start;
    box_.wrap(from);
    Vector to = from + dx;
    const double a = particles_.radius[i];
    auto holdAt = [&](const Wall<Dim>& wall) {
        const Vector q = closestPoint(wall, from);
        const Vector d = from - q;
        const double s = d.norm();
        if (!(s > 0.0)) return;
        const Vector n = d / s; // from the wall towards the particle
        const double floor = std::min(s, a);
        const double after = (to - q).dot(n);
        if (after < floor) to += (floor - after) * n;
    };
    const std::vector<Wall<Dim>>& walls = config_.walls;
    if (!walls.empty()) {
        const bool far = dx.squaredNorm() > 0.25 * listSkin_ * listSkin_;
        const auto& owner = neighbours_.wallParticle;
        if (far || !listValid_) {
            for (const Wall<Dim>& w : walls) holdAt(w);
        } else {
            // The particle's pairs, grouped by particle in index order
            const auto range = std::equal_range(owner.begin(), owner.end(), Index(i));
            for (auto k = range.first; k != range.second; ++k)
                holdAt(walls[neighbours_.wallIndex[std::size_t(k - owner.begin())]]);
        }
    }
    const double cut = (to - (from + dx)).norm();
    if (cut > 0.0) x = start + (to - from);
    box_.wrap(x);
    particles_.position[i] = x;
    particles_.velocity[i] += dv;
    forcesValid_ = false;
    // Beyond half the skin of the last build from its place then (or
    // wrapped through a periodic side) the list might miss a pair: rebuild.
    // The build's skin, kept: skin() scans every particle, and displace is
    // called for every particle (pressureCoupling implicit)
    const auto& ref = neighbours_.referencePosition;
    if (listValid_ &&
        (i >= ref.size() || (x - ref[i]).squaredNorm() > 0.25 * listSkin_ * listSkin_))
        listValid_ = false;
    return cut;
}

template <int Dim>
void System<Dim>::ensureFluidArrays()
{
    if (particles_.hasFluidForces() || particles_.size() == 0) return;
    const std::size_t n = particles_.size();
    particles_.dragCoefficient.assign(n, 0.0);
    particles_.fluidVelocity.assign(n, Vector::Zero());
    particles_.externalForce.assign(n, Vector::Zero());
    particles_.dragImpulse.assign(n, Vector::Zero());
}

template <int Dim>
void System<Dim>::setFluidForce(std::size_t i, double dragCoefficient, const Vector& fluidVelocity,
                                const Vector& externalForce)
{
    if (i >= size()) throw std::out_of_range("setFluidForce: bad index");
    if (!(dragCoefficient >= 0.0))
        throw std::invalid_argument("setFluidForce: drag coefficient must be >= 0");
    ensureFluidArrays();
    particles_.dragCoefficient[i] = dragCoefficient;
    particles_.fluidVelocity[i] = fluidVelocity;
    particles_.externalForce[i] = externalForce;
}

template <int Dim>
typename System<Dim>::Vector System<Dim>::averageDragForce(std::size_t i) const
{
    if (i >= size()) throw std::out_of_range("averageDragForce: bad index");
    if (!particles_.hasFluidForces() || dragTime_ == 0.0) return Vector::Zero();
    return particles_.dragImpulse[i] / dragTime_;
}

template <int Dim>
double System<Dim>::skin() const
{
    if (config_.skin > 0.0) return config_.skin;
    if (flightSkin_ > 0.0) return flightSkin_;
    return automaticSkin();
}

template <int Dim>
double System<Dim>::automaticSkin() const
{
    double largest = 0.0, largestReach = 0.0;
    for (double r : particles_.apparentRadius) largest = std::max(largest, r);
    for (double r : reachRadius()) largestReach = std::max(largestReach, r);
    // One apparent radius: rebuilds (sort, binning, migration) stay rare,
    // and the active subset keeps the substeps from testing the extra
    // pairs (a quarter radius rebuilt the main job's steady sliding bed
    // 3.7 times per fluid step). A periodic length must hold twice the
    // list's reach: a short one takes less, down to the quarter radius of
    // before
    double skin = largest;
    for (int a = 0; a < Dim; ++a)
        if (box_.periodic[a]) {
            const double room = 0.5 * (box_.upper[a] - box_.lower[a]) - 2.0 * largestReach;
            skin = std::min(skin, std::max(0.999 * room, 0.25 * largest));
        }
    return skin;
}

template <int Dim>
const std::vector<double>& System<Dim>::reachRadius() const
{
    return kernel_->usesApparentRadius() ? particles_.apparentRadius : particles_.radius;
}

template <int Dim>
void System<Dim>::rebuild(bool sort)
{
    Particles<Dim>& p = particles_;
    const std::size_t n = p.size();
    for (Vector& x : p.position) box_.wrap(x);
    const double skinLength = skin();
    double largestReach = 0.0;
    for (double r : reachRadius()) largestReach = std::max(largestReach, r);
    const double reach = 2.0 * largestReach + skinLength;

    NeighbourList<Dim> previous = std::move(neighbours_);
    neighbours_ = NeighbourList<Dim>();
    neighbours_.bin(p.position, box_, reach);

    std::vector<Index> currentToNew(n);
    std::iota(currentToNew.begin(), currentToNew.end(), Index(0));
    if (config_.sortParticles && sort) {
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
    listSkin_ = skinLength;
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
template <int Dim>
Vec<Dim> apparentWeight(double inverseMass, double radius, double fluidDensity,
                        const Vec<Dim>& gravity)
{
    return (1.0 / inverseMass - fluidDensity * sphereVolume(radius)) * gravity;
}

} // namespace

template <int Dim>
typename System<Dim>::Vector System<Dim>::bodyForce(std::size_t i) const
{
    return apparentWeight<Dim>(particles_.inverseMass[i], particles_.radius[i],
                               config_.buoyancy ? config_.fluidDensity : 0.0, config_.gravity);
}

template <int Dim>
void System<Dim>::computeForces(double dt)
{
    for (std::size_t i = 0; i < size(); ++i) {
        particles_.force[i] = bodyForce(i);
        particles_.torque[i] = SpinTraits<Dim>::zero();
    }
    addContactForces(dt);
}

template <int Dim>
void System<Dim>::addContactForces(double dt)
{
    ForceContext<Dim> context{particles_,
                              neighbours_,
                              config_.walls,
                              box_,
                              config_.contact.roughnessRatio,
                              dt,
                              flight_.engaged ? flight_.frozen.data() : nullptr,
                              active_.inUse};
    kernel_->addContactForces(context);
}

template <int Dim>
void System<Dim>::prepareDragKicks(double dt)
{
    // K and the particle masses are fixed over an advance and the kicks
    // last dt or dt/2: their relaxation factors once per advance (and per
    // re-sort) instead of an expm1 per particle and kick. The same
    // expressions as before, so the results are bitwise unchanged.
    const Particles<Dim>& p = particles_;
    const std::size_t n = size(); // ghosts are not integrated
    for (DragKick* kick : {&fullKick_, &halfKick_}) {
        kick->kickTime = kick == &fullKick_ ? dt : 0.5 * dt;
        kick->relaxed.resize(n);
        kick->relaxedOverRate.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double rate = p.dragCoefficient[i] * p.inverseMass[i]; // 1 / response time
            const double relaxed = rate > 0.0 ? -std::expm1(-rate * kick->kickTime) : 0.0;
            kick->relaxed[i] = relaxed;
            kick->relaxedOverRate[i] = rate > 0.0 ? relaxed / rate : 0.0;
        }
    }
}

template <int Dim>
void System<Dim>::prepareBodyForces()
{
    // The expression of bodyForce, evaluated once: bitwise the same forces
    const std::size_t n = size(); // ghosts are not integrated
    bodyForces_.resize(n);
    for (std::size_t i = 0; i < n; ++i) bodyForces_[i] = bodyForce(i);
}

template <int Dim>
double System<Dim>::kickDrift(double kickTime, double driftTime, bool resetForces, double elapsed)
{
    // Two compiled loops: the free-flight checks cost nothing when off
    return flight_.engaged ? kickDriftPass<true>(kickTime, driftTime, resetForces, elapsed)
                           : kickDriftPass<false>(kickTime, driftTime, resetForces, elapsed);
}

template <int Dim>
template <bool Flight>
double System<Dim>::kickDriftPass(double kickTime, double driftTime, bool resetForces,
                                  double elapsed)
{
    // One pass per step over the particles (memory traffic dominates
    // outside the contact loop): kick, drift, the skin check, and the
    // reset of the forces to the body force for the next evaluation.
    Particles<Dim>& p = particles_;
    const std::size_t n = size(); // ghosts are not integrated
    const bool fluid = p.hasFluidForces();
    const bool periodic = box_.anyPeriodic();
    // Settings in locals: stores into the particle arrays could alias the
    // members and would force reloads every iteration.
    const bool rotation = config_.rotation;
    if (resetForces && bodyForces_.size() != n)
        throw std::logic_error("kickDrift: body forces not prepared for this step");
    const Vector* bodyForceOf = bodyForces_.data();
    const Vector* reference = neighbours_.referencePosition.data();
    // The relaxation factors of this kick length (prepareDragKicks)
    const DragKick& kick = kickTime == fullKick_.kickTime ? fullKick_ : halfKick_;
    if (fluid && (kick.kickTime != kickTime || kick.relaxed.size() != n))
        throw std::logic_error("kickDrift: drag kicks not prepared for this step");
    const double* relaxedOf = kick.relaxed.data();
    const double* relaxedOverRateOf = kick.relaxedOverRate.data();
    // Frozen particles (exact free flight) are skipped; the others must
    // stay within their displacement budget while some are frozen
    const char* frozen = flight_.frozen.data();
    const Vector* start = flight_.start.data();
    const Vector* startVelocity = flight_.startVelocity.data();
    const double* budget = flight_.budget.data();
    // The active subset's moves: since its selection
    const bool active = active_.inUse;
    const Vector* activeOffset = active_.offset.data();
    double activeMoved2 = 0.0;
    bool exceeded = false;
    double moved2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        if (Flight && frozen[i]) continue;
        const double inverseMass = p.inverseMass[i];
        if (fluid && p.dragCoefficient[i] > 0.0) {
            // Exact solution of dv/dt = a + rate (u_f - v) over the kick,
            // rate = K/m: v += a (1 - exp(-rate t))/rate + (u_f - v)(1 -
            // exp(-rate t)); the held external fluid force is added here,
            // not stored.
            const Vector acceleration = (p.force[i] + p.externalForce[i]) * inverseMass;
            const double relaxed = relaxedOf[i];
            const Vector dv = acceleration * relaxedOverRateOf[i] +
                              (p.fluidVelocity[i] - p.velocity[i]) * relaxed;
            p.dragImpulse[i] += (dv - acceleration * kickTime) / inverseMass;
            p.velocity[i] += dv;
        } else if (fluid) {
            p.velocity[i] += (p.force[i] + p.externalForce[i]) * (inverseMass * kickTime);
        } else {
            p.velocity[i] += p.force[i] * (inverseMass * kickTime);
        }
        if (rotation) p.angularVelocity[i] += p.torque[i] * (p.inverseInertia[i] * kickTime);
        if (driftTime > 0.0) {
            p.position[i] += p.velocity[i] * driftTime;
            Vector moved = p.position[i] - reference[i];
            if (periodic) moved = box_.minimumImage(moved);
            moved2 = std::max(moved2, moved.squaredNorm());
            if (active)
                activeMoved2 = std::max(activeMoved2, (moved - activeOffset[i]).squaredNorm());
            if constexpr (Flight) {
                const Vector deviation = p.position[i] - start[i] - startVelocity[i] * elapsed;
                exceeded = exceeded || deviation.squaredNorm() > budget[i];
            }
        }
        if (resetForces) {
            p.force[i] = bodyForceOf[i];
            p.torque[i] = SpinTraits<Dim>::zero();
        }
    }
    if (Flight) flight_.budgetExceeded = flight_.budgetExceeded || exceeded;
    active_.moved2 = activeMoved2;
    return moved2;
}

template <int Dim>
TimeStepLimit System<Dim>::criticalTimeStep() const
{
    const std::size_t n = size();
    if (n == 0) return {std::numeric_limits<double>::infinity(), "no particles"};
    std::size_t lightest = 0;
    for (std::size_t i = 1; i < n; ++i)
        if (particles_.inverseMass[i] > particles_.inverseMass[lightest]) lightest = i;
    return dem::criticalTimeStep(config_.contact, config_.timeStepGuard, config_.fluidViscosity,
                                 1.0 / particles_.inverseMass[lightest],
                                 particles_.radius[lightest]);
}

template <int Dim>
void System<Dim>::advance(double dtFluid, int nSubsteps)
{
    if (!(dtFluid > 0.0) || nSubsteps < 1)
        throw std::invalid_argument("advance: need dtFluid > 0 and nSubsteps >= 1");
    const double dt = dtFluid / nSubsteps;
    TimeStepLimit limit = criticalTimeStep();
    if (exchange_) {
        // Every process refuses, or none does
        const double global = exchange_->minimum(limit.criticalStep);
        if (global < limit.criticalStep)
            limit = {global, "contact or lubrication of a particle on another process"};
    }
    if (dt > limit.criticalStep) throw UnstableTimeStep(dt, limit);
    if (particles_.hasFluidForces())
        std::fill(particles_.dragImpulse.begin(), particles_.dragImpulse.end(), Vector::Zero());
    // Exact free flight: the list is rebuilt at every advance (sized to
    // the step's motion with an automatic skin), so it is a function of
    // the state alone and a restarted run continues bitwise
    const bool flight = config_.exactFreeFlight && particles_.hasFluidForces() && nSubsteps > 1;
    if (flight) {
        if (!exchange_) chooseFlightSkin(dtFluid);
        listValid_ = false;
    } else
        flightSkin_ = 0.0; // the usual skin (after an import with free flight on)
    if (exchange_) {
        // As one system: a change anywhere rebuilds (and re-evaluates) all
        if (exchange_->any(!listValid_))
            redistribute();
        else
            refreshGhosts();
        if (exchange_->any(!forcesValid_)) forcesValid_ = false;
    } else if (!listValid_)
        rebuild();
    if (particles_.hasFluidForces()) prepareDragKicks(dt);
    prepareBodyForces();
    // Not with free flight: frozen particles jump to their exact state
    // when released, untracked by kickDrift
    if (!flight) chooseActiveSkin(dt);
    selectActive();
    if (!forcesValid_) {
        computeForces(0.0); // evaluate only: the history must not advance
        forcesValid_ = true;
    }
    if (flight) freezeIsolated(dtFluid, nSubsteps);
    // Velocity Verlet with the closing half kick of one step merged into
    // the opening half kick of the next; velocities are synchronised with
    // positions again when advance returns.
    const double rebuildDistance2 = 0.25 * skin() * skin();
    double moved2 = kickDrift(0.5 * dt, dt, true, dt);
    for (int s = 0; s < nSubsteps; ++s) {
        // The rebuild re-sorts the body forces set by kickDrift with the rest.
        bool rebuildNow = moved2 > rebuildDistance2;
        // Distributed: the decision and the ghosts' states in one round of
        // messages, unless frozen particles may be released first (their
        // exact state must reach the ghosts)
        const bool fused = exchange_ && !flight_.engaged;
        if (fused) {
            ghostStates_.resize(ghosts_);
            rebuildNow = exchange_->anyElseUpdateGhosts(rebuildNow, *this, ghostStates_);
            if (!rebuildNow) applyGhostStates();
        } else if (exchange_)
            rebuildNow = exchange_->any(rebuildNow);
        // Positions are at (s + 1) dt, velocities at (s + 1/2) dt
        if (flight_.engaged && (rebuildNow || flight_.budgetExceeded))
            releaseFrozen((s + 1) * dt, (s + 0.5) * dt, s + 1);
        if (exchange_) {
            if (rebuildNow)
                redistribute();
            else if (!fused)
                refreshGhosts();
        } else if (rebuildNow)
            rebuild();
        // re-sorted (and, distributed, particles arrived with their drag)
        if (rebuildNow && particles_.hasFluidForces()) prepareDragKicks(dt);
        if (rebuildNow) prepareBodyForces();
        if (rebuildNow || (active_.inUse && active_.moved2 > 0.25 * active_.skin * active_.skin))
            selectActive();
        addContactForces(dt);
        time_ += dt;
        if (s + 1 < nSubsteps)
            moved2 = kickDrift(dt, dt, true, (s + 2) * dt);
        else
            kickDrift(0.5 * dt, 0.0, false);
    }
    if (flight_.engaged) releaseFrozen(dtFluid, dtFluid, nSubsteps);
    active_.inUse = false; // outside an advance the loops visit every pair
    active_.skin = 0.0;
    if (flight) {
        flightStatistics_.particleSubsteps += double(size()) * nSubsteps;
        ++flightStatistics_.advances;
    }
    dragTime_ = dtFluid;
    for (Vector& x : particles_.position) box_.wrap(x);
}

template class System<2>;
template class System<3>;

} // namespace slurry::dem
