// SPDX-License-Identifier: GPL-3.0-or-later
// Exact free flight (SystemConfig::exactFreeFlight): the closed-form motion
// against the substeps, a suspension and a dense pack against the same
// systems without it, a head-on approach that must not be frozen through,
// the momentum given to the fluid, and bitwise restart.

#include "TestHelpers.hpp"

#include "slurryDem/system/FreeFlight.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

template <class DimConstant>
class FreeFlightTest : public ::testing::Test
{};
TYPED_TEST_SUITE(FreeFlightTest, Dimensions);

constexpr double a = 3.0e-4, density = 2650.0;
constexpr double dtFluid = 1.2e-4;
constexpr int substeps = 200; // 0.6 us: within the linear contact's critical step

// A periodic slot between two walls (y = 0 and y = 16 a) with lubricated
// linear contacts, gravity across it, as in the channel tutorials.
template <int Dim>
SystemConfig<Dim> slot(bool flight)
{
    SystemConfig<Dim> config;
    config.gravity = -9.81 * unit<Dim>(1);
    config.buoyancy = true;
    config.contact.normalModel = NormalModel::linear;
    config.contact.normalStiffness = 1e4;
    config.contact.frictionCoefficient = 0.5;
    config.contact.lubrication = true;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    config.walls.push_back(Wall<Dim>::plane(16.0 * a * unit<Dim>(1), unit<Dim>(1)));
    config.boxLower = Vec<Dim>::Constant(-2.0 * a);
    config.boxUpper = Vec<Dim>::Constant(40.0 * a);
    config.boxLower[1] = -a;
    config.boxUpper[1] = 17.0 * a;
    if (Dim == 3) config.boxUpper[Dim - 1] = 10.0 * a; // 12 radii deep
    config.periodic[0] = true;
    if (Dim == 3) config.periodic[Dim - 1] = true;
    config.exactFreeFlight = flight;
    return config;
}

// Grains on a lattice of the given spacing (in radii), jittered by a share
// of the room between them, with random velocities up to speed, filling
// the slot, or only its lower rows (a bed) when rows > 0.
template <int Dim>
System<Dim> suspension(bool flight, double spacing, unsigned seed, int rows = 0,
                       double jitterShare = 1.0, double speed = 0.05)
{
    System<Dim> system(slot<Dim>(flight));
    std::mt19937_64 random(seed);
    std::uniform_real_distribution<double> jitter(-1.0, 1.0);
    const double room = 0.5 * (spacing - 2.1) * a * jitterShare;
    const int across = int(15.0 / spacing), along = int(42.0 / spacing);
    const int deep = Dim == 3 ? int(12.0 / spacing) : 1;
    ParticleId id = 0;
    for (int r = 0; r < (rows > 0 ? rows : across); ++r)
        for (int c = 0; c < along; ++c)
            for (int d = 0; d < deep; ++d) {
                Vec<Dim> x = Vec<Dim>::Zero();
                x[0] = -2.0 * a + (c + 0.5) * spacing * a + room * jitter(random);
                x[1] = 1.1 * a + room + r * spacing * a + room * jitter(random);
                if (Dim == 3)
                    x[Dim - 1] = -2.0 * a + (d + 0.5) * spacing * a + room * jitter(random);
                const Vec<Dim> v =
                    speed * Vec<Dim>::NullaryExpr([&](int) { return jitter(random); });
                system.addParticle(id++, x, v, a * (1.0 + 0.05 * std::abs(jitter(random))),
                                   1.05 * a, density);
            }
    return system;
}

// The coupling's call: drag towards a parabolic flow across the slot
template <int Dim>
void setFluid(System<Dim>& system, double mean)
{
    const double width = 16.0 * a;
    for (std::size_t i = 0; i < system.size(); ++i) {
        const double y = std::clamp(system.positions()[i][1] / width, 0.0, 1.0);
        const double rate = 20.0; // K/m [1/s]: a response time of 50 ms
        const double K = rate * system.particleMass(i);
        system.setFluidForce(i, K, 6.0 * mean * y * (1.0 - y) * unit<Dim>(0), Vec<Dim>::Zero());
    }
}

