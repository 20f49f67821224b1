// SPDX-License-Identifier: GPL-3.0-or-later
// demDropTest: the physical parameters of the immersed drop test and the
// sweep, with their defaults, read from an input file and the command line.
//
// Every entry is a "name value" line of the input file (--input FILE, '#'
// starts a comment) or a "--name value" (or "--name=value") option; options
// given after --input override the file. An entry outside its range, an
// unknown name or a missing value throws ParameterError naming it and the
// valid range.

#pragma once

#include "slurryDem/contact/ContactSchema.hpp"
#include "slurryDem/contact/ContactSettings.hpp"

#include <iosfwd>
#include <stdexcept>
#include <string>
#include <vector>

namespace slurry::dropTest {

struct DropTestParameters
{
    // Grain and fluid (St = density diameter v / (9 viscosity)).
    double diameter = 2.5e-4;  // [m]
    double density = 2650.0;   // [kg/m^3]
    double viscosity = 1.0e-3; // [Pa s]

    // Dry contact (head-on, frictionless) and lubrication: the defaults
    // are the contact table's (slurryDem/contact/ContactSchema.hpp), the
    // same as the coupling's.
    dem::NormalModel normalModel = dem::ContactSettings{}.normalModel;
    double youngModulus = dem::contactDefault("youngModulus");       // [Pa], Hertz
    double poissonRatio = dem::contactDefault("poissonRatio");       // Hertz
    double normalStiffness = dem::contactDefault("normalStiffness"); // [N/m], linear
    double restitution = dem::contactDefault("restitution"); // dry restitution of the dashpot

    // Lubrication contact model: reach and smallest gap as fractions of a.
    double apparentRadiusRatio = dem::contactDefault("apparentRadiusRatio");
    double roughnessRatio = dem::contactDefault("roughnessRatio");
    bool elastohydrodynamicGap = dem::contactDefault("elastohydrodynamicGap") != 0.0;

    // Sweep: log-spaced Stokes numbers.
    double stokesMin = 1.0;
    double stokesMax = 1000.0;
    int points = 25;

    // DEM step as a fraction of the library's critical step.
    double timeStepFraction = 0.25;

    std::string output = "dropTest.csv";
};

class ParameterError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

// What the command line asked for.
struct CommandLine
{
    DropTestParameters parameters;
    bool help = false;
    bool printDefaults = false;
};

// Parses argv (after the program name); throws ParameterError.
CommandLine parseCommandLine(const std::vector<std::string>& arguments);

// Reads "name value" lines of an input file into parameters; throws
// ParameterError naming the file and line.
void readInputFile(const std::string& fileName, DropTestParameters& parameters);

// Every entry with its unit, valid range, default and meaning.
void printUsage(std::ostream& out, const std::string& program);

// The contact parameters in effect, "key value" lines in the contact
// table's spelling (what --print-defaults prints with no other option).
void printContactParameters(std::ostream& out, const DropTestParameters& parameters);

// The parameters in effect, one "name value" line each (input-file syntax).
void printParameters(std::ostream& out, const DropTestParameters& parameters);

} // namespace slurry::dropTest
