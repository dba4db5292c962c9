#include "pathlab/planners/BezierPaper.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>

#include "CheckedParam.h"
#include "bezier/CurveTracer.h"
#include "bezier/FineChecks.h"
#include "bezier/LastSolve.h"
#include "bezier/PlannerResults.h"
#include "bezier/StateList.h"
#include "bezier/Trace.h"
#include "pathlab/planners/BezierSettings.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

using bezier::LastSolve;
using bezier::StateList;

namespace
{

/// What the curve checks read (FineChecks, CurveTracer): this planner's resolution and check_substeps; nodes
/// are certified where the validity checker is a ValidityCertifier (certify on, fine_checks 1, as the Bezier
/// planner does), which answers as isValid() does in the same one check.
BezierSettings checkSettings(const BezierPaperSettings &paper)
{
    BezierSettings settings;
    settings.nodes = paper.nodes;
    settings.resolution = paper.resolution;
    settings.checkSubsteps = paper.checkSubsteps;
    settings.useWorkspace = paper.useWorkspace;
    return withinRanges(settings);
}

/// The paper's partition: `nodes` parameters uniform in λ (or arc length); joint curves are densified
/// between them so that each straight step is one checkMotion() step.
std::vector<double> paperNodes(const BezierCurve &curve, const BezierPaperSettings &settings, bool workspace,
                               double jointStep)
{
    const std::size_t count = std::max(2u, settings.nodes);
    std::vector<double> partition =
        settings.arcLengthNodes ? curve.arcLengthParameters(count) : BezierCurve::uniformParameters(count);
    if (workspace)
        return partition;
    std::vector<double> nodes{partition.front()};
    for (std::size_t k = 1; k < partition.size(); ++k)
    {
        const std::vector<double> piece = curve.chordParameters(jointStep, partition[k - 1], partition[k]);
        nodes.insert(nodes.end(), piece.begin() + 1, piece.end());
    }
    return nodes;
}

/// The control points in a curve space of @p d coordinates (a planar workspace also takes 3 with z = 0) in
/// @p points; an empty string when they fit, else what is wrong with them.
std::string curvePoints(const std::vector<Eigen::VectorXd> &given, unsigned int d, bool workspace, double tolerance,
                        std::vector<Eigen::VectorXd> &points)
{
    for (std::size_t i = 0; i < given.size(); ++i)
    {
        Eigen::VectorXd q = given[i];
        if (workspace && d == 2 && q.size() == 3 && std::abs(q[2]) <= tolerance)
            q = Eigen::VectorXd(q.head(2));
        if (q.size() != static_cast<Eigen::Index>(d))
        {
            std::ostringstream msg;
            msg << "control point P" << i << " has " << q.size() << " coordinates, the "
                << (workspace ? "workspace" : "state space") << " has " << d;
            return msg.str();
        }
        points.push_back(std::move(q));
    }
    if (points.size() < 2)
        return "the paper's curve needs at least two control points";
    return {};
}

}  // namespace

BezierPaper::BezierPaper(const ob::SpaceInformationPtr &si) : BezierCurvePlanner(si, "BezierPaper")
{
    specs_.recognizedGoal = ob::GOAL_ANY;  // the curve's last node is tested with isSatisfied()
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.multithreaded = false;
    specs_.directed = true;  // the curve is checked from P0 on
    specs_.provingSolutionNonExistence = false;
    specs_.canReportIntermediateSolutions = false;

    declareCheckedParam<unsigned int>(params(), "nodes", this, &BezierPaper::setNodes, &BezierPaper::getNodes,
                                      "2:1:10000");
    declareCheckedParam<bool>(params(), "arc_length_nodes", this, &BezierPaper::setArcLengthNodes,
                              &BezierPaper::getArcLengthNodes, "0,1");
    declareCheckedParam<double>(params(), "resolution", this, &BezierPaper::setResolution, &BezierPaper::getResolution,
                                "0.05:0.05:1.");
    declareCheckedParam<unsigned int>(params(), "check_substeps", this, &BezierPaper::setCheckSubsteps,
                                      &BezierPaper::getCheckSubsteps, "1:1:32");
    declareCheckedParam<bool>(params(), "use_workspace", this, &BezierPaper::setUseWorkspace,
                              &BezierPaper::getUseWorkspace, "0,1");
    declareCheckedParam<double>(params(), "endpoint_tolerance", this, &BezierPaper::setEndpointTolerance,
                                &BezierPaper::getEndpointTolerance, "0.:0.000001:1.");
}

BezierPaper::~BezierPaper() = default;

void BezierPaper::setControlPoints(std::vector<Eigen::VectorXd> points)
{
    controlPoints_ = std::move(points);
}

void BezierPaper::setSettings(const BezierPaperSettings &settings)
{
    settings_ = settings;
    settings_.nodes = std::max(2u, settings.nodes);
    settings_.resolution = std::min(1.0, std::max(1e-3, settings.resolution));
    settings_.checkSubsteps = std::min(32u, std::max(1u, settings.checkSubsteps));
    settings_.endpointTolerance = std::max(0.0, settings.endpointTolerance);
}

bool BezierPaper::setNodes(unsigned int nodes)
{
    if (nodes < 2)
        return false;
    settings_.nodes = nodes;
    return true;
}

