// Scene files: parsing, units, round trips, atomic saves, MoveIt import, and one test per bad input.
#include <gtest/gtest.h>

#include <random>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Scene.h"
#include "pathlab/core/SceneIO.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

constexpr double kPi = 3.14159265358979323846;

const fs::path kData = fs::path(PATHLAB_TEST_DATA_DIR) / "scenes";
const fs::path kSource = fs::path(PATHLAB_SOURCE_DIR);

std::string readFile(const fs::path &p)
{
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

void writeFile(const fs::path &p, const std::string &text)
{
    std::ofstream out(p, std::ios::binary);
    out << text;
}

/// A fresh folder under the system temp dir, removed at the end of the test.
class TempDir
{
public:
    TempDir()
    {
        static int counter = 0;
        path_ = fs::temp_directory_path() /
                ("pathlab_scene_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir()
    {
        std::error_code ec;
        fs::remove_all(path_, ec);
    }
    const fs::path &path() const
    {
        return path_;
    }

private:
    fs::path path_;
};

/// The message of the Error that parsing @p yaml (named "bad.yaml") throws; fails the test when none is.
std::string parseError(const std::string &yaml)
{
    try
    {
        parseScene(yaml, "bad.yaml", "/tmp");
    }
    catch (const Error &e)
    {
        return e.what();
    }
    catch (const std::exception &e)
    {
        ADD_FAILURE() << "wrong exception type: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no error for:\n" << yaml;
    return {};
}

std::string loadError(const fs::path &file)
{
    try
    {
        loadScene(file);
    }
    catch (const Error &e)
    {
        return e.what();
    }
    ADD_FAILURE() << "no error loading " << file;
    return {};
}

std::string importError(const fs::path &file)
{
    try
    {
        importMoveItScene(file);
    }
    catch (const Error &e)
    {
        return e.what();
    }
    ADD_FAILURE() << "no error importing " << file;
    return {};
}

/// Error messages are exactly one line and start with the location.
#define EXPECT_ERROR(message, prefix)                                                                 \
    do                                                                                                \
    {                                                                                                 \
        const std::string m_ = (message);                                                             \
        EXPECT_EQ(m_.find('\n'), std::string::npos) << m_;                                            \
        EXPECT_EQ(m_.rfind(prefix, 0), 0u) << "message: " << m_ << "\nexpected prefix: " << (prefix); \
    } while (0)

#define EXPECT_CONTAINS(message, part)                            \
    EXPECT_NE(std::string(message).find(part), std::string::npos) \
        << "message: " << (message) << "\nexpected to contain: " << (part)

// A valid arm scene (mm/deg) that the bad-input tests alter one line at a time.
const std::string kArmHead =
    "name: t\n"
    "units: {length: mm, angle: deg}\n"
    "robot: {urdf: arm.urdf, tool_link: tcp}\n";

Scene parseText(const std::string &yaml, const fs::path &base = "/scenes")
{
    return parseScene(yaml, "test.yaml", base);
}

/// emit → parse gives an equal scene, and emitting again gives the same text (stable output).
void expectRoundTrip(const Scene &scene)
{
    const std::string text = emitScene(scene);
    const Scene again = parseScene(text, scene.sourceName.empty() ? "emitted.yaml" : scene.sourceName, scene.baseDir);
    EXPECT_TRUE(again == scene) << "round trip changed the scene; emitted:\n" << text;
    EXPECT_EQ(emitScene(again), text);
}

}  // namespace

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
// Round trips and saving.

TEST(SceneIO, EmitsTheIssueExampleAsWritten)
{
    // Key order, flow style and numbers as documented in docs/scene-format.md: mm values come back as typed.
    const Scene s = loadScene(kData / "issue_example.yaml");
    const std::string expected =
        "name: bezier_case1\n"
        "units: {length: mm, angle: deg}\n"
        "robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}\n"
        "obstacles:\n"
        "  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [302.5, 180, 180]}\n"
        "  - {name: ball, sphere: {radius: 25}, position: [200, 150, 100]}\n"
        "  - {name: post, cylinder: {radius: 10, length: 200}, position: [100, 300, 100]}\n"
        "  - {name: wall1, wall: {from: [20, 40], to: [40, 20], thickness: 2}}\n"
        "start: {tool: {position: [262.5, 80, 130], pitch: -90}}\n"
        "goal: {tool: {position: [362.5, 280, 280], pitch: -90}}\n"
        "bezier: {control_points: [[262.5, 80, 130], [302.5, 180, 180], [162.5, 230, 130], [362.5, 280, 280]]}\n";
    EXPECT_EQ(emitScene(s), expected);
}

TEST(SceneIO, RoundTripsEverySceneFile)
{
    std::vector<fs::path> files;
    for (const fs::path &root : {kSource / "scenes", kData})
    {
        if (!fs::exists(root))
            continue;
        for (const auto &entry : fs::recursive_directory_iterator(root))
            if (entry.is_regular_file() && entry.path().extension() == ".yaml")
                files.push_back(entry.path());
    }
    ASSERT_FALSE(files.empty());  // at least this test's own fixtures
    for (const fs::path &f : files)
    {
        SCOPED_TRACE(f.string());
        const Scene s = loadScene(f);
        expectRoundTrip(s);
        // Numbers written in the file's units come back with the digits the author typed, not with the
        // noise of a unit conversion (302.49999999999994, 0.30000000000000004).
        const std::string text = emitScene(s);
        EXPECT_FALSE(std::regex_search(text, std::regex("[0-9]\\.[0-9]*(0{6,}[1-9]|9{6,}[0-9])"))) << text;
    }
}

TEST(SceneIO, RoundTripsTheDocumentationExamples)
{
    // Every ```yaml block in docs/scene-format.md is a valid scene (resolved as if it sat in scenes/paper).
    const fs::path doc = kSource / "docs" / "scene-format.md";
    if (!fs::exists(doc))
        GTEST_SKIP() << "docs/scene-format.md not written yet";
    const std::string text = readFile(doc);
    const std::regex block("```yaml\n([\\s\\S]*?)```");
    int count = 0;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), block); it != std::sregex_iterator(); ++it)
    {
        SCOPED_TRACE("docs example " + std::to_string(count));
        const Scene s = parseScene((*it)[1].str(), "docs/scene-format.md", kSource / "scenes" / "paper");
        expectRoundTrip(s);
        ++count;
    }
    EXPECT_GE(count, 3);
}

