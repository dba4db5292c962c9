// Scene -> OMPL problem: endpoints, bounds, resolution, validity and a planned path re-checked independently.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"

#include "../support/PaperScenes.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

fs::path paper(const std::string &name)
{
    return pathlab::test::paperScene(name);
}

using pathlab::test::paperScenes;

}  // namespace

TEST(Problem, EveryPaperSceneHasValidStartAndGoal)
{
    const auto scenes = paperScenes();
    ASSERT_EQ(scenes.size(), 9u) << "bezier_case1..3, astar_case1..3 and their _arm variants";
    for (const auto &file : scenes)
    {
        PlanningProblem p = PlanningProblem::load(file);
        EXPECT_TRUE(p.startStatus().valid) << file << ": " << p.startStatus().message;
        EXPECT_TRUE(p.goalStatus().valid) << file << ": " << p.goalStatus().message;
        // Independently of the problem's own checks: the endpoints satisfy bounds and the FCL checker.
        EXPECT_FALSE(p.collision().inCollision(p.start().data())) << file;
        EXPECT_FALSE(p.collision().inCollision(p.goal().data())) << file;
        EXPECT_TRUE(p.robot().withinLimits(p.start().data())) << file;
        EXPECT_TRUE(p.robot().withinLimits(p.goal().data())) << file;
    }
}

