// Saving over a file a person wrote (SceneWriteOptions, core/src/scene/SceneTextMerge.cpp): values as they
// would be typed, and the file's comments, key order and unchanged parts kept.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "SceneTestSupport.h"

using namespace pathlab::core;
using namespace pathlab::test;

namespace
{

SceneWriteOptions guiOptions(const std::string &previous)
{
    SceneWriteOptions o;
    o.lengthTolerance = 1e-7;
    o.angleTolerance = 1e-7;
    o.previousText = previous;
    return o;
}

const fs::path kCase1 = kSource / "scenes" / "paper" / "bezier_case1.yaml";

bool contains(const std::string &text, const std::string &part)
{
    return text.find(part) != std::string::npos;
}

}  // namespace

TEST(SceneWriteOptions, ToleranceDropsTheFloatNoiseOfComputedValues)
{
    Scene s = loadScene(kCase1);
    // What a GUI duplicate computes: 0.185 m + 0.02 m, and a midpoint of two tool points.
    s.obstacles[0].position.x() = 0.185 + 0.02;
    s.obstacles[1].position.y() = 0.5 * (0.13 + 0.28);
    const std::string exact = emitScene(s);
    EXPECT_TRUE(contains(exact, "205.00000000000003")) << exact;  // noise as the issue saw it (...06 there)
    SceneWriteOptions options;
    options.lengthTolerance = 1e-7;
    const std::string typed = emitScene(s, options);
    EXPECT_TRUE(contains(typed, "position: [205, 180, 180]")) << typed;
    EXPECT_TRUE(contains(typed, "position: [162.5, 205, 130]")) << typed;
    EXPECT_TRUE(contains(typed, "262.5")) << typed;  // what the author typed stays
    // Read back, every value is within the tolerance of the scene's.
    const Scene back = parseScene(typed, s.sourceName, s.baseDir);
    EXPECT_LE((back.obstacles[0].position - s.obstacles[0].position).cwiseAbs().maxCoeff(), 1e-7);
    // A value no short decimal is near keeps the digits that matter, no more.
    s.obstacles[0].position.z() = 0.5327275105569142;
    const std::string computed = emitScene(s, options);
    EXPECT_TRUE(contains(computed, "532.7275]")) << computed;
    EXPECT_FALSE(contains(emitScene(s), "532.7275]"));  // without a tolerance: the exact round trip
}

TEST(SceneWriteOptions, UnchangedFileIsWrittenBackByteForByte)
{
    const std::string text = readFile(kCase1);
    const Scene s = loadScene(kCase1);
    EXPECT_EQ(emitScene(s, guiOptions(text)), text);
}

TEST(SceneWriteOptions, EditKeepsTheCommentsAndEveryUnchangedPartAsWritten)
{
    const std::string text = readFile(kCase1);
    Scene s = loadScene(kCase1);
    s.obstacles[1].position.x() = 0.1705;
    const std::string out = emitScene(s, guiOptions(text));
    // The header comment and every other line as the author wrote them; only obstacle2's line differs.
    EXPECT_TRUE(contains(out, "# Paper, Table 1 (\"two obstacles\")")) << out;
    EXPECT_TRUE(contains(out, "  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [302.5, 180, 180]}\n"));
    EXPECT_TRUE(contains(out, "  - {name: obstacle2, box: {size: [40, 40, 40]}, position: [170.5, 230, 130]}\n"));
    std::string expected = text;
    expected.replace(expected.find("[162.5, 230, 130]}"), 18, "[170.5, 230, 130]}");
    EXPECT_EQ(out, expected);
    EXPECT_TRUE(parseScene(out, s.sourceName, s.baseDir) == s);
}

TEST(SceneWriteOptions, CommentsAboveBlocksAndEntriesFollowThem)
{
    // Key order of the author's file (goal before start), comments above blocks and entries, a multi-line
    // block-style entry, a trailing comment.
    const std::string text =
        "# header\n"
        "name: demo\n"
        "units: {length: mm, angle: deg}\n"
        "robot: {urdf: ../robots/labvolt5250/labvolt5250.urdf, tool_link: tcp}\n"
        "# the table's two cubes\n"
        "obstacles:\n"
        "  # left cube\n"
        "  - name: left\n"
        "    box: {size: [40, 40, 40]}   # a chess piece\n"
        "    position: [302.5, 180, 180]\n"
        "  # right cube\n"
        "  - {name: right, box: {size: [40, 40, 40]}, position: [162.5, 230, 130]}\n"
        "# where it ends\n"
        "goal: {tool: {position: [362.5, 280, 280], pitch: -90}}\n"
        "# where it starts\n"
        "start: {tool: {position: [262.5, 80, 130], pitch: -90}}\n"
        "# end of file\n";
    const Scene original = parseScene(text, "demo.yaml", kSource / "scenes" / "paper");
    Scene s = original;
    s.obstacles[1].position.z() = 0.15;  // the right cube moves
    s.planning.timeLimit = 2.0;          // a new key
    SceneObstacle added = s.obstacles[1];
    added.name = "third";
    s.obstacles.push_back(added);
    const std::string out = emitScene(s, guiOptions(text));
    SCOPED_TRACE(out);
    EXPECT_TRUE(contains(out, "# header\nname: demo\n"));
    // The unchanged block-style entry verbatim, with its comments; the changed one rewritten under its comment.
    EXPECT_TRUE(contains(out, "  # left cube\n  - name: left\n    box: {size: [40, 40, 40]}   # a chess piece\n"));
    EXPECT_TRUE(contains(out,
                         "  # right cube\n  - {name: right, box: {size: [40, 40, 40]}, position: [162.5, 230, "
                         "150]}\n  - {name: third,"));
    // The author's order: goal before start, each under its comment; the new key where the writer puts it.
    EXPECT_LT(out.find("# where it ends\ngoal:"), out.find("# where it starts\nstart:"));
    EXPECT_TRUE(contains(out, "planning: {time_limit: 2}\n# end of file\n"));
    EXPECT_TRUE(parseScene(out, "demo.yaml", kSource / "scenes" / "paper") == s);

    // Removing an obstacle removes the comment above it; the rest stays.
    Scene fewer = original;
    fewer.obstacles.erase(fewer.obstacles.begin());
    const std::string less = emitScene(fewer, guiOptions(text));
    EXPECT_FALSE(contains(less, "left cube")) << less;
    EXPECT_TRUE(contains(less, "  # right cube\n  - {name: right,")) << less;
    EXPECT_TRUE(parseScene(less, "demo.yaml", kSource / "scenes" / "paper") == fewer);
}

