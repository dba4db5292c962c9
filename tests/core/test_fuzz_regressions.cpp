// Inputs that broke a reader's contract when run through the libFuzzer harnesses (tests/fuzz,
// docs/sanitizers.md): each is now refused with pathlab::core::Error saying what and where. The named tests
// check the message; FuzzRegressions.SavedInputsKeepTheContract replays every file saved under
// tests/data/fuzz-regressions/<reader>/ through the same checks the harness makes.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "pathlab/core/Comparison.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Mesh.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/SceneIO.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

const fs::path kRegressions = fs::path(PATHLAB_TEST_DATA_DIR) / "fuzz-regressions";
const fs::path kSceneDir = fs::path(PATHLAB_SOURCE_DIR) / "scenes/paper";

class FuzzRegressions : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("pathlab_fuzz_regressions_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override
    {
        fs::remove_all(dir_);
    }

    fs::path write(const std::string &name, const std::string &text) const
    {
        const fs::path file = dir_ / name;
        std::ofstream(file, std::ios::binary) << text;
        return file;
    }

    /// The message of the Error @p read throws; a failure if it throws nothing or anything else.
    template <typename Read>
    static std::string errorOf(Read &&read)
    {
        try
        {
            read();
        }
        catch (const Error &e)
        {
            return e.what();
        }
        catch (const std::exception &e)
        {
            ADD_FAILURE() << "not a pathlab::core::Error: " << e.what();
            return {};
        }
        ADD_FAILURE() << "no error";
        return {};
    }

    fs::path dir_;
};

