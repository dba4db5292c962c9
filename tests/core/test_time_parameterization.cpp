// Time parameterization against hand-computed profiles: trapezoid and triangle durations, joint synchronization,
// stops at corners, the smooth profile's corner speed, jerk of known profiles, and the 5250's limits.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include <Eigen/Core>

#include "pathlab/core/Error.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/TimeParameterization.h"

using namespace pathlab::core;
using Path = std::vector<std::vector<double>>;

namespace
{

JointLimits uniform(std::size_t dof, double v, double a)
{
    return {std::vector<double>(dof, v), std::vector<double>(dof, a)};
}

/// Distance from @p q to the polyline through @p path.
double distanceToPolyline(const std::vector<double> &q, const Path &path)
{
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
        Eigen::VectorXd a = Eigen::Map<const Eigen::VectorXd>(path[i].data(), static_cast<Eigen::Index>(q.size()));
        Eigen::VectorXd b = Eigen::Map<const Eigen::VectorXd>(path[i + 1].data(), static_cast<Eigen::Index>(q.size()));
        Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
        const Eigen::VectorXd ab = b - a;
        const double f = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (a + f * ab - p).norm());
    }
    return best;
}

double peakAbs(const std::vector<std::vector<double>> &rows, std::size_t j)
{
    double m = 0.0;
    for (const auto &r : rows)
        m = std::max(m, std::abs(r[j]));
    return m;
}

}  // namespace

TEST(TimeParameterization, TrapezoidReachingFullSpeed)
{
    // d = 1 rad, v = 1 rad/s, a = 2 rad/s²: d >= v²/a = 0.5, so t = d/v + v/a = 1 + 0.5 = 1.5 s.
    // Accelerate 0.5 s (0.25 rad), cruise 0.5 s (0.5 rad), decelerate 0.5 s (0.25 rad).
    const Trajectory tr = timeParameterize({{0.0}, {1.0}}, uniform(1, 1.0, 2.0));
    EXPECT_NEAR(tr.duration, 1.5, 1e-12);
    EXPECT_DOUBLE_EQ(trapezoidDuration(1.0, 1.0, 2.0), 1.5);
    ASSERT_EQ(tr.t.size(), 151u);  // 1.5 s / 0.01 s = 150 periods
    EXPECT_NEAR(tr.dt, 0.01, 1e-15);
    EXPECT_DOUBLE_EQ(tr.q.back()[0], 1.0);
    EXPECT_NEAR(tr.q[50][0], 0.25, 1e-12);  // t = 0.5: ½·2·0.5² = 0.25
    EXPECT_NEAR(tr.q[75][0], 0.5, 1e-12);   // t = 0.75: 0.25 + 1·0.25 (symmetric midpoint)
    EXPECT_NEAR(tr.qd[75][0], 1.0, 1e-12);
    EXPECT_NEAR(tr.qdd[25][0], 2.0, 1e-12);
    EXPECT_NEAR(tr.qdd[75][0], 0.0, 1e-12);
    EXPECT_NEAR(tr.qdd[125][0], -2.0, 1e-12);
    EXPECT_NEAR(tr.qd.back()[0], 0.0, 1e-12);
    EXPECT_EQ(tr.stops, 0u);
}

TEST(TimeParameterization, TriangleWhenTooShortForFullSpeed)
{
    // d = 0.25 < v²/a = 0.5: triangular, t = 2·sqrt(d/a) = 2·sqrt(0.125) = 0.70711 s; peak speed a·t/2 = 0.70711.
    const Trajectory tr = timeParameterize({{0.0}, {0.25}}, uniform(1, 1.0, 2.0));
    EXPECT_NEAR(tr.duration, 2.0 * std::sqrt(0.125), 1e-12);
    EXPECT_NEAR(trapezoidDuration(0.25, 1.0, 2.0), 0.7071067811865476, 1e-12);
    EXPECT_NEAR(peakAbs(tr.qd, 0), std::sqrt(0.125) * 2.0, 2.0 * tr.dt);  // sampled peak, within a·dt
    EXPECT_LE(peakAbs(tr.qd, 0), std::sqrt(0.5) + 1e-12);
    // 0.70711 / 0.01 → 71 periods of 0.0099593 s.
    EXPECT_EQ(tr.t.size(), 72u);
    EXPECT_NEAR(tr.dt, 2.0 * std::sqrt(0.125) / 71.0, 1e-15);
}

