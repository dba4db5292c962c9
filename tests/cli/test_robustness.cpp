// Issue 6, "Inputs": every bad input in docs/robustness.md, run through the real `pathlab` binary.
//
// The table is the source of truth for what a user sees: this test reads its rows, builds each row's input
// files with the fixture of the same name below, checks that the row's command is the fixture's command,
// runs it under a timeout and checks the exit code and that stderr contains the row's message. A row without
// a fixture, or a fixture without a row, fails, so the table and the tests cannot drift apart. Rows whose
// command is not `pathlab ...` are core API calls, checked by tests/core/test_input_robustness.cpp.
//
// Placeholders in the table: DIR is a fresh temporary folder (also the working directory), PAPER the
// paper scenes folder, ROBOT the 5250's URDF, FIXTURES the plugin fixtures folder (build/test-plugins).
// PATHLAB_ROBUSTNESS_PRINT=1 prints each fixture's actual outcome as a table row, to write new rows.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../support/RobustnessTable.h"

namespace fs = std::filesystem;

namespace
{

const std::string kPaper = std::string(PATHLAB_SOURCE_DIR) + "/scenes/paper";
const std::string kRobot = std::string(PATHLAB_SOURCE_DIR) + "/scenes/robots/labvolt5250/labvolt5250.urdf";
const std::string kFixtures = std::string(PATHLAB_BINARY_DIR) + "/test-plugins";

using Row = pathlab::test::RobustnessRow;

/// Rows of every table in docs/robustness.md whose first cell is a `row-id`.
std::vector<Row> tableRows()
{
    return pathlab::test::robustnessRows(std::string(PATHLAB_SOURCE_DIR) + "/docs/robustness.md");
}

void write(const fs::path &file, const std::string &text)
{
    fs::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
}

std::string replaced(std::string text, const std::string &from, const std::string &to)
{
    const auto at = text.find(from);
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    return text;
}

// A planar point-robot scene every scene row starts from (valid as written).
const std::string kPoint =
    "name: p\nunits: {length: cm, angle: deg}\nrobot: {point: 2, radius: 0.5}\n"
    "bounds: {min: [0, 0], max: [100, 100]}\nobstacles:\n"
    "  - {name: w1, box: {size: [10, 10, 10]}, position: [50, 50]}\n"
    "start: {position: [0, 0]}\ngoal: {position: [90, 90]}\n";

// A one-joint arm the URDF rows break in different ways, and the scene that loads it.
const std::string kUrdf =
    "<robot name=\"r\">\n  <link name=\"base\"/>\n  <link name=\"tcp\"/>\n"
    "  <joint name=\"j1\" type=\"revolute\">\n    <parent link=\"base\"/>\n"
    "    <child link=\"tcp\"/>\n    <axis xyz=\"0 0 1\"/>\n"
    "    <limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>\n  </joint>\n</robot>\n";
const std::string kArmScene =
    "name: a\nunits: {length: mm, angle: rad}\nrobot: {urdf: r.urdf, tool_link: tcp}\n"
    "start: {joints: [0]}\ngoal: {joints: [0.5]}\n";

const std::string kCfg = "[benchmark]\ntime_limit = 0.1\nruns = 1\nscenes = s.yaml\n[planner]\nRRTConnect =\n";

std::string binaryGarbage()
{
    std::string s;
    for (int i = 0; i < 4096; ++i)
        s += static_cast<char>((i * 131 + 7) % 256);
    return s;
}

/// Runs `pathlab ARGS` (DIR replaced by @p dir) in @p dir, output discarded: a fixture's set-up step.
void ranQuietly(std::string args, const fs::path &dir)
{
    for (auto at = args.find("DIR"); at != std::string::npos; at = args.find("DIR", at + 1))
        args.replace(at, 3, dir.string());
    const std::string shell = "cd '" + dir.string() + "' && env -u PATHLAB_PLUGIN_PATH " + PATHLAB_CLI + " " + args +
                              " > /dev/null 2>&1 < /dev/null";
    if (std::system(shell.c_str()) != 0)
        ADD_FAILURE() << "fixture set-up failed: pathlab " << args;
}

/// Replaces @p from by @p to in every run record under @p folder (a hand-edited or foreign record).
void editRecords(const fs::path &folder, const std::string &from, const std::string &to)
{
    bool edited = false;
    for (const auto &entry : fs::directory_iterator(folder / "runs"))
    {
        std::ifstream in(entry.path());
        std::stringstream text;
        text << in.rdbuf();
        std::string s = text.str();
        for (auto at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()), edited = true)
            s.replace(at, from.size(), to);
        std::ofstream(entry.path(), std::ios::binary | std::ios::trunc) << s;
    }
    if (!edited)
        ADD_FAILURE() << "no run record under " << folder << " holds " << from;
}

/// Builds a row's inputs in @p dir and returns its command as written in the table.
using Fixture = std::function<std::string(const fs::path &dir)>;

