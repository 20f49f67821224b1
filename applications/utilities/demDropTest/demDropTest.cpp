// SPDX-License-Identifier: GPL-3.0-or-later
// demDropTest: the reference study's immersed particle drop test with the
// slurryDem lubrication contact model. A sand grain hits a plane wall in
// still fluid at log-spaced Stokes numbers; for each impact the restitution
// e (rebound speed leaving the lubrication range / impact speed entering
// it, see ImmersedImpact.hpp) and the same impact dry give e / e_dry, to
// compare with the measured master curve e/e_dry = exp(-35/St).
//
//   demDropTest [--input FILE] [--name value ...]     (--help lists them)
// Writes the CSV impactVelocity,St,e,e_over_e_dry (SI units) and prints a
// table with the outcome of each impact. Exit code 1 on a bad option, 2 if
// an impact fails (does not end, or the output cannot be written).

#include "DropTestParameters.hpp"
#include "ImmersedImpact.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <vector>

using namespace slurry::dropTest;

namespace {

struct SweepPoint
{
    double speed, stokes;
    ImpactResult wet, dry;
    double relative() const { return wet.restitution / dry.restitution; }
};

std::vector<SweepPoint> sweep(const DropTestParameters& p)
{
    std::vector<SweepPoint> points;
    for (int i = 0; i < p.points; ++i) {
        const double St = p.stokesMin * std::pow(p.stokesMax / p.stokesMin, i / (p.points - 1.0));
        const double v = impactSpeed(p, St);
        points.push_back({v, St, simulateImpact(p, v, true), simulateImpact(p, v, false)});
    }
    return points;
}

void writeCsv(const std::string& fileName, const std::vector<SweepPoint>& points)
{
    std::ofstream out(fileName);
    if (!out) throw std::runtime_error("cannot write " + fileName);
    out << "impactVelocity,St,e,e_over_e_dry\n";
    char line[160];
    for (const SweepPoint& point : points) {
        std::snprintf(line, sizeof line, "%.8g,%.8g,%.8g,%.8g\n", point.speed, point.stokes,
                      point.wet.restitution, point.relative());
        out << line;
    }
    if (!out) throw std::runtime_error("error writing " + fileName);
}

void printTable(const std::vector<SweepPoint>& points)
{
    std::printf("%9s %11s %7s %7s %8s %12s %9s %8s %12s %8s\n", "St", "v [m/s]", "e_dry", "e",
                "e/e_dry", "exp(-35/St)", "outcome", "contacts", "maxOverlap/a", "steps");
    double worst = 0.0, worstSt = 0.0, lastStopped = 0.0, firstRebound = 0.0;
    for (const SweepPoint& point : points) {
        const double master = std::exp(-35.0 / point.stokes);
        std::printf("%9.4g %11.4g %7.4f %7.4f %8.4f %12.4f %9s %8d %12.3g %8ld\n", point.stokes,
                    point.speed, point.dry.restitution, point.wet.restitution, point.relative(),
                    master, outcomeName(point.wet.outcome).c_str(), point.wet.contacts,
                    point.wet.maximumOverlap, point.wet.steps);
        if (point.stokes >= 30.0 && point.stokes <= 1000.0 &&
            std::abs(point.relative() - master) > std::abs(worst)) {
            worst = point.relative() - master;
            worstSt = point.stokes;
        }
        if (point.wet.restitution < 0.05 && firstRebound == 0.0) lastStopped = point.stokes;
        if (point.wet.restitution >= 0.05 && firstRebound == 0.0) firstRebound = point.stokes;
    }
    if (lastStopped > 0.0) std::printf("no rebound (e < 0.05) up to St %.4g", lastStopped);
    if (firstRebound > 0.0) std::printf("; first rebound (e >= 0.05) at St %.4g", firstRebound);
    std::printf("\n");
    if (worstSt > 0.0)
        std::printf("largest deviation of e/e_dry from exp(-35/St), 30 <= St <= 1000: "
                    "%+.3f at St %.4g\n",
                    worst, worstSt);
}

} // namespace

int main(int argc, char* argv[])
{
    CommandLine command;
    try {
        command = parseCommandLine(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const ParameterError& error) {
        std::cerr << "demDropTest: " << error.what()
                  << "\n(demDropTest --help lists every option)\n";
        return 1;
    }
    if (command.help) {
        printUsage(std::cout, "demDropTest");
        return 0;
    }
    if (command.printDefaults) {
        printContactParameters(std::cout, command.parameters);
        return 0;
    }
    const DropTestParameters& p = command.parameters;
    std::cout << "demDropTest: immersed sphere-wall impacts (no gravity, no drag; e from the\n"
              << "speeds entering and leaving the lubrication range)\n";
    printParameters(std::cout, p);
    try {
        const std::vector<SweepPoint> points = sweep(p);
        writeCsv(p.output, points);
        printTable(points);
        std::cout << "written: " << p.output << '\n';
    } catch (const std::exception& error) {
        std::cerr << "demDropTest: " << error.what() << '\n';
        return 2;
    }
    return 0;
}
