// The scene reader (core/src/scene/SceneReader.cpp and the YAML field reader under it): parsing, units, defaults,
// and one test per bad input, each checking the location and field of the one-line message.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "SceneTestSupport.h"

using namespace pathlab::core;
using namespace pathlab::test;

// ------------------------------------------------------------------------------------------------------------
// Parsing and units.

TEST(SceneIO, ParsesTheIssueExample)
{
    const Scene s = loadScene(kData / "issue_example.yaml");
    EXPECT_EQ(s.name, "bezier_case1");
    EXPECT_EQ(s.units.length, LengthUnit::Millimetre);
    EXPECT_EQ(s.units.angle, AngleUnit::Degree);
    ASSERT_NE(s.urdfRobot(), nullptr);
    EXPECT_EQ(s.urdfRobot()->urdf, "../robots/labvolt5250/labvolt5250.urdf");
    EXPECT_EQ(s.urdfRobot()->urdfPath,
              (kData.parent_path() / "robots/labvolt5250/labvolt5250.urdf").lexically_normal());
    EXPECT_TRUE(s.urdfRobot()->urdfPath.is_absolute());
    EXPECT_EQ(s.urdfRobot()->toolLink, "tcp");
    EXPECT_FALSE(s.planar());
    EXPECT_FALSE(s.bounds.has_value());

    ASSERT_EQ(s.obstacles.size(), 4u);
    EXPECT_EQ(s.obstacles[0].name, "obstacle1");
    ASSERT_TRUE(std::holds_alternative<BoxShape>(s.obstacles[0].geometry));
    EXPECT_DOUBLE_EQ(std::get<BoxShape>(s.obstacles[0].geometry).size.x(), 0.04);
    EXPECT_DOUBLE_EQ(s.obstacles[0].position.x(), 0.3025);
    EXPECT_EQ(s.obstacles[0].mark.line, 7);
    EXPECT_EQ(s.obstacles[0].mark.column, 5);
    EXPECT_EQ(s.obstacles[1].name, "ball");
    EXPECT_DOUBLE_EQ(std::get<SphereShape>(s.obstacles[1].geometry).radius, 0.025);
    EXPECT_EQ(s.obstacles[2].name, "post");
    EXPECT_DOUBLE_EQ(std::get<CylinderShape>(s.obstacles[2].geometry).length, 0.2);
    EXPECT_TRUE(s.obstacles[2].rpy.isZero(0.0));
    const auto &wall = std::get<WallShape>(s.obstacles[3].geometry);
    EXPECT_DOUBLE_EQ(wall.from.x(), 0.02);
    EXPECT_DOUBLE_EQ(wall.to.y(), 0.02);
    EXPECT_DOUBLE_EQ(wall.thickness, 0.002);
    EXPECT_EQ(wall.height, 0.0);

    ASSERT_TRUE(s.start && s.goal);
    const auto &start = std::get<ToolTarget>(s.start->value);
    EXPECT_DOUBLE_EQ(start.position.x(), 0.2625);
    EXPECT_DOUBLE_EQ(start.position.z(), 0.13);
    ASSERT_TRUE(start.pitch.has_value());
    EXPECT_DOUBLE_EQ(*start.pitch, -kPi / 2);
    EXPECT_FALSE(start.roll.has_value());
    EXPECT_EQ(s.start->mark.line, 11);
    EXPECT_EQ(s.goal->mark.line, 12);
    ASSERT_TRUE(s.bezier.has_value());
    ASSERT_EQ(s.bezier->controlPoints.size(), 4u);
    EXPECT_DOUBLE_EQ(s.bezier->controlPoints[2].x(), 0.1625);
    EXPECT_FALSE(s.planning.timeLimit.has_value());
}

