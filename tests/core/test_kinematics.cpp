// Inverse kinematics: the 5250's closed form (known answers from RoboCIM, 100,000 random round trips, every
// branch, failure reasons), position-only IK, damped least squares on any URDF, and the planners'
// ToolKinematics adapter.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Kinematics.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/ToolKinematics5250.h"

namespace fs = std::filesystem;
using namespace pathlab::core;
using K = LabVolt5250Kinematics;

// Counts every ordinary heap allocation of this program, so a test can check that forward kinematics and the
// closed-form IK's success path allocate nothing. Not under AddressSanitizer, which owns operator new.
namespace
{
std::atomic<long> gAllocations{0};
}
// Sanitizer runtimes replace operator new themselves (GCC says so with __SANITIZE_ADDRESS__, clang with
// __has_feature): counting through our own replacement would mix their allocator with malloc/free.
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define PATHLAB_SANITIZER_ALLOCATOR 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__) || defined(PATHLAB_SANITIZER_ALLOCATOR)
#define PATHLAB_COUNT_ALLOCATIONS 0
#else
#define PATHLAB_COUNT_ALLOCATIONS 1
void *operator new(std::size_t size)
{
    gAllocations.fetch_add(1, std::memory_order_relaxed);
    if (void *p = std::malloc(size ? size : 1))
        return p;
    throw std::bad_alloc();
}
// GCC 12 mistakes the replaced pair for a mismatch once it inlines allocators (malloc'd here, freed here).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void *p) noexcept
{
    std::free(p);
}
void operator delete(void *p, std::size_t) noexcept
{
    std::free(p);
}
#pragma GCC diagnostic pop
#endif

namespace
{

constexpr double kPi = 3.14159265358979323846;
const fs::path kUrdf = fs::path(PATHLAB_SOURCE_DIR) / "scenes/robots/labvolt5250/labvolt5250.urdf";
const fs::path kPoints = fs::path(PATHLAB_TEST_DATA_DIR) / "robocim_5250_points.tsv";

double deg(double d)
{
    return d * kPi / 180.0;
}
double wrap(double a)
{
    return std::remainder(a, 2 * kPi);
}

std::shared_ptr<const RobotModel> robot()
{
    static const auto model = std::make_shared<const RobotModel>(RobotModel::loadUrdfFile(kUrdf, "tcp"));
    return model;
}

const K &kinematics()
{
    static const K k(*robot());
    return k;
}

K::Joints randomJoints(std::mt19937 &rng)
{
    K::Joints q;
    const auto &joints = robot()->joints();
    for (std::size_t i = 0; i < 5; ++i)
        q[i] = std::uniform_real_distribution<double>(joints[i].lower, joints[i].upper)(rng);
    return q;
}

double jointDistance(const K::Joints &a, const K::Joints &b)
{
    double d = 0.0;
    for (std::size_t i = 0; i < 5; ++i)
        d = std::max(d, std::abs(wrap(a[i] - b[i])));
    return d;
}

double rotationError(const Eigen::Matrix3d &a, const Eigen::Matrix3d &b)
{
    return std::abs(Eigen::AngleAxisd(a * b.transpose()).angle());
}

std::string describe(const K::Joints &q)
{
    std::ostringstream out;
    out << "[";
    for (double v : q)
        out << " " << v * 180 / kPi;
    out << " ] deg";
    return out.str();
}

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
    ADD_FAILURE() << "expected pathlab::core::Error";
    return {};
}

/// URDF of a 5250-like arm with the given joint 2 origin text (for shape checks).
std::string armUrdf(const std::string &shoulderOrigin, const std::string &extraJoint = "")
{
    return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base_link"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/>
  <link name="tcp"/>)" +
           std::string(extraJoint.empty() ? "" : "<link name=\"l6\"/>") + R"(
  <joint name="j1" type="revolute"><parent link="base_link"/><child link="l1"/>
    <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/>
    <origin xyz=")" +
           shoulderOrigin + R"("/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/>
    <origin xyz="0.3 0 0"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/>
    <origin xyz="0.2 0 0"/><axis xyz="0 -1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/>
    <origin xyz="0 0 0"/><axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="t" type="fixed"><parent link="l5"/><child link="tcp"/><origin xyz="0.1 0 0"/></joint>
)" + extraJoint +
           "</robot>\n";
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Parameters and closed-form FK
// ---------------------------------------------------------------------------------------------------------

