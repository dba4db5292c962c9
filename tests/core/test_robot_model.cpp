// RobotModel: the 5250 URDF (structure, limits, geometry), forward kinematics against Lab-Volt's own
// RoboCIM model and an independent naive chain, and one test per bad URDF.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/RobotModel.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

constexpr double kPi = 3.14159265358979323846;
const fs::path kUrdf = fs::path(PATHLAB_SOURCE_DIR) / "scenes/robots/labvolt5250/labvolt5250.urdf";
const fs::path kPoints = fs::path(PATHLAB_TEST_DATA_DIR) / "robocim_5250_points.tsv";

double deg(double d)
{
    return d * kPi / 180.0;
}

const RobotModel &robot()
{
    static const RobotModel model = RobotModel::loadUrdfFile(kUrdf, "tcp");
    return model;
}

/// Message of the Error thrown by @p f (fails the test when nothing or something else is thrown).
template <typename F>
std::string errorOf(F &&f)
{
    try
    {
        f();
    }
    catch (const Error &e)
    {
        return e.what();
    }
    catch (const std::exception &e)
    {
        ADD_FAILURE() << "expected pathlab::core::Error, got std::exception: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected pathlab::core::Error, nothing was thrown";
    return {};
}

/// Forward kinematics the slow, obvious way: parent pose * joint origin * joint motion, link by link.
Eigen::Isometry3d naivePose(const RobotModel &m, const Eigen::VectorXd &q, int linkIndex)
{
    const Link &link = m.links()[static_cast<std::size_t>(linkIndex)];
    if (link.parent < 0)
        return Eigen::Isometry3d::Identity();
    Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
    if (link.joint >= 0)
    {
        if (link.prismatic)
            motion.translation() = link.axis * q[link.joint];
        else
            motion.linear() = Eigen::AngleAxisd(q[link.joint], link.axis).toRotationMatrix();
    }
    return naivePose(m, q, link.parent) * link.jointOrigin * motion;
}

Eigen::VectorXd randomInLimits(const RobotModel &m, std::mt19937 &rng)
{
    Eigen::VectorXd q(static_cast<Eigen::Index>(m.dof()));
    for (std::size_t i = 0; i < m.dof(); ++i)
    {
        const JointInfo &j = m.joints()[i];
        q[static_cast<Eigen::Index>(i)] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
    }
    return q;
}

/// One row of tests/data/robocim_5250_points.tsv.
struct RoboCimPoint
{
    std::string name;
    double theta[5];
    Eigen::Vector3d position;
    double cart4;
    double cart5;
};

std::vector<RoboCimPoint> loadRoboCim()
{
    std::ifstream in(kPoints);
    EXPECT_TRUE(in) << "cannot read " << kPoints;
    std::vector<RoboCimPoint> points;
    std::string line;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line.rfind("name", 0) == 0)
            continue;
        std::istringstream row(line);
        RoboCimPoint p;
        row >> p.name >> p.theta[0] >> p.theta[1] >> p.theta[2] >> p.theta[3] >> p.theta[4] >> p.position.x() >>
            p.position.y() >> p.position.z() >> p.cart4 >> p.cart5;
        EXPECT_FALSE(row.fail()) << "bad row: " << line;
        points.push_back(p);
    }
    return points;
}

/// RoboCIM's joint values to this URDF's.
///
/// RoboCIM (standard D-H, T_i = Rz(θi) Tz(di) Tx(ai) Rx(αi)) and the URDF share θ1 (base), θ2 (upper arm
/// above horizontal), θ3 (elbow, relative) and θ5 (roll). They differ at the wrist pitch: RoboCIM's θ4 = 0
/// points the tool down, perpendicular to the forearm (its α4 = 90° turns the roll axis off the forearm),
/// while the URDF's zero pose is stretched straight, so q4 = θ4 − 90°. Their tool frames differ by a
/// fixed rotation (D-H x5 = URDF z, y5 = −y, z5 = x, the tool axis), which leaves the roll angle the same.
Eigen::VectorXd urdfFromRoboCim(const double theta[5])
{
    Eigen::VectorXd q(5);
    q << theta[0], theta[1], theta[2], theta[3] - kPi / 2, theta[4];
    return q;
}

