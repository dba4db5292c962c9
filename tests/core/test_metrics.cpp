// Path metrics against hand-computed answers: lengths, OMPL smoothness on resampled paths, curvature,
// clearance, traversal time, jerk, re-check and pass-through fields. Most cases use a point robot in the unit
// square (built in code) so every number can be worked out on paper; the 5250 checks joint and tool lengths.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Metrics.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/Scene.h"

using namespace pathlab::core;
using Path = std::vector<std::vector<double>>;

namespace
{

/// A planar point robot of @p radius in [0, 1]² (metres); with @p ball, a sphere of radius 0.1 m at (0.5, 0.5).
/// Motion step: 0.25 % of the diagonal, 0.0025·√2 = 0.0035355 m.
PlanningProblem unitSquare(double radius = 0.0, bool ball = true)
{
    Scene scene;
    scene.name = "unit_square";
    scene.sourceName = "unit_square (test)";
    scene.robot.model = PointRobot{2, radius};
    scene.bounds = WorkspaceBounds{Eigen::Vector3d::Zero(), Eigen::Vector3d(1, 1, 0), {}};
    if (ball)
    {
        SceneObstacle o;
        o.name = "ball";
        o.geometry = SphereShape{0.1};
        o.position = {0.5, 0.5, 0.0};
        scene.obstacles.push_back(o);
    }
    scene.start = SceneTarget{PointTarget{{0.1, 0.2, 0.0}}, {}};
    scene.goal = SceneTarget{PointTarget{{0.9, 0.2, 0.0}}, {}};
    return PlanningProblem::fromScene(scene);
}

PlanningProblem arm()
{
    return PlanningProblem::load(std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes/paper/bezier_case1.yaml");
}

/// The L-shaped corner used for smoothness: (0.25, 0.25) → (0.75, 0.25) → (0.75, 0.75), legs 0.5 m.
const Path kCorner{{0.25, 0.25}, {0.75, 0.25}, {0.75, 0.75}};

/// kCorner with collinear waypoints inserted: 150 points on each leg (300 waypoints in all).
Path denseCorner()
{
    Path p;
    for (int i = 0; i < 150; ++i)
        p.push_back({0.25 + 0.5 * i / 150.0, 0.25});
    for (int i = 0; i < 150; ++i)
        p.push_back({0.75, 0.25 + 0.5 * i / 149.0});
    return p;
}

}  // namespace

TEST(Metrics, AgreeWithThePlanResultOnAPlannedPath)
{
    // A real plan: the metrics' joint length and tool length are the plan's own (same definitions), the path
    // passes the re-check, and clearance is positive. First in the file so the seed is set before OMPL's
    // first random number.
    ompl::RNG::setSeed(3);
    const PlanningProblem p = unitSquare(0.0);
    PlanRequest request;
    request.timeLimit = 2.0;
    const PlanResult r = plan(p, request);
    ASSERT_TRUE(r.solved) << r.status;
    const PathMetrics m = computePlanMetrics(p, r);
    EXPECT_NEAR(m.jointPathLength, r.length, 1e-9);
    EXPECT_NEAR(m.toolPathLengthMm, r.toolPathLength * 1000.0, 1e-6);
    EXPECT_TRUE(m.recheckValid) << m.recheckMessage;
    EXPECT_GT(m.minClearanceMm, 0.0);
    EXPECT_GT(m.traversalTime, 0.0);
    EXPECT_GT(m.collisionChecks, 0u);
    EXPECT_EQ(m.planningTime, r.planningTime);
}

TEST(Metrics, LengthsOfAnLShapedPointPath)
{
    // Legs 0.3 m along x and 0.4 m along y: joint (= position) length 0.7 m, tool path 700 mm.
    const PlanningProblem p = unitSquare(0.0, false);
    const Path path{{0.1, 0.2}, {0.4, 0.2}, {0.4, 0.6}};
    const PathMetrics m = computeMetrics(p, path);
    EXPECT_EQ(m.waypoints, 3u);
    EXPECT_NEAR(m.jointPathLength, 0.7, 1e-12);
    EXPECT_NEAR(m.toolPathLengthMm, 700.0, 1e-9);
    // The same number as OMPL's PathGeometric::length() in the problem's RealVectorStateSpace.
    EXPECT_NEAR(m.jointPathLength, toOmplPath(p.spaceInformation(), path).length(), 1e-15);
}

TEST(Metrics, JointAndToolLengthsOfTheArm)
{
    const PlanningProblem p = arm();
    ASSERT_EQ(p.robot().dof(), 5u);
    const std::vector<double> q0 = p.start();
    std::vector<double> q1 = q0, q2;
    q1[0] += 0.3;  // base
    q2 = q1;
    q2[1] += 0.4;  // shoulder
    // Joint path: 0.3 + 0.4 = 0.7 rad, as OMPL measures it.
    const PathMetrics l = computeMetrics(p, {q0, q1, q2});
    EXPECT_NEAR(l.jointPathLength, 0.7, 1e-12);
    EXPECT_NEAR(l.jointPathLength, toOmplPath(p.spaceInformation(), {q0, q1, q2}).length(), 1e-12);

    // Base rotation alone: the tool moves on a horizontal circle about the base axis. Its radius from the chord
    // c between the end points, r = c / (2 sin(θ/2)), gives the arc r·θ. The tool polyline (60 steps of
    // 0.005 rad) is shorter than the arc by θ²/(24·60²) ≈ 1e-6 relative.
    const Eigen::Vector3d t0 = p.toolPoint(q0.data()), t1 = p.toolPoint(q1.data());
    EXPECT_NEAR(t0.z(), t1.z(), 1e-12);
    const double r = (t1 - t0).norm() / (2.0 * std::sin(0.15));
    const PathMetrics b = computeMetrics(p, {q0, q1});
    EXPECT_NEAR(b.toolPathLengthMm, r * 0.3 * 1000.0, r * 0.3 * 1000.0 * 2e-6);
    // Curvature of that circle: 1/r (tool points every spacing/32 on the circle: within 0.2 %).
    EXPECT_NEAR(b.peakCurvature, 1.0 / r, 2e-3 / r);
}

TEST(Metrics, OmplSmoothnessByHand)
{
    const PlanningProblem p = unitSquare(0.0, false);
    const auto &si = p.spaceInformation();
    // Straight line: every triangle is flat, smoothness 0 (as given and resampled).
    const Path line{{0.1, 0.1}, {0.5, 0.5}, {0.9, 0.9}};
    EXPECT_NEAR(resampledSmoothness(si, line, 0), 0.0, 1e-12);
    EXPECT_NEAR(resampledSmoothness(si, line, 101), 0.0, 1e-6);

    // Right-angle corner as given: a = b = 0.5, c = √0.5, cos = (a² + b² − c²)/(2ab) = 0 → angle π/2;
    // OMPL's term (2·(π − π/2)/(a + b))² = (π/1)² = π².
    EXPECT_NEAR(resampledSmoothness(si, kCorner, 0), M_PI * M_PI, 1e-12);
    EXPECT_NEAR(toOmplPath(si, kCorner).smoothness(), M_PI * M_PI, 1e-12);

    // Resampled at N = 101 equal-arc-length states: step h = 1/100, the corner (s = 0.5) is state 50.
    // Only that triangle turns: a = b = h, angle π/2 → (2·(π/2)/(2h))² = π²/(4h²) = 2500π² ≈ 24674.
    EXPECT_NEAR(resampledSmoothness(si, kCorner, 101), 2500.0 * M_PI * M_PI, 1e-6);

    // N = 100: h = 1/99 and the corner falls halfway between states 49 and 50, at h/2 from each. Two triangles
    // turn by π/4 each, with sides h and h/√2: 2·(2·(π/4)/(h + h/√2))² = π²/(2h²(1 + 1/√2)²) ≈ 16546.
    const double h = 1.0 / 99.0;
    const double straddle = M_PI * M_PI / (2.0 * h * h * std::pow(1.0 + 1.0 / std::sqrt(2.0), 2));
    EXPECT_NEAR(resampledSmoothness(si, kCorner, 100), straddle, 1e-6 * straddle);

    // The metric uses MetricsSettings::smoothnessSamples (101 by default).
    EXPECT_NEAR(computeMetrics(p, kCorner).smoothness, 2500.0 * M_PI * M_PI, 1e-6);
    MetricsSettings raw;
    raw.smoothnessSamples = 0;
    EXPECT_NEAR(computeMetrics(p, kCorner, raw).smoothness, M_PI * M_PI, 1e-12);
}

TEST(Metrics, SmoothnessDoesNotDependOnTheNumberOfWaypoints)
{
    const PlanningProblem p = unitSquare(0.0, false);
    const auto &si = p.spaceInformation();
    const Path dense = denseCorner();
    ASSERT_EQ(dense.size(), 300u);
    EXPECT_NEAR(polylineLength(dense), polylineLength(kCorner), 1e-12);
    // As given, OMPL's value follows the waypoint spacing: the 300-point corner has legs of 0.5/150 and
    // 0.5/149 beside it: (π/(0.5/150 + 0.5/149))² ≈ 2.2e5, against π² for 3 waypoints.
    const double rawDense = resampledSmoothness(si, dense, 0);
    EXPECT_NEAR(rawDense, std::pow(M_PI / (0.5 / 150 + 0.5 / 149), 2), 1e-6 * rawDense);
    EXPECT_GT(rawDense, 1e4 * resampledSmoothness(si, kCorner, 0));
    // Resampled, both are the same geometric path: equal within rounding.
    for (std::size_t n : {100u, 101u, 257u})
    {
        const double few = resampledSmoothness(si, kCorner, n);
        const double many = resampledSmoothness(si, dense, n);
        EXPECT_NEAR(many, few, 1e-6 * few) << "N = " << n;
    }
}

TEST(Metrics, ResamplingByArcLength)
{
    // L of legs 0.5 resampled at 5 points: s = 0, 0.25, 0.5, 0.75, 1.
    const Path r = resampleByArcLength(kCorner, 5);
    ASSERT_EQ(r.size(), 5u);
    const Path expected{{0.25, 0.25}, {0.5, 0.25}, {0.75, 0.25}, {0.75, 0.5}, {0.75, 0.75}};
    for (std::size_t i = 0; i < 5; ++i)
        for (std::size_t j = 0; j < 2; ++j)
            EXPECT_NEAR(r[i][j], expected[i][j], 1e-15);
    const Path d = densify(kCorner, 0.2);  // each 0.5 leg in ceil(0.5/0.2) = 3 steps
    EXPECT_EQ(d.size(), 7u);
    EXPECT_THROW(resampleByArcLength(kCorner, 1), Error);
}

TEST(Metrics, CurvatureOfACircleIsOneOverR)
{
    // Points on a circle: the circumscribed circle of any three is the circle itself.
    const double R = 0.3;
    auto on = [&](double phi)
    {
        return Eigen::Vector3d(0.5 + R * std::cos(phi), 0.5 + R * std::sin(phi), 0.0);
    };
    EXPECT_NEAR(circumscribedCurvature(on(0.1), on(0.7), on(2.0)), 1.0 / R, 1e-12);
    // Straight on: 0. Right angle with legs h: sides h, h, h√2 → 4·area/(abc) = 4·(h²/2)/(h·h·h√2) = √2/h.
    EXPECT_EQ(circumscribedCurvature({0, 0, 0}, {1, 0, 0}, {2, 0, 0}), 0.0);
    EXPECT_NEAR(circumscribedCurvature({0, 0, 0}, {0.01, 0, 0}, {0.01, 0.01, 0}), std::sqrt(2.0) / 0.01, 1e-9);
    // Reversal: the smallest circle through p0, p1 has them as diameter: 2/‖a‖.
    EXPECT_NEAR(circumscribedCurvature({0, 0, 0}, {0.1, 0, 0}, {0, 0, 0}), 20.0, 1e-12);

    // A point robot driven around a half circle of 20001 waypoints (chords ℓ = 2R sin(π/40000)).
    const PlanningProblem p = unitSquare(0.0, false);
    Path half;
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i <= 20000; ++i)
    {
        const Eigen::Vector3d q = on(M_PI * i / 20000.0);
        half.push_back({q.x(), q.y()});
        points.push_back(q);
    }
    // Resampled exactly at the chord length, the samples are the waypoints, on the circle: 1/R = 3.3333 /m.
    MetricsSettings exact;
    exact.curvatureSpacing = 2.0 * R * std::sin(M_PI / 40000.0);
    exact.clearance = false;
    EXPECT_NEAR(computeMetrics(p, half, exact).peakCurvature, 1.0 / R, 1e-6);
    // At the default 5 mm spacing the samples sit on the chords, within ℓ²/(8R) = 9e-10 m of the circle,
    // against the 5 mm triangles' own sagitta h²/(8R) = 1e-5 m: 1/R to 1e-4, checked at 0.1 %.
    MetricsSettings coarse;
    coarse.clearance = false;
    const PathMetrics m = computeMetrics(p, half, coarse);
    EXPECT_NEAR(m.peakCurvature, 1.0 / R, 1e-3 / R);
    EXPECT_NEAR(peakCurvature(points, 0.005), 1.0 / R, 1e-3 / R);
    // Its tool path length: πR = 942.478 mm, less the chords' shortfall πR·(π/20000)²/24 ≈ 1e-6 mm.
    EXPECT_NEAR(m.toolPathLengthMm, M_PI * R * 1000.0, 1e-4);
}

