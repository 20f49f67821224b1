// SPDX-License-Identifier: GPL-3.0-or-later
// demDropTest: one table of entries serves the input file, the command
// line, the usage text and the parameter echo.

#include "DropTestParameters.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <ostream>
#include <set>
#include <sstream>

namespace slurry::dropTest {

namespace {

using Setter = std::function<void(DropTestParameters&, const std::string&)>;
using Getter = std::function<std::string(const DropTestParameters&)>;

struct Entry
{
    std::string name;
    std::string range; // as shown in errors and usage, with the unit
    std::string meaning;
    Setter set; // throws ParameterError("expected ...")
    Getter get;
};

std::string formatNumber(double value)
{
    std::ostringstream out;
    out << std::setprecision(6) << value;
    return out.str();
}

double toNumber(const std::string& text)
{
    std::size_t used = 0;
    double value = 0.0;
    try {
        value = std::stod(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value))
        throw ParameterError("not a number: '" + text + "'");
    return value;
}

// A real number in [lower, upper] or with open ends.
Entry number(const std::string& name, double DropTestParameters::*member, double lower,
             bool lowerOpen, double upper, bool upperOpen, const std::string& unit,
             const std::string& meaning)
{
    const std::string range = std::string(lowerOpen ? "(" : "[") + formatNumber(lower) + ", " +
                              formatNumber(upper) + (upperOpen ? ")" : "]") +
                              (unit.empty() ? "" : " " + unit);
    Setter set = [=](DropTestParameters& p, const std::string& text) {
        const double value = toNumber(text);
        const bool aboveLower = lowerOpen ? value > lower : value >= lower;
        const bool belowUpper = upperOpen ? value < upper : value <= upper;
        if (!aboveLower || !belowUpper) throw ParameterError(text + " is outside the range");
        p.*member = value;
    };
    Getter get = [=](const DropTestParameters& p) { return formatNumber(p.*member); };
    return {name, range, meaning, set, get};
}

Entry onOff(const std::string& name, bool DropTestParameters::*member, const std::string& meaning)
{
    Setter set = [=](DropTestParameters& p, const std::string& text) {
        if (text == "on")
            p.*member = true;
        else if (text == "off")
            p.*member = false;
        else
            throw ParameterError("'" + text + "' is neither on nor off");
    };
    Getter get = [=](const DropTestParameters& p) { return std::string(p.*member ? "on" : "off"); };
    return {name, "on | off", meaning, set, get};
}

// Contact entries: range, meaning and default from the contact table.
const dem::ContactParameter& tableEntry(const std::string& name)
{
    const dem::ContactParameter* p = dem::findContactParameter(name);
    if (!p) throw std::logic_error("demDropTest: " + name + " is not in the contact table");
    return *p;
}

Entry contactNumber(const std::string& name, double DropTestParameters::*member)
{
    const dem::ContactParameter& c = tableEntry(name);
    Setter set = [=, &c](DropTestParameters& p, const std::string& text) {
        const double value = toNumber(text);
        if (!c.contains(value)) throw ParameterError(text + " is outside the range");
        p.*member = value;
    };
    Getter get = [=](const DropTestParameters& p) { return formatNumber(p.*member); };
    return {name, c.rangeText(), std::string(c.meaning), set, get};
}

Entry contactChoice(const std::string& name, dem::NormalModel DropTestParameters::*member)
{
    const dem::ContactParameter& c = tableEntry(name);
    Setter set = [=, &c](DropTestParameters& p, const std::string& text) {
        const int index = c.choiceIndex(text);
        if (index < 0) throw ParameterError("'" + text + "' is not one of " + c.rangeText());
        p.*member = dem::NormalModel(index);
    };
    Getter get = [=, &c](const DropTestParameters& p) { return c.valueText(int(p.*member)); };
    return {name, c.rangeText(), std::string(c.meaning), set, get};
}

Entry contactOnOff(const std::string& name, bool DropTestParameters::*member)
{
    Entry entry = onOff(name, member, std::string(tableEntry(name).meaning));
    return entry;
}

const std::vector<Entry>& entries()
{
    using P = DropTestParameters;
    static const std::vector<Entry> table = {
        number("diameter", &P::diameter, 0.0, true, 0.1, false, "m", "grain diameter d"),
        number("density", &P::density, 0.0, true, 1.0e5, false, "kg/m^3", "grain density rho_p"),
        number("viscosity", &P::viscosity, 0.0, true, 10.0, false, "Pa s",
               "fluid dynamic viscosity mu"),
        contactChoice("normalModel", &P::normalModel),
        contactNumber("youngModulus", &P::youngModulus),
        contactNumber("poissonRatio", &P::poissonRatio),
        contactNumber("normalStiffness", &P::normalStiffness),
        contactNumber("restitution", &P::restitution),
        contactNumber("apparentRadiusRatio", &P::apparentRadiusRatio),
        contactNumber("roughnessRatio", &P::roughnessRatio),
        contactOnOff("elastohydrodynamicGap", &P::elastohydrodynamicGap),
        number("stokesMin", &P::stokesMin, 0.0, true, 1.0e6, false, "",
               "smallest Stokes number of the sweep"),
        number("stokesMax", &P::stokesMax, 0.0, true, 1.0e6, false, "",
               "largest Stokes number of the sweep (> stokesMin)"),
        {"points", "[2, 1000] integer", "impacts in the sweep, log-spaced in St",
         [](P& p, const std::string& text) {
             const double value = toNumber(text);
             if (value != std::floor(value) || value < 2.0 || value > 1000.0)
                 throw ParameterError(text + " is outside the range");
             p.points = static_cast<int>(value);
         },
         [](const P& p) { return std::to_string(p.points); }},
        number("timeStepFraction", &P::timeStepFraction, 0.0, true, 1.0, false, "",
               "DEM step / the library's critical step"),
        {"output", "a file name", "CSV written by the sweep",
         [](P& p, const std::string& text) {
             if (text.empty()) throw ParameterError("empty file name");
             p.output = text;
         },
         [](const P& p) { return p.output; }},
    };
    return table;
}

const Entry* find(const std::string& name)
{
    for (const Entry& entry : entries())
        if (entry.name == name) return &entry;
    return nullptr;
}

std::string entryNames()
{
    std::string names;
    for (const Entry& entry : entries()) names += (names.empty() ? "" : ", ") + entry.name;
    return names;
}

// Sets one entry; where tells the user where it came from ("option
// --viscosity", "file f line 3: viscosity").
void setEntry(DropTestParameters& p, const std::string& name, const std::string& value,
              const std::string& where)
{
    const Entry* entry = find(name);
    if (!entry) throw ParameterError(where + ": unknown entry; valid ones: " + entryNames());
    try {
        entry->set(p, value);
    } catch (const ParameterError& error) {
        throw ParameterError(where + ": " + error.what() + "; valid range " + entry->range);
    }
}

void checkConsistent(const DropTestParameters& p)
{
    if (!(p.apparentRadiusRatio > 1.0))
        throw ParameterError("apparentRadiusRatio " + formatNumber(p.apparentRadiusRatio) +
                             ": the drop test measures e where the lubrication reach begins; "
                             "valid (1, 100]");
    if (!(p.stokesMax > p.stokesMin))
        throw ParameterError("stokesMax (" + formatNumber(p.stokesMax) +
                             ") must be larger than stokesMin (" + formatNumber(p.stokesMin) + ")");
}

} // namespace

void readInputFile(const std::string& fileName, DropTestParameters& parameters)
{
    // A directory opens as a stream on Linux, then reads as empty
    std::error_code error;
    if (std::filesystem::is_directory(fileName, error))
        throw ParameterError("input file " + fileName +
                             ": is a directory; give a file of 'name value' lines");
    std::ifstream in(fileName);
    if (!in) throw ParameterError("input file " + fileName + ": cannot be read");
    std::string line;
    std::set<std::string> seen;
    for (int number = 1; std::getline(in, line); ++number) {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string name, value, extra;
        if (!(words >> name)) continue;
        const std::string where =
            "input file " + fileName + " line " + std::to_string(number) + ": " + name;
        if (!(words >> value)) throw ParameterError(where + ": no value");
        if (words >> extra)
            throw ParameterError(where + ": one value expected, also got '" + extra + "'");
        // Within one file a name once (a later file or option may override)
        if (!seen.insert(name).second)
            throw ParameterError(where + ": given twice in this file; keep one");
        setEntry(parameters, name, value, where);
    }
}

CommandLine parseCommandLine(const std::vector<std::string>& arguments)
{
    CommandLine command;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& argument = arguments[i];
        if (argument == "-h" || argument == "--help") {
            command.help = true;
            continue;
        }
        if (argument == "--print-defaults") {
            command.printDefaults = true;
            continue;
        }
        if (argument.rfind("--", 0) != 0)
            throw ParameterError("unexpected argument '" + argument +
                                 "' (options are --name value; see --help)");
        std::string name = argument.substr(2), value;
        const std::size_t equals = name.find('=');
        if (equals != std::string::npos) {
            value = name.substr(equals + 1);
            name = name.substr(0, equals);
        } else {
            if (i + 1 >= arguments.size())
                throw ParameterError("option --" + name + ": no value given");
            value = arguments[++i];
        }
        if (name == "input")
            readInputFile(value, command.parameters);
        else
            setEntry(command.parameters, name, value, "option --" + name);
    }
    checkConsistent(command.parameters);
    return command;
}