/// RoboCIM's own forward kinematics, from the D-H table in the TSV header.
Eigen::Isometry3d roboCimForward(const double theta[5])
{
    const double a[5] = {0.003, 0.361, 0.2278, 0.0, 0.0};
    const double d[5] = {0.3835, 0.0, 0.0, 0.0, 0.165};
    const double alpha[5] = {kPi / 2, 0.0, 0.0, kPi / 2, 0.0};
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 5; ++i)
    {
        t = t * Eigen::AngleAxisd(theta[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(a[i], 0.0, d[i]) *
            Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX());
    }
    return t;
}

double wrap(double a)
{
    return std::remainder(a, 2 * kPi);
}

std::string minimalUrdf(const std::string &body)
{
    return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "</robot>\n";
}

const std::string kTwoLinks = R"(
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="1"/>
  </joint>
)";

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// The 5250 URDF
// ---------------------------------------------------------------------------------------------------------

TEST(RobotModel5250, StructureAndOrder)
{
    const RobotModel &m = robot();
    EXPECT_EQ(m.name(), "labvolt5250");
    ASSERT_EQ(m.dof(), 5u);
    const char *names[] = {"base", "shoulder", "elbow", "wrist_pitch", "wrist_roll"};
    for (std::size_t i = 0; i < 5; ++i)
    {
        EXPECT_EQ(m.joints()[i].name, names[i]);
        EXPECT_EQ(m.jointIndex(names[i]), static_cast<int>(i));
        EXPECT_FALSE(m.joints()[i].continuous);
    }
    EXPECT_EQ(m.links().front().name, "base_link");
    EXPECT_EQ(m.links()[static_cast<std::size_t>(m.toolLink())].name, "tcp");
    for (const char *name :
         {"turret", "upper_arm", "forearm", "wrist", "roll_link", "gripper_body", "finger_left", "finger_right", "tcp"})
        EXPECT_GE(m.linkIndex(name), 0) << name;
    EXPECT_EQ(m.linkIndex("no_such_link"), -1);
    // Parents first.
    for (std::size_t i = 1; i < m.links().size(); ++i)
    {
        EXPECT_GE(m.links()[i].parent, 0);
        EXPECT_LT(m.links()[i].parent, static_cast<int>(i));
    }
    // Tool chain: base_link ... roll_link, tcp.
    ASSERT_GE(m.toolChain().size(), 2u);
    EXPECT_EQ(m.toolChain().front(), 0);
    EXPECT_EQ(m.toolChain().back(), m.toolLink());
    EXPECT_EQ(m.urdfPath(), fs::absolute(kUrdf).lexically_normal());
}

TEST(RobotModel5250, LimitsAsDocumented)
{
    const auto &j = robot().joints();
    const double lower[] = {-155, -30, -130, -100, -180};
    const double upper[] = {155, 120, 100, 100, 180};
    const double velocity[] = {90, 90, 90, 90, 180};
    for (std::size_t i = 0; i < 5; ++i)
    {
        EXPECT_NEAR(j[i].lower, deg(lower[i]), 1e-5) << j[i].name;
        EXPECT_NEAR(j[i].upper, deg(upper[i]), 1e-5) << j[i].name;
        EXPECT_NEAR(j[i].velocity, deg(velocity[i]), 1e-5) << j[i].name;
        EXPECT_TRUE(j[i].accelerationFromUrdf) << j[i].name;
        EXPECT_NEAR(j[i].acceleration, 2.0 * j[i].velocity, 1e-5) << j[i].name;
    }
}

TEST(RobotModel5250, ZeroPoseStretchedForward)
{
    const RobotModel &m = robot();
    const Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
    const Eigen::Isometry3d tool = m.toolPose(q);
    EXPECT_NEAR((tool.translation() - Eigen::Vector3d(0.003 + 0.361 + 0.2278 + 0.165, 0, 0.3835)).norm(), 0, 1e-12);
    EXPECT_TRUE(tool.linear().isApprox(Eigen::Matrix3d::Identity(), 1e-12));
    // Shoulder, elbow and pitch axes all at the shoulder height.
    const auto poses = m.linkPoses(q);
    for (const char *name : {"upper_arm", "forearm", "wrist"})
        EXPECT_NEAR(poses[static_cast<std::size_t>(m.linkIndex(name))].translation().z(), 0.3835, 1e-12) << name;
    // Positive shoulder raises the arm (axis -y).
    Eigen::VectorXd up = q;
    up[1] = 0.3;
    EXPECT_GT(m.toolPose(up).translation().z(), 0.3835 + 0.1);
}

