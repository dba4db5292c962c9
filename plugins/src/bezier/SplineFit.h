#pragma once
// Stage 2c of the Bezier planner, and the BezierSmoother's whole job: a clamped B-spline (C2 piecewise Bézier)
// fitted around a waypoint sequence and repaired until every piece is collision-free.

#include <memory>
#include <vector>

#include <ompl/base/StateSampler.h>

#include "CurveTracer.h"
#include "FineChecks.h"
#include "StateList.h"
#include "Trace.h"
#include "pathlab/planners/BezierCurve.h"

namespace pathlab::planners::bezier
{

/// Fits a clamped B-spline of degree segment_degree around a waypoint polyline and repairs it until every
/// piece traces collision-free. Keeps its traces (and their states) from fit to fit within one solve.
class SplineFitter
{
public:
    SplineFitter(const FineChecks &checks, CurveTracer &tracer, ompl::base::StateSampler &sampler, StateCache *cache);
    SplineFitter(const SplineFitter &) = delete;
    SplineFitter &operator=(const SplineFitter &) = delete;
    ~SplineFitter();

    /// The spline's control polygon hugs the waypoint polyline (see CornerPolygon in SplineFit.cpp); a
    /// colliding piece at a corner quarters that corner's rounding; a colliding straight piece (or a corner
    /// that fails even when tight) gets a new waypoint: a free state near the failure that both edge halves
    /// reach (joint curves), or the joint-space midpoint of the edge (workspace curves). Pieces are traced step
    /// by step; once all pass, the steps near witnesses get their fine checks, and a piece failing those is
    /// repaired the same way. With @p probedEdges the input's motions were only probed: a straight piece that
    /// fails has its edge checked in full first, and the fit gives up (false) when the edge itself is blocked,
    /// or after kFitBudget polylines' worth of checks. True with the curve and its states (from the input's
    /// first state) in @p curveOut and @p pathOut; new waypoints are kept in @p store.
    bool fit(const std::vector<const ompl::base::State *> &input, StateList &store, PiecewiseBezier &curveOut,
             StateList &pathOut, bool probedEdges = false);

private:
    class Run;

    std::unique_ptr<Trace> newTrace();
    /// A free state near @p bad (rings of doubling radius) joined to @p a and @p b by free motions (checked at
    /// the space's resolution): the waypoint that routes a failing edge around what it grazes.
    bool freeWaypoint(const ompl::base::State *a, const ompl::base::State *b, const ompl::base::State *bad,
                      ompl::base::State *out) const;

    const FineChecks &checks_;
    CurveTracer &tracer_;
    ompl::base::StateSampler &sampler_;
    StateCache *cache_;
    std::vector<std::unique_ptr<Trace>> pool_;  // traces (and their states) for reuse
};

}  // namespace pathlab::planners::bezier
