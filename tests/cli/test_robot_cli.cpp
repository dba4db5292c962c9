// Issue 15 on the command line: `pathlab check` names a URDF robot's files, planning group, held joints and the
// triangles of every link's meshes; `pathlab import` turns a MoveIt `.scene` (boxes, cones, meshes) and a robot
// (URDF, SRDF, group, package folders, group states) into a scene file that loads from anywhere.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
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
    const std::string command = std::string(PATHLAB_CLI) + " " + args + " 2>&1";
    FILE *pipe = popen(command.c_str(), "r");
    if (!pipe)
        return run;
    std::array<char, 4096> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe))
        run.output += buffer.data();
    const int status = pclose(pipe);
    run.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return run;
}

const fs::path kSource = PATHLAB_SOURCE_DIR;
const fs::path kRobots = kSource / "scenes/robots";
const fs::path kUrdf = kRobots / "panda_description/urdf/panda.urdf";
const fs::path kSrdf = kRobots / "panda_moveit_config/config/panda.srdf";

// A MoveIt scene (the old layout) with a box table, a cone and a tetrahedron mesh, all out of the Panda's way.
const std::string kMoveItScene =
    "pathlab_import\n"
    "* table\n1\nbox\n0.6 1.0 0.04\n0.6 0 -0.03\n0 0 0 1\n0.6 0.4 0.2 1\n"
    "* cone\n1\ncone\n0.05 0.2\n0.6 0.4 0.1\n0 0 0 1\n0 0 1 1\n"
    "* tetra\n1\nmesh\n4 4\n0 0 0\n0.1 0 0\n0 0.1 0\n0 0 0.1\n"
    "0 2 1\n0 1 3\n0 3 2\n1 2 3\n0.6 -0.4 0.05\n0 0 0 1\n0 1 0 1\n.\n";

class RobotCli : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("pathlab_robot_cli_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::create_directories(dir_);
    }
    void TearDown() override
    {
        fs::remove_all(dir_);
    }
    fs::path dir_;
};

TEST_F(RobotCli, CheckListsFilesGroupHeldJointsAndTriangles)
{
    const CliRun run = pathlab("check " + (kSource / "scenes/panda/table_reach.yaml").string());
    ASSERT_EQ(run.code, 0) << run.output;
    EXPECT_NE(run.output.find("urdf      " + kUrdf.string() + "\n"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("srdf      " + kSrdf.string() + "\n"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("group     panda_arm: 7 planning joints (panda_joint1, panda_joint2, panda_joint3, "
                              "panda_joint4, panda_joint5, panda_joint6, panda_joint7)\n"),
              std::string::npos)
        << run.output;
    // The fingers are outside the group: finger 1 is held, finger 2 follows it (a mimic joint, no variable).
    EXPECT_NE(run.output.find("held      panda_finger_joint1 = 0\n"), std::string::npos) << run.output;
    EXPECT_EQ(run.output.find("panda_finger_joint2"), std::string::npos) << run.output;
    // Each mesh: the URI as written, the file it resolved to, its triangles (the STL's binary header count).
    const std::string link0 =
        "link 'panda_link0' collision: package://moveit_resources_panda_description/meshes/collision/link0.stl -> " +
        (kRobots / "panda_description/meshes/collision/link0.stl").string() + ", 200 triangles\n";
    EXPECT_NE(run.output.find(link0), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("link 'panda_hand' visual: package://moveit_resources_panda_description/meshes/visual/"
                              "hand.dae -> "),
              std::string::npos)
        << run.output;
}

TEST_F(RobotCli, ImportMakesASceneThatLoadsFromAnotherFolder)
{
    const fs::path moveit = dir_ / "in.scene";
    std::ofstream(moveit) << kMoveItScene;
    fs::create_directories(dir_ / "out");
    const fs::path out = dir_ / "out/imported.yaml";
    const CliRun imported = pathlab("import " + moveit.string() + " --robot " + kUrdf.string() + " --srdf " +
                                    kSrdf.string() + " --group panda_arm --package " + kRobots.string() +
                                    " --start ready --goal extended --out " + out.string());
    ASSERT_EQ(imported.code, 0) << imported.output;
    EXPECT_NE(imported.output.find("3 obstacles"), std::string::npos) << imported.output;
    EXPECT_NE(imported.output.find("(7 planning joints)"), std::string::npos) << imported.output;

    std::ifstream in(out);
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_NE(text.str().find("group: panda_arm"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("cone:"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("mesh:"), std::string::npos) << text.str();
    EXPECT_NE(text.str().find("{state: ready}"), std::string::npos) << text.str();

    const CliRun check = pathlab("check " + out.string());
    ASSERT_EQ(check.code, 0) << check.output;
    EXPECT_NE(check.output.find("obstacles 3: table, cone, tetra"), std::string::npos) << check.output;
}

TEST_F(RobotCli, ImportRefusesARobotThatDoesNotLoad)
{
    const fs::path moveit = dir_ / "in.scene";
    std::ofstream(moveit) << kMoveItScene;
    const fs::path out = dir_ / "imported.yaml";
    // Nothing is written for a robot that does not load; the error names the file or the group.
    CliRun run =
        pathlab("import " + moveit.string() + " --robot " + (dir_ / "none.urdf").string() + " --out " + out.string());
    EXPECT_EQ(run.code, 3) << run.output;
    EXPECT_NE(run.output.find("none.urdf"), std::string::npos) << run.output;
    run = pathlab("import " + moveit.string() + " --robot " + kUrdf.string() + " --srdf " + kSrdf.string() +
                  " --group no_such_group --package " + kRobots.string() + " --out " + out.string());
    EXPECT_EQ(run.code, 3) << run.output;
    EXPECT_NE(run.output.find("no_such_group"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(out));
    // A missing MoveIt file fails the import itself.
    run = pathlab("import " + (dir_ / "none.scene").string() + " --robot " + kUrdf.string() + " --out " + out.string());
    EXPECT_EQ(run.code, 3) << run.output;
    EXPECT_NE(run.output.find("none.scene"), std::string::npos) << run.output;
}

}  // namespace
