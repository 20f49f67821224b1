// SPDX-License-Identifier: GPL-3.0-or-later
// What the coupling relies on: the time-step guard, the semi-implicit
// drag and its momentum bookkeeping, add/remove counts, periodic wrap,
// diagnostics, NaN reporting, and bitwise restart.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

template <class DimConstant>
class CouplingApi : public ::testing::Test
{};
TYPED_TEST_SUITE(CouplingApi, Dimensions);

constexpr double a = 3.0e-4, density = 2650.0;

// A small frictional pile settling on a floor: contacts, rebuilds, history.
template <int Dim>
System<Dim> settlingPile(int count, unsigned seed)
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.gravity = -9.81 * unit<Dim>(1);
    config.contact.normalModel = NormalModel::hertz;
    config.contact.frictionCoefficient = 0.5;
    config.contact.restitution = 0.3;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    config.boxLower = Vec<Dim>::Constant(-10.0 * a);
    config.boxUpper = Vec<Dim>::Constant(10.0 * a);
    config.boxUpper[1] = 60.0 * a;
    config.periodic[0] = true;
    System<Dim> system(config);
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> jitter(-0.1 * a, 0.1 * a);
    for (int i = 0; i < count; ++i) {
        Vec<Dim> x = Vec<Dim>::Zero();
        // Touching columns on the floor, shaken sideways: lasting contacts
        // that slip, so tangential history builds up.
        x[0] = -9.0 * a + 2.4 * a * (i % 8);
        x[1] = 1.0 * a + 2.0 * a * (i / 8);
        if (Dim == 3) x[Dim - 1] = jitter(random);
        const Vec<Dim> v = -0.05 * unit<Dim>(1) + 100.0 * jitter(random) * unit<Dim>(0);
        system.addParticle(i, x, v, a * (1.0 - 0.1 * std::abs(jitter(random)) / a), a, density);
    }
    return system;
}

// Box of 20 radii, periodic along x only.
template <int Dim>
SystemConfig<Dim> periodicAlongX()
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.boxLower = Vec<Dim>::Zero();
    config.boxUpper = Vec<Dim>::Constant(20.0 * a);
    config.periodic[0] = true;
    return config;
}

} // namespace

TYPED_TEST(CouplingApi, timeStepGuardRefusesUnstableContactStep)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> system = settlingPile<Dim>(8, 1u);
    const TimeStepLimit limit = system.criticalTimeStep();
    EXPECT_EQ(limit.mechanism, "Hertz contact");
    const auto before = system.positions();
    try {
        system.advance(3.0 * limit.criticalStep, 1);
        FAIL() << "an unstable step was accepted";
    } catch (const UnstableTimeStep& refused) {
        EXPECT_DOUBLE_EQ(refused.requestedStep(), 3.0 * limit.criticalStep);
        EXPECT_DOUBLE_EQ(refused.criticalStep(), limit.criticalStep);
        EXPECT_NE(std::string(refused.what()).find("Hertz contact"), std::string::npos);
    }
    EXPECT_EQ(system.positions(), before); // nothing moved
    EXPECT_NO_THROW(system.advance(3.0 * limit.criticalStep, 4));
}

TYPED_TEST(CouplingApi, timeStepGuardNamesLubricationWhenItIsStiffest)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.contact.lubrication = true;
    config.contact.roughnessRatio = 1.0e-7; // absurdly smooth: huge damping
    config.fluidViscosity = 1.0e-3;
    System<Dim> system(config);
    system.addParticle(1, Vec<Dim>::Zero(), Vec<Dim>::Zero(), a, 1.1 * a, density);
    const TimeStepLimit limit = system.criticalTimeStep();
    // dt < 2 m / c with c = 6 pi mu a^2 / h_rough, halved (guard default).
    const double m = density * sphereVolume(a);
    EXPECT_NEAR(limit.criticalStep, 0.5 * 2.0 * m / (6.0 * pi * 1.0e-3 * a * a / (1.0e-7 * a)),
                1e-12 * limit.criticalStep);
    EXPECT_NE(limit.mechanism.find("lubrication"), std::string::npos);
    EXPECT_THROW(system.advance(2.0 * limit.criticalStep, 1), UnstableTimeStep);
}

