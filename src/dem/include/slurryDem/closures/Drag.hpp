// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: fluid-particle drag closures as pure functions.
//
// Every closure returns the drag coefficient K [kg/s] of one sphere of
// diameter d in a suspension of fluid fraction eps, so that the force on it
// is F = K (u_f - v_p), u_f - v_p the interstitial slip. With beta the
// momentum exchange coefficient per unit mixture volume (f = beta U) and
// V_p the particle volume, K = V_p beta / (1 - eps): written here without
// the division, so that the single-particle limit eps -> 1 is finite.

#pragma once

#include <algorithm>
#include <cmath>

namespace slurry::dem::closures {

constexpr double pi = 3.14159265358979323846;

// Particle Reynolds number on the interstitial slip: eps rho |U| d / mu.
inline double particleReynolds(double eps, double slip, double d, double rho, double mu)
{
    return eps * rho * slip * d / mu;
}

// Schiller-Naumann single-sphere drag coefficient (0.44 above Re 1000).
inline double schillerNaumannCd(double Re)
{
    if (Re >= 1000.0) return 0.44;
    return 24.0 / std::max(Re, 1e-300) * (1.0 + 0.15 * std::pow(Re, 0.687));
}

inline double sphereVolumeFromDiameter(double d)
{
    return pi * d * d * d / 6.0;
}

// Ergun (eps < 0.8) / Wen & Yu (eps >= 0.8): Bouillard et al. 1989, the
// Gidaspow switch the reference study uses, as OpenFOAM's ErgunWenYuDrag.
inline double ergunWenYuK(double eps, double slip, double d, double rho, double mu)
{
    const double Vp = sphereVolumeFromDiameter(d);
    if (eps < 0.8) {
        // beta/(1-eps) = 150 (1-eps) mu/(eps d^2) + 1.75 rho |U|/d
        return Vp * (150.0 * (1.0 - eps) * mu / (eps * d * d) + 1.75 * rho * slip / d);
    }
    const double Re = particleReynolds(eps, slip, d, rho, mu);
    // beta/(1-eps) = 0.75 Cd rho |U| eps^-1.65 / d
    if (slip <= 0.0) {
        // Stokes limit Cd Re = 24: finite as the slip vanishes
        return Vp * 0.75 * 24.0 * mu / (d * d) * std::pow(eps, -2.65);
    }
    return Vp * 0.75 * schillerNaumannCd(Re) * rho * slip * std::pow(eps, -1.65) / d;
}

// Di Felice 1994: single-sphere drag (Dallavalle Cd0) times eps^(2 - chi),
// F = Cd0 rho pi d^2/8 eps^2 |U| U eps^-chi (U interstitial).
inline double diFeliceK(double eps, double slip, double d, double rho, double mu)
{
    const double Re = std::max(particleReynolds(eps, slip, d, rho, mu), 1e-12);
    const double chi = 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(Re), 2));
    const double sqrtCd0Re = 0.63 * std::sqrt(Re) + 4.8; // sqrt(Cd0) sqrt(Re)
    // Cd0 |U| = (0.63 + 4.8/sqrt(Re))^2 |U| = sqrtCd0Re^2 mu/(eps rho d)
    const double Cd0Slip = sqrtCd0Re * sqrtCd0Re * mu / (eps * rho * d);
    return Cd0Slip * rho * pi * d * d / 8.0 * std::pow(eps, 2.0 - chi);
}

// Particle response time m/K: the fluid step is "explicit-stable" below it.
inline double responseTime(double mass, double K)
{
    return mass / K;
}

} // namespace slurry::dem::closures