TEST(TimeParameterization, JointsAreSynchronizedAndTheSlowestDominates)
{
    // Δq = (1, 0.2) rad, both joints v = 1, a = 2. Joint 1 alone: 1.5 s (above); joint 2 alone:
    // 0.2 < 0.5 → 2·sqrt(0.1) = 0.632 s. Synchronized: 1.5 s, joint 2 peaks at 0.2 rad/s.
    const Path path{{0.0, 0.0}, {1.0, 0.2}};
    const Trajectory tr = timeParameterize(path, uniform(2, 1.0, 2.0));
    EXPECT_NEAR(tr.duration, 1.5, 1e-12);
    EXPECT_NEAR(peakAbs(tr.qd, 0), 1.0, 1e-12);
    EXPECT_NEAR(peakAbs(tr.qd, 1), 0.2, 1e-12);
    EXPECT_NEAR(peakAbs(tr.qdd, 1), 0.4, 1e-12);
    for (std::size_t k = 0; k < tr.t.size(); ++k)
        EXPECT_NEAR(tr.q[k][1], 0.2 * tr.q[k][0], 1e-12) << "joints stay on the straight segment, t=" << tr.t[k];

    // Joint 2 ten times slower (v = 0.1, a = 0.2): alone 0.2/0.1 + 0.1/0.2 = 2.5 s > 1.5 s; it dominates.
    const Trajectory slow = timeParameterize(path, {{1.0, 0.1}, {2.0, 0.2}});
    EXPECT_NEAR(slow.duration, 2.5, 1e-12);
    EXPECT_NEAR(peakAbs(slow.qd, 1), 0.1, 1e-12);
    EXPECT_NEAR(peakAbs(slow.qd, 0), 0.5, 1e-12);  // joint 1 scaled down to finish together

    // Different joints limiting speed and acceleration (v = (1, 0.1), a = (2, 20)): along the segment
    // σ̇ ≤ min(1/1, 0.1/0.2) = 0.5 /s and σ̈ ≤ min(2/1, 20/0.2) = 2 /s², so over σ ∈ [0, 1]:
    // t = 1/0.5 + 0.5/2 = 2.25 s, above either joint alone (1.5 s; 0.2/0.1 + 0.1/20 = 2.005 s): a shared
    // profile shape is what keeps the path a straight line.
    const Trajectory mixed = timeParameterize(path, {{1.0, 0.1}, {2.0, 20.0}});
    EXPECT_NEAR(mixed.duration, 2.25, 1e-12);
}