TEST(LabVolt5250Kinematics, ParametersReadFromUrdf)
{
    const K::Parameters &p = kinematics().parameters();
    EXPECT_NEAR(p.d1, 0.3835, 1e-12);
    EXPECT_NEAR(p.a1, 0.003, 1e-12);
    EXPECT_NEAR(p.a2, 0.361, 1e-12);
    EXPECT_NEAR(p.a3, 0.2278, 1e-12);
    EXPECT_NEAR(p.d5, 0.165, 1e-12);
    EXPECT_NEAR(p.baseZero, 0.0, 1e-12);
    EXPECT_NEAR(p.shoulderZero, 0.0, 1e-12);
    EXPECT_NEAR(p.elbowZero, 0.0, 1e-12);
    EXPECT_NEAR(p.pitchZero, 0.0, 1e-12);
    for (double s : p.sign)
        EXPECT_EQ(s, 1.0);
    for (std::size_t i = 0; i < 5; ++i)
        EXPECT_EQ(kinematics().jointIndices()[i], static_cast<int>(i));
}

TEST(LabVolt5250Kinematics, ClosedFormForwardEqualsUrdf)
{
    std::mt19937 rng(5);
    for (int k = 0; k < 10000; ++k)
    {
        const K::Joints q = randomJoints(rng);
        const Eigen::Isometry3d urdf = robot()->toolPose(q.data());
        const Eigen::Isometry3d closed = kinematics().toolPose(q);
        ASSERT_LT((urdf.translation() - closed.translation()).norm(), 1e-12);
        ASSERT_LT(rotationError(urdf.linear(), closed.linear()), 1e-12);
        ASSERT_LT((kinematics().target(q).position - urdf.translation()).norm(), 1e-12);
    }
}

// ---------------------------------------------------------------------------------------------------------
// Closed-form IK
// ---------------------------------------------------------------------------------------------------------

// Known answers: IK of every RoboCIM stored point returns RoboCIM's joint values among its branches. The
// stored points are also all within the URDF's limits (RoboCIM's elbow reaches -129.7 deg: why the URDF's
// elbow limit is -130 deg, not -120).
TEST(LabVolt5250Kinematics, RoboCimPointsSolveToStoredJoints)
{
    std::ifstream in(kPoints);
    ASSERT_TRUE(in) << kPoints;
    std::string line;
    int points = 0;
    while (std::getline(in, line))
    {
        if (line.empty() || line[0] == '#' || line.rfind("name", 0) == 0)
            continue;
        std::istringstream row(line);
        std::string name;
        double t[5];
        Eigen::Vector3d x;
        row >> name >> t[0] >> t[1] >> t[2] >> t[3] >> t[4] >> x.x() >> x.y() >> x.z();
        ASSERT_FALSE(row.fail()) << line;
        ++points;
        // RoboCIM -> URDF: wrist pitch q4 = theta4 - 90 deg, the others unchanged (see test_robot_model.cpp).
        const K::Joints q{t[0], t[1], t[2], t[3] - kPi / 2, t[4]};
        EXPECT_TRUE(robot()->withinLimits(q.data())) << name << " " << describe(q);

        // From the URDF's own pose of the stored joints: exact.
        const K::Result exact = kinematics().solve(robot()->toolPose(q.data()));
        ASSERT_TRUE(exact.ok()) << name << ": " << exact.message;
        double best = 1e9;
        for (const auto &s : exact)
            best = std::min(best, jointDistance(s.q, q));
        EXPECT_LT(best, 1e-9) << name;

        // From RoboCIM's stored tool point (6 significant digits) with the stored joints' pitch and roll:
        // the branch nearest the stored joints reaches the stored point exactly, and its joints are those
        // stored up to the rounding, which the nearly straight elbows of row 1 (A1..H1, elbow ~0.2 deg)
        // amplify to ~1e-3 rad (elsewhere ~1e-5).
        K::Target target = kinematics().target(q);
        target.position = x;
        const K::Result stored = kinematics().solve(target);
        ASSERT_TRUE(stored.ok()) << name << ": " << stored.message;
        const int pick = K::nearest(stored, q);
        ASSERT_GE(pick, 0);
        const K::Joints &near = stored[static_cast<std::size_t>(pick)].q;
        EXPECT_LT((robot()->toolPose(near.data()).translation() - x).norm(), 1e-9) << name;
        const bool straightElbow = std::abs(q[2]) < deg(3);
        EXPECT_LT(jointDistance(near, q), straightElbow ? 2e-3 : 1e-4) << name;
    }
    EXPECT_EQ(points, 65);
}

