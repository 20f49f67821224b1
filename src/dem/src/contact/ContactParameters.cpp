// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: contact constants from physical parameters.

#include "slurryDem/contact/ContactSettings.hpp"

#include <cmath>
#include <stdexcept>

namespace slurry::dem {

double dampingFactorFromRestitution(double restitution)
{
    if (!(restitution > 0.0 && restitution <= 1.0))
        throw std::invalid_argument("restitution must lie in (0, 1]");
    const double logE = std::log(restitution);
    return -logE / std::sqrt(logE * logE + pi * pi);
}

double LinearNormal::collisionTime(double effectiveMass) const
{
    const double omega0 = std::sqrt(stiffness / effectiveMass);
    return pi / (omega0 * std::sqrt(1.0 - dampingFactor * dampingFactor));
}

double HertzNormal::collisionTime(double effectiveMass, double effectiveRadius,
                                  double impactSpeed) const
{
    return 2.868 *
           std::pow(effectiveMass * effectiveMass /
                        (effectiveRadius * effectiveModulus * effectiveModulus * impactSpeed),
                    0.2);
}

double effectiveModulus(const ContactSettings& s)
{
    return s.youngModulus / (2.0 * (1.0 - s.poissonRatio * s.poissonRatio));
}

double effectiveShearModulus(const ContactSettings& s)
{
    return s.youngModulus / (4.0 * (2.0 - s.poissonRatio) * (1.0 + s.poissonRatio));
}

LinearNormal makeLinearNormal(const ContactSettings& s)
{
    if (!(s.normalStiffness > 0.0)) throw std::invalid_argument("normalStiffness must be > 0");
    return {s.normalStiffness, dampingFactorFromRestitution(s.restitution),
            s.tangentialStiffnessRatio};
}

HertzNormal makeHertzNormal(const ContactSettings& s)
{
    if (!(s.youngModulus > 0.0)) throw std::invalid_argument("youngModulus must be > 0");
    if (!(s.poissonRatio > -1.0 && s.poissonRatio < 0.5))
        throw std::invalid_argument("poissonRatio must lie in (-1, 0.5)");
    const double beta = dampingFactorFromRestitution(s.restitution);
    const double twoSqrtFiveSixths = 2.0 * std::sqrt(5.0 / 6.0);
    const double E = effectiveModulus(s), G = effectiveShearModulus(s);
    return {E, G, beta, twoSqrtFiveSixths * beta * std::sqrt(2.0 * E),
            twoSqrtFiveSixths * beta * std::sqrt(8.0 * G)};
}

ApparentRadiusLubrication makeLubrication(const ContactSettings& s, double viscosity)
{
    if (!(viscosity > 0.0)) throw std::invalid_argument("lubrication needs a fluid viscosity > 0");
    if (!(s.roughnessRatio > 0.0)) throw std::invalid_argument("roughnessRatio must be > 0");
    return {viscosity, s.elastohydrodynamicGap
                           ? elastohydrodynamicScale(viscosity, effectiveModulus(s))
                           : 0.0};
}

double linearStiffnessFromCollisionTime(double collisionTime, double restitution,
                                        double effectiveMass)
{
    const double logE = std::log(restitution);
    return effectiveMass * (pi * pi + logE * logE) / (collisionTime * collisionTime);
}

} // namespace slurry::dem