TEST(TimeParameterization, StopsAtCornersButNotAtCollinearWaypoints)
{
    // L-shape, legs of 1 rad, v = 1, a = 2: two rest-to-rest moves of 1.5 s = 3 s, one stop.
    const Trajectory corner = timeParameterize({{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}}, uniform(2, 1.0, 2.0));
    EXPECT_NEAR(corner.duration, 3.0, 1e-12);
    EXPECT_EQ(corner.stops, 1u);
    EXPECT_NEAR(corner.qd[150][0], 0.0, 1e-9);  // t = 1.5: at rest on the corner
    EXPECT_NEAR(corner.q[150][0], 1.0, 1e-12);
    EXPECT_NEAR(corner.q[150][1], 0.0, 1e-12);

    // A collinear waypoint, and a repeated one, change nothing: one move of 1 rad, 1.5 s.
    const Trajectory straight =
        timeParameterize({{0.0, 0.0}, {0.5, 0.0}, {0.5, 0.0}, {1.0, 0.0}}, uniform(2, 1.0, 2.0));
    EXPECT_NEAR(straight.duration, 1.5, 1e-12);
    EXPECT_EQ(straight.stops, 0u);

    // A turn of 0.005 rad passes under stopAngle = 0.01; with stopAngle = 0.001 it is a stop.
    const double c = std::cos(0.005), s = std::sin(0.005);
    const Path bend{{0.0, 0.0}, {0.5, 0.0}, {0.5 + 0.5 * c, 0.5 * s}};
    EXPECT_EQ(timeParameterize(bend, uniform(2, 1.0, 2.0)).stops, 0u);
    TimingSettings strict;
    strict.stopAngle = 0.001;
    const Trajectory stopped = timeParameterize(bend, uniform(2, 1.0, 2.0), strict);
    EXPECT_EQ(stopped.stops, 1u);
    // Two rest-to-rest moves over 0.5 rad, each just reaching 1 rad/s (0.5 = v²/a): 0.5/1 + 1/2 = 1 s each,
    // 2 s (the second leg's joint 0 moves cos(0.005) of the way, so it is 6e-6 s quicker).
    EXPECT_NEAR(stopped.duration, 2.0, 1e-5);
}

TEST(TimeParameterization, SmoothStraightLineMatchesTheTrapezoid)
{
    // One straight segment: the forward/backward passes give the same trapezoid, 1.5 s (switch points at
    // s = 0.25 and 0.75 fall on the 0.005 grid, so the discretization is exact).
    TimingSettings smooth;
    smooth.mode = TimingMode::Smooth;
    const Trajectory tr = timeParameterize({{0.0}, {1.0}}, uniform(1, 1.0, 2.0), smooth);
    EXPECT_NEAR(tr.duration, 1.5, 1e-9);
    EXPECT_NEAR(peakAbs(tr.qd, 0), 1.0, 1e-9);
    EXPECT_LE(peakAbs(tr.qdd, 0), 2.0 + 1e-9);
    // A path shorter than one step is still a triangle: 2·sqrt(0.001/2) = 0.044721 s.
    const Trajectory tiny = timeParameterize({{0.0}, {0.001}}, uniform(1, 1.0, 2.0), smooth);
    EXPECT_NEAR(tiny.duration, 2.0 * std::sqrt(0.0005), 1e-12);
}

TEST(TimeParameterization, SmoothCornerSpeedFromTheAccelerationLimit)
{
    // Right-angle corner, legs 1 rad, v = 1, a = 2, pathStep h = 0.005. At the corner the unit tangent turns
    // from (1, 0) to (0, 1) within one step: q'' = (−1, 1)/h. Joint 0 must go from ṡ to 0 and joint 1 from 0
    // to ṡ: |q''_j| ṡ² ≤ a_j → ṡ² ≤ a·h = 0.01, ṡ = 0.1 rad/s, with s̈ = 0 there (the whole budget turns).
    // The step before and after the corner are held at that speed too (s̈ = 0 at the corner), so:
    //   per leg: accelerate to 1 (0.5 s, 0.25 rad), decelerate 1 → 0.1 ((1 − 0.01)/4 = 0.2475 rad, 0.45 s),
    //            cruise the rest (1 − 0.25 − 0.2475 − h = 0.4975 rad, 0.4975 s)  → 1.4475 s
    //   corner zone: 2h at 0.1 rad/s → 0.1 s.                                    total 2.995 s
    TimingSettings smooth;
    smooth.mode = TimingMode::Smooth;
    smooth.dt = 0.001;
    const Path path{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}};
    const Trajectory tr = timeParameterize(path, uniform(2, 1.0, 2.0), smooth);
    EXPECT_NEAR(tr.duration, 2.995, 0.005);
    EXPECT_EQ(tr.stops, 0u);
    // Slowest near the corner (within 0.05 rad of it; away from the start and goal ramps).
    double slowest = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < tr.t.size(); ++k)
        if (std::hypot(tr.q[k][0] - 1.0, tr.q[k][1]) < 0.05)
            slowest = std::min(slowest, std::hypot(tr.qd[k][0], tr.qd[k][1]));
    EXPECT_NEAR(slowest, 0.1, 1e-6);
    // Faster than stopping (3 s) only by a little: an exact corner needs an almost-stop.
    EXPECT_LT(tr.duration, 3.0);
    for (std::size_t k = 0; k < tr.t.size(); ++k)
        EXPECT_LT(distanceToPolyline(tr.q[k], path), 1e-12) << "t=" << tr.t[k];
}