TEST(SceneWriteOptions, ATextThatIsNoSceneKeepsOnlyItsHeaderComment)
{
    const Scene s = loadScene(kCase1);
    const std::string broken = "# my notes\n# more notes\nname: [unclosed\n";
    const std::string out = emitScene(s, guiOptions(broken));
    EXPECT_EQ(out.rfind("# my notes\n# more notes\nname: bezier_case1\n", 0), 0U) << out;
    EXPECT_TRUE(parseScene(out, s.sourceName, s.baseDir) == s);
    // Content before the first key is no header: a fresh text.
    EXPECT_EQ(emitScene(s, guiOptions("[1, 2]\n")), emitScene(s));
}

TEST(SceneWriteOptions, UnitsChangeRewritesEveryValueButKeepsTheComments)
{
    const std::string text = readFile(kCase1);
    Scene s = loadScene(kCase1);
    s.units.length = LengthUnit::Centimetre;
    const std::string out = emitScene(s, guiOptions(text));
    EXPECT_TRUE(contains(out, "# Paper, Table 1")) << out;
    EXPECT_TRUE(contains(out, "position: [30.25, 18, 18]")) << out;
    EXPECT_TRUE(parseScene(out, s.sourceName, s.baseDir) == s);
}

TEST(SceneWriteOptions, MergedTextAlwaysReadsBackAsTheScene)
{
    // Random edits of every kind over a commented file: the merge may keep or rewrite any part, but what it
    // writes always reads back as the edited scene (the writer checks, and falls back to a fresh text).
    const std::string text = readFile(kCase1);
    const Scene original = loadScene(kCase1);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0.05, 0.4);
    for (int i = 0; i < 60; ++i)
    {
        Scene s = original;
        switch (i % 6)
        {
            case 0:
                s.obstacles[i % 2].position.x() = u(rng);
                break;
            case 1:
                s.obstacles.erase(s.obstacles.begin() + i % 2);
                break;
            case 2:
                s.obstacles.clear();
                break;
            case 3:
                s.start = SceneTarget{JointTarget{{0.1, 0.2, -0.3, 0.4, u(rng)}}, {}};
                break;
            case 4:
                s.bezier.reset();
                s.description.clear();
                break;
            case 5:
                s.name = "renamed " + std::to_string(i);
                s.planning.seed = 3;
                break;
        }
        const std::string out = emitScene(s, guiOptions(text));
        SCOPED_TRACE(out);
        const Scene back = parseScene(out, s.sourceName, s.baseDir);
        EXPECT_EQ(emitScene(back, guiOptions(out)), out);
        SceneWriteOptions tolerant = guiOptions(text);
        tolerant.previousText.reset();
        EXPECT_EQ(emitScene(back, tolerant), emitScene(s, tolerant));
        EXPECT_TRUE(contains(out, "# Paper, Table 1"));
    }
}

TEST(SceneWriteOptions, SaveKeepsCommentsAtomically)
{
    TempDir dir;
    const fs::path file = dir.path() / "scene.yaml";
    std::string text = readFile(kCase1);
    text.replace(text.find("../robots"), 9, (kSource / "scenes" / "robots").string());
    writeFile(file, text);
    Scene s = loadScene(file);
    s.obstacles[0].position.y() = 0.185 + 0.02;
    saveScene(s, file, guiOptions(text));
    const std::string saved = readFile(file);
    EXPECT_TRUE(contains(saved, "# Paper, Table 1")) << saved;
    EXPECT_TRUE(contains(saved, "position: [302.5, 205, 180]")) << saved;
    // No temporary file left behind.
    int files = 0;
    for (const auto &entry : fs::directory_iterator(dir.path()))
        files += entry.is_regular_file() ? 1 : 0;
    EXPECT_EQ(files, 1);
}
