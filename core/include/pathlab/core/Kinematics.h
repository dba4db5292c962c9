#pragma once
/// @file
/// Inverse kinematics: closed form for the Lab-Volt 5250 (every branch, with reasons when there is none),
/// and damped least squares for any URDF arm.

#include <array>
#include <cmath>
#include <cstddef>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core
{

/// Why an inverse-kinematics request has no solution.
enum class IkFailure
{
    None,                   ///< solved
    OutOfReach,             ///< the wrist centre is farther from (or nearer to) the shoulder than the links allow
    JointLimit,             ///< geometrically reachable, but every branch puts some joint outside its limits
    OrientationUnreachable  ///< the requested orientation needs a sixth axis (approach out of the arm's plane)
};

/// "none", "out of reach", "joint limit", "orientation unreachable".
const char *ikFailureName(IkFailure failure);

/// Closed-form kinematics of the Lab-Volt 5250 (labvolt5250.md §4), with its dimensions read from a
/// RobotModel.
///
/// @par Conventions
/// The constructor checks that the model is 5250-shaped: along the root-to-tool chain exactly five
/// revolute joints; the first about the vertical axis through the root origin; the next three parallel,
/// horizontal and with no offset out of the arm's vertical plane; the fifth along the tool axis, which
/// passes through the pitch axis and the tool point. From the zero pose it reads
/// d1 (shoulder height), a1 (radial shoulder offset), a2 (shoulder-elbow), a3 (elbow-pitch) and d5 (pitch
/// axis to tool point), plus the zero-pose angles and the sign of each axis, so nothing is hard-coded.
///
/// A target is a tool point, a tool pitch and a roll:
/// - **pitch** ψ: elevation of the tool axis above the horizontal (rad, −π/2 = gripper pointing down),
///   measured in the vertical plane through the base axis and the target, positive when the tool axis
///   points away from the base axis and up. It therefore means the same world direction on every branch.
/// - **roll**: the wrist-roll joint value of the front-reach branch; the back-reach branches get the
///   roll (roll + π) that gives the same tool orientation, so every returned branch reaches the same pose.
///
/// Branches: front reach (base towards the target) and back reach (base turned by π, arm over the top),
/// each with elbow up and elbow down (elbow above or below the shoulder-to-wrist line): up to four. A
/// revolute joint value outside its limits is shifted by ±2π when that brings it inside.
///
/// Thread-safe (const methods only); solve() allocates nothing on success.
class LabVolt5250Kinematics
{
public:
    static constexpr std::size_t kJoints = 5;
    static constexpr std::size_t kMaxSolutions = 4;
    /// Joint values (rad) in chain order: base, shoulder, elbow, wrist pitch, wrist roll.
    using Joints = std::array<double, kJoints>;

    /// Tool point (m, root frame), pitch and roll (rad); see the class documentation.
    struct Target
    {
        Eigen::Vector3d position = Eigen::Vector3d::Zero();
        double pitch = -M_PI / 2;
        double roll = 0.0;
    };

    /// One inverse-kinematics branch.
    struct Solution
    {
        Joints q{};
        double pitch = 0.0;      ///< the tool pitch of this solution (target convention)
        bool backReach = false;  ///< base turned away from the target, arm reaching over the top
        bool elbowUp = false;    ///< elbow above the shoulder-to-wrist line
    };

    /// Up to kMaxSolutions branches, or the reason there are none. A fixed-size array: no allocation.
    struct Result
    {
        std::array<Solution, kMaxSolutions> solutions{};
        std::size_t count = 0;
        IkFailure failure = IkFailure::None;
        std::string message;  ///< why there is no solution (empty on success)

        bool ok() const
        {
            return count > 0;
        }
        std::size_t size() const
        {
            return count;
        }
        bool empty() const
        {
            return count == 0;
        }
        const Solution &operator[](std::size_t i) const
        {
            return solutions[i];
        }
        const Solution *begin() const
        {
            return solutions.data();
        }
        const Solution *end() const
        {
            return solutions.data() + count;
        }
    };

    /// Options of position-only inverse kinematics (the pitch is searched).
    struct PositionOptions
    {
        /// Without a seed: solutions are ordered by |pitch − preferredPitch| (default: gripper down).
        double preferredPitch = -M_PI / 2;
        /// Optional kJoints values (chain order). With a seed, solutions are ordered by joint-space
        /// distance to it (joints 1–4; the roll, which does not move the tool point, is copied from it).
        const double *seed = nullptr;
        double roll = 0.0;             ///< wrist roll of every solution when there is no seed
        int samples = 120;             ///< coarse pitch sweep over [−π, π): 3° steps
        double pitchTolerance = 1e-6;  ///< rad, end of the per-branch refinement
        /// true: the best solution of every branch (coarse sweep, then each branch refined).
        /// false: only the best one. Without a seed: the preferred pitch when it has a solution. With a
        /// seed: Newton steps on the pitch from the seed's own pitch (probing up to ±0.2 rad when that
        /// pitch just misses), kept when the answer is within 0.3 rad of the seed; otherwise, and when
        /// nothing is found, the full search. The planners' fast path: along a path it costs about a dozen
        /// closed-form solves and keeps the seed's branch.
        bool allBranches = true;
    };

    /// Dimensions and conventions read from the model.
    struct Parameters
    {
        double d1 = 0.0;                                  ///< m, shoulder axis height above the root origin
        double a1 = 0.0;                                  ///< m, shoulder axis distance from the base axis (radial)
        double a2 = 0.0;                                  ///< m, shoulder axis to elbow axis
        double a3 = 0.0;                                  ///< m, elbow axis to wrist-pitch axis
        double d5 = 0.0;                                  ///< m, wrist-pitch axis to tool point, along the tool axis
        double baseZero = 0.0;                            ///< rad, azimuth of the arm's plane at q = 0
        double shoulderZero = 0.0;                        ///< rad, upper-arm elevation at q = 0
        double elbowZero = 0.0;                           ///< rad, forearm elevation at q = 0
        double pitchZero = 0.0;                           ///< rad, tool-axis elevation at q = 0
        std::array<double, kJoints> sign{1, 1, 1, 1, 1};  ///< +1 when a positive joint value turns the
                                                          ///< arm up (joints 2–4) or counter-clockwise (1)
    };

    /// @throws Error naming the model's file and the offending joint when the model is not 5250-shaped.
    explicit LabVolt5250Kinematics(const RobotModel &model);

    /// Every branch reaching @p target within the joint limits, or the reason there is none.
    Result solve(const Target &target) const;

    /// Every branch reaching the tool pose @p pose (root frame). The tool axis must lie in the vertical
    /// plane through the base axis and the tool point (within @p orientationTolerance rad), otherwise
    /// IkFailure::OrientationUnreachable; pitch and roll then follow from the pose.
    Result solve(const Eigen::Isometry3d &pose, double orientationTolerance = 1e-6) const;

    /// Position-only: searches the pitch (coarse sweep, then per-branch refinement) and returns the best
    /// solution of each branch, best first (see PositionOptions for the ordering).
    Result solvePosition(const Eigen::Vector3d &position, const PositionOptions &options) const;
    /// solvePosition() with default options: gripper down preferred, no seed.
    Result solvePosition(const Eigen::Vector3d &position) const;

    /// Index of the solution nearest to @p seed (squared joint distance over all five joints), or -1.
    static int nearest(const Result &result, const Joints &seed);
    static int nearest(const Result &result, const double *seed);

    /// Closed-form forward kinematics as a target (tool point, pitch, roll). solve(target(q)) contains q.
    Target target(const Joints &q) const;
    /// Closed-form forward kinematics: the tool pose (equal to RobotModel::toolPose()).
    Eigen::Isometry3d toolPose(const Joints &q) const;

    const Parameters &parameters() const
    {
        return p_;
    }
    /// For each chain joint, its index in RobotModel::joints() (the OMPL state's order).
    const std::array<int, kJoints> &jointIndices() const
    {
        return jointIndex_;
    }
    const Joints &lowerLimits() const
    {
        return lower_;
    }
    const Joints &upperLimits() const
    {
        return upper_;
    }
    /// Chain-order values from a full RobotModel configuration, and back (other joints untouched).
    Joints fromModel(const double *q) const;
    void toModel(const Joints &joints, double *q) const;

private:
    /// Why one branch failed: the first joint found outside its limits (or none).
    struct LimitMiss
    {
        int joint = -1;
        double value = 0.0;
        double pitch = 0.0;
    };
    /// Failure bookkeeping across branches and pitch samples (cheap; the message is built only at the end).
    struct Diagnosis
    {
        bool reachable = false;  ///< some branch put the wrist centre within the links' reach
        LimitMiss limit;
        double wristDistance = 0.0;
        double pitch = 0.0;
    };

    /// Joints 1–4 for every branch at one pitch; roll left to the caller. @p azimuth is the direction of
    /// the target seen from the base axis.
    Result solveAt(double azimuth, const Target &target) const;
    /// @p branches: bit (back ? 2 : 0) + (elbowUp ? 0 : 1) set for each branch wanted.
    std::size_t solveArm(double azimuth, double radius, double z, double pitch, Solution *out, Diagnosis &diagnosis,
                         unsigned branches = 0xFu) const;
    /// Wraps a value into the joint's limits when a 2π shift does it; false when nothing does.
    bool fitLimits(std::size_t joint, double &value) const;
    void fail(Result &result, const Diagnosis &diagnosis, const Eigen::Vector3d &position) const;
    void setRoll(Solution &solution, double frontRoll) const;

    Parameters p_;
    std::array<int, kJoints> jointIndex_{};
    Joints lower_{};
    Joints upper_{};
    std::array<bool, kJoints> continuous_{};
    std::array<std::string, kJoints> names_;
    Eigen::Vector3d lateral_ = Eigen::Vector3d::UnitY();         ///< w: joint 2–4 axis at q = 0 (world)
    Eigen::Vector3d toolAxis_ = Eigen::Vector3d::UnitX();        ///< u0: roll axis at q = 0 (world)
    Eigen::Matrix3d toolZero_ = Eigen::Matrix3d::Identity();     ///< tool link rotation at q = 0
    Eigen::Vector3d toolAxisInTool_ = Eigen::Vector3d::UnitX();  ///< u0 in the tool frame
    Eigen::Vector3d lateralInTool_ = Eigen::Vector3d::UnitY();   ///< w in the tool frame
};

/// Settings of NumericalIk (damped least squares / Levenberg–Marquardt).
struct NumericalIkSettings
{
    int maxIterations = 200;             ///< per attempt
    double positionTolerance = 1e-6;     ///< m
    double orientationTolerance = 1e-6;  ///< rad (pose targets)
    double initialDamping = 1e-2;        ///< λ of (JJᵀ + λ²I); adapted every iteration
    double maxStep = 0.25;               ///< rad (or m): largest joint change per iteration
    double orientationWeight = 0.2;      ///< m per rad: scales rotation error against position error
    int restarts = 20;                   ///< extra attempts from random in-limit configurations, each ended
                                         ///< early when 25 iterations fail to halve the error
    unsigned int randomSeed = 1;         ///< restarts are deterministic for a given seed
};

/// Outcome of NumericalIk.
struct NumericalIkResult
{
    bool converged = false;
    Eigen::VectorXd q;              ///< best configuration found (within limits)
    double positionError = 0.0;     ///< m, |target − tool point|
    double orientationError = 0.0;  ///< rad (0 for position-only targets)
    int iterations = 0;             ///< total over all attempts
    int attempts = 0;
};

/// General damped-least-squares IK for any RobotModel, using the analytic Jacobian of the tool chain
/// (joint axes and positions from forward kinematics). Joint values are clamped to the limits after
/// every step; continuous joints are wrapped to [−π, π]. Thread-safe (const methods only).
class NumericalIk
{
public:
    explicit NumericalIk(std::shared_ptr<const RobotModel> model, NumericalIkSettings settings = {});

    /// Tool point to @p target (m, root frame), starting from @p start (dof() values).
    NumericalIkResult solvePosition(const Eigen::Vector3d &target, const Eigen::VectorXd &start) const;
    /// Tool pose to @p target, starting from @p start.
    NumericalIkResult solvePose(const Eigen::Isometry3d &target, const Eigen::VectorXd &start) const;

    /// Geometric Jacobian of the tool point at @p q: rows 0–2 linear velocity, 3–5 angular velocity
    /// (root frame), one column per joint of RobotModel::joints() (zero for joints off the tool chain).
    Eigen::Matrix<double, 6, Eigen::Dynamic> jacobian(const Eigen::VectorXd &q) const;

    const NumericalIkSettings &settings() const
    {
        return settings_;
    }
    const RobotModel &model() const
    {
        return *model_;
    }

private:
    NumericalIkResult solve(const Eigen::Isometry3d &target, bool withOrientation, const Eigen::VectorXd &start) const;

    std::shared_ptr<const RobotModel> model_;
    NumericalIkSettings settings_;
};

}  // namespace pathlab::core