TEST(SceneIO, ConvertsUnitsToSi)
{
    // Exact known values: mm and cm divide by 1000 and 100, degrees multiply by pi/180.
    const Scene mm =
        parseText(kArmHead +
                  "obstacles:\n"
                  "  - {name: a, box: {size: [1000, 250, 1]}, position: [-302.5, 0, 1e3], rpy: [90, -45, 180]}\n"
                  "start: {joints: [0, 45, -30, 360, 1]}\n"
                  "planning: {padding: 5}\n");
    const auto &box = std::get<BoxShape>(mm.obstacles[0].geometry);
    EXPECT_EQ(box.size.x(), 1.0);
    EXPECT_EQ(box.size.y(), 0.25);
    EXPECT_EQ(box.size.z(), 0.001);
    EXPECT_EQ(mm.obstacles[0].position.x(), -0.3025);
    EXPECT_EQ(mm.obstacles[0].position.z(), 1.0);
    EXPECT_DOUBLE_EQ(mm.obstacles[0].rpy.x(), kPi / 2);
    EXPECT_DOUBLE_EQ(mm.obstacles[0].rpy.y(), -kPi / 4);
    EXPECT_DOUBLE_EQ(mm.obstacles[0].rpy.z(), kPi);
    const auto &joints = std::get<JointTarget>(mm.start->value).joints;
    ASSERT_EQ(joints.size(), 5u);
    EXPECT_EQ(joints[0], 0.0);
    EXPECT_DOUBLE_EQ(joints[1], kPi / 4);
    EXPECT_DOUBLE_EQ(joints[2], -kPi / 6);
    EXPECT_DOUBLE_EQ(joints[3], 2 * kPi);
    EXPECT_DOUBLE_EQ(joints[4], kPi / 180);
    EXPECT_EQ(*mm.planning.padding, 0.005);

    const Scene cm =
        parseText("robot: {point: 2, radius: 50}\nunits: {length: cm}\nbounds: {min: [0, 0], max: [100, 250]}\n");
    EXPECT_EQ(cm.pointRobot()->radius, 0.5);
    EXPECT_EQ(cm.bounds->max.x(), 1.0);
    EXPECT_EQ(cm.bounds->max.y(), 2.5);
    EXPECT_EQ(cm.bounds->max.z(), 0.0);
    EXPECT_EQ(cm.units.angle, AngleUnit::Radian);  // default

    const Scene si =
        parseText("robot: {urdf: a.urdf}\nstart: {tool: {position: [0.3025, 0.1, 0.2], pitch: 1.5, roll: -0.25}}\n");
    EXPECT_EQ(si.units.length, LengthUnit::Metre);
    const auto &tool = std::get<ToolTarget>(si.start->value);
    EXPECT_EQ(tool.position.x(), 0.3025);
    EXPECT_EQ(*tool.pitch, 1.5);
    EXPECT_EQ(*tool.roll, -0.25);
}

TEST(SceneIO, DefaultsAndGeneratedNames)
{
    const Scene s = parseScene(
        "robot: {urdf: /abs/arm.urdf}\n"
        "obstacles:\n"
        "  - {box: {size: [1, 1, 1]}, position: [0, 0, 0]}\n"
        "  - {name: b, sphere: {radius: 1}, position: [0, 0, 0]}\n"
        "  - {sphere: {radius: 1}, position: [0, 0, 0]}\n",
        "some/dir/my_scene.yaml", "/base");
    EXPECT_EQ(s.name, "my_scene");  // the file's stem
    EXPECT_EQ(s.urdfRobot()->toolLink, "tcp");
    EXPECT_EQ(s.urdfRobot()->urdfPath, fs::path("/abs/arm.urdf"));
    ASSERT_EQ(s.obstacles.size(), 3u);
    EXPECT_EQ(s.obstacles[0].name, "obstacle1");
    EXPECT_EQ(s.obstacles[2].name, "obstacle3");
    EXPECT_FALSE(s.start.has_value());
    EXPECT_FALSE(s.planning.motionResolution.has_value());
    EXPECT_EQ(s.sourceName, "some/dir/my_scene.yaml");
}

