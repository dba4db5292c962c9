// Pose goals for any arm: the scene's `tool: {position, orientation, tolerances}`, numerical IK with restarts that
// respects the limits and rejects colliding solutions (self and scene) or says why there is none, and the goal
// forms planners get. Known answers on chain7 (tests/data/robots/chain7.urdf), whose forward kinematics is a
// product of elementary transforms computed here by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalStates.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneGeometry.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/ToolIk.h"
#include "pathlab/core/ToolPoseGoal.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

fs::path data(const std::string &relative)
{
    return fs::path(PATHLAB_TEST_DATA_DIR) / relative;
}

std::shared_ptr<const RobotModel> chain7()
{
    static const auto robot =
        std::make_shared<const RobotModel>(RobotModel::loadUrdfFile(data("robots/chain7.urdf"), "tcp"));
    return robot;
}

Eigen::Isometry3d tz(double d)
{
    return Eigen::Isometry3d(Eigen::Translation3d(0.0, 0.0, d));
}
Eigen::Isometry3d rz(double a)
{
    return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d ry(double a)
{
    return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()));
}

/// chain7's tool pose by hand (the product in its URDF's header comment).
Eigen::Isometry3d chain7Pose(const std::vector<double> &q)
{
    return tz(0.10) * rz(q[0]) * tz(0.24) * ry(q[1]) * tz(0.20) * rz(q[2]) * tz(0.20) * ry(q[3]) * tz(0.20) * rz(q[4]) *
           tz(0.20) * ry(q[5]) * tz(0.10) * rz(q[6]) * tz(0.06);
}

double rotationAngle(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
{
    return std::abs(Eigen::AngleAxisd(a * b.transpose()).angle());
}

Scene tableScene()
{
    return loadScene(data("scenes/chain7_table.yaml"));
}

/// The table scene's collision checker (self-collision matrix and obstacles as PlanningProblem builds them).
std::shared_ptr<const CollisionChecker> tableChecker()
{
    static const auto checker =
        std::make_shared<const CollisionChecker>(chain7(), collisionObstacles(tableScene()), CollisionSettings{});
    return checker;
}

/// A random configuration within the limits that collides with nothing in the table scene.
std::vector<double> randomFreeConfiguration(std::mt19937 &rng)
{
    const auto &joints = chain7()->joints();
    for (;;)
    {
        std::vector<double> q;
        for (const JointInfo &j : joints)
            q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
        if (!tableChecker()->inCollision(q.data()))
            return q;
    }
}

}  // namespace

TEST(PoseGoals, Chain7ForwardKinematicsMatchesTheProductByHand)
{
    std::mt19937 rng(7);
    for (int i = 0; i < 50; ++i)
    {
        std::vector<double> q;
        for (const JointInfo &j : chain7()->joints())
            q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
        const Eigen::Isometry3d expected = chain7Pose(q);
        const Eigen::Isometry3d actual = chain7()->toolPose(q.data());
        EXPECT_LT((expected.translation() - actual.translation()).norm(), 1e-12);
        EXPECT_LT(rotationAngle(expected.linear(), actual.linear()), 1e-9);
    }
    // Zero pose: 1.30 m straight up.
    EXPECT_LT(
        (chain7()->toolPose(std::vector<double>(7, 0.0).data()).translation() - Eigen::Vector3d(0, 0, 1.3)).norm(),
        1e-12);
}

TEST(PoseGoals, SceneReadsOrientationsAndTolerances)
{
    const Scene scene = tableScene();
    const auto &goal = std::get<ToolTarget>(scene.goal->value);
    ASSERT_TRUE(goal.orientation && goal.orientation->rpy);
    EXPECT_FALSE(goal.positionTolerance);
    // Saved and read back: the same scene.
    const fs::path file = fs::temp_directory_path() / "pathlab_pose_goal_roundtrip.yaml";
    Scene withQuaternion = scene;
    auto &tool = std::get<ToolTarget>(withQuaternion.goal->value);
    tool.orientation = ToolOrientation{std::nullopt, Eigen::Vector4d(0.0, 1.0, 0.0, 0.0)};
    tool.positionTolerance = 0.002;
    tool.orientationTolerance = 0.01;
    saveScene(withQuaternion, file);
    const Scene back = loadScene(file);
    fs::remove(file);
    ASSERT_TRUE(back.start && back.goal);
    EXPECT_EQ(std::get<ToolTarget>(back.goal->value), tool);
    EXPECT_EQ(std::get<ToolTarget>(back.start->value), std::get<ToolTarget>(scene.start->value));
    // A quaternion [x, y, z, w]: half a turn about y.
    EXPECT_LT(rotationAngle(std::get<ToolTarget>(back.goal->value).orientation->rotation(),
                            Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix()),
              1e-12);
}

