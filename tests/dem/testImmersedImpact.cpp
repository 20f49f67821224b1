// SPDX-License-Identifier: GPL-3.0-or-later
// Immersed sphere-wall impact with the lubrication contact model against
// the measured restitution-vs-Stokes curve (Joseph et al. 2001, Gondret et
// al. 2002; fit e/e_dry = exp(-35/St), Legendre et al. 2005).
//
// One set of physical parameters for every St (sand in water):
//   Hertz, E = 70 GPa, nu = 0.25, dry restitution 0.9, frictionless (head-on);
//   roughness gap 1e-4 a (30 nm on a 0.3 mm grain), apparent radius 1.004 a;
//   elastohydrodynamic gap on (for sand in water it stays below the
//   roughness up to St ~ 1e4, so the roughness sets h_min here).
// Why these: the squeeze force decelerates the approach and the rebound by
// v0 ln(h0/h_min)/St each, which alone gives e/e_dry = 1 - C/St (C = 2.1 L);
// the lubrication held at h_min during the contact adds a loss growing with
// the Hertz overlap / h_min, which bends the curve towards exp(-35/St). A
// short apparent reach (h0 = 0.004 a) keeps the critical St near 13.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

constexpr double density = 2650.0;
constexpr double apparentRatio = 1.004;

template <int Dim>
SystemConfig<Dim> immersedConfig(double viscosity, bool lubrication)
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.fluidViscosity = viscosity;
    config.contact.normalModel = NormalModel::hertz;
    config.contact.youngModulus = 7.0e10;
    config.contact.poissonRatio = 0.25;
    config.contact.restitution = 0.9;
    config.contact.tangentialModel = TangentialModel::frictionless;
    config.contact.lubrication = lubrication;
    config.contact.roughnessRatio = 1.0e-4;
    config.contact.elastohydrodynamicGap = true;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    return config;
}

// Restitution of a sphere of radius a meeting the wall at Stokes number St
// (St = rho_p d v / (9 mu), v the speed when the lubrication reach begins).
template <int Dim>
double wallRestitution(double St, double a, double viscosity, bool lubrication = true)
{
    SystemConfig<Dim> config = immersedConfig<Dim>(viscosity, lubrication);
    const double v0 = 9.0 * viscosity * St / (density * 2.0 * a);
    config.contact.maximumImpactSpeed = v0;
    System<Dim> system(config);
    const double start = apparentRatio * a + 1.0e-3 * a;
    system.addParticle(1, start * unit<Dim>(1), -v0 * unit<Dim>(1), a, apparentRatio * a, density);
    // t_c/40 per step: a 4 times smaller step changes e by < 0.002.
    const double dt = 0.25 * system.criticalTimeStep().criticalStep;
    bool rebounding = false;
    for (long n = 0; n < 2000000; ++n) {
        system.advance(dt, 1);
        const double y = system.positions()[0].y(), v = system.velocities()[0].y();
        rebounding = rebounding || v > 0.0;
        if (rebounding && y > start) return v / v0; // left the reach
        // Stopped by the film, judged only off contact: v passes through
        // zero inside every contact.
        const bool touching = y < a;
        if (!touching && rebounding && v < 1.0e-3 * v0) return std::max(v, 0.0) / v0;
        if (!touching && !rebounding && v > -1.0e-4 * v0) return 0.0;
    }
    ADD_FAILURE() << "impact did not finish at St " << St;
    return -1.0;
}

template <class DimConstant>
class ImmersedImpact : public ::testing::Test
{};
TYPED_TEST_SUITE(ImmersedImpact, Dimensions);

constexpr double a = 3.0e-4, water = 1.0e-3;

} // namespace

TYPED_TEST(ImmersedImpact, noReboundBelowCriticalStokesNumberBetween5And15)
{
    constexpr int Dim = TypeParam::value;
    for (double St : {1.0, 3.0, 5.0}) EXPECT_LT(wallRestitution<Dim>(St, a, water), 0.05) << St;
    double critical = 0.0;
    for (double St = 5.0; St <= 15.0 && critical == 0.0; St += 0.5)
        if (wallRestitution<Dim>(St, a, water) >= 0.05) critical = St;
    this->RecordProperty("criticalStokes", std::to_string(critical));
    EXPECT_GT(critical, 5.0);
    EXPECT_LE(critical, 15.0);
}

TYPED_TEST(ImmersedImpact, restitutionRisesMonotonicallyToDryValueAlongMasterCurve)
{
    constexpr int Dim = TypeParam::value;
    const double dry = wallRestitution<Dim>(100.0, a, water, false);
    EXPECT_NEAR(dry, 0.9, 0.02); // Tsuji damping: close to the set value
    double previous = 0.0;
    for (double St : {15.0, 20.0, 30.0, 50.0, 100.0, 300.0, 1000.0}) {
        const double e = wallRestitution<Dim>(St, a, water);
        EXPECT_GT(e, previous) << "St " << St;
        EXPECT_LT(e, dry);
        previous = e;
        // e/e_dry within 0.15 of exp(-35/St) for 30 <= St <= 1000 (issue 3).
        if (St >= 30.0) {
            EXPECT_NEAR(e / dry, std::exp(-35.0 / St), 0.15) << "St " << St;
        }
    }
}

