// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: contact parameters in physical terms.
//
// A user speaks in restitution, stiffness or collision time, friction
// coefficient, Young's modulus and Poisson ratio (as MercuryDPM's setters
// do); the dashpot constants are derived here, never typed in.

#pragma once

#include "slurryDem/contact/ContactSchema.hpp"
#include "slurryDem/contact/Lubrication.hpp"
#include "slurryDem/contact/NormalForce.hpp"

namespace slurry::dem {

enum class NormalModel { linear, hertz };
enum class TangentialModel { frictionless, coulombSpring };
enum class LubricationRadius { reduced, grain };

struct ContactSettings
{
    NormalModel normalModel = NormalModel(int(contactDefault("normalModel")));
    // Dry normal coefficient of restitution, in (0, 1].
    double restitution = contactDefault("restitution");
    // Linear law: normal spring stiffness k_n [N/m]; see
    // linearStiffnessFromCollisionTime to give a collision time instead.
    double normalStiffness = contactDefault("normalStiffness");
    // Linear law: k_t / k_n (2/7 makes tangential and normal periods match).
    double tangentialStiffnessRatio = contactDefault("tangentialStiffnessRatio");
    // Hertz law (and the elastohydrodynamic gap): quartz-like sand.
    double youngModulus = contactDefault("youngModulus"); // [Pa]
    double poissonRatio = contactDefault("poissonRatio");

    TangentialModel tangentialModel = TangentialModel(int(contactDefault("tangentialModel")));
    double frictionCoefficient = contactDefault("frictionCoefficient");

    // The reference's lubrication contact model (needs fluid viscosity).
    bool lubrication = contactDefault("lubrication") != 0.0;
    // Radius of the pair squeeze force: reduced a_i a_j/(a_i + a_j) or the
    // grains' mean radius (a wall: the grain's radius either way).
    LubricationRadius lubricationRadius =
        LubricationRadius(int(contactDefault("lubricationRadius")));
    // Roughness gap as a fraction of the particle radius (mean radius of a
    // pair): the smallest gap the squeeze force is evaluated at.
    double roughnessRatio = contactDefault("roughnessRatio");
    // Use the elastohydrodynamic film thickness as h_min when it is larger.
    bool elastohydrodynamicGap = contactDefault("elastohydrodynamicGap") != 0.0;

    // Hertz collision time shortens with impact speed: the time-step guard
    // uses this largest expected relative normal speed [m/s].
    double maximumImpactSpeed = contactDefault("maximumImpactSpeed");
};

// E* = E / (2 (1 - nu^2)): two bodies (or a body and a wall) of this material.
double effectiveModulus(const ContactSettings& settings);

// G* = E / (4 (2 - nu)(1 + nu)).
double effectiveShearModulus(const ContactSettings& settings);

LinearNormal makeLinearNormal(const ContactSettings& settings);
HertzNormal makeHertzNormal(const ContactSettings& settings);
ApparentRadiusLubrication makeLubrication(const ContactSettings& settings, double viscosity);

// One member through the table's encoding (choice: index, onOff: 0 or 1);
// throws std::invalid_argument for a key that is not a member of
// ContactSettings or a value outside its range.
void setContactParameter(ContactSettings& settings, std::string_view key, double value);
double contactParameterValue(const ContactSettings& settings, std::string_view key);

// Linear stiffness giving collision time t_c at restitution e for a pair of
// effective mass m*: k = m* (pi^2 + ln^2 e) / t_c^2.
double linearStiffnessFromCollisionTime(double collisionTime, double restitution,
                                        double effectiveMass);

} // namespace slurry::dem
