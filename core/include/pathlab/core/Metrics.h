#pragma once
/// @file
/// Path-quality, timing and cost metrics of one planned path, as `pathlab compare` reports them per run.
/// Every metric's unit and formula is in docs/metrics.md.
///
/// Arms: the joint path is in rad and the tool path is the tool point (m) of the joint path densified at the
/// problem's motion step. Point robots: the joint path is the positions (m), and the tool path the same points.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/TimeParameterization.h"

namespace pathlab::core
{

/// What computeMetrics() measures and how.
struct MetricsSettings
{
    /// States of the equal-arc-length resampling OMPL's smoothness is computed on (≥ 3), so that paths with few
    /// and many waypoints are compared on the same footing. 0: OMPL's smoothness of the path as given.
    int smoothnessSamples = 101;
    /// m: step of the equal-arc-length resampling of the tool path for curvature. It is the smoothing scale:
    /// a curve of radius R ≫ spacing reads 1/R, a polyline corner turning by θ reads up to 2·sin(θ/2)/spacing.
    double curvatureSpacing = 0.005;
    /// The motion-resolution multiple for the independent collision re-check (recheckPath()).
    int recheckSubdivisions = 10;
    bool recheck = true;    ///< run the independent re-check
    bool clearance = true;  ///< FCL distance at every densified state (the costliest metric)
    /// Profile for traversalTime and integratedSquaredJerk; the per-mode fields (…Trapezoidal, …Smooth) use the
    /// same settings with their own mode.
    TimingSettings timing;
};

/// Memory of this process from /proc/self/status, in MiB (1 MiB = 1024 kB as the file counts them).
struct MemoryUsage
{
    double rssMiB = 0.0;      ///< VmRSS: resident now
    double peakRssMiB = 0.0;  ///< VmHWM: the process's peak resident size so far
};

/// Reads VmRSS and VmHWM; zeros where /proc is unavailable.
MemoryUsage currentMemoryUsage();

/// Metrics of one path. Geometric and timing fields are NaN when there is no path (an unsolved run);
/// the pass-through fields are still filled.
struct PathMetrics
{
    static constexpr double kUnmeasured = std::numeric_limits<double>::quiet_NaN();

    std::size_t waypoints = 0;
    /// rad (point robots: m): Σ ‖q_{i+1} − q_i‖, equal to OMPL's PathGeometric::length().
    double jointPathLength = kUnmeasured;
    /// mm: polyline through the tool points of the path densified at the motion step.
    double toolPathLengthMm = kUnmeasured;
    /// OMPL's PathGeometric::smoothness() of the path resampled at MetricsSettings::smoothnessSamples states of
    /// equal joint-space arc length (rad⁻²; point robots m⁻²). 0 for a straight path; lower is smoother.
    double smoothness = kUnmeasured;
    /// 1/m: largest circumscribed-circle curvature of consecutive tool points, resampled every curvatureSpacing.
    double peakCurvature = kUnmeasured;
    /// rad²/s⁵ (point robots m²/s⁵): Σ_joints ∫ jerk² dt of the trajectory timed with MetricsSettings::timing,
    /// sampled at its dt (integratedSquaredJerk()).
    double integratedSquaredJerk = kUnmeasured;
    double integratedSquaredJerkTrapezoidal = kUnmeasured;  ///< rad²/s⁵, TimingMode::Trapezoidal
    double integratedSquaredJerkSmooth = kUnmeasured;       ///< rad²/s⁵, TimingMode::Smooth
    /// mm: least FCL distance robot–obstacles over the densified states; 0 when a state collides, +inf
    /// without obstacles.
    double minClearanceMm = kUnmeasured;
    std::string clearanceLink;      ///< robot link of the closest pair
    std::string clearanceObstacle;  ///< obstacle of the closest pair
    /// s: duration with MetricsSettings::timing (by default Trapezoidal: the 5250's point-to-point moves).
    double traversalTime = kUnmeasured;
    double traversalTimeTrapezoidal = kUnmeasured;  ///< s, TimingMode::Trapezoidal
    double traversalTimeSmooth = kUnmeasured;       ///< s, TimingMode::Smooth
    std::size_t stops = 0;                          ///< interior rests of the traversalTime trajectory
    /// Independent collision re-check at recheckSubdivisions × the motion resolution (recheckPath()).
    bool recheckValid = false;
    std::string recheckMessage;  ///< what failed where; empty when valid (or not run)
    // Pass-through from the plan (zero when computed from a bare path).
    double planningTime = 0.0;          ///< s, PlanResult::planningTime
    std::uint64_t collisionChecks = 0;  ///< PlanResult::collisionChecks (state validity checks in solve())
    MemoryUsage memory;                 ///< at the time the metrics were computed
};

/// Measures @p jointPath (rad per joint, or point coordinates in m) in @p problem.
/// @throws Error when a waypoint has the wrong number of values or the robot's limits cannot time the path.
PathMetrics computeMetrics(const PlanningProblem &problem, const std::vector<std::vector<double>> &jointPath,
                           const MetricsSettings &settings = {});

/// computeMetrics() of a plan's path (an unsolved plan gives NaN geometry), passing planning time and collision
/// checks through. The re-check is run again here rather than taken from the plan, so that it is independent
/// of how the plan was made. (A separate name: PlanResult is an aggregate, so an overload would make
/// computeMetrics(problem, {{...}, {...}}) ambiguous.)
PathMetrics computePlanMetrics(const PlanningProblem &problem, const PlanResult &result,
                               const MetricsSettings &settings = {});

// Building blocks, public so that reports, charts and tests use the same definitions.

/// Σ ‖p_{i+1} − p_i‖ (Euclidean, in the path's units).
double polylineLength(const std::vector<std::vector<double>> &path);
double polylineLength(const std::vector<Eigen::Vector3d> &points);

/// The path with every segment split into ceil(length / maxStep) equal steps (waypoints kept).
std::vector<std::vector<double>> densify(const std::vector<std::vector<double>> &path, double maxStep);

/// @p count points at equal arc length along the polyline through @p path (first and last included;
/// count ≥ 2). A path of zero length gives @p count copies of its first point.
std::vector<std::vector<double>> resampleByArcLength(const std::vector<std::vector<double>> &path, std::size_t count);
std::vector<Eigen::Vector3d> resampleByArcLength(const std::vector<Eigen::Vector3d> &points, std::size_t count);

/// An OMPL path of @p path's states in @p si (a RealVectorStateSpace of the waypoints' size).
ompl::geometric::PathGeometric toOmplPath(const ompl::base::SpaceInformationPtr &si,
                                          const std::vector<std::vector<double>> &path);

/// OMPL's PathGeometric::smoothness() of @p path resampled at @p samples equal-arc-length states
/// (0: of @p path as given).
double resampledSmoothness(const ompl::base::SpaceInformationPtr &si, const std::vector<std::vector<double>> &path,
                           std::size_t samples);

/// Curvature (1/length) of the circle through three points: 2‖a × b‖ / (‖a‖ ‖b‖ ‖a + b‖) with a = p1 − p0,
/// b = p2 − p1; 0 for collinear points going on, 2/‖a‖ for a reversal (p2 = p0).
double circumscribedCurvature(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, const Eigen::Vector3d &p2);

/// Largest circumscribedCurvature() of consecutive triples of @p points after resampling them at equal arc
/// length with a step as close to @p spacing as divides the length (at least 2 steps). 0 for fewer than 2
/// points or a zero-length polyline.
double peakCurvature(const std::vector<Eigen::Vector3d> &points, double spacing);

}  // namespace pathlab::core