TEST(SceneIO, ParsesPointRobotsAndEveryKey)
{
    const Scene planar = loadScene(kData / "point_planar.yaml");
    EXPECT_TRUE(planar.planar());
    EXPECT_EQ(planar.pointRobot()->dimension, 2);
    EXPECT_EQ(planar.pointRobot()->radius, 0.005);
    EXPECT_EQ(std::get<PointTarget>(planar.goal->value).position, Eigen::Vector3d(0.705, 0.6, 0.0));
    EXPECT_EQ(planar.obstacles[1].position, Eigen::Vector3d(0.7, 0.7, 0.0));

    const Scene space = loadScene(kData / "point_3d.yaml");
    EXPECT_FALSE(space.planar());
    EXPECT_EQ(space.pointRobot()->dimension, 3);
    EXPECT_EQ(space.bounds->max.z(), 1.5);
    EXPECT_EQ(*space.planning.timeLimit, 1.0);

    const Scene all = loadScene(kData / "every_key.yaml");
    EXPECT_EQ(all.description, "A scene that uses every key.\nSecond line, with \"quotes\" and a colon: here.\n");
    EXPECT_EQ(all.urdfRobot()->toolLink, "gripper_tip");
    EXPECT_EQ(all.obstacles[1].name, "ball #1");
    EXPECT_EQ(*all.obstacles[0].color, Eigen::Vector4d(0.6, 0.4, 0.2, 1.0));
    EXPECT_EQ(*all.obstacles[1].color, Eigen::Vector4d(1, 0, 0, 0.5));
    EXPECT_EQ(all.obstacles[2].name, "obstacle3");
    EXPECT_EQ(std::get<WallShape>(all.obstacles[3].geometry).height, 0.4);
    EXPECT_DOUBLE_EQ(*std::get<ToolTarget>(all.goal->value).roll, 15 * kPi / 180);
    EXPECT_EQ(*all.planning.motionResolution, 0.005);
    EXPECT_EQ(*all.planning.padding, 0.005);
    EXPECT_EQ(*all.planning.timeLimit, 2.5);
    EXPECT_EQ(*all.planning.planner, "RRTConnect");
    EXPECT_EQ(*all.planning.seed, 42u);
    EXPECT_EQ(all.bezier->controlPoints.size(), 3u);
}

// ------------------------------------------------------------------------------------------------------------
// Bad input: one test per case, each checking the location and the field named in the one-line message.

TEST(SceneBadInput, MissingFile)
{
    EXPECT_ERROR(loadError("/nonexistent/dir/scene.yaml"),
                 "/nonexistent/dir/scene.yaml: cannot open scene file: no such file");
}

TEST(SceneBadInput, UnreadableFile)
{
    TempDir dir;
    // A folder where a file is expected.
    EXPECT_ERROR(loadError(dir.path()), dir.path().string() + ": cannot open scene file: is a directory");
    // A file without read permission (root reads everything, so only checked for other users).
    const fs::path locked = dir.path() / "locked.yaml";
    writeFile(locked, kArmHead);
    fs::permissions(locked, fs::perms::none);
    if (::geteuid() != 0)
        EXPECT_ERROR(loadError(locked), locked.string() + ": cannot open scene file: Permission denied");
}

TEST(SceneBadInput, InvalidYaml)
{
    const std::string m = parseError(kArmHead + "obstacles: [1, 2\nstart: 3\n");
    EXPECT_ERROR(m, "bad.yaml:5:6: invalid YAML: ");
    EXPECT_CONTAINS(m, "end of sequence flow not found");
    EXPECT_ERROR(parseError("name: \"unterminated\n"), "bad.yaml:");
    EXPECT_ERROR(parseError("a: b: c\n"), "bad.yaml:1:5: invalid YAML: illegal map value");
    EXPECT_ERROR(parseError("robot: *nowhere\n"), "bad.yaml:1:8: invalid YAML: the referenced anchor is not defined");
}

