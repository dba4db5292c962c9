#pragma once
/// @file
/// Tunables of the Bezier planner and the BezierSmoother.

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Tunables of the Bezier planner (all of them also its OMPL parameters, names in brackets) and of the
/// BezierSmoother (the ones its fit uses).
struct BezierSettings
{
    /// [nodes] Workspace curves: the initial partition of every curve, this many steps over the problem's
    /// length (refined while mapping).
    unsigned int nodes = 100;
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
    /// [use_workspace] With tool kinematics set: curves live in the workspace when the tool point fixes the
    /// configuration up to the branch (no more joints than tool coordinates, e.g. a planar two-link arm). With
    /// more joints than tool coordinates (the 5-joint 5250) inverse kinematics would pick the free joints node
    /// by node, and with the identity (a point robot) both spaces are the same: curves are then in joint
    /// space, as they are with this off.
    bool useWorkspace = true;
    /// [range] Longest motion of one extension of the internal bidirectional search (0: automatic, as
    /// RRT-Connect: a fifth of the space's maximum extent).
    double range = 0.0;
    /// [shortcut] Shortcut waypoint sequences (the search's and the smoother's input) before fitting.
    bool shortcut = true;
    /// [check_substeps] Besides checkMotion(), returned segments are checked at points this many times denser
    /// than the space's longest valid segment where fine checks apply (fine_checks). Curves are shaped and
    /// repaired until they just clear obstacles, where sampling at the space's resolution alone misses
    /// shallow cuts; 1 relies on checkMotion() only.
    unsigned int checkSubsteps = 10;
    /// [fine_checks] Where check_substeps applies: 0 nowhere; 1 (default) on every segment the validity checker
    /// cannot certify when it is a ValidityCertifier (see certify), and otherwise on the straight start–goal
    /// curve when it is free, and near obstacles elsewhere: on every segment within fine_radius of an obstacle
    /// some check of this solve ran into (a colliding curve node or run, a blocked shortcut or detour leg),
    /// which is where shaping, shortcuts and corner repairs leave the path grazing, though not always: a grazed
    /// obstacle no check ran into goes unseen; 2 on every segment (paths then pass a check_substeps-times finer
    /// re-check by construction, at about check_substeps times the cost).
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

/// @p settings with every value moved into the range of its Bezier parameter (nodes ≥ 2, resolution in
/// [0.001, 1], segment_degree 3 to 5, ...): what the Bezier planner's setters and the BezierSmoother store.
PATHLAB_PLANNERS_EXPORT BezierSettings withinRanges(BezierSettings settings);

}  // namespace pathlab::planners
