#pragma once
/// @file
/// Running a comparison: its scenes loaded and its runnable cells (LoadedComparison), and the one runner that
/// `pathlab compare` and the desktop app share (runComparison), in this thread or in worker processes.

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/RunMatrix.h"
#include "pathlab/core/RunRecord.h"

namespace pathlab::core
{

/// A comparison ready to run: its spec, one problem per scene, and the cells that can run.
struct LoadedComparison
{
    ComparisonSpec spec;
    std::vector<std::shared_ptr<PlanningProblem>> problems;  ///< one per scene, parallel to sceneNames
    std::vector<std::string> sceneNames;
    /// runMatrix()'s cells less those that cannot run: the paper's Bezier method (kBezierPaperName) needs the
    /// scene's control points, so it has no cells in scenes without them.
    std::vector<RunCell> cells;
};

/// Loads every scene of @p spec and hashes its inputs (currentInputs(), ComparisonInputs.h) into the result's
/// spec. @throws JobFailed for a scene that cannot be planned (its start or goal collides), Error for a scene
/// that cannot be read or two scenes with one name.
LoadedComparison loadComparison(const ComparisonSpec &spec);
/// The same for problems the caller already holds (the desktop app's document); @p sceneNames parallel.
LoadedComparison prepareComparison(ComparisonSpec spec, std::vector<std::shared_ptr<PlanningProblem>> problems,
                                   std::vector<std::string> sceneNames);
/// Allocates every configuration's planner and applies its parameters, so that an unknown planner or parameter
/// fails before any run starts. @throws Error naming it.
void checkPlannerConfigs(const LoadedComparison &comparison);
/// The cells of @p cells that @p records holds no record of (what `--resume` still has to run).
std::vector<RunCell> cellsWithoutRecords(const std::vector<RunCell> &cells, const std::vector<RunRecord> &records);

/// One line on a finished run: "bezier_case1 Bezier #2: solved in 0.0123 s".
std::string describeRun(const RunRecord &record);

/// What the runner reports after each finished run, on the thread that called runComparison().
struct FinishedRun
{
    std::string description;      ///< describeRun() of the record
    RunRecord *record = nullptr;  ///< the record, which the callback may move from; null from a worker process
};

/// How runComparison() runs the cells.
struct RunnerOptions
{
    /// Worker processes. 1 (or a single cell) runs every cell in the calling thread, one after another.
    unsigned int jobs = 1;
    /// Each finished run is appended to `recordsDir/TAG-W.jsonl` (RunRecordFile) before it is reported, W being
    /// the worker (0 in the calling thread). Empty: records are not written (the callback gets them).
    std::filesystem::path recordsDir;
    std::string tag = "part";
    /// Checked before each run in the calling thread (jobs = 1): set, the runner returns after the current run.
    /// Worker processes do not see it.
    const std::atomic<bool> *cancel = nullptr;
    /// After each run (see FinishedRun). May be empty.
    std::function<void(FinishedRun &)> onFinished;
    /// Notes for the user, e.g. that an incomplete last record of an interrupted comparison was cut off (its run
    /// is redone). Empty: they go to core's log as warnings.
    std::function<void(const std::string &)> onNotice;
};

/// Runs @p cells of @p comparison with runCell(), each run's result depending only on its cell: the same
/// whatever the jobs, shards or resumes. @throws Error when a run fails in the calling thread, or, once all
/// have ended, when a worker process failed (the finished runs are on disk; the message says how to resume).
void runComparison(const LoadedComparison &comparison, const std::vector<RunCell> &cells, const RunnerOptions &options);

}  // namespace pathlab::core