// Longer than the function size rule on purpose: one short entry per docs/robustness.md row, in the page's order.
std::map<std::string, Fixture> fixtures()
{
    std::map<std::string, Fixture> f;
    auto sceneRow = [&f](const std::string &id, std::function<std::string()> text)
    {
        f[id] = [text](const fs::path &dir)
        {
            write(dir / "s.yaml", text());
            return std::string("pathlab check DIR/s.yaml");
        };
    };
    auto urdfRow = [&f](const std::string &id, std::function<std::string()> urdf)
    {
        f[id] = [urdf](const fs::path &dir)
        {
            write(dir / "r.urdf", urdf());
            write(dir / "s.yaml", kArmScene);
            return std::string("pathlab check DIR/s.yaml");
        };
    };
    auto cfgRow = [&f](const std::string &id, std::function<std::string()> cfg)
    {
        f[id] = [cfg](const fs::path &dir)
        {
            write(dir / "s.yaml", kPoint);
            write(dir / "c.cfg", cfg());
            return std::string("pathlab compare --config DIR/c.cfg --no-pictures --out DIR/out");
        };
    };
    auto resultRow = [&f](const std::string &id, std::function<std::string()> json)
    {
        f[id] = [json](const fs::path &dir)
        {
            write(dir / "r.json", json());
            return std::string("pathlab render PAPER/astar_case2.yaml --result DIR/r.json --out DIR/x.png");
        };
    };
    auto commandRow = [&f](const std::string &id, const std::string &command)
    {
        f[id] = [command](const fs::path &)
        {
            return command;
        };
    };

    // ---- scene YAML
    f["scene-missing"] = [](const fs::path &)
    {
        return std::string("pathlab check DIR/none.yaml");
    };
    f["scene-directory"] = [](const fs::path &dir)
    {
        fs::create_directories(dir / "folder.yaml");
        return std::string("pathlab check DIR/folder.yaml");
    };
    f["scene-unreadable"] = [](const fs::path &dir)
    {
        write(dir / "locked.yaml", kPoint);
        fs::permissions(dir / "locked.yaml", fs::perms::none);
        return std::string("pathlab check DIR/locked.yaml");
    };
    f["scene-fifo"] = [](const fs::path &dir)
    {
        ::mkfifo((dir / "fifo.yaml").c_str(), 0644);
        return std::string("pathlab check DIR/fifo.yaml");
    };
    sceneRow("scene-empty", [] { return std::string(); });
    sceneRow("scene-binary", [] { return binaryGarbage(); });
    sceneRow("scene-truncated", [] { return kPoint.substr(0, kPoint.find("[90,") + 4); });
    sceneRow("scene-not-a-mapping", [] { return std::string("- one\n- two\n"); });
    sceneRow("scene-unknown-key", [] { return kPoint + "colour: red\n"; });
    sceneRow("scene-wrong-type", [] { return replaced(kPoint, "size: [10, 10, 10]", "size: big"); });
    sceneRow("scene-vector-length", [] { return replaced(kPoint, "position: [50, 50]", "position: [50]"); });
    sceneRow("scene-negative-size", [] { return replaced(kPoint, "size: [10, 10, 10]", "size: [-10, 10, 10]"); });
    sceneRow("scene-nan", [] { return replaced(kPoint, "position: [50, 50]", "position: [.nan, 50]"); });
    sceneRow("scene-infinity", [] { return replaced(kPoint, "position: [50, 50]", "position: [.inf, 50]"); });
    sceneRow("scene-huge-number", [] { return replaced(kPoint, "position: [50, 50]", "position: [1e300, 50]"); });
    sceneRow("scene-unknown-units", [] { return replaced(kPoint, "length: cm", "length: furlong"); });
    sceneRow("scene-duplicate-names",
             [] {
                 return replaced(kPoint, "obstacles:\n",
                                 "obstacles:\n  - {name: w1, sphere: {radius: 1}, position: [20, 20]}\n");
             });
    sceneRow("scene-deep-nesting", [] { return "name: " + std::string(100000, '['); });
    sceneRow("scene-too-large", [] { return kPoint + "# " + std::string(9 * 1024 * 1024, 'x') + "\n"; });
    sceneRow("scene-missing-field", [] { return replaced(kPoint, "goal: {position: [90, 90]}\n", ""); });
    sceneRow("scene-outside-bounds",
             [] { return replaced(kPoint, "goal: {position: [90, 90]}", "goal: {position: [150, 90]}"); });
    sceneRow("scene-names-a-plugin", [] { return kPoint + "plugin: /tmp/libpathlab_evil.so\n"; });
    sceneRow("scene-planner-in-file", [] { return kPoint + "planning: {planner: Nope}\n"; });
    sceneRow("scene-urdf-missing", [] { return replaced(kArmScene, "r.urdf", "none.urdf"); });
    sceneRow("scene-urdf-absolute-not-urdf", [] { return replaced(kArmScene, "r.urdf", "/etc/passwd"); });
    sceneRow("scene-urdf-dotdot-folder", [] { return replaced(kArmScene, "r.urdf", "../"); });

    // ---- URDF
    urdfRow("urdf-empty", [] { return std::string(); });
    urdfRow("urdf-binary", [] { return binaryGarbage(); });
    urdfRow("urdf-truncated", [] { return kUrdf.substr(0, kUrdf.find("<axis")); });
    urdfRow("urdf-cyclic",
            []
            {
                return replaced(kUrdf, "</robot>",
                                "  <joint name=\"back\" type=\"fixed\">\n    <parent link=\"tcp\"/>\n"
                                "    <child link=\"base\"/>\n  </joint>\n</robot>");
            });
    urdfRow("urdf-absent-link", [] { return replaced(kUrdf, "<child link=\"tcp\"/>", "<child link=\"ghost\"/>"); });
    urdfRow("urdf-missing-mesh",
            []
            {
                return replaced(
                    kUrdf, "<link name=\"tcp\"/>",
                    "<link name=\"tcp\"><collision><geometry><mesh filename=\"missing/hand.stl\"/></geometry>"
                    "</collision></link>");
            });
    // Issue 15: bad mesh files, each copied from tests/data/meshes next to the URDF that names it.
    auto meshRow = [&f](const std::string &id, const std::string &dataFile, const std::string &uri)
    {
        f[id] = [dataFile, uri](const fs::path &dir)
        {
            if (!dataFile.empty())
                fs::copy_file(fs::path(PATHLAB_TEST_DATA_DIR) / "meshes" / dataFile, dir / fs::path(uri).filename());
            write(dir / "r.urdf", replaced(kUrdf, "<link name=\"tcp\"/>",
                                           "<link name=\"tcp\"><collision><geometry><mesh filename=\"" + uri +
                                               "\"/></geometry></collision></link>"));
            write(dir / "s.yaml", kArmScene);
            return std::string("pathlab check DIR/s.yaml");
        };
    };
    meshRow("mesh-corrupt-stl", "corrupt.stl", "corrupt.stl");
    meshRow("mesh-empty-stl", "empty.stl", "empty.stl");
    meshRow("mesh-billion-triangles", "billion_triangles.stl", "billion_triangles.stl");
    meshRow("mesh-dae-no-triangles", "no_triangles.dae", "no_triangles.dae");
    meshRow("mesh-unsupported-format", "box.ply", "box.ply");
    meshRow("mesh-unresolved-package", "", "package://nowhere_description/meshes/hand.stl");
    urdfRow("urdf-floating-joint", [] { return replaced(kUrdf, "type=\"revolute\"", "type=\"floating\""); });
    urdfRow("urdf-nan-limit", [] { return replaced(kUrdf, "lower=\"-1\"", "lower=\"nan\""); });
    urdfRow("urdf-inverted-limits",
            [] { return replaced(kUrdf, "lower=\"-1\" upper=\"1\"", "lower=\"1\" upper=\"-1\""); });
    f["urdf-absent-tool-link"] = [](const fs::path &dir)
    {
        write(dir / "r.urdf", kUrdf);
        write(dir / "s.yaml", replaced(kArmScene, "tool_link: tcp", "tool_link: flange"));
        return std::string("pathlab check DIR/s.yaml");
    };
    f["urdf-no-joints"] = [](const fs::path &dir)
    {
        write(dir / "r.urdf", "<robot name=\"r\">\n  <link name=\"tcp\"/>\n</robot>\n");
        write(dir / "s.yaml", replaced(replaced(kArmScene, "[0]", "[]"), "[0.5]", "[]"));
        return std::string("pathlab check DIR/s.yaml");
    };
    f["urdf-wrong-joint-count"] = [](const fs::path &dir)
    {
        write(dir / "r.urdf", kUrdf);
        write(dir / "s.yaml", replaced(kArmScene, "start: {joints: [0]}", "start: {joints: [0, 0]}"));
        return std::string("pathlab check DIR/s.yaml");
    };

    // ---- comparison files
    f["cfg-missing"] = [](const fs::path &)
    {
        return std::string("pathlab compare --config DIR/none.cfg --no-pictures --out DIR/out");
    };
    f["cfg-directory"] = [](const fs::path &dir)
    {
        fs::create_directories(dir / "c.cfg");
        return std::string("pathlab compare --config DIR/c.cfg --no-pictures --out DIR/out");
    };
    cfgRow("cfg-binary", [] { return binaryGarbage(); });
    cfgRow("cfg-wrong-type", [] { return replaced(kCfg, "runs = 1", "runs = many"); });
    cfgRow("cfg-negative-time", [] { return replaced(kCfg, "time_limit = 0.1", "time_limit = -1"); });
    cfgRow("cfg-huge-runs", [] { return replaced(kCfg, "runs = 1", "runs = 99999999999"); });
    cfgRow("cfg-unknown-section", [] { return replaced(kCfg, "[planner]", "[planners]"); });
    cfgRow("cfg-unknown-key", [] { return replaced(kCfg, "runs = 1", "runs = 1\ncolour = red"); });
    cfgRow("cfg-unknown-planner", [] { return kCfg + "Nope =\n"; });
    cfgRow("cfg-duplicate-label", [] { return kCfg + "RRTConnect = RRT\n"; });
    cfgRow("cfg-missing-scene", [] { return replaced(kCfg, "scenes = s.yaml", "scenes = none.yaml"); });
    cfgRow("cfg-bad-parameter", [] { return kCfg + "short = RRTConnect range=abc\n"; });
    cfgRow("cfg-absolute-scene-folder", [] { return replaced(kCfg, "scenes = s.yaml", "scenes = /"); });

    // ---- plan result JSON
    f["result-missing"] = [](const fs::path &)
    {
        return std::string("pathlab render PAPER/astar_case2.yaml --result DIR/none.json --out DIR/x.png");
    };
    resultRow("result-empty", [] { return std::string(); });
    resultRow("result-binary", [] { return binaryGarbage(); });
    resultRow("result-truncated",
              [] { return std::string("{\"planner\": \"RRTConnect\", \"joint_path\": [[1, 2], [3"); });
    resultRow("result-not-a-result", [] { return std::string("{\"a\": 1}\n"); });
    resultRow("result-wrong-type",
              [] { return std::string("{\"planner\": \"RRTConnect\", \"joint_path\": \"abc\"}\n"); });
    resultRow("result-wrong-joint-count",
              [] {
                  return std::string(
                      "{\"planner\": \"RRTConnect\", \"joint_path_units\": \"cm\", \"joint_path\": [[1, 2, 3]]}\n");
              });
    resultRow("result-nan",
              [] {
                  return std::string(
                      "{\"planner\": \"RRTConnect\", \"joint_path_units\": \"cm\", \"joint_path\": [[.nan, 2]]}\n");
              });
    resultRow("result-unknown-units",
              []
              {
                  return std::string(
                      "{\"planner\": \"RRTConnect\", \"joint_path_units\": \"furlong\", \"joint_path\": [[1, 2]]}\n");
              });

    // ---- plugin libraries
    commandRow("plugin-not-a-plugin", "PATHLAB_PLUGIN_PATH=FIXTURES/not_a_plugin pathlab planners --names");
    commandRow("plugin-wrong-abi", "PATHLAB_PLUGIN_PATH=FIXTURES/wrong_abi pathlab planners --names");
    commandRow("plugin-wrong-ompl", "PATHLAB_PLUGIN_PATH=FIXTURES/wrong_ompl pathlab planners --names");
    f["plugin-not-a-library"] = [](const fs::path &dir)
    {
        write(dir / "plugins" / "libgarbage.so", "this is not a shared library\n");
        return std::string("PATHLAB_PLUGIN_PATH=DIR/plugins pathlab planners --names");
    };
    commandRow("plugin-missing-folder", "PATHLAB_PLUGIN_PATH=/nonexistent/plugins pathlab planners --names");
    f["plugin-relative-folder"] = [](const fs::path &dir)
    {
        fs::create_directories(dir / "plugins");
        fs::copy_file(kFixtures + "/thirdparty/libthirdparty_planner.so", dir / "plugins" / "libthirdparty_planner.so");
        return std::string("PATHLAB_PLUGIN_PATH=plugins pathlab plan PAPER/astar_case2.yaml --planner StraightLine");
    };
    f["plugin-in-working-directory"] = [](const fs::path &dir)
    {
        fs::copy_file(kFixtures + "/thirdparty/libthirdparty_planner.so", dir / "libpathlab_planted.so");
        return std::string("pathlab plan PAPER/astar_case2.yaml --planner StraightLine");
    };

    // ---- command line
    commandRow("cli-unknown-planner", "pathlab plan PAPER/astar_case2.yaml --planner Nope");
    commandRow("cli-unknown-parameter", "pathlab plan PAPER/astar_case2.yaml --param nope=1");
    commandRow("cli-parameter-out-of-range", "pathlab plan PAPER/astar_case2.yaml --planner RRT --param goal_bias=5");
    commandRow("cli-parameter-negative", "pathlab plan PAPER/astar_case2.yaml --param range=-1");
    commandRow("cli-parameter-not-a-number", "pathlab plan PAPER/astar_case2.yaml --param range=abc");
    commandRow("cli-parameter-not-a-choice", "pathlab plan PAPER/astar_case2.yaml --param intermediate_states=7");
    commandRow("cli-parameter-without-value", "pathlab plan PAPER/astar_case2.yaml --param range");
    commandRow("cli-negative-time", "pathlab plan PAPER/astar_case2.yaml --time -1");
    commandRow("cli-nan-time", "pathlab plan PAPER/astar_case2.yaml --time nan");
    commandRow("cli-unknown-option", "pathlab plan PAPER/astar_case2.yaml --frobnicate");
    commandRow("cli-missing-argument", "pathlab plan");
    commandRow("cli-unknown-command", "pathlab fly");
    commandRow("cli-runs-zero", "pathlab compare PAPER/astar_case2.yaml --runs 0 --out DIR/out");
    commandRow("cli-jobs-zero", "pathlab compare PAPER/astar_case2.yaml --jobs 0 --out DIR/out");
    commandRow("cli-bad-shard", "pathlab compare PAPER/astar_case2.yaml --shard 3/2 --out DIR/out");
    commandRow("cli-compare-param-without-planner",
               "pathlab compare PAPER/astar_case2.yaml --param range=1 --out DIR/out");
    commandRow("cli-out-is-a-folder", "pathlab plan PAPER/astar_case2.yaml --out DIR");
    commandRow("cli-out-is-a-device", "pathlab plan PAPER/astar_case2.yaml --out /dev/null");
    commandRow("cli-out-folder-missing", "pathlab plan PAPER/astar_case2.yaml --out DIR/no/such/r.json");
    commandRow("cli-render-bad-size", "pathlab render PAPER/astar_case2.yaml --size 0x0 --out DIR/x.png");
    commandRow("cli-render-huge-size", "pathlab render PAPER/astar_case2.yaml --size 100000x100000 --out DIR/x.png");
    commandRow("cli-merge-not-a-comparison", "pathlab merge DIR --out DIR/merged");

    // ---- files from strangers (issue 16): names, plugins, comparison folders, inputs a user can fix
    sceneRow("name-parent-folder", [] { return replaced(kPoint, "name: p", "name: ../../../escaped"); });
    sceneRow("name-absolute", [] { return replaced(kPoint, "name: p", "name: /abs/X"); });
    sceneRow("name-path-separator", [] { return replaced(kPoint, "name: p", "name: \"a/b\""); });
    sceneRow("name-terminal-escape", [] { return replaced(kPoint, "name: p", "name: \"o\\e[31mred\""); });
    sceneRow("name-nul", [] { return replaced(kPoint, "name: p", "name: \"a\\0b\""); });
    sceneRow("name-too-long", [] { return replaced(kPoint, "name: p", "name: " + std::string(300, 'n')); });
    sceneRow("name-obstacle-escape", [] { return replaced(kPoint, "name: w1", "name: \"w\\e]0;pwned\\a\""); });
    commandRow("label-parent-folder-cli",
               "pathlab compare PAPER/astar_case2.yaml --planners ../../../L=RRTConnect --out DIR/out");
    commandRow("label-empty-cli", "pathlab compare PAPER/astar_case2.yaml --planners =RRTConnect --out DIR/out");
    cfgRow("label-parent-folder-cfg", [] { return replaced(kCfg, "RRTConnect =", "../../../L = RRTConnect"); });
    cfgRow("cfg-setting-twice", [] { return replaced(kCfg, "runs = 1", "runs = 1\nruns = 2"); });
    commandRow("plugin-null-table", "PATHLAB_PLUGIN_PATH=FIXTURES/null_table pathlab planners --names");
    commandRow("plugin-throwing-entry", "PATHLAB_PLUGIN_PATH=FIXTURES/throwing_entry pathlab planners --names");
    commandRow("plugin-throwing-allocator", "PATHLAB_PLUGIN_PATH=FIXTURES/throwing_allocator pathlab planners");
    commandRow("plugin-escape-name", "PATHLAB_PLUGIN_PATH=FIXTURES/escape_name pathlab planners --names");
    f["plugin-world-writable"] = [](const fs::path &dir)
    {
        fs::create_directories(dir / "plugins");
        fs::copy_file(kFixtures + "/thirdparty/libthirdparty_planner.so", dir / "plugins" / "libthirdparty_planner.so");
        fs::permissions(dir / "plugins" / "libthirdparty_planner.so", fs::perms::others_write, fs::perm_options::add);
        return std::string("PATHLAB_PLUGIN_PATH=DIR/plugins pathlab planners --names");
    };
    f["out-in-use"] = [](const fs::path &dir)
    {
        // Another comparison holds the folder's lock for as long as this test process lives.
        fs::create_directories(dir / "out");
        const int fd = ::open((dir / "out" / ".pathlab.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
        const std::string holder = "pid 4242: pathlab compare scenes/paper/astar_case2.yaml --out out\n";
        if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0 || ::write(fd, holder.data(), holder.size()) < 0)
            ADD_FAILURE() << "cannot hold the lock of " << dir / "out";
        return std::string("pathlab compare PAPER/astar_case2.yaml --runs 1 --time 0.1 --out DIR/out");
    };
    f["runs-fifo"] = [](const fs::path &dir)
    {
        fs::create_directories(dir / "out" / "runs");
        ::mkfifo((dir / "out" / "runs" / "part.jsonl").c_str(), 0644);
        return std::string("pathlab compare PAPER/astar_case2.yaml --runs 1 --time 0.1 --out DIR/out");
    };
    f["merge-fifo"] = [](const fs::path &dir)
    {
        write(dir / "s.yaml", kPoint);
        write(dir / "shard" / "comparison.cfg", replaced(kCfg, "scenes = s.yaml", "scenes = ../s.yaml"));
        fs::create_directories(dir / "shard" / "runs");
        ::mkfifo((dir / "shard" / "runs" / "part.jsonl").c_str(), 0644);
        return std::string("pathlab merge DIR/shard --out DIR/merged");
    };
    auto shardRow = [&f](const std::string &id, std::function<void(const fs::path &)> edit, const std::string &command)
    {
        f[id] = [edit, command](const fs::path &dir)
        {
            write(dir / "s.yaml", kPoint);
            ranQuietly("compare DIR/s.yaml --planners RRTConnect --runs 1 --time 0.1 --no-pictures --out DIR/shard",
                       dir);
            edit(dir);
            return command;
        };
    };
    const std::string mergeShard = "pathlab merge DIR/shard --no-pictures --out DIR/merged";
    shardRow(
        "record-cell-outside", [](const fs::path &dir) { editRecords(dir / "shard", "\"cell\":0", "\"cell\":999999"); },
        mergeShard);
    shardRow(
        "record-unknown-scene",
        [](const fs::path &dir) { editRecords(dir / "shard", "\"scene\":\"p\"", "\"scene\":\"q\""); }, mergeShard);
    shardRow(
        "input-edited-merge", [](const fs::path &dir) { write(dir / "s.yaml", kPoint + "# edited\n"); }, mergeShard);
    shardRow(
        "input-edited-resume", [](const fs::path &dir) { write(dir / "s.yaml", kPoint + "# edited\n"); },
        "pathlab compare DIR/s.yaml --planners RRTConnect --runs 1 --time 0.1 --no-pictures --resume --out "
        "DIR/shard");
    sceneRow("scene-tiny-motion-resolution", [] { return kPoint + "planning: {motion_resolution: 1e-300}\n"; });
    urdfRow("urdf-equal-limits", [] { return replaced(kUrdf, "lower=\"-1\"", "lower=\"1\""); });
    urdfRow("urdf-zero-velocity", [] { return replaced(kUrdf, "velocity=\"1\"", "velocity=\"0\""); });
    f["urdf-no-actuated-joints-tool"] = [](const fs::path &dir)
    {
        write(dir / "r.urdf", "<robot name=\"r\">\n  <link name=\"tcp\"/>\n</robot>\n");
        write(dir / "s.yaml", replaced(replaced(kArmScene, "{joints: [0]}", "{tool: {position: [0, 0, 0]}}"),
                                       "{joints: [0.5]}", "{tool: {position: [10, 0, 0]}}"));
        return std::string("pathlab check DIR/s.yaml");
    };
    f["cli-compare-out-is-a-file"] = [](const fs::path &dir)
    {
        write(dir / "taken", "a file\n");
        return std::string("pathlab compare PAPER/astar_case2.yaml --runs 1 --time 0.1 --out DIR/taken");
    };
    commandRow("cli-compare-out-is-a-device", "pathlab compare PAPER/astar_case2.yaml --runs 1 --out /dev/null");
    commandRow("cli-compare-out-under-proc", "pathlab compare PAPER/astar_case2.yaml --runs 1 --out /proc/pathlab");
    commandRow("cli-out-empty", "pathlab compare PAPER/astar_case2.yaml --runs 1 --out ''");
    commandRow("cli-shard-three-parts", "pathlab compare PAPER/astar_case2.yaml --shard 1/2/3 --out DIR/out");
    commandRow("cli-shard-signs", "pathlab compare PAPER/astar_case2.yaml --shard +1/+2 --out DIR/out");
    commandRow("cli-shard-negative", "pathlab compare PAPER/astar_case2.yaml --shard -1/2 --out DIR/out");
    commandRow("cli-param-other-planner", "pathlab plan PAPER/astar_case2.yaml --param RRT.range=1");
    commandRow("cli-huge-time", "pathlab plan PAPER/astar_case2.yaml --time 1e17");
    commandRow("cli-demo-nan-time", "pathlab demo PAPER/astar_case2.yaml --time nan");
    // A start in collision: exit 1 from every command (README, exit codes).
    const std::string startInside = replaced(kPoint, "start: {position: [0, 0]}", "start: {position: [50, 50]}");
    sceneRow("start-in-collision-check", [startInside] { return startInside; });
    f["start-in-collision-plan"] = [startInside](const fs::path &dir)
    {
        write(dir / "s.yaml", startInside);
        return std::string("pathlab plan DIR/s.yaml");
    };
    f["start-in-collision-compare"] = [startInside](const fs::path &dir)
    {
        write(dir / "s.yaml", startInside);
        return std::string("pathlab compare DIR/s.yaml --runs 1 --time 0.1 --out DIR/out");
    };
    return f;
}

std::string substituted(std::string text, const fs::path &dir)
{
    for (const auto &[from, to] : std::vector<std::pair<std::string, std::string>>{
             {"FIXTURES", kFixtures}, {"PAPER", kPaper}, {"ROBOT", kRobot}, {"DIR", dir.string()}})
        for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size()))
            text.replace(at, from.size(), to);
    return text;
}

