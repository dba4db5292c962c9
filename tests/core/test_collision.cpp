// CollisionChecker against known answers on a small three-link arm whose geometry makes every distance
// computable by hand, plus the Lab-Volt 5250 model for self-collision and thread safety.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <thread>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/RobotModel.h"

using namespace pathlab::core;

namespace
{

// Three 0.5 m links (boxes 0.5 x 0.05 x 0.05) in the plane z = 0.2, turning about z; a small base box on the
// floor. At q = 0 the arm lies along +x from x = 0 to 1.5.
const char *kStickArm = R"(<?xml version="1.0"?>
<robot name="stick">
  <link name="base"><collision><origin xyz="0 0 0.05"/><geometry><box size="0.1 0.1 0.1"/></geometry></collision></link>
  <link name="link1"><collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></collision></link>
  <link name="link2"><collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></collision></link>
  <link name="link3"><collision><origin xyz="0.25 0 0"/><geometry><box size="0.5 0.05 0.05"/></geometry></collision></link>
  <link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="link1"/><origin xyz="0 0 0.2"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="link1"/><child link="link2"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" velocity="1" effort="1"/></joint>
  <joint name="j3" type="revolute"><parent link="link2"/><child link="link3"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" velocity="1" effort="1"/></joint>
  <joint name="jtip" type="fixed"><parent link="link3"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
</robot>)";

std::shared_ptr<const RobotModel> stickArm()
{
    return std::make_shared<RobotModel>(RobotModel::loadUrdfString(kStickArm, "tip", "stick.urdf"));
}

Obstacle ball(const Eigen::Vector3d &centre, double radius, const std::string &name = "ball")
{
    Obstacle o;
    o.name = name;
    o.shape.type = ShapeType::Sphere;
    o.shape.radius = radius;
    o.pose.translation() = centre;
    return o;
}

bool hasPair(const CollisionReport &report, const std::string &link, const std::string &other)
{
    for (const auto &p : report.pairs)
        if ((p.link == link && p.other == other) || (p.self && p.link == other && p.other == link))
            return true;
    return false;
}

}  // namespace

TEST(Collision, ClearanceMatchesHandComputedDistance)
{
    // Ball of radius 0.1 at (1, 1, 0.2). At q = 0 the nearest robot point is (1, 0.025, 0.2) on link2's
    // side face: distance 1 - 0.025 - 0.1 = 0.875 m.
    CollisionChecker checker(stickArm(), {ball({1.0, 1.0, 0.2}, 0.1)});
    const double q[3] = {0, 0, 0};
    const DistanceReport d = checker.distance(q);
    EXPECT_NEAR(d.distance, 0.875, 1e-6);
    EXPECT_EQ(d.link, "link2");
    EXPECT_EQ(d.obstacle, "ball");
    EXPECT_NEAR(checker.clearance(q), 0.875, 1e-6);
    EXPECT_FALSE(checker.inCollision(q));
}

TEST(Collision, PaddingShrinksClearanceByThePadding)
{
    CollisionSettings settings;
    settings.padding = 0.1;
    CollisionChecker checker(stickArm(), {ball({1.0, 1.0, 0.2}, 0.1)}, settings);
    const double q[3] = {0, 0, 0};
    EXPECT_NEAR(checker.clearance(q), 0.775, 1e-6);
    // A ball 0.05 m from the bare link (surface y = 0.075 vs 0.025) overlaps the padded one (0.125).
    CollisionChecker near(stickArm(), {ball({1.0, 0.175, 0.2}, 0.1)}, settings);
    EXPECT_TRUE(near.inCollision(q));
    CollisionChecker bare(stickArm(), {ball({1.0, 0.175, 0.2}, 0.1)});
    EXPECT_FALSE(bare.inCollision(q));
}

TEST(Collision, ReportNamesTheLinkAndObstacle)
{
    // Turning j1 by 45 degrees points the arm at the ball: its centre is sqrt(2) = 1.414 m out, inside link3.
    CollisionChecker checker(stickArm(), {ball({1.0, 1.0, 0.2}, 0.1), ball({-1.0, -1.0, 0.2}, 0.1, "far")});
    const double q[3] = {M_PI / 4, 0, 0};
    EXPECT_TRUE(checker.inCollision(q));
    const CollisionReport report = checker.check(q, CollisionQuery{true, true});
    ASSERT_TRUE(report.collision);
    EXPECT_TRUE(hasPair(report, "link3", "ball"));
    EXPECT_FALSE(hasPair(report, "link3", "far"));
    EXPECT_EQ(report.describe(), "link 'link3' hits obstacle 'ball'");
    EXPECT_DOUBLE_EQ(checker.clearance(q), 0.0);
}

