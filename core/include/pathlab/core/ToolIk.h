#pragma once
/// @file
/// Tool targets of any arm solved by numerical inverse kinematics with restarts: solutions within the joint
/// limits and free of collisions (self and scene), several of them when asked, or the reason there is none
/// (out of reach, not reached within the limits, only reachable in collision).

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/Kinematics.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/Scene.h"

namespace pathlab::core
{

/// A tool pose to reach: a position, optionally an orientation, with tolerances (MoveIt's goal tolerances by
/// default). Without an orientation the tool may point anywhere.
struct ToolPoseTarget
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();              ///< m, robot root frame
    std::optional<Eigen::Matrix3d> orientation;                      ///< the tool link's rotation in the root frame
    double positionTolerance = kDefaultGoalPositionTolerance;        ///< m, > 0
    double orientationTolerance = kDefaultGoalOrientationTolerance;  ///< rad, > 0

    /// The target of a scene's tool target (its tolerances, or the defaults).
    static ToolPoseTarget fromScene(const ToolTarget &target);
    /// m: distance of @p pose's origin from the target position.
    double positionError(const Eigen::Isometry3d &pose) const;
    /// rad: angle of the rotation from @p pose's orientation to the target's (0 without an orientation).
    double orientationError(const Eigen::Isometry3d &pose) const;
    /// True when @p pose is within both tolerances.
    bool reachedBy(const Eigen::Isometry3d &pose) const;
};

/// How ToolIk searches.
struct ToolIkSettings
{
    std::size_t solutions = 8;  ///< distinct collision-free solutions wanted (≥ 1)
    int attempts = 64;          ///< IK runs at most: the first from the seed, the others from random configurations
    /// rad: solutions closer than this in joint space (continuous joints the short way) count as one.
    double distinctDistance = 0.05;
    unsigned int randomSeed = 1;  ///< the random starts are the same for a given seed
    /// One IK run. Its `restarts` are ignored (ToolIk restarts itself, to check each solution for collisions);
    /// its tolerances are tightened to a hundredth of the target's when those are looser.
    NumericalIkSettings ik;
};

/// One collision-free solution of ToolIk.
struct ToolIkSolution
{
    std::vector<double> q;          ///< joint values (RobotModel::joints() order), within the limits
    int attempt = 0;                ///< the IK run that found it: 0 from the seed, k ≥ 1 from random start k
    double positionError = 0.0;     ///< m
    double orientationError = 0.0;  ///< rad
    /// "the seed", "random start 7": where the run that found it began.
    std::string seedName() const;
};

/// Why ToolIk found no collision-free solution.
enum class ToolIkFailure
{
    None,         ///< solved
    OutOfReach,   ///< farther from the first joint than the chain reaches
    NotReached,   ///< no run converged within the joint limits (limits, orientation or reach)
    InCollision,  ///< runs converged, but every solution collides
};

/// Outcome of ToolIk::solve().
struct ToolIkResult
{
    /// Distinct collision-free solutions, nearest to the seed first (joint-space distance).
    std::vector<ToolIkSolution> solutions;
    ToolIkFailure failure = ToolIkFailure::None;
    std::string message;  ///< why there is none ("only reachable in collision: ..."); empty when solved
    int attempts = 0;     ///< IK runs made
    int converged = 0;    ///< runs that reached the target (colliding ones included)
    int colliding = 0;    ///< converged runs whose solution collides
    /// The first colliding solution and what it hits (InCollision), for reports.
    std::vector<double> collidingSolution;
    CollisionReport collision;
    /// NotReached: the least position (m) and orientation (rad) error any run stopped at.
    double closestPositionError = 0.0;
    double closestOrientationError = 0.0;

    bool ok() const
    {
        return !solutions.empty();
    }
};

/// Numerical inverse kinematics (NumericalIk, damped least squares) with restarts for tool targets of any arm.
/// Run 0 starts from the seed, run k ≥ 1 from a random configuration within the limits drawn from
/// (randomSeed, k), so results are deterministic. A converged run's configuration is kept when it is within the
/// limits, collision-free (self and scene, with the checker's padding) and not within distinctDistance of one
/// kept before. Thread-safe (const methods only).
class ToolIk
{
public:
    /// @p collision checks solutions; null accepts every solution within the limits.
    ToolIk(std::shared_ptr<const RobotModel> robot, std::shared_ptr<const CollisionChecker> collision,
           ToolIkSettings settings = {});

    /// Up to settings().solutions solutions of @p target, starting with @p seed (dof() values), or the reason
    /// there is none.
    ToolIkResult solve(const ToolPoseTarget &target, const std::vector<double> &seed) const;

    /// Run @p attempt alone: its solution when it converges collision-free. @p collision (optional) gets what a
    /// colliding solution hits. For goal regions that find more solutions as planners ask for them.
    std::optional<ToolIkSolution> run(const ToolPoseTarget &target, const std::vector<double> &seed, int attempt,
                                      CollisionReport *collision = nullptr) const;

    /// Joint-space distance of @p a and @p b, continuous joints the short way round.
    double jointDistance(const std::vector<double> &a, const std::vector<double> &b) const;

    const ToolIkSettings &settings() const
    {
        return settings_;
    }
    const RobotModel &robot() const
    {
        return *robot_;
    }

private:
    /// Result of one IK run before the collision check.
    struct RunResult
    {
        bool converged = false;
        std::vector<double> q;
        double positionError = 0.0;
        double orientationError = 0.0;
    };
    RunResult runIk(const ToolPoseTarget &target, const std::vector<double> &seed, int attempt) const;
    std::vector<double> randomStart(int attempt) const;
    /// m: an upper bound of the tool point's distance from the first joint on the tool chain.
    double reach() const;
    void explainFailure(const ToolPoseTarget &target, ToolIkResult &result) const;

    std::shared_ptr<const RobotModel> robot_;
    std::shared_ptr<const CollisionChecker> collision_;
    ToolIkSettings settings_;
};

/// "none", "out of reach", "not reached", "in collision".
const char *toolIkFailureName(ToolIkFailure failure);

}  // namespace pathlab::core