TEST(TimeParameterization, SmoothDoesNotStopOnAGentleCurve)
{
    // 61 waypoints on a quarter circle of radius 1 rad: each turns by (π/2)/60 = 0.026 rad > stopAngle, so
    // Trapezoidal stops 59 times; Smooth keeps moving and is much faster, within the limits, on the polyline.
    Path arc;
    for (int i = 0; i <= 60; ++i)
    {
        const double phi = M_PI / 2.0 * i / 60.0;
        arc.push_back({std::cos(phi), std::sin(phi)});
    }
    const JointLimits limits = uniform(2, 1.0, 2.0);
    const Trajectory stops = timeParameterize(arc, limits);
    EXPECT_EQ(stops.stops, 59u);
    TimingSettings smooth;
    smooth.mode = TimingMode::Smooth;
    const Trajectory tr = timeParameterize(arc, limits, smooth);
    EXPECT_EQ(tr.stops, 0u);
    EXPECT_LT(tr.duration, 0.5 * stops.duration);
    // Lower bound: the arc is π/2 rad long and no joint exceeds 1 rad/s, so ṡ ≤ sqrt(2): t ≥ 1.11 s.
    EXPECT_GT(tr.duration, M_PI / 2.0 / std::sqrt(2.0));
    for (std::size_t k = 0; k < tr.t.size(); ++k)
    {
        EXPECT_LT(distanceToPolyline(tr.q[k], arc), 1e-12);
        for (std::size_t j = 0; j < 2; ++j)
        {
            EXPECT_LE(std::abs(tr.qd[k][j]), 1.0 + 1e-9);
            EXPECT_LE(std::abs(tr.qdd[k][j]), 2.0 + 1e-9);
        }
    }
    EXPECT_DOUBLE_EQ(tr.q.back()[0], arc.back()[0]);
    EXPECT_DOUBLE_EQ(tr.q.back()[1], arc.back()[1]);
}

TEST(TimeParameterization, GeometricPathIsUnchanged)
{
    const Path path{{0.0, 0.0, 0.0}, {0.3, -0.2, 0.1}, {0.35, 0.4, 0.1}, {-0.1, 0.5, 0.6}, {0.0, 0.0, 0.0}};
    const JointLimits limits{{1.0, 0.5, 2.0}, {2.0, 3.0, 1.0}};
    for (TimingMode mode : {TimingMode::Trapezoidal, TimingMode::Smooth})
    {
        TimingSettings settings;
        settings.mode = mode;
        const Trajectory tr = timeParameterize(path, limits, settings);
        for (std::size_t k = 0; k < tr.t.size(); ++k)
        {
            EXPECT_LT(distanceToPolyline(tr.q[k], path), 1e-12);
            for (std::size_t j = 0; j < 3; ++j)
                EXPECT_LE(std::abs(tr.qd[k][j]), limits.velocity[j] * (1 + 1e-9));
            for (std::size_t j = 0; j < 3; ++j)
                EXPECT_LE(std::abs(tr.qdd[k][j]), limits.acceleration[j] * (1 + 1e-9));
        }
        EXPECT_EQ(tr.q.front(), path.front());
        EXPECT_EQ(tr.q.back(), path.back());
    }
}