TEST(Collision, BoxAndCylinderObstacles)
{
    Obstacle box;
    box.name = "crate";
    box.shape.type = ShapeType::Box;
    box.shape.size = {0.2, 0.2, 0.2};
    box.pose.translation() =
        Eigen::Vector3d(0.75, 0.5, 0.2);  // 0.4 from the link's far side (0.5 - 0.1 - 0.025 = 0.375)
    Obstacle post;
    post.name = "post";
    post.shape.type = ShapeType::Cylinder;
    post.shape.radius = 0.05;
    post.shape.length = 1.0;
    post.pose.translation() = Eigen::Vector3d(0.25, -0.5, 0.5);  // vertical; 0.5 - 0.05 - 0.025 = 0.425 from link1
    CollisionChecker checker(stickArm(), {box, post});
    const double q[3] = {0, 0, 0};
    const DistanceReport d = checker.distance(q);
    EXPECT_NEAR(d.distance, 0.375, 1e-6);
    EXPECT_EQ(d.obstacle, "crate");
    // Swing link2 and link3 up by 90 degrees at j2: link2 then runs from (0.5, 0) to (0.5, 0.5) and its side
    // face at x = 0.525 still clears the crate (x from 0.65); link3 turns back to -x and ends at (0, 0.5).
    const double up[3] = {0, M_PI / 2, M_PI / 2};
    const CollisionReport report = checker.check(up, CollisionQuery{true, true});
    EXPECT_FALSE(hasPair(report, "link2", "crate"));
    EXPECT_FALSE(checker.inCollision(q));
}

TEST(Collision, SelfCollisionMatrixAndFolding)
{
    CollisionChecker checker(stickArm(), {});
    // base is on the floor, the links 0.1 m higher: base never meets link2 or link3.
    bool baseLink2Never = false, link1Link2Adjacent = false;
    for (const auto &p : checker.disabledPairs())
    {
        if (p.first == "base" && p.second == "link2")
            baseLink2Never = p.reason == DisabledReason::Never;
        if (p.first == "link1" && p.second == "link2")
            link1Link2Adjacent = p.reason == DisabledReason::Adjacent;
    }
    EXPECT_TRUE(baseLink2Never);
    EXPECT_TRUE(link1Link2Adjacent);
    // link1 and link3 can meet: the pair stays checked.
    bool checked = false;
    for (const auto &[a, b] : checker.selfCheckedPairs())
        checked |= checker.robot().links()[a].name == "link1" && checker.robot().links()[b].name == "link3";
    EXPECT_TRUE(checked);
    // Folding j2 and j3 by 170 degrees each brings link3 back across link1 (it crosses y = 0 near x = 0.24).
    const double folded[3] = {0, 170 * M_PI / 180, 170 * M_PI / 180};
    const CollisionReport report = checker.check(folded);
    ASSERT_TRUE(report.collision);
    EXPECT_TRUE(report.pairs.front().self);
    EXPECT_TRUE(hasPair(report, "link1", "link3"));
    const double straight[3] = {0, 0, 0};
    EXPECT_FALSE(checker.inCollision(straight));
}

TEST(Collision, DeclaredPairsAreDisabledAndUnknownLinksRejected)
{
    CollisionSettings settings;
    settings.disabledPairs = {{"link1", "link3"}};
    CollisionChecker checker(stickArm(), {}, settings);
    const double folded[3] = {0, 170 * M_PI / 180, 170 * M_PI / 180};
    EXPECT_FALSE(checker.inCollision(folded));
    settings.disabledPairs = {{"link1", "elbow_typo"}};
    try
    {
        CollisionChecker bad(stickArm(), {}, settings);
        FAIL() << "expected an error";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("'elbow_typo'"), std::string::npos) << e.what();
    }
}

TEST(Collision, RejectsNegativePadding)
{
    CollisionSettings settings;
    settings.padding = -0.01;
    EXPECT_THROW(CollisionChecker(stickArm(), {}, settings), Error);
}