TEST(SceneIO, RoundTripsScenesBuiltInCode)
{
    // Values not read from a file: the emitter writes enough digits to reproduce them exactly.
    Scene s;
    s.name = "built";
    s.units = {LengthUnit::Millimetre, AngleUnit::Degree};
    s.robot.model = UrdfRobot{"arm.urdf", "/x/arm.urdf", "tcp"};
    s.baseDir = "/x";
    SceneObstacle o;
    o.name = "odd";
    o.geometry = BoxShape{{0.1, 1.0 / 3.0, 0.30000000000000004}};
    o.position = {kPi / 10, -0.0, 1e-7};
    o.rpy = {0.1, 0.2, 0.3};
    s.obstacles.push_back(o);
    s.start = SceneTarget{JointTarget{{0.1, -1.0 / 7.0}}, {}};
    s.planning.motionResolution = 1.0 / 300.0;
    const std::string text = emitScene(s);
    const Scene again = parseScene(text, "built.yaml", "/x");
    ASSERT_EQ(again.obstacles.size(), 1u);
    const auto &box = std::get<BoxShape>(again.obstacles[0].geometry);
    EXPECT_NEAR(box.size.y(), 1.0 / 3.0, 1e-15);
    EXPECT_NEAR(again.obstacles[0].position.x(), kPi / 10, 1e-15);
    EXPECT_NEAR(again.obstacles[0].rpy.z(), 0.3, 1e-15);
    EXPECT_NEAR(std::get<JointTarget>(again.start->value).joints[1], -1.0 / 7.0, 1e-15);
    EXPECT_EQ(*again.planning.motionResolution, 1.0 / 300.0);
    EXPECT_NE(text.find("size: [100, "), std::string::npos) << text;  // 0.1 m is written "100", not 100.00000000000001
}

TEST(SceneIO, RoundTripsAwkwardStrings)
{
    for (const std::string &name :
         {std::string("null"), std::string("123"), std::string("my box"), std::string("a: b"), std::string("#x"),
          std::string("- x"), std::string("tab\there"), std::string("B\xc3\xa9zier"), std::string("\"quoted\""),
          std::string("back\\slash"), std::string(".inf"), std::string("true")})
    {
        SCOPED_TRACE(name);
        Scene s = parseText("robot: {urdf: a.urdf}\n");
        s.name = name;
        s.obstacles.push_back(SceneObstacle{name, SphereShape{1.0}, {}, {}, {}, {}});
        expectRoundTrip(s);
    }
    for (const std::string &d :
         {std::string("one line"), std::string("two\nlines"), std::string("two\nlines\n"),
          std::string("gap\n\nline\n\n"), std::string("  leading spaces\nx"), std::string("trailing \nx"),
          std::string("tab\tinside\nx"), std::string("# not a comment\n- not a list\n"), std::string("x\n  indented\n"),
          std::string("\nstarts with newline"), std::string("bell\a")})
    {
        SCOPED_TRACE(d);
        Scene s = parseText("robot: {urdf: a.urdf}\n");
        s.description = d;
        expectRoundTrip(s);
    }
}

