// SPDX-License-Identifier: GPL-3.0-or-later
// demDropTest: one immersed sphere-wall impact (see ImmersedImpact.hpp).

#include "ImmersedImpact.hpp"

#include "slurryDem/system/System.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slurry::dropTest {

using dem::Vec3;

std::string outcomeName(Outcome outcome)
{
    switch (outcome) {
    case Outcome::rebound:
        return "rebound";
    case Outcome::film:
        return "film";
    case Outcome::captured:
        return "captured";
    }
    return "?";
}

double stokesNumber(const DropTestParameters& p, double speed)
{
    return p.density * p.diameter * speed / (9.0 * p.viscosity);
}

double impactSpeed(const DropTestParameters& p, double stokes)
{
    return 9.0 * p.viscosity * stokes / (p.density * p.diameter);
}

namespace {

dem::SystemConfig<3> impactConfig(const DropTestParameters& p, double speed, bool lubrication)
{
    dem::SystemConfig<3> config;
    config.fluidViscosity = p.viscosity;
    config.contact.normalModel = p.normalModel;
    config.contact.youngModulus = p.youngModulus;
    config.contact.poissonRatio = p.poissonRatio;
    config.contact.normalStiffness = p.normalStiffness;
    config.contact.restitution = p.restitution;
    config.contact.tangentialModel = dem::TangentialModel::frictionless;
    config.contact.lubrication = lubrication;
    config.contact.roughnessRatio = p.roughnessRatio;
    config.contact.elastohydrodynamicGap = p.elastohydrodynamicGap;
    config.contact.maximumImpactSpeed = speed; // Hertz contact time for the guard
    config.rotation = false;                   // head-on: nothing to turn
    config.walls.push_back(dem::Wall<3>::plane(Vec3::Zero(), Vec3::UnitY()));
    return config;
}

} // namespace

ImpactResult simulateImpact(const DropTestParameters& p, double speed, bool lubrication)
{
    const dem::SystemConfig<3> config = impactConfig(p, speed, lubrication);
    dem::System<3> system(config);
    const double a = 0.5 * p.diameter;
    const double reach = p.apparentRadiusRatio * a; // centre height where the squeeze starts
    const double start = reach + 1.0e-3 * a;
    system.addParticle(1, Vec3(0.0, start, 0.0), Vec3(0.0, -speed, 0.0), a, reach, p.density);
    const double dt = p.timeStepFraction * system.criticalTimeStep().criticalStep;

    // Off-contact squeeze motion, for the film and captured verdicts
    const dem::ApparentRadiusLubrication squeeze =
        dem::makeLubrication(config.contact, p.viscosity);
    const double rate = 6.0 * dem::pi * p.viscosity * a * a / system.particleMass(0); // c/m [1/s]
    const double roughGap = p.roughnessRatio * a, reachGap = reach - a;

    ImpactResult result;
    bool inContact = false, touched = false;
    const long maxSteps = 20000000;
    for (result.steps = 1; result.steps <= maxSteps; ++result.steps) {
        system.advance(dt, 1);
        const double gap = system.positions()[0].y() - a, v = system.velocities()[0].y();
        if (gap < 0.0) {
            if (!inContact) ++result.contacts;
            inContact = touched = true;
            result.maximumOverlap = std::max(result.maximumOverlap, -gap / a);
            // Overdamped by the squeeze held at h_min: the overlap relaxes
            // ever more slowly and the sphere never leaves (Hertz force -> 0).
            const bool creeping =
                v >= 0.0 && v < 1.0e-6 * speed && -gap / a < 0.01 * result.maximumOverlap;
            if (creeping) {
                result.outcome = Outcome::captured;
                return result;
            }
            continue;
        }
        inContact = false;
        if (v > 0.0 && gap + a > start) {
            result.restitution = v / speed;
            return result;
        }
        if (!lubrication) continue;
        // Speed the squeeze takes away on the way out to the reach, or on
        // the way in down to contact (h_min at the present speed).
        const double minGap = squeeze.minimumGap(roughGap, std::abs(v), a);
        const double lossToReach = rate * (std::max(0.0, minGap - gap) / minGap +
                                           std::log(reachGap / std::max(gap, minGap)));
        const double lossToTouch =
            gap > minGap ? rate * (std::log(gap / minGap) + 1.0) : rate * gap / minGap;
        const bool stopsBeforeReach = v > 0.0 && v <= lossToReach;
        const bool stopsBeforeTouch = v < 0.0 && gap < reachGap && -v <= lossToTouch;
        if (stopsBeforeReach || stopsBeforeTouch) {
            result.outcome = touched ? Outcome::captured : Outcome::film;
            return result;
        }
    }
    throw std::runtime_error("impact at St " + std::to_string(stokesNumber(p, speed)) +
                             " has not ended after " + std::to_string(maxSteps) + " steps");
}

} // namespace slurry::dropTest