void printUsage(std::ostream& out, const std::string& program)
{
    out << "Usage: " << program << " [--input FILE] [--name value ...]\n"
        << "Immersed sphere-wall impacts with the lubrication contact model, swept over\n"
        << "log-spaced Stokes numbers St = density diameter v / (9 viscosity); writes\n"
        << "impactVelocity,St,e,e_over_e_dry to the output CSV and prints a table.\n"
        << "FILE holds 'name value' lines ('#' comments); later options override it.\n"
        << "--print-defaults prints the contact parameters in effect and exits.\n\n";
    const DropTestParameters defaults;
    out << std::left << std::setw(22) << "name" << std::setw(14) << "default" << std::setw(26)
        << "valid range"
        << "meaning\n";
    for (const Entry& entry : entries())
        out << std::setw(22) << entry.name << std::setw(14) << entry.get(defaults) << std::setw(26)
            << entry.range << entry.meaning << '\n';
}

void printContactParameters(std::ostream& out, const DropTestParameters& parameters)
{
    for (const Entry& entry : entries())
        if (dem::findContactParameter(entry.name))
            out << entry.name << ' ' << entry.get(parameters) << '\n';
}

void printParameters(std::ostream& out, const DropTestParameters& parameters)
{
    for (const Entry& entry : entries())
        out << "  " << std::left << std::setw(22) << entry.name << entry.get(parameters) << '\n';
}

} // namespace slurry::dropTest