TEST(Problem, ToolTargetsResolveToTheScenePoints)
{
    // bezier_case1: start P0 = (262.5, 80, 130) mm and goal P3 = (362.5, 280, 280) mm, gripper down.
    PlanningProblem p = PlanningProblem::load(paper("bezier_case1"));
    const Eigen::Vector3d start = p.toolPoint(p.start().data());
    const Eigen::Vector3d goal = p.toolPoint(p.goal().data());
    EXPECT_NEAR((start - Eigen::Vector3d(0.2625, 0.080, 0.130)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((goal - Eigen::Vector3d(0.3625, 0.280, 0.280)).norm(), 0.0, 1e-9);
    // Gripper pointing down: the tool axis (tcp x axis) is -z.
    const Eigen::Vector3d axis = p.robot().toolPose(p.start().data()).rotation().col(0);
    EXPECT_NEAR(axis.z(), -1.0, 1e-9);
}

TEST(Problem, PointRobotSpaceIsTheSceneBounds)
{
    PlanningProblem p = PlanningProblem::load(paper("astar_case1"));
    EXPECT_TRUE(p.pointRobot());
    EXPECT_EQ(p.workspaceDimension(), 2u);
    auto space = p.spaceInformation()->getStateSpace()->as<ompl::base::RealVectorStateSpace>();
    ASSERT_EQ(space->getDimension(), 2u);
    // Scene in cm: bounds [0, 100] cm = [0, 1] m.
    EXPECT_DOUBLE_EQ(space->getBounds().low[0], 0.0);
    EXPECT_DOUBLE_EQ(space->getBounds().high[1], 1.0);
    EXPECT_DOUBLE_EQ(p.start()[0], 0.0);
    EXPECT_DOUBLE_EQ(p.goal()[0], 0.70);
    EXPECT_DOUBLE_EQ(p.goal()[1], 0.60);
    // Wall (20,40)-(40,20), 2 units thick: its midpoint (30,30) is blocked, (10,10) is free.
    const double wall[2] = {0.30, 0.30}, free[2] = {0.10, 0.10};
    EXPECT_TRUE(p.collision().inCollision(wall));
    EXPECT_FALSE(p.collision().inCollision(free));
    // Clearance at (10,10) to the nearest wall: the segment from (20,40) to (40,20) is the line x + y = 60,
    // at distance |10 + 10 - 60| / sqrt(2) = 28.28 from (10,10); less half the thickness: 27.28 cm.
    EXPECT_NEAR(p.collision().clearance(free), 0.2728427, 2e-4);
}

TEST(Problem, JointStateSpaceUsesUrdfLimits)
{
    PlanningProblem p = PlanningProblem::load(paper("bezier_case1"));
    auto space = p.spaceInformation()->getStateSpace()->as<ompl::base::RealVectorStateSpace>();
    ASSERT_EQ(space->getDimension(), p.robot().dof());
    for (unsigned int i = 0; i < space->getDimension(); ++i)
    {
        EXPECT_DOUBLE_EQ(space->getBounds().low[i], p.robot().joints()[i].lower);
        EXPECT_DOUBLE_EQ(space->getBounds().high[i], p.robot().joints()[i].upper);
        EXPECT_EQ(space->getDimensionName(i), p.robot().joints()[i].name);
    }
    // Default resolution: 0.005 rad between checks.
    EXPECT_NEAR(p.motionStep(), kDefaultArmMotionStep, 1e-12);
    EXPECT_NEAR(p.spaceInformation()->getStateValidityCheckingResolution(), p.motionFraction(), 1e-15);
}

TEST(Problem, SceneMotionResolutionIsUsed)
{
    Scene scene = loadScene(paper("bezier_case1"));
    scene.planning.motionResolution = 0.01;
    PlanningProblem p = PlanningProblem::fromScene(scene);
    EXPECT_DOUBLE_EQ(p.motionFraction(), 0.01);
    EXPECT_DOUBLE_EQ(p.spaceInformation()->getStateValidityCheckingResolution(), 0.01);
}

TEST(Problem, ValidityCheckerImplementsClearance)
{
    PlanningProblem p = PlanningProblem::load(paper("bezier_case1"));
    ompl::base::ScopedState<> s(p.spaceInformation());
    for (std::size_t i = 0; i < p.start().size(); ++i)
        s[i] = p.start()[i];
    const double c = p.validityChecker()->clearance(s.get());
    EXPECT_GT(c, 0.0);
    EXPECT_DOUBLE_EQ(c, p.collision().clearance(p.start().data()));
    EXPECT_EQ(p.validityChecker()->getSpecs().clearanceComputationType, ompl::base::StateValidityCheckerSpecs::EXACT);
}

TEST(Problem, PlannedPathsPassOmplAndIndependentChecks)
{
    ompl::RNG::setSeed(5);
    for (const char *name : {"bezier_case1", "bezier_case2", "bezier_case3", "astar_case1", "astar_case2_arm"})
    {
        PlanningProblem p = PlanningProblem::load(paper(name));
        PlanRequest request;
        request.timeLimit = 5.0;
        request.simplify = true;
        PlanResult r = plan(p, request);
        ASSERT_TRUE(r.solved) << name << ": " << r.status;
        EXPECT_TRUE(r.recheckValid) << name << ": " << r.recheckMessage;
        EXPECT_GT(r.collisionChecks, 0u);
        // Rebuild the path and let OMPL check it too.
        ompl::geometric::PathGeometric path(p.spaceInformation());
        for (const auto &q : r.jointPath)
        {
            ompl::base::ScopedState<> s(p.spaceInformation());
            for (std::size_t i = 0; i < q.size(); ++i)
                s[i] = q[i];
            path.append(s.get());
        }
        EXPECT_TRUE(path.check()) << name;
        EXPECT_NEAR(path.length(), r.length, 1e-9);
        // Ends are the problem's endpoints.
        for (std::size_t i = 0; i < p.start().size(); ++i)
        {
            EXPECT_NEAR(r.jointPath.front()[i], p.start()[i], 1e-12);
            EXPECT_NEAR(r.jointPath.back()[i], p.goal()[i], 1e-12);
        }
        // Tool path length is at least the straight-line distance between the tool end points.
        EXPECT_GE(r.toolPathLength + 1e-12, (r.toolPath.front() - r.toolPath.back()).norm());
    }
}

TEST(Problem, RecheckFindsACollidingSegment)
{
    // A straight joint-space line from start to goal of bezier_case1, without the scene's obstacles: free;
    // with a ball placed on the tool point halfway along: the re-check names the ball.
    Scene scene = loadScene(paper("bezier_case1"));
    scene.obstacles.clear();
    PlanningProblem free = PlanningProblem::fromScene(scene);
    std::vector<double> mid(free.start().size());
    for (std::size_t i = 0; i < mid.size(); ++i)
        mid[i] = 0.5 * (free.start()[i] + free.goal()[i]);
    const Eigen::Vector3d tool = free.toolPoint(mid.data());
    SceneObstacle block;
    block.name = "in_the_way";
    block.geometry = SphereShape{0.02};
    block.position = tool;
    scene.obstacles.push_back(block);
    PlanningProblem blocked = PlanningProblem::fromScene(scene);
    const std::string why = recheckPath(blocked, {blocked.start(), blocked.goal()});
    EXPECT_NE(why.find("in_the_way"), std::string::npos) << why;
    EXPECT_EQ(recheckPath(free, {free.start(), free.goal()}), "");
}

TEST(Problem, MissingGoalIsAnError)
{
    Scene scene = loadScene(paper("astar_case1"));
    scene.goal.reset();
    try
    {
        PlanningProblem::fromScene(scene);
        FAIL() << "expected an error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
    }
}

TEST(Problem, CancelStopsAPlanFromAnotherThread)
{
    PlanningProblem p = PlanningProblem::load(paper("bezier_case1"));
    std::atomic<bool> cancel{false};
    PlanRequest request;
    request.planner = "RRTstar";  // optimizing: without the cancel it would use the whole minute
    request.timeLimit = 60.0;
    request.seed = 3;
    request.cancel = &cancel;
    std::thread canceller(
        [&cancel]
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(100));
            cancel = true;
        });
    PlanResult r = plan(p, request);
    canceller.join();
    EXPECT_TRUE(r.cancelled);
    EXPECT_LT(r.planningTime, 30.0) << r.status;

    // Without the flag set, the same request is not reported cancelled.
    std::atomic<bool> never{false};
    request.timeLimit = 0.05;
    request.cancel = &never;
    EXPECT_FALSE(plan(p, request).cancelled);
}

