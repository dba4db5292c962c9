// The Franka Emika Panda as moveit_resources ships it (issue 15): URDF with STL and DAE meshes found through
// package://, the MoveIt SRDF's planning group, states, passive joints and disabled pairs, the mimic finger,
// forward kinematics against Franka's published D-H parameters, and a plan on the table-top scene.
// The robot's names appear only in this test and the scene: nothing in core knows them.

#include <cmath>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/PlanningGroup.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/Srdf.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

const fs::path kRobots = fs::path(PATHLAB_SOURCE_DIR) / "scenes/robots";
const fs::path kUrdf = kRobots / "panda_description/urdf/panda.urdf";
const fs::path kSrdf = kRobots / "panda_moveit_config/config/panda.srdf";
const fs::path kTableScene = fs::path(PATHLAB_SOURCE_DIR) / "scenes/panda/table_reach.yaml";

RobotModel loadPanda(const std::string &tool = "panda_link8")
{
    UrdfLoadOptions options;
    options.packages = PackagePath({kRobots});
    return RobotModel::loadUrdfFile(kUrdf, tool, options);
}

const PlanningProblem &tableProblem()
{
    static const PlanningProblem problem = PlanningProblem::load(kTableScene);
    return problem;
}

/// Franka's modified D-H parameters (Craig's convention): the flange pose of joint values @p q.
Eigen::Isometry3d dhFlange(const std::vector<double> &q)
{
    const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
    const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
    const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 7; ++i)
    {
        // T = RotX(alpha) * TransX(a) * RotZ(theta) * TransZ(d)
        Eigen::Isometry3d step = Eigen::Isometry3d::Identity();
        step.rotate(Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()));
        step.translate(Eigen::Vector3d(a[i], 0, 0));
        step.rotate(Eigen::AngleAxisd(q[static_cast<std::size_t>(i)], Eigen::Vector3d::UnitZ()));
        step.translate(Eigen::Vector3d(0, 0, d[i]));
        t = t * step;
    }
    t.translate(Eigen::Vector3d(0, 0, 0.107));  // the flange
    return t;
}

std::string errorOf(const std::function<void()> &f)
{
    try
    {
        f();
    }
    catch (const Error &e)
    {
        return e.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

}  // namespace

TEST(Panda, LoadsUnmodifiedFromItsPackageFolderWithSrdf)
{
    const PlanningProblem &p = tableProblem();
    EXPECT_EQ(p.planningGroup().name, "panda_arm");
    EXPECT_EQ(p.robot().dof(), 7u);
    // Seven arm joints and panda_finger_joint1; panda_finger_joint2 mimics it and is no variable.
    EXPECT_EQ(p.fullRobot().dof(), 8u);
    EXPECT_EQ(p.fullRobot().jointIndex("panda_finger_joint2"), -1);
    EXPECT_EQ(p.robot().links()[static_cast<std::size_t>(p.robot().toolLink())].name, "panda_link8");
    for (std::size_t j = 0; j < 7; ++j)
        EXPECT_EQ(p.robot().joints()[j].name, "panda_joint" + std::to_string(j + 1));
    // Every link has its collision STL and visual DAE, resolved through package://.
    std::size_t collisionTriangles = 0;
    std::size_t visualParts = 0;
    for (const Link &link : p.robot().links())
    {
        for (const LinkGeometry &g : link.collision)
        {
            ASSERT_EQ(g.shape.type, ShapeType::Mesh) << link.name;
            EXPECT_EQ(g.shape.meshUri.rfind("package://moveit_resources_panda_description/meshes/collision/", 0), 0u);
            collisionTriangles += g.shape.mesh->triangleCount();
        }
        for (const LinkGeometry &g : link.visual)
        {
            ASSERT_EQ(g.shape.type, ShapeType::Mesh) << link.name;
            for (const MeshPart &part : g.shape.mesh->parts)
            {
                EXPECT_TRUE(part.hasColor) << link.name;  // DAE materials
                EXPECT_EQ(part.normals.size(), part.positions.size());
                ++visualParts;
            }
        }
    }
    EXPECT_GT(collisionTriangles, 1000u);
    EXPECT_GT(visualParts, 10u);
    // Joints outside the group hold their defaults: the finger at 0 (its lower limit).
    EXPECT_EQ(p.planningGroup().held[7], 0.0);
    EXPECT_TRUE(p.usable());
}

// Acceptance: the tool pose of three states matches Franka's D-H parameters within 1e-6 m.
TEST(Panda, ForwardKinematicsMatchesFrankaDhParameters)
{
    const RobotModel &robot = tableProblem().robot();
    const std::vector<std::vector<double>> states = {
        {0, -0.785, 0, -2.356, 0, 1.571, 0.785},
        {0.5, 0.3, -0.4, -1.2, 0.7, 2.0, -1.1},
        {-2.0, 1.2, 2.5, -0.3, -2.6, 3.3, 2.8},
    };
    for (const auto &q : states)
    {
        const Eigen::Isometry3d expected = dhFlange(q);
        const Eigen::Isometry3d actual = robot.toolPose(q.data());
        EXPECT_LT((actual.translation() - expected.translation()).norm(), 1e-6)
            << actual.translation().transpose() << " vs " << expected.translation().transpose();
        EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-6);
    }
}

