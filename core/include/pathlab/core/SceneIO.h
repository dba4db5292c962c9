#pragma once
/// @file
/// Reading and writing scene files (YAML, docs/scene-format.md) and importing MoveIt `.scene` files. Includes
/// SceneGeometry.h, which turns scene obstacles into collision obstacles.
///
/// Where each part lives: core/src/scene/SceneReader.cpp reads every scene field (the schema),
/// SceneWriter.cpp writes them, MoveItImport.cpp imports `.scene` files, SceneFile.cpp reads input files,
/// SceneGeometry.cpp places obstacles; YamlFieldReader and YamlDocument are the located-YAML framework the
/// reader is built on.
///
/// Every failure throws pathlab::core::Error with one line that names the file, line, column and field:
/// `scene.yaml:12:5: obstacles[2].box.size: expected 3 positive numbers`.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Scene.h"
#include "pathlab/core/SceneGeometry.h"

namespace pathlab::core
{

/// Scene and MoveIt files larger than this are refused before parsing (scenes are a few kilobytes).
inline constexpr std::size_t kMaxSceneFileBytes = 8u * 1024u * 1024u;
/// Deepest `[`/`{` nesting accepted in a scene file (the format itself needs 3).
inline constexpr int kMaxSceneNesting = 32;
/// Largest magnitude accepted for a length, in metres (10 km; anything bigger is a unit mistake).
inline constexpr double kMaxSceneLength = 1.0e4;
/// Largest magnitude accepted for an angle, in radians.
inline constexpr double kMaxSceneAngle = 1.0e3;

/// Reads a whole input file for @p what ("scene file", "URDF file", ...). Refuses, with an Error naming the file
/// and the reason, a missing file, a folder, anything but a regular file (a FIFO would block) and files over
/// kMaxSceneFileBytes.
std::string readTextFile(const std::filesystem::path &file, const char *what);

/// Reads a scene file. Relative URDF paths are resolved against the file's folder; error messages use
/// @p file as given.
/// @throws Error when the file is missing, unreadable, too big, not valid YAML or not a valid scene.
Scene loadScene(const std::filesystem::path &file);

/// Parses scene YAML text. @p sourceName names the text in error messages and is kept in Scene::sourceName;
/// @p baseDir is the folder relative URDF paths are resolved against. When the text has no `name`, the
/// stem of @p sourceName is used.
/// @throws Error as loadScene() does.
Scene parseScene(const std::string &yamlText, const std::string &sourceName, const std::filesystem::path &baseDir);

/// Writes a scene as YAML in its own units, keys in the documented order, vectors in flow style; numbers in
/// the shortest form (at most 17 significant digits, usually the digits originally written) that reads
/// back to exactly the same SI value, so `parseScene(emitScene(s)) == s`.
/// @throws Error when the scene cannot be written (a URDF robot without a URDF path).
std::string emitScene(const Scene &scene);

/// How emitScene() and saveScene() write a scene beyond the defaults (the exact shortest round trip, a fresh
/// text). The desktop app saves with both set: values as a user would type them, and the file's comments kept.
struct SceneWriteOptions
{
    /// Largest change (m) a length may take to be written shorter. 0: the exact shortest round trip. Values
    /// computed in SI (a midpoint, a drag, inverse kinematics) carry float noise that no one typed
    /// (205.00000000000006 mm); 1e-7 m writes that as 205 and moves nothing measurably.
    double lengthTolerance = 0.0;
    /// The same for angles (rad).
    double angleTolerance = 0.0;
    /// The text of the file the scene came from (read from the scene's baseDir), when there is one. The new
    /// text keeps its header comment, its top-level key order, and verbatim (comments and layout included)
    /// every top-level part, and every obstacle entry, whose written form did not change; changed parts are
    /// written fresh where they were, keeping the comment lines above them, and new parts go where the
    /// documented order puts them. A text that is not a valid scene keeps only its header comment.
    std::optional<std::string> previousText;
};

/// emitScene() with options (tolerances, the previous text to keep comments and layout from).
std::string emitScene(const Scene &scene, const SceneWriteOptions &options);

/// Writes bytes to an open file descriptor and throws on failure (AtomicFile.h's FileWriter); tests inject a
/// failing one.
using SceneFileWriter = FileWriter;

/// Saves a scene atomically through writeFileAtomically(): a temporary file in the target's folder, fsync,
/// rename over @p file, fsync of the folder. On any failure the previous file is left intact and the
/// temporary file is removed. A relative URDF path is rewritten relative to the new folder when the scene
/// moves, so the saved file still finds its robot.
/// @throws Error naming @p file.
void saveScene(const Scene &scene, const std::filesystem::path &file);

/// saveScene() with an injected writer (tests simulate a full disk or an interrupted write with it).
void saveScene(const Scene &scene, const std::filesystem::path &file, const SceneFileWriter &writer);

/// saveScene() writing with @p options (SceneWriteOptions); @p writer may be empty (the default writer).
void saveScene(const Scene &scene, const std::filesystem::path &file, const SceneWriteOptions &options,
               const SceneFileWriter &writer = {});

/// Imports a MoveIt `.scene` text file (PlanningScene::saveGeometryToStream), both the old layout (shape
/// count right after `* name`) and the newer one (object pose first, subframes after the shapes). Boxes,
/// spheres, cylinders, cones and meshes (geometric_shapes' text: counts, vertices, triangles; they become inline
/// mesh obstacles) are supported; planes and octrees are refused. MoveIt's metres and quaternions become
/// SI positions and URDF roll-pitch-yaw; the scene's units are set to m and rad.
///
/// An object with one shape becomes one obstacle named like the object; an object with n > 1 shapes becomes
/// obstacles `<object>_1` … `<object>_n`. A `.scene` file has no robot: the result's robot is an empty
/// UrdfRobot that must be set before saving.
/// @throws Error naming the file and line when the file is missing, truncated or malformed.
Scene importMoveItScene(const std::filesystem::path &file);

/// "file:line:column: field: what" for something in @p scene, citing @p mark (use for checks made after
/// loading, e.g. a start in collision).
std::string sceneLocation(const Scene &scene, const SourceMark &mark, const std::string &field,
                          const std::string &what);

}  // namespace pathlab::core
