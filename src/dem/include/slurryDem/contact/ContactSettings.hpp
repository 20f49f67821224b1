// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: contact parameters in physical terms.
//
// A user speaks in restitution, stiffness or collision time, friction
// coefficient, Young's modulus and Poisson ratio (as MercuryDPM's setters
// do); the dashpot constants are derived here, never typed in.

#pragma once

#include "slurryDem/contact/Lubrication.hpp"
#include "slurryDem/contact/NormalForce.hpp"

namespace slurry::dem {

enum class NormalModel { linear, hertz };
enum class TangentialModel { frictionless, coulombSpring };

struct ContactSettings
{
    NormalModel normalModel = NormalModel::linear;
    // Dry normal coefficient of restitution, in (0, 1].
    double restitution = 0.9;
    // Linear law: normal spring stiffness k_n [N/m]; see
    // linearStiffnessFromCollisionTime to give a collision time instead.
    double normalStiffness = 1.0e4;
    // Linear law: k_t / k_n (2/7 makes tangential and normal periods match).
    double tangentialStiffnessRatio = 2.0 / 7.0;
    // Hertz law (and the elastohydrodynamic gap): quartz-like sand.
    double youngModulus = 7.0e10; // [Pa]
    double poissonRatio = 0.25;

    TangentialModel tangentialModel = TangentialModel::coulombSpring;
    double frictionCoefficient = 0.5;

    // The reference's lubrication contact model (needs fluid viscosity).
    bool lubrication = false;
    // Roughness gap as a fraction of the particle radius (mean radius of a
    // pair): the smallest gap the squeeze force is evaluated at.
    double roughnessRatio = 1.0e-3;
    // Use the elastohydrodynamic film thickness as h_min when it is larger.
    bool elastohydrodynamicGap = true;

    // Hertz collision time shortens with impact speed: the time-step guard
    // uses this largest expected relative normal speed [m/s].
    double maximumImpactSpeed = 1.0;
};

// E* = E / (2 (1 - nu^2)): two bodies (or a body and a wall) of this material.
double effectiveModulus(const ContactSettings& settings);

// G* = E / (4 (2 - nu)(1 + nu)).
double effectiveShearModulus(const ContactSettings& settings);

LinearNormal makeLinearNormal(const ContactSettings& settings);
HertzNormal makeHertzNormal(const ContactSettings& settings);
ApparentRadiusLubrication makeLubrication(const ContactSettings& settings, double viscosity);

// Linear stiffness giving collision time t_c at restitution e for a pair of
// effective mass m*: k = m* (pi^2 + ln^2 e) / t_c^2.
double linearStiffnessFromCollisionTime(double collisionTime, double restitution,
                                        double effectiveMass);

} // namespace slurry::dem
