#pragma once
/// @file
/// How every PathLab planner's solve() ends: one outcome type, one rule mapping it to OMPL's PlannerStatus.

#include <string>

#include <ompl/base/PlannerStatus.h>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/**
   What a PathLab planner's last solve() ended with. Each value has exactly one PlannerStatus (statusOf(), the
   "PlannerStatus rule" in plugins/README.md):

   | outcome             | PlannerStatus          | meaning                                                     |
   |---------------------|------------------------|-------------------------------------------------------------|
   | ExactSolution       | EXACT_SOLUTION         | a path that reaches the goal                                |
   | ApproximateSolution | APPROXIMATE_SOLUTION   | a path to the point closest to the goal (when allowed)      |
   | Timeout             | TIMEOUT                | the termination condition (time, cancel) fired first; never |
   |                     |                        | for any other reason                                        |
   | InvalidStart        | INVALID_START          | no valid start state                                        |
   | InvalidGoal         | INVALID_GOAL           | no valid goal state, or none the method can reach           |
   | UnrecognizedGoal    | UNRECOGNIZED_GOAL_TYPE | a goal type the planner cannot use                          |
   | NoPathAtResolution  | ABORT                  | the search ended: no path exists on this lattice or grid    |
   | CurveCollides       | ABORT                  | the paper's curve through the given control points fails   |
   | UnsupportedProblem  | ABORT                  | bad input: a space, setting or problem the planner cannot   |
   |                     |                        | take (the message names it)                                 |
   | InternalError       | CRASH                  | an exception inside the planner, caught at solve()'s edge   |

   OMPL 1.5.2's PlannerStatus::asString() has no name for ABORT (it prints "Unknown status"): hosts that write
   statuses for people or logs use toString() of the outcome, which a planner reports through OutcomeReporter.
*/
enum class SolveOutcome
{
    None,  ///< No solve() yet, or cleared.
    ExactSolution,
    ApproximateSolution,
    Timeout,
    InvalidStart,
    InvalidGoal,
    UnrecognizedGoal,
    NoPathAtResolution,
    CurveCollides,
    UnsupportedProblem,
    InternalError
};

/// The PlannerStatus an outcome is returned as (the rule in the table above). None maps to UNKNOWN.
PATHLAB_PLANNERS_EXPORT ompl::base::PlannerStatus::StatusType statusOf(SolveOutcome outcome);

/// Stable words for people and logs: "exact solution", "timeout", "no path at this resolution",
/// "paper curve collides", "unsupported problem", ... (never empty).
PATHLAB_PLANNERS_EXPORT const char *toString(SolveOutcome outcome);

/// The outcome of a planner's last solve() and one line saying why, for people (also sent to OMPL's log).
struct SolveReport
{
    SolveOutcome outcome = SolveOutcome::None;
    std::string message;
};

/// Implemented by every PathLab planner. A host that holds an ompl::base::Planner reads why the last solve()
/// ended with `dynamic_cast<const OutcomeReporter *>(planner.get())`, whatever the planner's name.
class PATHLAB_PLANNERS_EXPORT OutcomeReporter
{
public:
    virtual ~OutcomeReporter();

    /// The report of the last solve(); outcome None before the first solve() and after clear().
    virtual const SolveReport &lastReport() const = 0;
};

}  // namespace pathlab::planners
