// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmark scene (see DenseBed.hpp).

#include "DenseBed.hpp"

#include <cmath>

namespace slurry::dem::benchmark {

System<2> denseBed(int count, int perRow, const BedModel& model)
{
    const double d = grainDiameter, a = 0.5 * d;
    const int rows = (count + perRow - 1) / perRow;
    const double width = perRow * d;
    // Grains start pressed together by about the overlap their weight
    // gives (1e-5 d), so every lattice contact is active from the first step.
    const double pitch = (1.0 - 1.0e-5) * d;
    const double rowPitch = 0.5 * std::sqrt(3.0) * pitch;

    SystemConfig<2> config;

    config.contact.lubrication = false; // dry unless the test says otherwise
    config.gravity = Vec2(0.0, -9.81);
    config.fluidViscosity = 1.0e-3;
    config.contact.normalModel = model.normal;
    config.contact.tangentialModel = model.tangential;
    config.contact.youngModulus = 7.0e10;
    config.contact.poissonRatio = 0.25;
    config.contact.restitution = 0.9;
    config.contact.frictionCoefficient = 0.5;
    // Linear: stiffness with the Hertz collision time of a 0.1 m/s impact.
    config.contact.normalStiffness = 2.0e5;
    config.contact.lubrication = model.lubrication;
    config.contact.roughnessRatio = 1.0e-4;
    config.walls.push_back(Wall<2>::plane(Vec2(0.0, 0.0), Vec2(0.0, 1.0)));
    config.walls.push_back(Wall<2>::plane(Vec2(0.0, 0.0), Vec2(1.0, 0.0)));
    config.walls.push_back(Wall<2>::plane(Vec2(width, 0.0), Vec2(-1.0, 0.0)));
    config.boxLower = Vec2(0.0, 0.0);
    config.boxUpper = Vec2(width, (rows + 2) * rowPitch + d);
    config.skin = 0.1 * a;

    System<2> system(config);
    const double apparent = model.lubrication ? 1.004 * a : a;
    int added = 0;
    for (int row = 0; row < rows && added < count; ++row) {
        // Odd rows are shifted by a radius and hold one grain less.
        const bool shifted = row % 2 == 1;
        const int inRow = shifted ? perRow - 1 : perRow;
        for (int k = 0; k < inRow && added < count; ++k) {
            const Vec2 x((shifted ? a + 0.5 * pitch : a) + k * pitch, a + row * rowPitch);
            system.addParticle(added, x, Vec2::Zero(), a, apparent, grainDensity);
            ++added;
        }
    }
    return system;
}

double benchmarkStep(const System<2>& system)
{
    return system.criticalTimeStep().criticalStep;
}

} // namespace slurry::dem::benchmark
