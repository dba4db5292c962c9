#pragma once
/// @file
/// What a comparison compares (ComparisonSpec: scenes, planner configurations, runs, limits, seed) and its
/// comparison file, in the spirit of OMPL.app's `.cfg`: read, and written back as `comparison.cfg`.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace pathlab::core
{

/// One planner under one name with its parameters (OMPL.app's `[planner]` section entries).
struct PlannerConfig
{
    std::string label;    ///< name in reports; unique within a comparison ("RRTConnect", "RRTConnect_r0.2")
    std::string planner;  ///< registry name of the planner to allocate
    std::vector<std::pair<std::string, std::string>> params;
    /// This configuration's time limit per run (s), instead of the comparison's; `time_limit=` in a
    /// comparison file's [planner] line. Lets exact planners that stop when done get more time than
    /// optimizing planners, which always use all of it.
    std::optional<double> timeLimit;
};

/// Longest time limit per run (s) a comparison file accepts: 11.6 days. OMPL turns time limits into integer
/// clock ticks, which a larger double would overflow.
inline constexpr double kMaxComparisonTimeLimit = 1.0e6;
/// Most runs per configuration a comparison file (or `--runs`) may ask for.
inline constexpr unsigned int kMaxComparisonRuns = 100000;
/// Most runs in one comparison (scenes x configurations x runs): about 12 days at 1 s a run. runMatrix()
/// refuses more, instead of trying to allocate the whole matrix.
inline constexpr std::size_t kMaxComparisonCells = 1000000;

/// A file a comparison's runs depend on besides its scene files (a robot's URDF), with its content hash.
struct InputFile
{
    std::string path;  ///< absolute
    std::string hash;  ///< contentHash() of its bytes (ComparisonInputs.h)
    bool operator==(const InputFile &) const = default;
};

/// Content hashes of what a comparison's runs used (ComparisonInputs.h makes them): `comparison.cfg`'s
/// `[inputs]` section. Each run record carries its cell's share, so `pathlab merge` and `compare --resume` can
/// refuse runs of an edited scene, robot or planner configuration.
struct RecordedInputs
{
    std::vector<std::string> sceneHashes;              ///< per ComparisonSpec::scenes entry: the scene file
    std::vector<std::vector<InputFile>> robotFiles;    ///< per ComparisonSpec::scenes entry: its robot files
    std::map<std::string, std::string> plannerHashes;  ///< by label: plannerConfigHash()
    bool empty() const
    {
        return sceneHashes.empty() && robotFiles.empty() && plannerHashes.empty();
    }
    bool operator==(const RecordedInputs &) const = default;
};

/// What to compare.
struct ComparisonSpec
{
    std::vector<std::string> scenes;  ///< scene files
    std::vector<PlannerConfig> planners;
    unsigned int runs = 20;
    double timeLimit = 1.0;       ///< s per run
    double memoryLimitMb = 4096;  ///< per run, as OMPL's Benchmark measures it
    unsigned int seed = 1;        ///< base seed; every run's seed derives from it (runSeed())
    bool simplify = false;        ///< OMPL Benchmark's simplification step (off: paths as planned)
    /// What the runs used, by content: filled when a comparison is loaded (loadComparison()), read back from
    /// `comparison.cfg`; empty in a hand-written comparison file.
    RecordedInputs inputs;
};

/// Whether @p a and @p b describe the same comparison: the same scenes, configurations, runs, limits and seed
/// (their comparison file texts agree). Their recorded inputs are not compared: checkInputsUnchanged() does that
/// and names the file that changed.
bool sameComparison(const ComparisonSpec &a, const ComparisonSpec &b);

/// PathLab's default comparison planners: ours and a set of OMPL's.
std::vector<PlannerConfig> defaultComparisonPlanners();

/// Parses `--planners A,B,...`: each entry a registry name, optionally `label=Planner`.
std::vector<PlannerConfig> parsePlannerList(const std::string &list);

/// Reads a comparison file in the spirit of OMPL.app's `.cfg`:
/// ```
/// [benchmark]
/// time_limit = 2
/// runs = 20
/// seed = 1
/// scenes = scenes/paper/bezier_case1.yaml scenes/paper/astar_case1.yaml
/// [planner]
/// RRTConnect =
/// RRTConnect_short = RRTConnect range=0.2
/// AStar = AStar resolution=0.05 any_angle=0 time_limit=1
/// ```
/// Scene paths are relative to the file. @throws Error naming the file, line and key.
ComparisonSpec readComparisonFile(const std::filesystem::path &file);

/// The comparison file text of @p spec, readable with readComparisonFile() (scene paths made absolute, and the
/// `[inputs]` section when @p spec has recorded inputs): what `pathlab compare` and the desktop app write as
/// `comparison.cfg`, so `merge` and `--resume` see the same matrix. @throws Error for a scene path that a
/// comparison file cannot hold (white space or `#` in it).
std::string comparisonFileText(const ComparisonSpec &spec);

}  // namespace pathlab::core