struct Outcome
{
    int exit = -1;
    int signal = 0;
    bool timedOut = false;
    std::string err;
};

std::string slurp(const fs::path &file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

/// Runs @p command ("[VAR=value] pathlab args") in @p dir under a 60 s timeout.
Outcome execute(const std::string &command, const fs::path &dir)
{
    std::string env, args = command;
    if (args.rfind("PATHLAB_PLUGIN_PATH=", 0) == 0)
    {
        env = args.substr(0, args.find(' '));
        args = args.substr(args.find(' ') + 1);
    }
    args = args.substr(std::string("pathlab").size());
    const fs::path err = dir.parent_path() / (dir.filename().string() + ".stderr");
    // timeout(1) reports a hang as 124 and a signal as 128 + n; --kill-after makes a stuck process go away.
    const std::string shell = "cd '" + dir.string() + "' && env -u PATHLAB_PLUGIN_PATH " + env +
                              " timeout --kill-after=5 60 " + PATHLAB_CLI + args + " > /dev/null 2> '" + err.string() +
                              "' < /dev/null";
    const int status = std::system(shell.c_str());
    Outcome out;
    out.err = slurp(err);
    fs::remove(err);
    if (WIFEXITED(status))
    {
        const int code = WEXITSTATUS(status);
        if (code == 124)
            out.timedOut = true;
        else if (code > 128)
            out.signal = code - 128;
        else
            out.exit = code;
    }
    return out;
}

bool runningAsRoot()
{
    return ::geteuid() == 0;
}

class Robustness : public ::testing::Test
{
protected:
    void SetUp() override
    {
        root_ = fs::temp_directory_path() / ("pathlab_robustness_" + std::to_string(::getpid()));
        fs::remove_all(root_);
        fs::create_directories(root_);
    }
    void TearDown() override
    {
        std::error_code ec;
        for (const auto &entry : fs::recursive_directory_iterator(root_, ec))
            fs::permissions(entry.path(), fs::perms::owner_all, fs::perm_options::add, ec);
        fs::remove_all(root_, ec);
    }
    fs::path root_;
};

TEST_F(Robustness, TableAndFixturesMatch)
{
    const auto rows = tableRows();
    ASSERT_GE(rows.size(), 40u) << "docs/robustness.md lists at least 40 kinds of bad input";
    const auto all = fixtures();
    std::set<std::string> ids;
    for (const Row &row : rows)
    {
        EXPECT_TRUE(ids.insert(row.id).second)
            << "docs/robustness.md:" << row.line << ": row '" << row.id << "' appears twice";
        if (row.command.rfind("pathlab ", 0) == 0 || row.command.find(" pathlab ") != std::string::npos)
        {
            EXPECT_TRUE(all.count(row.id)) << "docs/robustness.md:" << row.line << ": row '" << row.id
                                           << "' has no fixture in tests/cli/test_robustness.cpp";
        }
    }
    for (const auto &[id, fixture] : all)
        EXPECT_TRUE(ids.count(id)) << "fixture '" << id << "' has no row in docs/robustness.md";
}

TEST_F(Robustness, EveryCommandLineRowGivesItsErrorWithoutCrashOrHang)
{
    const auto all = fixtures();
    const bool print = std::getenv("PATHLAB_ROBUSTNESS_PRINT") != nullptr;
    std::map<std::string, Row> rows;
    for (const Row &row : tableRows())
        rows[row.id] = row;
    int index = 0;
    for (const auto &[id, fixture] : all)
    {
        SCOPED_TRACE("row " + id);
        const fs::path dir = root_ / std::to_string(index++);
        fs::create_directories(dir);
        const std::string command = fixture(dir);
        const Outcome out = execute(substituted(command, dir), dir);
        ASSERT_FALSE(out.timedOut) << command << ": still running after 60 s";
        ASSERT_EQ(out.signal, 0) << command << ": killed by signal " << out.signal << "\n" << out.err;
        std::string first = out.err.substr(0, out.err.find('\n'));
        if (print)
        {
            std::string shown = first;
            for (const auto &[from, to] : std::vector<std::pair<std::string, std::string>>{
                     {dir.string(), "DIR"}, {kPaper, "PAPER"}, {kFixtures, "FIXTURES"}})
                for (auto at = shown.find(from); at != std::string::npos; at = shown.find(from))
                    shown.replace(at, from.size(), to);
            std::printf("| `%s` | | | `%s` | %d | `%s` |\n", id.c_str(), command.c_str(), out.exit, shown.c_str());
            continue;
        }
        auto it = rows.find(id);
        if (it == rows.end())
            continue;  // reported by TableAndFixturesMatch
        const Row &row = it->second;
        EXPECT_EQ(row.command, command) << "docs/robustness.md:" << row.line << ": the command differs from the test's";
        if (id == "scene-unreadable" && runningAsRoot())
        {
            // root reads a chmod 000 file anyway: the check then only proves there is no crash or hang.
            std::printf("note: scene-unreadable runs as root, permission check not applicable\n");
            continue;
        }
        EXPECT_EQ(std::to_string(out.exit), row.exit)
            << "docs/robustness.md:" << row.line << ": " << command << "\nstderr: " << out.err;
        // "…" in the table stands for text left out (a folder that varies, the list of known planners): the
        // parts around it must appear in this order.
        const std::string expected = substituted(row.message, dir);
        const std::string ellipsis = "\u2026";
        std::size_t from = 0, at = 0;
        bool found = !expected.empty() || out.err.empty();
        for (std::size_t start = 0; found && start <= expected.size();)
        {
            std::size_t cut = expected.find(ellipsis, start);
            const std::string part = expected.substr(start, cut == std::string::npos ? std::string::npos : cut - start);
            if (!part.empty())
            {
                at = out.err.find(part, from);
                found = at != std::string::npos;
                from = found ? at + part.size() : from;
            }
            if (cut == std::string::npos)
                break;
            start = cut + ellipsis.size();
        }
        EXPECT_TRUE(found) << "docs/robustness.md:" << row.line << ": " << command
                           << "\nexpected in stderr: " << expected << "\nstderr: " << out.err;
    }
}

}  // namespace