TEST(Problem, ComparisonPlannersHaveNoProgressPropertiesForBenchmarkToSample)
{
    // Benchmark samples progress properties from a second thread; BIT*'s crash when read during solve().
    PlanningProblem p = PlanningProblem::load(paper("bezier_case1"));
    for (const char *name : {"BITstar", "RRTstar", "PRMstar"})
    {
        ompl::base::PlannerPtr planner = PlannerRegistry::global().allocate(name, p.spaceInformation());
        ASSERT_FALSE(planner->getPlannerProgressProperties().empty()) << name;
        dropProgressProperties(*planner);
        EXPECT_TRUE(planner->getPlannerProgressProperties().empty()) << name;
    }
}

TEST(Problem, AStarPathTighteningOnTheArmIsBoundedByTheSearchsWork)
{
    // Tightening AStar's any-angle path on the 5250 once cost five times the search for a path 1.7 % shorter
    // (60 k checks against 10 k). Its work is now bounded by the search's own: it still shortens the path.
    const PlanningProblem p = PlanningProblem::load(paper("bezier_case1"));
    PlanResult with, without;
    for (const bool tighten : {true, false})
    {
        PlanRequest request;
        request.planner = "AStar";
        request.timeLimit = 60.0;
        request.params = {{"tighten_path", tighten ? "1" : "0"}};
        (tighten ? with : without) = plan(p, request);
    }
    ASSERT_TRUE(with.solved) << with.status;
    ASSERT_TRUE(without.solved) << without.status;
    EXPECT_TRUE(with.recheckValid) << with.recheckMessage;
    EXPECT_LE(with.length, without.length + 1e-12);
    EXPECT_LE(with.collisionChecks, 3 * without.collisionChecks)
        << with.collisionChecks << " checks with tightening, " << without.collisionChecks << " without";
}

