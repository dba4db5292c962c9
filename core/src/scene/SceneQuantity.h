#pragma once
// What a number in a scene file measures (a length, an angle, or a plain number), the sign a field demands of
// it, and its conversion between the file's units and SI. Shared by the scene reader, the scene writer and the
// MoveIt importer.

#include "pathlab/core/Scene.h"

namespace pathlab::core::detail
{

/// What a number in a scene file measures; decides its unit conversion and its size limit.
enum class Quantity
{
    Length,
    Angle,
    Plain
};

/// The sign a field demands of its numbers.
enum class Sign
{
    Any,
    Positive,
    NonNegative
};

/// "positive ", "non-negative " or "" (for messages: "expected a positive number").
const char *signWord(Sign sign);
/// True when @p v has the sign @p sign demands.
bool signOk(double v, Sign sign);

/// A value written in the file's @p units, in SI (through Units.h, so writing and reading agree exactly).
double toSi(double value, Quantity q, const SceneUnits &units);
/// An SI value in the file's @p units.
double fromSi(double value, Quantity q, const SceneUnits &units);

}  // namespace pathlab::core::detail