TEST(SceneBadInput, InputsThatHangYamlCppLoadAll)
{
    // yaml-cpp 0.7's LoadAll loops, allocating without end, on a stray top-level ',' (jbeder/yaml-cpp#1040).
    EXPECT_ERROR(parseError(","), "bad.yaml:1:1: invalid YAML: unexpected ','");
    EXPECT_ERROR(parseError(", A comment that lost its '#'\nname: x\n"), "bad.yaml:1:1: invalid YAML: unexpected ','");
    EXPECT_ERROR(parseError("- a\n, b\n"), "bad.yaml:2:1: invalid YAML: unexpected ','");
    // The input of falcosecurity/falco#3281, which hit the same loop.
    EXPECT_ERROR(parseError("- macro: exclude_commands\n  condition:\n    (user.uid = 1001 and proc.args in (\n"
                            "\"/usr/local/bin/script_metrics.sh\",\n    \"-c rsync\"\n    )  )\n    )"),
                 "bad.yaml:");
    // Scanner loops of older yaml-cpp versions (jbeder/yaml-cpp#499, #793) fail cleanly too.
    for (const std::string text : {"[:", "{:", "[[:", "{# ke\ny{:"})
        EXPECT_ERROR(parseError(text), "bad.yaml:");
}

TEST(SceneBadInput, EmptyFileMultipleDocumentsAndNonMapping)
{
    EXPECT_ERROR(parseError(""), "bad.yaml: empty scene file");
    EXPECT_ERROR(parseError("# only a comment\n"), "bad.yaml: empty scene file");
    EXPECT_ERROR(parseError(kArmHead + "---\n" + kArmHead), "bad.yaml:4:1: expected one YAML document, found 2");
    EXPECT_ERROR(parseError("- 1\n- 2\n"), "bad.yaml:1:1: a scene file is a mapping");
}

TEST(SceneBadInput, UnknownTopLevelKey)
{
    const std::string m = parseError(kArmHead + "obstacle:\n  - {name: a, sphere: {radius: 1}, position: [0, 0, 0]}\n");
    EXPECT_ERROR(m, "bad.yaml:4:1: unknown key 'obstacle' (did you mean 'obstacles'?)");
    EXPECT_ERROR(parseError(kArmHead + "colour: red\n"), "bad.yaml:4:1: unknown key 'colour'");
    EXPECT_EQ(parseError(kArmHead + "colour: red\n").find("did you mean"), std::string::npos);
}

TEST(SceneBadInput, UnknownNestedKey)
{
    EXPECT_ERROR(parseError("robot: {urdf: a.urdf, tool_lnk: tcp}\n"),
                 "bad.yaml:1:23: robot: unknown key 'tool_lnk' (did you mean 'tool_link'?)");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}, positon: [0, 0, 0]}\n"),
                 "bad.yaml:5:36: obstacles[0]: unknown key 'positon' (did you mean 'position'?)");
    EXPECT_ERROR(
        parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1, size: 2}, position: [0, 0, 0]}\n"),
        "bad.yaml:5:35: obstacles[0].sphere: unknown key 'size'");
    EXPECT_ERROR(parseError(kArmHead + "units: {length: mm}\n"),
                 "bad.yaml:4:1: duplicate key 'units' (first at line 2)");
    EXPECT_ERROR(parseError(kArmHead + "start: {tool: {position: [1, 2, 3], pitch: 1, yaw: 2}}\n"),
                 "bad.yaml:4:47: start.tool: unknown key 'yaw'");
}