TEST(PoseGoals, BadOrientationsAreLocatedErrors)
{
    const std::string head = "robot: {urdf: " + data("robots/chain7.urdf").string() +
                             ", tool_link: tcp}\nstart: {joints: [0, 0, 0, 0, 0, 0, 0]}\ngoal: {tool: {position: "
                             "[0.5, 0, 0.5], ";
    auto error = [&](const std::string &rest)
    {
        try
        {
            parseScene(head + rest + "}}\n", "pose.yaml", data("scenes"));
        }
        catch (const Error &e)
        {
            return std::string(e.what());
        }
        return std::string("no error");
    };
    EXPECT_NE(error("orientation: {rpy: [0, 0, 0], quaternion: [0, 0, 0, 1]}").find("exactly one"), std::string::npos);
    EXPECT_NE(error("orientation: {quaternion: [0, 0, 0, 2]}").find("unit quaternion"), std::string::npos);
    EXPECT_NE(error("orientation: {quaternion: [0, 0, 1]}").find("pose.yaml:3:"), std::string::npos);
    EXPECT_NE(error("pitch: 0, orientation: {rpy: [0, 0, 0]}").find("not both"), std::string::npos);
    EXPECT_NE(error("position_tolerance: -1").find("position_tolerance"), std::string::npos);
    EXPECT_NE(error("orientation: {rpy: [0, 0, 0]}, orientation_tolerance: 0").find("orientation_tolerance"),
              std::string::npos);
}

TEST(PoseGoals, HundredRandomReachablePosesAreSolvedCollisionFree)
{
    // N = 100 poses of random collision-free configurations (so each is reachable without collision). Each must
    // give a collision-free solution within 1e-4 m and 1e-3 rad, or a stated reason; at least 97 must be solved.
    ToolIkSettings settings;
    settings.solutions = 1;
    const ToolIk ik(chain7(), tableChecker(), settings);
    std::mt19937 rng(2024);
    int solved = 0;
    for (int i = 0; i < 100; ++i)
    {
        const std::vector<double> q = randomFreeConfiguration(rng);
        const Eigen::Isometry3d pose = chain7Pose(q);
        ToolPoseTarget target;
        target.position = pose.translation();
        target.orientation = pose.linear();
        const ToolIkResult r = ik.solve(target, std::vector<double>(7, 0.0));
        if (!r.ok())
        {
            EXPECT_NE(r.failure, ToolIkFailure::None) << "pose " << i;
            EXPECT_FALSE(r.message.empty()) << "pose " << i;
            continue;
        }
        ++solved;
        const std::vector<double> &s = r.solutions.front().q;
        const Eigen::Isometry3d reached = chain7Pose(s);
        EXPECT_LT((reached.translation() - pose.translation()).norm(), 1e-4) << "pose " << i;
        EXPECT_LT(rotationAngle(reached.linear(), pose.linear()), 1e-3) << "pose " << i;
        EXPECT_TRUE(chain7()->withinLimits(s.data())) << "pose " << i;
        EXPECT_FALSE(tableChecker()->inCollision(s.data())) << "pose " << i;
    }
    EXPECT_GE(solved, 97);
}