TEST(Collision, ConcurrentQueriesMatchSequentialOnes)
{
    auto robot = std::make_shared<RobotModel>(
        RobotModel::loadUrdfFile(PATHLAB_SOURCE_DIR "/scenes/robots/labvolt5250/labvolt5250.urdf", "tcp"));
    std::vector<Obstacle> obstacles = {ball({0.3, 0.1, 0.2}, 0.05, "a"), ball({0.25, -0.2, 0.35}, 0.08, "b"),
                                       ball({0.45, 0.25, 0.15}, 0.06, "c")};
    CollisionChecker checker(robot, obstacles);
    const std::size_t dof = robot->dof();
    std::mt19937 rng(7);
    const int n = 4000;
    std::vector<double> qs(n * dof);
    for (int i = 0; i < n; ++i)
        for (std::size_t j = 0; j < dof; ++j)
            qs[i * dof + j] =
                std::uniform_real_distribution<double>(robot->joints()[j].lower, robot->joints()[j].upper)(rng);
    std::vector<int> expectedHit(n);
    std::vector<double> expectedClearance(n);
    for (int i = 0; i < n; ++i)
    {
        expectedHit[i] = checker.inCollision(&qs[i * dof]);
        expectedClearance[i] = checker.clearance(&qs[i * dof]);
    }
    int collisions = 0;
    for (int h : expectedHit)
        collisions += h;
    // The sample must exercise both outcomes, or the comparison below proves little.
    EXPECT_GT(collisions, n / 50);
    EXPECT_LT(collisions, n - n / 50);

    std::vector<int> hit(n, -1);
    std::vector<double> clearance(n, -1);
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                for (int i = t; i < n; i += 4)
                {
                    hit[i] = checker.inCollision(&qs[i * dof]);
                    clearance[i] = checker.clearance(&qs[i * dof]);
                }
            });
    for (auto &thread : threads)
        thread.join();
    for (int i = 0; i < n; ++i)
    {
        ASSERT_EQ(hit[i], expectedHit[i]) << "sample " << i;
        ASSERT_DOUBLE_EQ(clearance[i], expectedClearance[i]) << "sample " << i;
    }
}

TEST(Collision, CapsuleSweepIsExactWhereSamplesStepOverAThinWall)
{
    // A wall 1 mm thick in the plane x = 0.5, spanning |y| <= 0.2, |z| <= 0.2.
    Obstacle wall;
    wall.name = "wall";
    wall.shape.type = ShapeType::Box;
    wall.shape.size = {0.001, 0.4, 0.4};
    wall.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
    CollisionChecker checker(stickArm(), {wall});
    const double r = 0.01;
    // Straight through it: both ends are far from the wall, and a 5 cm sampling would step over it.
    EXPECT_FALSE(checker.capsuleFree({0.2, 0.0, 0.0}, {0.8, 0.0, 0.0}, r));
    // Beside it: the capsule's surface passes 1e-4 m from the wall's edge at y = 0.2 (analytic), and touches
    // it once moved 2e-4 m closer.
    EXPECT_TRUE(checker.capsuleFree({0.2, 0.2 + r + 1e-4, 0.0}, {0.8, 0.2 + r + 1e-4, 0.0}, r));
    EXPECT_FALSE(checker.capsuleFree({0.2, 0.2 + r - 1e-4, 0.0}, {0.8, 0.2 + r - 1e-4, 0.0}, r));
    // Oblique, ending short of the wall face (x = 0.4995) by 1e-4 beyond the radius, and crossing it.
    EXPECT_TRUE(checker.capsuleFree({0.1, -0.1, 0.05}, {0.4995 - r - 1e-4, 0.1, 0.05}, r));
    EXPECT_FALSE(checker.capsuleFree({0.1, -0.1, 0.05}, {0.4995 - r + 1e-4, 0.1, 0.05}, r));
    // A zero-length sweep is the sphere.
    EXPECT_TRUE(checker.capsuleFree({0.4995 - r - 1e-4, 0.0, 0.0}, {0.4995 - r - 1e-4, 0.0, 0.0}, r));
    EXPECT_FALSE(checker.capsuleFree({0.4995 - r + 1e-4, 0.0, 0.0}, {0.4995 - r + 1e-4, 0.0, 0.0}, r));
}