namespace
{

// Issue 16, item 13: when plots fail, the tables stay and summary.md says what is missing (not only the exit code).
TEST_F(Robustness, IncompleteReportsAreSaidInTheSummary)
{
    // The plots are drawn by pathlab-plot, built with the GUI (-DPATHLAB_BUILD_GUI=ON): without it there are no
    // plots to fail (the sanitizer trees build no GUI).
    if (!fs::exists(fs::path(PATHLAB_CLI).parent_path() / "pathlab-plot"))
        GTEST_SKIP() << "pathlab-plot is not built here (PATHLAB_BUILD_GUI=OFF)";
    const fs::path dir = root_ / "incomplete";
    write(dir / "s.yaml", kPoint);
    write(dir / "out" / "plots", "a file where the plots folder goes\n");
    const Outcome out = execute(
        substituted("pathlab compare DIR/s.yaml --planners RRTConnect --runs 1 --time 0.1 --no-pictures --out DIR/out",
                    dir),
        dir);
    EXPECT_EQ(out.exit, 1) << out.err;
    EXPECT_NE(out.err.find("reports incomplete: plots:"), std::string::npos) << out.err;
    ASSERT_TRUE(fs::exists(dir / "out" / "results.csv"));
    const std::string summary = slurp(dir / "out" / "summary.md");
    EXPECT_NE(summary.find("**Reports incomplete.**"), std::string::npos) << summary;
    EXPECT_NE(summary.find("- plots: "), std::string::npos) << summary;
}

// Issue 16, item 13: a run record that cannot be written in single-job mode names its file and says how to go on,
// as the --jobs path does. A file size limit (ulimit -f, SIGXFSZ ignored) stands in for a full disk.
TEST_F(Robustness, RecordWriteFailureNamesTheFileAndResume)
{
    const fs::path dir = root_ / "full";
    write(dir / "s.yaml", kPoint);
    const fs::path err = root_ / "full.stderr";
    const std::string shell = "cd '" + dir.string() + "' && trap '' XFSZ && ulimit -f 2 && " + PATHLAB_CLI +
                              " compare s.yaml --planners RRTConnect --runs 4 --time 0.1 --no-pictures --out out"
                              " > /dev/null 2> '" +
                              err.string() + "' < /dev/null";
    const int status = std::system(("bash -c \"" + shell + "\"").c_str());
    const std::string text = slurp(err);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << text;
    EXPECT_NE(text.find("out/runs/part-0.jsonl: cannot write run record"), std::string::npos) << text;
    EXPECT_NE(text.find("File too large; the runs finished before are kept in out/runs"), std::string::npos) << text;
    EXPECT_NE(text.find("continue with --resume"), std::string::npos) << text;
}

// Issue 16, item 10: a PNG that cannot be written (a full disk; here a file size limit) is exit 3 naming the file,
// not an internal error, and leaves no half-written PNG under its name.
TEST_F(Robustness, PngWriteFailureNamesTheFile)
{
    const fs::path dir = root_ / "fullpng";
    fs::create_directories(dir);
    const fs::path err = root_ / "fullpng.stderr";
    const std::string shell = "cd '" + dir.string() + "' && trap '' XFSZ && ulimit -f 2 && " + PATHLAB_CLI +
                              " render " + kPaper + "/astar_case2.yaml --out x.png > /dev/null 2> '" + err.string() +
                              "' < /dev/null";
    const int status = std::system(("bash -c \"" + shell + "\"").c_str());
    const std::string text = slurp(err);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 3) << text;
    EXPECT_NE(text.find("x.png"), std::string::npos) << text;
    EXPECT_EQ(text.find("internal error"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
}

}  // namespace
