#pragma once
// What a Bezier planner keeps of its last solve(): how it ended, the curve, the counters and the planner
// data; and how a traced curve becomes the problem's solution.

#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>

#include "CurvePlannerData.h"
#include "CurveSpace.h"
#include "SolveRecord.h"
#include "StateList.h"
#include "pathlab/planners/BezierCurve.h"
#include "pathlab/planners/BezierStats.h"

namespace pathlab::planners::bezier
{

/// The results of a Bezier planner's last solve(), reset by the next one and by clear().
struct LastSolve
{
    explicit LastSolve(const ompl::base::SpaceInformationPtr &si) : data(si) {}

    void reset()
    {
        record.reset();
        curve = PiecewiseBezier{};
        curveInWorkspace = false;
        stats = BezierStats{};
        data.clear();
    }

    /// Hands @p states (from the start state on) to @p pdef as @p who's exact solution (the path owns them from
    /// now), keeps them as the planner data's nodes, with @p curve's control polygon when the curve is in joint
    /// space (@p space), and the curve and its counters.
    SolveOutcome publish(const std::string &who, const ompl::base::SpaceInformationPtr &si,
                         ompl::base::ProblemDefinition &pdef, StateList &states, PiecewiseBezier solution,
                         BezierMethod method, const CurveSpace &space);

    SolveRecord record;
    PiecewiseBezier curve;
    bool curveInWorkspace = false;
    BezierStats stats;
    CurvePlannerData data;
};

/// The checks every Bezier planner's solve() starts with: a problem definition with a goal
/// (UnrecognizedGoal), and a state space its curves can live in: workspace curves (@p workspaceCurves) or a
/// space of real vectors and SO2 angles (UnsupportedProblem). Returns None when both hold, else the outcome it
/// recorded.
SolveOutcome checkProblem(const std::string &who, SolveRecord &record, const ompl::base::ProblemDefinitionPtr &pdef,
                          const ompl::base::SpaceInformation &si, bool workspaceCurves);

/// Every valid start state, copied into @p store (the input states restarted: every solve() sees all of them
/// again). Returns None, or InvalidStart (recorded) when there is none.
SolveOutcome collectStarts(const std::string &who, SolveRecord &record, ompl::base::PlannerInputStates &pis,
                           StateList &store, std::vector<const ompl::base::State *> &starts);

}  // namespace pathlab::planners::bezier
