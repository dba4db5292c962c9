#pragma once
/// @file
/// What a comparison's runs depend on, by content: a hash of each scene file, of its robot files and of each
/// planner configuration (RecordedInputs, ComparisonSpec.h). `comparison.cfg` records them and so does every run
/// record, so `pathlab merge` and `compare --resume` can refuse to mix runs of an edited input and say which
/// file changed.
///
/// The hash is FNV-1a, 64-bit: a change detector, not a cryptographic hash. It catches edits, mix-ups and
/// copies between folders; it does not resist someone crafting a file with the same hash (PathLab has no
/// OpenSSL dependency, and comparison folders are not signed anyway).

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/RunMatrix.h"
#include "pathlab/core/RunRecord.h"
#include "pathlab/core/Scene.h"

namespace pathlab::core
{

/// FNV-1a, 64-bit, of @p bytes.
std::uint64_t fnv1a64(std::string_view bytes);
/// "fnv1a64:" and the 16 lower-case hex digits of fnv1a64(@p bytes).
std::string contentHash(std::string_view bytes);
/// Whether @p text has contentHash()'s form.
bool isContentHash(std::string_view text);
/// contentHash() of a file's bytes, read without a size limit. @throws Error when it is missing, not a regular
/// file (a FIFO would block) or unreadable.
std::string fileContentHash(const std::filesystem::path &file);

/// The files besides the scene file that @p scene's runs depend on: its URDF (none for a point robot).
std::vector<std::filesystem::path> robotFiles(const Scene &scene);
/// The hash of one planner configuration as its runs see it: label, planner, parameters and time limit, and the
/// comparison's per-run settings (time and memory limits, simplification).
std::string plannerConfigHash(const ComparisonSpec &spec, const PlannerConfig &config);
/// One hash of a scene's robot files (what a run record carries).
std::string robotFilesHash(const std::vector<InputFile> &files);

/// The inputs of a comparison of @p spec over @p problems (parallel to its scenes): each scene's file as it is on
/// disk now (a scene with no file, the desktop app's unsaved one, by the text saveScene() would write), its robot
/// files, each configuration. @throws Error when a file cannot be read.
RecordedInputs currentInputs(const ComparisonSpec &spec, const std::vector<std::shared_ptr<PlanningProblem>> &problems);

/// Gives @p record its cell's share of @p spec's recorded inputs (scene, robot files, configuration); nothing when
/// @p spec has none. The comparison runner calls it before a record is written.
void stampInputs(RunRecord &record, const ComparisonSpec &spec, const RunCell &cell);

/// Refuses, naming the file or configuration, a difference between the inputs @p recorded (in @p recordedIn, a
/// `comparison.cfg`) and @p current, both of @p spec's comparison. @p what says who refuses ("--resume",
/// "merge"). @throws Error.
void checkInputsUnchanged(const RecordedInputs &recorded, const RecordedInputs &current, const ComparisonSpec &spec,
                          const std::string &recordedIn, const std::string &what);

}  // namespace pathlab::core