TEST(Panda, Finger2MimicsFinger1)
{
    const RobotModel robot = loadPanda();
    const int hand = robot.linkIndex("panda_hand");
    const int left = robot.linkIndex("panda_leftfinger");
    const int right = robot.linkIndex("panda_rightfinger");
    ASSERT_GE(right, 0);
    EXPECT_EQ(robot.links()[static_cast<std::size_t>(right)].joint, -1);
    EXPECT_EQ(robot.links()[static_cast<std::size_t>(right)].mimicOf, robot.jointIndex("panda_finger_joint1"));
    for (double opening : {0.0, 0.01, 0.035})
    {
        std::vector<double> q(robot.dof(), 0.0);
        q[static_cast<std::size_t>(robot.jointIndex("panda_finger_joint1"))] = opening;
        Eigen::VectorXd v = Eigen::Map<Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size()));
        const auto poses = robot.linkPoses(v);
        const Eigen::Isometry3d handPose = poses[static_cast<std::size_t>(hand)];
        const Eigen::Vector3d l = handPose.inverse() * poses[static_cast<std::size_t>(left)].translation();
        const Eigen::Vector3d r = handPose.inverse() * poses[static_cast<std::size_t>(right)].translation();
        // Joint 1 moves the left finger along +y by the opening; joint 2 (axis -y) the right one along -y.
        EXPECT_NEAR(l.y(), opening, 1e-12);
        EXPECT_NEAR(r.y(), -opening, 1e-12);
        EXPECT_NEAR(l.z(), 0.0584, 1e-12);
        EXPECT_NEAR(r.z(), 0.0584, 1e-12);
    }
}

TEST(Panda, GroupStatesResolveAndPassiveJointsAreNotPlanned)
{
    const RobotModel robot = loadPanda();
    const SrdfModel srdf = loadSrdfFile(kSrdf, robot);
    const PlanningGroup arm = makePlanningGroup(robot, &srdf, "panda_arm", {}, "test");
    EXPECT_EQ(arm.joints.size(), 7u);
    const std::vector<double> ready = groupStateValues(robot, srdf, arm, "ready");
    EXPECT_EQ(ready, (std::vector<double>{0, -0.785, 0, -2.356, 0, 1.571, 0.785}));
    // The hand group: panda_finger_joint1 only (joint2 is the mimic, and listed as passive).
    const PlanningGroup hand = makePlanningGroup(robot, &srdf, "hand", {}, "test");
    EXPECT_EQ(hand.joints, (std::vector<int>{robot.jointIndex("panda_finger_joint1")}));
    EXPECT_EQ(groupStateValues(robot, srdf, hand, "open"), (std::vector<double>{0.035}));
    // A subgroup union: arm and hand.
    EXPECT_EQ(makePlanningGroup(robot, &srdf, "panda_arm_hand", {}, "test").joints.size(), 8u);

    // A passive joint is held, not planned: panda_joint7 made passive leaves six planning joints.
    std::string text = readTextFile(kSrdf, "SRDF file");
    text.replace(text.find("</robot>"), 8, "<passive_joint name=\"panda_joint7\"/></robot>");
    const SrdfModel passive = parseSrdf(text, "passive.srdf", robot);
    const PlanningGroup six = makePlanningGroup(robot, &passive, "panda_arm", {{"panda_joint7", 0.5}}, "test");
    EXPECT_EQ(six.joints.size(), 6u);
    EXPECT_EQ(six.held[6], 0.5);
    const std::vector<double> full = six.expand(std::vector<double>{1, 2, 3, -1, 5, 1});
    EXPECT_EQ(full, (std::vector<double>{1, 2, 3, -1, 5, 1, 0.5, 0}));

    EXPECT_NE(errorOf([&] { groupStateValues(robot, srdf, arm, "folded"); })
                  .find("group 'panda_arm' of " + kSrdf.string() +
                        " has no state 'folded' (states: ready, extended, "
                        "transport)"),
              std::string::npos);
}

