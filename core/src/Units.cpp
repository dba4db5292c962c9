#include "pathlab/core/Units.h"

namespace pathlab::core
{

double unitsPerMetre(LengthUnit unit)
{
    switch (unit)
    {
        case LengthUnit::Millimetre:
            return 1000.0;
        case LengthUnit::Centimetre:
            return 100.0;
        case LengthUnit::Metre:
            break;
    }
    return 1.0;
}

double lengthToSi(double value, LengthUnit unit)
{
    return value / unitsPerMetre(unit);
}

double lengthFromSi(double metres, LengthUnit unit)
{
    return metres * unitsPerMetre(unit);
}

double angleToSi(double value, AngleUnit unit)
{
    return unit == AngleUnit::Degree ? value * kRadiansPerDegree : value;
}

double angleFromSi(double radians, AngleUnit unit)
{
    return unit == AngleUnit::Degree ? radians * kDegreesPerRadian : radians;
}

const char *lengthUnitName(LengthUnit unit)
{
    switch (unit)
    {
        case LengthUnit::Millimetre:
            return "mm";
        case LengthUnit::Centimetre:
            return "cm";
        case LengthUnit::Metre:
            break;
    }
    return "m";
}

const char *angleUnitName(AngleUnit unit)
{
    return unit == AngleUnit::Degree ? "deg" : "rad";
}

std::optional<LengthUnit> parseLengthUnit(std::string_view name)
{
    if (name == "mm")
        return LengthUnit::Millimetre;
    if (name == "cm")
        return LengthUnit::Centimetre;
    if (name == "m")
        return LengthUnit::Metre;
    return std::nullopt;
}

std::optional<AngleUnit> parseAngleUnit(std::string_view name)
{
    if (name == "deg")
        return AngleUnit::Degree;
    if (name == "rad")
        return AngleUnit::Radian;
    return std::nullopt;
}

}  // namespace pathlab::core
