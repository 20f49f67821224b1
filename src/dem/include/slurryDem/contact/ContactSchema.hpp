// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the one table of contact parameters.
//
// Every contact parameter a user can set (key, kind, default, valid range,
// unit, meaning) is listed here once. ContactSettings takes its member
// defaults from this table (contactDefault, at compile time); the front
// ends (the coupling's contact dictionary in constant/demProperties,
// demDropTest's input file and options) build their readers, keyword
// checks, usage texts and default dumps from it, so they cannot disagree.

#pragma once

#include <array>
#include <string>
#include <string_view>

namespace slurry::dem {

enum class ParameterKind { real, choice, onOff };

struct ContactParameter
{
    std::string_view key;
    ParameterKind kind;
    // real: the value; choice: the index into choices; onOff: 0 or 1.
    double defaultValue;
    // real only: the valid range, open or closed at either end.
    double lower, upper;
    bool lowerOpen, upperOpen;
    // choice only: the words, in the order of the enum they set ("" ends).
    std::array<std::string_view, 3> choices;
    std::string_view unit;
    std::string_view meaning;
    // False for a parameter the front ends apply per particle
    // (apparentRadiusRatio), not a member of ContactSettings.
    bool inSettings;

    bool contains(double value) const;
    // "(0, 1]" with the unit, or "linear | hertz", or "on | off".
    std::string rangeText() const;
    // A value as a user writes it ("0.9", "linear", "on").
    std::string valueText(double value) const;
    std::string defaultText() const { return valueText(defaultValue); }
    // The index of a choice word, or -1.
    int choiceIndex(std::string_view word) const;
};

namespace schema {
constexpr double inf = 1.0e300;
constexpr ContactParameter real(std::string_view key, double value, double lower, bool lowerOpen,
                                double upper, bool upperOpen, std::string_view unit,
                                std::string_view meaning, bool inSettings = true)
{
    return {key,     ParameterKind::real, value, lower, upper, lowerOpen, upperOpen, {}, unit,
            meaning, inSettings};
}
constexpr ContactParameter choice(std::string_view key, double index,
                                  std::array<std::string_view, 3> words, std::string_view meaning)
{
    return {key, ParameterKind::choice, index, 0.0, 0.0, false, false, words, "", meaning, true};
}
constexpr ContactParameter onOff(std::string_view key, bool value, std::string_view meaning)
{
    return {key, ParameterKind::onOff, value ? 1.0 : 0.0, 0.0, 1.0, false, false, {}, "", meaning,
            true};
}
} // namespace schema

// The table. Choices are listed in the order of their enums
// (NormalModel, TangentialModel, LubricationRadius in ContactSettings.hpp).
inline constexpr std::array<ContactParameter, 14> contactParameters{{
    schema::choice("normalModel", 0, {"linear", "hertz", ""}, "dry normal contact law"),
    schema::real("restitution", 0.9, 0.0, true, 1.0, false, "",
                 "dry normal coefficient of restitution the dashpot is set for"),
    schema::real("normalStiffness", 1.0e4, 0.0, true, 1.0e12, false, "N/m",
                 "normal spring stiffness k_n (linear law)"),
    schema::real("tangentialStiffnessRatio", 2.0 / 7.0, 0.0, true, 10.0, false, "",
                 "k_t / k_n (linear law; 2/7 matches the tangential and normal periods)"),
    schema::real("youngModulus", 7.0e10, 0.0, true, 1.0e13, false, "Pa",
                 "Young's modulus E of grains and walls (Hertz law, elastohydrodynamic gap)"),
    schema::real("poissonRatio", 0.25, 0.0, false, 0.5, true, "", "Poisson ratio nu (Hertz law)"),
    schema::choice("tangentialModel", 1, {"frictionless", "coulombSpring", ""},
                   "tangential contact law"),
    schema::real("frictionCoefficient", 0.5, 0.0, false, 10.0, false, "",
                 "Coulomb friction coefficient mu"),
    // On: grains in a slurry are immersed; the reference's lubrication
    // contact model (the tutorials set it explicitly).
    schema::onOff("lubrication", true,
                  "the reference's lubrication contact model (squeeze film within the "
                  "apparent radius; needs the fluid viscosity)"),
    // The reduced radius of Davis, Serayssol & Hinch (1986) by default; the
    // reference writes 6 pi mu a^2 v / x with a "the particle radius", so
    // "grain" reads it literally (4 times the pair force of equal grains).
    schema::choice(
        "lubricationRadius", 0, {"reduced", "grain", ""},
        "radius a of the pair squeeze force 6 pi mu a^2 v / h: reduced a_i a_j/(a_i + a_j), "
        "or grain (the pair's mean radius, the reference's formula read literally); "
        "a wall always uses the grain's radius"),
    schema::real("roughnessRatio", 1.0e-3, 0.0, true, 1.0, false, "",
                 "smallest squeeze gap h_min / radius (surface roughness)"),
    schema::onOff("elastohydrodynamicGap", true,
                  "h_min grows to the elastohydrodynamic film thickness when thicker"),
    schema::real("maximumImpactSpeed", 1.0, 0.0, true, 1.0e4, false, "m/s",
                 "largest relative normal speed the Hertz time-step guard allows for"),
    // 1.05: lubrication (on by default) acts within 5% of a radius, as
    // in the tutorials
    schema::real("apparentRadiusRatio", 1.05, 1.0, false, 100.0, false, "",
                 "lubrication reach: apparent radius / radius (1: none)", false),
}};

// The table's default of a key; a key not in the table does not compile
// where the call is a constant expression.
constexpr double contactDefault(std::string_view key)
{
    for (const ContactParameter& p : contactParameters)
        if (p.key == key) return p.defaultValue;
    throw "contactDefault: no such contact parameter";
}

// The entry of a key, or nullptr.
const ContactParameter* findContactParameter(std::string_view key);

// "key default" lines, one per entry, in table order.
std::string contactDefaultsText();

} // namespace slurry::dem
