// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the contact force loop, compiled once per
// composition of contact-law parts and reached through one virtual call per
// step (as Lethe does), so the inner loop has no branches on the model.

#pragma once

#include "slurryDem/contact/ContactSettings.hpp"
#include "slurryDem/core/PeriodicBox.hpp"
#include "slurryDem/neighbours/NeighbourList.hpp"
#include "slurryDem/particles/Particles.hpp"
#include "slurryDem/walls/Wall.hpp"

#include <memory>
#include <vector>

namespace slurry::dem {

template <int Dim>
struct ForceContext
{
    Particles<Dim>& particles;
    NeighbourList<Dim>& neighbours;
    const std::vector<Wall<Dim>>& walls;
    const PeriodicBox<Dim>& box;
    double roughnessRatio; // lubrication gap floor / radius
    double dt;             // advances the tangential history (0: evaluate only)
    // Owned particles in exact free flight (nullptr: none): their rows and
    // wall pairs are skipped; they touch nothing within this step.
    const char* frozen = nullptr;
    // Visit only the neighbour list's active subset (selectActive)
    bool active = false;
};

template <int Dim>
class ForceKernel
{
public:
    virtual ~ForceKernel() = default;
    // Adds particle-particle and particle-wall contact forces and torques.
    virtual void addContactForces(ForceContext<Dim>& context) const = 0;
    // Whether contacts act from the apparent radius (lubrication) on.
    virtual bool usesApparentRadius() const = 0;
};

template <int Dim>
std::unique_ptr<ForceKernel<Dim>> makeForceKernel(const ContactSettings& settings,
                                                  double viscosity);

} // namespace slurry::dem
