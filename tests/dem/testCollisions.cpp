// SPDX-License-Identifier: GPL-3.0-or-later
// Dry two-body collisions against analytic restitution, contact time and
// energy conservation, in 2D and 3D.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

struct Outcome
{
    double restitution;
    double contactTime;
};

// Two equal spheres approaching head-on at relative speed 2 v; the contact
// start and end are interpolated between steps.
template <int Dim>
Outcome headOn(const ContactSettings& contact, double a, double v, double dt)
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.contact = contact;
    config.contact.maximumImpactSpeed = 2.0 * v;
    config.timeStepGuard.stepsPerCollision = 50.0;
    System<Dim> system(config);
    const double gap = 0.02 * a;
    system.addParticle(1, -(a + gap) * unit<Dim>(0), v * unit<Dim>(0), a, a, 2650.0);
    system.addParticle(2, (a + gap) * unit<Dim>(0), -v * unit<Dim>(0), a, a, 2650.0);
    auto surfaceGap = [&system, a] {
        return (system.positions()[0] - system.positions()[1]).norm() - 2.0 * a;
    };
    double start = -1.0, end = -1.0;
    double previous = surfaceGap();
    for (long n = 0; n < 1000000 && end < 0.0; ++n) {
        const double t0 = system.time();
        system.advance(dt, 1);
        const double now = surfaceGap();
        if (previous >= 0.0 && now < 0.0) start = crossing(t0, previous, system.time(), now);
        if (previous < 0.0 && now >= 0.0) end = crossing(t0, previous, system.time(), now);
        previous = now;
    }
    const double separation = (system.velocities()[1] - system.velocities()[0]).dot(unit<Dim>(0));
    return {separation / (2.0 * v), end - start};
}

template <class DimConstant>
class DryCollision : public ::testing::Test
{};

TYPED_TEST_SUITE(DryCollision, Dimensions);

} // namespace

TYPED_TEST(DryCollision, linearRestitutionAndContactTimeMatchTheory)
{
    constexpr int Dim = TypeParam::value;
    const double a = 3.0e-4, v = 0.2;
    for (double e : {0.1, 0.5, 0.9}) {
        ContactSettings contact;
        contact.lubrication = false; // dry
        contact.normalModel = NormalModel::linear;
        contact.tangentialModel = TangentialModel::frictionless;
        contact.restitution = e;
        contact.normalStiffness = 1.0e3;
        const double mEff = 0.5 * 2650.0 * sphereVolume(a);
        const double tc = makeLinearNormal(contact).collisionTime(mEff);
        // The dashpot sees the half-step velocity: a first-order error in
        // dt/t_c, 1e-3 on e = 0.1 needs about 1000 steps per contact.
        const Outcome o = headOn<Dim>(contact, a, v, tc / 1000.0);
        // Restitution within 1e-3 (issue 3), contact time within 1 %.
        EXPECT_NEAR(o.restitution, e, 1e-3) << "e = " << e;
        EXPECT_NEAR(o.contactTime, tc, 0.01 * tc) << "e = " << e;
    }
}

TYPED_TEST(DryCollision, hertzContactTimeMatchesHertzFormula)
{
    constexpr int Dim = TypeParam::value;
    const double a = 3.0e-4;
    for (double v : {0.05, 0.5}) {
        ContactSettings contact;
        contact.lubrication = false; // dry
        contact.normalModel = NormalModel::hertz;
        contact.tangentialModel = TangentialModel::frictionless;
        contact.restitution = 1.0; // the formula is for elastic impacts
        const double mEff = 0.5 * 2650.0 * sphereVolume(a);
        const double tc = makeHertzNormal(contact).collisionTime(mEff, 0.5 * a, 2.0 * v);
        const Outcome o = headOn<Dim>(contact, a, v, tc / 400.0);
        // Within 2 % of t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5) (issue 3).
        EXPECT_NEAR(o.contactTime, tc, 0.02 * tc) << "v = " << v;
        EXPECT_NEAR(o.restitution, 1.0, 1e-3);
    }
}