template <int Dim>
std::vector<Vec<Dim>> byId(const System<Dim>& system, const std::vector<Vec<Dim>>& values)
{
    std::vector<Vec<Dim>> out(system.size());
    for (std::size_t i = 0; i < system.size(); ++i) out[std::size_t(system.ids()[i])] = values[i];
    return out;
}

// Largest difference between two systems with the same ids
template <int Dim>
double largestDifference(const System<Dim>& one, const System<Dim>& other,
                         const std::vector<Vec<Dim>>& (System<Dim>::*field)() const)
{
    const std::vector<Vec<Dim>> x = byId(one, (one.*field)()), y = byId(other, (other.*field)());
    double largest = 0.0;
    for (std::size_t k = 0; k < x.size(); ++k) largest = std::max(largest, (x[k] - y[k]).norm());
    return largest;
}

} // namespace

// The closed form against the substeps of a lone grain (drag, gravity and
// a held force): the integrator converges to it as dt^2, so within 1e-9 of
// the displacement and of the velocity change; the frozen share is all.
TYPED_TEST(FreeFlightTest, loneGrainFollowsTheClosedForm)
{
    constexpr int Dim = TypeParam::value;
    for (bool flight : {false, true}) {
        SystemConfig<Dim> config = slot<Dim>(flight);
        config.walls.clear();
        System<Dim> system(config);
        const Vec<Dim> x0 = 5.0 * a * unit<Dim>(1), v0 = 0.3 * unit<Dim>(0) - 0.1 * unit<Dim>(1);
        system.addParticle(0, x0, v0, a, 1.05 * a, density);
        const double m = system.particleMass(0), rate = 40.0;
        const Vec<Dim> u = 0.8 * unit<Dim>(0), held = 2e-6 * unit<Dim>(0);
        system.setFluidForce(0, rate * m, u, held);
        system.advance(dtFluid, substeps);
        // The closed form, independently: weight less buoyancy plus the held force
        const Vec<Dim> g = config.gravity * (1.0 - 1000.0 / density);
        const Vec<Dim> aHeld = held / m + g, vInf = u + aHeld / rate;
        const double decay = std::exp(-rate * dtFluid);
        const Vec<Dim> v = vInf + (v0 - vInf) * decay;
        const Vec<Dim> x = x0 + vInf * dtFluid + (v0 - vInf) * (1.0 - decay) / rate;
        EXPECT_LT((system.positions()[0] - x).norm(), 1e-9 * (x - x0).norm()) << flight;
        EXPECT_LT((system.velocities()[0] - v).norm(), 1e-9 * (v - v0).norm()) << flight;
        // The fluid gets minus the drag: m dv less the other forces' impulse
        const Vec<Dim> drag = (m * (v - v0) - (m * aHeld) * dtFluid) / dtFluid;
        EXPECT_LT((system.averageDragForce(0) - drag).norm(), 1e-9 * drag.norm()) << flight;
        const double share = system.freeFlightStatistics().frozenShare();
        EXPECT_EQ(share, flight ? 1.0 : 0.0);
    }
}

// A dilute suspension (grains 4 radii apart, sheared by the flow, no
// collision within the 50 fluid steps): most grain substeps are frozen,
// and every grain ends where the substeps put it, within 1e-9 m (3e-6
// radii), its velocity within 1e-6 m/s, the drag on the fluid within 1e-6.
// (With collisions, the suspension is chaotic: the substeps alone differ by
// 1e-3 m/s after 50 steps when only the list's rebuilds change.)
TYPED_TEST(FreeFlightTest, dilateSuspensionMatchesTheSubsteps)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> with = suspension<Dim>(true, 4.0, 3u, 0, 0.3, 0.01);
    System<Dim> without = suspension<Dim>(false, 4.0, 3u, 0, 0.3, 0.01);
    for (int step = 0; step < 50; ++step)
        for (System<Dim>* s : {&with, &without}) {
            setFluid(*s, 0.5);
            s->advance(dtFluid, substeps);
        }
    EXPECT_GT(with.freeFlightStatistics().frozenShare(), 0.5);
    EXPECT_LT(largestDifference(with, without, &System<Dim>::positions), 1e-9);
    EXPECT_LT(largestDifference(with, without, &System<Dim>::velocities), 1e-6);
    // The drag the fluid gets, summed
    Vec<Dim> dragWith = Vec<Dim>::Zero(), dragWithout = Vec<Dim>::Zero();
    for (std::size_t i = 0; i < with.size(); ++i) {
        dragWith += with.averageDragForce(i);
        dragWithout += without.averageDragForce(i);
    }
    EXPECT_LT((dragWith - dragWithout).norm(), 1e-6 * dragWithout.norm());
}