TEST(SceneBadInput, UnknownObstacleType)
{
    EXPECT_ERROR(
        parseError(kArmHead + "obstacles:\n  - {name: a, torus: {radius: 1, length: 2}, position: [0, 0, 0]}\n"),
        "bad.yaml:5:15: obstacles[0]: unknown obstacle type 'torus' (expected box, sphere, cylinder, wall, mesh or cone)");
    EXPECT_CONTAINS(
        parseError(kArmHead + "obstacles:\n  - {name: a, cylindre: {radius: 1, length: 2}, position: [0, 0, 0]}\n"),
        "(did you mean 'cylinder'?)");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:5: obstacles[0]: expected one shape: box, sphere, cylinder, wall, mesh or cone");
    EXPECT_ERROR(
        parseError(kArmHead +
                   "obstacles:\n  - {name: a, box: {size: [1, 1, 1]}, sphere: {radius: 1}, position: [0, 0, 0]}\n"),
        "bad.yaml:5:47: obstacles[0].sphere: an obstacle has one shape; it already has box");
}

TEST(SceneBadInput, WrongTypes)
{
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: big}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:32: obstacles[0].sphere.radius: expected a number, got 'big'");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, box: {size: 40}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:27: obstacles[0].box.size: expected 3 positive numbers, got '40'");
    EXPECT_ERROR(parseError(kArmHead + "obstacles: {name: a}\n"),
                 "bad.yaml:4:12: obstacles: expected a list of obstacles, got a mapping");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: [a, b], sphere: {radius: 1}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:12: obstacles[0].name: expected a string, got [a, b]");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: '1'}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:32: obstacles[0].sphere.radius: expected a number, got the quoted string '1'");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}, position: [0, x, 0]}\n"),
                 "bad.yaml:5:50: obstacles[0].position[1]: expected a number, got 'x'");
    EXPECT_ERROR(parseError("robot: arm.urdf\n"), "bad.yaml:1:8: robot: expected a mapping, got 'arm.urdf'");
    EXPECT_ERROR(parseError("robot:\n"), "bad.yaml:1:1: robot: expected a mapping, got nothing");
    EXPECT_ERROR(parseError("robot: {point: 2.5}\n"),
                 "bad.yaml:1:16: robot.point: expected an integer from 2 to 3, got '2.5'");
    EXPECT_ERROR(parseError("robot: {point: 4}\n"),
                 "bad.yaml:1:16: robot.point: expected an integer from 2 to 3, got '4'");
    EXPECT_ERROR(parseError(kArmHead + "planning: {seed: -1}\n"),
                 "bad.yaml:4:18: planning.seed: expected an integer from 0 to 4294967295");
    EXPECT_ERROR(
        parseError(kArmHead + "planning: {motion_resolution: 2}\n"),
        "bad.yaml:4:31: planning.motion_resolution: is a fraction of the state space's extent, in [1e-06, 1); got 2");
    EXPECT_ERROR(parseError(kArmHead + "start: {joints: 5}\n"),
                 "bad.yaml:4:17: start.joints: expected a list of 1 to 64 joint values");
}

TEST(SceneBadInput, WrongVectorLengths)
{
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}, position: [0, 0]}\n"),
                 "bad.yaml:5:46: obstacles[0].position: expected 3 numbers (x, y, z), got [0, 0]");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, box: {size: [1, 1]}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:27: obstacles[0].box.size: expected 3 positive numbers, got [1, 1]");
    EXPECT_ERROR(
        parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}, position: [0, 0, 0], rpy: [0, 0]}\n"),
        "bad.yaml:5:62: obstacles[0].rpy: expected 3 numbers (roll, pitch, yaw), got [0, 0]");
    EXPECT_ERROR(parseError("robot: {point: 2}\nbounds: {min: [0, 0, 0], max: [1, 1]}\n"),
                 "bad.yaml:2:15: bounds.min: expected 2 numbers (x, y), got [0, 0, 0]");
    EXPECT_ERROR(parseError("robot: {point: 3}\nbounds: {min: [0, 0, 0], max: [1, 1, 1]}\nstart: {position: [1, 1]}\n"),
                 "bad.yaml:3:19: start.position: expected 3 numbers (x, y, z), got [1, 1]");
    EXPECT_ERROR(parseError(kArmHead + "bezier: {control_points: [[0, 0, 0]]}\n"),
                 "bad.yaml:4:26: bezier.control_points: expected a list of 2 to 10000 points, got a list of 1 items");
    EXPECT_ERROR(parseError(kArmHead + "bezier: {control_points: [[0, 0, 0], [1, 2]]}\n"),
                 "bad.yaml:4:38: bezier.control_points[1]: expected 3 numbers (x, y, z), got [1, 2]");
    EXPECT_ERROR(
        parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}, position: [0, 0, 0], color: [1, 0]}\n"),
        "bad.yaml:5:64: obstacles[0].color: expected 3 or 4 non-negative numbers (r, g, b[, a] in 0..1), got [1, 0]");
}

