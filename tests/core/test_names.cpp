// Issue 16, items 2 and 5: names from files become output paths and terminal text. Each escape a stranger's file
// could try is refused where the name is read (a located error), file names are made only through
// fileInFolder(), which refuses what slipped past, and text printed from a file goes through terminalSafe().
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../support/TempDir.h"
#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/SceneIO.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

/// Names that must never become a file name: each tries one way out of the output folder or onto the terminal.
const std::vector<std::pair<std::string, std::string>> kEscapes = {
    {"../../../escaped", "path separator"},
    {"/abs/X", "path separator"},
    {"a/b", "path separator"},
    {"a\\b", "path separator"},
    {"..", "'.' or '..'"},
    {".", "'.' or '..'"},
    {std::string("a\0b", 3), "NUL byte"},
    {"o\x1b[31mred", "escape character"},
    {"line\nbreak", "line break"},
    {"cr\rhere", "line break"},
    {"tab\x7f", "control character"},
    {"c1\xc2\x9b", "control character"},
    {"bad\xff utf8", "not UTF-8"},
    {"overlong\xc0\xaf", "not UTF-8"},
    {std::string(101, 'n'), "at most 100"},
    {"", "empty"},
    {"   ", "empty"},
};

std::string errorOf(const std::function<void()> &call)
{
    try
    {
        call();
    }
    catch (const Error &e)
    {
        return e.what();
    }
    return "no error";
}

class NamesTest : public pathlab::test::TempDirTest
{
protected:
    NamesTest() : TempDirTest("names") {}
};

}  // namespace

TEST(Names, EveryEscapeIsRefusedAsAFileName)
{
    for (const auto &[name, why] : kEscapes)
    {
        SCOPED_TRACE(terminalSafe(name));
        EXPECT_NE(fileNameProblem(name).find(why), std::string::npos) << fileNameProblem(name);
        EXPECT_FALSE(plannerLabelProblem(name).empty());
    }
}

TEST(Names, OrdinaryNamesPass)
{
    for (const std::string name : {"bezier_case1", "a b", "Case 3 (paper)", "étude-Ω", "x.y", "..a", "a..", "-rf"})
    {
        EXPECT_EQ(fileNameProblem(name), "") << name;
        EXPECT_EQ(plannerLabelProblem(name), "") << name;
    }
    EXPECT_EQ(fileNameProblem(std::string(100, 'n')), "");
    EXPECT_EQ(printableNameProblem("a/b"), "") << "obstacle names never name files";
}

TEST(Names, PlannerLabelsRefuseTheComparisonFilesOwnCharacters)
{
    for (const std::string label : {"a#b", "a=b", "a,b", "a;b", "[x"})
        EXPECT_NE(plannerLabelProblem(label), "") << label;
}

TEST_F(NamesTest, FileInFolderNeverLeavesTheFolder)
{
    for (const auto &[name, why] : kEscapes)
    {
        SCOPED_TRACE(terminalSafe(name));
        const std::string message = errorOf([&, n = name] { fileInFolder(dir_, n, ".log"); });
        EXPECT_NE(message.find("cannot name a file in"), std::string::npos) << message;
        EXPECT_EQ(message.find('\x1b'), std::string::npos) << "the message itself is terminal-safe";
    }
    EXPECT_EQ(fileInFolder(dir_, "scene", "_RRT.png"), dir_ / "scene_RRT.png");
    EXPECT_NE(errorOf([&] { fileInFolder(dir_, "scene", "_../../x.png"); }).find("suffix"), std::string::npos);
}

TEST(Names, TerminalSafeEscapesControlsAndKeepsText)
{
    EXPECT_EQ(terminalSafe("o\x1b[31mred"), "o\\x1b[31mred");
    EXPECT_EQ(terminalSafe(std::string("a\0b", 3)), "a\\x00b");
    EXPECT_EQ(terminalSafe("c1\xc2\x9b"
                           "x"),
              "c1\\xc2\\x9bx");
    EXPECT_EQ(terminalSafe("bad\xff"), "bad\\xff");
    EXPECT_EQ(terminalSafe("étude\tΩ"), "étude\tΩ");
    EXPECT_EQ(terminalSafe("a\nb"), "a\\x0ab");
    EXPECT_EQ(terminalSafe("a\nb", true), "a\nb");
}

