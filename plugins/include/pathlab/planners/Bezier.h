#pragma once
/// @file
/// The paper's Bézier method as an OMPL planner, and a smooth collision-free planner built on Bézier curves.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/geometric/PathGeometric.h>

#include "pathlab/planners/BezierCurve.h"
#include "pathlab/planners/Export.h"
#include "pathlab/planners/ToolKinematics.h"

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
    NoPath          ///< Default mode: no curve found (e.g. the search space is exhausted).
};

/// Readable name of a failure kind ("collision", "unreachable", …).
PATHLAB_PLANNERS_EXPORT const char *toString(BezierFailureKind kind);

/// One parameter interval of a curve where it fails.
struct BezierCurveIssue
{
    BezierFailureKind kind = BezierFailureKind::None;
    double lambdaBegin = 0.0;  ///< λ where the failing part starts (refined by bisection in the paper's mode).
    double lambdaEnd = 0.0;    ///< λ where it ends.
    std::size_t segment = 0;   ///< Piece of a piecewise curve (0 for the paper's single curve).
    std::string obstacle;      ///< What the states hit, when the validity checker is a CollisionDescriber.
};

/// The report of the last solve() (or smoothPath()) that did not return a path.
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

/// Optional interface for a StateValidityChecker that can name what an invalid state hits. When the checker
/// given to OMPL also derives from this class, the Bezier planner reports the obstacle of each colliding
/// λ interval. (Core's FCL checker implements it; any program may.)
class PATHLAB_PLANNERS_EXPORT CollisionDescriber
{
public:
    virtual ~CollisionDescriber();

    /// Names of what @p state collides with, e.g. "box 'table'"; empty when it collides with nothing.
    virtual std::string describeCollision(const ompl::base::State *state) const = 0;
};

/// Tunables of the Bezier planner; all of them are also OMPL parameters (names in brackets).
struct BezierSettings
{
    /// [nodes] Paper's mode: the curve is partitioned into this many nodes (then densified where needed);
    /// workspace curves use it as the initial partition of every curve.
    unsigned int nodes = 100;
    /// [arc_length_nodes] Partition uniformly in arc length instead of uniformly in λ.
    bool arcLengthNodes = false;
    /// [resolution] Largest joint-space step between output states, as a fraction of the space's longest
    /// valid segment (1 makes every output segment exactly one validity check of checkMotion()).
    double resolution = 1.0;
    /// [max_degree] Highest degree the single curve may be elevated to while it is shaped around obstacles.
    unsigned int maxDegree = 8;
    /// [max_iterations] Shaping rounds on the single curve (each tries up to 6 pushes) before switching to
    /// piecewise curves; 0 goes straight to them after the straight curve. shaping_budget also ends shaping.
    unsigned int maxIterations = 12;
    /// [shaping_budget] Validity checks single-curve shaping may spend after the straight curve failed, in
    /// units of the straight curve's own checks (its length over the longest valid segment). When shaping
    /// does not succeed within it, the planner moves on to piecewise curves (a detour, then the waypoint
    /// search); 0 goes there right after the straight curve.
    double shapingBudget = 2.0;
    /// [segment_degree] Degree of the pieces of a piecewise curve: 3 (C2) to 5 (C4).
    unsigned int segmentDegree = 3;
    /// [use_workspace] With tool kinematics set: the paper's control points are tool points, and the planning
    /// mode's curves live in the workspace when the tool point fixes the configuration up to the branch (no
    /// more joints than tool coordinates, e.g. a planar two-link arm). With more joints than tool coordinates
    /// (the 5-joint 5250) inverse kinematics would pick the free joints node by node, and with the identity
    /// (a point robot) both spaces are the same: the planning mode then uses joint-space curves, as it does
    /// with this off.
    bool useWorkspace = true;
    /// [range] Longest motion of one extension of the internal bidirectional search (0: automatic, as
    /// RRT-Connect: a fifth of the space's maximum extent).
    double range = 0.0;
    /// [shortcut] Shortcut waypoint sequences (the search's and smoothPath()'s input) before fitting.
    bool shortcut = true;
    /// [endpoint_tolerance] Paper's mode: how far P0 may be from the start (curve-space units).
    double endpointTolerance = 1e-6;
    /// [check_substeps] Besides checkMotion(), returned segments are checked at points this many times denser
    /// than the space's longest valid segment where fine checks apply (fine_checks). Curves are shaped and
    /// repaired until they just clear obstacles, where sampling at the space's resolution alone misses
    /// shallow cuts; 1 relies on checkMotion() only.
    unsigned int checkSubsteps = 10;
    /// [fine_checks] Where check_substeps applies in the planning mode and smoothPath(): 0 nowhere;
    /// 1 (default) on every segment the validity checker cannot certify when it is a ValidityCertifier (see
    /// certify), and otherwise on the straight start–goal curve when it is free, and near obstacles elsewhere:
    /// on every segment within fine_radius of an obstacle some check of this solve ran into (a colliding curve
    /// node or run, a blocked shortcut or detour leg), which is where shaping, shortcuts and corner repairs
    /// leave the path grazing, though not always: a grazed obstacle no check ran into goes unseen; 2 on every
    /// segment (paths then pass a check_substeps-times finer re-check by construction, at about check_substeps
    /// times the cost). The paper's mode checks every segment.
    unsigned int fineChecks = 1;
    /// [certify] When the validity checker is also a ValidityCertifier, curve nodes are certified (the
    /// checker vouches for every state within its radius), and with fine_checks 1 the fine checks go to the
    /// segments with an uncertified end: a returned path then passes a re-check at any finer resolution
    /// where certified, and at check_substeps times the space's resolution elsewhere. Costs nothing extra
    /// away from contacts (a certification is one check) and the fine checks near them; off: the witness rule
    /// above. With a coarseRadius() as well, a probed curve is completed in stretches: nodes between two
    /// coarse-certified nodes at most twice that radius apart along the curve are not checked at all.
    bool certify = true;
    /// [fine_radius] How far from such an obstacle segments get fine checks, in units of the space's longest
    /// valid segment, for thin obstacles (the straight curve crossed one in at most 12 such steps); scaled by
    /// (12 / steps)² for thicker ones, whose boundaries are smooth on the scale of one step and rarely cut
    /// between samples (the 5250's scenes: 23 to 100 steps, radius 1 to 22 steps).
    double fineRadius = 80.0;
    /// [lazy_search] The waypoint search checks only new states while growing its trees, then the motions of a
    /// start–goal chain (all bisected together) once the trees connect (off: every extension is checked, as
    /// RRT-Connect does; measured faster on cluttered 5-DOF problems, where lazy chains are often cut).
    bool lazySearch = false;
};