TEST(RobotModel5250, GeometryPrimitivesAndColours)
{
    const RobotModel &m = robot();
    for (const Link &link : m.links())
    {
        if (link.name == "tcp")
        {
            EXPECT_TRUE(link.collision.empty());
            continue;
        }
        EXPECT_FALSE(link.collision.empty()) << link.name;
        EXPECT_EQ(link.collision.size(), link.visual.size()) << link.name;
        for (const LinkGeometry &g : link.visual)
            EXPECT_NE(g.rgba, Eigen::Vector4f(0.7f, 0.7f, 0.7f, 1.0f)) << link.name << " has no material colour";
    }
}

namespace
{

std::shared_ptr<fcl::CollisionGeometryd> fclShape(const Shape &s)
{
    switch (s.type)
    {
        case ShapeType::Box:
            return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
        case ShapeType::Sphere:
            return std::make_shared<fcl::Sphered>(s.radius);
        case ShapeType::Cylinder:
            return std::make_shared<fcl::Cylinderd>(s.radius, s.length);
        case ShapeType::Mesh:  // the robots of these tests have primitives only
        case ShapeType::Cone:
            break;
    }
    return nullptr;
}

bool linksOverlap(const RobotModel &m, const std::vector<Eigen::Isometry3d> &poses, std::size_t a, std::size_t b)
{
    for (const LinkGeometry &ga : m.links()[a].collision)
        for (const LinkGeometry &gb : m.links()[b].collision)
        {
            fcl::CollisionObjectd oa(fclShape(ga.shape), poses[a] * ga.origin);
            fcl::CollisionObjectd ob(fclShape(gb.shape), poses[b] * gb.origin);
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(&oa, &ob, request, result) > 0)
                return true;
        }
    return false;
}

/// Largest distance from the base axis of a primitive's corners (cylinders: rim points).
double radialExtent(const Eigen::Isometry3d &pose, const Shape &s)
{
    std::vector<Eigen::Vector3d> points;
    if (s.type == ShapeType::Box)
    {
        for (int i = 0; i < 8; ++i)
            points.emplace_back((i & 1 ? 0.5 : -0.5) * s.size.x(), (i & 2 ? 0.5 : -0.5) * s.size.y(),
                                (i & 4 ? 0.5 : -0.5) * s.size.z());
    }
    else
    {
        const double half = s.type == ShapeType::Cylinder ? s.length / 2 : s.radius;
        for (int k = 0; k < 72; ++k)
            for (double z : {-half, half})
                points.emplace_back(s.radius * std::cos(k * kPi / 36), s.radius * std::sin(k * kPi / 36), z);
    }
    double r = 0.0;
    for (const auto &p : points)
    {
        const Eigen::Vector3d w = pose * p;
        r = std::max(r, std::hypot(w.x(), w.y()));
    }
    return r;
}

}  // namespace

// The brief for the geometry: only parent/child pairs touch at the zero pose, and the base and turret stay
// within r = 0.11 m of the base axis (the paper's obstacles stand at r >= ~0.15 m).
TEST(RobotModel5250, OnlyAdjacentLinksOverlapAtZeroPose)
{
    const RobotModel &m = robot();
    const auto poses = m.linkPoses(Eigen::VectorXd::Zero(5));
    int overlappingAdjacent = 0;
    for (std::size_t a = 0; a < m.links().size(); ++a)
        for (std::size_t b = a + 1; b < m.links().size(); ++b)
        {
            const bool adjacent =
                m.links()[b].parent == static_cast<int>(a) || m.links()[a].parent == static_cast<int>(b);
            const bool overlap = linksOverlap(m, poses, a, b);
            if (adjacent)
                overlappingAdjacent += overlap ? 1 : 0;
            else
                EXPECT_FALSE(overlap) << m.links()[a].name << " and " << m.links()[b].name;
        }
    EXPECT_GE(overlappingAdjacent, 5);  // the joints' neighbours do meet: the envelope has no gaps
}