bool BezierPaper::setResolution(double resolution)
{
    if (!(resolution >= 1e-3 && resolution <= 1.0))
        return false;
    settings_.resolution = resolution;
    return true;
}

bool BezierPaper::setCheckSubsteps(unsigned int substeps)
{
    if (substeps < 1 || substeps > 32)
        return false;
    settings_.checkSubsteps = substeps;
    return true;
}

bool BezierPaper::setEndpointTolerance(double tolerance)
{
    if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
        return false;
    settings_.endpointTolerance = tolerance;
    return true;
}

ob::PlannerStatus BezierPaper::solve(const ob::PlannerTerminationCondition &ptc)
{
    return guardedSolve([&] { return plan(ptc); });
}

SolveOutcome BezierPaper::plan(const ob::PlannerTerminationCondition &ptc)
{
    if (const SolveOutcome refused = beginSolve(useWorkspace()); refused != SolveOutcome::None)
        return refused;
    LastSolve &last = results().last;
    bezier::SolveRecord &record = last.record;
    if (controlPoints_.empty())
        return record.fail(getName(), SolveOutcome::UnsupportedProblem,
                           {BezierFailureKind::InvalidInput, "no control points (setControlPoints())", {}});
    StateList store(si_.get());
    std::vector<const ob::State *> starts;
    if (const SolveOutcome missing = bezier::collectStarts(getName(), record, pis_, store, starts);
        missing != SolveOutcome::None)
        return missing;
    last.curveInWorkspace = useWorkspace();
    const BezierSettings settings = checkSettings(settings_);
    bezier::FineChecks checks(si_.get(), settings, ptc, last.stats);
    bezier::CurveTracer tracer(checks, useWorkspace() ? kinematics_.get() : nullptr);
    const ob::State *start = starts.front();

    std::vector<Eigen::VectorXd> points;
    if (std::string wrong = curvePoints(controlPoints_, tracer.space().dimension(), useWorkspace(),
                                        settings_.endpointTolerance, points);
        !wrong.empty())
        return record.fail(getName(), SolveOutcome::UnsupportedProblem,
                           {BezierFailureKind::InvalidInput, std::move(wrong), {}});
    const BezierCurve curve(points);
    last.curve = PiecewiseBezier({curve});
    last.stats.method = BezierMethod::PaperCurve;
    const double startGap = (tracer.space().pointOf(start, &points.front()) - points.front()).norm();
    if (startGap > settings_.endpointTolerance)
    {
        std::ostringstream msg;
        msg << "P0 is " << startGap << " away from the start" << (useWorkspace() ? "'s tool point" : " state");
        return record.fail(getName(), SolveOutcome::InvalidStart, {BezierFailureKind::StartMismatch, msg.str(), {}});
    }

    const std::vector<double> base = paperNodes(curve, settings_, tracer.space().workspace(), checks.jointStep());
    bezier::Trace t(si_.get(), results().cache(si_.get()));
    tracer.trace(curve, &base, start, bezier::TraceMode::Full, true, t);
    if (t.timedOut || !t.issues.empty())
    {
        // A failing curve stays in the planner data, failing nodes tagged, so a GUI can show where it fails.
        last.data.keepNode(start, true);
        for (std::size_t i = 0; i < t.states.size(); ++i)
            if (t.mapping[i] != bezier::NodeMap::Unreachable)
                last.data.keepNode(t.states[i], t.valid[i] != 0);
        if (!useWorkspace())
            last.data.keepControlPolygon(points, tracer.space());
    }
    if (t.timedOut)
        return record.fail(
            getName(), SolveOutcome::Timeout,
            {BezierFailureKind::Timeout, "stopped by the termination condition while checking the curve", {}});
    if (!t.issues.empty())
    {
        tracer.refineIssues(curve, start, base.front(), t);
        BezierFailure failure{t.issues.front().kind, {}, t.issues};
        failure.message = bezier::describeIssues("the paper's curve is not a valid path", failure.issues);
        return record.fail(getName(), SolveOutcome::CurveCollides, std::move(failure));
    }

    StateList states(si_.get());
    states.push(start);
    states.splice(t.states);
    const ob::Goal *goal = pdef_->getGoal().get();
    if (!goal->isSatisfied(states.back()))
    {
        // Same tool point as a goal configuration, other inverse-kinematics branch: join them.
        const auto *sampleable = dynamic_cast<const ob::GoalSampleableRegion *>(goal);
        const ob::State *goalState = nullptr;
        StateList goalStore(si_.get());
        if (useWorkspace() && sampleable && sampleable->canSample())
        {
            ob::State *g = goalStore.push();
            sampleable->sampleGoal(g);
            if ((tracer.space().pointOf(g, &points.back()) - points.back()).norm() <= settings_.endpointTolerance)
                goalState = g;
        }
        if (!goalState || !tracer.closeToGoal(states, goalState, goal))
            return record.fail(
                getName(), SolveOutcome::InvalidGoal,
                {BezierFailureKind::GoalMismatch, "the curve's last node does not satisfy the goal", {}});
    }
    return last.publish(getName(), si_, *pdef_, states, PiecewiseBezier({curve}), BezierMethod::PaperCurve,
                        tracer.space());
}

}  // namespace pathlab::planners