TEST(Problem, PointRobotMotionsAreCheckedExactlyBySweptSpheres)
{
    // A wall 0.2 mm thick across a 1 m square: thinner than the motion resolution (0.25% of the diagonal,
    // 3.5 mm), so sampled checks would step over it. The point robot (radius 1 mm) cannot cross it.
    const std::string yaml = R"(
name: thin_wall
units: {length: m, angle: rad}
robot: {point: 2, radius: 0.001}
bounds: {min: [0, 0], max: [1, 1]}
obstacles:
  - {name: foil, box: {size: [0.0002, 0.8, 0.1]}, position: [0.5, 0.5, 0]}
start: {position: [0.1, 0.5]}
goal: {position: [0.9, 0.5]}
)";
    PlanningProblem p = PlanningProblem::fromScene(parseScene(yaml, "thin_wall.yaml", "."));
    const auto &si = p.spaceInformation();
    ompl::base::ScopedState<> a(si), b(si), last(si);
    a[0] = 0.1, a[1] = 0.5, b[0] = 0.9, b[1] = 0.5;
    ASSERT_TRUE(si->isValid(a.get()));
    ASSERT_TRUE(si->isValid(b.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    // OMPL's sampling validator, at the same resolution, misses it: the reason for the swept check.
    ompl::base::DiscreteMotionValidator sampled(si);
    EXPECT_TRUE(sampled.checkMotion(a.get(), b.get()));
    // The last valid state stops at the foil: its face at x = 0.4999 less the radius, i.e. 0.3989 of the way.
    std::pair<ompl::base::State *, double> lastValid{last.get(), 0.0};
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_NEAR(lastValid.second, (0.4999 - 0.001 - 0.1) / 0.8, 1e-5);
    EXPECT_NEAR(last[0], 0.4999 - 0.001, 1e-5);
    // Around it (above the foil's end at y = 0.9) is free, and a planner finds that way.
    ompl::base::ScopedState<> c(si);
    c[0] = 0.5, c[1] = 0.95;
    EXPECT_TRUE(si->checkMotion(a.get(), c.get()));
    // One check per motion: the sweep covers its end state, so no separate isValid() is spent on it. A motion
    // that ends inside the foil, or outside the bounds, still fails.
    p.validityChecker()->resetCheckCount();
    EXPECT_TRUE(si->checkMotion(a.get(), c.get()));
    EXPECT_EQ(p.validityChecker()->checkCount(), 1u);
    ompl::base::ScopedState<> inFoil(si), outside(si);
    inFoil[0] = 0.5, inFoil[1] = 0.5;
    outside[0] = 0.3, outside[1] = 1.01;
    EXPECT_FALSE(si->isValid(inFoil.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), inFoil.get()));
    EXPECT_FALSE(si->checkMotion(a.get(), outside.get()));
    PlanRequest request;
    request.planner = "AStar";
    PlanResult r = plan(p, request);
    ASSERT_TRUE(r.solved) << r.status;
    EXPECT_TRUE(r.recheckValid) << r.recheckMessage;
    double highest = 0.0;
    for (const auto &q : r.jointPath)
        highest = std::max(highest, q[1]);
    EXPECT_GT(highest, 0.9 + 0.001);  // it went round the end of the foil
}

