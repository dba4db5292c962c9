#pragma once
/// @file
/// Lengths and angles as the user sees them: in the scene file's own units (the core holds SI).

#include <QtCore/QString>

#include "pathlab/core/Scene.h"

namespace pathlab::gui
{

/// Scene length units per metre (1000 for mm).
inline double lengthScale(const core::Scene &scene)
{
    switch (scene.units.length)
    {
        case core::LengthUnit::Millimetre:
            return 1000.0;
        case core::LengthUnit::Centimetre:
            return 100.0;
        case core::LengthUnit::Metre:
            break;
    }
    return 1.0;
}

inline QString lengthUnitName(const core::Scene &scene)
{
    switch (scene.units.length)
    {
        case core::LengthUnit::Millimetre:
            return QStringLiteral("mm");
        case core::LengthUnit::Centimetre:
            return QStringLiteral("cm");
        case core::LengthUnit::Metre:
            break;
    }
    return QStringLiteral("m");
}

}  // namespace pathlab::gui