TEST(SceneBadInput, NonPositiveSizes)
{
    // The issue's example message, at the offending number.
    const std::string yaml = kArmHead +
                             "obstacles:\n"
                             "  - {name: a, sphere: {radius: 1}, position: [0, 0, 0]}\n"
                             "  - {name: b, sphere: {radius: 1}, position: [0, 0, 0]}\n"
                             "  - {name: c, box: {size: [40, 0, 40]}, position: [0, 0, 0]}\n";
    EXPECT_ERROR(parseError(yaml),
                 "bad.yaml:7:32: obstacles[2].box.size: expected 3 positive numbers, got [40, 0, 40]");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: -1}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:32: obstacles[0].sphere.radius: expected a positive number, got -1");
    EXPECT_ERROR(
        parseError(kArmHead + "obstacles:\n  - {name: a, cylinder: {radius: 1, length: 0}, position: [0, 0, 0]}\n"),
        "bad.yaml:5:45: obstacles[0].cylinder.length: expected a positive number, got 0");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, wall: {from: [0, 0], to: [1, 1], thickness: 0}}\n"),
                 "bad.yaml:5:59: obstacles[0].wall.thickness: expected a positive number, got 0");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, wall: {from: [1, 1], to: [1, 1], thickness: 1}}\n"),
                 "bad.yaml:5:28: obstacles[0].wall.from: from and to are the same point; a wall needs a length");
    EXPECT_ERROR(parseError("robot: {point: 2, radius: -1}\nbounds: {min: [0, 0], max: [1, 1]}\n"),
                 "bad.yaml:1:27: robot.radius: expected a non-negative number, got -1");
    EXPECT_ERROR(parseError(kArmHead + "planning: {padding: -2}\n"),
                 "bad.yaml:4:21: planning.padding: expected a non-negative number, got -2");
    EXPECT_ERROR(parseError(kArmHead + "planning: {time_limit: 0}\n"),
                 "bad.yaml:4:24: planning.time_limit: expected a positive number, got 0");
    EXPECT_ERROR(parseError(kArmHead +
                            "obstacles:\n  - {name: a, sphere: {radius: 1}, position: [0, 0, 0], color: [2, 0, 0]}\n"),
                 "bad.yaml:5:65: obstacles[0].color: colour components are between 0 and 1, got 2");
}

TEST(SceneBadInput, NanAndInfinity)
{
    for (const std::string word : {".nan", ".NaN", ".inf", "-.inf", "+.Inf", "nan", "inf", "-infinity"})
    {
        SCOPED_TRACE(word);
        EXPECT_ERROR(
            parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}, position: [0, " + word + ", 0]}\n"),
            "bad.yaml:5:50: obstacles[0].position[1]: expected a finite number, got " + word);
    }
    EXPECT_ERROR(parseError(kArmHead + "start: {tool: {position: [1, 2, 3], pitch: .nan}}\n"),
                 "bad.yaml:4:44: start.tool.pitch: expected a finite number, got .nan");
}

