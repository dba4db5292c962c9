#pragma once
/// @file
/// BezierPaper: the paper's Bézier curve through given control points, as an OMPL planner that returns it only
/// when it is a valid path.

#include <vector>

#include <Eigen/Core>

#include "pathlab/planners/BezierCurvePlanner.h"
#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Tunables of BezierPaper; all of them are also OMPL parameters (names in brackets).
struct BezierPaperSettings
{
    /// [nodes] The curve is partitioned into this many nodes; joint curves are densified between them so that
    /// each straight step is one checkMotion() step.
    unsigned int nodes = 100;
    /// [arc_length_nodes] Partition uniformly in arc length instead of uniformly in λ.
    bool arcLengthNodes = false;
    /// [resolution] Largest joint-space step between output states, as a fraction of the space's longest
    /// valid segment.
    double resolution = 1.0;
    /// [check_substeps] Besides checkMotion(), every step of the curve is checked at points this many times
    /// denser than the space's longest valid segment; 1 relies on checkMotion() only.
    unsigned int checkSubsteps = 10;
    /// [use_workspace] With tool kinematics set, the control points are tool points (2 or 3 coordinates; a
    /// planar workspace also accepts 3 with z = 0); off, or without kinematics, they are joint values.
    bool useWorkspace = true;
    /// [endpoint_tolerance] How far P0 may be from the start (curve-space units).
    double endpointTolerance = 1e-6;
};

/**
   @anchor gBezierPaper
   @par Short description
   The paper's Bézier method: the degree-n curve of Eq. 2–4 through the control points P0…Pn given with
   setControlPoints(), evaluated with de Casteljau's algorithm, partitioned into `nodes` nodes (uniform in λ or
   in arc length), mapped to joints through the tool kinematics when the points are tool points (each node's
   inverse kinematics seeded with the previous node's configuration, so the arm stays on one branch), and
   validated step by step, with check_substeps fine checks on every step. When the curve is a valid path it is
   returned, densified so each straight segment between consecutive states is one checkMotion() step. When it
   collides, leaves the bounds or the reachable workspace, the planner returns no path and reports every
   failing λ interval, its ends bisected, with what it hits when the validity checker is a
   CollisionDescriber (lastFailure(), OMPL's log, planner data with the failing nodes tagged). It never
   changes the curve: Bezier is the planner that makes curves collision-free.
   @par External documentation
   Obstacle Avoidance Techniques for Robot Path Planning (Bézier curve and A-star algorithm for the Lab-Volt
   5250 manipulator), sections 2.1, 5 and 6.

   How solve() ends (SolveOutcome, lastReport(); lastFailure() has the details): ExactSolution; CurveCollides
   (ABORT) when the curve is no valid path; Timeout only when the termination condition fired; InvalidStart
   when P0 is not the start (or there is no valid start); InvalidGoal when the curve does not end in the goal;
   UnsupportedProblem (ABORT) without control points, with control points of the wrong dimension, or for joint
   values in a space that is no RealVectorStateSpace; InternalError for an exception.
*/
class PATHLAB_PLANNERS_EXPORT BezierPaper : public BezierCurvePlanner
{
public:
    explicit BezierPaper(const ompl::base::SpaceInformationPtr &si);
    ~BezierPaper() override;

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;

    /// The curve's control points P0…Pn (n ≥ 1): joint values of the state space, or tool points when tool
    /// kinematics are set and use_workspace is on. solve() without them returns UnsupportedProblem.
    void setControlPoints(std::vector<Eigen::VectorXd> points);

    void setSettings(const BezierPaperSettings &settings);
    const BezierPaperSettings &getSettings() const
    {
        return settings_;
    }

    // Every parameter setter returns false, leaving the setting as it was, for a value it refuses (so does
    // setParam()); setSettings() moves values into range instead.

    /// At least 2.
    bool setNodes(unsigned int nodes);
    unsigned int getNodes() const
    {
        return settings_.nodes;
    }
    bool setArcLengthNodes(bool arcLength)
    {
        settings_.arcLengthNodes = arcLength;
        return true;
    }
    bool getArcLengthNodes() const
    {
        return settings_.arcLengthNodes;
    }
    /// 0.001 to 1.
    bool setResolution(double resolution);
    double getResolution() const
    {
        return settings_.resolution;
    }
    /// 1 to 32.
    bool setCheckSubsteps(unsigned int substeps);
    unsigned int getCheckSubsteps() const
    {
        return settings_.checkSubsteps;
    }
    bool setUseWorkspace(bool useWorkspace)
    {
        settings_.useWorkspace = useWorkspace;
        return true;
    }
    bool getUseWorkspace() const
    {
        return settings_.useWorkspace;
    }
    /// >= 0.
    bool setEndpointTolerance(double tolerance);
    double getEndpointTolerance() const
    {
        return settings_.endpointTolerance;
    }

private:
    bool useWorkspace() const
    {
        return kinematics_ && settings_.useWorkspace;
    }
    /// solve() without its exception guard.
    SolveOutcome plan(const ompl::base::PlannerTerminationCondition &ptc);

    BezierPaperSettings settings_;
    std::vector<Eigen::VectorXd> controlPoints_;
};

}  // namespace pathlab::planners
