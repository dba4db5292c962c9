#pragma once
/// @file
/// What the Bezier planners (Bezier, BezierPaper) share: tool kinematics, and the report of the last solve()
/// (how it ended, the curve, the counters, the planner data).

#include <functional>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>

#include "pathlab/planners/BezierCurve.h"
#include "pathlab/planners/BezierFailure.h"
#include "pathlab/planners/BezierStats.h"
#include "pathlab/planners/Export.h"
#include "pathlab/planners/SolveOutcome.h"
#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::planners
{

/// Base of the planners whose solution is a Bézier curve: Bezier (a smooth collision-free path) and BezierPaper
/// (the paper's curve through given control points). It keeps what their solve() reports, the same way for
/// both: lastReport() (OutcomeReporter), lastFailure() (BezierFailureReporter), the curve, the counters, and the
/// planner data: the control polygon (or waypoints) and the curve's nodes, failing ones tagged.
class PATHLAB_PLANNERS_EXPORT BezierCurvePlanner : public ompl::base::Planner,
                                                   public OutcomeReporter,
                                                   public BezierFailureReporter
{
public:
    /// PlannerData vertex tags.
    static constexpr int kControlPointTag = 1;  ///< Control polygon (or waypoints of a workspace curve).
    static constexpr int kCurveNodeTag = 2;     ///< Valid node of the curve.
    static constexpr int kInvalidNodeTag = 3;   ///< Node of a failing λ interval (BezierPaper).

    ~BezierCurvePlanner() override;

    /// Forgets the last solve() (report, curve, planner data) and the spare states kept for the next one.
    void clear() override;
    void getPlannerData(ompl::base::PlannerData &data) const override;

    /// Tool-point kinematics for workspace curves (nullptr: joint space only).
    void setToolKinematics(ToolKinematicsPtr kinematics);
    const ToolKinematicsPtr &getToolKinematics() const
    {
        return kinematics_;
    }

    /// How the last solve() ended (outcome None before the first and after clear()).
    const SolveReport &lastReport() const override;
    /// Why the last solve() returned no path (kind None after a success).
    const BezierFailure &lastFailure() const override;
    /// The last curve: the returned one; BezierPaper's also when it fails. In workspace coordinates when
    /// lastCurveInWorkspace().
    const PiecewiseBezier &lastCurve() const;
    bool lastCurveInWorkspace() const;
    const BezierStats &lastStats() const;

protected:
    BezierCurvePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name);

    /// What solve() fills, defined with the planners' private parts (plugins/src/bezier/PlannerResults.h).
    struct Results;
    Results &results()
    {
        return *results_;
    }

    /// A subclass's solve(): @p plan's outcome as its PlannerStatus (statusOf()). Nothing may throw across the
    /// plugin boundary: an exception becomes InternalError (CRASH) with its message.
    ompl::base::PlannerStatus guardedSolve(const std::function<SolveOutcome()> &plan);
    /// How every Bezier planner's plan starts: the last results reset, setup() when needed, then the problem
    /// checked (a problem definition with a goal, a space the curves can live in: @p workspaceCurves or a
    /// RealVectorStateSpace). None to go on, else the outcome it recorded.
    SolveOutcome beginSolve(bool workspaceCurves);

    ToolKinematicsPtr kinematics_;

private:
    std::unique_ptr<Results> results_;
};

}  // namespace pathlab::planners
