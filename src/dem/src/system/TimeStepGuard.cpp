// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the time-step guard (see TimeStepGuard.hpp).

#include "slurryDem/system/TimeStepGuard.hpp"

#include <limits>
#include <sstream>

namespace slurry::dem {

namespace {

std::string describe(double requested, const TimeStepLimit& limit)
{
    std::ostringstream message;
    message << "DEM time step " << requested << " s exceeds the critical step "
            << limit.criticalStep << " s set by " << limit.mechanism << "; use at least "
            << static_cast<long long>(requested / limit.criticalStep) + 1 << " times more substeps";
    return message.str();
}

} // namespace

UnstableTimeStep::UnstableTimeStep(double requestedStep, const TimeStepLimit& limit)
    : std::runtime_error(describe(requestedStep, limit)), requested_(requestedStep), limit_(limit)
{}

TimeStepLimit criticalTimeStep(const ContactSettings& contact, const TimeStepGuardSettings& guard,
                               double viscosity, double smallestMass, double smallestRadius)
{
    const double pairMass = 0.5 * smallestMass;
    const double pairRadius = 0.5 * smallestRadius;
    TimeStepLimit limit;
    if (contact.normalModel == NormalModel::hertz) {
        const double tc = makeHertzNormal(contact).collisionTime(pairMass, pairRadius,
                                                                 contact.maximumImpactSpeed);
        limit = {tc / guard.stepsPerCollision, "Hertz contact"};
    } else {
        const double tc = makeLinearNormal(contact).collisionTime(pairMass);
        limit = {tc / guard.stepsPerCollision, "linear contact"};
    }
    if (contact.lubrication) {
        // Against a wall: mass m, radius a; between two grains: m/2 and the
        // reduced radius a/2 (a with lubricationRadius grain), the same gap.
        const double gap = contact.roughnessRatio * smallestRadius;
        const double damping = 6.0 * pi * viscosity * smallestRadius * smallestRadius / gap;
        const double lubricationStep = guard.dampingStepFraction * 2.0 * smallestMass / damping;
        if (lubricationStep < limit.criticalStep)
            limit = {lubricationStep, "lubrication damping at the roughness gap"};
        const double pairLubricationRadius =
            contact.lubricationRadius == LubricationRadius::grain ? smallestRadius : pairRadius;
        const double pairDamping =
            6.0 * pi * viscosity * pairLubricationRadius * pairLubricationRadius / gap;
        const double pairStep = guard.dampingStepFraction * 2.0 * pairMass / pairDamping;
        if (pairStep < limit.criticalStep)
            limit = {pairStep, "pair lubrication damping at the roughness gap"};
    }
    return limit;
}

} // namespace slurry::dem
