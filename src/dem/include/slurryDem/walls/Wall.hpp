// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: static walls. Planes in 2D and 3D, line segments in
// 2D, triangles in 3D; the coupling builds a list of them from the mesh's
// wall patches. Contacts use the closest point of the wall to the centre.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <array>
#include <vector>

namespace slurry::dem {

enum class WallKind { plane, segment, triangle };

template <int Dim>
struct Wall
{
    WallKind kind;
    std::array<Vec<Dim>, 3> vertex; // plane: a point; segment: 2; triangle: 3
    Vec<Dim> normal;                // plane only (unit)

    // Infinite plane through point with the given normal (either side acts).
    static Wall plane(const Vec<Dim>& point, const Vec<Dim>& normal);
    // Line segment a-b (2D only).
    static Wall segment(const Vec<Dim>& a, const Vec<Dim>& b);
    // Triangle a-b-c (3D only).
    static Wall triangle(const Vec<Dim>& a, const Vec<Dim>& b, const Vec<Dim>& c);

    bool isBounded() const { return kind != WallKind::plane; }
};

// Point of a segment or triangle closest to x.
template <int Dim>
Vec<Dim> closestPointBounded(const Wall<Dim>& wall, const Vec<Dim>& x);

// Point of the wall closest to x (planes inline: the contact loop's case).
template <int Dim>
inline Vec<Dim> closestPoint(const Wall<Dim>& wall, const Vec<Dim>& x)
{
    if (wall.kind == WallKind::plane) return x - wall.normal * wall.normal.dot(x - wall.vertex[0]);
    return closestPointBounded(wall, x);
}

// Axis-aligned bounds of a bounded wall.
template <int Dim>
void wallBounds(const Wall<Dim>& wall, Vec<Dim>& lower, Vec<Dim>& upper);

} // namespace slurry::dem
