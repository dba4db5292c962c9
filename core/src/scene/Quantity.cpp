#include "Quantity.h"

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

double toSi(double value, Quantity q, const SceneUnits &units)
{
    switch (q)
    {
        case Quantity::Length:
            return lengthToSi(value, units.length);
        case Quantity::Angle:
            return angleToSi(value, units.angle);
        case Quantity::Plain:
            break;
    }
    return value;
}

double fromSi(double value, Quantity q, const SceneUnits &units)
{
    switch (q)
    {
        case Quantity::Length:
            return lengthFromSi(value, units.length);
        case Quantity::Angle:
            return angleFromSi(value, units.angle);
        case Quantity::Plain:
            break;
    }
    return value;
}

}  // namespace pathlab::core::detail
