// pathlab/core/Units.h: the unit names scene files use, their parsing, and conversions to and from SI with known
// exact values (the scene reader and writer, the CLI and the GUI all convert through these).
#include <gtest/gtest.h>

#include <cmath>

#include "pathlab/core/Units.h"

using namespace pathlab::core;

TEST(Units, NamesAndParsingAgree)
{
    for (const LengthUnit unit : {LengthUnit::Metre, LengthUnit::Centimetre, LengthUnit::Millimetre})
        EXPECT_EQ(parseLengthUnit(lengthUnitName(unit)), unit) << lengthUnitName(unit);
    for (const AngleUnit unit : {AngleUnit::Radian, AngleUnit::Degree})
        EXPECT_EQ(parseAngleUnit(angleUnitName(unit)), unit) << angleUnitName(unit);
    EXPECT_STREQ(lengthUnitName(LengthUnit::Millimetre), "mm");
    EXPECT_STREQ(lengthUnitName(LengthUnit::Centimetre), "cm");
    EXPECT_STREQ(lengthUnitName(LengthUnit::Metre), "m");
    EXPECT_STREQ(angleUnitName(AngleUnit::Degree), "deg");
    EXPECT_STREQ(angleUnitName(AngleUnit::Radian), "rad");
}

TEST(Units, ParsingRefusesOtherSpellings)
{
    // Exact and case-sensitive, as scene files have always been read.
    for (const char *name : {"", "MM", "Mm", "mm ", "inch", "km", "metre", "millimetre"})
        EXPECT_FALSE(parseLengthUnit(name).has_value()) << "'" << name << "'";
    for (const char *name : {"", "DEG", "degrees", "degree", "radian", "rad ", "grad"})
        EXPECT_FALSE(parseAngleUnit(name).has_value()) << "'" << name << "'";
}

TEST(Units, LengthConversionsHaveKnownValues)
{
    EXPECT_EQ(unitsPerMetre(LengthUnit::Millimetre), 1000.0);
    EXPECT_EQ(unitsPerMetre(LengthUnit::Centimetre), 100.0);
    EXPECT_EQ(unitsPerMetre(LengthUnit::Metre), 1.0);
    // Division by 1000, not multiplication by the inexact 0.001: 9 mm is the double nearest 0.009.
    EXPECT_EQ(lengthToSi(302.5, LengthUnit::Millimetre), 0.3025);
    EXPECT_EQ(lengthToSi(9.0, LengthUnit::Millimetre), 0.009);
    EXPECT_NE(9.0 * 0.001, 0.009);  // what multiplying would give
    EXPECT_EQ(lengthToSi(250.0, LengthUnit::Centimetre), 2.5);
    EXPECT_EQ(lengthToSi(-1.25, LengthUnit::Metre), -1.25);
    EXPECT_EQ(lengthFromSi(0.04, LengthUnit::Millimetre), 40.0);
    EXPECT_EQ(lengthFromSi(0.5, LengthUnit::Centimetre), 50.0);
    EXPECT_EQ(lengthFromSi(7.0, LengthUnit::Metre), 7.0);
}

TEST(Units, AngleConversionsHaveKnownValues)
{
    EXPECT_EQ(kRadiansPerDegree, M_PI / 180.0);
    EXPECT_EQ(kDegreesPerRadian, 180.0 / M_PI);
    EXPECT_EQ(angleToSi(180.0, AngleUnit::Degree), M_PI);
    EXPECT_EQ(angleToSi(-90.0, AngleUnit::Degree), -M_PI / 2);
    EXPECT_EQ(angleToSi(0.25, AngleUnit::Radian), 0.25);
    EXPECT_EQ(angleFromSi(M_PI, AngleUnit::Degree), 180.0);
    EXPECT_EQ(angleFromSi(-M_PI / 2, AngleUnit::Degree), -90.0);
    EXPECT_EQ(angleFromSi(1.5, AngleUnit::Radian), 1.5);
    EXPECT_DOUBLE_EQ(angleToSi(45.0, AngleUnit::Degree), std::atan(1.0));
}
