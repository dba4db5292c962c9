// The `pathlab` command as a user runs it: exit codes, messages, and the JSON it writes.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace
{

struct CliRun
{
    int code = -1;
    std::string output;  // stdout and stderr together
};

CliRun pathlab(const std::string &args)
{
    CliRun run;
    std::string command = std::string(PATHLAB_CLI) + " " + args + " 2>&1";
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe)
        return run;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe))
        run.output += buffer.data();
    int status = pclose(pipe);
    run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

std::string paperScene(const std::string &name)
{
    return std::string(PATHLAB_SOURCE_DIR) + "/scenes/paper/" + name + ".yaml";
}

const std::string kUrdf = std::string(PATHLAB_SOURCE_DIR) + "/scenes/robots/labvolt5250/labvolt5250.urdf";

class CliTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("pathlab_cli_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override
    {
        fs::remove_all(dir_);
    }

    std::string write(const std::string &name, const std::string &text)
    {
        fs::path path = dir_ / name;
        std::ofstream(path) << text;
        return path.string();
    }

    // An arm scene around the 5250 with the given start, goal and obstacles lines.
    std::string armScene(const std::string &name, const std::string &start, const std::string &goal,
                         const std::string &obstacles = "obstacles: []\n", const std::string &urdf = kUrdf)
    {
        return write(name + ".yaml", "name: " + name + "\nunits: {length: mm, angle: deg}\nrobot: {urdf: " + urdf +
                                         ", tool_link: tcp}\n" + obstacles + "start: " + start + "\ngoal: " + goal +
                                         "\n");
    }

    fs::path dir_;
};

double jsonNumber(const std::string &json, const std::string &key)
{
    std::smatch m;
    std::regex re("\"" + key + "\":(-?[0-9.eE+-]+)");
    if (!std::regex_search(json, m, re))
        return std::nan("");
    return std::stod(m[1]);
}

}  // namespace

TEST_F(CliTest, CheckAcceptsEveryPaperScene)
{
    for (const char *name : {"bezier_case1", "bezier_case2", "bezier_case3", "astar_case1", "astar_case2",
                             "astar_case3", "astar_case1_arm", "astar_case2_arm", "astar_case3_arm"})
    {
        CliRun run = pathlab("check " + paperScene(name));
        EXPECT_EQ(run.code, 0) << name << "\n" << run.output;
        EXPECT_NE(run.output.find("usable"), std::string::npos) << run.output;
        EXPECT_EQ(run.output.find("INVALID"), std::string::npos) << run.output;
    }
}

TEST_F(CliTest, PlanWritesJsonWithToolPathInMillimetres)
{
    std::string out = (dir_ / "result.json").string();
    CliRun run = pathlab("plan " + paperScene("bezier_case1") + " --planner RRTConnect --time 5 --seed 1 --out " + out);
    ASSERT_EQ(run.code, 0) << run.output;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    const std::string json = text.str();
    EXPECT_NE(json.find("\"solved\":true"), std::string::npos) << json;
    EXPECT_NE(json.find("\"recheck_valid\":true"), std::string::npos) << json;
    EXPECT_GT(jsonNumber(json, "planning_time_s"), 0.0);
    EXPECT_GT(jsonNumber(json, "path_length"), 0.0);
    // The tool path starts at the scene's start point P0 = (262.5, 80, 130) mm and ends at P3.
    std::smatch m;
    ASSERT_TRUE(std::regex_search(json, m, std::regex("\"tool_path_mm\":\\[\\[([^\\]]*)\\]")));
    double x, y, z;
    ASSERT_EQ(std::sscanf(m[1].str().c_str(), "%lf,%lf,%lf", &x, &y, &z), 3);
    EXPECT_NEAR(x, 262.5, 1e-6);
    EXPECT_NEAR(y, 80.0, 1e-6);
    EXPECT_NEAR(z, 130.0, 1e-6);
    ASSERT_TRUE(std::regex_search(json, m, std::regex("\\[([^\\[\\]]*)\\]\\],\"path_length\"")));
    ASSERT_EQ(std::sscanf(m[1].str().c_str(), "%lf,%lf,%lf", &x, &y, &z), 3);
    EXPECT_NEAR(x, 362.5, 1e-6);
    EXPECT_NEAR(y, 280.0, 1e-6);
    EXPECT_NEAR(z, 280.0, 1e-6);
}

