// SPDX-License-Identifier: GPL-3.0-or-later
// Walls: closest points against dense sampling, and a floor made of wall
// pieces acting like one plane where the pieces meet.

#include "TestHelpers.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace slurry::dem;
using namespace slurry::dem::test;

TEST(Walls, triangleClosestPointBeatsDenseSampling)
{
    std::mt19937_64 random(7u);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    auto point = [&] { return Vec3(u(random), u(random), u(random)); };
    for (int trial = 0; trial < 50; ++trial) {
        const Wall<3> wall = Wall<3>::triangle(point(), point(), point());
        const Vec3 x = 2.0 * point();
        const Vec3 q = closestPoint(wall, x);
        // q lies in the triangle: barycentric coordinates in [0, 1].
        const Vec3 &a = wall.vertex[0], &b = wall.vertex[1], &c = wall.vertex[2];
        const Vec3 n = (b - a).cross(c - a);
        EXPECT_NEAR((q - a).dot(n), 0.0, 1e-12 * n.norm());
        const double area = n.squaredNorm();
        const double beta = (q - a).cross(c - a).dot(n) / area;  // weight of b
        const double gamma = (b - a).cross(q - a).dot(n) / area; // weight of c
        EXPECT_GE(beta, -1e-9);
        EXPECT_GE(gamma, -1e-9);
        EXPECT_LE(beta + gamma, 1.0 + 1e-9);
        // No sample of the triangle is closer (grid of 200 x 200, up to
        // the grid's own spacing).
        double best = 1e300;
        const int m = 200;
        for (int i = 0; i <= m; ++i)
            for (int j = 0; i + j <= m; ++j)
                best = std::min(
                    best, (a + (b - a) * (double(i) / m) + (c - a) * (double(j) / m) - x).norm());
        EXPECT_LE((q - x).norm(), best + 1e-12);
        EXPECT_GE((q - x).norm(), best - 0.02);
    }
}

TEST(Walls, segmentClosestPointIsClampedProjection)
{
    const Wall<2> wall = Wall<2>::segment(Vec2(0.0, 0.0), Vec2(2.0, 0.0));
    EXPECT_EQ(closestPoint(wall, Vec2(1.0, 3.0)), Vec2(1.0, 0.0));
    EXPECT_EQ(closestPoint(wall, Vec2(-1.0, 3.0)), Vec2(0.0, 0.0));
    EXPECT_EQ(closestPoint(wall, Vec2(5.0, -1.0)), Vec2(2.0, 0.0));
    EXPECT_THROW(Wall<2>::triangle(Vec2::Zero(), Vec2::Zero(), Vec2::Zero()),
                 std::invalid_argument);
    EXPECT_THROW(Wall<3>::segment(Vec3::Zero(), Vec3::Zero()), std::invalid_argument);
}

namespace {

// Height at which a sphere settles on a floor built from `walls`.
template <int Dim>
double restingHeight(const std::vector<Wall<Dim>>& walls, const Vec<Dim>& start)
{
    SystemConfig<Dim> config;
    config.contact.lubrication = false; // dry unless the test says otherwise
    config.gravity = -9.81 * unit<Dim>(1);
    config.contact.restitution = 0.2;
    config.contact.normalStiffness = 1.0e3;
    config.walls = walls;
    System<Dim> system(config);
    system.addParticle(1, start, Vec<Dim>::Zero(), 3.0e-4, 3.0e-4, 2650.0);
    system.advance(0.05, 50000);
    return system.positions()[0].y();
}

} // namespace

TEST(Walls, sphereOnSharedVertexOfTwoSegmentsFeelsOneContact)
{
    const double a = 3.0e-4;
    const Vec2 start(0.0, a);
    const double onPlane = restingHeight<2>({Wall<2>::plane(Vec2::Zero(), Vec2(0.0, 1.0))}, start);
    const double onPieces = restingHeight<2>({Wall<2>::segment(Vec2(-1e-3, 0.0), Vec2(0.0, 0.0)),
                                              Wall<2>::segment(Vec2(0.0, 0.0), Vec2(1e-3, 0.0))},
                                             start);
    // Overlap m g / k ~ 3e-9 m; a doubled contact would halve it. 1e-12 m.
    EXPECT_LT(a - onPlane, 4e-9);
    EXPECT_NEAR(onPieces, onPlane, 1e-12);
}

TEST(Walls, sphereOnSharedEdgeOfTwoTrianglesFeelsOneContact)
{
    const double a = 3.0e-4, L = 1e-3;
    const Vec3 start(0.0, a, 0.0);
    // Square floor y = 0 split along its diagonal through the origin.
    const Vec3 p0(-L, 0.0, -L), p1(L, 0.0, -L), p2(L, 0.0, L), p3(-L, 0.0, L);
    const double onPlane =
        restingHeight<3>({Wall<3>::plane(Vec3::Zero(), Vec3(0.0, 1.0, 0.0))}, start);
    const double onPieces =
        restingHeight<3>({Wall<3>::triangle(p0, p1, p2), Wall<3>::triangle(p0, p2, p3)}, start);
    EXPECT_NEAR(onPieces, onPlane, 1e-12);
}
