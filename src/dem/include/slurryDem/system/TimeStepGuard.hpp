// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the time-step guard.
//
// Policy: an unstable request is REFUSED (UnstableTimeStep is thrown by
// System::advance before anything moves); it is never silently subdivided.
// Limits, for the smallest particle of the system (mass m, radius a),
// paired with an equal one (m* = m/2, R* = a/2) or a wall:
//  - contact: dt <= t_c / stepsPerCollision, t_c the collision time of
//    the linear law, or of the Hertz law at maximumImpactSpeed;
//  - lubrication: the squeeze force is a dashpot c = 6 pi mu a_eff^2 / h
//    that an explicit step integrates stably only for dt < 2 m*/c; at the
//    roughness gap against a wall (the stiffest case) that is
//    dt <= dampingStepFraction * 2 m / (6 pi mu a^2 / h_rough).
// Fluid drag is integrated exactly (exponential relaxation): no limit.

#pragma once

#include "slurryDem/contact/ContactSettings.hpp"

#include <stdexcept>
#include <string>

namespace slurry::dem {

struct TimeStepGuardSettings
{
    double stepsPerCollision = 10.0;  // DEM practice: 10 to 50
    double dampingStepFraction = 0.5; // of the 2 m/c stability bound
};

struct TimeStepLimit
{
    double criticalStep;   // [s]
    std::string mechanism; // "linear contact", "Hertz contact", "lubrication"
};

class UnstableTimeStep : public std::runtime_error
{
public:
    UnstableTimeStep(double requestedStep, const TimeStepLimit& limit);
    double requestedStep() const { return requested_; }
    double criticalStep() const { return limit_.criticalStep; }
    const std::string& mechanism() const { return limit_.mechanism; }

private:
    double requested_;
    TimeStepLimit limit_;
};

// Smallest of the contact and lubrication limits (see the policy above).
TimeStepLimit criticalTimeStep(const ContactSettings& contact, const TimeStepGuardSettings& guard,
                               double viscosity, double smallestMass, double smallestRadius);

} // namespace slurry::dem