TEST(Collision, CapsuleSweepAgreesWithDenseSamplingOfTheSphere)
{
    // Brute force: 400 random segments among three balls; the sphere sampled every 0.1 mm along each. A sweep
    // that samples find colliding must be colliding; a free-by-samples sweep may only disagree when it grazes
    // (distance within the 0.1 mm sampling gap).
    CollisionChecker checker(stickArm(), {ball({0.3, 0.0, 0.1}, 0.05, "a"), ball({0.0, 0.3, 0.1}, 0.08, "b"),
                                          ball({-0.2, -0.2, 0.2}, 0.04, "c")});
    const std::vector<std::pair<Eigen::Vector3d, double>> balls = {
        {{0.3, 0.0, 0.1}, 0.05}, {{0.0, 0.3, 0.1}, 0.08}, {{-0.2, -0.2, 0.2}, 0.04}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-0.45, 0.45);
    const double r = 0.02;
    int colliding = 0, grazing = 0;
    for (int i = 0; i < 400; ++i)
    {
        const Eigen::Vector3d a(u(rng), u(rng), 0.1 + 0.2 * u(rng)), b(u(rng), u(rng), 0.1 + 0.2 * u(rng));
        double nearest = std::numeric_limits<double>::infinity();  // closest sampled approach, surface to surface
        const int n = static_cast<int>(std::ceil((b - a).norm() / 1e-4));
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::Vector3d p = a + (b - a) * (static_cast<double>(k) / n);
            for (const auto &[c, rb] : balls)
                nearest = std::min(nearest, (p - c).norm() - rb - r);
        }
        const bool free = checker.capsuleFree(a, b, r);
        if (nearest < 0.0)
        {
            ++colliding;
            EXPECT_FALSE(free) << "segment " << i << " collides at a sample, the sweep says free";
        }
        else if (!free)
        {
            ++grazing;
            EXPECT_LT(nearest, 1e-4) << "segment " << i << " is " << nearest << " m clear, the sweep says colliding";
        }
    }
    EXPECT_GT(colliding, 40);  // the test exercises both outcomes
    EXPECT_LT(colliding, 360);
}

namespace
{

std::shared_ptr<fcl::CollisionGeometryd> fclShape(const Shape &shape)
{
    switch (shape.type)
    {
        case ShapeType::Box:
            return std::make_shared<fcl::Boxd>(shape.size);
        case ShapeType::Sphere:
            return std::make_shared<fcl::Sphered>(shape.radius);
        case ShapeType::Cylinder:
            return std::make_shared<fcl::Cylinderd>(shape.radius, shape.length);
        default:
            return nullptr;
    }
}

}  // namespace

namespace
{

std::shared_ptr<const RobotModel> labVolt5250()
{
    return std::make_shared<RobotModel>(
        RobotModel::loadUrdfFile(PATHLAB_SOURCE_DIR "/scenes/robots/labvolt5250/labvolt5250.urdf", "tcp"));
}

/// Six walls and posts around the 5250, turned at odd angles.
std::vector<Obstacle> turnedWallsAndPosts(std::mt19937 &rng)
{
    std::vector<Obstacle> obstacles;
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int i = 0; i < 6; ++i)
    {
        Obstacle o;
        o.name = "o" + std::to_string(i);
        if (i % 2 == 0)
        {
            o.shape.type = ShapeType::Box;
            o.shape.size = {0.2 + 0.2 * unit(rng), 0.008 + 0.02 * unit(rng), 0.1 + 0.3 * unit(rng)};
        }
        else
        {
            o.shape.type = ShapeType::Cylinder;
            o.shape.radius = 0.01 + 0.03 * unit(rng);
            o.shape.length = 0.2 + 0.3 * unit(rng);
        }
        const double r = 0.3 + 0.3 * unit(rng), a = 2.0 * M_PI * unit(rng);
        o.pose.translation() = Eigen::Vector3d(r * std::cos(a), r * std::sin(a), 0.15 + 0.35 * unit(rng));
        o.pose.linear() = (Eigen::AngleAxisd(2.0 * M_PI * unit(rng), Eigen::Vector3d::UnitZ()) *
                           Eigen::AngleAxisd(M_PI * unit(rng), Eigen::Vector3d::UnitX()))
                              .toRotationMatrix();
        obstacles.push_back(o);
    }
    return obstacles;
}

}  // namespace