TYPED_TEST(CouplingApi, semiImplicitDragIsStableForStepsMuchLongerThanResponseTime)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.gravity = -9.81 * unit<Dim>(1);
    config.buoyancy = true;
    System<Dim> system(config);
    system.addParticle(1, Vec<Dim>::Zero(), Vec<Dim>::Zero(), a, a, density);
    const double m = system.particleMass(0);
    const double responseTime = 1.0e-8;
    const double K = m / responseTime;
    const Vec<Dim> fluid = 0.01 * unit<Dim>(0);
    const Vec<Dim> pressureForce = 1.0e-9 * unit<Dim>(0);
    system.setFluidForce(0, K, fluid, pressureForce);
    const double dt = 100.0 * responseTime; // explicit Euler would blow up
    const Vec<Dim> weight = (m - 1000.0 * system.particleVolume(0)) * config.gravity;
    const Vec<Dim> terminal = fluid + (weight + pressureForce) / K;
    for (int n = 0; n < 20; ++n) {
        const Vec<Dim> v0 = system.velocities()[0];
        system.advance(dt, 1);
        // Momentum bookkeeping is exact: m dv = (weight + other) dt + drag dt.
        const Vec<Dim> impulse = (weight + pressureForce + system.averageDragForce(0)) * dt;
        EXPECT_NEAR((m * (system.velocities()[0] - v0) - impulse).norm(), 0.0,
                    1e-12 * m * terminal.norm());
    }
    // Terminal velocity u_f + F/K, relative 1e-10.
    EXPECT_NEAR((system.velocities()[0] - terminal).norm(), 0.0, 1e-10 * terminal.norm());
    // The drag then balances the other forces.
    EXPECT_NEAR((system.averageDragForce(0) + weight + pressureForce).norm(), 0.0,
                1e-8 * weight.norm());
}

TYPED_TEST(CouplingApi, dragRelaxationMatchesExactSolutionWithinSubsteps)
{
    // dv/dt = (u_f - v)/tau: v(t) = u_f (1 - exp(-t/tau)), to 1e-12.
    constexpr int Dim = TypeParam::value;
    System<Dim> system{SystemConfig<Dim>{}};
    system.addParticle(1, Vec<Dim>::Zero(), Vec<Dim>::Zero(), a, a, density);
    const double tau = 1.0e-6;
    system.setFluidForce(0, system.particleMass(0) / tau, unit<Dim>(0), Vec<Dim>::Zero());
    system.advance(2.0e-6, 10);
    EXPECT_NEAR(system.velocities()[0].x(), 1.0 - std::exp(-2.0), 1e-12);
}

TYPED_TEST(CouplingApi, addAndRemoveGiveExactCounts)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> system = settlingPile<Dim>(20, 2u);
    EXPECT_EQ(system.size(), 20u);
    system.advance(1.0e-6, 10);
    EXPECT_EQ(system.removeParticles({2, 5, 5, 7}), 3u);
    EXPECT_EQ(system.size(), 17u);
    EXPECT_EQ(system.removeParticlesById({0, 1, 999}), 2u);
    EXPECT_EQ(system.size(), 15u);
    EXPECT_EQ(system.indexOf(0), system.size());
    EXPECT_THROW(system.removeParticles({15}), std::out_of_range);
    system.addParticle(100, 30.0 * a * unit<Dim>(1), Vec<Dim>::Zero(), a, a, density);
    EXPECT_EQ(system.size(), 16u);
    EXPECT_NO_THROW(system.advance(1.0e-6, 10));
    EXPECT_LT(system.indexOf(100), system.size());
}

TYPED_TEST(CouplingApi, particlesLeavingThePeriodicBoxWrap)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> system(periodicAlongX<Dim>());
    system.addParticle(1, 19.5 * a * unit<Dim>(0) + a * unit<Dim>(1), unit<Dim>(0), a, a, density);
    system.advance(1.0e-3, 1000); // moves 1 mm = 3.3 a: crosses the seam
    const double x = system.positions()[0].x();
    EXPECT_GE(x, 0.0);
    EXPECT_LT(x, 20.0 * a);
    EXPECT_NEAR(x, 19.5 * a + 1.0e-3 - 20.0 * a, 1e-12);
}

TYPED_TEST(CouplingApi, collisionAcrossPeriodicSeamConservesMomentum)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config = periodicAlongX<Dim>();
    config.contact.restitution = 0.5;
    System<Dim> system(config);
    const Vec<Dim> y = 10.0 * a * unit<Dim>(1);
    system.addParticle(1, y + 0.5 * a * unit<Dim>(0), -0.1 * unit<Dim>(0), a, a, density);
    system.addParticle(2, y + 18.0 * a * unit<Dim>(0), 0.1 * unit<Dim>(0), a, a, density);
    const double before = system.kineticEnergy();
    system.advance(1.0e-2, 100000); // t_c / 120 per step
    EXPECT_NEAR(system.momentum().norm(), 0.0, 1e-15);
    // They met across the seam and lost energy: e = 0.5 -> E/E0 = 0.25
    // (within 5e-3: the dashpot's first-order step error at t_c/120).
    EXPECT_NEAR(system.kineticEnergy() / before, 0.25, 5e-3);
}