TEST(Metrics, CurvatureOfACornerAtTheResamplingScale)
{
    // The L of legs 0.5 resampled every 0.01 m: the corner (s = 0.5) is a sample, with legs h = 0.01 to its
    // neighbours: √2/h = 141.42 /m. The documented smoothing: a corner reads 2 sin(θ/2)/spacing.
    const PlanningProblem p = unitSquare(0.0, false);
    MetricsSettings s;
    s.curvatureSpacing = 0.01;
    EXPECT_NEAR(computeMetrics(p, kCorner, s).peakCurvature, std::sqrt(2.0) / 0.01, 1e-6);
    s.curvatureSpacing = 0.005;
    EXPECT_NEAR(computeMetrics(p, kCorner, s).peakCurvature, std::sqrt(2.0) / 0.005, 1e-6);
    // A straight path has none.
    EXPECT_NEAR(computeMetrics(p, {{0.1, 0.1}, {0.9, 0.5}}).peakCurvature, 0.0, 1e-9);
}

TEST(Metrics, ClearanceAgainstAHandComputedDistance)
{
    // Point robot of radius 0.02 m; sphere of radius 0.1 at (0.5, 0.5). Along y = 0.2 the nearest point to the
    // centre is (0.5, 0.2), 0.3 m away: clearance 0.3 − 0.1 − 0.02 = 0.18 m = 180 mm.
    const PlanningProblem p = unitSquare(0.02);
    const PathMetrics m = computeMetrics(p, {{0.1, 0.2}, {0.5, 0.2}, {0.9, 0.2}});
    EXPECT_NEAR(m.minClearanceMm, 180.0, 1e-6);
    EXPECT_EQ(m.clearanceObstacle, "ball");
    EXPECT_EQ(m.clearanceLink, "point");
    EXPECT_TRUE(m.recheckValid) << m.recheckMessage;

    // Without the middle waypoint, clearance is taken at the densified states: 0.8 m in
    // ceil(0.8 / 0.0035355) = 227 steps of 0.0035242 m; x = 0.5 is 113.5 steps in, so the nearest state is half a
    // step off: sqrt(0.3² + 0.0017621²) − 0.12 = 0.1800052 m.
    const PathMetrics two = computeMetrics(p, {{0.1, 0.2}, {0.9, 0.2}});
    const double halfStep = 0.5 * 0.8 / 227.0;
    EXPECT_NEAR(two.minClearanceMm, (std::hypot(0.3, halfStep) - 0.12) * 1000.0, 1e-6);

    // Through the ball: clearance 0 and the independent re-check fails, naming it.
    const PathMetrics hit = computeMetrics(p, {{0.1, 0.5}, {0.9, 0.5}});
    EXPECT_EQ(hit.minClearanceMm, 0.0);
    EXPECT_FALSE(hit.recheckValid);
    EXPECT_NE(hit.recheckMessage.find("ball"), std::string::npos) << hit.recheckMessage;

    // No obstacles: +inf, no closest pair.
    const PathMetrics free = computeMetrics(unitSquare(0.02, false), {{0.1, 0.2}, {0.9, 0.2}});
    EXPECT_TRUE(std::isinf(free.minClearanceMm));
    EXPECT_TRUE(free.clearanceObstacle.empty());
}

