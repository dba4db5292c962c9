// Continuous joints wrap around: the joint space makes them SO2, every planner takes the short way round, and
// every conversion, metric and output agrees. Known answer: wrap4's base turns from 3.0 rad to -3.0 rad by
// 2π − 6 = 0.2832 rad through ±π (tests/data/scenes/wrap_short_way.yaml; the long way, 6.0 rad through 0, is
// blocked by a post).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/JointStateSpace.h"
#include "pathlab/core/Metrics.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/TimeParameterization.h"

#include "../support/PaperScenes.h"

using namespace pathlab::core;
namespace ob = ompl::base;

namespace
{

const double kShortWay = 2.0 * M_PI - 6.0;  // 0.28319 rad

std::filesystem::path wrapScene()
{
    return std::filesystem::path(PATHLAB_TEST_DATA_DIR) / "scenes/wrap_short_way.yaml";
}

const PlanningProblem &wrapProblem()
{
    static const PlanningProblem problem = PlanningProblem::load(wrapScene());
    return problem;
}

/// The yaw joint's unwrapped values along @p path stay between start and goal the short way: never near 0.
void expectShortWay(const std::vector<std::vector<double>> &path, double slack)
{
    ASSERT_GE(path.size(), 2u);
    EXPECT_DOUBLE_EQ(path.front()[0], 3.0);
    EXPECT_NEAR(path.back()[0], -3.0 + 2.0 * M_PI, 1e-9) << "unwrapped: the goal's -3.0 one turn up";
    for (const auto &q : path)
    {
        EXPECT_GE(q[0], 3.0 - slack);
        EXPECT_LE(q[0], 3.0 + kShortWay + slack);
    }
}

PlanResult planWith(const std::string &planner, bool simplify = false)
{
    PlanRequest request;
    request.planner = planner;
    request.timeLimit = 5.0;
    request.seed = 3;
    request.simplify = simplify;
    return plan(wrapProblem(), request);
}

}  // namespace

TEST(ContinuousJoints, RobotsWithoutThemKeepTheRealVectorSpace)
{
    const PlanningProblem p = PlanningProblem::load(pathlab::test::paperScene("bezier_case1"));
    const ob::StateSpacePtr &space = p.spaceInformation()->getStateSpace();
    ASSERT_EQ(space->getType(), ob::STATE_SPACE_REAL_VECTOR);
    EXPECT_TRUE(p.jointLayout().contiguous());
    EXPECT_FALSE(p.jointLayout().anyWraps());
    ob::ScopedState<> s(space);
    p.jointLayout().write(p.start().data(), s.get());
    // Contiguous: the layout reads the state's own array, no copy.
    double scratch[5];
    EXPECT_EQ(p.jointLayout().read(s.get(), scratch), s->as<ob::RealVectorStateSpace::StateType>()->values);
}

TEST(ContinuousJoints, AreSo2SubspacesWithEuclideanJointDistance)
{
    const PlanningProblem &p = wrapProblem();
    const ob::StateSpacePtr &space = p.spaceInformation()->getStateSpace();
    ASSERT_TRUE(space->isCompound());
    const auto *compound = space->as<ob::CompoundStateSpace>();
    ASSERT_EQ(compound->getSubspaceCount(), 2u) << "SO2 for the yaw, one real vector for the other three";
    EXPECT_NE(dynamic_cast<const ob::SO2StateSpace *>(compound->getSubspace(0).get()), nullptr);
    EXPECT_EQ(compound->getSubspace(1)->getDimension(), 3u);
    EXPECT_EQ(p.jointLayout().wraps(), (std::vector<bool>{true, false, false, false}));

    ob::ScopedState<> a(space), b(space);
    const std::vector<double> qa{3.0, 0.1, 0.2, 0.3}, qb{-3.0, 0.4, 0.2, -0.1};
    p.jointLayout().write(qa.data(), a.get());
    p.jointLayout().write(qb.data(), b.get());
    EXPECT_EQ(p.jointLayout().values(b.get()), qb);
    // Euclidean over the joints, the yaw the short way: sqrt(0.2832² + 0.3² + 0² + 0.4²).
    const double expected = std::sqrt(kShortWay * kShortWay + 0.09 + 0.16);
    EXPECT_NEAR(space->distance(a.get(), b.get()), expected, 1e-12);
    // Interpolation turns through ±π: halfway the yaw is at -π (the same as π).
    ob::ScopedState<> mid(space);
    space->interpolate(a.get(), b.get(), 0.5, mid.get());
    EXPECT_NEAR(std::abs(p.jointLayout().values(mid.get())[0]), M_PI, 1e-12);
    EXPECT_TRUE(space->satisfiesBounds(mid.get())) << "OMPL's SO2 lands on π there, outside its [-π, π)";
    EXPECT_TRUE(p.spaceInformation()->checkMotion(a.get(), b.get())) << "nothing is in the short way's way";
    // Extent: π for the SO2 (the farthest two angles are apart), the URDF ranges for the others.
    EXPECT_NEAR(space->getMaximumExtent(), std::sqrt(M_PI * M_PI + 3.0 * 3.0 + 5.0 * 5.0 + 4.0 * 4.0), 1e-12);
    // Writing wraps into [-π, π), and bounds hold for every wrapped value.
    const std::vector<double> far{3.0 + 4.0 * M_PI, 0.0, 0.0, 0.0};
    p.jointLayout().write(far.data(), a.get());
    EXPECT_NEAR(p.jointLayout().values(a.get())[0], 3.0, 1e-12);
    EXPECT_TRUE(space->satisfiesBounds(a.get()));
}

