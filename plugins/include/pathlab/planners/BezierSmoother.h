#pragma once
/// @file
/// BezierSmoother: another planner's path made into a collision-free C2 piecewise Bézier path.

#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/geometric/PathGeometric.h>

#include "pathlab/planners/BezierCurve.h"
#include "pathlab/planners/BezierFailure.h"
#include "pathlab/planners/BezierSettings.h"
#include "pathlab/planners/BezierStats.h"
#include "pathlab/planners/Export.h"
#include "pathlab/planners/SolveOutcome.h"
#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::planners
{

/**
   Smooths paths as OMPL's PathSimplifier does, with the Bezier planner's last stage: the path's waypoints are
   shortcut (when the shortcut setting is on), then wrapped in a clamped B-spline of degree segment_degree
   whose control polygon hugs the waypoint polyline, repaired until every piece is collision-free (a colliding
   corner is tightened, a colliding edge gets a new free waypoint). The result is densified like Bezier's paths
   (each straight segment between consecutive states one checkMotion() step) and fine-checked as its
   fine_checks setting says. Curves live in the workspace under the same rule as Bezier's (use_workspace).

   How smooth() ends (lastReport(); lastFailure() has the details): ExactSolution; Timeout only when the
   termination condition fired; UnsupportedProblem (ABORT) for a path it cannot take (fewer than two states, an
   invalid first state or edge) or a space the curves cannot live in; NoPathAtResolution (ABORT) when the fit's
   repairs run out (at the space's resolution, no free waypoint near a colliding piece, or too many of them);
   InternalError (CRASH) for an exception.
*/
class PATHLAB_PLANNERS_EXPORT BezierSmoother
{
public:
    explicit BezierSmoother(ompl::base::SpaceInformationPtr si);
    ~BezierSmoother();
    BezierSmoother(const BezierSmoother &) = delete;
    BezierSmoother &operator=(const BezierSmoother &) = delete;

    /// The fit's settings (those of the Bezier planner's stage 3, moved into their ranges: withinRanges()).
    void setSettings(const BezierSettings &settings);
    const BezierSettings &getSettings() const
    {
        return settings_;
    }
    /// Tool-point kinematics for workspace curves (nullptr: joint space only).
    void setToolKinematics(ToolKinematicsPtr kinematics);

    /// Turns @p input (from its first to its last state; every edge must be valid: checkMotion()) into a
    /// collision-free C2 piecewise Bézier path from the same first to the same last state, written to @p output.
    ompl::base::PlannerStatus smooth(const ompl::geometric::PathGeometric &input,
                                     ompl::geometric::PathGeometric &output,
                                     const ompl::base::PlannerTerminationCondition &ptc);
    /// smooth() with at most @p seconds of time.
    ompl::base::PlannerStatus smooth(const ompl::geometric::PathGeometric &input,
                                     ompl::geometric::PathGeometric &output, double seconds = 1.0);

    /// How the last smooth() ended (outcome None before the first).
    const SolveReport &lastReport() const;
    /// Why the last smooth() returned no path (kind None after a success).
    const BezierFailure &lastFailure() const;
    /// The last returned curve. In workspace coordinates when lastCurveInWorkspace().
    const PiecewiseBezier &lastCurve() const
    {
        return lastCurve_;
    }
    bool lastCurveInWorkspace() const
    {
        return lastCurveInWorkspace_;
    }
    const BezierStats &lastStats() const
    {
        return stats_;
    }

private:
    struct Impl;

    SolveOutcome run(const ompl::geometric::PathGeometric &input, ompl::geometric::PathGeometric &output,
                     const ompl::base::PlannerTerminationCondition &ptc);

    ompl::base::SpaceInformationPtr si_;
    BezierSettings settings_;
    ToolKinematicsPtr kinematics_;
    ompl::base::StateSamplerPtr sampler_;  // OMPL's sampler (and RNG): deterministic for ompl::RNG::setSeed()
    PiecewiseBezier lastCurve_;
    bool lastCurveInWorkspace_ = false;
    BezierStats stats_;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pathlab::planners