// The SRDF's disabled pairs are honoured: with the fingers closed they touch (the SRDF disables that pair,
// reason "Default"); a checker that ignores the SRDF's pairs finds the robot in collision with itself.
TEST(Panda, DisabledCollisionPairsAreHonoured)
{
    const PlanningProblem &p = tableProblem();
    const std::vector<double> ready = {0, -0.785, 0, -2.356, 0, 1.571, 0.785};
    EXPECT_FALSE(p.collision().inCollision(ready.data()));
    EXPECT_EQ(p.collision().settings().sampleMatrix, false);

    CollisionSettings ignoring;
    ignoring.sampleMatrix = false;  // every non-adjacent pair checked: the SRDF's list left out
    const CollisionChecker withoutSrdfPairs(p.robotPtr(), {}, ignoring);
    const CollisionReport report = withoutSrdfPairs.check(ready.data(), {true, true});
    ASSERT_TRUE(report.collision);
    bool fingers = false;
    for (const CollisionPair &pair : report.pairs)
        fingers |= pair.self && ((pair.link == "panda_leftfinger" && pair.other == "panda_rightfinger") ||
                                 (pair.link == "panda_rightfinger" && pair.other == "panda_leftfinger"));
    EXPECT_TRUE(fingers) << report.describe();
}

TEST(Panda, FrozenJointsStillCollide)
{
    // The planning model holds the finger joint at 0; its links are checked like any other.
    const PlanningProblem &p = tableProblem();
    const std::vector<double> q = {0, 0, 0, 0, 0, 1.571, 0.785};
    const std::vector<double> full = p.fullConfiguration(q.data());
    EXPECT_EQ(full.size(), 8u);
    const Eigen::VectorXd fq = Eigen::Map<const Eigen::VectorXd>(full.data(), 8);
    const Eigen::VectorXd pq = Eigen::Map<const Eigen::VectorXd>(q.data(), 7);
    const auto fullPoses = p.fullRobot().linkPoses(fq);
    const auto planPoses = p.robot().linkPoses(pq);
    for (std::size_t l = 0; l < fullPoses.size(); ++l)
        EXPECT_TRUE(fullPoses[l].isApprox(planPoses[l], 1e-12)) << p.robot().links()[l].name;
}

// Acceptance: RRTConnect plans the reach over the divider; the path passes the 10x re-check, and a second
// check on the whole robot (all eight joints, the SRDF's pairs) at 10x agrees.
TEST(Panda, RRTConnectReachesOverTheDivider)
{
    const PlanningProblem &p = tableProblem();
    // The straight joint-space line is blocked: the task needs planning.
    EXPECT_FALSE(recheckPath(p, {p.start(), p.goal()}).empty());
    PlanRequest request;
    request.planner = "RRTConnect";
    request.timeLimit = 5.0;
    const PlanResult result = plan(p, request);
    ASSERT_TRUE(result.solved) << result.status;
    EXPECT_TRUE(result.recheckValid) << result.recheckMessage;

    CollisionSettings settings;
    settings.sampleMatrix = false;
    for (const SrdfDisabledPair &pair : p.srdf()->disabledPairs)
        settings.disabledPairs.emplace_back(pair.link1, pair.link2);
    const CollisionChecker whole(p.fullRobotPtr(), collisionObstacles(p.scene()), settings);
    const double step = p.motionStep() / 10.0;
    int checked = 0;
    for (std::size_t s = 0; s + 1 < result.jointPath.size(); ++s)
    {
        const auto &a = result.jointPath[s];
        const auto &b = result.jointPath[s + 1];
        double d = 0.0;
        for (std::size_t j = 0; j < a.size(); ++j)
            d += (b[j] - a[j]) * (b[j] - a[j]);
        const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(d) / step)));
        std::vector<double> q(a.size());
        for (int k = 0; k <= n; ++k)
        {
            for (std::size_t j = 0; j < a.size(); ++j)
                q[j] = a[j] + (b[j] - a[j]) * k / n;
            ASSERT_FALSE(whole.inCollision(p.fullConfiguration(q.data()).data())) << "segment " << s << " step " << k;
            ++checked;
        }
    }
    EXPECT_GT(checked, 100);
}

TEST(Panda, SceneErrorsNameTheGroupAndTheState)
{
    const std::string base = readTextFile(kTableScene, "scene file");
    auto withLine = [&](const std::string &from, const std::string &to)
    {
        std::string s = base;
        s.replace(s.find(from), from.size(), to);
        return parseScene(s, kTableScene.string(), kTableScene.parent_path());
    };
    std::string msg = errorOf([&] { PlanningProblem::fromScene(withLine("group: panda_arm", "group: left_arm")); });
    EXPECT_NE(msg.find("robot.group: no planning group 'left_arm' in "
                       "package://moveit_resources_panda_moveit_config/config/panda.srdf (groups: panda_arm, hand, "
                       "panda_arm_hand)"),
              std::string::npos)
        << msg;
    const std::string start =
        base.substr(base.find("start:"), base.find('\n', base.find("start:")) - base.find("start:"));
    msg = errorOf([&] { PlanningProblem::fromScene(withLine(start, "start: {state: folded}")); });
    EXPECT_NE(msg.find("start.state: group 'panda_arm' of "), std::string::npos) << msg;
    EXPECT_NE(msg.find("has no state 'folded' (states: ready, extended, transport)"), std::string::npos) << msg;
}
