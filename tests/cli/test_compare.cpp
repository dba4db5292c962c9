// `pathlab compare` and `pathlab merge` end to end: files, Planner Arena database, determinism across jobs and
// shards, resume, comparison files.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <thread>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "pathlab/core/Comparison.h"

namespace fs = std::filesystem;

namespace
{

struct Output
{
    int code = -1;
    std::string text;
};

Output shell(const std::string &command)
{
    Output out;
    FILE *pipe = popen((command + " 2>&1").c_str(), "r");
    std::array<char, 4096> buffer{};
    while (pipe && std::fgets(buffer.data(), buffer.size(), pipe))
        out.text += buffer.data();
    int status = pipe ? pclose(pipe) : -1;
    out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

std::string scene(const std::string &name)
{
    return std::string(PATHLAB_SOURCE_DIR) + "/scenes/paper/" + name + ".yaml";
}

std::string read(const fs::path &file)
{
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<std::vector<std::string>> csv(const fs::path &file)
{
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line))
    {
        std::vector<std::string> row;
        std::stringstream s(line);
        std::string field;
        while (std::getline(s, field, ','))
            row.push_back(field);
        rows.push_back(row);
    }
    return rows;
}

int columnIndex(const std::vector<std::string> &header, const std::string &name)
{
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name)
            return static_cast<int>(i);
    return -1;
}

// scene,planner,run -> path length, for the runs that solved.
std::map<std::string, std::string> lengths(const fs::path &file)
{
    auto rows = csv(file);
    std::map<std::string, std::string> out;
    if (rows.empty())
        return out;
    const int length = columnIndex(rows[0], "joint_path_length_rad");
    const int solved = columnIndex(rows[0], "solved");
    for (std::size_t i = 1; i < rows.size(); ++i)
        out[rows[i][0] + "," + rows[i][1] + "," + rows[i][3]] = rows[i][solved] + ":" + rows[i][length];
    return out;
}

