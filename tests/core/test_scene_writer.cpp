// The scene writer (core/src/scene/SceneWriter.cpp): emitted text, round trips through the reader, atomic saves.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <unistd.h>

#include "SceneTestSupport.h"

using namespace pathlab::core;
using namespace pathlab::test;

// ------------------------------------------------------------------------------------------------------------
// Round trips and saving.

namespace
{

/// The URDF robot "arm.urdf" resolved in /x, tool link "tcp".
UrdfRobot armAtX()
{
    UrdfRobot robot;
    robot.urdf = "arm.urdf";
    robot.urdfPath = "/x/arm.urdf";
    robot.toolLink = "tcp";
    return robot;
}

}  // namespace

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
    ASSERT_TRUE(fs::is_regular_file(doc)) << doc << " is missing: the format's examples are part of this test";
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
    s.robot.model = armAtX();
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
    // Names, awkward in YAML but valid (a control character such as a tab is refused in names: Names.h, issue 16);
    // free text keeps even those (descriptions, below).
    for (const std::string &name :
         {std::string("null"), std::string("123"), std::string("my box"), std::string("a: b"), std::string("#x"),
          std::string("- x"), std::string("B\xc3\xa9zier"), std::string("\"quoted\""), std::string("back\\slash"),
          std::string(".inf"), std::string("true")})
    {
        SCOPED_TRACE(name);
        Scene s = parseText("robot: {urdf: a.urdf}\n");
        // Output files are named after the scene: a path separator is refused there, not in obstacle names.
        s.name = name.find_first_of("/\\") == std::string::npos ? name : std::string("scene");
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
    s.robot.model = armAtX();
    EXPECT_NO_THROW(emitScene(s));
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
