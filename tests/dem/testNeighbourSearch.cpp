// SPDX-License-Identifier: GPL-3.0-or-later
// The cell list finds exactly the pairs a brute-force search finds, on
// seeded random sets (2D, 3D, polydisperse, periodic, tiny periodic boxes),
// and history survives rebuilds.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <utility>

using namespace slurry::dem;
using namespace slurry::dem::test;

namespace {

struct Scene
{
    int count;
    double smallest, largest; // radius range (polydisperse if different)
    double boxLength;
    int periodicAxes; // the first n axes are periodic
    bool boxGiven;
};

template <int Dim>
Particles<Dim> randomParticles(const Scene& scene, std::mt19937_64& random)
{
    std::uniform_real_distribution<double> coordinate(0.0, scene.boxLength);
    std::uniform_real_distribution<double> radius(scene.smallest, scene.largest);
    Particles<Dim> p;
    for (int i = 0; i < scene.count; ++i) {
        Vec<Dim> x;
        for (int a = 0; a < Dim; ++a) x[a] = coordinate(random);
        const double r = radius(random);
        p.id.push_back(i);
        p.radius.push_back(r);
        p.apparentRadius.push_back(1.1 * r);
        p.position.push_back(x);
    }
    return p;
}

template <int Dim>
void expectListEqualsBruteForce(const Scene& scene, unsigned seed)
{
    std::mt19937_64 random(seed);
    const Particles<Dim> p = randomParticles<Dim>(scene, random);
    PeriodicBox<Dim> box;
    if (scene.boxGiven) {
        box.lower = Vec<Dim>::Zero();
        box.upper = Vec<Dim>::Constant(scene.boxLength);
    }
    for (int a = 0; a < scene.periodicAxes; ++a) box.periodic[a] = true;
    const double skin = 0.3 * scene.smallest;
    const double reach = 2.0 * 1.1 * scene.largest + skin;

    NeighbourList<Dim> list;
    list.bin(p.position, box, reach);
    list.build(p, p.apparentRadius, box, {}, skin);

    std::set<std::pair<Index, Index>> found, expected;
    for (Index i = 0; i < Index(p.size()); ++i)
        for (Index k = list.pairStart[i]; k < list.pairStart[i + 1]; ++k) {
            const bool fresh = found.insert({i, list.pairPartner[k]}).second;
            EXPECT_TRUE(fresh) << "pair listed twice";
            EXPECT_GT(list.pairPartner[k], i);
        }
    for (Index i = 0; i < Index(p.size()); ++i)
        for (Index j = i + 1; j < Index(p.size()); ++j) {
            const double cutoff = p.apparentRadius[i] + p.apparentRadius[j] + skin;
            if (box.minimumImage(p.position[i] - p.position[j]).squaredNorm() < cutoff * cutoff)
                expected.insert({i, j});
        }
    EXPECT_GT(expected.size(), 0u);
    EXPECT_EQ(found, expected) << "seed " << seed;
}

template <class DimConstant>
class NeighbourSearch : public ::testing::Test
{};
TYPED_TEST_SUITE(NeighbourSearch, Dimensions);

} // namespace

TYPED_TEST(NeighbourSearch, monodisperseOpenBoxEqualsBruteForce)
{
    for (unsigned seed : {1u, 2u, 3u})
        expectListEqualsBruteForce<TypeParam::value>({600, 1.0, 1.0, 30.0, 0, false}, seed);
}

TYPED_TEST(NeighbourSearch, polydisperseEqualsBruteForce)
{
    for (unsigned seed : {4u, 5u})
        expectListEqualsBruteForce<TypeParam::value>({600, 0.3, 2.0, 30.0, 0, true}, seed);
}

TYPED_TEST(NeighbourSearch, periodicEqualsBruteForce)
{
    constexpr int Dim = TypeParam::value;
    for (int axes = 1; axes <= Dim; ++axes)
        expectListEqualsBruteForce<Dim>({600, 0.5, 1.5, 25.0, axes, true}, 10u + axes);
}

TYPED_TEST(NeighbourSearch, tinyPeriodicBoxWithTwoCellsEqualsBruteForce)
{
    // 2 cells per axis: the stencil must not visit a cell twice.
    expectListEqualsBruteForce<TypeParam::value>({40, 1.0, 1.0, 10.0, TypeParam::value, true}, 20u);
}

