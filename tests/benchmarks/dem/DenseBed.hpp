// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmark scene: a dense 2D bed of sand grains (d = 0.6 mm,
// rho = 2650 kg/m^3) in hexagonal packing between two side walls on a
// floor, under gravity. The same scene is in liggghts/in.denseBed.

#pragma once

#include "slurryDem/system/System.hpp"

#include <string>

namespace slurry::dem::benchmark {

struct BedModel
{
    std::string name;
    NormalModel normal = NormalModel::hertz;
    TangentialModel tangential = TangentialModel::coulombSpring;
    bool lubrication = false;
};

constexpr double grainDiameter = 0.6e-3;
constexpr double grainDensity = 2650.0;

// Bed of at most `count` grains (whole rows: 11000 asked gives 10945), `perRow` grains per row (box
// width perRow * d); the contact model of `model`.
System<2> denseBed(int count, int perRow, const BedModel& model);

// The step used for every model: the guard's critical step.
double benchmarkStep(const System<2>& system);

} // namespace slurry::dem::benchmark