TEST(SceneIO, SaveWritesALoadableFileAndKeepsTheUrdfReachable)
{
    TempDir dir;
    const Scene s = loadScene(kData / "issue_example.yaml");
    const fs::path same = kData.parent_path() / "scenes";  // not written: only compare resolved paths
    (void)same;
    fs::create_directories(dir.path() / "deeper");
    const fs::path out = dir.path() / "deeper" / "copy.yaml";
    saveScene(s, out);
    const Scene back = loadScene(out);
    // The relative URDF path is rewritten for the new folder, so it still names the same file.
    EXPECT_EQ(back.urdfRobot()->urdfPath, s.urdfRobot()->urdfPath);
    EXPECT_NE(back.urdfRobot()->urdf, s.urdfRobot()->urdf);
    Scene expected = s;
    std::get<UrdfRobot>(expected.robot.model).urdf = back.urdfRobot()->urdf;
    EXPECT_TRUE(back == expected);
    // Saving where it came from keeps the path as written.
    const Scene local =
        parseScene(readFile(kData / "issue_example.yaml"), (dir.path() / "x.yaml").string(), dir.path());
    saveScene(local, dir.path() / "x.yaml");
    EXPECT_EQ(loadScene(dir.path() / "x.yaml").urdfRobot()->urdf, "../robots/labvolt5250/labvolt5250.urdf");
    EXPECT_TRUE(loadScene(dir.path() / "x.yaml") == local);
}

TEST(SceneIO, InterruptedSaveKeepsTheOldFile)
{
    TempDir dir;
    const fs::path file = dir.path() / "scene.yaml";
    const std::string original = readFile(kData / "point_planar.yaml");
    writeFile(file, original);
    Scene changed = loadScene(file);
    changed.name = "changed";

    // A writer that gets half the bytes out and then fails, like a full disk or a crash mid-write.
    const SceneFileWriter failing = [](int fd, std::string_view bytes)
    {
        const std::string_view half = bytes.substr(0, bytes.size() / 2);
        ASSERT_EQ(::write(fd, half.data(), half.size()), static_cast<ssize_t>(half.size()));
        throw std::runtime_error("simulated disk full");
    };
    try
    {
        saveScene(changed, file, failing);
        FAIL() << "saveScene did not report the failed write";
    }
    catch (const Error &e)
    {
        EXPECT_CONTAINS(e.what(), file.string());
        EXPECT_CONTAINS(e.what(), "simulated disk full");
    }
    EXPECT_EQ(readFile(file), original);
    // No temporary file is left behind.
    std::vector<std::string> names;
    for (const auto &entry : fs::directory_iterator(dir.path()))
        names.push_back(entry.path().filename().string());
    EXPECT_EQ(names, std::vector<std::string>{"scene.yaml"});

    // The same save with the normal writer replaces the file.
    saveScene(changed, file);
    EXPECT_EQ(loadScene(file).name, "changed");
}

TEST(SceneIO, SaveIntoAMissingFolderFailsCleanly)
{
    TempDir dir;
    const Scene s = loadScene(kData / "point_3d.yaml");
    try
    {
        saveScene(s, dir.path() / "no" / "such" / "dir" / "x.yaml");
        FAIL() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_CONTAINS(e.what(), "x.yaml");
    }
}

TEST(SceneIO, EmitRefusesARobotWithoutUrdf)
{
    Scene s = importMoveItScene(kData / "moveit_old.scene");
    try
    {
        emitScene(s);
        FAIL() << "no error";
    }
    catch (const Error &e)
    {
        EXPECT_CONTAINS(e.what(), "robot.urdf");
    }
    s.robot.model = UrdfRobot{"arm.urdf", "/x/arm.urdf", "tcp"};
    EXPECT_NO_THROW(emitScene(s));
}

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
    withRobot.robot.model = UrdfRobot{"arm.urdf", (kData / "arm.urdf").lexically_normal(), "tcp"};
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
    bad.replace(bad.find("sphere"), 6, "mesh");
    m = importError(write("mesh.scene", bad));
    EXPECT_ERROR(m, (dir.path() / "mesh.scene").string() + ":11:1: ball.shapes[0]: ");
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

// ------------------------------------------------------------------------------------------------------------
// Helpers for later checks.

