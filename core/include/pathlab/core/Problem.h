#pragma once
/// @file
/// A scene turned into an OMPL problem: the robot (its planning group's joints), its FCL collision checker, a joint
/// state space with the URDF's bounds, a SimpleSetup with start and goal resolved to joint values.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/geometric/SimpleSetup.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/OmplGlue.h"
#include "pathlab/core/PlanningGroup.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/Scene.h"
#include "pathlab/core/ToolIk.h"
#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::core
{

/// Default motion-check resolution for arms: the longest joint-space step (rad, Euclidean over all joints)
/// assumed valid between two checked states. 0.005 rad moves the 5250's tool at most ~4 mm at full reach,
/// a tenth of the paper's 40 mm obstacles.
inline constexpr double kDefaultArmMotionStep = 0.005;
/// Default for point robots: the longest step as a fraction of the bounds' diagonal (0.25 %; 0.35 units in
/// the paper's 100-unit planar scenes, whose walls are 2 units thick).
inline constexpr double kDefaultPointMotionFraction = 0.0025;

/// Whether a start or goal can be planned from.
struct EndpointStatus
{
    bool valid = false;
    std::string message;  ///< why not, citing the scene file (empty when valid)
    CollisionReport collision;
    /// How inverse kinematics resolved a tool target: the 5250's branch ("closed-form IK, front reach, elbow up
    /// (branch 1 of 4)") or the numerical IK's seed ("numerical IK from random start 3 (solution 1 of 8
    /// collision-free in 9 runs)"), or why it is only reachable in collision. Empty for joint and point targets.
    std::string ik;
};

/// A scene as an OMPL problem. Built by PlanningProblem::fromScene(); cheap to pass around (shared parts).
class PlanningProblem
{
public:
    /// Builds the problem. Start and goal tool targets are solved with inverse kinematics; among the IK
    /// branches the first collision-free one is used.
    /// @throws Error (naming the file, line and field) for an unusable robot, joint values outside the limits,
    ///         wrong joint counts or unreachable tool targets. A start or goal in collision does not throw: it is
    ///         reported by startStatus()/goalStatus() so `pathlab check` can show it.
    static PlanningProblem fromScene(const Scene &scene);
    /// loadScene() then fromScene().
    static PlanningProblem load(const std::filesystem::path &sceneFile);

    const Scene &scene() const
    {
        return *scene_;
    }
    /// The robot as planned: its joints() are the planning joints (the SRDF group's; every joint without an
    /// SRDF), every other joint frozen at its held value (RobotModel::restrictedTo()). States, the collision
    /// checker, forward kinematics and paths all use these joints.
    const RobotModel &robot() const
    {
        return *robot_;
    }
    std::shared_ptr<const RobotModel> robotPtr() const
    {
        return robot_;
    }
    /// The robot with every joint (mimic joints excepted, which follow their master): what fullConfiguration()
    /// values are for.
    const RobotModel &fullRobot() const
    {
        return *fullRobot_;
    }
    std::shared_ptr<const RobotModel> fullRobotPtr() const
    {
        return fullRobot_;
    }
    /// Planning joints (indices in fullRobot().joints()) and the values of the others.
    const PlanningGroup &planningGroup() const
    {
        return group_;
    }
    /// The whole robot's configuration (fullRobot().dof() values) for planning values @p q (robot().dof()).
    std::vector<double> fullConfiguration(const double *q) const
    {
        std::vector<double> full(fullRobot_->dof());
        group_.expand(q, full.data());
        return full;
    }
    /// The SRDF, or nullptr without one.
    const SrdfModel *srdf() const
    {
        return srdf_.get();
    }
    const CollisionChecker &collision() const
    {
        return *collision_;
    }
    /// A fresh SimpleSetup for this problem (its own planner slot; shares space, checker and endpoints). The goal
    /// is the goal() state, except for a tool goal solved by numerical IK (arms other than the 5250): then a
    /// ToolPoseGoal, from which sampling planners draw IK solutions (call setGoalFor() once the planner is known).
    ompl::geometric::SimpleSetupPtr makeSetup() const;
    /// Gives @p setup the goal form @p planner works with. For a tool goal solved by numerical IK, PathLab's
    /// planners (AStar, WorkspaceAStar, Bezier, BezierPaper: every planners::OutcomeReporter) get the solved goal
    /// states (goalSolutions()) as an ompl::base::GoalStates; every other planner keeps the ToolPoseGoal. Any
    /// other goal is left as makeSetup() made it.
    void setGoalFor(ompl::geometric::SimpleSetup &setup, const ompl::base::Planner &planner) const;
    const ompl::base::SpaceInformationPtr &spaceInformation() const
    {
        return si_;
    }
    const std::shared_ptr<FclStateValidityChecker> &validityChecker() const
    {
        return validity_;
    }
    /// How states of spaceInformation() hold joint values: the one conversion between states and joint vectors
    /// (continuous joints are SO2 angles, see JointStateSpace.h).
    const JointStateLayout &jointLayout() const
    {
        return validity_->layout();
    }

    const std::vector<double> &start() const
    {
        return start_;
    }
    const std::vector<double> &goal() const
    {
        return goal_;
    }
    /// Every collision-free goal configuration found: goal() first, then the other numerical-IK solutions of a
    /// tool goal (nearest to the start first). Just goal() for joint goals and the 5250.
    const std::vector<std::vector<double>> &goalSolutions() const
    {
        return goalSolutions_;
    }
    /// True when the goal is a tool target solved by numerical IK, planned towards as a ToolPoseGoal.
    bool toolPoseGoal() const
    {
        return goalIk_ != nullptr;
    }
    const EndpointStatus &startStatus() const
    {
        return startStatus_;
    }
    const EndpointStatus &goalStatus() const
    {
        return goalStatus_;
    }
    /// True when both endpoints are valid: the problem can be planned.
    bool usable() const
    {
        return startStatus_.valid && goalStatus_.valid;
    }

    /// True for point robots (state = position).
    bool pointRobot() const
    {
        return pointRobot_;
    }
    /// 2 for planar scenes, 3 otherwise.
    unsigned int workspaceDimension() const
    {
        return workspaceDimension_;
    }
    /// Tool point (m) of a joint configuration.
    Eigen::Vector3d toolPoint(const double *q) const;
    /// The tool-point kinematics workspace planners use (closed-form IK for the 5250; identity for point
    /// robots; damped least squares for other URDF arms).
    const planners::ToolKinematicsPtr &toolKinematics() const
    {
        return toolKinematics_;
    }

    /// Longest valid segment fraction in effect (OMPL's setLongestValidSegmentFraction), and the same as a
    /// state-space distance.
    double motionFraction() const
    {
        return motionFraction_;
    }
    double motionStep() const;

    /// Length in the scene's units, for output ("mm", "cm", "m").
    std::string lengthUnitName() const;
    /// Metres to the scene's length unit.
    double toSceneLength(double metres) const;

private:
    PlanningProblem() = default;

    std::shared_ptr<const Scene> scene_;
    std::shared_ptr<const RobotModel> robot_;
    std::shared_ptr<const RobotModel> fullRobot_;
    PlanningGroup group_;
    std::shared_ptr<const SrdfModel> srdf_;
    std::shared_ptr<const CollisionChecker> collision_;
    ompl::base::SpaceInformationPtr si_;
    std::shared_ptr<FclStateValidityChecker> validity_;
    planners::ToolKinematicsPtr toolKinematics_;
    std::vector<double> start_;
    std::vector<double> goal_;
    std::vector<std::vector<double>> goalSolutions_;
    std::shared_ptr<const ToolIk> goalIk_;  ///< numerical tool goals: the solver that found goalSolutions_
    ToolPoseTarget goalTarget_;
    int goalRuns_ = 0;  ///< IK runs goalSolutions_ took (a ToolPoseGoal continues after them)
    EndpointStatus startStatus_;
    EndpointStatus goalStatus_;
    bool pointRobot_ = false;
    unsigned int workspaceDimension_ = 3;
    double motionFraction_ = 0.0;
};

/// URDF text of a point robot: prismatic joints x, y (and z) within @p min/@p max, a sphere of @p radius
/// (a true point when 0) as the tool link `point`. Point robots then use the same model, FK and FCL path
/// as arms.
std::string pointRobotUrdf(int dimension, const Eigen::Vector3d &min, const Eigen::Vector3d &max, double radius);

}  // namespace pathlab::core