// A dense bed (grains 2.3 radii apart, lasting contacts with the floor and
// each other, lubrication) sheared by the flow: few grains can be frozen,
// and the bed's mean velocity after 30 fluid steps agrees within 1e-3 of
// itself (the bed is chaotic: rounding differences grow over the run).
TYPED_TEST(FreeFlightTest, denseBedMatchesTheSubsteps)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> with = suspension<Dim>(true, 2.3, 5u, 3),
                without = suspension<Dim>(false, 2.3, 5u, 3);
    for (int step = 0; step < 30; ++step)
        for (System<Dim>* s : {&with, &without}) {
            setFluid(*s, 0.5);
            s->advance(dtFluid, substeps);
        }
    auto mean = [](const System<Dim>& s) {
        Vec<Dim> sum = Vec<Dim>::Zero();
        for (const Vec<Dim>& v : s.velocities()) sum += v;
        return Vec<Dim>(sum / double(s.size()));
    };
    EXPECT_LT((mean(with) - mean(without)).norm(), 1e-3 * mean(without).norm())
        << "mean velocity " << mean(without).transpose() << " share "
        << with.freeFlightStatistics().frozenShare();
    EXPECT_LT(with.freeFlightStatistics().frozenShare(), 0.5);
}

// Two grains 3 radii apart closing at 1 m/s meet within a fluid step: the
// bound must keep both out of free flight, so the collision is the
// substeps' own (the same velocities after the bounce).
TYPED_TEST(FreeFlightTest, approachingPairIsNotFrozenThroughItsCollision)
{
    constexpr int Dim = TypeParam::value;
    std::vector<Vec<Dim>> after[2];
    for (bool flight : {false, true}) {
        System<Dim> system(slot<Dim>(flight));
        const Vec<Dim> centre = 8.0 * a * unit<Dim>(1) + 10.0 * a * unit<Dim>(0);
        system.addParticle(0, centre - 1.5 * a * unit<Dim>(0), 0.5 * unit<Dim>(0), a, 1.05 * a,
                           density);
        system.addParticle(1, centre + 1.5 * a * unit<Dim>(0), -0.5 * unit<Dim>(0), a, 1.05 * a,
                           density);
        for (int step = 0; step < 10; ++step) {
            for (std::size_t i = 0; i < 2; ++i)
                system.setFluidForce(i, 0.0, Vec<Dim>::Zero(), Vec<Dim>::Zero());
            system.advance(dtFluid, substeps);
        }
        after[flight] = byId(system, system.velocities());
        EXPECT_LT(after[flight][0][0], 0.0) << "grain 0 did not bounce back, flight " << flight;
    }
    for (int k = 0; k < 2; ++k) EXPECT_LT((after[0][k] - after[1][k]).norm(), 1e-9);
}

// A restart from the exported state continues bitwise with free flight on
TYPED_TEST(FreeFlightTest, restartIsBitwise)
{
    constexpr int Dim = TypeParam::value;
    System<Dim> reference = suspension<Dim>(true, 3.0, 7u);
    for (int step = 0; step < 10; ++step) {
        setFluid(reference, 0.5);
        reference.advance(dtFluid, substeps);
    }
    System<Dim> restarted(slot<Dim>(true));
    restarted.importState(reference.exportState());
    for (int step = 0; step < 10; ++step)
        for (System<Dim>* s : {&reference, &restarted}) {
            setFluid(*s, 0.5);
            s->advance(dtFluid, substeps);
        }
    EXPECT_EQ(restarted.positions(), reference.positions());
    EXPECT_EQ(restarted.velocities(), reference.velocities());
}