TYPED_TEST(ImmersedImpact, sizeViscosityPairsAtSameStokesNumberCollapse)
{
    // Doubling radius and viscosity keeps St and the impact speed: e must
    // agree within 0.02 (issue 3). Pairs with another impact speed differ
    // by up to ~0.1: the contact-phase loss depends on the Hertz overlap,
    // i.e. on rho v^2 / E* besides St (a documented limit of the model).
    constexpr int Dim = TypeParam::value;
    for (double St : {20.0, 50.0, 300.0})
        EXPECT_NEAR(wallRestitution<Dim>(St, a, water),
                    wallRestitution<Dim>(St, 2.0 * a, 2.0 * water), 0.02)
            << "St " << St;
}

TYPED_TEST(ImmersedImpact, squeezeForceOnPairsAndWallsUsesEffectiveRadius)
{
    // One tiny step from a known gap and approach speed: the velocity
    // change gives the force, 6 pi mu a_eff^2 v / max(h, h_min), with
    // a_eff = a/2 for two equal spheres and a against a wall (1e-6 rel.).
    constexpr int Dim = TypeParam::value;
    const double v = 0.01, dt = 1.0e-12;
    for (double gap : {2.0e-3 * a, 2.0e-5 * a}) // above and below h_min = 1e-4 a
    {
        const double h = std::max(gap, 1.0e-4 * a);
        SystemConfig<Dim> config = immersedConfig<Dim>(water, true);
        config.contact.elastohydrodynamicGap = false;
        config.walls.clear();
        System<Dim> pair(config);
        pair.addParticle(1, -(a + 0.5 * gap) * unit<Dim>(0), 0.5 * v * unit<Dim>(0), a,
                         apparentRatio * a, density);
        pair.addParticle(2, (a + 0.5 * gap) * unit<Dim>(0), -0.5 * v * unit<Dim>(0), a,
                         apparentRatio * a, density);
        const double m = pair.particleMass(0);
        pair.advance(dt, 1);
        const double pairForce = -m * (pair.velocities()[pair.indexOf(1)].x() - 0.5 * v) / dt;
        const double expectedPair = 6.0 * pi * water * 0.25 * a * a * v / h;
        EXPECT_NEAR(pairForce, expectedPair, 1e-6 * expectedPair) << "gap/a " << gap / a;

        System<Dim> wall(immersedConfig<Dim>(water, true));
        wall.addParticle(1, (a + gap) * unit<Dim>(1), -v * unit<Dim>(1), a, apparentRatio * a,
                         density);
        wall.advance(dt, 1);
        const double wallForce = m * (wall.velocities()[0].y() + v) / dt;
        const double expectedWall = 6.0 * pi * water * a * a * v / h;
        EXPECT_NEAR(wallForce, expectedWall, 1e-6 * expectedWall) << "gap/a " << gap / a;
    }
}

// lubricationRadius: the pair squeeze force with the pair's mean radius is
// (a / (a/2))^2 = 4 times the reduced-radius force for equal grains; a
// wall's force is the same either way. Measured from the velocity change
// of one substep at a gap of 0.02 a (no overlap: the squeeze force alone);
// relative tolerance 1e-6: the step's second force evaluation sees the
// approach slowed by the first half-kick, by about 1e-7 of it at this step.
template <int Dim>
double squeezeImpulse(LubricationRadius radius, bool wall)
{
    SystemConfig<Dim> config = immersedConfig<Dim>(1.0e-3, true);
    config.contact.lubricationRadius = radius;
    config.contact.elastohydrodynamicGap = false;
    if (!wall) config.walls.clear();
    System<Dim> system(config);
    const double a = 3.0e-4, gap = 0.02 * a, v = 1.0e-3, dt = 1.0e-10;
    if (wall) {
        system.addParticle(1, (a + gap) * unit<Dim>(1), -v * unit<Dim>(1), a, 1.05 * a, density);
    } else {
        const Vec<Dim> half = 0.5 * (2.0 * a + gap) * unit<Dim>(0);
        system.addParticle(1, -half, v * unit<Dim>(0), a, 1.05 * a, density);
        system.addParticle(2, half, -v * unit<Dim>(0), a, 1.05 * a, density);
    }
    system.advance(dt, 1);
    return wall ? system.velocities()[0].y() + v : v - system.velocities()[0].x();
}

TYPED_TEST(ImmersedImpact, lubricationRadiusGrainIsFourTimesThePairForceAndLeavesTheWall)
{
    constexpr int Dim = TypeParam::value;
    const double reduced = squeezeImpulse<Dim>(LubricationRadius::reduced, false);
    const double grain = squeezeImpulse<Dim>(LubricationRadius::grain, false);
    ASSERT_GT(reduced, 0.0);
    EXPECT_NEAR(grain / reduced, 4.0, 4.0e-6);
    // The reduced-radius pair force against its formula: 6 pi mu (a/2)^2 (2v) / h
    const double a = 3.0e-4, m = density * (4.0 / 3.0) * pi * a * a * a;
    EXPECT_NEAR(reduced, 6.0 * pi * 1.0e-3 * 0.25 * a * a * 2.0e-3 / (0.02 * a) * 1.0e-10 / m,
                1.0e-6 * reduced);
    const double wallReduced = squeezeImpulse<Dim>(LubricationRadius::reduced, true);
    EXPECT_GT(wallReduced, 0.0);
    EXPECT_EQ(wallReduced, squeezeImpulse<Dim>(LubricationRadius::grain, true));
}