TYPED_TEST(CouplingApi, wallForceStaysNormalAcrossPeriodicSeam)
{
    // A frictionless particle pressed on a floor that spans the periodic
    // box, sliding across the seam within one advance (no list rebuild:
    // large skin): the floor pushes straight up, also while the particle
    // is past the seam and not yet wrapped. The wall piece is a segment
    // (2D) or two triangles (3D), whose ends are at the seam.
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config = periodicAlongX<Dim>();
    config.contact.tangentialModel = TangentialModel::frictionless;
    config.contact.lubrication = true;
    config.fluidViscosity = 1e-3;
    config.rotation = false;
    config.gravity = -9.81 * unit<Dim>(1);
    config.skin = 5.0 * a;
    const double L = 20.0 * a;
    if constexpr (Dim == 2) {
        config.walls.push_back(Wall<2>::segment(Vec2(0.0, 0.0), Vec2(L, 0.0)));
    } else {
        config.walls.push_back(Wall<3>::triangle(Vec3(0, 0, 0), Vec3(L, 0, 0), Vec3(L, 0, L)));
        config.walls.push_back(Wall<3>::triangle(Vec3(0, 0, 0), Vec3(L, 0, L), Vec3(0, 0, L)));
    }
    System<Dim> system(config);
    Vec<Dim> x = 0.999 * a * unit<Dim>(1) + (L - 0.5 * a) * unit<Dim>(0);
    if (Dim == 3) x[2] = 0.5 * L;
    system.addParticle(1, x, 0.5 * unit<Dim>(0), a, 1.05 * a, density);
    const double dt = 0.2 * system.criticalTimeStep().criticalStep;
    // 2 radii of travel at 0.5 m/s: across the seam
    const int steps = int(2.0 * a / 0.5 / dt);
    system.advance(steps * dt, steps);
    EXPECT_LT(system.positions()[0][0], L - 0.5 * a) << "wrapped after crossing";
    EXPECT_NEAR(system.velocities()[0][0], 0.5, 1e-12);
}

TYPED_TEST(CouplingApi, contactDiagnosticsCountOverlaps)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    System<Dim> system(config);
    // A row of three touching spheres, the first also touching the floor.
    for (int i = 0; i < 3; ++i)
        system.addParticle(i,
                           (1.99 * a * i) * unit<Dim>(0) + (i == 0 ? 0.99 : 3.0) * a * unit<Dim>(1),
                           Vec<Dim>::Zero(), a, a, density);
    system.setPosition(1,
                       1.9 * a * unit<Dim>(0) + 0.99 * a * unit<Dim>(1) + 0.5 * a * unit<Dim>(1));
    system.advance(1.0e-9, 1);
    const ContactCounts counts = system.contactCounts();
    const std::vector<int> perParticle = system.contactsPerParticle();
    int total = 0;
    for (int c : perParticle) total += c;
    EXPECT_EQ(std::size_t(total), 2 * counts.particleParticle + counts.particleWall);
    EXPECT_EQ(counts.particleWall, 1u);
    EXPECT_EQ(counts.particleParticle, 1u);
}

// The implicit pressure force's correction between advances: displace()
// moves and kicks a grain without a rebuild when it stays within half the
// skin, and the run then goes on as if the grain had been put there.
TYPED_TEST(CouplingApi, displaceEqualsSettingTheState)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> moved = settlingPile<Dim>(24, 7);
    System<Dim> set = settlingPile<Dim>(24, 7);
    moved.advance(4.0e-6, 40);
    set.advance(4.0e-6, 40);
    const Vec<Dim> dx = 1.0e-3 * a * unit<Dim>(0), dv = 1.0e-3 * unit<Dim>(1);
    for (std::size_t i = 0; i < moved.size(); ++i) {
        moved.displace(i, dx, dv);
        set.setPosition(i, set.positions()[i] + dx);
        set.setVelocity(i, set.velocities()[i] + dv);
    }
    moved.advance(4.0e-6, 40);
    set.advance(4.0e-6, 40);
    for (std::size_t i = 0; i < moved.size(); ++i) {
        const std::size_t j = set.indexOf(moved.ids()[i]);
        ASSERT_LT(j, set.size());
        EXPECT_LT((moved.positions()[i] - set.positions()[j]).norm(), 1e-12 * a)
            << "id " << moved.ids()[i];
        EXPECT_LT((moved.velocities()[i] - set.velocities()[j]).norm(), 1e-9)
            << "id " << moved.ids()[i];
    }
}

