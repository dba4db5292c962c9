#pragma once
/// @file
/// Why a Bezier planner (Bezier, BezierPaper) or the BezierSmoother returned no path: the detailed report beside
/// the SolveOutcome, down to the failing λ intervals of a curve.

#include <cstddef>
#include <string>
#include <vector>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Why a Bézier curve was not returned as a solution.
enum class BezierFailureKind
{
    None,           ///< No failure.
    InvalidInput,   ///< Control points, state space or input path unusable (see the message).
    StartMismatch,  ///< P0 is not the start (joint values, or the start's tool point).
    GoalMismatch,   ///< The curve's last node does not satisfy the goal.
    Collision,      ///< Nodes of the curve are invalid states (the validity checker rejects them).
    OutOfBounds,    ///< Nodes of the curve leave the state space's bounds.
    InvalidMotion,  ///< Both nodes valid, but the motion validator rejects the straight motion between them.
    Unreachable,    ///< Workspace curve: the kinematics find no configuration for these tool points.
    BranchJump,     ///< Workspace curve: the configuration jumps (inverse-kinematics branch change, singularity).
    Timeout,        ///< The termination condition stopped the planner first.
    NoPath          ///< No curve found (no goal state to connect to, or no fit around the given path).
};

/// Readable name of a failure kind ("collision", "unreachable", …).
PATHLAB_PLANNERS_EXPORT const char *toString(BezierFailureKind kind);

/// One parameter interval of a curve where it fails.
struct BezierCurveIssue
{
    BezierFailureKind kind = BezierFailureKind::None;
    double lambdaBegin = 0.0;  ///< λ where the failing part starts (refined by bisection for the paper's curve).
    double lambdaEnd = 0.0;    ///< λ where it ends.
    std::size_t segment = 0;   ///< Piece of a piecewise curve (0 for the paper's single curve).
    std::string obstacle;      ///< What the states hit, when the validity checker is a CollisionDescriber.
};

/// The report of the last solve() (or BezierSmoother::smooth()) that did not return a path.
struct BezierFailure
{
    BezierFailureKind kind = BezierFailureKind::None;  ///< Kind of the first issue, or the overall reason.
    std::string message;                               ///< One line for people, also sent to OMPL's log.
    std::vector<BezierCurveIssue> issues;              ///< Every failing λ interval, in curve order.

    bool failed() const
    {
        return kind != BezierFailureKind::None;
    }
};

/// Implemented by Bezier and BezierPaper. A host that holds an ompl::base::Planner reads the
/// detailed report of its last run with `dynamic_cast<const BezierFailureReporter *>(planner.get())`.
class PATHLAB_PLANNERS_EXPORT BezierFailureReporter
{
public:
    virtual ~BezierFailureReporter();

    /// Why the last run returned no path (kind None after a success, before the first run and after clear()).
    virtual const BezierFailure &lastFailure() const = 0;
};

}  // namespace pathlab::planners
