// Issue 16, items 6-9: a comparison folder is locked while it is written, its run records are checked against
// the comparison's matrix and input hashes before merge or --resume trust them, comparison.cfg records the
// inputs' content hashes, and only regular files are read or written under runs/.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>

#include "../support/PaperScenes.h"
#include "../support/TempDir.h"
#include "pathlab/core/ComparisonFolder.h"
#include "pathlab/core/ComparisonInputs.h"
#include "pathlab/core/ComparisonRunner.h"
#include "pathlab/core/Error.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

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

class ComparisonFolderTest : public pathlab::test::TempDirTest
{
protected:
    ComparisonFolderTest() : TempDirTest("comparison_folder") {}

    /// A copy of a paper scene in the test folder, so tests may edit it.
    fs::path copyScene(const std::string &name)
    {
        std::ifstream in(pathlab::test::paperScene(name));
        std::stringstream text;
        text << in.rdbuf();
        std::string yaml = text.str();
        const std::string relative = "../robots/";  // the arm scenes' URDF, relative to scenes/paper
        if (const auto at = yaml.find(relative); at != std::string::npos)
            yaml.replace(at, relative.size(), std::string(PATHLAB_SOURCE_DIR) + "/scenes/robots/");
        const fs::path copy = dir_ / (name + ".yaml");
        std::ofstream(copy) << yaml;
        return copy;
    }

    ComparisonSpec twoPlanners(const fs::path &scene) const
    {
        ComparisonSpec spec;
        spec.scenes = {scene.string()};
        spec.planners = parsePlannerList("RRTConnect,short=RRTConnect");
        spec.runs = 2;
        spec.timeLimit = 0.5;
        return spec;
    }

    /// A record of @p cell as the runner would write it (no metrics: they are not checked).
    static RunRecord recordOf(const LoadedComparison &c, std::size_t cell)
    {
        const RunCell &rc = c.cells.at(cell);
        RunRecord r;
        r.cell = rc.index;
        r.scene = c.sceneNames[rc.scene];
        r.label = c.spec.planners[rc.planner].label;
        r.planner = c.spec.planners[rc.planner].planner;
        r.run = rc.run;
        r.seed = rc.seed;
        stampInputs(r, c.spec, rc);
        r.sourceFile = "runs/part-0.jsonl";
        r.sourceLine = static_cast<int>(cell) + 1;
        return r;
    }
};

}  // namespace

TEST(ContentHash, IsFnv1a64)
{
    // The FNV-1a test vectors (Fowler, Noll, Vo): "" and "a".
    EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
    EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
    EXPECT_EQ(contentHash("a"), "fnv1a64:af63dc4c8601ec8c");
    EXPECT_TRUE(isContentHash("fnv1a64:af63dc4c8601ec8c"));
    EXPECT_FALSE(isContentHash("fnv1a64:AF63DC4C8601EC8C"));
    EXPECT_FALSE(isContentHash("sha256:af63dc4c8601ec8c"));
}

TEST_F(ComparisonFolderTest, SecondLockOnAFolderSaysWhoHoldsIt)
{
    const ComparisonFolderLock first(dir_);
    // flock() locks belong to open file descriptions: a second lock in this same process conflicts as another
    // process's would.
    const std::string message = errorOf([&] { ComparisonFolderLock second(dir_); });
    EXPECT_NE(
        message.find(dir_.string() + " is in use by another comparison (pid " + std::to_string(::getpid()) + ": "),
        std::string::npos)
        << message;
    EXPECT_NE(message.find("test_comparison_folder"), std::string::npos) << "names the command: " << message;
    EXPECT_NE(message.find("wait for it to finish, or use another --out"), std::string::npos);
    try
    {
        ComparisonFolderLock second(dir_);
    }
    catch (const JobFailed &)  // exit 1, not 3: nothing is wrong with the input
    {
        SUCCEED();
    }
}

TEST_F(ComparisonFolderTest, LockIsReleasedWithItsHolder)
{
    {
        const ComparisonFolderLock first(dir_);
    }
    EXPECT_NO_THROW(ComparisonFolderLock again(dir_));
}

TEST_F(ComparisonFolderTest, PlantedLockFileIsRefused)
{
    ASSERT_EQ(::mkfifo((dir_ / ".pathlab.lock").c_str(), 0644), 0);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_NE(errorOf([&] { ComparisonFolderLock lock(dir_); }).find("not a regular file"), std::string::npos);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5)) << "must not wait on the FIFO";
    fs::remove(dir_ / ".pathlab.lock");
    fs::create_symlink(dir_ / "elsewhere", dir_ / ".pathlab.lock");
    EXPECT_NE(errorOf([&] { ComparisonFolderLock lock(dir_); }).find("cannot make the comparison folder's lock file"),
              std::string::npos);
    EXPECT_FALSE(fs::exists(dir_ / "elsewhere")) << "the symlink was followed";
}