TEST(RobotModel5250, BaseAndTurretWithinElevenCentimetres)
{
    const RobotModel &m = robot();
    std::mt19937 rng(3);
    for (int k = 0; k < 50; ++k)
    {
        const Eigen::VectorXd q = randomInLimits(m, rng);
        const auto poses = m.linkPoses(q);
        for (const char *name : {"base_link", "turret"})
        {
            const auto i = static_cast<std::size_t>(m.linkIndex(name));
            for (const LinkGeometry &g : m.links()[i].collision)
                EXPECT_LE(radialExtent(poses[i] * g.origin, g.shape), 0.11 + 1e-9) << name;
        }
    }
}

TEST(RobotModel5250, GripperPointingDownClearsForearm)
{
    // Forearm horizontal, pitch -90 deg: the gripper must not touch the forearm (not adjacent to it).
    const RobotModel &m = robot();
    Eigen::VectorXd q = Eigen::VectorXd::Zero(5);
    q[3] = -kPi / 2;
    const auto poses = m.linkPoses(q);
    const auto forearm = static_cast<std::size_t>(m.linkIndex("forearm"));
    for (const char *name : {"roll_link", "gripper_body", "finger_left", "finger_right"})
        EXPECT_FALSE(linksOverlap(m, poses, forearm, static_cast<std::size_t>(m.linkIndex(name)))) << name;
}

// ---------------------------------------------------------------------------------------------------------
// Forward kinematics
// ---------------------------------------------------------------------------------------------------------

// Acceptance: all 65 points stored in Lab-Volt's RoboCIM 5250 workcell, within 0.01 mm.
TEST(RobotModel5250, ForwardKinematicsReproducesRoboCimPoints)
{
    const RobotModel &m = robot();
    const auto points = loadRoboCim();
    ASSERT_EQ(points.size(), 65u);
    // D-H tool frame in URDF tool-frame coordinates (columns: D-H x5, y5, z5).
    Eigen::Matrix3d dhInTool;
    dhInTool << 0, 0, 1, 0, -1, 0, 1, 0, 0;
    double worst = 0.0;
    for (const auto &p : points)
    {
        const Eigen::VectorXd q = urdfFromRoboCim(p.theta);
        const Eigen::Isometry3d tool = m.toolPose(q);
        const double error = (tool.translation() - p.position).norm();
        worst = std::max(worst, error);
        EXPECT_LT(error, 1e-5) << p.name << ": " << error * 1e3 << " mm";

        // Orientation 1: equal to RoboCIM's D-H forward kinematics, up to the fixed frame change.
        const Eigen::Isometry3d dh = roboCimForward(p.theta);
        EXPECT_LT((dh.translation() - tool.translation()).norm(), 1e-9) << p.name;
        EXPECT_TRUE((tool.linear() * dhInTool).isApprox(dh.linear(), 1e-9)) << p.name;

        // Orientation 2: RoboCIM's stored angles. cart4 ~ pi/2 - tool pitch (pitch = elevation of the tool
        // axis), cart5 = roll - pi, with pitch and roll read back from the URDF's tool frame.
        const Eigen::Vector3d approach = tool.linear() * Eigen::Vector3d::UnitX();
        const double pitch = std::atan2(approach.z(), approach.x() * std::cos(q[0]) + approach.y() * std::sin(q[0]));
        const Eigen::Matrix3d arm =
            (Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, -Eigen::Vector3d::UnitY()))
                .toRotationMatrix();
        const Eigen::Matrix3d rollOnly = arm.transpose() * tool.linear();
        EXPECT_TRUE(rollOnly.col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-9)) << p.name;
        const double roll = std::atan2(rollOnly(2, 1), rollOnly(1, 1));
        // The roll matches to the file's 6 digits. The stored pitch is only close: it differs from
        // pi/2 - pitch by up to 1.4e-3 rad (point 'neutral'), exactly as much against RoboCIM's own D-H
        // model (whose rotation the URDF reproduces to 1e-9 above), so that is RoboCIM's value, not ours.
        EXPECT_NEAR(wrap(kPi / 2 - pitch - p.cart4), 0.0, 2e-3) << p.name;
        EXPECT_NEAR(wrap(roll - kPi - p.cart5), 0.0, 2e-5) << p.name;
    }
    RecordProperty("worst_mm", std::to_string(worst * 1e3));
    std::printf("RoboCIM points: worst position error %.5f mm\n", worst * 1e3);
}

