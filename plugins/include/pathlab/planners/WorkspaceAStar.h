#pragma once
/// @file
/// A* over the tool point's workspace, the paper's formulation (WorkspaceAStar).

#include <cstddef>
#include <memory>

#include <Eigen/Core>

#include "pathlab/planners/BestFirstPlanner.h"
#include "pathlab/planners/Export.h"
#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::planners
{

/// Tunables of WorkspaceAStar; each is also an OMPL parameter (name in brackets). The ones every PathLab best-first
/// search has are in BestFirstSettings; for WorkspaceAStar the heuristic is the grid distance to the goal's tool
/// point (see the class), and check_substeps checks every transition of the path (when one fails, the search runs
/// again with every transition checked so).
struct WorkspaceAStarSettings : BestFirstSettings
{
    /// [resolution] Grid step in workspace units. 0: 1/30 of the distance from the start's tool point to the
    /// nearest goal's (a path of a few dozen grid moves; 9–12 mm on the 5250's paper scenes), or 1/100 of the
    /// workspace box's largest side when they coincide.
    double resolution{0.0};
    /// [workspace_min_x, workspace_min_y, workspace_min_z] and [workspace_max_x, ...]: the grid's box.
    /// When max <= min on an axis the planner uses (x, y for a planar workspace), the box is derived: the
    /// bounding box of the start and goal tool points, padded on every side by their distance.
    Eigen::Vector3d workspaceMin{0.0, 0.0, 0.0};
    Eigen::Vector3d workspaceMax{0.0, 0.0, 0.0};
};

/**
   @anchor pathlabWorkspaceAStar
   @par Short description
   The paper's A*: a grid over the tool point's workspace (8-connected in the plane, 26-connected in space),
   anchored at the start's tool point. A node's arm configuration is found by the host's inverse kinematics
   (ToolKinematics) with its parent's configuration as the seed, so consecutive configurations stay on one
   branch; the transition between them is checked with SpaceInformation::checkMotion(). Edge cost is the
   tool point's travel, the heuristic the grid distance (octile in the plane, its 3D analogue in space) to the
   corners of the goal's cell plus the join from there: exact without obstacles, and consistent. Goal states
   (GoalState, GoalStates, or samples of a sampleable region) are joined from the grid nodes around their tool
   points by a checked motion to the goal configuration itself, so the path ends exactly at the goal state.

   The seed is drawn toward the nearest goal configuration by the fraction step / (tool distance to the goal):
   negligible far away, the goal configuration itself within one step of it. A redundant arm's free parameter (the
   5250's tool pitch) drifts along a chain of parent seeds; without this pull the grid nodes around the goal can
   arrive with a pitch that collides there, and the search floods the workspace without ever joining the goal.

   Configurations and transitions are evaluated lazily, when a node is expanded (one IK and one transition check
   per expansion, not per neighbour); a node whose transition fails takes the best other closed neighbour that
   works as its parent, and a node no configuration of which is valid (or that is out of reach) is dropped.
   Every transition of the returned path also passes the check_substeps dense check (see AStar); when one fails
   the search runs again with every transition checked so.

   Without kinematics (setToolKinematics()), or with kinematics whose workspace is neither 2D nor 3D, setup()
   reports an error and solve() ends as UnsupportedProblem (ABORT) with a message naming ToolKinematics; so does a
   workspace box that makes no grid. A goal that gives no goal states is UnrecognizedGoal. Other outcomes are as for
   AStar (lastReport(), SolveOutcome.h): ExactSolution, ApproximateSolution (only when asked), Timeout, and
   NoPathAtResolution (ABORT, "no path at this resolution") when the grid is exhausted.
   @par External documentation
   <em>Obstacle Avoidance Techniques for Robot Path Planning</em> (the paper PathLab reproduces; its sections 3
   and 6 describe this A* for the Lab-Volt 5250).<br>
   P. E. Hart, N. J. Nilsson and B. Raphael, A Formal Basis for the Heuristic Determination of Minimum Cost
   Paths, <em>IEEE Trans. Systems Science and Cybernetics</em> 4(2):100–107, 1968.
   DOI: [10.1109/TSSC.1968.300136](https://doi.org/10.1109/TSSC.1968.300136)
*/
class PATHLAB_PLANNERS_EXPORT WorkspaceAStar : public BestFirstPlanner
{
public:
    explicit WorkspaceAStar(const ompl::base::SpaceInformationPtr &si, ToolKinematicsPtr kinematics = nullptr);
    ~WorkspaceAStar() override;

    /// Reports missing kinematics (solve() checks again).
    void setup() override;

    void setToolKinematics(ToolKinematicsPtr kinematics);
    const ToolKinematicsPtr &getToolKinematics() const;

    void setSettings(const WorkspaceAStarSettings &settings);
    const WorkspaceAStarSettings &getSettings() const;

    /// >= 0 and finite; false (unchanged) otherwise, as for every parameter setter (so does setParam()).
    bool setResolution(double resolution);
    double getResolution() const;
    /// Sets the grid's box (both corners); max <= min on an axis means "derive it".
    void setWorkspaceBounds(const Eigen::Vector3d &min, const Eigen::Vector3d &max);

    /// Grid step used by the last solve().
    double getLastResolution() const;

private:
    ToolKinematicsPtr kinematics_;
    WorkspaceAStarSettings settings_;
};

}  // namespace pathlab::planners