TEST(PoseGoals, PositionOnlyTargetsLeaveTheOrientationFree)
{
    const ToolIk ik(chain7(), tableChecker());
    ToolPoseTarget target;
    target.position = Eigen::Vector3d(0.45, -0.2, 0.35);
    const ToolIkResult r = ik.solve(target, std::vector<double>(7, 0.0));
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_GT(r.solutions.size(), 1u) << "a 7-joint arm reaches a point in many ways";
    for (const ToolIkSolution &s : r.solutions)
    {
        EXPECT_LT((chain7Pose(s.q).translation() - target.position).norm(), 1e-4);
        EXPECT_FALSE(tableChecker()->inCollision(s.q.data()));
    }
    // Distinct, nearest to the seed first.
    for (std::size_t i = 1; i < r.solutions.size(); ++i)
    {
        EXPECT_GE(ik.jointDistance(r.solutions[i].q, r.solutions[0].q), ik.settings().distinctDistance);
        EXPECT_GE(ik.jointDistance(r.solutions[i].q, std::vector<double>(7, 0.0)),
                  ik.jointDistance(r.solutions[i - 1].q, std::vector<double>(7, 0.0)));
    }
}

TEST(PoseGoals, SelfCollidingSolutionsAreRejected)
{
    // Seeds that self-collide and reach their own pose: run 0 converges on the spot (the seed is a solution) and
    // must be rejected, naming the links; solve() then returns a free solution of another run or says the pose is
    // only reachable in collision. chain7's thin links self-collide rarely, and then mostly with the hand in the
    // base (about 12 in 20,000 random configurations), which no other configuration avoids.
    std::mt19937 rng(11);
    const auto &joints = chain7()->joints();
    // The robot alone (no obstacles), so only self-collision can reject a solution.
    const auto selfChecker =
        std::make_shared<const CollisionChecker>(chain7(), std::vector<Obstacle>{}, CollisionSettings{});
    ToolIkSettings settings;
    settings.solutions = 1;
    settings.attempts = 16;
    const ToolIk ik(chain7(), selfChecker, settings);
    int cases = 0;
    for (int tries = 0; tries < 20000 && cases < 4; ++tries)
    {
        std::vector<double> q;
        for (const JointInfo &j : joints)
            q.push_back(std::uniform_real_distribution<double>(j.lower, j.upper)(rng));
        const CollisionReport self = selfChecker->check(q.data());
        if (!self.collision)
            continue;
        ++cases;
        ASSERT_TRUE(self.pairs.front().self);
        const Eigen::Isometry3d pose = chain7Pose(q);
        ToolPoseTarget target;
        target.position = pose.translation();
        target.orientation = pose.linear();
        CollisionReport hit;
        EXPECT_FALSE(ik.run(target, q, 0, &hit)) << "run 0 converges on the self-colliding seed";
        ASSERT_TRUE(hit.collision);
        EXPECT_TRUE(hit.pairs.front().self);
        const ToolIkResult r = ik.solve(target, q);
        EXPECT_GE(r.colliding, 1);
        if (r.ok())
        {
            EXPECT_NE(r.solutions.front().attempt, 0);
            EXPECT_FALSE(selfChecker->inCollision(r.solutions.front().q.data()));
            continue;
        }
        EXPECT_EQ(r.failure, ToolIkFailure::InCollision);
        EXPECT_NE(r.message.find("only reachable in collision"), std::string::npos) << r.message;
        EXPECT_NE(r.message.find("hits link"), std::string::npos) << r.message;
    }
    EXPECT_EQ(cases, 4) << "four self-colliding seeds";
}