TEST(Metrics, TraversalTimeAndJerkUnderThePointRobotLimits)
{
    // Point robot: 1 m/s, 2 m/s² per axis. L path with legs 0.3 (x) and 0.4 (y), both shorter than
    // v²/a = 0.5, so two triangles: 2·sqrt(0.3/2) + 2·sqrt(0.4/2) = 0.774597 + 0.894427 = 1.669024 s.
    const PlanningProblem p = unitSquare(0.0, false);
    const Path path{{0.1, 0.2}, {0.4, 0.2}, {0.4, 0.6}};
    const PathMetrics m = computeMetrics(p, path);
    const double expected = 2.0 * std::sqrt(0.15) + 2.0 * std::sqrt(0.2);
    EXPECT_NEAR(m.traversalTime, expected, 1e-12);
    EXPECT_NEAR(m.traversalTimeTrapezoidal, expected, 1e-12);
    EXPECT_EQ(m.stops, 1u);
    // Smooth corner speed sqrt(a·h) with h the 0.005 m path step: 0.1 m/s, so only slightly quicker.
    EXPECT_LT(m.traversalTimeSmooth, expected);
    EXPECT_GT(m.traversalTimeSmooth, 0.9 * expected);

    // Jerk: per axis the acceleration steps 0 → 2 → −2 → 0: (4 + 16 + 4)/dt each, 48/dt in all, with
    // dt = 1.669024 / ceil(166.9) = 1.669024 / 167 s.
    const double dt = expected / 167.0;
    EXPECT_NEAR(m.integratedSquaredJerk, 48.0 / dt, 1e-6);
    EXPECT_DOUBLE_EQ(m.integratedSquaredJerkTrapezoidal, m.integratedSquaredJerk);
    TimingSettings smoothTiming;
    smoothTiming.mode = TimingMode::Smooth;
    EXPECT_DOUBLE_EQ(m.integratedSquaredJerkSmooth,
                     integratedSquaredJerk(timeParameterize(path, jointLimits(p.robot()), smoothTiming)));

    // A diagonal moves both axes at once, each at its own limit: along the path v = √2 m/s, a = 2√2 m/s²
    // (per-axis limits, not a speed limit). Length 0.4·√2 = 0.566 m < v²/a = 0.707 m: a triangle,
    // 2·sqrt(0.566 / 2.83) = 2·sqrt(0.2) = 0.8944 s, the same as one axis moving 0.4 m.
    const PathMetrics diag = computeMetrics(p, {{0.1, 0.1}, {0.5, 0.5}});
    EXPECT_NEAR(diag.traversalTime, 2.0 * std::sqrt(0.2), 1e-12);

    // Selecting the smooth profile makes it the headline time.
    MetricsSettings smooth;
    smooth.timing.mode = TimingMode::Smooth;
    const PathMetrics ms = computeMetrics(p, path, smooth);
    EXPECT_DOUBLE_EQ(ms.traversalTime, m.traversalTimeSmooth);
    EXPECT_DOUBLE_EQ(ms.integratedSquaredJerk, m.integratedSquaredJerkSmooth);
    EXPECT_DOUBLE_EQ(ms.traversalTimeTrapezoidal, m.traversalTimeTrapezoidal);
    EXPECT_EQ(ms.stops, 0u);
}

