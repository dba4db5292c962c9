// The MoveIt `.scene` importer (core/src/scene/MoveItImport.cpp): both layouts, and errors naming the line.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include <Eigen/Geometry>

#include "SceneTestSupport.h"

using namespace pathlab::core;
using namespace pathlab::test;

// ------------------------------------------------------------------------------------------------------------
// MoveIt import.

TEST(SceneIO, ImportsMoveItSceneOldFormat)
{
    const Scene s = importMoveItScene(kData / "moveit_old.scene");
    EXPECT_EQ(s.name, "pathlab_table");
    EXPECT_EQ(s.units.length, LengthUnit::Metre);
    EXPECT_EQ(s.units.angle, AngleUnit::Radian);
    ASSERT_EQ(s.obstacles.size(), 3u);
    EXPECT_EQ(s.obstacles[0].name, "table");
    EXPECT_EQ(std::get<BoxShape>(s.obstacles[0].geometry).size, Eigen::Vector3d(1.2, 0.8, 0.04));
    EXPECT_EQ(s.obstacles[0].position, Eigen::Vector3d(0.5, 0, 0.38));
    EXPECT_TRUE(s.obstacles[0].rpy.isZero(0.0));
    ASSERT_TRUE(s.obstacles[0].color.has_value());
    EXPECT_NEAR((*s.obstacles[0].color - Eigen::Vector4d(0.6, 0.4, 0.2, 1)).norm(), 0.0, 1e-9);
    EXPECT_EQ(s.obstacles[0].mark.line, 2);
    EXPECT_EQ(std::get<SphereShape>(s.obstacles[1].geometry).radius, 0.05);
    EXPECT_FALSE(s.obstacles[1].color.has_value());  // "0 0 0 0" means no colour in MoveIt
    const auto &post = std::get<CylinderShape>(s.obstacles[2].geometry);
    EXPECT_EQ(post.radius, 0.02);
    EXPECT_EQ(post.length, 0.3);
    // Quaternion (0, sin 45°, 0, cos 45°): 90° about y, i.e. pitch = pi/2 (the gimbal-lock case).
    EXPECT_NEAR(s.obstacles[2].rpy.y(), kPi / 2, 1e-9);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    EXPECT_TRUE(rpyToRotation(s.obstacles[2].rpy).isApprox(expected, 1e-9));
}

TEST(SceneIO, ImportsMoveItSceneNewFormatWithObjectPoses)
{
    const Scene s = importMoveItScene(kData / "moveit_new.scene");
    EXPECT_EQ(s.name, "pathlab_shelf");
    ASSERT_EQ(s.obstacles.size(), 3u);
    // Two shapes in one object: two obstacles, placed by object pose * shape pose.
    EXPECT_EQ(s.obstacles[0].name, "shelf_1");
    EXPECT_EQ(s.obstacles[1].name, "shelf_2");
    EXPECT_TRUE(s.obstacles[0].position.isApprox(Eigen::Vector3d(0.6, 0, 0.2), 1e-9));
    // The object is turned 90° about z: the second board's local x offset of 0.05 becomes +y.
    EXPECT_EQ(s.obstacles[1].position, Eigen::Vector3d(0.6, 0.05, 0.4));  // composition noise rounded away
    EXPECT_NEAR(s.obstacles[1].rpy.z(), kPi / 2, 1e-9);
    EXPECT_NEAR(s.obstacles[1].rpy.x(), 0.0, 1e-9);
    EXPECT_EQ(s.obstacles[2].name, "soda can");  // names with spaces are kept (MoveIt reads the whole line)
    EXPECT_TRUE(s.obstacles[2].position.isApprox(Eigen::Vector3d(0.4, 0.2, 0.1), 1e-9));
    EXPECT_EQ(*s.obstacles[2].color, Eigen::Vector4d(1, 0, 0, 1));

    // An imported scene, given a robot, saves and reloads like any other.
    Scene withRobot = s;
    UrdfRobot arm;
    arm.urdf = "arm.urdf";
    arm.urdfPath = (kData / "arm.urdf").lexically_normal();
    withRobot.robot.model = arm;
    withRobot.baseDir = kData;
    expectRoundTrip(withRobot);
}

TEST(SceneIO, MoveItErrorsNameTheLine)
{
    TempDir dir;
    const auto write = [&](const std::string &name, const std::string &text)
    {
        const fs::path p = dir.path() / name;
        writeFile(p, text);
        return p;
    };
    const std::string good = readFile(kData / "moveit_old.scene");

    // Truncated: the file stops in the middle of the second object's pose.
    const fs::path truncated = write("truncated.scene", good.substr(0, good.find("0.4 0.1 0.45") + 8));
    std::string m = importError(truncated);
    EXPECT_ERROR(m, truncated.string() + ":13:9: ball.shapes[0].pose: expected position z, got end of file");
    EXPECT_CONTAINS(m, "ball.shapes[0].pose");
    EXPECT_CONTAINS(m, "end of file");

    // No closing '.'.
    const fs::path open = write("open.scene", good.substr(0, good.rfind('.')));
    EXPECT_CONTAINS(importError(open), "closing '.'");

    // A word where a number belongs.
    std::string bad = good;
    bad.replace(bad.find("1.2 0.8 0.04"), 12, "1.2 wide 0.04");
    const fs::path word = write("word.scene", bad);
    m = importError(word);
    EXPECT_ERROR(m, word.string() + ":5:5: table.shapes[0].box: ");
    EXPECT_CONTAINS(m, "'wide'");

    // nan and negative sizes.
    bad = good;
    bad.replace(bad.find("0.05\n"), 4, "nan");
    EXPECT_ERROR(importError(write("nan.scene", bad)),
                 (dir.path() / "nan.scene").string() + ":12:1: ball.shapes[0].sphere: ");
    bad = good;
    bad.replace(bad.find("0.02 0.3"), 8, "0.02 -0.3");
    EXPECT_CONTAINS(importError(write("neg.scene", bad)), "positive");

    // Shapes we do not take, and unknown ones.
    bad = good;
    bad.replace(bad.find("sphere"), 6, "plane");
    m = importError(write("plane.scene", bad));
    EXPECT_ERROR(m, (dir.path() / "plane.scene").string() + ":11:1: ball.shapes[0]: ");
    EXPECT_CONTAINS(m, "not supported");
    bad = good;
    bad.replace(bad.find("sphere"), 6, "blob");
    EXPECT_CONTAINS(importError(write("blob.scene", bad)), "unknown shape type 'blob'");

    // Garbage instead of an object marker, a zero quaternion, text after the end, a missing file, an empty one.
    bad = good;
    bad.replace(bad.find("* ball"), 6, "# ball");
    EXPECT_ERROR(importError(write("marker.scene", bad)), (dir.path() / "marker.scene").string() + ":9:1: ");
    bad = good;
    bad.replace(bad.find("0 0.7071067811865476 0 0.7071067811865476"), 41, "0 0 0 0");
    EXPECT_CONTAINS(importError(write("quat.scene", bad)), "quaternion is zero");
    EXPECT_CONTAINS(importError(write("extra.scene", good + "* more\n")), "after the closing '.'");
    EXPECT_ERROR(importError(dir.path() / "missing.scene"), (dir.path() / "missing.scene").string() + ": cannot open");
    EXPECT_CONTAINS(importError(write("empty.scene", "\n\n")), "empty");
    // A huge shape count is refused before anything is allocated.
    bad = good;
    bad.replace(bad.find("* table\n1\n"), 10, "* table\n99999999999\n");
    EXPECT_CONTAINS(importError(write("count.scene", bad)), "number of shapes");
}