// Acceptance: IK o FK on 100,000 random in-limit configurations. Every returned solution is within the
// limits and reproduces the pose (1e-6 m, 1e-6 rad), and the original configuration is one of them.
TEST(LabVolt5250Kinematics, RoundTrip100k)
{
    const RobotModel &m = *robot();
    const K &k = kinematics();
    std::mt19937 rng(20240601);
    const int n = 100000;
    int missingOriginal = 0, badSolution = 0, failed = 0, targetMissing = 0;
    double worstPosition = 0.0, worstRotation = 0.0, worstOriginal = 0.0;
    std::size_t solutions = 0;
    std::array<int, 5> countHistogram{};
    std::string firstProblem;
    for (int i = 0; i < n; ++i)
    {
        const K::Joints q = randomJoints(rng);
        const Eigen::Isometry3d pose = m.toolPose(q.data());
        const K::Result result = k.solve(pose);
        if (!result.ok())
        {
            if (failed++ == 0)
                firstProblem = "no solution for " + describe(q) + ": " + result.message;
            continue;
        }
        ++countHistogram[result.count];
        solutions += result.count;
        double nearest = 1e9;
        for (const auto &s : result)
        {
            const Eigen::Isometry3d back = m.toolPose(s.q.data());
            const double pe = (back.translation() - pose.translation()).norm();
            const double re = rotationError(back.linear(), pose.linear());
            worstPosition = std::max(worstPosition, pe);
            worstRotation = std::max(worstRotation, re);
            if (pe > 1e-6 || re > 1e-6 || !m.withinLimits(s.q.data()))
            {
                if (badSolution++ == 0 && firstProblem.empty())
                    firstProblem = "bad solution " + describe(s.q) + " for " + describe(q);
            }
            nearest = std::min(nearest, jointDistance(s.q, q));
        }
        worstOriginal = std::max(worstOriginal, nearest);
        if (nearest > 1e-6)
        {
            if (missingOriginal++ == 0 && firstProblem.empty())
                firstProblem = "original " + describe(q) + " not among the branches";
        }
        // The same through the (position, pitch, roll) form.
        const K::Result viaTarget = k.solve(k.target(q));
        bool found = false;
        for (const auto &s : viaTarget)
            found = found || jointDistance(s.q, q) < 1e-6;
        targetMissing += found ? 0 : 1;
    }
    std::printf(
        "round trips: %d, solutions per target: 1:%d 2:%d 3:%d 4:%d; worst FK error %.2e m, %.2e rad; "
        "worst original recovery %.2e rad\n",
        n, countHistogram[1], countHistogram[2], countHistogram[3], countHistogram[4], worstPosition, worstRotation,
        worstOriginal);
    EXPECT_EQ(failed, 0) << firstProblem;
    EXPECT_EQ(badSolution, 0) << firstProblem;
    EXPECT_EQ(missingOriginal, 0) << firstProblem;
    EXPECT_EQ(targetMissing, 0);
    EXPECT_LE(worstPosition, 1e-6);
    EXPECT_GT(countHistogram[4], 0) << "some targets should have all four branches";
    EXPECT_GT(solutions, static_cast<std::size_t>(n));
}

TEST(LabVolt5250Kinematics, NoHeapAllocationOnTheHotPaths)
{
    if (!PATHLAB_COUNT_ALLOCATIONS)
        GTEST_SKIP() << "allocation counting is off under AddressSanitizer";
    const RobotModel &m = *robot();
    const K &k = kinematics();
    std::mt19937 rng(41);
    std::vector<K::Joints> qs(256);
    std::vector<K::Target> targets;
    std::vector<Eigen::Isometry3d> poses;
    for (auto &q : qs)
    {
        q = randomJoints(rng);
        targets.push_back(k.target(q));
        poses.push_back(m.toolPose(q.data()));
    }
    std::vector<Eigen::Isometry3d> links(m.links().size());
    std::size_t solved = 0;
    const long before = gAllocations.load();
    for (std::size_t i = 0; i < qs.size(); ++i)
    {
        m.linkPoses(qs[i].data(), links.data());
        const Eigen::Isometry3d tool = m.toolPose(qs[i].data());
        const K::Result a = k.solve(targets[i]);
        const K::Result b = k.solve(poses[i]);
        solved += a.count + b.count + (tool.translation().z() > -10 ? 0 : 1);
    }
    const long after = gAllocations.load();
    EXPECT_EQ(after - before, 0) << "heap allocations in FK / closed-form IK";
    EXPECT_GT(solved, qs.size());
    // The counter works: a failure message is allowed to allocate.
    const long beforeFailure = gAllocations.load();
    const K::Result far = k.solve(K::Target{Eigen::Vector3d(3, 0, 0), 0, 0});
    EXPECT_FALSE(far.ok());
    EXPECT_GT(gAllocations.load(), beforeFailure);
}