/// How the last path was produced.
enum class BezierMethod
{
    None,
    PaperCurve,      ///< The user's control points (paper's mode).
    SingleCurve,     ///< One Bézier curve shaped from the straight start–goal curve.
    PiecewiseCurve,  ///< C2 piecewise Bézier fitted around a collision-free waypoint sequence.
    Smoothing        ///< smoothPath(): C2 piecewise Bézier around a given path.
};

/// Counters of the last run, for benchmarks and logs.
struct BezierStats
{
    BezierMethod method = BezierMethod::None;
    unsigned int shapingIterations = 0;  ///< Single-curve shaping iterations.
    unsigned int searchRounds = 0;       ///< Waypoint searches started (after the detour).
    unsigned int repairPasses = 0;       ///< Fit-and-repair passes of the piecewise curve.
    std::size_t segments = 0;            ///< Bézier pieces of the returned curve.
    unsigned int degree = 0;             ///< Degree of the returned curve's pieces.
    std::size_t states = 0;              ///< States in the returned path.
    std::size_t checks = 0;              ///< Validity checks asked for (a checkMotion() counts its steps).
    std::size_t fineChecks = 0;          ///< Of which check_substeps interior checks.
    double shapingSeconds = 0.0;         ///< Time in single-curve shaping (including the straight curve).
    double searchSeconds = 0.0;          ///< Time finding waypoints (the detour and the search).
    double shortcutSeconds = 0.0;        ///< Time shortcutting waypoints (within searchSeconds in solve()).
    double fitSeconds = 0.0;             ///< Time fitting and repairing piecewise curves.
};

