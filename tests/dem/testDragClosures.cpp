// SPDX-License-Identifier: GPL-3.0-or-later
// Drag closures (slurryDem/closures/Drag.hpp) against doc/physics.md's formulas,
// written out independently here: F = V_p beta U / (1 - eps) = K U.

#include "slurryDem/closures/Drag.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slurry::dem::closures;

namespace {

constexpr double d = 0.6e-3, rho = 1000.0, mu = 1.0e-3;
const double Vp = M_PI * d * d * d / 6.0;

double cd(double Re)
{
    return Re < 1000.0 ? 24.0 / Re * (1.0 + 0.15 * std::pow(Re, 0.687)) : 0.44;
}

} // namespace

TEST(DragClosures, ergunBelowPorosityPointEight)
{
    for (double eps : {0.4, 0.6, 0.79})
        for (double U : {1e-4, 1e-2, 1.0}) {
            const double beta =
                150.0 * (1 - eps) * (1 - eps) * mu / (eps * d * d) + 1.75 * (1 - eps) * rho * U / d;
            const double expected = Vp * beta / (1.0 - eps);
            // Relative 1e-12: the same formula, rearranged.
            EXPECT_NEAR(ergunWenYuK(eps, U, d, rho, mu), expected, 1e-12 * expected)
                << eps << " " << U;
        }
}

TEST(DragClosures, wenYuAbovePorosityPointEight)
{
    for (double eps : {0.8, 0.9, 0.99})
        for (double U : {1e-4, 1e-2, 1.0, 50.0}) {
            const double Re = eps * rho * U * d / mu;
            const double beta =
                0.75 * cd(Re) * rho * U * eps * (1 - eps) * std::pow(eps, -2.65) / d;
            const double expected = Vp * beta / (1.0 - eps);
            EXPECT_NEAR(ergunWenYuK(eps, U, d, rho, mu), expected, 1e-10 * expected)
                << eps << " " << U;
        }
}

TEST(DragClosures, wenYuStokesLimitIsFiniteAndContinuous)
{
    // Slip -> 0: K tends to the Stokes value, to 1e-3 relative at a tiny slip.
    const double eps = 0.9;
    const double limit = ergunWenYuK(eps, 0.0, d, rho, mu);
    EXPECT_TRUE(std::isfinite(limit));
    EXPECT_NEAR(ergunWenYuK(eps, 1e-9, d, rho, mu), limit, 1e-3 * limit);
}

TEST(DragClosures, singleSphereLimitIsStokesDrag)
{
    // eps = 1, Re << 1: both closures give 3 pi mu d within 1 % (Re = 6e-4
    // puts the Schiller-Naumann and Dallavalle corrections below 1 %).
    const double slow = 1.0e-6; // m/s
    const double stokes = 3.0 * M_PI * mu * d;
    EXPECT_NEAR(ergunWenYuK(1.0, slow, d, rho, mu), stokes, 0.01 * stokes);
    // Di Felice's Dallavalle Cd0 = (0.63 + 4.8/sqrt(Re))^2 is not exactly
    // 24/Re at low Re: 4.8^2 = 23.04, so within 5 %.
    EXPECT_NEAR(diFeliceK(1.0, slow, d, rho, mu), stokes, 0.05 * stokes);
}

TEST(DragClosures, diFeliceMatchesItsFormula)
{
    for (double eps : {0.5, 0.8, 0.95})
        for (double U : {1e-3, 1e-1}) {
            const double Re = eps * rho * U * d / mu;
            const double chi = 3.7 - 0.65 * std::exp(-0.5 * std::pow(1.5 - std::log10(Re), 2));
            const double Cd0 = std::pow(0.63 + 4.8 / std::sqrt(Re), 2);
            // F = Cd0 rho pi d^2 / 8 eps^2 U^2 eps^-chi = K U
            const double expected =
                Cd0 * rho * M_PI * d * d / 8.0 * eps * eps * U * std::pow(eps, -chi);
            EXPECT_NEAR(diFeliceK(eps, U, d, rho, mu), expected, 1e-10 * expected);
        }
}