TEST(Metrics, PassThroughAndUnsolvedRuns)
{
    const PlanningProblem p = unitSquare(0.0);
    PlanResult r;
    r.planningTime = 0.25;
    r.collisionChecks = 1234;
    const PathMetrics none = computePlanMetrics(p, r);
    EXPECT_EQ(none.planningTime, 0.25);
    EXPECT_EQ(none.collisionChecks, 1234u);
    EXPECT_EQ(none.waypoints, 0u);
    EXPECT_TRUE(std::isnan(none.jointPathLength));
    EXPECT_TRUE(std::isnan(none.traversalTime));
    EXPECT_FALSE(none.recheckValid);
    EXPECT_GT(none.memory.rssMiB, 0.0);
    EXPECT_GE(none.memory.peakRssMiB, none.memory.rssMiB);

    r.jointPath = {{0.1, 0.2}, {0.9, 0.2}};
    const PathMetrics some = computePlanMetrics(p, r);
    EXPECT_EQ(some.collisionChecks, 1234u);
    EXPECT_NEAR(some.jointPathLength, 0.8, 1e-12);

    EXPECT_THROW(computeMetrics(p, Path{{0.1, 0.2, 0.3}}), Error);
    MetricsSettings bad;
    bad.smoothnessSamples = 2;
    EXPECT_THROW(computeMetrics(p, Path{{0.1, 0.2}, {0.2, 0.2}}, bad), Error);
}