TEST(SceneBadInput, HugeNumbers)
{
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1e400}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:32: obstacles[0].sphere.radius: number '1e400' is out of range");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1e20}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:32: obstacles[0].sphere.radius: length 1e20 mm is too large (limit 10 km)");
    EXPECT_ERROR(parseError(kArmHead + "start: {joints: [0, 1e9, 0]}\n"),
                 "bad.yaml:4:21: start.joints[1]: angle 1e9 deg is too large");
    EXPECT_ERROR(parseError(kArmHead + "planning: {time_limit: 1e300}\n"),
                 "bad.yaml:4:24: planning.time_limit: number 1e300 is too large");
    EXPECT_ERROR(parseError(kArmHead + "planning: {seed: 99999999999999999999999}\n"),
                 "bad.yaml:4:18: planning.seed: expected an integer");
}

TEST(SceneBadInput, UnknownUnits)
{
    EXPECT_ERROR(parseError("units: {length: inch}\nrobot: {urdf: a.urdf}\n"),
                 "bad.yaml:1:17: units.length: unknown length unit 'inch' (expected mm, cm or m)");
    EXPECT_ERROR(parseError("units: {length: mm, angle: degrees}\nrobot: {urdf: a.urdf}\n"),
                 "bad.yaml:1:28: units.angle: unknown angle unit 'degrees' (expected deg or rad)");
    EXPECT_ERROR(parseError("units: {lenght: mm}\nrobot: {urdf: a.urdf}\n"),
                 "bad.yaml:1:9: units: unknown key 'lenght' (did you mean 'length'?)");
    EXPECT_ERROR(parseError("units: mm\nrobot: {urdf: a.urdf}\n"), "bad.yaml:1:8: units: expected a mapping, got 'mm'");
}

TEST(SceneBadInput, DuplicateObstacleNames)
{
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n"
                                       "  - {name: box1, sphere: {radius: 1}, position: [0, 0, 0]}\n"
                                       "  - {name: box1, sphere: {radius: 2}, position: [0, 0, 0]}\n"),
                 "bad.yaml:6:12: obstacles[1].name: duplicate obstacle name 'box1' (first at line 5)");
    // A written name may also clash with a generated one.
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n"
                                       "  - {sphere: {radius: 1}, position: [0, 0, 0]}\n"
                                       "  - {name: obstacle1, sphere: {radius: 2}, position: [0, 0, 0]}\n"),
                 "bad.yaml:6:12: obstacles[1].name: duplicate obstacle name 'obstacle1' (first at line 5)");
}

TEST(SceneBadInput, MissingRequiredFields)
{
    EXPECT_ERROR(parseError("name: x\n"), "bad.yaml:1:1: missing required key 'robot'");
    EXPECT_ERROR(parseError("robot: {tool_link: tcp}\n"),
                 "bad.yaml:1:8: robot: expected urdf (an arm) or point (a point robot)");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, box: {}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:20: obstacles[0].box: missing required key 'size'");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, sphere: {radius: 1}}\n"),
                 "bad.yaml:5:5: obstacles[0]: missing required key 'position'");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, cylinder: {radius: 1}, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:25: obstacles[0].cylinder: missing required key 'length'");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, wall: {from: [0, 0], thickness: 1}}\n"),
                 "bad.yaml:5:21: obstacles[0].wall: missing required key 'to'");
    EXPECT_ERROR(parseError(kArmHead + "start: {}\n"), "bad.yaml:4:8: start: expected joints or tool");
    EXPECT_ERROR(parseError(kArmHead + "goal: {tool: {pitch: 0}}\n"),
                 "bad.yaml:4:14: goal.tool: missing required key 'position'");
    EXPECT_ERROR(parseError(kArmHead + "bezier: {}\n"), "bad.yaml:4:9: bezier: missing required key 'control_points'");
    EXPECT_ERROR(parseError("robot: {point: 2}\nbounds: {min: [0, 0]}\n"),
                 "bad.yaml:2:9: bounds: missing required key 'max'");
    EXPECT_ERROR(parseError("robot: {point: 2}\nbounds: {min: [0, 0], max: [1, 1]}\nstart: {}\n"),
                 "bad.yaml:3:8: start: missing required key 'position'");
    EXPECT_ERROR(parseError("robot: {urdf: ''}\n"), "bad.yaml:1:15: robot.urdf: must not be empty");
}

