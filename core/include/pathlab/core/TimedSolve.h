#pragma once
/// @file
/// One benchmark run timed as plan() times it: the planner's solve() under a plain timed termination condition,
/// with no thread inside the timed interval. OMPL 1.5.2's Benchmark runs `solve(ptc, 0.1)`, whose watcher thread
/// sleeps in 1 ms steps and is joined inside the timed interval, so it reports a 0.3 ms solve as about 1.3 ms.
/// Here memory and the planner's progress properties are sampled by a thread the timed interval never waits
/// for, as Benchmark samples plannerProgressProperties() (every `timeBetweenUpdates` s, "time REAL" first).

#include <atomic>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

namespace pathlab::core
{

/// s: PathLab's default progress period (issue 17's `--progress-period`). OMPL 1.5.2's Benchmark::Request defaults
/// timeBetweenUpdates to 0.05 s; 0.01 s gives Planner Arena's cost-over-time plots 100 points a second.
inline constexpr double kDefaultProgressPeriod = 0.01;

/// How to run one solve.
struct TimedSolveRequest
{
    double timeLimit = 1.0;  ///< s, a timedPlannerTerminationCondition started just before solve()
    /// MiB of resident-memory growth over the run's start at which the sampler thread stops the planner (the
    /// meaning of Benchmark's maxMem, checked every period instead of at every termination-condition call, which
    /// would read /proc in the planner's loop). <= 0: no limit.
    double memoryLimitMb = 4096.0;
    /// s between progress samples (and memory checks). <= 0: no progress samples; memory, if limited, is then
    /// checked every kDefaultProgressPeriod.
    double progressPeriod = kDefaultProgressPeriod;
    /// Set from any thread to stop solve() early, as plan()'s PlanRequest::cancel. Not owned; may be null.
    const std::atomic<bool> *cancel = nullptr;
};

/// What one solve gave.
struct TimedSolveResult
{
    ompl::base::PlannerStatus status = ompl::base::PlannerStatus::UNKNOWN;
    /// s: steady clock around planner.solve() alone (setup, sampler start and stop outside).
    double solveTime = 0.0;
    /// MiB: resident size after solve() less before, at least 0 (Benchmark's "memory REAL", which counts from
    /// the benchmark's start instead).
    double memoryMb = 0.0;
    double peakRssMiB = 0.0;          ///< MiB: the process's peak resident size (VmHWM) after solve()
    bool memoryLimitReached = false;  ///< the sampler stopped the planner for memory
    bool cancelled = false;           ///< TimedSolveRequest::cancel was set when solve() returned
    std::string error;                ///< what solve() threw (status CRASH then), as Benchmark catches it; else empty
    /// "time REAL" and the planner's progress property names, sorted: Benchmark's PlannerExperiment::
    /// progressPropertyNames. Empty when the planner has no progress properties or progressPeriod <= 0.
    std::vector<std::string> progressPropertyNames;
    /// One sample per period that ended before solve() returned: "time REAL" (s since the start of the run) and
    /// each property's value, as Benchmark's RunProgressData (one entry of PlannerExperiment::runsProgressData).
    ompl::tools::Benchmark::RunProgressData progress;
};

/// Runs @p planner once: setup() if it is not set up, then solve() under timedPlannerTerminationCondition
/// (@p request.timeLimit) joined by the sampler's memory stop and @p request.cancel, inside a StopChecksScope as in
/// plan(). A sampler thread runs only when there is something to sample (progress properties with a period > 0,
/// or a memory limit); it is started before and stopped after the timed interval, and the interval never waits
/// for it (a sample still being taken when solve() returns is waited for after the clock has stopped).
///
/// The sampler calls the planner's progress property functions while solve() runs, as OMPL's Benchmark does:
/// only sample planners whose properties are safe to read concurrently (OMPL 1.5.2's BIT* crashed about once in
/// 300 runs that way; see dropProgressProperties() in Planning.h). Like Benchmark, it does not clear the
/// planner or the problem definition; the caller does, between runs.
TimedSolveResult timedSolve(ompl::base::Planner &planner, const TimedSolveRequest &request = {});

/// The progress block of one planner in an OMPL benchmark log, exactly as Benchmark::saveResultsToStream()
/// writes it after the planner's runs: "N progress properties for each run", the names, "M runs", then per run
/// one line of samples, each sample its values in @p names order followed by ',' and the sample by ';'. Empty
/// when @p runs is empty (OMPL then writes no block). A value missing from a sample is written empty.
std::string progressLogBlock(const std::vector<std::string> &names,
                             const std::vector<ompl::tools::Benchmark::RunProgressData> &runs);

}  // namespace pathlab::core
