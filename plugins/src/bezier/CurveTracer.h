#pragma once
// Curves walked node by node: mapped to states (joint values, or inverse kinematics seeded node by node) and
// checked as they come.

#include <vector>

#include <Eigen/Core>
#include <ompl/base/Goal.h>

#include "CurveSpace.h"
#include "FineChecks.h"
#include "StateList.h"
#include "Trace.h"
#include "pathlab/planners/BezierCurve.h"

namespace pathlab::planners::bezier
{

/// Traces curves of one curve space with the checks of one solve.
class CurveTracer
{
public:
    CurveTracer(const FineChecks &checks, const ToolKinematics *kinematics);

    const CurveSpace &space() const
    {
        return space_;
    }
    /// Curves from now on live in joint space (nullptr) or the workspace of @p kinematics.
    void setCurveSpace(const ToolKinematics *kinematics);
    /// Workspace curves: chord steps of `nodes` per @p length (the problem's length).
    void setWorkspaceScale(double length);

    /// Maps @p curve to states node by node and checks each as it comes, so early-stopping modes pay only
    /// for the nodes they look at. Nodes: @p base when given (its front is the parameter of @p start), else
    /// chord steps (joint curves: one checkMotion() step; workspace curves: `nodes` steps over the problem's
    /// length, refined while mapping). Joint nodes are the curve's points themselves; workspace nodes come from
    /// inverse kinematics seeded with the previous node (branch continuity), with the step halved while
    /// consecutive configurations are more than one joint step apart (a step still long at 1e-9 in λ is a
    /// branch jump). With @p stride > 1 a probe pass: only every stride-th node (and the last) is checked,
    /// for validity alone, which finds a blocked curve at a fraction of the cost of checking it.
    void trace(const BezierCurve &curve, const std::vector<double> *base, const ompl::base::State *start,
               TraceMode mode, bool fine, Trace &out, unsigned int stride = 1) const;

    /// Finishes a probe pass that found nothing (trace() with stride > 1): checks the steps between the nodes
    /// it checked, in order, as a stride-1 trace would (same nodes, checkStep() from each node to the next).
    /// With DiscreteMotionValidator, a one-step motion to a node the probe checked is not checked again.
    /// A failing step turns the trace into one failing there. With coarse certificates (a ValidityCertifier
    /// with a coarseRadius(), and a DiscreteMotionValidator, whose checks they subsume) the nodes go in
    /// stretches: when the polyline from the last anchor through a stretch is at most twice the coarse radius
    /// long and both of its ends are coarse-certified, every state on it lies in one of their balls, so the
    /// stretch is valid, fine checks included, without a check of its own.
    void completeProbe(const ompl::base::State *start, Trace &t) const;

    /// Bisects the ends of every issue of a full trace to ~1e-6 of the node spacing and names what the
    /// colliding nodes hit.
    void refineIssues(const BezierCurve &curve, const ompl::base::State *start, double lambda0, Trace &t) const;

    /// Workspace curves end at the goal's tool point; when the goal wants a configuration and inverse
    /// kinematics chose another one with the same tool point, finish with a checked joint motion.
    bool closeToGoal(StateList &path, const ompl::base::State *goalState, const ompl::base::Goal *goal) const;

private:
    class NodeChecker;
    class TraceRun;
    class ProbeCompletion;

    const FineChecks &checks_;
    const ompl::base::SpaceInformation *si_;
    CurveSpace space_;
    double workspaceStep_ = 1.0;
    mutable Eigen::VectorXd point_;  // scratch of trace()
};

}  // namespace pathlab::planners::bezier