TEST(LabVolt5250Kinematics, BranchesAreDistinctAndLabelled)
{
    // Wrist centre in front at mid reach, gripper horizontal: front reach has both elbows; the back-reach
    // branches need the shoulder past vertical.
    std::mt19937 rng(9);
    int withFour = 0;
    for (int i = 0; i < 2000; ++i)
    {
        const K::Joints q = randomJoints(rng);
        const K::Result r = kinematics().solve(kinematics().target(q));
        ASSERT_TRUE(r.ok());
        for (std::size_t a = 0; a < r.count; ++a)
            for (std::size_t b = a + 1; b < r.count; ++b)
            {
                EXPECT_GT(jointDistance(r[a].q, r[b].q), 1e-9);
                EXPECT_FALSE(r[a].backReach == r[b].backReach && r[a].elbowUp == r[b].elbowUp);
            }
        if (r.count == 4)
        {
            ++withFour;
            // Front reach turns the base towards the target; back reach turns it away.
            for (const auto &s : r)
            {
                const double towards =
                    std::atan2(kinematics().target(q).position.y(), kinematics().target(q).position.x());
                EXPECT_NEAR(std::abs(wrap(s.q[0] - towards)), s.backReach ? kPi : 0.0, 1e-9);
            }
        }
    }
    EXPECT_GT(withFour, 0);
}

TEST(LabVolt5250Kinematics, GripperDownExample)
{
    // A paper-style target: 0.27 m out, 0.13 m up, gripper down. Needs an elbow of about -128 deg (inside
    // the -130 deg limit).
    const K::Target target{Eigen::Vector3d(0.2625, 0.08, 0.13), -kPi / 2, 0.0};
    const K::Result r = kinematics().solve(target);
    ASSERT_TRUE(r.ok()) << r.message;
    const auto &s = r[0];
    EXPECT_FALSE(s.backReach);
    const Eigen::Isometry3d pose = robot()->toolPose(s.q.data());
    EXPECT_LT((pose.translation() - target.position).norm(), 1e-9);
    EXPECT_NEAR((pose.linear() * Eigen::Vector3d::UnitX()).z(), -1.0, 1e-9);
    EXPECT_LT(s.q[2], deg(-120));
}

TEST(LabVolt5250Kinematics, OutOfReach)
{
    const K::Result r = kinematics().solve(K::Target{Eigen::Vector3d(1.5, 0.0, 0.4), 0.0, 0.0});
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.failure, IkFailure::OutOfReach);
    EXPECT_NE(r.message.find("out of reach"), std::string::npos) << r.message;
    EXPECT_STREQ(ikFailureName(r.failure), "out of reach");

    const K::Result nan = kinematics().solve(K::Target{Eigen::Vector3d(std::nan(""), 0, 0), 0.0, 0.0});
    EXPECT_EQ(nan.failure, IkFailure::OutOfReach);
}

TEST(LabVolt5250Kinematics, JointLimit)
{
    // Wrist centre 0.1995 m from the shoulder, level with it: every branch needs |elbow| ~ 150 deg.
    const double rw = std::sqrt(0.361 * 0.361 + 0.2278 * 0.2278 + 2 * 0.361 * 0.2278 * std::cos(deg(150)));
    const K::Target target{Eigen::Vector3d(0.003 + rw + 0.165, 0.0, 0.3835), 0.0, 0.0};
    const K::Result r = kinematics().solve(target);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.failure, IkFailure::JointLimit);
    EXPECT_NE(r.message.find("joint 'elbow'"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("-150.0 deg"), std::string::npos) << r.message;
    EXPECT_NE(r.message.find("[-130.0, 100.0]"), std::string::npos) << r.message;

    // The same point is fine with the gripper pointing down.
    EXPECT_TRUE(kinematics().solve(K::Target{target.position, -kPi / 2, 0.0}).ok());
}

TEST(LabVolt5250Kinematics, OrientationUnreachable)
{
    // A horizontal tool axis turned 5 deg out of the arm's plane: would need a yaw axis.
    K::Joints q{0.3, 0.4, -0.9, 0.5, 0.2};
    Eigen::Isometry3d pose = robot()->toolPose(q.data());
    ASSERT_TRUE(kinematics().solve(pose).ok());
    pose.linear() = Eigen::AngleAxisd(deg(5), Eigen::Vector3d::UnitZ()).toRotationMatrix() * pose.linear();
    const K::Result r = kinematics().solve(pose);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.failure, IkFailure::OrientationUnreachable);
    EXPECT_NE(r.message.find("out of the vertical plane"), std::string::npos) << r.message;
    // Within a loose tolerance it is accepted (projected into the plane).
    EXPECT_TRUE(kinematics().solve(pose, deg(6)).ok());
}

TEST(LabVolt5250Kinematics, TargetOnBaseAxis)
{
    // Straight above the base, gripper pointing up: reachable, base angle free (0 chosen).
    const K::Target target{Eigen::Vector3d(0, 0, 0.3835 + 0.361 + 0.2278 + 0.165 - 0.05), kPi / 2, 0.0};
    const K::Result r = kinematics().solve(target);
    ASSERT_TRUE(r.ok()) << r.message;
    for (const auto &s : r)
        EXPECT_LT((robot()->toolPose(s.q.data()).translation() - target.position).norm(), 1e-9);
}

