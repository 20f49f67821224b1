// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: exact free flight (SystemConfig::exactFreeFlight).
//
// At the start of an advance every owned particle gets the reach bound s_i
// of its contact-free motion over the fluid step (FreeFlight.hpp). It is
// frozen (advanced in closed form, skipping the substeps) only if all of
// these hold, so that no contact, wall or neighbour-list event can involve
// it before the advance ends:
//  - moved_i + s_i < skin/2 (moved_i: its move since the list was built),
//    so the Verlet guarantee covers every pair that is not listed;
//  - each listed wall is farther than reach_i + s_i;
//  - each listed neighbour j is farther than reach_i + reach_j + the pair's
//    bound: for two frozen particles T max |v_i - v_j| over the corners of
//    their velocity segments (their relative motion); for an active owned
//    j, T max(|v0_i - v0_j|, |v_i(T) - v0_j|) (i's motion relative to j's
//    straight path) plus b_j, the budget j may deviate from its straight
//    path x0_j + v0_j t (checked every substep); for a ghost, s_i + skin/2 +
//    moved_j (the global Verlet criterion holds it).
// The test is repeated until no particle changes (the frozen set shrinks).
// If an active particle leaves its budget, or the list must be rebuilt,
// the frozen particles are released: put in their exact state at that
// substep and integrated by substeps for the rest of the advance.

#include "slurryDem/system/FreeFlight.hpp"

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <cmath>