TEST_F(CliTest, PlanPointRobotReportsSceneUnits)
{
    std::string out = (dir_ / "point.json").string();
    CliRun run = pathlab("plan " + paperScene("astar_case1") + " --planner RRTConnect --time 2 --seed 3 --out " + out);
    ASSERT_EQ(run.code, 0) << run.output;
    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    const std::string json = text.str();
    EXPECT_NE(json.find("\"joint_path_units\":\"cm\""), std::string::npos) << json;
    EXPECT_NE(json.find("\"joint_path\":[[0,0]"), std::string::npos) << json;
    // No path from (0,0) to (70,60) is shorter than the straight line, 92.2 units.
    EXPECT_GE(jsonNumber(json, "path_length"), std::hypot(70.0, 60.0) - 1e-9);
}

TEST_F(CliTest, DemoPrintsATableAndSucceeds)
{
    CliRun run = pathlab("demo " + paperScene("bezier_case1") + " " + paperScene("astar_case2") + " --time 2");
    EXPECT_EQ(run.code, 0) << run.output;
    EXPECT_NE(run.output.find("bezier_case1"), std::string::npos);
    EXPECT_NE(run.output.find("astar_case2"), std::string::npos);
    EXPECT_NE(run.output.find("2 scenes, 2 solved"), std::string::npos) << run.output;
}

TEST_F(CliTest, PlannersListsOmplAndPathLabPlanners)
{
    CliRun run = pathlab("planners");
    EXPECT_EQ(run.code, 0) << run.output;
    for (const char *name : {"RRTConnect  [ompl]", "RRTstar", "PRMstar", "BITstar", "KPIECE1", "FMT"})
        EXPECT_NE(run.output.find(name), std::string::npos) << name;
    EXPECT_NE(run.output.find("range"), std::string::npos);
    // AStar's default lattice, derived from the space (issue 18).
    EXPECT_NE(run.output.find("    heuristic = auto  (range auto,euclidean,octile,manhattan)"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("    lattice on this listing's unit square: steps 0.01 0.01 (resolution 0: 1% of each "
                              "dimension's extent"),
              std::string::npos)
        << run.output;
}

// ---- bad input: one line, a non-zero exit code, and a message that says what and where ----

TEST_F(CliTest, MissingSceneFile)
{
    CliRun run = pathlab("check " + (dir_ / "nope.yaml").string());
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("nope.yaml"), std::string::npos) << run.output;
}

TEST_F(CliTest, InvalidYamlNamesLine)
{
    std::string file = write("broken.yaml", "name: x\nrobot: {point: 2\nbounds: [\n");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("broken.yaml:"), std::string::npos) << run.output;
}

TEST_F(CliTest, UnknownPlannerListsKnownOnes)
{
    CliRun run = pathlab("plan " + paperScene("astar_case1") + " --planner RRTConect");
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("unknown planner 'RRTConect'"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("RRTConnect"), std::string::npos) << run.output;
}

TEST_F(CliTest, UnknownPlannerParameter)
{
    CliRun run = pathlab("plan " + paperScene("astar_case1") + " --planner RRTConnect --param RRTConnect.rnage=0.1");
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("has no parameter 'rnage'"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("range"), std::string::npos) << run.output;
}

TEST_F(CliTest, BadParameterValue)
{
    CliRun run = pathlab("plan " + paperScene("astar_case1") + " --planner RRTConnect --param range=banana");
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("'range'"), std::string::npos) << run.output;
}

TEST_F(CliTest, NegativeTimeIsAUsageError)
{
    CliRun run = pathlab("plan " + paperScene("astar_case1") + " --time -1");
    EXPECT_EQ(run.code, 2) << run.output;
}

TEST_F(CliTest, StartInCollisionNamesLinkAndObstacle)
{
    // A cube around the start tool point: the gripper is inside it.
    std::string file = armScene("hit", "{tool: {position: [300, 0, 150], pitch: -90}}",
                                "{tool: {position: [300, 200, 150], pitch: -90}}",
                                "obstacles:\n  - {name: crate, box: {size: [60, 60, 60]}, position: [300, 0, 150]}\n");
    CliRun check = pathlab("check " + file);
    EXPECT_EQ(check.code, 1) << check.output;
    EXPECT_NE(check.output.find("hit.yaml:"), std::string::npos) << check.output;
    EXPECT_NE(check.output.find("obstacle 'crate'"), std::string::npos) << check.output;
    EXPECT_NE(check.output.find("start"), std::string::npos) << check.output;
    CliRun plan = pathlab("plan " + file);
    EXPECT_NE(plan.code, 0);
    EXPECT_NE(plan.output.find("crate"), std::string::npos) << plan.output;
}