TEST(LabVolt5250Kinematics, Nearest)
{
    K::Result r;
    r.count = 3;
    r.solutions[0].q = {0, 0, 0, 0, 0};
    r.solutions[1].q = {1, 1, 1, 1, 1};
    r.solutions[2].q = {2, 0, 0, 0, 0};
    EXPECT_EQ(K::nearest(r, K::Joints{0.9, 1, 1, 1, 1}), 1);
    EXPECT_EQ(K::nearest(r, K::Joints{1.5, 0, 0, 0, 0}), 2);
    EXPECT_EQ(K::nearest(r, K::Joints{0, 0, 0, 0, 0.5}), 0);
    EXPECT_EQ(K::nearest(K::Result{}, K::Joints{}), -1);
}

TEST(LabVolt5250Kinematics, RejectsArmsOfOtherShapes)
{
    // The test arm itself is fine.
    RobotModel ok = RobotModel::loadUrdfString(armUrdf("0 0 0.2"), "tcp", "arm.urdf");
    const K k(ok);
    EXPECT_NEAR(k.parameters().d1, 0.3, 1e-12);
    EXPECT_NEAR(k.parameters().a2, 0.3, 1e-12);

    // A lateral shoulder offset along the axis is harmless (projected); an offset of the tool is not.
    const RobotModel lateral = RobotModel::loadUrdfString(armUrdf("0 0.05 0.2"), "tcp", "lateral.urdf");
    std::string msg = errorOf([&] { K{lateral}; });
    EXPECT_NE(msg.find("lateral.urdf"), std::string::npos) << msg;
    EXPECT_NE(msg.find("not a Lab-Volt 5250-shaped arm"), std::string::npos) << msg;
    EXPECT_NE(msg.find("joint 'j5'"), std::string::npos) << msg;

    // Six joints on the chain.
    const RobotModel six = RobotModel::loadUrdfString(
        armUrdf("0 0 0.2", R"(<joint name="j6" type="revolute"><parent link="tcp"/><child link="l6"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>)"),
        "l6", "six.urdf");
    msg = errorOf([&] { K{six}; });
    EXPECT_NE(msg.find("has 6 actuated joints, expected 5"), std::string::npos) << msg;
}

// ---------------------------------------------------------------------------------------------------------
// Position-only IK
// ---------------------------------------------------------------------------------------------------------

TEST(LabVolt5250Kinematics, PositionOnlyPrefersGripperDown)
{
    const K &k = kinematics();
    const Eigen::Vector3d x(0.35, -0.12, 0.15);
    const K::Result r = k.solvePosition(x);
    ASSERT_TRUE(r.ok()) << r.message;
    EXPECT_NEAR(r[0].pitch, -kPi / 2, 1e-12);
    EXPECT_FALSE(r[0].backReach);
    EXPECT_TRUE(r[0].elbowUp);
    for (const auto &s : r)
    {
        EXPECT_LT((robot()->toolPose(s.q.data()).translation() - x).norm(), 1e-9);
        EXPECT_TRUE(robot()->withinLimits(s.q.data()));
    }
}

TEST(LabVolt5250Kinematics, PositionOnlySearchesPitchWhenPreferredIsUnreachable)
{
    // Far out at shoulder height: gripper-down is impossible; a near-horizontal pitch is needed.
    const K &k = kinematics();
    const Eigen::Vector3d x(0.70, 0.05, 0.40);
    EXPECT_FALSE(k.solve(K::Target{x, -kPi / 2, 0.0}).ok());
    const K::Result r = k.solvePosition(x);
    ASSERT_TRUE(r.ok()) << r.message;
    for (std::size_t i = 0; i < r.count; ++i)
    {
        EXPECT_LT((robot()->toolPose(r[i].q.data()).translation() - x).norm(), 1e-9);
        if (i > 0)
        {
            EXPECT_GE(std::abs(wrap(r[i].pitch + kPi / 2)), std::abs(wrap(r[i - 1].pitch + kPi / 2)) - 1e-12);
        }
    }
    // The refinement reaches the edge of the feasible pitch range: a slightly more downward pitch fails.
    const double edge = r[0].pitch;
    EXPECT_FALSE(k.solve(K::Target{x, edge - 1e-4, 0.0}).ok() &&
                 k.solve(K::Target{x, edge - 1e-4, 0.0})[0].backReach == r[0].backReach);
}