TEST(Problem, BezierPathsOnTheArmScenesPassTheTenfoldRecheck)
{
    // Bezier fine-checks every step of its path that the validity checker cannot certify at both ends
    // (ValidityCertifier: the 5250 grown by motionBound() times half a motion step is free there), so no path
    // grazes an obstacle between the samples of its checks. Before, fine checks went only to steps near
    // obstacles that some check had run into, and 8 of 1,200 plans (seeds 1 to 200 on each arm scene) failed
    // PathLab's re-check at 10x the resolution, among them the (scene, seed) pairs listed below.
    // PATHLAB_TEST_BEZIER_CERTIFY=0 runs this test with that rule (certify=0) to see them fail.
    const int runs = std::max(4, static_cast<int>(std::lround(40.0 / PATHLAB_TEST_TIME_SCALE)));
    const std::vector<std::pair<std::string, unsigned int>> failedBefore{
        {"bezier_case1", 64},  {"bezier_case1", 117},    {"bezier_case2", 91},     {"bezier_case2", 95},
        {"bezier_case3", 186}, {"astar_case1_arm", 107}, {"astar_case1_arm", 128}, {"astar_case2_arm", 110}};
    const char *certify = std::getenv("PATHLAB_TEST_BEZIER_CERTIFY");
    int failures = 0, total = 0;
    for (const char *scene :
         {"bezier_case1", "bezier_case2", "bezier_case3", "astar_case1_arm", "astar_case2_arm", "astar_case3_arm"})
    {
        const PlanningProblem problem = PlanningProblem::load(pathlab::test::paperScene(scene));
        EXPECT_DOUBLE_EQ(problem.validityChecker()->certifiedRadius(), 0.5 * problem.motionStep()) << scene;
        EXPECT_DOUBLE_EQ(problem.validityChecker()->coarseRadius(), 2.0 * problem.motionStep()) << scene;
        EXPECT_NEAR(problem.validityChecker()->certificationPadding(),
                    problem.collision().motionBound() * 0.5 * problem.motionStep(), 1e-12);
        std::vector<unsigned int> seeds;
        for (int seed = 1; seed <= runs; ++seed)
            seeds.push_back(static_cast<unsigned int>(seed));
        for (const auto &[name, seed] : failedBefore)
            if (name == scene)
                seeds.push_back(seed);
        for (const unsigned int seed : seeds)
        {
            PlanRequest request;
            request.planner = "Bezier";
            request.seed = seed;
            request.timeLimit = 10.0;
            if (certify)
                request.params = {{"certify", certify}};
            const PlanResult result = plan(problem, request);
            ASSERT_TRUE(result.solved) << scene << " seed " << seed;
            ++total;
            failures += result.recheckValid ? 0 : 1;
            EXPECT_TRUE(result.recheckValid) << scene << " seed " << seed << ": " << result.recheckMessage;
        }
    }
    std::cout << failures << " of " << total << " paths failed the re-check\n";
    // A point robot's motions are checked exactly (swept spheres): nothing to certify.
    EXPECT_EQ(PlanningProblem::load(pathlab::test::paperScene("astar_case1")).validityChecker()->certifiedRadius(),
              0.0);
}

TEST(Problem, CertificatesChangeNoLatticePath)
{
    // AStar and WorkspaceAStar check motions through DenseMotionCheck. With certificates it tries coarse ones
    // first (a certified motion is one that checkMotion() and the dense samples would pass too), and its dense
    // check certifies checkMotion()'s states and samples densely only the steps without a certificate at both
    // ends. Either way the answers are those of the plain check, so the paths are the very same, found with
    // fewer checks: AStar's dense checks (the path and its tightening) and WorkspaceAStar's short grid moves.
    for (const char *scene : {"bezier_case1", "astar_case1_arm"})
        for (const char *planner : {"AStar", "WorkspaceAStar"})
        {
            PlanResult results[2];
            for (const bool certified : {true, false})
            {
                const PlanningProblem problem = PlanningProblem::load(pathlab::test::paperScene(scene));
                if (!certified)
                    problem.validityChecker()->enableCertification(0.0, 0.0);
                PlanRequest request;
                request.planner = planner;
                request.timeLimit = 30.0;
                results[certified ? 0 : 1] = plan(problem, request);
                ASSERT_TRUE(results[certified ? 0 : 1].solved) << planner << " on " << scene;
            }
            EXPECT_EQ(results[0].jointPath, results[1].jointPath) << planner << " on " << scene;
            EXPECT_TRUE(results[0].recheckValid) << planner << " on " << scene;
            std::cout << planner << " on " << scene << ": " << results[0].collisionChecks
                      << " checks with certificates, " << results[1].collisionChecks << " without\n";
            EXPECT_LT(results[0].collisionChecks * 4, results[1].collisionChecks * 3) << planner << " on " << scene;
        }
}