TEST(SceneBadInput, BothJointsAndTool)
{
    EXPECT_ERROR(parseError(kArmHead + "start: {joints: [0, 0, 0, 0, 0], tool: {position: [1, 2, 3]}}\n"),
                 "bad.yaml:4:8: start: give either joints or tool, not both");
    EXPECT_ERROR(parseError(kArmHead + "goal: {position: [1, 2, 3]}\n"),
                 "bad.yaml:4:18: goal.position: an arm's target is");
    EXPECT_ERROR(parseError("robot: {point: 2}\nbounds: {min: [0, 0], max: [1, 1]}\nstart: {joints: [0, 0]}\n"),
                 "bad.yaml:3:17: start.joints: a point robot's start and goal are {position: [...]}");
    EXPECT_ERROR(parseError("robot: {urdf: a.urdf, point: 2}\n"),
                 "bad.yaml:1:8: robot: give either urdf or point, not both");
    EXPECT_ERROR(parseError("robot: {urdf: a.urdf, radius: 1}\n"),
                 "bad.yaml:1:31: robot.radius: only point robots have a radius");
}

TEST(SceneBadInput, PointRobotWithoutBounds)
{
    EXPECT_ERROR(parseError("name: p\nrobot: {point: 2}\nstart: {position: [0, 0]}\n"),
                 "bad.yaml:2:8: bounds: required for point robots");
}

TEST(SceneBadInput, BoundsMinNotBelowMax)
{
    EXPECT_ERROR(parseError("robot: {point: 2}\nbounds: {min: [0, 100], max: [100, 100]}\n"),
                 "bad.yaml:2:30: bounds.max: max y must be greater than min y (got min 100, max 100)");
    EXPECT_ERROR(parseError("robot: {point: 3}\nbounds: {min: [0, 0, 5], max: [1, 1, 1]}\n"),
                 "bad.yaml:2:31: bounds.max: max z must be greater than min z (got min 5, max 1)");
    // Arms may give workspace bounds; the same rule applies.
    EXPECT_ERROR(parseError(kArmHead + "bounds: {min: [2, 0, 0], max: [1, 1, 1]}\n"),
                 "bad.yaml:4:31: bounds.max: max x must be greater than min x (got min 2, max 1)");
}

TEST(SceneBadInput, DeepNestingIsRefused)
{
    const std::string flow = "robot: " + std::string(100000, '[') + std::string(100000, ']') + "\n";
    EXPECT_ERROR(parseError(flow), "bad.yaml:1:40: nesting deeper than 32 levels; refused");
    // Block nesting goes to yaml-cpp's own depth guard.
    std::string block = "robot:\n";
    for (int i = 0; i < 3000; ++i)
        block += "- ";
    block += "1\n";
    const std::string m = parseError(block);
    EXPECT_ERROR(m, "bad.yaml:2:");
    EXPECT_CONTAINS(m, "nesting deeper than");
    // Brackets inside quotes and comments do not count.
    EXPECT_NO_THROW(
        parseScene("name: '" + std::string(100, '[') + "'\n# " + std::string(100, '{') + "\nrobot: {urdf: a.urdf}\n",
                   "ok.yaml", "/"));
}

TEST(SceneBadInput, HugeFilesAreRefused)
{
    std::string huge = kArmHead + "description: \"";
    huge.append(kMaxSceneFileBytes, 'x');
    huge += "\"\n";
    EXPECT_ERROR(parseError(huge), "bad.yaml: scene file is too large (over 8 MiB); refused");
    TempDir dir;
    const fs::path file = dir.path() / "huge.yaml";
    writeFile(file, huge);
    EXPECT_ERROR(loadError(file), file.string() + ": scene file is too large (over 8 MiB); refused");
}