TEST(Collision, AgreesWithPairwiseFclOnRotatedObstacles)
{
    // The checker's answer (broad phase, its OBB test, narrow phase) against plain fcl::collide() of every
    // collision element of the 5250 with every obstacle, in 3,000 random configurations among walls and posts
    // turned at odd angles, where world AABBs are loose and near misses are many.
    auto robot = labVolt5250();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const std::vector<Obstacle> obstacles = turnedWallsAndPosts(rng);
    CollisionSettings settings;
    settings.selfCollision = false;  // the obstacles are the point here
    CollisionChecker checker(robot, obstacles, settings);

    std::vector<fcl::CollisionObjectd> obstacleObjects;
    for (const Obstacle &o : obstacles)
        obstacleObjects.emplace_back(fclShape(o.shape), o.pose.linear(), o.pose.translation());
    const auto &joints = robot->joints();
    std::vector<Eigen::Isometry3d> poses(robot->links().size());
    std::vector<double> q(joints.size());
    int hits = 0, misses = 0;
    for (int sample = 0; sample < 3000; ++sample)
    {
        for (std::size_t j = 0; j < joints.size(); ++j)
            q[j] = joints[j].lower + (joints[j].upper - joints[j].lower) * unit(rng);
        robot->linkPoses(q.data(), poses.data());
        bool expected = false;
        for (std::size_t l = 0; l < robot->links().size() && !expected; ++l)
            for (const LinkGeometry &g : robot->links()[l].collision)
            {
                auto shape = fclShape(g.shape);
                ASSERT_TRUE(shape) << "the 5250's collision model is boxes, spheres and cylinders";
                const Eigen::Isometry3d pose = poses[l] * g.origin;
                const fcl::CollisionObjectd link(shape, pose.linear(), pose.translation());
                for (const auto &o : obstacleObjects)
                {
                    fcl::CollisionRequestd request;
                    fcl::CollisionResultd result;
                    if (fcl::collide(&link, &o, request, result) > 0)
                        expected = true;
                }
                if (expected)
                    break;
            }
        ASSERT_EQ(checker.inCollision(q.data()), expected) << "configuration " << sample;
        (expected ? hits : misses) += 1;
    }
    EXPECT_GT(hits, 300);
    EXPECT_GT(misses, 300);
}

namespace
{

/// World positions of the corners of every collision element's local box at @p q.
std::vector<Eigen::Vector3d> elementCorners(const RobotModel &robot, const std::vector<double> &q)
{
    std::vector<Eigen::Isometry3d> poses(robot.links().size());
    robot.linkPoses(q.data(), poses.data());
    std::vector<Eigen::Vector3d> corners;
    for (std::size_t l = 0; l < robot.links().size(); ++l)
        for (const LinkGeometry &g : robot.links()[l].collision)
        {
            const Shape &s = g.shape;
            const Eigen::Vector3d half = s.type == ShapeType::Box ? Eigen::Vector3d(0.5 * s.size) :
                                         s.type == ShapeType::Sphere ?
                                                                    Eigen::Vector3d::Constant(s.radius) :
                                                                    Eigen::Vector3d(s.radius, s.radius, 0.5 * s.length);
            for (int c = 0; c < 8; ++c)
            {
                const Eigen::Vector3d corner((c & 1) ? half.x() : -half.x(), (c & 2) ? half.y() : -half.y(),
                                             (c & 4) ? half.z() : -half.z());
                corners.push_back(poses[l] * g.origin * corner);
            }
        }
    return corners;
}

/// Farthest any corner of each element moves from @p q to @p r.
std::vector<double> elementDisplacements(const RobotModel &robot, const std::vector<double> &q,
                                         const std::vector<double> &r)
{
    const std::vector<Eigen::Vector3d> a = elementCorners(robot, q), b = elementCorners(robot, r);
    std::vector<double> largest(a.size() / 8, 0.0);
    for (std::size_t i = 0; i < a.size(); ++i)
        largest[i / 8] = std::max(largest[i / 8], (b[i] - a[i]).norm());
    return largest;
}

double largestDisplacement(const RobotModel &robot, const std::vector<double> &q, const std::vector<double> &r)
{
    const std::vector<double> d = elementDisplacements(robot, q, r);
    return *std::max_element(d.begin(), d.end());
}

double jointDistance(const std::vector<double> &q, const std::vector<double> &r)
{
    double d2 = 0.0;
    for (std::size_t j = 0; j < q.size(); ++j)
        d2 += (r[j] - q[j]) * (r[j] - q[j]);
    return std::sqrt(d2);
}

}  // namespace

