#include "LastSolve.h"

#include <cstdio>
#include <memory>
#include <utility>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pathlab::planners::bezier
{

SolveOutcome LastSolve::publish(const std::string &who, const ob::SpaceInformationPtr &si, ob::ProblemDefinition &pdef,
                                StateList &states, PiecewiseBezier solution, BezierMethod method,
                                const CurveSpace &space)
{
    const std::size_t count = states.size();
    auto path = std::make_shared<og::PathGeometric>(si);
    path->getStates() = states.release();  // the path owns and frees them
    for (const ob::State *s : path->getStates())
        data.keepNode(s, true);
    if (!curveInWorkspace)
        data.keepControlPolygon(solution.controlPointList(), space);
    stats.method = method;
    stats.states = count;
    stats.segments = solution.segmentCount();
    stats.degree = solution.empty() ? 0 : solution.segment(0).degree();
    curve = std::move(solution);
    pdef.addSolutionPath(path, false, 0.0, who);
    char message[128];
    std::snprintf(message, sizeof(message), "%zu states on %zu Bezier segment(s) of degree %u", stats.states,
                  stats.segments, stats.degree);
    OMPL_INFORM("%s: %s", who.c_str(), message);
    return record.succeed(message);
}

SolveOutcome checkProblem(const std::string &who, SolveRecord &record, const ob::ProblemDefinitionPtr &pdef,
                          const ob::SpaceInformation &si, bool workspaceCurves)
{
    if (!pdef || !pdef->getGoal())
        return record.fail(who, SolveOutcome::UnrecognizedGoal,
                           {BezierFailureKind::InvalidInput, "no problem definition or goal", {}});
    if (!workspaceCurves && !CurveSpace::jointCurvesPossible(*si.getStateSpace()))
        return record.fail(who, SolveOutcome::UnsupportedProblem,
                           {BezierFailureKind::InvalidInput,
                            "joint-space curves need a space of real vectors and SO2 angles (set tool kinematics for "
                            "other spaces)",
                            {}});
    return SolveOutcome::None;
}

SolveOutcome collectStarts(const std::string &who, SolveRecord &record, ob::PlannerInputStates &pis, StateList &store,
                           std::vector<const ob::State *> &starts)
{
    pis.restart();  // every solve() sees all start states again
    while (const ob::State *s = pis.nextStart())
        starts.push_back(store.push(s));
    if (starts.empty())
        return record.fail(who, SolveOutcome::InvalidStart,
                           {BezierFailureKind::InvalidInput, "no valid start state", {}});
    return SolveOutcome::None;
}

}  // namespace pathlab::planners::bezier
