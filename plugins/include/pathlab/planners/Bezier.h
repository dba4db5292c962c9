#pragma once
/// @file
/// Bezier: a planner for smooth collision-free paths built from Bézier curves.

#include <ompl/base/StateSampler.h>

#include "pathlab/planners/BezierCurvePlanner.h"
#include "pathlab/planners/BezierSettings.h"
#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/**
   @anchor gBezier
   @par Short description
   A planner that makes Bézier curves collision-free. It plans in joint space (any RealVectorStateSpace), or in
   the workspace when the tool point fixes the configuration (see use_workspace). Every curve is first probed
   at every few nodes (validity only), so a blocked one costs a few checks; one that passes is checked step by
   step, then fine-checked near obstacles (fine_checks). solve() runs three stages in order, each only when
   the one before found nothing:
   1. One curve, shaped: the straight start–goal curve and, while part of it fails, moves of its interior
      control points towards nearby free states found by sampling (least-norm change that shifts the whole
      failing run), keeping the best of a few candidates per round and raising the degree when no candidate
      helps, within shaping_budget.
   2. A detour: one free state near the straight curve's obstacle whose two legs are free, with a spline fitted
      around start, detour and goal (as in stage 3).
   3. A waypoint search: a bidirectional search (RRT-Connect's grow and connect and range, optionally with lazy
      motion checks) whose chain is shortcut, then wrapped in a clamped B-spline of degree segment_degree (C2
      for cubics, converted to Bézier pieces) whose control polygon hugs the waypoint polyline; a piece that
      collides tightens its corner, or gets a new free waypoint when it lies on a waypoint edge; repeated
      until the termination condition.
   Every returned path is densified so each straight segment between consecutive states is exactly one
   checkMotion() step, and every segment is checked before the path is returned. The paper's own curve through
   given control points is BezierPaper; BezierSmoother applies stage 3's fit to another planner's path.
   @par External documentation
   L. Piegl and W. Tiller, <em>The NURBS Book</em>, 2nd ed., Springer, 1997 (de Casteljau, degree elevation,
   knot insertion).<br>
   J. Kuffner and S.M. LaValle, RRT-connect: An efficient approach to single-query path planning, in
   <em>Proc. 2000 IEEE Intl. Conf. on Robotics and Automation</em>, pp. 995–1001, Apr. 2000.
   DOI: [10.1109/ROBOT.2000.844730](http://dx.doi.org/10.1109/ROBOT.2000.844730)<br>
   R. Bohlin and L.E. Kavraki, Path planning using lazy PRM, in <em>Proc. 2000 IEEE Intl. Conf. on Robotics
   and Automation</em>, pp. 521–528, 2000 (lazy motion checks).

   How solve() ends (SolveOutcome, lastReport(); lastFailure() has the details): ExactSolution; Timeout only
   when the termination condition fired; InvalidStart without a valid start state; InvalidGoal without a goal
   state to plan to; UnrecognizedGoal for a goal that is no GoalSampleableRegion; UnsupportedProblem for a space
   the curves cannot live in (no RealVectorStateSpace and no workspace curves); InternalError for an exception.
*/
class PATHLAB_PLANNERS_EXPORT Bezier : public BezierCurvePlanner
{
public:
    explicit Bezier(const ompl::base::SpaceInformationPtr &si);
    ~Bezier() override;

    void setup() override;
    void clear() override;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

    void setSettings(const BezierSettings &settings);
    const BezierSettings &getSettings() const
    {
        return settings_;
    }

    // Every parameter setter returns false, leaving the setting as it was, for a value outside the range
    // withinRanges() enforces (so does setParam()); setSettings() moves values into it instead.

    bool setNodes(unsigned int nodes);
    unsigned int getNodes() const
    {
        return settings_.nodes;
    }
    bool setResolution(double resolution);
    double getResolution() const
    {
        return settings_.resolution;
    }
    bool setMaxDegree(unsigned int degree);
    unsigned int getMaxDegree() const
    {
        return settings_.maxDegree;
    }
    bool setMaxIterations(unsigned int iterations);
    unsigned int getMaxIterations() const
    {
        return settings_.maxIterations;
    }
    bool setShapingBudget(double budget);
    double getShapingBudget() const
    {
        return settings_.shapingBudget;
    }
    bool setSegmentDegree(unsigned int degree);
    unsigned int getSegmentDegree() const
    {
        return settings_.segmentDegree;
    }
    bool setUseWorkspace(bool useWorkspace);
    bool getUseWorkspace() const
    {
        return settings_.useWorkspace;
    }
    bool setRange(double range);
    double getRange() const
    {
        return settings_.range;
    }
    bool setShortcut(bool shortcut);
    bool getShortcut() const
    {
        return settings_.shortcut;
    }
    bool setCheckSubsteps(unsigned int substeps);
    unsigned int getCheckSubsteps() const
    {
        return settings_.checkSubsteps;
    }
    bool setFineChecks(unsigned int where);
    unsigned int getFineChecks() const
    {
        return settings_.fineChecks;
    }
    bool setCertify(bool certify);
    bool getCertify() const
    {
        return settings_.certify;
    }
    bool setFineRadius(double radius);
    double getFineRadius() const
    {
        return settings_.fineRadius;
    }
    bool setLazySearch(bool lazy);
    bool getLazySearch() const
    {
        return settings_.lazySearch;
    }

private:
    bool useWorkspace() const
    {
        return kinematics_ && settings_.useWorkspace;
    }
    /// solve() without its exception guard: the stages, in order.
    SolveOutcome plan(const ompl::base::PlannerTerminationCondition &ptc);

    BezierSettings settings_;
    ompl::base::StateSamplerPtr sampler_;  // OMPL's sampler (and RNG): deterministic for ompl::RNG::setSeed()
};

}  // namespace pathlab::planners