TEST(ContinuousJoints, SampledStatesCoverTheWholeTurn)
{
    const PlanningProblem &p = wrapProblem();
    ob::StateSamplerPtr sampler = p.spaceInformation()->allocStateSampler();
    ob::ScopedState<> s(p.spaceInformation()->getStateSpace());
    double lowest = 10.0, highest = -10.0;
    for (int i = 0; i < 2000; ++i)  // 2000 uniform draws: both ends within 0.05 rad of ±π but with p ≈ 1e-14
    {
        sampler->sampleUniform(s.get());
        const double yaw = p.jointLayout().values(s.get())[0];
        lowest = std::min(lowest, yaw);
        highest = std::max(highest, yaw);
        EXPECT_TRUE(p.spaceInformation()->satisfiesBounds(s.get()));
    }
    EXPECT_LT(lowest, -M_PI + 0.05);
    EXPECT_GT(highest, M_PI - 0.05);
}

TEST(ContinuousJoints, UnwrappingTakesTheShortWayAndIsIdempotent)
{
    const std::vector<bool> wraps{true, false};
    const std::vector<std::vector<double>> path{{3.0, 1.0}, {-3.0, 1.5}, {-2.0, 2.0}, {2.5, 2.0}};
    const auto unwrapped = unwrapJointPath(path, wraps);
    ASSERT_EQ(unwrapped.size(), 4u);
    EXPECT_DOUBLE_EQ(unwrapped[0][0], 3.0);
    EXPECT_NEAR(unwrapped[1][0], 3.0 + kShortWay, 1e-12);
    EXPECT_NEAR(unwrapped[2][0], -2.0 + 2.0 * M_PI, 1e-12);
    EXPECT_NEAR(unwrapped[3][0], 2.5, 1e-12) << "-2.0 to 2.5 is 1.78 rad down through ±π";
    EXPECT_DOUBLE_EQ(unwrapped[1][1], 1.5) << "other joints as given";
    EXPECT_EQ(unwrapJointPath(unwrapped, wraps), unwrapped) << "bit for bit";
    EXPECT_EQ(unwrapJointPath(path, {false, false}), path);
    EXPECT_NEAR(angleDifference(3.0, -3.0), kShortWay, 1e-12);
    EXPECT_NEAR(wrapAngle(M_PI), -M_PI, 1e-12);
}

TEST(ContinuousJoints, AStarTurnsTheShortWay)
{
    const PlanResult r = planWith("AStar");
    ASSERT_TRUE(r.solved) << r.status;
    EXPECT_NEAR(r.length, kShortWay, 0.01);
    EXPECT_TRUE(r.recheckValid) << r.recheckMessage;
    expectShortWay(r.jointPath, 1e-9);
}

TEST(ContinuousJoints, BezierTurnsTheShortWay)
{
    const PlanResult r = planWith("Bezier");
    ASSERT_TRUE(r.solved) << r.status;
    EXPECT_NEAR(r.length, kShortWay, 1e-6) << "the straight joint curve: nothing is in its way";
    EXPECT_TRUE(r.recheckValid) << r.recheckMessage;
    expectShortWay(r.jointPath, 1e-9);
}

TEST(ContinuousJoints, RrtConnectTurnsTheShortWay)
{
    const PlanResult raw = planWith("RRTConnect");
    ASSERT_TRUE(raw.solved) << raw.status;
    EXPECT_TRUE(raw.recheckValid) << raw.recheckMessage;
    EXPECT_LT(raw.length, 6.0) << "the long way alone is 6.0 rad";
    // It ends one turn up from -3.0, so it wound round through ±π, never through 0 (the post).
    ASSERT_GE(raw.jointPath.size(), 2u);
    EXPECT_NEAR(raw.jointPath.back()[0], -3.0 + 2.0 * M_PI, 1e-9);
    for (const auto &q : raw.jointPath)
    {
        EXPECT_GT(q[0], 0.0);
        EXPECT_LT(q[0], 2.0 * M_PI);
    }
    const PlanResult simplified = planWith("RRTConnect", true);
    ASSERT_TRUE(simplified.solved) << simplified.status;
    EXPECT_NEAR(simplified.length, kShortWay, 0.01);
    EXPECT_TRUE(simplified.recheckValid) << simplified.recheckMessage;
    expectShortWay(simplified.jointPath, 0.01);
}

