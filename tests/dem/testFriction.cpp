// SPDX-License-Identifier: GPL-3.0-or-later
// A sphere on an inclined wall: Coulomb stick and slide, with rotation
// frozen (pure sliding, "rolling excluded") and with rotation on (rolling
// accounted for: a = 5/7 g sin(theta) while tan(theta) < 7/2 mu).
// The incline is a horizontal plane with gravity tilted by theta.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

constexpr double g = 9.81, mu = 0.5, a = 3.0e-4, density = 2650.0;

template <int Dim>
System<Dim> sphereOnIncline(double theta, bool rotation)
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.gravity = g * (std::sin(theta) * unit<Dim>(0) - std::cos(theta) * unit<Dim>(1));
    config.contact.normalModel = NormalModel::linear;
    config.contact.normalStiffness = 1.0e3;
    config.contact.restitution = 0.3; // damps the settling bounce quickly
    config.contact.frictionCoefficient = mu;
    config.rotation = rotation;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    System<Dim> system(config);
    const double m = density * sphereVolume(a);
    const double overlap = m * g * std::cos(theta) / config.contact.normalStiffness;
    system.addParticle(1, (a - overlap) * unit<Dim>(1), Vec<Dim>::Zero(), a, a, density);
    return system;
}

// Down-slope acceleration from the velocity change over [t1, t2].
template <int Dim>
double slopeAcceleration(System<Dim>& system, double dt, double t1, double t2)
{
    while (system.time() < t1) system.advance(dt, 1);
    const double v1 = system.velocities()[0].x(), s1 = system.time();
    while (system.time() < t2) system.advance(dt, 1);
    return (system.velocities()[0].x() - v1) / (system.time() - s1);
}

template <class DimConstant>
class Incline : public ::testing::Test
{};
TYPED_TEST_SUITE(Incline, Dimensions);

constexpr double dt = 1.0e-6; // about t_c / 50 for k = 1e3 N/m

} // namespace

TYPED_TEST(Incline, sticksBelowFrictionAngle)
{
    constexpr int Dim = TypeParam::value;
    const double theta = std::atan(0.7 * mu);
    System<Dim> system = sphereOnIncline<Dim>(theta, false);
    const double x0 = system.positions()[0].x();
    while (system.time() < 0.02) system.advance(dt, 1);
    // Sliding would cover g (sin - mu cos) t^2 / 2 ~ 1e-4 m; sticking moves
    // only by the spring stretch m g sin / k_t ~ 1e-8 m. Bound: 1e-3 a.
    EXPECT_LT(std::abs(system.positions()[0].x() - x0), 1e-3 * a);
    EXPECT_LT(std::abs(system.velocities()[0].x()), 1e-5);
}

TYPED_TEST(Incline, slidesAboveFrictionAngleWithCoulombDeceleration)
{
    constexpr int Dim = TypeParam::value;
    const double theta = std::atan(1.4 * mu);
    System<Dim> system = sphereOnIncline<Dim>(theta, false);
    const double expected = g * (std::sin(theta) - mu * std::cos(theta));
    // Within 1 % of g (sin - mu cos), rotation frozen (issue 3).
    EXPECT_NEAR(slopeAcceleration(system, dt, 0.005, 0.02), expected, 0.01 * expected);
}

TYPED_TEST(Incline, rollsWithoutSlipWhenRotationIsOn)
{
    constexpr int Dim = TypeParam::value;
    const double theta = std::atan(0.7 * mu); // tan < 7/2 mu: rolling
    System<Dim> system = sphereOnIncline<Dim>(theta, true);
    const double expected = 5.0 / 7.0 * g * std::sin(theta);
    EXPECT_NEAR(slopeAcceleration(system, dt, 0.005, 0.02), expected, 0.01 * expected);
}

TYPED_TEST(Incline, slidesAndSpinsAboveRollingLimitWhenRotationIsOn)
{
    constexpr int Dim = TypeParam::value;
    const double theta = std::atan(4.0 * mu); // tan > 7/2 mu: slip persists
    System<Dim> system = sphereOnIncline<Dim>(theta, true);
    const double expected = g * (std::sin(theta) - mu * std::cos(theta));
    EXPECT_NEAR(slopeAcceleration(system, dt, 0.005, 0.02), expected, 0.01 * expected);
}
