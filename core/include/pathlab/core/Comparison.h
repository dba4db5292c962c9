#pragma once
/// @file
/// Planner comparisons: a run matrix of scenes x planner configurations x runs, each run through
/// ompl::tools::Benchmark with PathLab's metrics added as run properties, stored as one JSON line per run
/// so an interrupted comparison keeps every finished run, and reports built from those records (OMPL
/// benchmark logs, results.csv, summary.md).

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pathlab/core/Problem.h"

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
};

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

/// One cell of the run matrix.
struct RunCell
{
    std::size_t index = 0;  ///< position in the full matrix (scene-major, then planner, then run)
    std::size_t scene = 0;
    std::size_t planner = 0;
    unsigned int run = 0;
    std::uint32_t seed = 0;
};

/// Every cell, in a fixed order that does not depend on jobs or shards.
/// @throws Error when the matrix has more than kMaxComparisonCells cells.
std::vector<RunCell> runMatrix(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames);
/// The cells of shard @p k (1-based) of @p n: those whose index % n == k - 1.
std::vector<RunCell> shardCells(const std::vector<RunCell> &cells, unsigned int k, unsigned int n);
/// Seed of one run: a hash of the base seed, the scene name, the planner label and the run number, so a run
/// gets the same seed whichever process, thread or shard executes it.
std::uint32_t runSeed(unsigned int baseSeed, const std::string &scene, const std::string &label, unsigned int run);

/// The record of one finished run.
struct RunRecord
{
    std::size_t cell = 0;
    std::string scene;    ///< scene name
    std::string label;    ///< planner configuration label
    std::string planner;  ///< registry planner name
    unsigned int run = 0;
    std::uint32_t seed = 0;
    /// OMPL Benchmark's run properties ("time REAL" -> "0.012") plus PathLab's metrics (metricProperties()).
    std::map<std::string, std::string> properties;
    /// The planner's parameters as OMPL's Benchmark records them (common properties).
    std::map<std::string, std::string> plannerParams;
    std::vector<std::vector<double>> jointPath;  ///< the path, for pictures of the best runs

    /// Value of a REAL/INTEGER/BOOLEAN property (by its name without the type), NaN when missing.
    double number(const std::string &name) const;
    bool exact() const;   ///< the planner reported an exact solution
    bool solved() const;  ///< exact solution and the independent re-check passed
};

/// The metric columns PathLab adds to every run: property name (without type), OMPL type, unit, and a
/// short description. Used for the logs, results.csv and summary.md alike.
struct MetricColumn
{
    std::string name;
    std::string type;  ///< REAL, INTEGER or BOOLEAN
    std::string unit;
    std::string description;
};
const std::vector<MetricColumn> &metricColumns();

/// Runs one cell: reseeds OMPL, allocates a fresh planner, and runs it once through ompl::tools::Benchmark
/// on a fresh SimpleSetup of @p problem, adding PathLab's metrics in the post-run event.
RunRecord runCell(const PlanningProblem &problem, const ComparisonSpec &spec, const RunCell &cell);

/// One JSON line (no newline) and back. @throws Error naming @p source and @p line on a malformed line.
std::string runRecordToJson(const RunRecord &record);
RunRecord runRecordFromJson(const std::string &line, const std::string &source, int lineNumber);

/// Reads every `runs/*.jsonl` under @p dir (what a comparison or a shard wrote). A truncated last line (a
/// run killed mid-write) is skipped. Duplicate cells keep the first record.
std::vector<RunRecord> readRunRecords(const std::filesystem::path &dir);

/// Writes the per-scene OMPL benchmark log (what `ompl_benchmark_statistics` reads) for the records of
/// @p sceneName, through OMPL's own log writer.
void writeOmplLog(const PlanningProblem &problem, const ComparisonSpec &spec, const std::vector<RunRecord> &records,
                  const std::filesystem::path &file);
/// One row per run, every metric.
void writeResultsCsv(const std::vector<RunRecord> &records, const std::filesystem::path &file);
/// Per scene and planner: success rate, median and quartiles of each metric; then the paper's Table 4
/// beside PathLab's measurements and the conclusions drawn from them.
std::string summaryMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                            const std::vector<RunRecord> &records);

/// The comparison file text of @p spec, readable with readComparisonFile() (scene paths made absolute): what
/// `pathlab compare` and the desktop app write as `comparison.cfg`, so `merge` and `--resume` see the same matrix.
std::string comparisonFileText(const ComparisonSpec &spec);

/// Writes a comparison's tables into @p out: `<scene>.log` (writeOmplLog()) for every scene with records,
/// `results.csv` and `summary.md`. @p problems and @p sceneNames are parallel (one per scene of @p spec).
/// `pathlab compare` and the desktop app's export both call it, so they write the same files.
void writeComparisonTables(const std::filesystem::path &out, const ComparisonSpec &spec,
                           const std::vector<std::shared_ptr<PlanningProblem>> &problems,
                           const std::vector<std::string> &sceneNames, const std::vector<RunRecord> &records);

/// Quartiles by linear interpolation between order statistics (numpy's default, type 7).
struct Quartiles
{
    std::size_t count = 0;
    double q1 = 0.0, median = 0.0, q3 = 0.0, min = 0.0, max = 0.0;
};
Quartiles quartiles(std::vector<double> values);

/// The best run of each (scene, label): solved and re-checked, shortest joint path.
std::map<std::pair<std::string, std::string>, const RunRecord *> bestRuns(const std::vector<RunRecord> &records);

}  // namespace pathlab::core
