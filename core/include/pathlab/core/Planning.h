#pragma once
/// @file
/// Running one planner on a PlanningProblem and describing the result.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>

#include "pathlab/core/Problem.h"

namespace pathlab::core
{

/// What to plan with.
struct PlanRequest
{
    std::string planner = "RRTConnect";
    double timeLimit = 1.0;  ///< s
    /// OMPL's process-wide seed. It only takes effect before the first random sample in the process (loading
    /// a problem already draws some), so programs set it at start-up; plan() sets it when given.
    std::optional<unsigned int> seed;
    bool simplify = false;  ///< OMPL PathSimplifier after solving
    /// Planner parameters by name, as OMPL's ParamSet takes them ("range" = "0.5").
    std::vector<std::pair<std::string, std::string>> params;
    bool keepPlannerData = false;  ///< copy the planner's graph into PlanResult
    /// Set to true from any thread to stop solve() (and simplification) early, as the time limit would: the
    /// planner returns within its reaction time to OMPL's termination condition. Not owned; may be null.
    const std::atomic<bool> *cancel = nullptr;
    /// Called on the planning thread just before the planner's solve() starts and just after it returns
    /// (setup and post-processing excluded), so callers can time cancel and deadline latency or show
    /// progress. Either may be empty; they must not throw.
    std::function<void()> onSolveStart;
    std::function<void()> onSolveEnd;
};

/// The outcome of one plan.
struct PlanResult
{
    std::string planner;
    std::string status;   ///< OMPL's PlannerStatus as text ("Exact solution", "Timeout", ...)
    bool solved = false;  ///< an exact solution was found
    bool approximate = false;
    bool cancelled = false;                      ///< PlanRequest::cancel was set before solve() returned
    double planningTime = 0.0;                   ///< s, OMPL's measured solve time
    double simplifyTime = 0.0;                   ///< s
    std::vector<std::vector<double>> jointPath;  ///< rad (point robots: m)
    std::vector<Eigen::Vector3d> toolPath;       ///< m, tool point of every waypoint
    double length = 0.0;                         ///< joint-space path length (rad; point robots m)
    double toolPathLength = 0.0;                 ///< m, polyline through the tool points of the densified path
    bool recheckValid = false;                   ///< independent re-check at 10x the planning resolution
    std::string recheckMessage;                  ///< the first invalid point when the re-check fails
    /// State validity checks during solve(), counted on the problem's checker: plans running at the same time
    /// on one PlanningProblem count each other's too (the checker cannot tell which plan asked, and OMPL's
    /// PRM checks from a thread of its own). Plan on separate problems for exact per-plan counts.
    std::uint64_t collisionChecks = 0;
    /// The planner's graph (OMPL PlannerData) when PlanRequest::keepPlannerData: a sampling planner's tree
    /// or roadmap, A*'s expanded lattice. Vertices are configurations; edges index them.
    std::vector<std::vector<double>> graphVertices;
    std::vector<std::pair<unsigned int, unsigned int>> graphEdges;
};

/// Allocates the planner through the registry, applies the parameters, solves with a timed termination
/// condition, optionally simplifies, and re-checks the path independently.
/// Removes the planner's progress properties, so that ompl::tools::Benchmark starts no thread sampling them.
/// OMPL 1.5.2's Benchmark calls them from a second thread while solve() runs, unlocked; BIT*'s walk its
/// nearest-neighbour structure as solve() changes it, which crashed about one BIT* run in 300 in the demo.
/// PathLab's logs carry no progress data, so comparisons call this on every planner.
void dropProgressProperties(ompl::base::Planner &planner);

/// @throws Error for an unknown planner or parameter; JobFailed (an Error) for an unusable problem (start or goal
/// in collision).
PlanResult plan(const PlanningProblem &problem, const PlanRequest &request);

/// Sets @p params on @p planner. @throws Error naming an unknown parameter or a rejected value (and the
/// parameters the planner has).
void applyPlannerParams(ompl::base::Planner &planner, const std::vector<std::pair<std::string, std::string>> &params);

/// Hands a PathLab planner what the scene knows beyond OMPL: the tool kinematics for workspace planners
/// (WorkspaceAStar, Bezier), the scene's workspace bounds, and for "BezierPaper" the scene's
/// `bezier.control_points`. Other planners are left as they are.
/// @throws Error when "BezierPaper" runs on a scene without control points.
void configurePlanner(const PlanningProblem &problem, ompl::base::Planner &planner);

/// Re-checks a joint path at @p subdivisions times the problem's motion resolution, with the collision
/// checker directly (not OMPL's motion validator). Returns an empty string when valid, else what failed where.
std::string recheckPath(const PlanningProblem &problem, const std::vector<std::vector<double>> &path,
                        int subdivisions = 10);

/// Result as JSON: status, planning time, joint path (rad, or point coordinates in scene units), tool path in
/// millimetres, lengths.
std::string planResultJson(const PlanningProblem &problem, const PlanResult &result);

/// Reads a result written by planResultJson() (planner, status, joint path back in SI units).
/// @throws Error naming the file when it is missing or malformed.
PlanResult readPlanResultJson(const std::filesystem::path &file);

}  // namespace pathlab::core