// Moved beyond half the skin, the grain's new neighbours are found.
TYPED_TEST(CouplingApi, displaceBeyondTheSkinRebuilds)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false;
    System<Dim> system(config);
    system.addParticle(0, Vec<Dim>::Zero(), Vec<Dim>::Zero(), a, a, density);
    system.addParticle(1, 10.0 * a * unit<Dim>(0), Vec<Dim>::Zero(), a, a, density);
    system.advance(1.0e-9, 1);
    EXPECT_EQ(system.contactCounts().particleParticle, 0u);
    // Particle 0 to 1.9 radii from particle 1: overlapping by 0.1 radius
    const std::size_t i = system.indexOf(0);
    system.displace(i, 8.1 * a * unit<Dim>(0), Vec<Dim>::Zero());
    system.advance(1.0e-9, 1);
    EXPECT_EQ(system.contactCounts().particleParticle, 1u);
}

// The correction respects the walls: a displacement into a wall is cut
// where the surfaces touch (or where the grain already overlaps it), one
// away from it or along it is not; through the listed wall pairs for a
// small displacement, through every wall for a large one.
TYPED_TEST(CouplingApi, displaceIntoAWallIsCutAtContact)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    System<Dim> system(config);
    const Vec<Dim> up = unit<Dim>(1), along = unit<Dim>(0);
    system.addParticle(0, 3.0 * a * up, Vec<Dim>::Zero(), a, a, density); // clear
    system.addParticle(1, 1.02 * a * up + 6.0 * a * along, Vec<Dim>::Zero(), a, a, density);
    system.addParticle(2, 0.9 * a * up + 12.0 * a * along, Vec<Dim>::Zero(), a, a, density);
    system.addParticle(3, 2.0 * a * up + 18.0 * a * along, Vec<Dim>::Zero(), a, a, density);
    system.advance(1.0e-9, 1); // a list: particles 1 and 2 are paired with the wall
    auto height = [&](ParticleId id) { return system.positions()[system.indexOf(id)][1]; };
    // large (every wall): 3a above, moved down 5a, stops touching at a
    EXPECT_NEAR(system.displace(system.indexOf(0), -5.0 * a * up, -up), 3.0 * a, 1e-12 * a);
    EXPECT_NEAR(height(0), a, 1e-12 * a);
    EXPECT_NEAR(system.velocities()[system.indexOf(0)][1], -1.0, 1e-12); // the kick stays
    // small (the listed pair): 1.02a above, moved down 0.1a, stops at a
    EXPECT_NEAR(system.displace(system.indexOf(1), -0.1 * a * up, Vec<Dim>::Zero()), 0.08 * a,
                1e-12 * a);
    EXPECT_NEAR(height(1), a, 1e-12 * a);
    // overlapping already (about 0.9a; the advance pushed it up a little):
    // no deeper, and along the wall free
    const double overlapping = height(2);
    const double x2 = system.positions()[system.indexOf(2)][0];
    const Vec<Dim> step = -0.05 * a * up + 0.05 * a * along;
    EXPECT_NEAR(system.displace(system.indexOf(2), step, Vec<Dim>::Zero()), 0.05 * a, 1e-12 * a);
    EXPECT_NEAR(height(2), overlapping, 1e-12 * a);
    EXPECT_NEAR(system.positions()[system.indexOf(2)][0], x2 + 0.05 * a, 1e-12 * a);
    // away from the wall: as asked
    EXPECT_EQ(system.displace(system.indexOf(3), 0.5 * a * up, Vec<Dim>::Zero()), 0.0);
    EXPECT_NEAR(height(3), 2.5 * a, 1e-12 * a);
}

TYPED_TEST(CouplingApi, nonFiniteStateNamesParticle)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> system{SystemConfig<Dim>{}};
    system.addParticle(41, Vec<Dim>::Zero(), Vec<Dim>::Zero(), a, a, density);
    system.addParticle(42, 5.0 * a * unit<Dim>(0), Vec<Dim>::Zero(), a, a, density);
    EXPECT_NO_THROW(system.checkFinite());
    system.setVelocity(1, Vec<Dim>::Constant(std::nan("")));
    try {
        system.checkFinite();
        FAIL() << "NaN not reported";
    } catch (const NonFiniteState& error) {
        EXPECT_NE(std::string(error.what()).find("id 42"), std::string::npos) << error.what();
    }
}