namespace slurry::dem {

namespace {

template <int Dim>
FreeFlight<Dim> flightOf(const Particles<Dim>& p, std::size_t i, const Vec<Dim>& bodyForce)
{
    FreeFlight<Dim> f;
    f.x0 = p.position[i];
    f.v0 = p.velocity[i];
    f.fluidVelocity = p.fluidVelocity[i];
    f.acceleration = (bodyForce + p.externalForce[i]) * p.inverseMass[i];
    f.rate = p.dragCoefficient[i] * p.inverseMass[i];
    return f;
}

// The contact-free velocity at t and the reach bound t max(|v0|, |v(t)|)
template <int Dim>
double contactFreeReach(const FreeFlight<Dim>& f, double t, Vec<Dim>& vEnd)
{
    vEnd = f.velocity(FlightFactors(f.rate, t));
    return t * std::max(f.v0.norm(), vEnd.norm());
}

// An active particle's budget of deviation from its straight path: the
// contact-free deviation with room for what contacts add, and a floor
constexpr double budgetFactor = 1.25;
constexpr double budgetFloor = 0.02; // of the reach radius
// Relative slack on every comparison (rounding, not physics)
constexpr double slack = 1e-6;

} // namespace

template <int Dim>
double System<Dim>::flightReach(std::size_t i, double t) const
{
    Vector vEnd;
    return contactFreeReach(flightOf(particles_, i, bodyForce(i)), t, vEnd);
}

template <int Dim>
void System<Dim>::chooseFlightSkin(double dtFluid)
{
    // An automatic skin: twice (with 10 % room) the reach most particles
    // make in one step, within [a quarter of, one] apparent radius.
    flightSkin_ = 0.0;
    if (config_.skin > 0.0 || size() == 0) return;
    const std::size_t n = size();
    std::vector<double> reach(n);
    for (std::size_t i = 0; i < n; ++i) reach[i] = flightReach(i, dtFluid);
    const auto typical = reach.begin() + std::ptrdiff_t(std::min(n - 1, (95 * n) / 100));
    std::nth_element(reach.begin(), typical, reach.end());
    double largest = 0.0;
    for (double r : particles_.apparentRadius) largest = std::max(largest, r);
    flightSkin_ = std::clamp(2.2 * *typical, 0.25 * largest, largest);
}

template <int Dim>
void System<Dim>::freezeIsolated(double dtFluid, int nSubsteps)
{
    Particles<Dim>& p = particles_;
    Flight& fl = flight_;
    const std::size_t n = size(), total = p.size();
    fl.engaged = false;
    fl.budgetExceeded = false;
    fl.frozenCount = 0;
    fl.frozen.assign(total, 0);
    if (n == 0) return;
    const double t = dtFluid, halfSkin = 0.5 * skin();
    const std::vector<double>& reachRadius = this->reachRadius();
    const std::vector<Vector>& x = p.position;
    const std::vector<Vector>& ref = neighbours_.referencePosition;
    auto movedSince = [&](std::size_t i) { return box_.minimumImage(x[i] - ref[i]).norm(); };

    std::vector<double> reach(n);
    std::vector<Vector> vEnd(n);
    fl.budget.resize(n);
    std::vector<double> budget(n);
    for (std::size_t i = 0; i < n; ++i) {
        const FreeFlight<Dim> f = flightOf(p, i, bodyForces_[i]);
        reach[i] = contactFreeReach(f, t, vEnd[i]);
        // |x(t) - x0 - v0 t| <= t |v(T) - v0| without contacts
        budget[i] = budgetFactor * t * (vEnd[i] - f.v0).norm() + budgetFloor * reachRadius[i];
        fl.budget[i] = budget[i] * budget[i];
        fl.frozen[i] = movedSince(i) + reach[i] < halfSkin * (1.0 - slack);
    }
    // Listed walls (those not listed are beyond the skin)
    const std::size_t wallPairs = neighbours_.wallParticle.size();
    for (std::size_t k = 0; k < wallPairs; ++k) {
        const Index i = neighbours_.wallParticle[k];
        if (!fl.frozen[i]) continue;
        Vector xi = x[i];
        box_.wrap(xi);
        const Vector q = closestPoint(config_.walls[neighbours_.wallIndex[k]], xi);
        if ((xi - q).norm() - reachRadius[i] <= reach[i] + slack * reachRadius[i]) fl.frozen[i] = 0;
    }
    // Listed neighbours, until no particle changes
    std::vector<double> ghostBound(total - n);
    for (std::size_t g = n; g < total; ++g) ghostBound[g - n] = halfSkin + movedSince(g);
    const Vector* v = p.velocity.data();
    for (bool changed = true; changed;) {
        changed = false;
        for (std::size_t i = 0; i < n; ++i) {
            for (Index k = neighbours_.pairStart[i]; k < neighbours_.pairStart[i + 1]; ++k) {
                const Index j = neighbours_.pairPartner[k];
                const bool owned = j < n;
                const bool frozenI = fl.frozen[i], frozenJ = owned && fl.frozen[j];
                if (!frozenI && !frozenJ) continue;
                const double reachSum = reachRadius[i] + reachRadius[j];
                const double gap = box_.minimumImage(x[i] - x[j]).norm() - reachSum * (1.0 + slack);
                double bound;
                if (frozenI && frozenJ)
                    bound = t * std::sqrt(std::max({(v[i] - v[j]).squaredNorm(),
                                                    (v[i] - vEnd[j]).squaredNorm(),
                                                    (vEnd[i] - v[j]).squaredNorm(),
                                                    (vEnd[i] - vEnd[j]).squaredNorm()}));
                else if (frozenI && owned)
                    bound = t * std::sqrt(std::max((v[i] - v[j]).squaredNorm(),
                                                   (vEnd[i] - v[j]).squaredNorm())) +
                            budget[j];
                else if (frozenI)
                    bound = reach[i] + ghostBound[j - n];
                else
                    bound = t * std::sqrt(std::max((v[j] - v[i]).squaredNorm(),
                                                   (vEnd[j] - v[i]).squaredNorm())) +
                            budget[i];
                if (gap > bound) continue;
                fl.frozen[i] = 0;
                if (owned) fl.frozen[j] = 0;
                changed = true;
            }
        }
    }
    for (std::size_t i = 0; i < n; ++i) fl.frozenCount += fl.frozen[i];
    fl.engaged = fl.frozenCount > 0;
    if (fl.engaged) {
        fl.start.assign(x.begin(), x.begin() + std::ptrdiff_t(n));
        fl.startVelocity.assign(v, v + n);
    }
    fl.substeps = nSubsteps;
}

template <int Dim>
void System<Dim>::releaseFrozen(double positionTime, double velocityTime, int substepsSkipped)
{
    Particles<Dim>& p = particles_;
    Flight& fl = flight_;
    const std::size_t n = size();
    for (std::size_t i = 0; i < n; ++i) {
        if (!fl.frozen[i]) continue;
        const FreeFlight<Dim> f = flightOf(p, i, bodyForces_[i]);
        const Vector velocity = f.velocity(FlightFactors(f.rate, velocityTime));
        // The drag impulse up to the velocities' time, as the kicks sum it
        p.dragImpulse[i] = (velocity - f.v0 - f.acceleration * velocityTime) / p.inverseMass[i];
        p.position[i] = f.position(FlightFactors(f.rate, positionTime));
        p.velocity[i] = velocity;
        p.force[i] = bodyForces_[i];
        p.torque[i] = SpinTraits<Dim>::zero();
        fl.frozen[i] = 0;
    }
    flightStatistics_.frozenSubsteps += double(fl.frozenCount) * substepsSkipped;
    if (fl.substeps > substepsSkipped) {
        ++flightStatistics_.earlyReleases;
        if (!fl.budgetExceeded) ++flightStatistics_.releasesForRebuild;
        flightStatistics_.releasedAtSubstep += substepsSkipped;
    }
    fl.engaged = false;
    fl.budgetExceeded = false;
    fl.frozenCount = 0;
}

#define SLURRY_FREE_FLIGHT_MEMBERS(D)                                                              \
    template double System<D>::flightReach(std::size_t, double) const;                             \
    template void System<D>::chooseFlightSkin(double);                                             \
    template void System<D>::freezeIsolated(double, int);                                          \
    template void System<D>::releaseFrozen(double, double, int);
SLURRY_FREE_FLIGHT_MEMBERS(2)
SLURRY_FREE_FLIGHT_MEMBERS(3)
#undef SLURRY_FREE_FLIGHT_MEMBERS

} // namespace slurry::dem