class CompareTest : public ::testing::Test
{
protected:
    void SetUp() override
    {
        dir_ = fs::temp_directory_path() / ("pathlab_compare_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override
    {
        fs::remove_all(dir_);
    }

    Output compare(const std::string &args, const fs::path &out)
    {
        return shell(std::string(PATHLAB_CLI) + " compare " + args + " --no-pictures --out " + out.string());
    }

    fs::path dir_;
};

// RRTConnect and PathLab's Bezier planner are deterministic for a seed when they finish within the time limit.
const std::string kScenes = scene("astar_case2") + " " + scene("bezier_case1");
const std::string kPlanners = "--planners RRTConnect,Bezier --runs 3 --time 5 --seed 7";

}  // namespace

TEST_F(CompareTest, WritesLogsCsvSummaryAndAPlannerArenaDatabase)
{
    const fs::path out = dir_ / "single";
    Output run = compare(kScenes + " " + kPlanners, out);
    ASSERT_EQ(run.code, 0) << run.text;
    // Plain progress lines when stdout is not a terminal.
    EXPECT_NE(run.text.find("run 1/12"), std::string::npos) << run.text;
    EXPECT_NE(run.text.find("run 12/12"), std::string::npos) << run.text;
    for (const char *file : {"astar_case2.log", "bezier_case1.log", "results.csv", "summary.md", "comparison.cfg"})
        EXPECT_TRUE(fs::exists(out / file)) << file;

    auto rows = csv(out / "results.csv");
    ASSERT_EQ(rows.size(), 13u);  // header + 2 scenes x 2 planners x 3 runs
    for (const char *column : {"time_s", "joint_path_length_rad", "tool_path_length_mm", "resampled_smoothness",
                               "min_clearance_mm", "traversal_time_s", "recheck_valid", "collision_checks"})
        EXPECT_GE(columnIndex(rows[0], column), 0) << column;

    // Debian's ompl_benchmark_statistics turns the logs into a Planner Arena database.
    const fs::path db = dir_ / "arena.db";
    Output stats = shell("ompl_benchmark_statistics " + (out / "astar_case2.log").string() + " " +
                         (out / "bezier_case1.log").string() + " -d " + db.string());
    ASSERT_EQ(stats.code, 0) << stats.text;
    Output query = shell("sqlite3 " + db.string() +
                         " \"SELECT e.name, p.name, COUNT(*), SUM(r.solved), MIN(r.traversal_time > 0) FROM runs r "
                         "JOIN plannerConfigs p ON r.plannerid = p.id JOIN experiments e ON r.experimentid = e.id "
                         "GROUP BY e.name, p.name ORDER BY e.name, p.name\"");
    ASSERT_EQ(query.code, 0) << query.text;
    EXPECT_EQ(query.text,
              "astar_case2|Bezier|3|3|1\nastar_case2|RRTConnect|3|3|1\n"
              "bezier_case1|Bezier|3|3|1\nbezier_case1|RRTConnect|3|3|1\n");

    const std::string summary = read(out / "summary.md");
    EXPECT_NE(summary.find("## astar_case2"), std::string::npos);
    EXPECT_NE(summary.find("| RRTConnect | 3/3 |"), std::string::npos) << summary;
    EXPECT_NE(summary.find("Table 4"), std::string::npos);
    EXPECT_NE(summary.find("160.424"), std::string::npos);  // the paper's Bezier case 1 time taken
    EXPECT_NE(summary.find("Do the paper's conclusions hold?"), std::string::npos);
}

TEST_F(CompareTest, JobsDoNotChangeResults)
{
    Output one = compare(kScenes + " " + kPlanners + " --jobs 1", dir_ / "one");
    ASSERT_EQ(one.code, 0) << one.text;
    Output two = compare(kScenes + " " + kPlanners + " --jobs 2", dir_ / "two");
    ASSERT_EQ(two.code, 0) << two.text;
    auto a = lengths(dir_ / "one" / "results.csv");
    auto b = lengths(dir_ / "two" / "results.csv");
    ASSERT_EQ(a.size(), 12u);
    EXPECT_EQ(a, b);
    // Different runs of one planner get different seeds: RRTConnect's three paths are not all the same.
    std::set<std::string> rrt;
    for (const auto &[key, value] : a)
        if (key.rfind("bezier_case1,RRTConnect", 0) == 0)
            rrt.insert(value);
    EXPECT_GT(rrt.size(), 1u);
}

TEST_F(CompareTest, ShardsMergeIntoTheSingleRunsResults)
{
    ASSERT_EQ(compare(kScenes + " " + kPlanners, dir_ / "single").code, 0);
    Output s1 = compare(kScenes + " " + kPlanners + " --shard 1/2", dir_ / "s1");
    ASSERT_EQ(s1.code, 0) << s1.text;
    Output s2 = compare(kScenes + " " + kPlanners + " --shard 2/2", dir_ / "s2");
    ASSERT_EQ(s2.code, 0) << s2.text;
    EXPECT_EQ(csv(dir_ / "s1" / "results.csv").size(), 7u);  // 6 of 12 runs + header
    Output merged = shell(std::string(PATHLAB_CLI) + " merge " + (dir_ / "s1").string() + " " + (dir_ / "s2").string() +
                          " --no-pictures --out " + (dir_ / "merged").string());
    ASSERT_EQ(merged.code, 0) << merged.text;
    EXPECT_EQ(lengths(dir_ / "merged" / "results.csv"), lengths(dir_ / "single" / "results.csv"));
    for (const char *file : {"astar_case2.log", "bezier_case1.log", "summary.md"})
        EXPECT_TRUE(fs::exists(dir_ / "merged" / file)) << file;
}

TEST_F(CompareTest, ResumeSkipsFinishedRunsAndReuseIsRefused)
{
    const fs::path out = dir_ / "resume";
    ASSERT_EQ(compare(kScenes + " " + kPlanners + " --shard 1/2", out).code, 0);
    // The same folder again without --resume: refused, nothing overwritten.
    Output again = compare(kScenes + " " + kPlanners, out);
    EXPECT_EQ(again.code, 3) << again.text;
    EXPECT_NE(again.text.find("--resume"), std::string::npos) << again.text;
    // With --resume the other half runs and the finished half is not redone.
    Output resumed = compare(kScenes + " " + kPlanners + " --resume", out);
    ASSERT_EQ(resumed.code, 0) << resumed.text;
    EXPECT_NE(resumed.text.find("6 already done"), std::string::npos) << resumed.text;
    EXPECT_NE(resumed.text.find("run 7/12"), std::string::npos) << resumed.text;
    EXPECT_EQ(resumed.text.find("run 6/12"), std::string::npos) << resumed.text;
    EXPECT_EQ(csv(out / "results.csv").size(), 13u);
    // A different comparison in the same folder is refused even with --resume.
    Output other = compare(kScenes + " --planners RRT --runs 3 --time 5 --seed 7 --resume", out);
    EXPECT_EQ(other.code, 3) << other.text;
}

TEST_F(CompareTest, ComparisonFileConfiguresSeveralVariantsOfOnePlanner)
{
    const fs::path cfg = dir_ / "variants.cfg";
    std::ofstream(cfg) << "# two RRTConnect configurations and a bad one below is not included\n"
                       << "[benchmark]\ntime_limit = 5\nruns = 2\nseed = 3\nscenes = " << scene("astar_case2")
                       << "\n[planner]\nRRTConnect =\nRRTConnect_short = RRTConnect range=0.05\n";
    const fs::path out = dir_ / "cfg";
    Output run =
        shell(std::string(PATHLAB_CLI) + " compare --config " + cfg.string() + " --no-pictures --out " + out.string());
    ASSERT_EQ(run.code, 0) << run.text;
    const std::string log = read(out / "astar_case2.log");
    EXPECT_NE(log.find("RRTConnect_short\n"), std::string::npos) << log.substr(0, 2000);
    EXPECT_NE(log.find("range = 0.05"), std::string::npos);
    EXPECT_EQ(csv(out / "results.csv").size(), 5u);

    std::ofstream(dir_ / "bad.cfg") << "[benchmark]\nruns = many\n";
    Output bad = shell(std::string(PATHLAB_CLI) + " compare --config " + (dir_ / "bad.cfg").string() + " --out " +
                       (dir_ / "bad").string());
    EXPECT_EQ(bad.code, 3);
    EXPECT_NE(bad.text.find("bad.cfg:2"), std::string::npos) << bad.text;
    EXPECT_NE(bad.text.find("benchmark.runs"), std::string::npos) << bad.text;
}

TEST_F(CompareTest, UnknownPlannerOrParameterFailsBeforeAnyRun)
{
    Output planner = compare(scene("astar_case2") + " --planners RRTConnect,Nope --runs 1", dir_ / "a");
    EXPECT_EQ(planner.code, 3);
    EXPECT_NE(planner.text.find("unknown planner 'Nope'"), std::string::npos) << planner.text;
    Output param =
        compare(scene("astar_case2") + " --planners RRTConnect --runs 1 --param RRTConnect.nope=1", dir_ / "b");
    EXPECT_EQ(param.code, 3);
    EXPECT_NE(param.text.find("no parameter 'nope'"), std::string::npos) << param.text;
    EXPECT_EQ(param.text.find("run 1/"), std::string::npos);
}

TEST_F(CompareTest, ShowsAProgressBarOnATerminal)
{
    // util-linux `script` gives the command a pseudo-terminal, as an interactive user has.
    const fs::path out = dir_ / "tty";
    Output run = shell("script -qec \"" + std::string(PATHLAB_CLI) + " compare " + scene("astar_case2") +
                       " --planners RRTConnect --runs 3 --no-pictures --out " + out.string() + "\" /dev/null");
    ASSERT_EQ(run.code, 0) << run.text;
    EXPECT_NE(run.text.find("\r["), std::string::npos) << run.text;
    EXPECT_NE(run.text.find("3/3 runs"), std::string::npos) << run.text;
    EXPECT_NE(run.text.find("ETA"), std::string::npos) << run.text;
    EXPECT_EQ(run.text.find("run 1/3"), std::string::npos) << run.text;  // no plain lines on a terminal
}

TEST_F(CompareTest, ReportQuotesWhyThePapersOwnCurveFails)
{
    // The paper's case 1 curve passes through obstacle 1 with the gripper (see the scene's header): the report
    // and the OMPL log carry the planner's own account, interval and link included.
    const fs::path out = dir_ / "paper-curve";
    Output run = compare(scene("bezier_case1") + " --planners BezierPaper --runs 1", out);
    ASSERT_EQ(run.code, 0) << run.text;
    const std::string summary = read(out / "summary.md");
    EXPECT_NE(summary.find("0 of 1 (case 1: the paper's curve is not a valid path: collision for lambda in ["),
              std::string::npos)
        << summary;
    EXPECT_NE(summary.find("hits obstacle 'obstacle1')). The curve is deterministic"), std::string::npos) << summary;
    EXPECT_NE(read(out / "bezier_case1.log").find("failure STRING"), std::string::npos);
    // The PlannerStatus rule (plugins/README.md): a colliding paper curve is ABORT, worded with the planner's
    // outcome in results.csv and named "Abort" in the log's status enum (OMPL 1.5.2 writes "Unknown status").
    EXPECT_NE(read(out / "results.csv").find(",Abort: paper curve collides,0,"), std::string::npos)
        << read(out / "results.csv");
    const std::string log = read(out / "bezier_case1.log");
    EXPECT_NE(log.find("|Exact solution|Crash|Abort\n"), std::string::npos) << log;
    EXPECT_NE(log.find("outcome STRING"), std::string::npos);
    EXPECT_NE(log.find("paper curve collides"), std::string::npos);
}

// ---- killed part-way (issue 6): SIGINT and SIGKILL, then --resume

namespace
{

std::size_t completeLines(const fs::path &runs)
{
    std::size_t n = 0;
    std::error_code ec;
    for (const auto &e : fs::directory_iterator(runs, ec))
    {
        const std::string text = read(e.path());
        n += static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    }
    return n;
}

/// The fields of a record that do not depend on timing: which cell, its seed, and for RRTConnect (which
/// stops at its first solution) the path itself.
std::map<std::size_t, std::string> deterministic(const std::vector<pathlab::core::RunRecord> &records)
{
    std::map<std::size_t, std::string> out;
    for (const auto &r : records)
    {
        std::ostringstream s;
        s << r.scene << "|" << r.label << "|" << r.run << "|" << r.seed;
        if (r.label == "RRTConnect")
            for (const auto &q : r.jointPath)
                for (double x : q)
                    s << " " << x;
        out[r.cell] = s.str();
    }
    return out;
}

}  // namespace

class CompareKillTest : public CompareTest, public ::testing::WithParamInterface<int>
{
};

TEST_P(CompareKillTest, KilledComparisonKeepsFinishedRunsAndResumeCompletesIt)
{
    const int signal = GetParam();
    // 20 runs; RRTstar uses its whole 0.05 s, so the comparison lasts long enough to be killed part-way.
    const std::vector<std::string> args = {
        scene("astar_case2"), "--planners", "RRTConnect,RRTstar", "--runs", "10", "--time", "0.05", "--seed", "11",
        "--no-pictures"};
    ASSERT_EQ(compare(args[0] + " --planners RRTConnect,RRTstar --runs 10 --time 0.05 --seed 11", dir_ / "whole").code,
              0);
    const auto reference = deterministic(pathlab::core::readRunRecords(dir_ / "whole"));
    ASSERT_EQ(reference.size(), 20u);

    const fs::path out = dir_ / "killed";
    std::vector<std::string> argv = {PATHLAB_CLI, "compare"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"--out", out.string()});
    std::vector<char *> cargv;
    for (auto &a : argv)
        cargv.push_back(a.data());
    cargv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    pid_t child = 0;
    ASSERT_EQ(posix_spawn(&child, PATHLAB_CLI, &actions, nullptr, cargv.data(), ::environ), 0);
    posix_spawn_file_actions_destroy(&actions);
    // Kill it once a few runs are on disk, long before all 20 are.
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (completeLines(out / "runs") < 4 && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    ::kill(child, signal);
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status)) << "the comparison finished before it could be killed";

    // Every finished run is on disk in a readable file.
    const auto kept = pathlab::core::readRunRecords(out);
    ASSERT_GE(kept.size(), 4u);
    ASSERT_LT(kept.size(), 20u) << "killed too late to prove anything";
    for (const auto &[cell, fields] : deterministic(kept))
        EXPECT_EQ(fields, reference.at(cell)) << "cell " << cell;
    // As if the kill had come in the middle of a write: a partial last line.
    const fs::path part = out / "runs" / "part-0.jsonl";
    ASSERT_TRUE(fs::exists(part));
    std::ofstream(part, std::ios::app) << "{\"cell\":19,\"scene\":\"astar_ca";
    EXPECT_EQ(pathlab::core::readRunRecords(out).size(), kept.size()) << "the partial line was not tolerated";

    std::string resumeArgs;
    for (const auto &a : args)
        resumeArgs += a + " ";
    Output resumed = shell(std::string(PATHLAB_CLI) + " compare " + resumeArgs + "--resume --out " + out.string());
    ASSERT_EQ(resumed.code, 0) << resumed.text;
    EXPECT_NE(resumed.text.find(std::to_string(kept.size()) + " already done"), std::string::npos) << resumed.text;
    EXPECT_NE(resumed.text.find("dropping an incomplete last record"), std::string::npos) << resumed.text;
    // Not redone: exactly the missing runs were added, one line each, and nothing is lost or doubled.
    EXPECT_EQ(completeLines(out / "runs"), 20u);
    const std::string partText = read(part);
    EXPECT_EQ(partText.back(), '\n');
    const auto all = pathlab::core::readRunRecords(out);
    EXPECT_EQ(deterministic(all), reference);
    EXPECT_EQ(csv(out / "results.csv").size(), 21u);
}

INSTANTIATE_TEST_SUITE_P(Signals, CompareKillTest, ::testing::Values(SIGINT, SIGKILL),
                         [](const ::testing::TestParamInfo<int> &info)
                         { return std::string(info.param == SIGINT ? "SIGINT" : "SIGKILL"); });