TEST(Names, SceneNamesAreCheckedWhereTheyAreRead)
{
    const std::string rest =
        "robot: {point: 2}\nbounds: {min: [0, 0], max: [10, 10]}\n"
        "start: {position: [1, 1]}\ngoal: {position: [9, 9]}\n";
    // YAML spellings of the escapes; the reader sees the decoded text.
    const std::vector<std::pair<std::string, std::string>> yaml = {
        {"../../../escaped", "holds a path separator ('/')"},
        {"/abs/X", "holds a path separator ('/')"},
        {"\"a/b\"", "holds a path separator ('/')"},
        {"\"..\"", "must not be '.' or '..'"},
        {"\"a\\0b\"", "holds a NUL byte (\\x00) at byte 2"},
        {"\"o\\e[31mred\"", "holds an escape character (terminal control sequence) (\\x1b) at byte 2"},
        {std::string(120, 'n'), "is 120 bytes long (at most 100)"},
    };
    for (const auto &[text, why] : yaml)
    {
        SCOPED_TRACE(text);
        const std::string message = errorOf([&, t = text] { parseScene("name: " + t + "\n" + rest, "s.yaml", "."); });
        EXPECT_NE(message.find("s.yaml:1:7: name: "), std::string::npos) << message;
        EXPECT_NE(message.find(why), std::string::npos) << message;
    }
    EXPECT_EQ(parseScene("name: \"étude 3\"\n" + rest, "s.yaml", ".").name, "étude 3");
}

TEST(Names, ObstacleAndPlannerNamesInScenesArePrintable)
{
    const std::string head =
        "name: p\nrobot: {point: 2}\nbounds: {min: [0, 0], max: [10, 10]}\n"
        "start: {position: [1, 1]}\ngoal: {position: [9, 9]}\n";
    EXPECT_NE(errorOf(
                  [&]
                  {
                      parseScene(head +
                                     "obstacles:\n  - {name: \"w\\e[2J\", box: {size: [1, 1, 1]}, position: [5, 5]}\n",
                                 "s.yaml", ".");
                  })
                  .find("s.yaml:7:12: obstacles[0].name: 'w?[2J' holds an escape character"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { parseScene(head + "planning: {planner: \"R\\0T\"}\n", "s.yaml", "."); })
                  .find("planning.planner: 'R?T' holds a NUL byte"),
              std::string::npos);
}

TEST(Names, DefaultSceneNamesAreMadeSafe)
{
    const std::string body =
        "robot: {point: 2}\nbounds: {min: [0, 0], max: [10, 10]}\n"
        "start: {position: [1, 1]}\ngoal: {position: [9, 9]}\n";
    EXPECT_EQ(parseScene(body, "dir/we\x1bird.yaml", ".").name, "we_ird");
    EXPECT_EQ(parseScene(body, "dir/bad\xff.yaml", ".").name, "scene");
    EXPECT_EQ(parseScene(body, "dir/plain.yaml", ".").name, "plain");
}

TEST(Names, PlannerLabelsAreCheckedOnTheCommandLine)
{
    EXPECT_EQ(errorOf([] { parsePlannerList("=RRTConnect"); }),
              "--planners: entry '=RRTConnect' has an empty label (expected LABEL=PLANNER)");
    EXPECT_EQ(errorOf([] { parsePlannerList("x="); }),
              "--planners: entry 'x=' names no planner (expected LABEL=PLANNER)");
    EXPECT_NE(errorOf([] { parsePlannerList("../../../L=RRTConnect"); }).find("path separator"), std::string::npos);
    EXPECT_NE(errorOf([] { parsePlannerList("o\x1b[31m=RRTConnect"); }).find("escape character"), std::string::npos);
    EXPECT_NE(errorOf([] { parsePlannerList("a#b=RRTConnect"); }).find("holds '#'"), std::string::npos);
    EXPECT_EQ(parsePlannerList("short=RRTConnect, RRT").size(), 2u);
}

TEST_F(NamesTest, PlannerLabelsAreCheckedInComparisonFiles)
{
    const fs::path cfg = dir_ / "c.cfg";
    std::ofstream(cfg) << "[benchmark]\nruns = 1\n[planner]\n../../../L = RRTConnect\n";
    EXPECT_EQ(errorOf([&] { readComparisonFile(cfg); }),
              cfg.string() +
                  ":4: planner: label '../../../L' holds a path separator ('/'); output files are named "
                  "after it");
}

TEST_F(NamesTest, MoveItSceneNamesAreChecked)
{
    const fs::path file = dir_ / "m.scene";
    std::ofstream(file) << "../../up\n.\n";
    EXPECT_NE(errorOf([&] { importMoveItScene(file); })
                  .find(":1: name: the scene name (first line) '../../up' holds a path separator"),
              std::string::npos);
    std::ofstream(file) << "ok\n* b\x1b[0m\n1\nbox\n1 1 1\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n";
    EXPECT_NE(errorOf([&] { importMoveItScene(file); }).find("holds an escape character"), std::string::npos);
}
