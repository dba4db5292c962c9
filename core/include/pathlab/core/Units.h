#pragma once
/// @file
/// Length and angle units of scene files and of what PathLab shows: their names, their conversion to and from
/// SI (metres, radians) and the parsing of unit names. The core holds every quantity in SI; the scene reader,
/// the scene writer, the CLI and the GUI all convert through these functions, so a number written back reads
/// to the same double.
///
/// π is spelled `M_PI` throughout core and GUI (the constants below are made from it).

#include <cmath>
#include <optional>
#include <string_view>

namespace pathlab::core
{

/// Length unit of a scene file. The core always works in metres.
enum class LengthUnit
{
    Metre,
    Centimetre,
    Millimetre
};

/// Angle unit of a scene file. The core always works in radians.
enum class AngleUnit
{
    Radian,
    Degree
};

/// Degrees in one radian (180 / π).
inline constexpr double kDegreesPerRadian = 180.0 / M_PI;
/// Radians in one degree (π / 180).
inline constexpr double kRadiansPerDegree = M_PI / 180.0;

/// How many @p unit make one metre (1000 for mm, 100 for cm, 1 for m).
double unitsPerMetre(LengthUnit unit);

/// @p value in @p unit, in metres. Divides by unitsPerMetre() (0.001 is inexact; the quotient is correctly
/// rounded), so `lengthToSi(302.5, Millimetre)` is the double nearest to 0.3025.
double lengthToSi(double value, LengthUnit unit);
/// @p metres in @p unit: multiplies by unitsPerMetre().
double lengthFromSi(double metres, LengthUnit unit);

/// @p value in @p unit, in radians: degrees times kRadiansPerDegree.
double angleToSi(double value, AngleUnit unit);
/// @p radians in @p unit: times kDegreesPerRadian for degrees.
double angleFromSi(double radians, AngleUnit unit);

/// The unit's name as scene files write it: "mm", "cm" or "m".
const char *lengthUnitName(LengthUnit unit);
/// The unit's name as scene files write it: "deg" or "rad".
const char *angleUnitName(AngleUnit unit);

/// The length unit a scene file names ("mm", "cm", "m"; exact, case-sensitive); nullopt for anything else.
std::optional<LengthUnit> parseLengthUnit(std::string_view name);
/// The angle unit a scene file names ("deg", "rad"; exact, case-sensitive); nullopt for anything else.
std::optional<AngleUnit> parseAngleUnit(std::string_view name);

}  // namespace pathlab::core