TEST(LabVolt5250Kinematics, PositionOnlyWithSeedReturnsTheSeed)
{
    const K &k = kinematics();
    std::mt19937 rng(17);
    int checked = 0;
    for (int i = 0; i < 300; ++i)
    {
        const K::Joints q = randomJoints(rng);
        const Eigen::Vector3d x = k.target(q).position;
        K::PositionOptions options;
        options.seed = q.data();
        const K::Result r = k.solvePosition(x, options);
        ASSERT_TRUE(r.ok()) << describe(q) << ": " << r.message;
        EXPECT_LT(jointDistance(r[0].q, q), 1e-6) << describe(q) << " got " << describe(r[0].q);
        for (const auto &s : r)
            EXPECT_LT((robot()->toolPose(s.q.data()).translation() - x).norm(), 1e-9);
        ++checked;
    }
    EXPECT_EQ(checked, 300);
}

TEST(LabVolt5250Kinematics, PositionOnlyNearestModeAgreesWithFullSearch)
{
    // Seeds 0.05 rad per joint off a configuration reaching the point: the fast local search must find
    // (nearly) the same nearest solution as the full search over every branch.
    const K &k = kinematics();
    std::mt19937 rng(19);
    double worstExcess = 0.0;
    for (int i = 0; i < 300; ++i)
    {
        const K::Joints q = randomJoints(rng);
        K::Joints seed = q;
        for (std::size_t j = 0; j < 4; ++j)
            seed[j] += (j % 2 ? 0.05 : -0.05);
        const Eigen::Vector3d x = k.target(q).position;
        K::PositionOptions options;
        options.seed = seed.data();
        const K::Result full = k.solvePosition(x, options);
        options.allBranches = false;
        const K::Result fast = k.solvePosition(x, options);
        ASSERT_TRUE(full.ok() && fast.ok()) << describe(q);
        EXPECT_EQ(fast.count, 1u);
        EXPECT_LT((robot()->toolPose(fast[0].q.data()).translation() - x).norm(), 1e-9);
        auto distance2 = [&](const K::Joints &a)
        {
            double d = 0.0;
            for (std::size_t j = 0; j < 4; ++j)
                d += (a[j] - seed[j]) * (a[j] - seed[j]);
            return d;
        };
        const double excess = std::sqrt(distance2(fast[0].q)) - std::sqrt(distance2(full[0].q));
        // Near a straight elbow the two elbow branches meet and the cost has a kink: allow 1e-2 rad there.
        EXPECT_LT(excess, 1e-2) << "q " << describe(q) << " fast " << describe(fast[0].q) << " (pitch " << fast[0].pitch
                                << ") full " << describe(full[0].q) << " (pitch " << full[0].pitch << ")";
        worstExcess = std::max(worstExcess, excess);
    }
    EXPECT_LT(worstExcess, 1e-2);
}

TEST(LabVolt5250Kinematics, PositionOnlyUnreachable)
{
    const K::Result far = kinematics().solvePosition(Eigen::Vector3d(0.0, 1.2, 0.3));
    EXPECT_EQ(far.failure, IkFailure::OutOfReach);
    EXPECT_NE(far.message.find("every tool pitch"), std::string::npos) << far.message;
}

// ---------------------------------------------------------------------------------------------------------
// Damped least squares
// ---------------------------------------------------------------------------------------------------------

TEST(NumericalIk, JacobianMatchesFiniteDifferences)
{
    const NumericalIk ik(robot());
    std::mt19937 rng(23);
    for (int k = 0; k < 50; ++k)
    {
        const K::Joints qa = randomJoints(rng);
        const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(qa.data(), 5);
        const auto j = ik.jacobian(q);
        const Eigen::Isometry3d t0 = robot()->toolPose(q);
        for (int c = 0; c < 5; ++c)
        {
            const double h = 1e-7;
            Eigen::VectorXd qh = q;
            qh[c] += h;
            const Eigen::Isometry3d th = robot()->toolPose(qh);
            const Eigen::Vector3d v = (th.translation() - t0.translation()) / h;
            const Eigen::AngleAxisd w(th.linear() * t0.linear().transpose());
            EXPECT_LT((v - j.block<3, 1>(0, c)).norm(), 1e-5);
            EXPECT_LT((w.angle() / h * w.axis() - j.block<3, 1>(3, c)).norm(), 1e-5);
        }
    }
}

