#pragma once
// A scene's source file, shared by the scene reader and the MoveIt importer: the name a scene gets from its
// file when it names none. (Reading the file itself is readTextFile() in SceneIO.h.)

#include <string>

namespace pathlab::core::detail
{

/// The stem of @p sourceName ("scenes/paper/x.yaml" gives "x"), or "scene" when it has none.
std::string defaultSceneName(const std::string &sourceName);

}  // namespace pathlab::core::detail
