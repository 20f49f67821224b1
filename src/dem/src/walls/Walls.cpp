// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: wall construction and closest-point queries.

#include "slurryDem/walls/Wall.hpp"

#include <algorithm>
#include <stdexcept>

namespace slurry::dem {

template <int Dim>
Wall<Dim> Wall<Dim>::plane(const Vec<Dim>& point, const Vec<Dim>& normal)
{
    const double length = normal.norm();
    if (!(length > 0.0)) throw std::invalid_argument("Wall::plane: zero normal");
    return {WallKind::plane, {point, point, point}, normal / length};
}

template <int Dim>
Wall<Dim> Wall<Dim>::segment(const Vec<Dim>& a, const Vec<Dim>& b)
{
    if (Dim != 2) throw std::invalid_argument("Wall::segment is a 2D wall");
    return {WallKind::segment, {a, b, b}, Vec<Dim>::Zero()};
}

template <int Dim>
Wall<Dim> Wall<Dim>::triangle(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& c)
{
    if (Dim != 3) throw std::invalid_argument("Wall::triangle is a 3D wall");
    return {WallKind::triangle, {a, b, c}, Vec<Dim>::Zero()};
}

namespace {

template <int Dim>
Vec<Dim> closestOnSegment(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& x)
{
    const Vec<Dim> ab = b - a;
    const double length2 = ab.squaredNorm();
    if (length2 == 0.0) return a;
    const double t = std::clamp((x - a).dot(ab) / length2, 0.0, 1.0);
    return a + t * ab;
}

// Closest point on triangle abc by its Voronoi regions (vertex, edge, face).
Vec3 closestOnTriangle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& x)
{
    const Vec3 ab = b - a, ac = c - a, ax = x - a;
    const double d1 = ab.dot(ax), d2 = ac.dot(ax);
    if (d1 <= 0.0 && d2 <= 0.0) return a;

    const Vec3 bx = x - b;
    const double d3 = ab.dot(bx), d4 = ac.dot(bx);
    if (d3 >= 0.0 && d4 <= d3) return b;

    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + ab * (d1 / (d1 - d3));

    const Vec3 cx = x - c;
    const double d5 = ab.dot(cx), d6 = ac.dot(cx);
    if (d6 >= 0.0 && d5 <= d6) return c;

    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + ac * (d2 / (d2 - d6));

    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && d4 >= d3 && d5 >= d6)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));

    const double denominator = 1.0 / (va + vb + vc);
    return a + ab * (vb * denominator) + ac * (vc * denominator);
}

} // namespace

template <int Dim>
Vec<Dim> closestPointBounded(const Wall<Dim>& wall, const Vec<Dim>& x)
{
    switch (wall.kind) {
    case WallKind::plane:
        break; // closestPoint, inline
    case WallKind::segment:
        return closestOnSegment<Dim>(wall.vertex[0], wall.vertex[1], x);
    case WallKind::triangle:
        if constexpr (Dim == 3)
            return closestOnTriangle(wall.vertex[0], wall.vertex[1], wall.vertex[2], x);
        break;
    }
    return x;
}

template <int Dim>
void wallBounds(const Wall<Dim>& wall, Vec<Dim>& lower, Vec<Dim>& upper)
{
    const int corners = wall.kind == WallKind::triangle ? 3 : 2;
    lower = wall.vertex[0];
    upper = wall.vertex[0];
    for (int k = 1; k < corners; ++k) {
        lower = lower.cwiseMin(wall.vertex[k]);
        upper = upper.cwiseMax(wall.vertex[k]);
    }
}

template struct Wall<2>;
template struct Wall<3>;
template Vec2 closestPointBounded<2>(const Wall<2>&, const Vec2&);
template Vec3 closestPointBounded<3>(const Wall<3>&, const Vec3&);
template void wallBounds<2>(const Wall<2>&, Vec2&, Vec2&);
template void wallBounds<3>(const Wall<3>&, Vec3&, Vec3&);

} // namespace slurry::dem