TEST(PoseGoals, UnreachableTargetsSayWhy)
{
    const ToolIk ik(chain7(), tableChecker());
    ToolPoseTarget far;
    far.position = Eigen::Vector3d(2.0, 0.0, 0.5);
    const ToolIkResult out = ik.solve(far, std::vector<double>(7, 0.0));
    ASSERT_FALSE(out.ok());
    EXPECT_EQ(out.failure, ToolIkFailure::OutOfReach);
    EXPECT_NE(out.message.find("out of reach"), std::string::npos) << out.message;
    EXPECT_NE(out.message.find("'a1'"), std::string::npos) << out.message;

    // Inside the scene's block (0.5, 0, 0.15), 0.2 × 0.2 × 0.3 m: only reachable in collision.
    ToolPoseTarget inside;
    inside.position = Eigen::Vector3d(0.5, 0.0, 0.2);
    const ToolIkResult hit = ik.solve(inside, std::vector<double>(7, 0.0));
    ASSERT_FALSE(hit.ok());
    EXPECT_EQ(hit.failure, ToolIkFailure::InCollision);
    EXPECT_NE(hit.message.find("only reachable in collision"), std::string::npos) << hit.message;
    EXPECT_NE(hit.message.find("block"), std::string::npos) << hit.message;

    // Close, but pointing where the joint limits do not let it (straight up above the wrist, tool turned down).
    ToolPoseTarget twisted;
    twisted.position = Eigen::Vector3d(0.0, 0.0, 1.25);
    twisted.orientation = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
    const ToolIkResult limit = ik.solve(twisted, std::vector<double>(7, 0.0));
    ASSERT_FALSE(limit.ok());
    EXPECT_EQ(limit.failure, ToolIkFailure::NotReached);
    EXPECT_NE(limit.message.find("not reached within the joint limits"), std::string::npos) << limit.message;
}

TEST(PoseGoals, TheProblemSaysWhichSeedAndKeepsEverySolution)
{
    const PlanningProblem p = PlanningProblem::fromScene(tableScene());
    ASSERT_TRUE(p.usable()) << p.goalStatus().message;
    EXPECT_TRUE(p.toolPoseGoal());
    EXPECT_NE(p.goalStatus().ik.find("numerical IK from"), std::string::npos) << p.goalStatus().ik;
    ASSERT_GE(p.goalSolutions().size(), 2u);
    EXPECT_EQ(p.goalSolutions().front(), p.goal());
    const ToolPoseTarget target = ToolPoseTarget::fromScene(std::get<ToolTarget>(p.scene().goal->value));
    for (const auto &q : p.goalSolutions())
    {
        EXPECT_TRUE(target.reachedBy(p.robot().toolPose(q.data())));
        EXPECT_FALSE(p.collision().inCollision(q.data()));
    }
    // Sampling planners get the pose region, PathLab's planners the solved states.
    auto setup = p.makeSetup();
    EXPECT_NE(dynamic_cast<const ToolPoseGoal *>(setup->getGoal().get()), nullptr);
    auto astar = PlannerRegistry::global().allocate("AStar", p.spaceInformation());
    p.setGoalFor(*setup, *astar);
    const auto *states = dynamic_cast<const ompl::base::GoalStates *>(setup->getGoal().get());
    ASSERT_NE(states, nullptr);
    EXPECT_EQ(states->getStateCount(), p.goalSolutions().size());
    // The region samples the known solutions first, then finds more.
    auto region = std::dynamic_pointer_cast<ToolPoseGoal>(p.makeSetup()->getGoal());
    ompl::base::ScopedState<> s(p.spaceInformation());
    const std::size_t known = region->solutions().size();
    for (std::size_t i = 0; i < known + 3; ++i)
    {
        region->sampleGoal(s.get());
        EXPECT_TRUE(region->isSatisfied(s.get()));
        EXPECT_TRUE(p.spaceInformation()->isValid(s.get()));
    }
    EXPECT_GT(region->solutions().size(), known);
}

TEST(PoseGoals, PlannersReachThePose)
{
    const PlanningProblem p = PlanningProblem::fromScene(tableScene());
    const ToolPoseTarget target = ToolPoseTarget::fromScene(std::get<ToolTarget>(p.scene().goal->value));
    for (const std::string planner : {"RRTConnect", "Bezier", "AStar"})
    {
        PlanRequest request;
        request.planner = planner;
        request.timeLimit = 10.0;
        request.seed = 5;
        if (planner == "AStar")
            request.params = {{"heuristic_weight", "2"}};
        const PlanResult r = plan(p, request);
        ASSERT_TRUE(r.solved) << planner << ": " << r.status;
        EXPECT_TRUE(r.recheckValid) << planner << ": " << r.recheckMessage;
        EXPECT_TRUE(target.reachedBy(p.robot().toolPose(r.jointPath.back().data()))) << planner;
    }
}
