// The paper's Table 4 as data (scenes/paper/table4.csv): the shipped file holds the paper's numbers, the
// reader names the line, column and field of anything malformed, and the report prints what the file says.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "pathlab/core/ComparisonTables.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/PaperTable4.h"

#include "../support/TempDir.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

class PaperTable4Test : public pathlab::test::TempDirTest
{
protected:
    PaperTable4Test() : TempDirTest("table4") {}
    fs::path write(const std::string &text)
    {
        const fs::path file = dir_ / "table4.csv";
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }
    /// The message readPaperTable4() throws for @p text, or "" when it reads it.
    std::string errorOf(const std::string &text)
    {
        try
        {
            readPaperTable4(write(text));
        }
        catch (const Error &e)
        {
            return e.what();
        }
        return {};
    }
};

const std::string kHeader = "case,astar_time_taken_s,bezier_time_taken_s,astar_elapsed_s,bezier_elapsed_s\n";

}  // namespace

TEST_F(PaperTable4Test, TheShippedFileHoldsThePapersNumbers)
{
    const fs::path file = paperTable4File();
    EXPECT_EQ(fs::weakly_canonical(file),
              fs::weakly_canonical(fs::path(PATHLAB_SOURCE_DIR) / "scenes/paper/table4.csv"));
    const PaperTable4 table = readPaperTable4(file);
    ASSERT_EQ(table.cases.size(), 3u);
    // The paper, section 6, Table 4 (s): A* and Bezier time taken, then A* and Bezier elapsed time.
    const double expected[3][4] = {
        {1.922, 160.424, 0.522, 158.056}, {3.334, 78.054, 0.906, 73.450}, {4.671, 95.571, 1.671, 91.782}};
    for (int i = 0; i < 3; ++i)
    {
        const PaperCase &c = table.cases[static_cast<std::size_t>(i)];
        EXPECT_EQ(c.number, i + 1);
        EXPECT_DOUBLE_EQ(c.astarTaken, expected[i][0]);
        EXPECT_DOUBLE_EQ(c.bezierTaken, expected[i][1]);
        EXPECT_DOUBLE_EQ(c.astarElapsed, expected[i][2]);
        EXPECT_DOUBLE_EQ(c.bezierElapsed, expected[i][3]);
    }
}

TEST_F(PaperTable4Test, ColumnsInAnyOrderCommentsBlankLinesAndCrlfAreRead)
{
    const PaperTable4 table =
        readPaperTable4(write("# a comment\r\n\r\n"
                              "bezier_elapsed_s, case ,astar_elapsed_s,bezier_time_taken_s,"
                              "astar_time_taken_s\r\n"
                              "  # another\r\n"
                              "4.5,2,0.5,7,1.25\r\n"));
    ASSERT_EQ(table.cases.size(), 1u);
    EXPECT_EQ(table.cases[0].number, 2);
    EXPECT_DOUBLE_EQ(table.cases[0].astarTaken, 1.25);
    EXPECT_DOUBLE_EQ(table.cases[0].bezierTaken, 7.0);
    EXPECT_DOUBLE_EQ(table.cases[0].astarElapsed, 0.5);
    EXPECT_DOUBLE_EQ(table.cases[0].bezierElapsed, 4.5);
}

TEST_F(PaperTable4Test, MalformedFilesAreRefusedWithTheirLocation)
{
    const std::string file = (dir_ / "table4.csv").string();
    // A value that is not a positive number: line, column and column name.
    EXPECT_EQ(errorOf("# c\n" + kHeader + "1,1.922,160.424,abc,158.056\n"),
              file + ":3:17: astar_elapsed_s: expected a positive number of seconds, got 'abc'");
    EXPECT_NE(errorOf(kHeader + "1,1.922,-160.424,0.522,158.056\n").find(":2:9: bezier_time_taken_s: expected a "),
              std::string::npos);
    EXPECT_NE(errorOf(kHeader + "1,1.922,,0.522,158.056\n").find(":2:9: bezier_time_taken_s: expected a positive"),
              std::string::npos);
    // Case numbers: whole, from 1, once each.
    EXPECT_NE(errorOf(kHeader + "1.5,1,1,1,1\n").find(":2:1: case: expected a whole case number from 1, got '1.5'"),
              std::string::npos);
    EXPECT_NE(errorOf(kHeader + "1,1,1,1,1\n1,2,2,2,2\n").find(":3:1: case: case 1 is listed twice"),
              std::string::npos);
    // Rows of the wrong width, unknown, repeated and missing columns.
    EXPECT_NE(errorOf(kHeader + "1,1,1,1\n").find(":2: expected 5 comma-separated fields, got 4"), std::string::npos);
    EXPECT_NE(errorOf("case,astar_time_taken_s,bezier_taken_s,astar_elapsed_s,bezier_elapsed_s\n")
                  .find(":1:25: bezier_taken_s: unknown column (known: case, astar_time_taken_s, "),
              std::string::npos);
    EXPECT_NE(errorOf("case,case,astar_time_taken_s\n").find(":1:6: case: column named twice"), std::string::npos);
    EXPECT_NE(errorOf("case,astar_time_taken_s,bezier_time_taken_s,astar_elapsed_s\n")
                  .find(":1: bezier_elapsed_s: missing column"),
              std::string::npos);
    // Nothing to compare with.
    EXPECT_NE(errorOf(kHeader).find("no cases after the header"), std::string::npos);
    EXPECT_NE(errorOf("# only a comment\n").find("no header and no cases"), std::string::npos);
    // A missing file names itself.
    try
    {
        readPaperTable4(dir_ / "missing.csv");
        FAIL() << "a missing file must be refused";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("missing.csv"), std::string::npos) << e.what();
    }
}

TEST_F(PaperTable4Test, TheReportPrintsWhatTheFileSays)
{
    ComparisonSpec spec;
    spec.planners = {{"Bezier", "Bezier", {}, std::nullopt}, {"AStar", "AStar", {}, std::nullopt}};
    const PaperTable4 table = readPaperTable4(write(kHeader + "2,11.5,22.25,0.75,20.125\n"));
    const std::string md = summaryMarkdown(spec, {"bezier_case2", "astar_case2"}, {}, table);
    EXPECT_NE(md.find("| 2 | Bezier | 22.25 | 20.125 | bezier_case2 | Bezier | not run |"), std::string::npos) << md;
    EXPECT_NE(md.find("| 2 | A* | 11.5 | 0.75 | astar_case2 | AStar | not run |"), std::string::npos) << md;
    // Only the file's cases: the paper's case 1 is not in this one.
    EXPECT_EQ(md.find("| 1 | "), std::string::npos) << md;
    EXPECT_EQ(md.find("160.424"), std::string::npos) << md;
    // The default reads the shipped file.
    EXPECT_NE(summaryMarkdown(spec, {"bezier_case1"}, {}).find("| 1 | Bezier | 160.424 | 158.056 | bezier_case1 |"),
              std::string::npos);
}
