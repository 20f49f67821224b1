// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: normal contact force laws as small pure functions.
//
// Each law turns the state of one contact (overlap, approach speed, effective
// mass and radius) into the normal force and the tangential stiffness and
// damping that the tangential part uses, so normal and tangential parts can
// be composed freely (CONTRIBUTING.md: compose parts, do not list combinations).

#pragma once

#include <cmath>

namespace slurry::dem {

// What a normal law hands to the tangential law.
struct NormalResponse
{
    double force;               // along the contact normal, > 0 pushes apart
    double tangentialStiffness; // [N/m]
    double tangentialDamping;   // [kg/s]
};

// Damping factor beta = -ln e / sqrt(ln^2 e + pi^2) of a restitution e in (0, 1].
double dampingFactorFromRestitution(double restitution);

// Linear spring-dashpot. Dashpot c = 2 beta sqrt(m* k) gives exactly the
// restitution e for a contact that ends when the overlap returns to zero.
struct LinearNormal
{
    double stiffness;                // k_n [N/m]
    double dampingFactor;            // beta from the restitution
    double tangentialStiffnessRatio; // k_t / k_n

    NormalResponse operator()(double overlap, double approachSpeed, double effectiveMass,
                              double /*effectiveRadius*/) const
    {
        const double damping = 2.0 * dampingFactor * std::sqrt(effectiveMass * stiffness);
        const double kt = tangentialStiffnessRatio * stiffness;
        return {stiffness * overlap + damping * approachSpeed, kt,
                2.0 * dampingFactor * std::sqrt(effectiveMass * kt)};
    }

    // Duration of a head-on collision (independent of the impact speed).
    double collisionTime(double effectiveMass) const;
};

// Hertz-Mindlin with the restitution-based dashpots of Tsuji et al. (1992) in
// the form used by LIGGGHTS (hertz/mindlin): S_n = 2 E* sqrt(R* d),
// S_t = 8 G* sqrt(R* d), c = 2 sqrt(5/6) beta sqrt(S m*).
struct HertzNormal
{
    double effectiveModulus;      // E* = E / (2 (1 - nu^2)) for one material
    double effectiveShearModulus; // G* = E / (4 (2 - nu)(1 + nu))
    double dampingFactor;         // beta from the restitution
    // Constant parts of the dashpots, set by makeHertzNormal:
    // 2 sqrt(5/6) beta sqrt(2 E*) and 2 sqrt(5/6) beta sqrt(8 G*).
    double normalDampingScale;
    double tangentialDampingScale;

    NormalResponse operator()(double overlap, double approachSpeed, double effectiveMass,
                              double effectiveRadius) const
    {
        const double contactRadius = std::sqrt(effectiveRadius * overlap); // sqrt(R* d)
        // sqrt(S m*) for both S_n and S_t share sqrt(sqrt(R* d) m*).
        const double root = std::sqrt(contactRadius * effectiveMass);
        const double sn = 2.0 * effectiveModulus * contactRadius;
        const double st = 8.0 * effectiveShearModulus * contactRadius;
        return {(2.0 / 3.0) * sn * overlap + normalDampingScale * root * approachSpeed, st,
                tangentialDampingScale * root};
    }

    // Elastic Hertz collision time at impact speed v:
    // t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5).
    double collisionTime(double effectiveMass, double effectiveRadius, double impactSpeed) const;
};

} // namespace slurry::dem