TEST_F(ComparisonFolderTest, OutputFolderMustBeAWritableFolder)
{
    std::ofstream(dir_ / "file") << "x";
    EXPECT_EQ(errorOf([&] { makeComparisonFolder(dir_ / "file"); }),
              (dir_ / "file").string() + ": cannot hold a comparison: it is a file, not a folder");
    EXPECT_EQ(errorOf([&] { makeComparisonFolder("/dev/null"); }),
              "/dev/null: cannot hold a comparison: it is a character device, not a folder");
    EXPECT_NE(errorOf([&] { makeComparisonFolder("/proc/pathlab-out"); }).find("/proc/pathlab-out"), std::string::npos);
    EXPECT_EQ(errorOf([&] { makeComparisonFolder(""); }),
              "--out: empty folder name (it would write the comparison into the current folder)");
    EXPECT_NO_THROW(makeComparisonFolder(dir_ / "new"));
    EXPECT_TRUE(fs::is_directory(dir_ / "new" / "runs"));
}

TEST_F(ComparisonFolderTest, RecordsMustMatchTheComparisonsMatrix)
{
    const LoadedComparison c = loadComparison(twoPlanners(copyScene("astar_case2")));
    ASSERT_EQ(c.cells.size(), 4u);
    std::vector<RunRecord> records = {recordOf(c, 0), recordOf(c, 3)};
    EXPECT_NO_THROW(verifyRunRecords(c, records));

    RunRecord unknown = recordOf(c, 1);
    unknown.cell = 999999;
    EXPECT_EQ(errorOf([&] { verifyRunRecords(c, {unknown}); }),
              "runs/part-0.jsonl:2: run record of cell 999999, but this comparison's cells are 0 to 3; it belongs to "
              "another comparison");
    RunRecord otherScene = recordOf(c, 1);
    otherScene.scene = "bezier_case1";
    EXPECT_NE(errorOf([&] { verifyRunRecords(c, {otherScene}); })
                  .find("runs/part-0.jsonl:2: run record of cell 1 is scene 'bezier_case1', planner 'RRTConnect' "
                        "(RRTConnect), run 1"),
              std::string::npos);
    RunRecord otherSeed = recordOf(c, 2);
    otherSeed.seed += 1;
    EXPECT_NE(
        errorOf([&] { verifyRunRecords(c, {otherSeed}); }).find("; this comparison's cell 2 is scene 'astar_case2'"),
        std::string::npos);
    RunRecord otherLabel = recordOf(c, 2);
    otherLabel.label = "RRTConnect";
    EXPECT_NE(errorOf([&] { verifyRunRecords(c, {otherLabel}); }).find("planner 'short'"), std::string::npos);
}

TEST_F(ComparisonFolderTest, RecordsMustCarryTheirInputsHashes)
{
    const LoadedComparison c = loadComparison(twoPlanners(copyScene("astar_case2")));
    RunRecord edited = recordOf(c, 0);
    edited.sceneHash = contentHash("another version");
    EXPECT_NE(errorOf([&] { verifyRunRecords(c, {edited}); })
                  .find("runs/part-0.jsonl:1: run record of cell 0 was made from another version of " +
                        (dir_ / "astar_case2.yaml").string()),
              std::string::npos);
    RunRecord unhashed = recordOf(c, 0);
    unhashed.sceneHash.clear();
    EXPECT_NE(errorOf([&] { verifyRunRecords(c, {unhashed}); }).find("a scene of unknown content (no scene_hash)"),
              std::string::npos);
    RunRecord config = recordOf(c, 2);
    config.configHash = contentHash("range=3");
    EXPECT_NE(
        errorOf([&] { verifyRunRecords(c, {config}); }).find("was made with another configuration of planner 'short'"),
        std::string::npos);
}

