#include "SceneQuantity.h"

#include "pathlab/core/Units.h"

namespace pathlab::core::detail
{

const char *signWord(Sign sign)
{
    switch (sign)
    {
        case Sign::Positive:
            return "positive ";
        case Sign::NonNegative:
            return "non-negative ";
        case Sign::Any:
            break;
    }
    return "";
}

bool signOk(double v, Sign sign)
{
    switch (sign)
    {
        case Sign::Positive:
            return v > 0.0;
        case Sign::NonNegative:
            return v >= 0.0;
        case Sign::Any:
            break;
    }
    return true;
}

namespace
{

/// @p value through the length or the angle conversion, as @p q says; plain numbers pass unchanged.
double convert(double value, Quantity q, const SceneUnits &units, double (*length)(double, LengthUnit),
               double (*angle)(double, AngleUnit))
{
    switch (q)
    {
        case Quantity::Length:
            return length(value, units.length);
        case Quantity::Angle:
            return angle(value, units.angle);
        case Quantity::Plain:
            break;
    }
    return value;
}

}  // namespace

double toSi(double value, Quantity q, const SceneUnits &units)
{
    return convert(value, q, units, &lengthToSi, &angleToSi);
}

double fromSi(double value, Quantity q, const SceneUnits &units)
{
    return convert(value, q, units, &lengthFromSi, &angleFromSi);
}

}  // namespace pathlab::core::detail
