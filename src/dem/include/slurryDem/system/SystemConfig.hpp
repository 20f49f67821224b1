// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: everything a System needs to know up front, as a
// plain struct the coupling fills from constant/demProperties.

#pragma once

#include "slurryDem/contact/ContactSettings.hpp"
#include "slurryDem/core/PeriodicBox.hpp"
#include "slurryDem/system/TimeStepGuard.hpp"
#include "slurryDem/walls/Wall.hpp"

#include <array>
#include <vector>

namespace slurry::dem {

template <int Dim>
struct SystemConfig
{
    Vec<Dim> gravity = Vec<Dim>::Zero(); // [m/s^2]

    double fluidDensity = 1000.0;   // [kg/m^3], used by buoyancy only
    double fluidViscosity = 1.0e-3; // [Pa s], used by lubrication only
    // Add -rho_f V g to every particle. Leave off when the coupling passes
    // the pressure-gradient force itself (it contains the buoyancy).
    bool buoyancy = false;

    ContactSettings contact;
    std::vector<Wall<Dim>> walls;

    // Box [lower, upper). Needed along periodic axes; elsewhere optional
    // (it only shapes the cell grid; particles may leave it).
    Vec<Dim> boxLower = Vec<Dim>::Zero();
    Vec<Dim> boxUpper = Vec<Dim>::Zero();
    std::array<bool, Dim> periodic{};

    // Neighbour-list skin [m]; <= 0: the largest apparent radius.
    double skin = 0.0;

    // Integrate rotation (off: particles slide without rolling).
    bool rotation = true;

    // Exact free flight: at every advance, particles that provably cannot
    // reach a neighbour or a wall within the fluid step (closed-form reach
    // bounds, FreeFlight.hpp) skip the substeps and move by the exact
    // solution of drag and the held forces; the others take the substeps.
    // Needs fluid forces (a dry System ignores it). With an automatic skin
    // (skin <= 0) in a serial System the skin is sized to the step's motion.
    bool exactFreeFlight = false;

    // The active subset of the neighbour list (NeighbourList::selectActive):
    // within an advance the force loops visit only the pairs within the
    // reach plus an active skin of this many substeps of the fastest
    // particle's motion, selected again when a particle has moved half of
    // it. Bitwise the same results; <= 0: off (every listed pair, every
    // substep).
    double activeSkinSubsteps = 16.0;

    // Re-sort particle arrays in cell order at list rebuilds (locality).
    // Indices then change at rebuilds; ids never do.
    bool sortParticles = true;

    TimeStepGuardSettings timeStepGuard;
};

} // namespace slurry::dem