// Statistical: N = 500 random reachable targets (tool poses of random in-limit configurations), solved from
// the zero pose with the default 4 random restarts. Bound: at least 99 % converge to 1e-6 m, and every
// result stays within the limits.
TEST(NumericalIk, ConvergesOnRandomReachableTargets5250)
{
    const NumericalIk ik(robot());
    std::mt19937 rng(29);
    const int n = 500;
    int position = 0, pose = 0;
    for (int i = 0; i < n; ++i)
    {
        const K::Joints q = randomJoints(rng);
        const Eigen::Isometry3d target = robot()->toolPose(q.data());
        const Eigen::VectorXd start = Eigen::VectorXd::Zero(5);
        const NumericalIkResult p = ik.solvePosition(target.translation(), start);
        if (p.converged)
        {
            ++position;
            EXPECT_LT((robot()->toolPose(p.q).translation() - target.translation()).norm(), 1e-6);
        }
        EXPECT_TRUE(robot()->withinLimits(p.q.data()));
        const NumericalIkResult f = ik.solvePose(target, start);
        if (f.converged)
        {
            ++pose;
            const Eigen::Isometry3d back = robot()->toolPose(f.q);
            EXPECT_LT((back.translation() - target.translation()).norm(), 1e-6);
            EXPECT_LT(rotationError(back.linear(), target.linear()), 1e-6);
        }
        EXPECT_TRUE(robot()->withinLimits(f.q.data()));
    }
    std::printf("DLS convergence: position %d/%d, pose %d/%d\n", position, n, pose, n);
    EXPECT_GE(position, n * 99 / 100);
    EXPECT_GE(pose, n * 99 / 100);
}

TEST(NumericalIk, SixAxisArmWithGeneralAxes)
{
    // Not a 5250: offsets, tilted origins, a general axis. Damped least squares must still converge.
    const std::string xml = R"(<?xml version="1.0"?>
<robot name="six">
  <link name="b"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="l4"/><link name="l5"/><link name="l6"/>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="b"/><child link="l1"/><origin xyz="0 0 0.3"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0.05 0.1 0" rpy="0.2 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2.5" upper="2.5" velocity="1" effort="1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0.25 0 0.02"/>
    <axis xyz="1 0 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
  <joint name="j5" type="revolute"><parent link="l4"/><child link="l5"/><origin xyz="0 0 0" rpy="0 0 0.3"/>
    <axis xyz="0 0.6 0.8"/><limit lower="-2" upper="2" velocity="1" effort="1"/></joint>
  <joint name="j6" type="continuous"><parent link="l5"/><child link="l6"/><origin xyz="0.08 0 0"/>
    <axis xyz="1 0 0"/></joint>
  <joint name="t" type="fixed"><parent link="l6"/><child link="tool"/><origin xyz="0.05 0 0.01"/></joint>
</robot>)";
    const auto model = std::make_shared<const RobotModel>(RobotModel::loadUrdfString(xml, "tool", "six.urdf"));
    EXPECT_THROW(K{*model}, Error);
    const NumericalIk ik(model);
    std::mt19937 rng(31);
    const int n = 300;
    int position = 0, pose = 0;
    for (int i = 0; i < n; ++i)
    {
        Eigen::VectorXd q(6);
        for (int j = 0; j < 6; ++j)
            q[j] = std::uniform_real_distribution<double>(model->joints()[static_cast<std::size_t>(j)].lower,
                                                          model->joints()[static_cast<std::size_t>(j)].upper)(rng);
        const Eigen::Isometry3d target = model->toolPose(q);
        position += ik.solvePosition(target.translation(), Eigen::VectorXd::Zero(6)).converged ? 1 : 0;
        const NumericalIkResult f = ik.solvePose(target, Eigen::VectorXd::Zero(6));
        pose += f.converged ? 1 : 0;
        if (f.converged)
        {
            EXPECT_LT(rotationError(model->toolPose(f.q).linear(), target.linear()), 1e-6);
        }
    }
    std::printf("DLS six-axis convergence: position %d/%d, pose %d/%d\n", position, n, pose, n);
    EXPECT_GE(position, n * 99 / 100);
    EXPECT_GE(pose, n * 97 / 100);
}

TEST(NumericalIk, UnreachableTargetReportsResidual)
{
    const NumericalIk ik(robot());
    const NumericalIkResult r = ik.solvePosition(Eigen::Vector3d(2.0, 0, 0.4), Eigen::VectorXd::Zero(5));
    EXPECT_FALSE(r.converged);
    EXPECT_GT(r.positionError, 1.0);
    EXPECT_TRUE(robot()->withinLimits(r.q.data()));
    EXPECT_GT(r.attempts, 1);
    EXPECT_THROW(ik.solvePosition(Eigen::Vector3d::Zero(), Eigen::VectorXd::Zero(3)), Error);
}

// ---------------------------------------------------------------------------------------------------------
// ToolKinematics for the planners
// ---------------------------------------------------------------------------------------------------------

namespace
{

std::shared_ptr<ompl::base::RealVectorStateSpace> jointSpace()
{
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(5);
    ompl::base::RealVectorBounds bounds(5);
    for (unsigned int i = 0; i < 5; ++i)
    {
        bounds.setLow(i, robot()->joints()[i].lower);
        bounds.setHigh(i, robot()->joints()[i].upper);
    }
    space->setBounds(bounds);
    return space;
}

}  // namespace