TEST(RobotModel5250, FastForwardKinematicsMatchesNaiveChain)
{
    const RobotModel &m = robot();
    std::mt19937 rng(7);
    std::vector<Eigen::Isometry3d> poses(m.links().size());
    for (int k = 0; k < 2000; ++k)
    {
        const Eigen::VectorXd q = randomInLimits(m, rng);
        m.linkPoses(q.data(), poses.data());
        for (std::size_t i = 0; i < poses.size(); ++i)
            ASSERT_TRUE(poses[i].matrix().isApprox(naivePose(m, q, static_cast<int>(i)).matrix(), 1e-12))
                << m.links()[i].name;
        ASSERT_TRUE(m.toolPose(q).matrix().isApprox(poses[static_cast<std::size_t>(m.toolLink())].matrix(), 1e-12));
        ASSERT_EQ(m.toolPosition(q.data()), m.toolPose(q).translation());
    }
}

// toolPosition() skips the rotations when the tool chain only translates (point robots). A chain of prismatic
// joints with offsets gets the same bits as toolPose(); one whose fixed origin rotates must not take that path
// (the second axis would then point elsewhere), and still agrees with the naive chain.
TEST(RobotModel, ToolPositionOfTranslatingChains)
{
    const auto chain = [](const char *rpy)
    {
        return minimalUrdf(std::string(R"(
  <link name="root"/><link name="x"/><link name="xy"/><link name="tip"/>
  <joint name="slide_x" type="prismatic">
    <parent link="root"/><child link="x"/>
    <origin xyz="0.1 0.2 0.3" rpy="0 0 0"/><axis xyz="1 0 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="slide_y" type="prismatic">
    <parent link="x"/><child link="xy"/>
    <origin xyz="0.03 -0.04 0.05" rpy=")") +
                           rpy + R"("/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
  <joint name="tool" type="fixed">
    <parent link="xy"/><child link="tip"/>
    <origin xyz="0.007 0.008 -0.009"/>
  </joint>
)");
    };
    const RobotModel straight = RobotModel::loadUrdfString(chain("0 0 0"), "tip", "straight.urdf");
    const RobotModel turned = RobotModel::loadUrdfString(chain("0 0 0.7"), "tip", "turned.urdf");
    std::mt19937 rng(5);
    for (int k = 0; k < 500; ++k)
    {
        for (const RobotModel *m : {&straight, &turned})
        {
            const Eigen::VectorXd q = randomInLimits(*m, rng);
            ASSERT_EQ(m->toolPosition(q.data()), m->toolPose(q).translation()) << m->name();
            ASSERT_TRUE(m->toolPosition(q.data()).isApprox(naivePose(*m, q, m->toolLink()).translation(), 1e-12))
                << m->name();
        }
    }
    const double q[2] = {0.5, 0.25};
    EXPECT_TRUE(straight.toolPosition(q).isApprox(
        Eigen::Vector3d(0.1 + 0.03 + 0.007 + 0.5, 0.2 - 0.04 + 0.008 + 0.25, 0.3 + 0.05 - 0.009), 1e-15));
}

TEST(RobotModel5250, WithinLimits)
{
    const RobotModel &m = robot();
    double q[5] = {0, 0, 0, 0, 0};
    EXPECT_TRUE(m.withinLimits(q));
    q[2] = deg(-131);
    EXPECT_FALSE(m.withinLimits(q));
    q[2] = m.joints()[2].lower - 1e-12;
    EXPECT_TRUE(m.withinLimits(q));
    q[2] = m.joints()[2].lower - 1e-6;
    EXPECT_FALSE(m.withinLimits(q));
    EXPECT_TRUE(m.withinLimits(q, 1e-5));
    q[2] = std::nan("");
    EXPECT_FALSE(m.withinLimits(q));
}

