// SPDX-License-Identifier: GPL-3.0-or-later
// The active subset of the neighbour list (SystemConfig::activeSkinSubsteps,
// NeighbourList::selectActive): a stirred, lubricated, frictional gas with
// walls, in a closed box and in a periodic slot, gives bitwise the same
// positions, velocities, spins and contact history with the subset as
// without it, while the subset leaves most listed pairs out and is selected
// again within the advances.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

template <class DimConstant>
class ActiveListTest : public ::testing::Test
{};
TYPED_TEST_SUITE(ActiveListTest, Dimensions);

constexpr double a = 3.0e-4, density = 2650.0;

// Soft linear springs with friction and lubrication; a skin of one radius,
// so that most listed pairs are out of reach at any substep
template <int Dim>
SystemConfig<Dim> gas(bool periodic, double activeSkinSubsteps)
{
    SystemConfig<Dim> config;
    config.contact.normalModel = NormalModel::linear;
    config.contact.normalStiffness = 1e3;
    config.contact.restitution = 0.7;
    config.contact.frictionCoefficient = 0.3;
    config.contact.lubrication = true;
    config.contact.roughnessRatio = 1e-2;
    config.fluidViscosity = 1e-3;
    config.gravity = -10.0 * unit<Dim>(1);
    config.boxLower = Vec<Dim>::Constant(-8.0 * a);
    config.boxUpper = Vec<Dim>::Constant(8.0 * a);
    config.boxLower[0] = -20.0 * a;
    config.boxUpper[0] = 20.0 * a;
    for (int k = 0; k < Dim; ++k) {
        if (periodic && k != 1) {
            config.periodic[k] = true;
            continue;
        }
        config.walls.push_back(Wall<Dim>::plane(config.boxLower[k] * unit<Dim>(k), unit<Dim>(k)));
        config.walls.push_back(Wall<Dim>::plane(config.boxUpper[k] * unit<Dim>(k), -unit<Dim>(k)));
    }
    config.skin = a;
    config.activeSkinSubsteps = activeSkinSubsteps;
    return config;
}