TEST(Collision, MotionBoundOfTheStickArmByHand)
{
    // Lever arms: the far end of link3's box (0.25 + half its diagonal) from j3, plus 0.5 m per joint inward:
    // r = (1.5025, 1.0025, 0.5025) with 0.5025 = 0.25 + |(0.25, 0.025, 0.025)|.
    const double tip = 0.25 + std::sqrt(0.25 * 0.25 + 2 * 0.025 * 0.025);
    const double expected = std::sqrt(std::pow(tip + 1.0, 2) + std::pow(tip + 0.5, 2) + tip * tip);
    CollisionChecker checker(stickArm(), {});
    EXPECT_NEAR(checker.motionBound(), expected, 1e-12);
    // Per primitive: the base box does not move; link1's box turns with j1 alone.
    const std::vector<double> perElement = checker.elementMotionBounds();
    ASSERT_EQ(perElement.size(), 4u);
    EXPECT_EQ(perElement[0], 0.0);
    EXPECT_NEAR(perElement[1], tip, 1e-12);
    EXPECT_NEAR(perElement[2], std::hypot(tip + 0.5, tip), 1e-12);
    EXPECT_NEAR(perElement[3], expected, 1e-12);
    // Stretched out and turning every joint the same way in proportion to its lever arm, the tip corners move
    // almost that fast: the bound is tight for this arm.
    const std::vector<double> q{0.0, 0.0, 0.0};
    const double h = 1e-6;
    const std::vector<double> r{h * (tip + 1.0) / expected, h * (tip + 0.5) / expected, h * tip / expected};
    const double speed = largestDisplacement(checker.robot(), q, r) / h;
    EXPECT_LE(speed, checker.motionBound());
    EXPECT_GT(speed, 0.99 * checker.motionBound());
}

TEST(Collision, MotionBoundHoldsForTheLabVolt5250)
{
    // 5,000 random straight motions of 0.01 to 0.3 rad: no corner of a primitive moves farther than the
    // primitive's motion bound times the motion's length. The bound is loose but within a small factor of the
    // worst motion found.
    auto robot = labVolt5250();
    CollisionChecker checker(robot, {});
    const double bound = checker.motionBound();
    const std::vector<double> perElement = checker.elementMotionBounds();
    const auto &joints = robot->joints();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    double worst = 0.0;
    for (int sample = 0; sample < 5000; ++sample)
    {
        std::vector<double> q(joints.size()), r(joints.size()), u(joints.size());
        for (std::size_t j = 0; j < joints.size(); ++j)
        {
            q[j] = joints[j].lower + (joints[j].upper - joints[j].lower) * unit(rng);
            u[j] = normal(rng);
        }
        const double length = 0.01 + 0.29 * unit(rng), norm = jointDistance(u, std::vector<double>(u.size(), 0.0));
        for (std::size_t j = 0; j < joints.size(); ++j)
            r[j] = q[j] + length * u[j] / norm;
        const std::vector<double> moved = elementDisplacements(*robot, q, r);
        ASSERT_EQ(moved.size(), perElement.size());
        for (std::size_t e = 0; e < moved.size(); ++e)
        {
            const double ratio = moved[e] / jointDistance(q, r);
            ASSERT_LE(ratio, perElement[e] + 1e-12) << "motion " << sample << ", primitive " << e;
            worst = std::max(worst, ratio);
        }
    }
    EXPECT_GT(worst, bound / 3.0) << "bound " << bound << " m/rad, worst motion " << worst << " m/rad";
    std::cout << "motion bound " << bound << " m/rad; the worst of 5,000 random motions " << worst << " m/rad\n";
}