TYPED_TEST(CouplingApi, restartFromExportedStateIsBitwiseIdentical)
{
    constexpr int Dim = TypeParam::value;
    const double dt = 1.0e-7;
    System<Dim> reference = settlingPile<Dim>(48, 3u);
    reference.advance(3000 * dt, 3000); // settling: lasting contacts
    const SystemState<Dim> state = reference.exportState();
    EXPECT_GT(state.contacts.size(), 0u);
    reference.advance(2000 * dt, 2000);

    System<Dim> restarted = settlingPile<Dim>(1, 9u); // same config, other particles
    restarted.importState(state);
    restarted.advance(2000 * dt, 2000);
    ASSERT_EQ(restarted.size(), reference.size());
    EXPECT_EQ(restarted.ids(), reference.ids());
    EXPECT_EQ(restarted.positions(), reference.positions()); // bitwise
    EXPECT_EQ(restarted.velocities(), reference.velocities());
    EXPECT_EQ(restarted.angularVelocities(), reference.angularVelocities());
}

TYPED_TEST(CouplingApi, identicalRunsAreBitwiseIdentical)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> first = settlingPile<Dim>(48, 4u), second = settlingPile<Dim>(48, 4u);
    first.advance(3000 * 1.0e-7, 3000);
    second.advance(3000 * 1.0e-7, 3000);
    EXPECT_GT(first.exportContactHistory().size(), 0u);
    EXPECT_EQ(first.positions(), second.positions());
    EXPECT_EQ(first.velocities(), second.velocities());
    EXPECT_EQ(first.ids(), second.ids());
}

TYPED_TEST(CouplingApi, contactHistoryImportIsIndependentOfParticleOrder)
{
    // Two spheres in a sliding, spinning contact. The history exported by
    // id from one System, imported where the pair is stored the other way
    // round (j < i), must give the same motion: the stretch is re-expressed
    // for the swapped pair, not copied.
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.contact.normalStiffness = 1.0e3;
    config.contact.frictionCoefficient = 0.8;
    config.sortParticles = false;
    const Vec<Dim> xA = Vec<Dim>::Zero(), xB = 1.98 * a * unit<Dim>(0);
    const Vec<Dim> vA = 0.01 * unit<Dim>(1), vB = -0.005 * unit<Dim>(1) - 0.01 * unit<Dim>(0);
    auto run = [&](bool aFirst, System<Dim>* source, int steps) {
        System<Dim> system(config);
        for (int k = 0; k < 2; ++k) {
            const bool isA = (k == 0) == aFirst;
            const std::size_t from = source ? source->indexOf(isA ? 1 : 2) : 0;
            system.addParticle(isA ? 1 : 2, source ? source->positions()[from] : (isA ? xA : xB),
                               source ? source->velocities()[from] : (isA ? vA : vB), a, a,
                               density);
            if (source) system.setAngularVelocity(k, source->angularVelocities()[from]);
        }
        if (source) system.importContactHistory(source->exportContactHistory());
        system.advance(steps * 2.0e-7, steps);
        return system;
    };
    System<Dim> first = run(true, nullptr, 40); // mid-contact (t_c ~ 200 steps)
    ASSERT_EQ(first.exportContactHistory().size(), 1u);
    const System<Dim> same = run(true, &first, 40);
    const System<Dim> swapped = run(false, &first, 40);
    for (ParticleId id : {1, 2}) {
        const Vec<Dim> expected = same.velocities()[same.indexOf(id)];
        const Vec<Dim> got = swapped.velocities()[swapped.indexOf(id)];
        EXPECT_NEAR((got - expected).norm(), 0.0, 1e-12 * expected.norm()) << "id " << id;
    }
    // And the history matters here: without it the motion differs.
    System<Dim> fresh(config);
    for (ParticleId id : {1, 2}) {
        const std::size_t from = first.indexOf(id);
        fresh.addParticle(id, first.positions()[from], first.velocities()[from], a, a, density);
        fresh.setAngularVelocity(fresh.indexOf(id), first.angularVelocities()[from]);
    }
    fresh.advance(40 * 2.0e-7, 40);
    EXPECT_GT((fresh.velocities()[fresh.indexOf(1)] - same.velocities()[same.indexOf(1)]).norm(),
              1e-6 * same.velocities()[same.indexOf(1)].norm());
}