TEST(TimeParameterization, LimitsHoldOnRandomPaths)
{
    // N = 300 random paths (fixed seed): 1-6 joints, 2-16 waypoints in [-1, 1], limits in [0.2, 3], with
    // reversals, repeated waypoints and single-axis moves mixed in. Bound: every sample within 1e-4 of
    // every limit (measured worst: 1.1e-5, from the smooth passes' discretization), ends exactly at the goal.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> coord(-1.0, 1.0), limit(0.2, 3.0);
    for (int trial = 0; trial < 300; ++trial)
    {
        const std::size_t dof = 1 + trial % 6;
        const int waypoints = 2 + (trial / 6) % 15;
        Path path;
        for (int i = 0; i < waypoints; ++i)
        {
            std::vector<double> q(dof);
            for (double &x : q)
                x = coord(rng);
            if (i > 1 && trial % 7 == 0)
                q = path[i - 2];  // straight back
            if (i > 0 && trial % 11 == 0)
                q = path[i - 1];  // repeated
            if (i > 0 && trial % 5 == 0)
                for (std::size_t j = 1; j < dof; ++j)
                    q[j] = path[i - 1][j];  // only joint 0 moves
            path.push_back(q);
        }
        JointLimits limits;
        for (std::size_t j = 0; j < dof; ++j)
        {
            limits.velocity.push_back(limit(rng));
            limits.acceleration.push_back(limit(rng));
        }
        for (TimingMode mode : {TimingMode::Trapezoidal, TimingMode::Smooth})
        {
            TimingSettings settings;
            settings.mode = mode;
            settings.pathStep = trial % 3 == 0 ? 0.05 : 0.005;
            const Trajectory tr = timeParameterize(path, limits, settings);
            ASSERT_TRUE(std::isfinite(tr.duration)) << "trial " << trial;
            EXPECT_EQ(tr.q.back(), path.back()) << "trial " << trial;
            for (std::size_t k = 0; k < tr.t.size(); ++k)
                for (std::size_t j = 0; j < dof; ++j)
                {
                    ASSERT_LE(std::abs(tr.qd[k][j]), limits.velocity[j] * (1 + 1e-4)) << "trial " << trial;
                    ASSERT_LE(std::abs(tr.qdd[k][j]), limits.acceleration[j] * (1 + 1e-4)) << "trial " << trial;
                }
        }
    }
}

TEST(TimeParameterization, JerkOfKnownProfiles)
{
    // Trapezoid d = 1, v = 1, a = 2 at dt = 0.01 from rest to rest: the acceleration steps 0 → 2 → 0 → −2 → 0,
    // four steps of 2: Σ Δa²/dt = 4·4/0.01 = 1600 rad²/s⁵.
    const Trajectory trap = timeParameterize({{0.0}, {1.0}}, uniform(1, 1.0, 2.0));
    EXPECT_NEAR(integratedSquaredJerk(trap), 1600.0, 1e-6);
    // Without the rests outside: the first and last steps are not seen: 2·4/0.01 = 800.
    EXPECT_NEAR(integratedSquaredJerk(trap, false), 800.0, 1e-6);
    // Triangle d = 0.25: steps 0 → 2 → −2 → 0: (4 + 16 + 4)/dt.
    const Trajectory tri = timeParameterize({{0.0}, {0.25}}, uniform(1, 1.0, 2.0));
    EXPECT_NEAR(integratedSquaredJerk(tri), 24.0 / tri.dt, 1e-6);

    // A smooth profile: q = t³ on [0, 1] → jerk 6, ∫ 36 dt = 36 (finite differences of qdd = 6t are exact).
    Trajectory cubic;
    const int n = 100;
    cubic.dt = 1.0 / n;
    cubic.duration = 1.0;
    for (int k = 0; k <= n; ++k)
    {
        const double t = k * cubic.dt;
        cubic.t.push_back(t);
        cubic.q.push_back({t * t * t});
        cubic.qd.push_back({3 * t * t});
        cubic.qdd.push_back({6 * t});
    }
    EXPECT_NEAR(integratedSquaredJerk(cubic, false), 36.0, 1e-9);
    // Two joints add: the same cubic on both → 72.
    for (auto *rows : {&cubic.q, &cubic.qd, &cubic.qdd})
        for (auto &r : *rows)
            r.push_back(r[0]);
    EXPECT_NEAR(integratedSquaredJerk(cubic, false), 72.0, 1e-9);
}

