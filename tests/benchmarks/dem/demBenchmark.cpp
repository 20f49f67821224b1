// SPDX-License-Identifier: GPL-3.0-or-later
// DEM benchmark: particle-steps per second on one core for a dense 2D bed
// (Hertz with tangential history, linear, lubrication on), bytes per
// particle, and the cost per particle-step from 1e3 to 1e6 grains (O(N)).
//
//   demBenchmark            full tables (about a minute)
//   demBenchmark --smoke    a second-long run that only checks it works
//   demBenchmark --bed N    only the dense bed, N steps, one line per model
//   demBenchmark --step     the time step of the bed (for the LIGGGHTS run)
//   demBenchmark --hertz N  "<mean> <best> <grains>" for Hertz + history, N steps

#include "DenseBed.hpp"

#include <chrono>
#include <cstdio>
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

using namespace slurry::dem;
using namespace slurry::dem::benchmark;

namespace {

struct Measurement
{
    double particleStepsPerSecond;     // best fluid step
    double meanParticleStepsPerSecond; // whole run
    double bytesPerParticle;
    double stepsPerBuild;
    double contactsPerParticle;
    std::size_t particles;
};

Measurement measure(int count, int perRow, const BedModel& model, int warmSteps, int steps)
{
    System<2> system = denseBed(count, perRow, model);
    const double dt = benchmarkStep(system);
    system.advance(warmSteps * dt, warmSteps); // first list, first contacts
    const std::size_t buildsBefore = system.neighbourListBuilds();
    // Fluid steps of 100 substeps, as the coupling calls it, each timed:
    // the best one is reported (other jobs on the machine only slow a run
    // down), the mean beside it.
    const int chunk = std::min(100, steps);
    double best = 1e300, total = 0.0;
    for (int done = 0; done < steps; done += chunk) {
        const auto start = std::chrono::steady_clock::now();
        system.advance(chunk * dt, chunk);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        best = std::min(best, seconds);
        total += seconds;
    }
    system.checkFinite();
    const std::size_t builds = system.neighbourListBuilds() - buildsBefore;
    const ContactCounts contacts = system.contactCounts();
    const double n = double(system.size());
    return {n * chunk / best,
            n * steps / total,
            double(system.memoryBytes()) / n,
            builds > 0 ? double(steps) / double(builds) : double(steps),
            2.0 * double(contacts.particleParticle) / n,
            system.size()};
}

void printBed(const std::vector<BedModel>& models, int steps)
{
    std::printf(
        "# dense 2D bed: 10945 grains (110 rows), d = 0.6 mm, rho = 2650, 100 per row (60 mm wide),"
        " gravity, hexagonal start; one core; dt = %.3g s (Hertz guard)\n",
        benchmarkStep(denseBed(11000, 100, models.front())));
    std::printf("# %-32s %16s %16s %10s %12s %14s\n", "model", "particle-steps/s", "(mean of run)",
                "B/particle", "steps/build", "contacts/grain");
    for (const BedModel& model : models) {
        const Measurement m = measure(11000, 100, model, 1000, steps);
        std::printf("  %-32s %16.4g %16.4g %10.0f %12.1f %14.2f\n", model.name.c_str(),
                    m.particleStepsPerSecond, m.meanParticleStepsPerSecond, m.bytesPerParticle,
                    m.stepsPerBuild, m.contactsPerParticle);
        std::fflush(stdout);
    }
    // The coupling's per-particle fluid arrays (K, u_f, other force, drag
    // impulse) exist once it sets a fluid force; dry runs do not pay them.
    System<2> coupled = denseBed(11000, 100, models.front());
    coupled.setFluidForce(0, 0.0, Vec2::Zero(), Vec2::Zero());
    coupled.advance(benchmarkStep(coupled), 1);
    std::printf("# with the coupling's fluid arrays: %.0f B/particle\n",
                double(coupled.memoryBytes()) / double(coupled.size()));
}

void printScaling(const BedModel& model)
{
    std::printf("\n# O(N): %s, square-ish beds (mean of run)\n", model.name.c_str());
    std::printf("# %10s %8s %16s %12s %14s %14s %10s\n", "N", "steps", "particle-steps/s",
                "ns/(p step)", "contacts/grain", "ns/contact", "B/particle");
    for (int count : {1000, 10000, 100000, 1000000}) {
        int perRow = 20;
        while (perRow * perRow < count) ++perRow;
        const int steps = count >= 1000000 ? 200 : (count >= 100000 ? 1000 : 3000);
        const Measurement m = measure(count, perRow, model, 200, steps);
        // A contact is shared by two grains: contacts per grain-step = c/2.
        const double nsPerStep = 1e9 / m.meanParticleStepsPerSecond;
        std::printf("  %10zu %8d %16.4g %12.1f %14.2f %14.1f %10.0f\n", m.particles, steps,
                    m.meanParticleStepsPerSecond, nsPerStep, m.contactsPerParticle,
                    nsPerStep / (0.5 * m.contactsPerParticle), m.bytesPerParticle);
        std::fflush(stdout);
    }
}

} // namespace

int main(int argc, char** argv)
{
    const BedModel hertzHistory{"Hertz + tangential history", NormalModel::hertz,
                                TangentialModel::coulombSpring, false};
    const BedModel linearHistory{"linear + tangential history", NormalModel::linear,
                                 TangentialModel::coulombSpring, false};
    const BedModel hertzLubricated{"Hertz + history + lubrication", NormalModel::hertz,
                                   TangentialModel::coulombSpring, true};
    const BedModel hertzFrictionless{"Hertz frictionless", NormalModel::hertz,
                                     TangentialModel::frictionless, false};
    if (argc > 1 && std::strcmp(argv[1], "--smoke") == 0) {
        const Measurement m = measure(1000, 40, hertzHistory, 100, 300);
        std::printf("smoke: %zu grains, %.3g particle-steps/s, %.0f B/particle\n", m.particles,
                    m.particleStepsPerSecond, m.bytesPerParticle);
        return m.particleStepsPerSecond > 0.0 ? 0 : 1;
    }
    if (argc > 1 && std::strcmp(argv[1], "--step") == 0) {
        std::printf("%.9g\n", benchmarkStep(denseBed(11000, 100, hertzHistory)));
        return 0;
    }
    if (argc > 2 && std::strcmp(argv[1], "--hertz") == 0) {
        const Measurement m = measure(11000, 100, hertzHistory, 1000, std::stoi(argv[2]));
        std::printf("%.6g %.6g %zu\n", m.meanParticleStepsPerSecond, m.particleStepsPerSecond,
                    m.particles);
        return 0;
    }
    int steps = 5000;
    if (argc > 2 && std::strcmp(argv[1], "--bed") == 0) steps = std::stoi(argv[2]);
    printBed({hertzHistory, linearHistory, hertzLubricated, hertzFrictionless}, steps);
    if (argc > 1 && std::strcmp(argv[1], "--bed") == 0) return 0;
    printScaling(hertzHistory);
    return 0;
}