// Grains on a jittered lattice moving at up to 0.3 m/s, dragged towards a
// shear flow along x
template <int Dim>
System<Dim> stirredGas(bool periodic, double activeSkinSubsteps)
{
    System<Dim> system(gas<Dim>(periodic, activeSkinSubsteps));
    std::mt19937_64 random(11u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    ParticleId id = 0;
    for (int row = 0; row < 5; ++row)
        for (int column = 0; column < 14; ++column) {
            Vec<Dim> x = Vec<Dim>::Zero(), v = Vec<Dim>::Zero();
            x[0] = -18.0 * a + 2.6 * a * column + 0.2 * a * u(random);
            x[1] = -6.5 * a + 2.6 * a * row + 0.2 * a * u(random);
            if (Dim == 3) x[2] = 4.0 * a * u(random);
            for (int k = 0; k < Dim; ++k) v[k] = 0.3 * u(random);
            const double radius = a * (1.0 + 0.1 * u(random));
            system.addParticle(id++, x, v, radius, 1.05 * radius, density);
        }
    return system;
}

template <int Dim>
void shear(System<Dim>& system)
{
    for (std::size_t i = 0; i < system.size(); ++i) {
        const double y = system.positions()[i][1] / (8.0 * a);
        system.setFluidForce(i, 20.0 * system.particleMass(i), 0.5 * y * unit<Dim>(0),
                             Vec<Dim>::Zero());
    }
}

template <int Dim>
void expectBitwiseTheSame(bool periodic)
{
    System<Dim> with = stirredGas<Dim>(periodic, 16.0), without = stirredGas<Dim>(periodic, 0.0);
    const double dt = 0.3 * without.criticalTimeStep().criticalStep;
    const int fluidSteps = 100, substeps = 50;
    std::size_t contacts = 0, wallContacts = 0;
    for (int step = 0; step < fluidSteps; ++step) {
        for (System<Dim>* s : {&with, &without}) {
            shear(*s);
            s->advance(substeps * dt, substeps);
        }
        ASSERT_EQ(with.size(), without.size());
        for (std::size_t i = 0; i < with.size(); ++i) {
            ASSERT_EQ(with.ids()[i], without.ids()[i]) << "fluid step " << step;
            for (int k = 0; k < Dim; ++k) {
                ASSERT_EQ(with.positions()[i][k], without.positions()[i][k])
                    << "particle " << with.ids()[i] << " at fluid step " << step;
                ASSERT_EQ(with.velocities()[i][k], without.velocities()[i][k])
                    << "particle " << with.ids()[i] << " at fluid step " << step;
            }
            ASSERT_TRUE(with.angularVelocities()[i] == without.angularVelocities()[i])
                << "particle " << with.ids()[i] << " at fluid step " << step;
        }
        const ContactCounts c = without.contactCounts();
        contacts += c.particleParticle;
        wallContacts += c.particleWall;
    }
    const std::vector<ContactHistoryRecord> h1 = with.exportContactHistory(),
                                            h0 = without.exportContactHistory();
    ASSERT_EQ(h1.size(), h0.size());
    for (std::size_t k = 0; k < h0.size(); ++k) {
        EXPECT_EQ(h1[k].particle, h0[k].particle);
        EXPECT_EQ(h1[k].partner, h0[k].partner);
        EXPECT_EQ(h1[k].isWall, h0[k].isWall);
        EXPECT_EQ(h1[k].stretch, h0[k].stretch);
    }
    // The scene touches (contacts counted at the fluid steps' ends: 21-84
    // between grains, 13-32 with walls measured), so a pair left out
    // wrongly would change the results
    EXPECT_GE(contacts, 10u);
    EXPECT_GE(wallContacts, 10u);
    // Selected within the advances, not only at their starts; most listed
    // pairs left out; never without it
    EXPECT_GT(with.activeListSelections(), std::size_t(2 * fluidSteps));
    EXPECT_LT(with.activeListShare(), 0.6);
    EXPECT_EQ(without.activeListSelections(), 0u);
    std::printf("[ figures  ] %dD %s: %zu selections in %d fluid steps, %.0f %% of the listed "
                "pairs visited, %zu builds; %zu grain and %zu wall contacts at the step ends\n",
                Dim, periodic ? "periodic slot" : "closed box", with.activeListSelections(),
                fluidSteps, 100.0 * with.activeListShare(), with.neighbourListBuilds(), contacts,
                wallContacts);
}

} // namespace

TYPED_TEST(ActiveListTest, closedBoxIsBitwiseTheSame)
{
    expectBitwiseTheSame<TypeParam::value>(false);
}

TYPED_TEST(ActiveListTest, periodicSlotIsBitwiseTheSame)
{
    expectBitwiseTheSame<TypeParam::value>(true);
}

// The automatic skin is one apparent radius, less where a periodic length
// must hold twice the list's reach (2 apparent radii plus the skin): a box
// 5.2 radii long leaves 0.5 radius of room, and the System runs there
TYPED_TEST(ActiveListTest, automaticSkinFitsAShortPeriodicBox)
{
    constexpr int Dim = TypeParam::value;
    SystemConfig<Dim> config = gas<Dim>(true, 16.0);
    config.skin = 0.0;
    {
        SystemConfig<Dim> closed = gas<Dim>(false, 16.0);
        closed.skin = 0.0;
        System<Dim> open(closed);
        open.addParticle(0, Vec<Dim>::Zero(), Vec<Dim>::Zero(), a, 1.05 * a, density);
        EXPECT_DOUBLE_EQ(open.automaticSkin(), 1.05 * a);
    }
    for (int k = 0; k < Dim; ++k)
        if (config.periodic[k]) {
            config.boxLower[k] = -2.6 * a;
            config.boxUpper[k] = 2.6 * a;
        }
    System<Dim> system(config);
    system.addParticle(0, -1.2 * a * unit<Dim>(0), 0.1 * unit<Dim>(0), a, 1.05 * a, density);
    system.addParticle(1, 1.2 * a * unit<Dim>(0), -0.1 * unit<Dim>(0), a, 1.05 * a, density);
    EXPECT_NEAR(system.automaticSkin(), 0.5 * a, 1e-3 * a);
    const double dt = 0.3 * system.criticalTimeStep().criticalStep;
    EXPECT_NO_THROW(for (int step = 0; step < 20; ++step) system.advance(50 * dt, 50));
    EXPECT_EQ(system.size(), 2u);
}