TEST(TimeParameterization, LimitsComeFromTheRobotModel)
{
    const auto urdf = std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes/robots/labvolt5250/labvolt5250.urdf";
    const RobotModel arm = RobotModel::loadUrdfFile(urdf, "tcp");
    const JointLimits limits = jointLimits(arm);
    ASSERT_EQ(limits.velocity.size(), arm.dof());
    for (std::size_t j = 0; j < arm.dof(); ++j)
    {
        EXPECT_DOUBLE_EQ(limits.velocity[j], arm.joints()[j].velocity);
        EXPECT_DOUBLE_EQ(limits.acceleration[j], arm.joints()[j].acceleration);
    }
    // Base: 90 °/s and 180 °/s² in the URDF.
    EXPECT_NEAR(limits.velocity[0], 1.570796, 1e-9);
    EXPECT_NEAR(limits.acceleration[0], 3.141593, 1e-9);

    // Point robots: velocity 1 m/s in the generated URDF; acceleration by the default 2 × velocity = 2 m/s².
    const RobotModel point = RobotModel::loadUrdfString(
        pointRobotUrdf(2, Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0), 0.0), "point", "point.urdf");
    const JointLimits pl = jointLimits(point);
    ASSERT_EQ(pl.velocity.size(), 2u);
    EXPECT_DOUBLE_EQ(pl.velocity[0], 1.0);
    EXPECT_DOUBLE_EQ(pl.acceleration[0], kDefaultAccelerationPerVelocity * 1.0);
    EXPECT_DOUBLE_EQ(pl.acceleration[1], 2.0);

    // The base alone through 1 rad: 1 ≥ v²/a = 0.785, so t = 1/1.570796 + 1.570796/3.141593 = 1.13662 s.
    std::vector<double> q0(arm.dof(), 0.0), q1(arm.dof(), 0.0);
    q1[0] = 1.0;
    EXPECT_NEAR(timeParameterize({q0, q1}, limits).duration, 1.0 / 1.570796 + 1.570796 / 3.141593, 1e-9);
}

TEST(TimeParameterization, DegenerateAndInvalidInput)
{
    const Trajectory still = timeParameterize({{0.3, 0.4}}, uniform(2, 1.0, 2.0));
    EXPECT_EQ(still.duration, 0.0);
    ASSERT_EQ(still.t.size(), 1u);
    EXPECT_EQ(still.q[0], (std::vector<double>{0.3, 0.4}));
    EXPECT_EQ(integratedSquaredJerk(still), 0.0);
    EXPECT_EQ(timeParameterize({{0.3, 0.4}, {0.3, 0.4}}, uniform(2, 1.0, 2.0)).duration, 0.0);

    EXPECT_THROW(timeParameterize({}, uniform(2, 1.0, 2.0)), Error);
    EXPECT_THROW(timeParameterize({{0.0, 0.0}, {1.0}}, uniform(2, 1.0, 2.0)), Error);
    EXPECT_THROW(timeParameterize({{0.0, 0.0}, {1.0, 1.0}}, {{1.0, 0.0}, {2.0, 2.0}}), Error);
    EXPECT_THROW(timeParameterize({{0.0, 0.0}, {1.0, 1.0}}, {{1.0, 1.0}, {2.0}}), Error);
    TimingSettings bad;
    bad.dt = 0.0;
    EXPECT_THROW(timeParameterize({{0.0}, {1.0}}, uniform(1, 1.0, 2.0), bad), Error);
    try
    {
        timeParameterize({{0.0}, {1.0}}, {{0.0}, {2.0}});
        FAIL() << "expected an Error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("velocity limit"), std::string::npos) << e.what();
    }
}