/**
   @anchor gBezier
   @par Short description
   Bézier-curve path planning as in the paper, plus a planner that makes Bézier curves collision-free.
   With control points (setControlPoints()) it runs the paper's method: the degree-n curve of Eq. 2–4
   through P0…Pn, evaluated with de Casteljau's algorithm, partitioned into `nodes` nodes (uniform in λ or in
   arc length), mapped to joints through the tool kinematics when the points are tool points (each node's
   inverse kinematics seeded with the previous node's configuration, so the arm stays on one branch), and
   validated. If the curve collides, leaves the bounds or the reachable workspace, the planner returns no
   path and reports every failing λ interval, its ends bisected, with what it hits when the validity
   checker is a CollisionDescriber (lastFailure(), OMPL's log, planner data with the failing nodes tagged).
   Without control points it plans, in joint space (any RealVectorStateSpace), or in the workspace when the
   tool point fixes the configuration (see use_workspace). Every curve is first probed at every few nodes
   (validity only), so a blocked one costs a few checks; one that passes is checked step by step, then
   fine-checked near obstacles (fine_checks). Stage 1 starts from the straight start–goal curve and, while
   part of it fails, moves its interior control points towards nearby free states found by sampling
   (least-norm change that shifts the whole failing run), keeping the best of a few candidates per round and
   raising the degree when no candidate helps, within shaping_budget. Stage 2, when one curve cannot do it:
   waypoints — first a detour, one free state near the straight curve's obstacle whose two legs are free,
   else a bidirectional search (RRT-Connect's grow and connect and range, optionally with lazy motion checks)
   whose chain is shortcut — are wrapped in a clamped B-spline of degree segment_degree (C2 for cubics,
   converted to Bézier pieces) whose control polygon hugs the waypoint polyline; a piece that collides
   tightens its corner, or gets a new free waypoint when it lies on a waypoint edge. smoothPath() applies
   stage 2's fit to another planner's path. Every returned path is densified so each straight segment between
   consecutive states is exactly one checkMotion() step, and every segment is checked before the path is
   returned.
   @par External documentation
   Obstacle Avoidance Techniques for Robot Path Planning (Bézier curve and A-star algorithm for the Lab-Volt
   5250 manipulator), sections 2.1, 5 and 6.<br>
   L. Piegl and W. Tiller, <em>The NURBS Book</em>, 2nd ed., Springer, 1997 (de Casteljau, degree elevation,
   knot insertion).<br>
   J. Kuffner and S.M. LaValle, RRT-connect: An efficient approach to single-query path planning, in
   <em>Proc. 2000 IEEE Intl. Conf. on Robotics and Automation</em>, pp. 995–1001, Apr. 2000.
   DOI: [10.1109/ROBOT.2000.844730](http://dx.doi.org/10.1109/ROBOT.2000.844730)<br>
   R. Bohlin and L.E. Kavraki, Path planning using lazy PRM, in <em>Proc. 2000 IEEE Intl. Conf. on Robotics
   and Automation</em>, pp. 521–528, 2000 (lazy motion checks).
*/
class PATHLAB_PLANNERS_EXPORT Bezier : public ompl::base::Planner
{
public:
    /// PlannerData vertex tags.
    static constexpr int kControlPointTag = 1;  ///< Control polygon (or waypoints of a workspace curve).
    static constexpr int kCurveNodeTag = 2;     ///< Valid node of the curve.
    static constexpr int kInvalidNodeTag = 3;   ///< Node of a failing λ interval (paper's mode).

    explicit Bezier(const ompl::base::SpaceInformationPtr &si);
    ~Bezier() override;

    void setup() override;
    void clear() override;
    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    void getPlannerData(ompl::base::PlannerData &data) const override;

    /// Paper's mode: the curve's control points P0…Pn (n ≥ 1). Joint values of the state space, or tool
    /// points when tool kinematics are set and use_workspace is on (2 or 3 coordinates; a planar workspace
    /// also accepts 3 with z = 0). An empty list returns to the planning (default) mode.
    void setControlPoints(std::vector<Eigen::VectorXd> points);
    const std::vector<Eigen::VectorXd> &getControlPoints() const
    {
        return controlPoints_;
    }
    void clearControlPoints()
    {
        controlPoints_.clear();
    }
    bool hasControlPoints() const
    {
        return !controlPoints_.empty();
    }

    /// Tool-point kinematics for workspace curves (nullptr: joint space only).
    void setToolKinematics(ToolKinematicsPtr kinematics);
    const ToolKinematicsPtr &getToolKinematics() const
    {
        return kinematics_;
    }

    /// Turns @p input (e.g. another planner's path, from its first to its last state) into a collision-free
    /// C2 piecewise Bézier path written to @p output, densified like solve()'s paths. Shortcuts first when
    /// the shortcut parameter is on. Every edge of @p input must be valid (checkMotion()).
    /// @return EXACT_SOLUTION, TIMEOUT, or ABORT with lastFailure() saying why.
    ompl::base::PlannerStatus smoothPath(const ompl::geometric::PathGeometric &input,
                                         ompl::geometric::PathGeometric &output,
                                         const ompl::base::PlannerTerminationCondition &ptc);
    /// smoothPath() with at most @p seconds of time.
    ompl::base::PlannerStatus smoothPath(const ompl::geometric::PathGeometric &input,
                                         ompl::geometric::PathGeometric &output, double seconds = 1.0);