namespace
{

/// Samples configurations of the 5250 among turned obstacles; where @p certifier finds the robot free, checks
/// that @p checker finds it free at random configurations up to @p radius away (a fifth of them exactly that
/// far). @return violations; @p certified and @p near count certified configurations and free ones that are not.
int certificationViolations(const CollisionChecker &checker, const CollisionChecker &certifier, double radius,
                            int &certified, int &near)
{
    const auto &joints = checker.robot().joints();
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::normal_distribution<double> normal(0.0, 1.0);
    int violations = 0;
    certified = near = 0;
    std::vector<double> q(joints.size()), r(joints.size()), u(joints.size());
    for (int sample = 0; sample < 1500; ++sample)
    {
        for (std::size_t j = 0; j < joints.size(); ++j)
            q[j] = joints[j].lower + (joints[j].upper - joints[j].lower) * unit(rng);
        if (certifier.inCollision(q.data()))
        {
            near += checker.inCollision(q.data()) ? 0 : 1;
            continue;
        }
        ++certified;
        for (int k = 0; k < 20; ++k)
        {
            double norm = 0.0;
            for (double &x : u)
            {
                x = normal(rng);
                norm += x * x;
            }
            norm = std::sqrt(norm);
            const double length = radius * (k % 5 == 0 ? 1.0 : std::pow(unit(rng), 0.2));
            for (std::size_t j = 0; j < joints.size(); ++j)
                r[j] = std::clamp(q[j] + length * u[j] / norm, joints[j].lower, joints[j].upper);
            violations += checker.inCollision(r.data()) ? 1 : 0;
        }
    }
    return violations;
}

}  // namespace

TEST(Collision, InflatedCheckerVouchesForEveryConfigurationWithinItsRadius)
{
    // The robot grown for a motion radius (each primitive by radius times its motion bound) is free at q => the
    // robot is free within radius of q, for the obstacles and for itself (same self-collision pairs). 1,500
    // configurations, 20 neighbours each.
    std::mt19937 rng(7);
    auto checker = std::make_shared<CollisionChecker>(labVolt5250(), turnedWallsAndPosts(rng));
    const double radius = 0.04;  // rad: coarse enough that many neighbours come close to contact
    auto grown = checker->grownForMotion(radius);
    EXPECT_EQ(grown->selfCheckedPairs(), checker->selfCheckedPairs());
    int certified = 0, near = 0;
    EXPECT_EQ(certificationViolations(*checker, *grown, radius, certified, near), 0);
    EXPECT_GT(certified, 300);
    EXPECT_GT(near, 100);
    std::cout << certified << " of 1,500 configurations certified, " << near << " free but not certified\n";
    // certify() answers both questions in one pass, as the two checks would.
    std::mt19937 rngQ(3);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto &joints = checker->robot().joints();
    int counts[3] = {0, 0, 0};
    for (int sample = 0; sample < 3000; ++sample)
    {
        std::vector<double> q(joints.size());
        for (std::size_t j = 0; j < joints.size(); ++j)
            q[j] = joints[j].lower + (joints[j].upper - joints[j].lower) * unit(rngQ);
        const CollisionChecker::Certification c = grown->certify(q.data());
        ASSERT_EQ(c == CollisionChecker::Certification::Colliding, checker->inCollision(q.data())) << sample;
        ASSERT_EQ(c == CollisionChecker::Certification::Certified, !grown->inCollision(q.data())) << sample;
        ++counts[static_cast<int>(c)];
    }
    EXPECT_GT(counts[0], 100);
    EXPECT_GT(counts[1], 100);
    EXPECT_GT(counts[2], 100);
    // A checker that was not grown certifies what is free.
    std::vector<double> q(joints.size(), 0.0);
    EXPECT_EQ(checker->certify(q.data()), checker->inCollision(q.data()) ? CollisionChecker::Certification::Colliding :
                                                                           CollisionChecker::Certification::Certified);

    // The test can fail: a certifier grown too little (a tenth) vouches for neighbours in contact.
    auto tooSmall = checker->grownForMotion(0.1 * radius);
    EXPECT_GT(certificationViolations(*checker, *tooSmall, radius, certified, near), 0);
}

TEST(Collision, GrowthRadiusMustBeAFiniteNumber)
{
    CollisionChecker checker(stickArm(), {});
    try
    {
        checker.grownForMotion(-0.001);
        FAIL() << "a negative radius was accepted";
    }
    catch (const Error &e)
    {
        EXPECT_STREQ(e.what(), "motion radius must be a finite number >= 0, got -0.001000");
    }
    EXPECT_THROW(checker.grownForMotion(std::nan("")), Error);
}