TEST_F(ComparisonFolderTest, ComparisonFileRecordsTheInputsAndReadsThemBack)
{
    const fs::path scene = copyScene("bezier_case1");
    const LoadedComparison c = loadComparison(twoPlanners(scene));
    ASSERT_EQ(c.spec.inputs.sceneHashes.size(), 1u);
    EXPECT_EQ(c.spec.inputs.sceneHashes[0], fileContentHash(scene));
    ASSERT_EQ(c.spec.inputs.robotFiles[0].size(), 1u) << "bezier_case1 is an arm scene: its URDF";
    EXPECT_EQ(fs::path(c.spec.inputs.robotFiles[0][0].path).filename(), "labvolt5250.urdf");
    EXPECT_EQ(c.spec.inputs.plannerHashes.size(), 2u);
    const std::string text = comparisonFileText(c.spec);
    EXPECT_NE(text.find("[inputs]\n"), std::string::npos) << text;
    EXPECT_NE(text.find("scene.1 = " + c.spec.inputs.sceneHashes[0] + "\n"), std::string::npos) << text;
    std::ofstream(dir_ / "comparison.cfg") << text;
    const ComparisonSpec back = readComparisonFile(dir_ / "comparison.cfg");
    EXPECT_EQ(back.inputs, c.spec.inputs);
    EXPECT_TRUE(sameComparison(back, c.spec));
    EXPECT_NO_THROW(checkInputsUnchanged(back.inputs, c.spec.inputs, c.spec, "comparison.cfg", "--resume"));

    // An edit anywhere in the scene file changes its hash, and the check names the file.
    std::ofstream(scene, std::ios::app) << "# edited\n";
    const LoadedComparison edited = loadComparison(twoPlanners(scene));
    EXPECT_NE(
        errorOf([&]
                { checkInputsUnchanged(back.inputs, edited.spec.inputs, edited.spec, "comparison.cfg", "--resume"); })
            .find("--resume: " + scene.string() + " changed since the runs in comparison.cfg were made"),
        std::string::npos);
}

TEST_F(ComparisonFolderTest, MalformedInputsSectionsAreLocatedErrors)
{
    auto read = [&](const std::string &inputs)
    {
        std::ofstream(dir_ / "c.cfg") << "[benchmark]\nscenes = s.yaml\n[planner]\nRRTConnect =\n[inputs]\n" << inputs;
        return errorOf([&] { readComparisonFile(dir_ / "c.cfg"); });
    };
    const std::string file = (dir_ / "c.cfg").string();
    EXPECT_EQ(read("scene.1 = abc\n"),
              file + ":6: inputs.scene.1: expected a content hash (fnv1a64: and 16 hex digits), got 'abc'");
    EXPECT_EQ(read("scene.2 = fnv1a64:0000000000000000\n"),
              file + ": inputs: holds hashes of 2 scenes; the comparison has 1");
    EXPECT_EQ(read("scene.1 = fnv1a64:0000000000000000\n"), file + ": inputs.planner.RRTConnect: missing");
    EXPECT_EQ(read("scene.1 = fnv1a64:0000000000000000\nplanner.RRT = fnv1a64:0000000000000000\n"),
              file + ": inputs.planner.RRT: no planner configuration has this label");
    EXPECT_EQ(read("colour = fnv1a64:0000000000000000\n"),
              file + ":6: inputs.colour: unknown key (known: scene.N, robot.N, planner.LABEL)");
}

TEST_F(ComparisonFolderTest, RecordHashesRoundTripThroughJson)
{
    RunRecord r;
    r.cell = 3;
    r.scene = "s";
    r.label = "l";
    r.planner = "RRT";
    r.sceneHash = contentHash("scene");
    r.robotHash = contentHash("robot");
    r.configHash = contentHash("config");
    const RunRecord back = runRecordFromJson(runRecordToJson(r), "f.jsonl", 7);
    EXPECT_EQ(back.sceneHash, r.sceneHash);
    EXPECT_EQ(back.robotHash, r.robotHash);
    EXPECT_EQ(back.configHash, r.configHash);
    EXPECT_EQ(back.sourceFile, "f.jsonl");
    EXPECT_EQ(back.sourceLine, 7);
}

TEST_F(ComparisonFolderTest, FifoUnderRunsIsRefusedNotWaitedOn)
{
    fs::create_directories(dir_ / "runs");
    ASSERT_EQ(::mkfifo((dir_ / "runs" / "part-0.jsonl").c_str(), 0644), 0);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(errorOf([&] { readRunRecords(dir_); }),
              (dir_ / "runs" / "part-0.jsonl").string() +
                  ": not a regular file (a FIFO); a comparison's runs/ folder holds only the run records PathLab "
                  "writes: refusing to open it for reading");
    EXPECT_NE(
        errorOf([&] { RunRecordFile file(dir_ / "runs" / "part-0.jsonl"); }).find("refusing to open it for writing"),
        std::string::npos);
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
    fs::remove(dir_ / "runs" / "part-0.jsonl");
    fs::create_directories(dir_ / "runs" / "folder.jsonl");
    EXPECT_NE(errorOf([&] { readRunRecords(dir_); }).find("not a regular file (a folder)"), std::string::npos);
}