TEST(ContinuousJoints, WorkspaceAStarTurnsTheShortWay)
{
    const PlanResult r = planWith("WorkspaceAStar");
    ASSERT_TRUE(r.solved) << r.status;
    EXPECT_TRUE(r.recheckValid) << r.recheckMessage;
    EXPECT_LT(r.length, 1.0) << "the tool point's chord through -x, not round through +x (6 rad of yaw)";
    EXPECT_DOUBLE_EQ(r.jointPath.front()[0], 3.0);
    EXPECT_NEAR(r.jointPath.back()[0], -3.0 + 2.0 * M_PI, 1e-9);
}

TEST(ContinuousJoints, MetricsOfAWrappedPathEqualThoseOfTheSameTurnAwayFromPi)
{
    const PlanningProblem &p = wrapProblem();
    MetricsSettings settings;
    settings.clearance = false;
    settings.recheck = false;
    // The same 0.2832 rad turn of the yaw, once through ±π (written wrapped) and once around 1 rad: the arm moves
    // rigidly about the base axis, so every metric must agree.
    const PathMetrics wrapped = computeMetrics(p, {{3.0, -0.3, 0.6, -0.3}, {-3.0, -0.3, 0.6, -0.3}}, settings);
    const PathMetrics plain = computeMetrics(p, {{1.0, -0.3, 0.6, -0.3}, {1.0 + kShortWay, -0.3, 0.6, -0.3}}, settings);
    EXPECT_NEAR(wrapped.jointPathLength, kShortWay, 1e-12);
    EXPECT_NEAR(wrapped.toolPathLengthMm, plain.toolPathLengthMm, 1e-6);
    EXPECT_NEAR(wrapped.smoothness, plain.smoothness, 1e-8) << "both straight: rounding noise only";
    EXPECT_NEAR(wrapped.peakCurvature, plain.peakCurvature, 1e-6 * plain.peakCurvature);
    EXPECT_GT(wrapped.peakCurvature, 0.0) << "the tool point moves on a circle about the base axis";
    EXPECT_NEAR(wrapped.traversalTime, plain.traversalTime, 1e-9);
    EXPECT_NEAR(wrapped.traversalTime, trapezoidDuration(kShortWay, 1.0, 2.0), 1e-9) << "yaw: 1 rad/s, 2 rad/s²";
    EXPECT_NEAR(wrapped.traversalTimeSmooth, plain.traversalTimeSmooth, 1e-9);
    EXPECT_NEAR(wrapped.integratedSquaredJerk, plain.integratedSquaredJerk, 1e-9 * plain.integratedSquaredJerk);
    // Timing alone, from the robot's limits (which say the yaw is continuous): the trajectory moves 0.2832 rad.
    const Trajectory t = timeParameterize({{3.0, -0.3, 0.6, -0.3}, {-3.0, -0.3, 0.6, -0.3}}, jointLimits(p.robot()));
    EXPECT_NEAR(t.q.back()[0] - t.q.front()[0], kShortWay, 1e-12);
    // The re-check walks the short way too: the long way runs into the post.
    EXPECT_EQ(recheckPath(p, {{3.0, -0.3, 0.6, -0.3}, {-3.0, -0.3, 0.6, -0.3}}), "");
    EXPECT_NE(recheckPath(p, {{3.0, -0.3, 0.6, -0.3}, {1.5, -0.3, 0.6, -0.3}, {0.0, -0.3, 0.6, -0.3}}), "");
}

TEST(ContinuousJoints, JsonHoldsTheUnwrappedPath)
{
    const PlanResult r = planWith("Bezier");
    ASSERT_TRUE(r.solved);
    const std::filesystem::path file = std::filesystem::temp_directory_path() / "pathlab_wrap_result.json";
    writeFileAtomically(file, planResultJson(wrapProblem(), r));
    const PlanResult back = readPlanResultJson(file);
    std::filesystem::remove(file);
    ASSERT_EQ(back.jointPath.size(), r.jointPath.size());
    EXPECT_NEAR(back.jointPath.back()[0], -3.0 + 2.0 * M_PI, 1e-9);
    // Read back, it measures the same.
    EXPECT_NEAR(computeMetrics(wrapProblem(), back.jointPath).jointPathLength, r.length, 1e-9);
}