// A tree with rotated origins, a general axis, a prismatic and a continuous joint: the fast path must agree
// with the naive chain, and joints must be numbered depth-first in file order.
TEST(RobotModel, GeneralTreeForwardKinematics)
{
    const std::string xml = minimalUrdf(R"(
  <link name="root"/>
  <link name="a"/><link name="a2"/><link name="b"/><link name="b2"/><link name="tip"/>
  <joint name="z_first" type="revolute">
    <parent link="root"/><child link="a"/>
    <origin xyz="0.1 0.2 0.3" rpy="0.3 -0.2 0.9"/><axis xyz="0.3 0.4 0.5"/>
    <limit lower="-2" upper="2" velocity="1" effort="1"/>
  </joint>
  <joint name="y_slide" type="prismatic">
    <parent link="a"/><child link="a2"/>
    <origin xyz="0 0.5 0" rpy="0 0 0"/><axis xyz="0 -1 0"/>
    <limit lower="-0.1" upper="0.4" velocity="0.5" effort="1"/>
  </joint>
  <joint name="fixed_tip" type="fixed">
    <parent link="a2"/><child link="tip"/>
    <origin xyz="0.05 0 0.02" rpy="0.1 0.2 0.3"/>
  </joint>
  <joint name="m_second_branch" type="continuous">
    <parent link="root"/><child link="b"/>
    <origin xyz="0 0 1" rpy="1.5707963 0 0"/><axis xyz="-1 0 0"/>
  </joint>
  <joint name="b_leaf" type="revolute">
    <parent link="b"/><child link="b2"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 0 -1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/>
  </joint>
)");
    const RobotModel m = RobotModel::loadUrdfString(xml, "tip", "tree.urdf");
    ASSERT_EQ(m.dof(), 4u);
    // Depth-first, children in file order (urdfdom itself keeps them sorted by name).
    EXPECT_EQ(m.joints()[0].name, "z_first");
    EXPECT_EQ(m.joints()[1].name, "y_slide");
    EXPECT_EQ(m.joints()[2].name, "m_second_branch");
    EXPECT_EQ(m.joints()[3].name, "b_leaf");
    EXPECT_TRUE(m.joints()[2].continuous);
    EXPECT_DOUBLE_EQ(m.joints()[2].lower, -kPi);
    EXPECT_DOUBLE_EQ(m.joints()[2].upper, kPi);
    EXPECT_FALSE(m.joints()[0].accelerationFromUrdf);
    EXPECT_DOUBLE_EQ(m.joints()[0].acceleration, kDefaultAccelerationPerVelocity * 1.0);
    EXPECT_DOUBLE_EQ(m.joints()[1].acceleration, kDefaultAccelerationPerVelocity * 0.5);

    std::mt19937 rng(11);
    std::vector<Eigen::Isometry3d> poses(m.links().size());
    for (int k = 0; k < 500; ++k)
    {
        const Eigen::VectorXd q = randomInLimits(m, rng);
        m.linkPoses(q.data(), poses.data());
        for (std::size_t i = 0; i < poses.size(); ++i)
            ASSERT_TRUE(poses[i].matrix().isApprox(naivePose(m, q, static_cast<int>(i)).matrix(), 1e-12))
                << m.links()[i].name;
        ASSERT_TRUE(m.toolPose(q).matrix().isApprox(naivePose(m, q, m.toolLink()).matrix(), 1e-12));
    }
}

TEST(RobotModel, AccelerationExtensionAttribute)
{
    const std::string xml = R"(<?xml version="1.0"?>
<robot name="acc" xmlns:pathlab="urn:pathlab:urdf">
  <link name="base"/><link name="arm"/>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="2" effort="1" pathlab:acceleration="7.5"/>
  </joint>
</robot>)";
    const RobotModel m = RobotModel::loadUrdfString(xml, "arm");
    EXPECT_TRUE(m.joints()[0].accelerationFromUrdf);
    EXPECT_DOUBLE_EQ(m.joints()[0].acceleration, 7.5);
    EXPECT_DOUBLE_EQ(m.joints()[0].velocity, 2.0);
}