TEST(LabVolt5250ToolKinematics, ForwardAndInverse)
{
    const LabVolt5250ToolKinematics tk(robot());
    EXPECT_EQ(tk.workspaceDimension(), 3u);
    auto space = jointSpace();
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> state(space), result(space);
    const K::Joints q{0.2, 0.5, -1.0, -0.4, 0.3};
    for (unsigned int i = 0; i < 5; ++i)
        state[i] = q[i];
    const Eigen::Vector3d x = tk.forward(state.get());
    EXPECT_LT((x - robot()->toolPose(q.data()).translation()).norm(), 1e-15);

    // Without a seed: gripper down when possible.
    const Eigen::Vector3d down(0.4, 0.1, 0.12);
    ASSERT_TRUE(tk.inverse(down, nullptr, result.get()));
    EXPECT_LT((tk.forward(result.get()) - down).norm(), 1e-9);
    double values[5];
    for (unsigned int i = 0; i < 5; ++i)
        values[i] = result[i];
    EXPECT_NEAR((robot()->toolPose(values).linear() * Eigen::Vector3d::UnitX()).z(), -1.0, 1e-9);
    EXPECT_TRUE(space->satisfiesBounds(result.get()));

    // With the state itself as seed: the state comes back.
    ASSERT_TRUE(tk.inverse(x, state.get(), result.get()));
    for (unsigned int i = 0; i < 5; ++i)
        EXPECT_NEAR(result[i], q[i], 1e-6);

    // Unreachable.
    EXPECT_FALSE(tk.inverse(Eigen::Vector3d(1.5, 0, 0), nullptr, result.get()));
}

TEST(LabVolt5250ToolKinematics, SeededPathIsContinuous)
{
    // Along a straight tool line, each step's IK seeded with the previous state stays on one branch.
    const LabVolt5250ToolKinematics tk(robot());
    auto space = jointSpace();
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> previous(space), next(space);
    const Eigen::Vector3d a(0.26, 0.08, 0.13), b(0.36, 0.28, 0.28);
    ASSERT_TRUE(tk.inverse(a, nullptr, previous.get()));
    double largest = 0.0;
    for (int i = 1; i <= 200; ++i)
    {
        const Eigen::Vector3d x = a + (b - a) * (i / 200.0);
        ASSERT_TRUE(tk.inverse(x, previous.get(), next.get())) << i;
        EXPECT_LT((tk.forward(next.get()) - x).norm(), 1e-9);
        largest = std::max(largest, space->distance(previous.get(), next.get()));
        previous = next;
    }
    EXPECT_LT(largest, 0.05) << "a branch jump along a 1.6 mm step";
}

TEST(LabVolt5250ToolKinematics, FixedPitchAndThreads)
{
    ToolKinematics5250Settings settings;
    settings.fixedPitch = -kPi / 2;
    const LabVolt5250ToolKinematics tk(robot(), settings);
    auto space = jointSpace();
    // The same answers from four threads at once as from one.
    std::vector<Eigen::Vector3d> points;
    std::mt19937 rng(37);
    for (int i = 0; i < 400; ++i)
        points.emplace_back(std::uniform_real_distribution<double>(0.2, 0.5)(rng),
                            std::uniform_real_distribution<double>(-0.3, 0.3)(rng),
                            std::uniform_real_distribution<double>(0.05, 0.3)(rng));
    auto run = [&](std::vector<double> &out)
    {
        ompl::base::ScopedState<ompl::base::RealVectorStateSpace> s(space);
        for (const auto &x : points)
        {
            const bool ok = tk.inverse(x, nullptr, s.get());
            out.push_back(ok ? 1.0 : 0.0);
            for (unsigned int i = 0; i < 5; ++i)
                out.push_back(ok ? s[i] : 0.0);
        }
    };
    std::vector<double> single;
    run(single);
    std::vector<std::vector<double>> parallel(4);
    std::vector<std::thread> threads;
    for (auto &p : parallel)
        threads.emplace_back(run, std::ref(p));
    for (auto &t : threads)
        t.join();
    for (const auto &p : parallel)
        EXPECT_EQ(p, single);
    int solved = 0;
    for (std::size_t i = 0; i < single.size(); i += 6)
    {
        if (single[i] == 0.0)
            continue;
        ++solved;
        double q[5];
        std::copy(single.begin() + static_cast<long>(i) + 1, single.begin() + static_cast<long>(i) + 6, q);
        EXPECT_NEAR((robot()->toolPose(q).linear() * Eigen::Vector3d::UnitX()).z(), -1.0, 1e-9);
    }
    EXPECT_GT(solved, 300);
}
