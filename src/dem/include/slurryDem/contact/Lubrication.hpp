// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the lubrication part of the reference's immersed
// contact model (Davis, Serayssol & Hinch 1986 as used by Tomac & Gutierrez).
//
// Active while the centre distance is below the sum of apparent radii. For a
// gap h between the real surfaces the squeeze force is
//     F = 6 pi mu a_eff^2 v_n / max(h, h_min)
// (a_eff = a_i a_j / (a_i + a_j), a_eff = a against a wall), and once the
// surfaces touch it stays at its h_min value beside the elastic contact.
// h_min is the larger of the surface roughness and, optionally, the
// elastohydrodynamic film thickness of Nijssen, Ottens & Padding (2022),
//     h_ehd = 0.37 ((mu v_n / Y*)^2 R*^3)^(1/5),
// the gap at which the fluid pressure flattens the surfaces: faster impacts
// are cushioned at a larger gap, which is what makes the model reproduce the
// measured restitution-vs-Stokes curve with one set of physical parameters.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <algorithm>
#include <cmath>

namespace slurry::dem {

struct NoLubrication
{
    static constexpr bool active = false;
    double minimumGap(double roughnessGap, double, double) const { return roughnessGap; }
    double operator()(double, double, double, double) const { return 0.0; }
};

struct ApparentRadiusLubrication
{
    static constexpr bool active = true;
    double viscosity; // mu [Pa s]
    // 0.37 (mu / Y*)^(2/5), or 0 to use the roughness gap alone.
    double elastohydrodynamicScale;

    // Gap at which the lubrication force stops growing.
    double minimumGap(double roughnessGap, double approachSpeed, double effectiveRadius) const
    {
        if (elastohydrodynamicScale == 0.0) return roughnessGap;
        double film5;
        return filmIsThicker(roughnessGap, approachSpeed, effectiveRadius, film5)
                   ? std::pow(film5, 0.2)
                   : roughnessGap;
    }

    // Whether the elastohydrodynamic film is thicker than the roughness
    // gap, from fifth powers (no pow(), no branch): then minimumGap is
    // film5^(1/5). Never with the film off (scale 0).
    SLURRY_DEM_INLINE bool filmIsThicker(double roughnessGap, double approachSpeed,
                                         double effectiveRadius, double& film5) const
    {
        const double s2 = approachSpeed * approachSpeed;
        const double r3 = effectiveRadius * effectiveRadius * effectiveRadius;
        const double scale2 = elastohydrodynamicScale * elastohydrodynamicScale;
        film5 = scale2 * scale2 * elastohydrodynamicScale * s2 * r3;
        const double rough2 = roughnessGap * roughnessGap;
        return !(rough2 * rough2 * roughnessGap >= film5);
    }

    // Normal squeeze force, > 0 (pushing apart) while approaching.
    double operator()(double gap, double approachSpeed, double effectiveRadius,
                      double minimumGap) const
    {
        return 6.0 * pi * viscosity * effectiveRadius * effectiveRadius * approachSpeed /
               std::max(gap, minimumGap);
    }
};

// Scale factor of the elastohydrodynamic gap for viscosity mu and modulus Y*.
inline double elastohydrodynamicScale(double viscosity, double effectiveModulus)
{
    return 0.37 * std::pow(viscosity / effectiveModulus, 0.4);
}

} // namespace slurry::dem
