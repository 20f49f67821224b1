// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: full state of a System for exact restart.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace slurry::dem {

// Tangential spring stretch of one contact, keyed by particle ids, so it
// survives any reordering. For a wall contact, partner is the wall's index
// in SystemConfig::walls and isWall is true. In 2D the stretch is stored in
// stretch[0] (along perp(n), n from partner to particle); in 3D as a vector.
struct ContactHistoryRecord
{
    ParticleId particle;
    std::int64_t partner;
    bool isWall;
    std::array<double, 3> stretch;
};

// Everything that determines the future of a System, in its internal
// order, so that import + advance gives bitwise the same result as if the
// run had never stopped.
template <int Dim>
struct SystemState
{
    double time = 0.0;
    std::vector<ParticleId> id;
    std::vector<double> radius, apparentRadius, inverseMass, inverseInertia;
    std::vector<Vec<Dim>> position, velocity, force, referencePosition;
    std::vector<Spin<Dim>> angularVelocity, torque;
    bool forcesValid = false;
    std::vector<ContactHistoryRecord> contacts;
};

} // namespace slurry::dem