TEST(SceneIO, CollisionObstaclesAndWallBoxes)
{
    const Scene s = loadScene(kData / "every_key.yaml");
    const std::vector<Obstacle> c = collisionObstacles(s);
    ASSERT_EQ(c.size(), s.obstacles.size());
    EXPECT_EQ(c[0].name, "table");
    EXPECT_EQ(c[0].shape.type, ShapeType::Box);
    EXPECT_TRUE(c[0].pose.translation().isApprox(Eigen::Vector3d(0, 0, -0.01)));
    EXPECT_EQ(c[2].shape.type, ShapeType::Cylinder);
    EXPECT_TRUE(c[2].pose.linear().isApprox(rpyToRotation(s.obstacles[2].rpy)));
    // The fence: 40 cm long plus square caps of half the 0.5 cm thickness at each end, 40 cm tall, on z = 0.
    EXPECT_EQ(c[3].shape.type, ShapeType::Box);
    EXPECT_TRUE(c[3].shape.size.isApprox(Eigen::Vector3d(0.405, 0.005, 0.4)));
    EXPECT_NEAR(c[3].pose.translation().z(), 0.2, 1e-12);

    // A planar diagonal wall: centred between its ends, turned along them, 2 m of extrusion about the plane.
    const WallBox w = wallBox(WallShape{{0.2, 0.4}, {0.4, 0.2}, 0.02, 0.0});
    EXPECT_NEAR(w.size.x(), std::hypot(0.2, 0.2) + 0.02, 1e-12);
    EXPECT_EQ(w.size.z(), 2.0);
    EXPECT_TRUE(w.pose.translation().isApprox(Eigen::Vector3d(0.3, 0.3, 0.0)));
    EXPECT_TRUE((w.pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, -1, 0).normalized()));

    // rpy conversions are inverse to each other away from gimbal lock.
    const Eigen::Vector3d rpy(0.3, -1.2, 2.9);
    EXPECT_TRUE(rotationToRpy(rpyToRotation(rpy)).isApprox(rpy, 1e-12));
    // sceneLocation cites the obstacle's line.
    EXPECT_EQ(sceneLocation(s, s.obstacles[1].mark, "obstacles[1]", "in collision"),
              (kData / "every_key.yaml").string() + ":20:5: obstacles[1]: in collision");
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
        parseError(kArmHead + "obstacles:\n  - {name: a, cone: {radius: 1, length: 2}, position: [0, 0, 0]}\n"),
        "bad.yaml:5:15: obstacles[0]: unknown obstacle type 'cone' (expected box, sphere, cylinder or wall)");
    EXPECT_CONTAINS(
        parseError(kArmHead + "obstacles:\n  - {name: a, cylindre: {radius: 1, length: 2}, position: [0, 0, 0]}\n"),
        "(did you mean 'cylinder'?)");
    EXPECT_ERROR(parseError(kArmHead + "obstacles:\n  - {name: a, position: [0, 0, 0]}\n"),
                 "bad.yaml:5:5: obstacles[0]: expected one shape: box, sphere, cylinder or wall");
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
        "bad.yaml:4:31: planning.motion_resolution: is a fraction of the state space's extent, in (0, 1]; got 2");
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

TEST(SceneIO, ValuesComputedInSiRoundTripToWithinOneUnitInTheLastPlace)
{
    // GUI edits compute positions in metres (midpoints, drags). In a file written in mm, x mm reads back as
    // x / 1000 m, and not every double is such a quotient (doubles near 36 are spaced wider, over 1000, than
    // doubles near 0.036): those values come back as the nearest one that is, at most one ulp away; a second
    // round trip is then exact. Values read from a file always come back exactly (RoundTripsEverySceneFile).
    Scene scene = loadScene(kSource / "scenes/paper/bezier_case1.yaml");
    ASSERT_FALSE(scene.obstacles.empty());
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-0.6, 0.6), angle(-3.1, 3.1);
    int inexact = 0;
    for (int i = 0; i < 500 && !::testing::Test::HasFailure(); ++i)
    {
        SceneObstacle &o = scene.obstacles[static_cast<std::size_t>(i) % scene.obstacles.size()];
        o.position = Eigen::Vector3d(u(rng), u(rng), u(rng));
        o.rpy = Eigen::Vector3d(angle(rng), angle(rng), angle(rng));
        const Scene once = parseScene(emitScene(scene), scene.sourceName, scene.baseDir);
        for (std::size_t k = 0; k < scene.obstacles.size(); ++k)
            for (int j = 0; j < 3; ++j)
            {
                const double a = scene.obstacles[k].position[j], b = once.obstacles[k].position[j];
                const double ra = scene.obstacles[k].rpy[j], rb = once.obstacles[k].rpy[j];
                inexact += (a != b) + (ra != rb);
                EXPECT_LE(std::abs(a - b), std::abs(std::nextafter(a, 2 * a) - a)) << a;
                EXPECT_LE(std::abs(ra - rb), std::abs(std::nextafter(ra, 2 * ra) - ra)) << ra;
            }
        expectRoundTrip(once);
    }
    std::cout << inexact << " of 6000 computed values moved by one ulp in the first round trip\n";
}