// ---------------------------------------------------------------------------------------------------------
// Bad URDFs: one line naming the file and the link or joint
// ---------------------------------------------------------------------------------------------------------

TEST(RobotModelErrors, MissingFile)
{
    const std::string msg = errorOf([] { RobotModel::loadUrdfFile("/nonexistent/dir/robot.urdf", "tcp"); });
    EXPECT_NE(msg.find("/nonexistent/dir/robot.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("cannot open URDF file"), std::string::npos) << msg;
}

TEST(RobotModelErrors, DirectoryInsteadOfFile)
{
    const std::string msg = errorOf([] { RobotModel::loadUrdfFile(PATHLAB_TEST_DATA_DIR, "tcp"); });
    EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
}

TEST(RobotModelErrors, MalformedXmlWithLine)
{
    const std::string xml = "<?xml version=\"1.0\"?>\n<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n";
    testing::internal::CaptureStderr();
    const std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "a", "bad.urdf"); });
    const std::string console = testing::internal::GetCapturedStderr();
    EXPECT_EQ(msg.rfind("bad.urdf:", 0), 0u) << msg;
    EXPECT_NE(msg.find("malformed XML"), std::string::npos) << msg;
    EXPECT_TRUE(msg.find("bad.urdf:3:") == 0 || msg.find("bad.urdf:4:") == 0) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(console.empty()) << console;
}

TEST(RobotModelErrors, NotARobot)
{
    const std::string msg = errorOf([] { RobotModel::loadUrdfString("<world/>", "a", "w.urdf"); });
    EXPECT_NE(msg.find("root element must be <robot>"), std::string::npos) << msg;
    const std::string empty = errorOf([] { RobotModel::loadUrdfString("", "a", "e.urdf"); });
    EXPECT_NE(empty.find("e.urdf"), std::string::npos) << empty;
}

TEST(RobotModelErrors, MissingToolLink)
{
    const std::string msg = errorOf([] { RobotModel::loadUrdfString(minimalUrdf(kTwoLinks), "tool0", "two.urdf"); });
    EXPECT_NE(msg.find("two.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("tool link 'tool0' not found"), std::string::npos) << msg;
    EXPECT_NE(msg.find("base, arm"), std::string::npos) << msg;
    // And on the real file.
    const std::string real = errorOf([] { RobotModel::loadUrdfFile(kUrdf, "gripper_tip"); });
    EXPECT_NE(real.find("labvolt5250.urdf"), std::string::npos) << real;
    EXPECT_NE(real.find("tool link 'gripper_tip'"), std::string::npos) << real;
}

// Issue 15: meshes are read now; one that cannot be found names the file, the link, the element and the URI.
TEST(RobotModelErrors, MeshGeometry)
{
    const std::string xml = minimalUrdf(R"(
  <link name="base"/>
  <link name="arm">
    <visual><geometry><mesh filename="package://x/arm.stl"/></geometry></visual>
  </link>
  <joint name="j1" type="fixed"><parent link="base"/><child link="arm"/></joint>
)");
    UrdfLoadOptions options;
    options.packages = PackagePath{};  // no folders, whatever the environment says
    const std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "mesh.urdf", options); });
    EXPECT_EQ(msg.rfind("mesh.urdf: link 'arm' <visual> mesh: cannot resolve 'package://x/arm.stl': no package 'x'", 0),
              0u)
        << msg;
}

