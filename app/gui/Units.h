#pragma once
/// @file
/// Lengths and angles as the user sees them: in the scene file's own units (the core holds SI). A thin Qt
/// layer over pathlab/core/Units.h, which does every conversion.

#include <QtCore/QString>

#include "pathlab/core/Scene.h"
#include "pathlab/core/Units.h"

namespace pathlab::gui
{

/// Scene length units per metre (1000 for mm).
inline double lengthScale(const core::Scene &scene)
{
    return core::unitsPerMetre(scene.units.length);
}

/// The scene's length unit as the file writes it ("mm").
inline QString lengthUnitName(const core::Scene &scene)
{
    return QString::fromLatin1(core::lengthUnitName(scene.units.length));
}

}  // namespace pathlab::gui