TEST_F(CliTest, JointsOutsideLimitsNameTheJoint)
{
    std::string file = armScene("limits", "{joints: [0, 45, -30, 0, 0]}", "{joints: [0, 45, -30, 0, 400]}");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("limits.yaml:"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("goal.joints[4]"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("400 deg"), std::string::npos) << run.output;
}

TEST_F(CliTest, WrongJointCount)
{
    std::string file = armScene("count", "{joints: [0, 45, -30]}", "{joints: [0, 45, -30, 0, 0]}");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("expected 5 joint values"), std::string::npos) << run.output;
}

TEST_F(CliTest, UnreachableToolTargetSaysWhy)
{
    // 2 m away: the 5250 reaches 0.76 m.
    std::string file = armScene("far", "{tool: {position: [2000, 0, 300], pitch: 0}}", "{joints: [0, 45, -30, 0, 0]}");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("far.yaml:"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("start.tool"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("reach"), std::string::npos) << run.output;
}

TEST_F(CliTest, CheckSaysWhichIkBranchOrSeed)
{
    // The 5250: the closed-form branch of a tool target.
    std::string file = armScene("branch", "{tool: {position: [350, 100, 250]}}", "{joints: [0, 45, -30, 0, 0]}");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 0) << run.output;
    EXPECT_NE(run.output.find("closed-form IK, "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("(branch "), std::string::npos) << run.output;
    // Any other arm: the numerical IK's seed, and the goal region's solutions.
    const std::string chain7 = std::string(PATHLAB_SOURCE_DIR) + "/tests/data/scenes/chain7_table.yaml";
    run = pathlab("check " + chain7);
    EXPECT_EQ(run.code, 0) << run.output;
    EXPECT_NE(run.output.find("numerical IK from "), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("collision-free IK solutions"), std::string::npos) << run.output;
}

TEST_F(CliTest, CheckSaysWhenATargetIsOnlyReachableInCollision)
{
    // chain7's tool point inside the block: every IK solution collides, and check names what it hits.
    const std::string urdf = std::string(PATHLAB_SOURCE_DIR) + "/tests/data/robots/chain7.urdf";
    std::string file = write("inside.yaml", "name: inside\nrobot: {urdf: " + urdf +
                                                ", tool_link: tcp}\nobstacles:\n  - {name: block, box: {size: [0.2, "
                                                "0.2, 0.3]}, position: [0.5, 0, 0.15]}\nstart: {joints: [0, 0, 0, 0, "
                                                "0, 0, 0]}\ngoal: {tool: {position: [0.5, 0, 0.2]}}\n");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 1) << run.output;
    EXPECT_NE(run.output.find("only reachable in collision"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("'block'"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("NOT usable"), std::string::npos) << run.output;
}

TEST_F(CliTest, UrdfWithoutToolLink)
{
    std::string file = write("tool.yaml", "name: tool\nrobot: {urdf: " + kUrdf +
                                              ", tool_link: flange}\nstart: {joints: [0,0,0,0,0]}\n"
                                              "goal: {joints: [0,0,0,0,0]}\n");
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("'flange'"), std::string::npos) << run.output;
}

TEST_F(CliTest, MalformedUrdf)
{
    std::string urdf = write("bad.urdf", "<robot name='x'><link name='a'></robot");
    std::string file = armScene("badurdf", "{joints: [0,0,0,0,0]}", "{joints: [0,0,0,0,0]}", "obstacles: []\n", urdf);
    CliRun run = pathlab("check " + file);
    EXPECT_EQ(run.code, 3);
    EXPECT_NE(run.output.find("bad.urdf"), std::string::npos) << run.output;
    // One line, no console_bridge noise.
    EXPECT_EQ(std::count(run.output.begin(), run.output.end(), '\n'), 1) << run.output;
}

// ---- pictures through OSMesa ----

namespace
{

// Width and height from a PNG's IHDR chunk (pixels are checked by the render tests).
bool pngSize(const std::string &file, int &width, int &height)
{
    std::ifstream in(file, std::ios::binary);
    unsigned char header[24];
    if (!in.read(reinterpret_cast<char *>(header), sizeof header))
        return false;
    const unsigned char magic[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (!std::equal(magic, magic + 8, header))
        return false;
    width = (header[16] << 24) | (header[17] << 16) | (header[18] << 8) | header[19];
    height = (header[20] << 24) | (header[21] << 16) | (header[22] << 8) | header[23];
    return true;
}

}  // namespace

TEST_F(CliTest, RenderWritesAPngOfTheRequestedSize)
{
    const std::string result = (dir_ / "r.json").string(), png = (dir_ / "scene.png").string();
    ASSERT_EQ(pathlab("plan " + paperScene("bezier_case1") + " --planner RRTConnect --seed 2 --out " + result).code, 0);
    CliRun run = pathlab("render " + paperScene("bezier_case1") + " --result " + result + " --out " + png +
                         " --size 320x240 --view top");
    ASSERT_EQ(run.code, 0) << run.output;
    EXPECT_NE(run.output.find("llvmpipe"), std::string::npos) << run.output;  // OSMesa, no display
    int w = 0, h = 0;
    ASSERT_TRUE(pngSize(png, w, h));
    EXPECT_EQ(w, 320);
    EXPECT_EQ(h, 240);
}

TEST_F(CliTest, PlanRenderWritesAPicture)
{
    const std::string png = (dir_ / "plan.png").string();
    CliRun run = pathlab("plan " + paperScene("astar_case3") + " --planner RRTConnect --seed 2 --render " + png);
    ASSERT_EQ(run.code, 0) << run.output;
    int w = 0, h = 0;
    ASSERT_TRUE(pngSize(png, w, h));
    EXPECT_EQ(w, 1280);
    EXPECT_EQ(h, 720);
}

TEST_F(CliTest, RenderRejectsBadSizeViewAndResult)
{
    const std::string png = (dir_ / "x.png").string();
    CliRun size = pathlab("render " + paperScene("astar_case1") + " --out " + png + " --size 10x10");
    EXPECT_EQ(size.code, 3);
    EXPECT_NE(size.output.find("--size '10x10'"), std::string::npos) << size.output;
    CliRun view = pathlab("render " + paperScene("astar_case1") + " --out " + png + " --view diagonal");
    EXPECT_EQ(view.code, 3);
    EXPECT_NE(view.output.find("unknown view 'diagonal'"), std::string::npos) << view.output;
    const std::string bad = write("bad.json", "{\"planner\": \"X\"}");
    CliRun result = pathlab("render " + paperScene("astar_case1") + " --out " + png + " --result " + bad);
    EXPECT_EQ(result.code, 3);
    EXPECT_NE(result.output.find("bad.json"), std::string::npos) << result.output;
    // An arm's result on a point-robot scene: the joint count does not fit.
    const std::string arm = (dir_ / "arm.json").string();
    ASSERT_EQ(pathlab("plan " + paperScene("bezier_case1") + " --seed 2 --out " + arm).code, 0);
    CliRun mismatch = pathlab("render " + paperScene("astar_case1") + " --out " + png + " --result " + arm);
    EXPECT_EQ(mismatch.code, 3);
    EXPECT_NE(mismatch.output.find("joints"), std::string::npos) << mismatch.output;
}

TEST_F(CliTest, PlanRenderCanShowThePlannersGraph)
{
    const std::string plain = (dir_ / "plain.png").string(), graph = (dir_ / "graph.png").string();
    ASSERT_EQ(pathlab("plan " + paperScene("astar_case3") + " --planner RRTConnect --seed 4 --render " + plain).code,
              0);
    CliRun run = pathlab("plan " + paperScene("astar_case3") + " --planner RRTConnect --seed 4 --render " + graph +
                         " --show-graph");
    ASSERT_EQ(run.code, 0) << run.output;
    // Same plan and camera; the graph adds lines, so the pictures differ.
    std::ifstream a(plain, std::ios::binary), b(graph, std::ios::binary);
    std::string pa((std::istreambuf_iterator<char>(a)), {}), pb((std::istreambuf_iterator<char>(b)), {});
    EXPECT_FALSE(pa.empty());
    EXPECT_NE(pa, pb);
}
