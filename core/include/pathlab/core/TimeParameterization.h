#pragma once
/// @file
/// Timing a piecewise-linear joint path under per-joint velocity and acceleration limits.
///
/// The geometric path is never changed: q(t) always lies on the polyline through the waypoints. Only the
/// speed along it is chosen. Two profiles are offered (docs/metrics.md gives the formulas):
///
/// - TimingMode::Trapezoidal: the 5250 controller's point-to-point move. The arm stops at every waypoint
///   where the path turns by more than TimingSettings::stopAngle; each stop-to-stop move is one
///   synchronized trapezoidal (or triangular) profile along the path, so every joint starts and ends
///   together and the most limiting joint sets the duration.
/// - TimingMode::Smooth: a TOPP-style velocity profile over the path resampled every
///   TimingSettings::pathStep: forward and backward acceleration-limited passes along arc length, with each
///   joint's velocity and acceleration bound projected onto the path tangent (and the path's discrete
///   curvature). It does not stop at waypoints where the direction changes little; at a sharp polyline
///   corner it slows almost to rest, as any exact follower of that corner must.

#include <cstddef>
#include <vector>

namespace pathlab::core
{

class RobotModel;

/// Per-joint limits, in state order.
struct JointLimits
{
    std::vector<double> velocity;      ///< rad/s (prismatic joints, point robots: m/s); > 0
    std::vector<double> acceleration;  ///< rad/s² (prismatic joints, point robots: m/s²); > 0
    /// Per joint: true for a continuous joint, whose moves between waypoints take the short way round (±π at
    /// most; unwrapJointPath() in JointStateSpace.h). Empty: none is.
    std::vector<bool> continuous{};  // {}: aggregates that set only the limits need not mention it
};

/// The robot's limits: velocity from the URDF `<limit velocity>`, acceleration from JointInfo::acceleration
/// (the `pathlab:acceleration` attribute, else kDefaultAccelerationPerVelocity × velocity). For the 5250:
/// 1.570796 rad/s and 3.141593 rad/s² on base, shoulder, elbow and wrist pitch, 3.141593 rad/s and
/// 6.283185 rad/s² on wrist roll. For point robots (generated URDF): 1 m/s and 2 m/s² per axis.
JointLimits jointLimits(const RobotModel &robot);

/// Which velocity profile timeParameterize() builds.
enum class TimingMode
{
    Trapezoidal,  ///< stop at sharp waypoints; one synchronized trapezoid per stop-to-stop move
    Smooth        ///< TOPP-style forward/backward passes over the resampled path
};

/// How to time a path.
struct TimingSettings
{
    TimingMode mode = TimingMode::Trapezoidal;
    /// s: requested sample period of the returned Trajectory. The actual period is
    /// duration / ceil(duration / dt), so samples are uniform and the last one is exactly at the goal.
    double dt = 0.01;
    /// rad: Trapezoidal only. A waypoint where the path direction (in joint space) turns by more than this
    /// is a stop; smaller turns (collinear insertions, rounding) are passed at speed, with a velocity step of
    /// at most speed × angle. 0.01 rad keeps that step under 1 % of the speed.
    double stopAngle = 0.01;
    /// Path units (rad; point robots m): Smooth only. Longest step of the resampled path on which the
    /// profile is computed; the waypoints themselves are always kept. At a corner that turns the unit
    /// tangent by |Δu| the profile's speed is at most about sqrt(a · pathStep / |Δu|), so a smaller step
    /// slows sharper corners further (an exact corner needs a stop). 0.005 rad is PathLab's arm motion step.
    double pathStep = 0.005;
};

/// A timed path, sampled uniformly in time.
struct Trajectory
{
    std::vector<double> t;                ///< s, from 0 to duration
    std::vector<std::vector<double>> q;   ///< rad (point robots m), one vector per sample
    std::vector<std::vector<double>> qd;  ///< rad/s (m/s)
    /// rad/s² (m/s²). Smooth mode includes the path-curvature term q''·ṡ², spread over the half-steps
    /// around each resampled point as the profile assumed; Trapezoidal mode has none (its only turns are
    /// stops, or passed turns below stopAngle).
    std::vector<std::vector<double>> qdd;
    double duration = 0.0;  ///< s, exact (not rounded to the sample period)
    double dt = 0.0;        ///< s, actual sample period (0 for a path that does not move)
    std::size_t stops = 0;  ///< waypoints other than start and goal where the robot is at rest
};

/// Times @p path (waypoints of limits.velocity.size() values each) under @p limits. Continuous joints
/// (JointLimits::continuous) are unwrapped first; the trajectory's q holds the unwrapped values.
/// Zero-length segments (repeated waypoints) are skipped. A path of one waypoint, or one that does not move,
/// gives a single sample at t = 0 with duration 0.
/// @throws Error for an empty path, waypoints of the wrong size, non-positive or non-finite limits, or
///         non-positive dt, pathStep or a negative stopAngle.
Trajectory timeParameterize(const std::vector<std::vector<double>> &path, const JointLimits &limits,
                            const TimingSettings &settings = {});

/// Duration (s) of a rest-to-rest trapezoidal move over @p distance with peak speed @p velocity and
/// acceleration @p acceleration: d/v + v/a when d ≥ v²/a (it reaches full speed), else 2·sqrt(d/a)
/// (triangular).
double trapezoidDuration(double distance, double velocity, double acceleration);

/// Integrated squared jerk Σ_joints ∫ (d³q/dt³)² dt of a sampled trajectory (rad²/s⁵; point robots m²/s⁵),
/// by finite differences of the sampled accelerations: Σ_j Σ_k (qdd[k+1][j] − qdd[k][j])² / (t[k+1] − t[k]).
/// With @p atRestOutside the robot is taken to be at rest (qdd = 0) one period before the first sample and
/// after the last, so starting and stopping count. Both of PathLab's profiles have acceleration steps, each of
/// which contributes Δa²/dt: compare values computed at the same dt only (docs/metrics.md).
double integratedSquaredJerk(const Trajectory &trajectory, bool atRestOutside = true);

}  // namespace pathlab::core