TYPED_TEST(NeighbourSearch, wallPairsEqualBruteForce)
{
    constexpr int Dim = TypeParam::value;
    std::mt19937_64 random(30u);
    const Scene scene{500, 0.5, 1.0, 20.0, 0, true};
    const Particles<Dim> p = randomParticles<Dim>(scene, random);
    std::vector<Wall<Dim>> walls;
    walls.push_back(Wall<Dim>::plane(Vec<Dim>::Constant(1.0), unit<Dim>(1)));
    std::uniform_real_distribution<double> coordinate(0.0, scene.boxLength);
    auto randomPoint = [&] {
        Vec<Dim> x;
        for (int a = 0; a < Dim; ++a) x[a] = coordinate(random);
        return x;
    };
    for (int w = 0; w < 20; ++w) {
        const Vec<Dim> a = randomPoint();
        const Vec<Dim> b = a + 0.2 * (randomPoint() - a);
        if constexpr (Dim == 2)
            walls.push_back(Wall<Dim>::segment(a, b));
        else
            walls.push_back(Wall<Dim>::triangle(a, b, a + 0.2 * (randomPoint() - a)));
    }
    PeriodicBox<Dim> box;
    box.upper = Vec<Dim>::Constant(scene.boxLength);
    const double skin = 0.1;
    NeighbourList<Dim> list;
    list.bin(p.position, box, 2.0 * 1.1 * scene.largest + skin);
    list.build(p, p.apparentRadius, box, walls, skin);
    std::set<std::pair<Index, Index>> found, expected;
    for (std::size_t k = 0; k < list.wallParticle.size(); ++k)
        found.insert({list.wallParticle[k], list.wallIndex[k]});
    for (Index i = 0; i < Index(p.size()); ++i)
        for (Index w = 0; w < Index(walls.size()); ++w) {
            const double cutoff = p.apparentRadius[i] + skin;
            if ((closestPoint(walls[w], p.position[i]) - p.position[i]).squaredNorm() <
                cutoff * cutoff)
                expected.insert({i, w});
        }
    EXPECT_GT(expected.size(), 20u);
    EXPECT_EQ(found, expected);
}

TYPED_TEST(NeighbourSearch, stickingContactKeepsHistoryAcrossRebuilds)
{
    // A sphere held on an incline by static friction, while a far particle
    // flies through the box and forces many rebuilds and re-sorts. If the
    // spring stretch were lost at a rebuild the sphere would creep down.
    constexpr int Dim = TypeParam::value;
    const double a = 3.0e-4, theta = 0.3, g = 9.81;
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.gravity = g * (std::sin(theta) * unit<Dim>(0) - std::cos(theta) * unit<Dim>(1));
    config.contact.normalStiffness = 1.0e3;
    config.contact.restitution = 0.3;
    config.contact.frictionCoefficient = 0.5;
    config.rotation = false;
    config.walls.push_back(Wall<Dim>::plane(Vec<Dim>::Zero(), unit<Dim>(1)));
    config.skin = 0.05 * a;
    System<Dim> system(config);
    // The flyer is added first, so it precedes the sphere before sorting.
    system.addParticle(2, 20.0 * a * unit<Dim>(1) - 30.0 * a * unit<Dim>(0),
                       Vec<Dim>(0.5 * unit<Dim>(0) + 0.0 * unit<Dim>(1)), a, a, 2650.0);
    const double m = 2650.0 * sphereVolume(a);
    system.addParticle(1, (a - m * g * std::cos(theta) / 1.0e3) * unit<Dim>(1), Vec<Dim>::Zero(), a,
                       a, 2650.0);
    const double dt = 1.0e-6;
    system.advance(2000 * dt, 2000);
    const std::size_t sphere = system.indexOf(1);
    const double x0 = system.positions()[sphere].x();
    const std::size_t buildsBefore = system.neighbourListBuilds();
    system.advance(20000 * dt, 20000);
    EXPECT_GT(system.neighbourListBuilds() - buildsBefore, 100u);
    // Creep from one lost stretch is m g sin / k_t ~ 1e-8 m; 100 rebuilds
    // would move it ~1e-6 m. Bound: 1e-9 m.
    EXPECT_LT(std::abs(system.positions()[system.indexOf(1)].x() - x0), 1e-9);
}
