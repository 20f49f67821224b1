// SPDX-License-Identifier: GPL-3.0-or-later
// Each contact-law part alone, against its formula.

#include "slurryDem/contact/ContactLaw.hpp"
#include "slurryDem/contact/ContactSettings.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slurry::dem;

TEST(ContactLaws, dampingFactorOfPerfectlyElasticContactIsZero)
{
    EXPECT_EQ(dampingFactorFromRestitution(1.0), 0.0);
    EXPECT_THROW(dampingFactorFromRestitution(0.0), std::invalid_argument);
    EXPECT_THROW(dampingFactorFromRestitution(1.5), std::invalid_argument);
}

TEST(ContactLaws, stiffnessFromCollisionTimeGivesThatCollisionTime)
{
    // Round trip: relative 1e-12 (floating point only).
    const double tc = 2.0e-5, e = 0.6, mEff = 3.0e-6;
    ContactSettings s;
    s.restitution = e;
    s.normalStiffness = linearStiffnessFromCollisionTime(tc, e, mEff);
    EXPECT_NEAR(makeLinearNormal(s).collisionTime(mEff), tc, 1e-12 * tc);
}

TEST(ContactLaws, linearLawIsSpringPlusDashpot)
{
    ContactSettings s;
    s.normalStiffness = 2.0e3;
    s.restitution = 0.5;
    const LinearNormal law = makeLinearNormal(s);
    const double m = 1.0e-3, beta = dampingFactorFromRestitution(0.5);
    const NormalResponse r = law(1.0e-5, 0.2, m, 1.0);
    const double expected = 2.0e3 * 1.0e-5 + 2.0 * beta * std::sqrt(m * 2.0e3) * 0.2;
    EXPECT_NEAR(r.force, expected, 1e-12 * expected);
    EXPECT_NEAR(r.tangentialStiffness, 2.0e3 * 2.0 / 7.0, 1e-9);
}

TEST(ContactLaws, hertzElasticForceIsFourThirdsEStarSqrtRDeltaToThreeHalves)
{
    ContactSettings s;
    s.restitution = 1.0; // no dashpot: the pure Hertz force
    const HertzNormal law = makeHertzNormal(s);
    const double R = 2.0e-4, d = 1.0e-7;
    const NormalResponse r = law(d, 0.3, 1.0e-6, R);
    const double expected = 4.0 / 3.0 * effectiveModulus(s) * std::sqrt(R) * std::pow(d, 1.5);
    EXPECT_NEAR(r.force, expected, 1e-12 * expected);
    // Mindlin: k_t = 8 G* sqrt(R d).
    EXPECT_NEAR(r.tangentialStiffness, 8.0 * effectiveShearModulus(s) * std::sqrt(R * d),
                1e-12 * r.tangentialStiffness);
}

TEST(ContactLaws, coulombSpringSticksThenCapsAtFrictionLimit)
{
    const CoulombSpring friction{0.4};
    const Vec2 n(0.0, 1.0);
    double history = 0.0;
    // Small slip: spring force -k xi (no damping here), relative 1e-12.
    Vec2 f = friction.operator()<2>(history, n, Vec2(1.0e-3, 0.0), 1.0, 100.0, 0.0, 10.0);
    EXPECT_NEAR(f.x(), -100.0 * 1.0e-3, 1e-12);
    // Large slip: |F_t| = mu F_n exactly, stretch reset to mu F_n / k.
    f = friction.operator()<2>(history, n, Vec2(1.0, 0.0), 1.0, 100.0, 0.0, 10.0);
    EXPECT_NEAR(f.norm(), 4.0, 1e-12);
    EXPECT_NEAR(std::abs(TangentialHistoryTraits<2>::toVector(history, n).x()), 0.04, 1e-12);
}

TEST(ContactLaws, threeDimensionalStretchIsTurnedIntoTheNewTangentPlane)
{
    const Vec3 stretch(1.0, 0.0, 0.0);
    const Vec3 tilted = Vec3(1.0, 0.0, 1.0).normalized();
    const Vec3 turned = TangentialHistoryTraits<3>::toVector(stretch, tilted);
    EXPECT_NEAR(turned.dot(tilted), 0.0, 1e-14);
    EXPECT_NEAR(turned.norm(), 1.0, 1e-14);
}

TEST(ContactLaws, lubricationForceIsReynoldsSqueezeHeldAtMinimumGap)
{
    const double mu = 1.0e-3, a = 3.0e-4, v = 0.1;
    const ApparentRadiusLubrication lubrication{mu, 0.0};
    const double hmin = 1.0e-7;
    EXPECT_NEAR(lubrication(1.0e-6, v, a, hmin), 6.0 * pi * mu * a * a * v / 1.0e-6, 1e-12);
    EXPECT_DOUBLE_EQ(lubrication(1.0e-8, v, a, hmin), lubrication(hmin, v, a, hmin));
    EXPECT_DOUBLE_EQ(lubrication(-1.0e-8, v, a, hmin), lubrication(hmin, v, a, hmin));
    EXPECT_LT(lubrication(1.0e-6, -v, a, hmin), 0.0); // resists separation too
}

TEST(ContactLaws, elastohydrodynamicGapFollowsNijssenOttensPadding)
{
    const double mu = 1.0e-3, Ystar = 3.7e10, R = 3.0e-4, v = 0.5;
    const ApparentRadiusLubrication lubrication{mu, elastohydrodynamicScale(mu, Ystar)};
    const double expected = 0.37 * std::pow(std::pow(mu * v / Ystar, 2) * R * R * R, 0.2);
    // Tiny roughness: the film sets h_min (relative 1e-12).
    EXPECT_NEAR(lubrication.minimumGap(1.0e-12, v, R), expected, 1e-12 * expected);
    // Rough surfaces: roughness wins.
    EXPECT_DOUBLE_EQ(lubrication.minimumGap(10.0 * expected, v, R), 10.0 * expected);
}