std::string readFile(const fs::path &file)
{
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

// UBSan in the comparison harness: `runs = 1e10` was cast from double to unsigned int (undefined behaviour),
// and `runs = 0.5` became 0 runs without a word.
TEST_F(FuzzRegressions, ComparisonRunsMustBeAWholeNumberInRange)
{
    for (const std::string value : {"1e10", "0.5", "0", "-3", "100001", "20x", ""})
    {
        SCOPED_TRACE(value);
        const fs::path file = write("runs.cfg", "[benchmark]\nruns = " + value + "\n");
        const std::string message = errorOf([&] { readComparisonFile(file); });
        EXPECT_NE(
            message.find("runs.cfg:2: benchmark.runs: expected a whole number from 1 to 100000, got '" + value + "'"),
            std::string::npos)
            << message;
    }
    const fs::path ok = write("ok.cfg", "[benchmark]\nruns = 100000\nseed = 4294967295\n");
    const ComparisonSpec spec = readComparisonFile(ok);
    EXPECT_EQ(spec.runs, 100000u);
    EXPECT_EQ(spec.seed, 4294967295u);
}

TEST_F(FuzzRegressions, ComparisonSeedMustFitThirtyTwoBits)
{
    const fs::path file = write("seed.cfg", "[benchmark]\nseed = 4294967296\n");
    const std::string message = errorOf([&] { readComparisonFile(file); });
    EXPECT_NE(message.find("seed.cfg:2: benchmark.seed: expected a whole number from 1 to 4294967295"),
              std::string::npos)
        << message;
}

// Found reading the reader for its harness: time limits went on to OMPL unbounded, where 1e300 s overflows the
// conversion to integer clock ticks. Capped at kMaxComparisonTimeLimit, like a scene's time_limit.
TEST_F(FuzzRegressions, ComparisonTimeLimitsAreBounded)
{
    const fs::path file = write("time.cfg", "[benchmark]\ntime_limit = 1e300\n");
    const std::string message = errorOf([&] { readComparisonFile(file); });
    EXPECT_NE(message.find("time.cfg:2: benchmark.time_limit: '1e300' is too large (at most 1000000)"),
              std::string::npos)
        << message;
    const fs::path planner = write("planner.cfg", "[planner]\nA = RRTConnect time_limit=2e6\n");
    const std::string plannerMessage = errorOf([&] { readComparisonFile(planner); });
    EXPECT_NE(plannerMessage.find("planner.cfg:2: planner.A.time_limit: '2e6' is too large"), std::string::npos)
        << plannerMessage;
    const fs::path huge = write("huge.cfg", "[benchmark]\ntime_limit = 1e400\n");
    const std::string hugeMessage = errorOf([&] { readComparisonFile(huge); });
    EXPECT_NE(hugeMessage.find("expected a positive number, got '1e400'"), std::string::npos) << hugeMessage;
    EXPECT_EQ(readComparisonFile(write("ok.cfg", "[benchmark]\ntime_limit = 1e6\n")).timeLimit, 1e6);
}

// The comparison harness ran out of memory: 2 scenes x 1 planner x 3e9 runs made runMatrix() allocate every
// cell. Now the matrix size is checked first (runs alone is capped by the reader, the product here).
TEST_F(FuzzRegressions, RunMatrixRefusesMoreThanAMillionRuns)
{
    ComparisonSpec spec;
    spec.runs = kMaxComparisonRuns;
    spec.planners.resize(11);
    const std::string message = errorOf([&] { runMatrix(spec, {"a"}); });
    EXPECT_NE(message.find("comparison of 1 scenes x 11 planner configurations x 100000 runs is more than the 1000000"),
              std::string::npos)
        << message;
    spec.planners.resize(10);
    EXPECT_EQ(runMatrix(spec, {"a"}).size(), kMaxComparisonCells);
}

// fuzz_moveit: a carriage return inside the first line became the scene name, which the scene writer then
// wrote and the reader refused ("must be one line"): an import that could never be opened again once saved.
TEST_F(FuzzRegressions, MoveItNameWithACarriageReturnIsRefused)
{
    // The fuzzer's input also holds a NUL byte, which the file reader now refuses first (not a text file).
    const fs::path saved = kRegressions / "moveit" / "name-with-carriage-return.scene";
    const std::string savedMessage = errorOf([&] { importMoveItScene(saved); });
    EXPECT_NE(savedMessage.find(saved.string() + ": not a text file"), std::string::npos) << savedMessage;
    const fs::path named = write("named.scene", "sc\rene\n* box\n1\nbox\n1 1 1\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n");
    const std::string message = errorOf([&] { importMoveItScene(named); });
    EXPECT_NE(message.find(named.string() + ":1: name: the scene name (first line) holds a carriage return"),
              std::string::npos)
        << message;
    const fs::path object = write("object.scene", "s\n* box\r1\n1\nbox\n1 1 1\n0 0 0\n0 0 0 1\n0 0 0 0\n.\n");
    const std::string objectMessage = errorOf([&] { importMoveItScene(object); });
    EXPECT_NE(objectMessage.find("object.scene:2:1: object name"), std::string::npos) << objectMessage;
    EXPECT_NE(objectMessage.find("holds a carriage return"), std::string::npos) << objectMessage;
    // A CRLF file (Windows line ends) still imports: the line end's CR is not part of the name.
    const fs::path crlf =
        write("crlf.scene", "s\r\n* box\r\n1\r\nbox\r\n1 1 1\r\n0 0 0\r\n0 0 0 1\r\n0 0 0 0\r\n.\r\n");
    const Scene scene = importMoveItScene(crlf);
    EXPECT_EQ(scene.name, "s");
    ASSERT_EQ(scene.obstacles.size(), 1u);
    EXPECT_EQ(scene.obstacles[0].name, "box");
}

// By hand through fuzz_urdf (a nesting the mutator does not build within its input size): 200,000 nested
// elements overflowed the stack inside TinyXML, which parses recursively. Now refused before TinyXML runs.
TEST_F(FuzzRegressions, DeeplyNestedUrdfIsRefusedBeforeTinyXml)
{
    auto nested = [](int levels)
    {
        std::string xml = "<robot name=\"r\">";
        for (int i = 0; i < levels; ++i)
            xml += "<a>";
        for (int i = 0; i < levels; ++i)
            xml += "</a>";
        return xml + "</robot>";
    };
    const std::string message = errorOf([&] { RobotModel::loadUrdfString(nested(200000), "tcp", "deep.urdf"); });
    EXPECT_NE(message.find("deep.urdf:1:206: elements nested deeper than 64 levels; refused"), std::string::npos)
        << message;
    // 63 levels inside <robot> are 64 in all: past the guard, refused by the URDF checks for another reason.
    const std::string ok = errorOf([&] { RobotModel::loadUrdfString(nested(63), "tcp", "deep.urdf"); });
    EXPECT_EQ(ok.find("nested deeper"), std::string::npos) << ok;
    // Comments, CDATA, quoted '>' and self-closing elements do not count as levels.
    const std::string tricky = "<robot name=\"r\"><!-- <a><a><a> --><![CDATA[<b><b>]]><link name=\"x>y\"/></robot>";
    const std::string trickyMessage = errorOf([&] { RobotModel::loadUrdfString(tricky, "tcp", "t.urdf"); });
    EXPECT_EQ(trickyMessage.find("nested deeper"), std::string::npos) << trickyMessage;
}

TEST_F(FuzzRegressions, HugeUrdfIsRefusedBeforeParsing)
{
    const std::string xml = "<robot name=\"r\">" + std::string(kMaxUrdfBytes, ' ') + "</robot>";
    const std::string message = errorOf([&] { RobotModel::loadUrdfString(xml, "tcp", "huge.urdf"); });
    EXPECT_NE(message.find("huge.urdf: URDF is too large (over 8 MiB); refused"), std::string::npos) << message;
    const fs::path file = write("huge.urdf", xml);
    const std::string fileMessage = errorOf([&] { RobotModel::loadUrdfFile(file, "tcp"); });
    EXPECT_NE(fileMessage.find("huge.urdf: URDF file is too large (over 8 MiB); refused"), std::string::npos)
        << fileMessage;
}

// Every saved input: the reader either accepts it or throws Error with a message (what the harnesses check).
TEST_F(FuzzRegressions, SavedInputsKeepTheContract)
{
    int replayed = 0;
    for (const std::string reader : {"scene", "moveit", "urdf", "comparison", "mesh"})
    {
        const fs::path folder = kRegressions / reader;
        if (!fs::is_directory(folder))
            continue;
        for (const auto &entry : fs::directory_iterator(folder))
        {
            SCOPED_TRACE(entry.path().string());
            const std::string text = readFile(entry.path());
            try
            {
                if (reader == "scene")
                    (void)parseScene(text, "fuzz.yaml", kSceneDir);
                else if (reader == "moveit")
                    (void)importMoveItScene(entry.path());
                else if (reader == "urdf")
                    (void)RobotModel::loadUrdfString(text, "tcp", "fuzz.urdf");
                else if (reader == "mesh")
                    (void)convexHull(*loadMesh(entry.path(), Eigen::Vector3d::Ones(), "fuzz"), "fuzz");
                else
                {
                    const ComparisonSpec spec = readComparisonFile(entry.path());
                    (void)runMatrix(spec, std::vector<std::string>(spec.scenes.size(), "s"));
                }
            }
            catch (const Error &e)
            {
                EXPECT_STRNE(e.what(), "");
            }
            ++replayed;
        }
    }
    EXPECT_GT(replayed, 0) << "no inputs under " << kRegressions;
}
