#include "pathlab/core/BenchmarkRun.h"

#include <algorithm>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "ComparisonFormat.h"
#include "pathlab/core/Metrics.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Seeding.h"
#include "pathlab/core/StatusWords.h"
#include "pathlab/planners/BezierFailure.h"

namespace pathlab::core
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace
{

/// Benchmark's post-run event: the checks counted, Bezier's account of a failed curve, and, for an exact
/// solution, the path (into @p record) and its metrics.
void addRunMetrics(const PlanningProblem &problem, const og::SimpleSetup &setup, const ob::Planner &ran,
                   ot::Benchmark::RunProperties &properties, RunRecord &record)
{
    const std::uint64_t checks = problem.validityChecker()->checkCount();
    // Bezier and BezierPaper say why a curve failed (interval, link, obstacle): the report quotes it. OMPL's log
    // separates values with ';', so none may appear in one.
    if (const auto *bezier = dynamic_cast<const planners::BezierFailureReporter *>(&ran);
        bezier && bezier->lastFailure().failed())
    {
        std::string why = bezier->lastFailure().message;
        std::replace(why.begin(), why.end(), ';', ',');
        std::replace(why.begin(), why.end(), '\n', ' ');
        properties["failure STRING"] = why;
    }
    // PathLab's planners say why they ended (SolveOutcome): results.csv words an ABORT with it.
    if (const std::string outcome = outcomeWords(ran); !outcome.empty())
        properties["outcome STRING"] = outcome;
    const ob::ProblemDefinitionPtr &pdef = setup.getProblemDefinition();
    properties["collision checks INTEGER"] = std::to_string(checks);
    properties["peak rss REAL"] = formatNumber(currentMemoryUsage().peakRssMiB);
    if (!pdef->hasExactSolution())
    {
        properties["recheck valid BOOLEAN"] = "0";
        return;
    }
    const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
    record.jointPath = jointPathOf(problem.jointLayout(), *path);
    const PathMetrics m = computeMetrics(problem, record.jointPath);
    properties["joint path length REAL"] = formatNumber(m.jointPathLength);
    properties["tool path length REAL"] = formatNumber(m.toolPathLengthMm);
    properties["resampled smoothness REAL"] = formatNumber(m.smoothness);
    properties["peak curvature REAL"] = formatNumber(m.peakCurvature);
    properties["squared jerk REAL"] = formatNumber(m.integratedSquaredJerk);
    properties["min clearance REAL"] = formatNumber(m.minClearanceMm);
    // The comparison's traversal time follows the path as a trajectory controller would; stopping at every
    // waypoint (point-to-point moves) would penalise finely sampled curves for their sampling.
    properties["traversal time REAL"] = formatNumber(m.traversalTimeSmooth);
    properties["traversal time ptp REAL"] = formatNumber(m.traversalTimeTrapezoidal);
    properties["recheck valid BOOLEAN"] = m.recheckValid ? "1" : "0";
    properties["waypoints INTEGER"] = std::to_string(m.waypoints);
}

}  // namespace

RunRecord runCell(const PlanningProblem &problem, const ComparisonSpec &spec, const RunCell &cell)
{
    const PlannerConfig &config = spec.planners.at(cell.planner);
    // Samplers draw from OMPL's reseeded generator, as in every comparison recorded so far (Seeding.h).
    SeedScope seeding(cell.seed, SamplerSeeding::ProcessGenerator);
    og::SimpleSetupPtr setup = problem.makeSetup();
    ot::Benchmark benchmark(*setup, problem.scene().name);
    ob::PlannerPtr planner = PlannerRegistry::global().allocate(config.planner, problem.spaceInformation());
    configurePlanner(problem, *planner);
    applyPlannerParams(*planner, config.params);
    problem.setGoalFor(*setup, *planner);
    // BIT* names its default k-nearest variant "kBITstar" and refuses (with a warning per run) to be renamed
    // "BITstar", a name OMPL keeps for the r-disc variant; records carry the label either way.
    if (planner->getName() != "k" + config.label)
        planner->setName(config.label);
    dropProgressProperties(*planner);
    benchmark.addPlanner(planner);
    seeding.release();

    RunRecord record;
    record.cell = cell.index;
    record.scene = problem.scene().name;
    record.label = config.label;
    record.planner = config.planner;
    record.run = cell.run;
    record.seed = cell.seed;

    benchmark.setPreRunEvent([&](const ob::PlannerPtr &) { problem.validityChecker()->resetCheckCount(); });
    benchmark.setPostRunEvent([&](const ob::PlannerPtr &ran, ot::Benchmark::RunProperties &properties)
                              { addRunMetrics(problem, *setup, *ran, properties, record); });

    ot::Benchmark::Request request(config.timeLimit.value_or(spec.timeLimit), spec.memoryLimitMb, 1, 0.05, false, false,
                                   spec.simplify);
    benchmark.benchmark(request);
    const auto &experiment = benchmark.getRecordedExperimentData();
    if (!experiment.planners.empty() && !experiment.planners[0].runs.empty())
    {
        record.properties = experiment.planners[0].runs[0];
        record.plannerParams = experiment.planners[0].common;
    }
    return record;
}

}  // namespace pathlab::core