TYPED_TEST(DryCollision, undampedCollisionsConserveEnergy)
{
    // One sphere bouncing between two parallel walls 1000 times, no
    // damping, no gravity: kinetic energy between collisions is conserved
    // to 1e-6 relative (issue 3).
    constexpr int Dim = TypeParam::value;
    const double a = 3.0e-4, v = 0.3, free = 0.2 * a;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.contact.normalModel = NormalModel::linear;
    config.contact.tangentialModel = TangentialModel::frictionless;
    config.contact.restitution = 1.0;
    config.contact.normalStiffness = 1.0e3;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(0)));
    config.walls.push_back(Wall<Dim>::plane((2.0 * a + free) * unit<Dim>(0), unit<Dim>(0)));
    System<Dim> system(config);
    system.addParticle(7, (a + 0.5 * free) * unit<Dim>(0), v * unit<Dim>(0), a, a, 2650.0);
    const double initial = system.kineticEnergy();
    const double tc = makeLinearNormal(config.contact).collisionTime(2650.0 * sphereVolume(a));
    // The energy error of one collision comes from the force switching on
    // inside a step; it scales with dt, so 1e-6 over 1000 collisions needs
    // about 1000 steps per contact (t_c/200 gave 2e-6).
    const double dt = tc / 1000.0;
    int collisions = 0;
    bool touching = false;
    double worst = 0.0;
    while (collisions < 1000) {
        system.advance(dt, 1);
        const double x = system.positions()[0].x();
        const bool now = x < a || x > a + free;
        if (touching && !now) {
            ++collisions;
            worst = std::max(worst, std::abs(system.kineticEnergy() - initial) / initial);
        }
        touching = now;
    }
    this->RecordProperty("worstRelativeEnergyError", std::to_string(worst));
    EXPECT_LT(worst, 1e-6);
}

TYPED_TEST(DryCollision, integratorIsSecondOrder)
{
    // A sphere squeezed between two walls it overlaps on both sides is an
    // undamped harmonic oscillator (k_total = 2 k) for all time: halving
    // the step must cut the position error by 4 (ratio within [3.5, 4.5]).
    constexpr int Dim = TypeParam::value;
    const double a = 3.0e-4, k = 1.0e3, squeeze = 0.01 * a, amplitude = 0.002 * a;
    auto positionError = [&](double dt) {
        SystemConfig<Dim> config;
        config.contact.lubrication = false; // dry unless the test says otherwise
        config.contact.normalModel = NormalModel::linear;
        config.contact.tangentialModel = TangentialModel::frictionless;
        config.contact.restitution = 1.0;
        config.contact.normalStiffness = k;
        config.timeStepGuard.stepsPerCollision = 1.0;
        config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(0)));
        config.walls.push_back(
            Wall<Dim>::plane((2.0 * a - 2.0 * squeeze) * unit<Dim>(0), unit<Dim>(0)));
        System<Dim> system(config);
        const double centre = a - squeeze;
        system.addParticle(1, (centre + amplitude) * unit<Dim>(0), Vec<Dim>::Zero(), a, a, 2650.0);
        const double omega = std::sqrt(2.0 * k / system.particleMass(0));
        // Quarter-period offset: there the phase error shows at first order.
        const double end = 3.25 * 2.0 * pi / omega;
        const int steps = int(std::round(end / dt));
        system.advance(steps * dt, steps);
        return std::abs(system.positions()[0].x() - centre -
                        amplitude * std::cos(omega * system.time()));
    };
    const double m = 2650.0 * sphereVolume(a);
    const double period = 2.0 * pi * std::sqrt(m / (2.0 * k));
    const double coarse = positionError(period / 100.0), fine = positionError(period / 200.0);
    EXPECT_GT(coarse / fine, 3.5);
    EXPECT_LT(coarse / fine, 4.5);
}
