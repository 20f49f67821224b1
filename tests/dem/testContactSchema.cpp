// SPDX-License-Identifier: GPL-3.0-or-later
// The one table of contact parameters: ContactSettings' defaults are the
// table's, every entry maps to its own member, ranges are enforced.

#include "slurryDem/contact/ContactSchema.hpp"
#include "slurryDem/contact/ContactSettings.hpp"

#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

using namespace slurry::dem;

TEST(ContactSchema, defaultConstructedSettingsHoldTheTableDefaults)
{
    const ContactSettings settings;
    int members = 0;
    for (const ContactParameter& p : contactParameters) {
        if (!p.inSettings) continue;
        ++members;
        EXPECT_EQ(contactParameterValue(settings, p.key), p.defaultValue) << p.key;
        EXPECT_TRUE(p.contains(p.defaultValue)) << p.key << " default outside its range";
    }
    EXPECT_EQ(members, 13);
}

TEST(ContactSchema, lubricationIsOnByDefault)
{
    // The physical default for grains in water: the reference's model.
    EXPECT_TRUE(ContactSettings{}.lubrication);
    EXPECT_EQ(findContactParameter("lubrication")->defaultText(), "on");
}

TEST(ContactSchema, everyKeySetsItsOwnMember)
{
    // Setting one entry to a non-default value changes that entry only.
    for (const ContactParameter& p : contactParameters) {
        if (!p.inSettings) continue;
        double other = p.defaultValue;
        if (p.kind == ParameterKind::onOff) other = 1.0 - p.defaultValue;
        if (p.kind == ParameterKind::choice) other = p.defaultValue == 0.0 ? 1.0 : 0.0;
        if (p.kind == ParameterKind::real)
            other = p.contains(0.5 * p.defaultValue) ? 0.5 * p.defaultValue : 0.9 * p.defaultValue;
        ASSERT_NE(other, p.defaultValue) << p.key;
        ContactSettings s;
        setContactParameter(s, p.key, other);
        for (const ContactParameter& q : contactParameters) {
            if (!q.inSettings) continue;
            EXPECT_EQ(contactParameterValue(s, q.key), q.key == p.key ? other : q.defaultValue)
                << "setting " << p.key << " changed " << q.key;
        }
    }
}

TEST(ContactSchema, keysAreUniqueAndOutOfRangeValuesAreRefused)
{
    std::set<std::string> keys;
    for (const ContactParameter& p : contactParameters)
        EXPECT_TRUE(keys.insert(std::string(p.key)).second) << p.key << " twice";
    ContactSettings s;
    EXPECT_THROW(setContactParameter(s, "restitution", 0.0), std::invalid_argument);
    EXPECT_THROW(setContactParameter(s, "restitution", 1.5), std::invalid_argument);
    EXPECT_THROW(setContactParameter(s, "normalModel", 2.0), std::invalid_argument);
    EXPECT_THROW(setContactParameter(s, "lubrication", 0.5), std::invalid_argument);
    EXPECT_THROW(setContactParameter(s, "noSuchKey", 1.0), std::invalid_argument);
    EXPECT_THROW(setContactParameter(s, "apparentRadiusRatio", 1.1), std::invalid_argument);
    EXPECT_EQ(findContactParameter("restitution")->rangeText(), "(0, 1]");
    EXPECT_EQ(findContactParameter("normalModel")->rangeText(), "linear | hertz");
    EXPECT_EQ(findContactParameter("normalModel")->choiceIndex("hertz"), int(NormalModel::hertz));
    EXPECT_EQ(findContactParameter("tangentialModel")->choiceIndex("frictionless"),
              int(TangentialModel::frictionless));
}
