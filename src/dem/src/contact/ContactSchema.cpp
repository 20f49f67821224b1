// SPDX-License-Identifier: GPL-3.0-or-later
// slurryFoam DEM library: the contact parameter table's texts and the
// mapping of its keys to ContactSettings.

#include "slurryDem/contact/ContactSchema.hpp"
#include "slurryDem/contact/ContactSettings.hpp"

#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace slurry::dem {

namespace {

std::string number(double value)
{
    std::ostringstream out;
    out << std::setprecision(6) << value;
    return out.str();
}

const ContactParameter& entry(std::string_view key)
{
    const ContactParameter* p = findContactParameter(key);
    if (!p || !p->inSettings)
        throw std::invalid_argument("no contact parameter " + std::string(key) +
                                    " in ContactSettings");
    return *p;
}

} // namespace

bool ContactParameter::contains(double value) const
{
    switch (kind) {
    case ParameterKind::real: {
        const bool aboveLower = lowerOpen ? value > lower : value >= lower;
        const bool belowUpper = upperOpen ? value < upper : value <= upper;
        return aboveLower && belowUpper;
    }
    case ParameterKind::choice:
        return value >= 0.0 && value < 3.0 && value == double(int(value)) &&
               !choices[std::size_t(value)].empty();
    case ParameterKind::onOff:
        return value == 0.0 || value == 1.0;
    }
    return false;
}

std::string ContactParameter::rangeText() const
{
    switch (kind) {
    case ParameterKind::real:
        return std::string(lowerOpen ? "(" : "[") + number(lower) + ", " +
               (upper >= schema::inf ? std::string("inf") : number(upper)) +
               (upperOpen ? ")" : "]") + (unit.empty() ? "" : " " + std::string(unit));
    case ParameterKind::choice: {
        std::string text;
        for (std::string_view word : choices)
            if (!word.empty()) text += (text.empty() ? "" : " | ") + std::string(word);
        return text;
    }
    case ParameterKind::onOff:
        return "on | off";
    }
    return "";
}

std::string ContactParameter::valueText(double value) const
{
    switch (kind) {
    case ParameterKind::real:
        return number(value);
    case ParameterKind::choice:
        return contains(value) ? std::string(choices[std::size_t(value)]) : "?";
    case ParameterKind::onOff:
        return value != 0.0 ? "on" : "off";
    }
    return "";
}

int ContactParameter::choiceIndex(std::string_view word) const
{
    for (std::size_t i = 0; i < choices.size(); ++i)
        if (!choices[i].empty() && choices[i] == word) return int(i);
    return -1;
}

const ContactParameter* findContactParameter(std::string_view key)
{
    for (const ContactParameter& p : contactParameters)
        if (p.key == key) return &p;
    return nullptr;
}

std::string contactDefaultsText()
{
    std::string text;
    for (const ContactParameter& p : contactParameters)
        text += std::string(p.key) + " " + p.defaultText() + "\n";
    return text;
}

void setContactParameter(ContactSettings& s, std::string_view key, double value)
{
    const ContactParameter& p = entry(key);
    if (!p.contains(value))
        throw std::invalid_argument("contact parameter " + std::string(key) + " = " +
                                    number(value) + " is out of range; valid " + p.rangeText());
    if (key == "normalModel")
        s.normalModel = NormalModel(int(value));
    else if (key == "restitution")
        s.restitution = value;
    else if (key == "normalStiffness")
        s.normalStiffness = value;
    else if (key == "tangentialStiffnessRatio")
        s.tangentialStiffnessRatio = value;
    else if (key == "youngModulus")
        s.youngModulus = value;
    else if (key == "poissonRatio")
        s.poissonRatio = value;
    else if (key == "tangentialModel")
        s.tangentialModel = TangentialModel(int(value));
    else if (key == "frictionCoefficient")
        s.frictionCoefficient = value;
    else if (key == "lubrication")
        s.lubrication = value != 0.0;
    else if (key == "lubricationRadius")
        s.lubricationRadius = LubricationRadius(int(value));
    else if (key == "roughnessRatio")
        s.roughnessRatio = value;
    else if (key == "elastohydrodynamicGap")
        s.elastohydrodynamicGap = value != 0.0;
    else if (key == "maximumImpactSpeed")
        s.maximumImpactSpeed = value;
    else
        throw std::invalid_argument("setContactParameter: " + std::string(key) +
                                    " is in the table but not mapped");
}

double contactParameterValue(const ContactSettings& s, std::string_view key)
{
    entry(key);
    if (key == "normalModel") return double(int(s.normalModel));
    if (key == "restitution") return s.restitution;
    if (key == "normalStiffness") return s.normalStiffness;
    if (key == "tangentialStiffnessRatio") return s.tangentialStiffnessRatio;
    if (key == "youngModulus") return s.youngModulus;
    if (key == "poissonRatio") return s.poissonRatio;
    if (key == "tangentialModel") return double(int(s.tangentialModel));
    if (key == "frictionCoefficient") return s.frictionCoefficient;
    if (key == "lubrication") return s.lubrication ? 1.0 : 0.0;
    if (key == "lubricationRadius") return double(int(s.lubricationRadius));
    if (key == "roughnessRatio") return s.roughnessRatio;
    if (key == "elastohydrodynamicGap") return s.elastohydrodynamicGap ? 1.0 : 0.0;
    if (key == "maximumImpactSpeed") return s.maximumImpactSpeed;
    throw std::invalid_argument("contactParameterValue: " + std::string(key) +
                                " is in the table but not mapped");
}

} // namespace slurry::dem
