// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: particle storage as struct-of-arrays (one array
// per quantity, as Cabana does), so loops stream through what they use.

#pragma once

#include "slurryDem/core/Types.hpp"

#include <cstddef>
#include <vector>

namespace slurry::dem {

template <int Dim>
struct Particles
{
    std::vector<ParticleId> id;
    std::vector<double> radius;         // real (contact) radius
    std::vector<double> apparentRadius; // lubrication reach, >= radius
    std::vector<double> inverseMass;
    std::vector<double> inverseInertia;
    std::vector<Vec<Dim>> position;
    std::vector<Vec<Dim>> velocity;
    std::vector<Vec<Dim>> force; // all but drag, at the current step
    std::vector<Spin<Dim>> angularVelocity;
    std::vector<Spin<Dim>> torque;

    // Fluid coupling, held over the substeps of one fluid step. Allocated
    // only once the coupling sets a fluid force (dry runs do not pay).
    std::vector<double> dragCoefficient; // K [kg/s]: drag = K (u_f - v)
    std::vector<Vec<Dim>> fluidVelocity; // u_f at the particle
    std::vector<Vec<Dim>> externalForce; // other fluid forces
    std::vector<Vec<Dim>> dragImpulse;   // drag actually applied, summed

    std::size_t size() const { return id.size(); }
    bool hasFluidForces() const { return !dragCoefficient.empty(); }

    // Apply f to every per-particle array (reordering, compaction, ...).
    template <class F>
    void forEachArray(F&& f)
    {
        f(id);
        f(radius);
        f(apparentRadius);
        f(inverseMass);
        f(inverseInertia);
        f(position);
        f(velocity);
        f(force);
        f(angularVelocity);
        f(torque);
        if (hasFluidForces()) {
            f(dragCoefficient);
            f(fluidVelocity);
            f(externalForce);
            f(dragImpulse);
        }
    }

    // Bytes held by the arrays (capacity, not size).
    std::size_t bytes() const
    {
        std::size_t total = 0;
        auto add = [&total](const auto& v) { total += v.capacity() * sizeof(v[0]); };
        add(id);
        add(radius);
        add(apparentRadius);
        add(inverseMass);
        add(inverseInertia);
        add(position);
        add(velocity);
        add(force);
        add(angularVelocity);
        add(torque);
        add(dragCoefficient);
        add(fluidVelocity);
        add(externalForce);
        add(dragImpulse);
        return total;
    }
};

} // namespace slurry::dem