    /// Why the last solve()/smoothPath() returned no path (kind None after a success).
    const BezierFailure &lastFailure() const
    {
        return failure_;
    }
    /// The last curve: on success the returned one, in the paper's mode also a failing one. In workspace
    /// coordinates when lastCurveInWorkspace().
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

    void setSettings(const BezierSettings &settings);
    const BezierSettings &getSettings() const
    {
        return settings_;
    }

    void setNodes(unsigned int nodes);
    unsigned int getNodes() const
    {
        return settings_.nodes;
    }
    void setArcLengthNodes(bool arcLength)
    {
        settings_.arcLengthNodes = arcLength;
    }
    bool getArcLengthNodes() const
    {
        return settings_.arcLengthNodes;
    }
    void setResolution(double resolution);
    double getResolution() const
    {
        return settings_.resolution;
    }
    void setMaxDegree(unsigned int degree);
    unsigned int getMaxDegree() const
    {
        return settings_.maxDegree;
    }
    void setMaxIterations(unsigned int iterations)
    {
        settings_.maxIterations = iterations;
    }
    unsigned int getMaxIterations() const
    {
        return settings_.maxIterations;
    }
    void setShapingBudget(double budget);
    double getShapingBudget() const
    {
        return settings_.shapingBudget;
    }
    void setSegmentDegree(unsigned int degree);
    unsigned int getSegmentDegree() const
    {
        return settings_.segmentDegree;
    }
    void setUseWorkspace(bool useWorkspace)
    {
        settings_.useWorkspace = useWorkspace;
    }
    bool getUseWorkspace() const
    {
        return settings_.useWorkspace;
    }
    void setRange(double range);
    double getRange() const
    {
        return settings_.range;
    }
    void setShortcut(bool shortcut)
    {
        settings_.shortcut = shortcut;
    }
    bool getShortcut() const
    {
        return settings_.shortcut;
    }
    void setCheckSubsteps(unsigned int substeps);
    unsigned int getCheckSubsteps() const
    {
        return settings_.checkSubsteps;
    }
    void setFineChecks(unsigned int where);
    unsigned int getFineChecks() const
    {
        return settings_.fineChecks;
    }
    void setCertify(bool certify)
    {
        settings_.certify = certify;
    }
    bool getCertify() const
    {
        return settings_.certify;
    }
    void setFineRadius(double radius);
    double getFineRadius() const
    {
        return settings_.fineRadius;
    }
    void setLazySearch(bool lazy)
    {
        settings_.lazySearch = lazy;
    }
    bool getLazySearch() const
    {
        return settings_.lazySearch;
    }
    void setEndpointTolerance(double tolerance);
    double getEndpointTolerance() const
    {
        return settings_.endpointTolerance;
    }

private:
    bool useWorkspace() const
    {
        return kinematics_ && settings_.useWorkspace;
    }
    /// Records the failure, logs it, keeps the failing curve's nodes for getPlannerData().
    void fail(BezierFailure failure);
    void resetResults();

public:
    struct StateCache;  // spare states reused from solve to solve (defined in Bezier.cpp)

private:
    BezierSettings settings_;
    std::vector<Eigen::VectorXd> controlPoints_;
    ToolKinematicsPtr kinematics_;
    ompl::base::StateSamplerPtr sampler_;  // OMPL's sampler (and RNG): deterministic for ompl::RNG::setSeed()

    BezierFailure failure_;
    PiecewiseBezier lastCurve_;
    bool lastCurveInWorkspace_ = false;
    BezierStats stats_;
    // Planner data of the last run: the control polygon (or waypoints) and the curve's nodes.
    ompl::geometric::PathGeometric dataPolygon_;
    // The nodes are kept as coordinates (StateSpace::copyToReals) and made into states by the first
    // getPlannerData() after a solve: a copy of every node as an OMPL state cost two allocations per node
    // on every solve, a measurable share of a millisecond solve, for data most callers never ask for.
    void keepNode(const ompl::base::State *state, bool valid);
    std::vector<double> dataNodeReals_;
    std::vector<double> scratchReals_;
    std::size_t dataNodeWidth_ = 0;  ///< reals per node
    mutable ompl::geometric::PathGeometric dataNodes_;
    mutable bool dataNodesBuilt_ = false;
    std::vector<char> dataNodeValid_;
    std::unique_ptr<StateCache> stateCache_;
};

}  // namespace pathlab::planners