TEST(RobotModelErrors, RevoluteWithoutLimits)
{
    const std::string xml = minimalUrdf(R"(
  <link name="base"/><link name="arm"/>
  <joint name="elbow" type="revolute">
    <parent link="base"/><child link="arm"/><axis xyz="0 0 1"/>
  </joint>
)");
    const std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "nolimit.urdf"); });
    EXPECT_EQ(msg.rfind("nolimit.urdf:5:", 0), 0u) << msg;
    EXPECT_NE(msg.find("joint 'elbow'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("<limit>"), std::string::npos) << msg;
}

TEST(RobotModelErrors, NanAndInfiniteValues)
{
    std::string xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("0 0 0.1"), 7, "0 nan 0.1");
    std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "nan.urdf"); });
    EXPECT_NE(msg.find("nan.urdf:"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint 'j1' <origin xyz>"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'nan' is not a finite number"), std::string::npos) << msg;

    xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("upper=\"1\""), 9, "upper=\"inf\"");
    msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "inf.urdf"); });
    EXPECT_NE(msg.find("joint 'j1' <limit upper>"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'inf' is not a finite number"), std::string::npos) << msg;

    xml =
        minimalUrdf(R"(<link name="base"><collision><geometry><box size="1 1e999 1"/></geometry></collision></link>)");
    msg = errorOf([&] { RobotModel::loadUrdfString(xml, "base", "huge.urdf"); });
    EXPECT_NE(msg.find("link 'base' <box size>"), std::string::npos) << msg;
}

TEST(RobotModelErrors, WrongNumberCountAndMissingLimitAttributes)
{
    std::string xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("0 0 0.1"), 7, "0 0.1");
    std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "count.urdf"); });
    EXPECT_EQ(msg.rfind("count.urdf:8:", 0), 0u) << msg;
    EXPECT_NE(msg.find("joint 'j1' <origin xyz>: expected 3 numbers, got 2"), std::string::npos) << msg;

    xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find(" effort=\"1\""), 11, "");
    msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "effort.urdf"); });
    EXPECT_NE(msg.find("joint 'j1' <limit>: missing attribute 'effort'"), std::string::npos) << msg;

    xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("velocity=\"2\""), 12, "velocity=\"fast\"");
    msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "word.urdf"); });
    EXPECT_NE(msg.find("joint 'j1' <limit velocity>: 'fast' is not a finite number"), std::string::npos) << msg;
}

TEST(RobotModelErrors, UrdfdomRejectionIsOneQuietLine)
{
    // Well-formed XML that urdfdom rejects: the joint's child link does not exist.
    std::string xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("<child link=\"arm\"/>"), 19, "<child link=\"ghost\"/>");
    testing::internal::CaptureStderr();
    const std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "ghost.urdf"); });
    const std::string console = testing::internal::GetCapturedStderr();
    EXPECT_EQ(msg.rfind("ghost.urdf: invalid URDF:", 0), 0u) << msg;
    EXPECT_NE(msg.find("ghost"), std::string::npos) << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    EXPECT_TRUE(console.empty()) << "urdfdom printed: " << console;
}

TEST(RobotModelErrors, UnsupportedJointTypeAndBadLimits)
{
    std::string xml = minimalUrdf(R"(
  <link name="base"/><link name="arm"/>
  <joint name="free" type="floating"><parent link="base"/><child link="arm"/></joint>
)");
    std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "float.urdf"); });
    EXPECT_NE(msg.find("joint 'free'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("floating joints are not supported"), std::string::npos) << msg;

    xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("lower=\"-1\""), 10, "lower=\"2\"");
    msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "inverted.urdf"); });
    EXPECT_NE(msg.find("joint 'j1' <limit>"), std::string::npos) << msg;
    EXPECT_NE(msg.find("is above upper"), std::string::npos) << msg;

    xml = minimalUrdf(kTwoLinks);
    xml.replace(xml.find("0 0 1"), 5, "0 0 0");
    msg = errorOf([&] { RobotModel::loadUrdfString(xml, "arm", "axis.urdf"); });
    EXPECT_NE(msg.find("joint 'j1' axis"), std::string::npos) << msg;
}

TEST(RobotModelErrors, NonPositiveGeometry)
{
    const std::string xml =
        minimalUrdf(R"(<link name="base"><collision><geometry><sphere radius="0"/></geometry></collision></link>)");
    const std::string msg = errorOf([&] { RobotModel::loadUrdfString(xml, "base", "zero.urdf"); });
    EXPECT_NE(msg.find("link 'base' <collision> sphere"), std::string::npos) << msg;
    EXPECT_NE(msg.find("radius must be positive"), std::string::npos) << msg;
}
