// Where a comparison ran (RunEnvironment.h): the installed OMPL's version when the compiled-in string is blank,
// PathLab's version and the machine, for the logs' header lines.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "pathlab/core/RunEnvironment.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
using namespace pathlab::core;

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
    const int status = pipe ? pclose(pipe) : -1;
    out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

std::string configNumbers()
{
    return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
           std::to_string(OMPL_PATCH_VERSION);
}

}  // namespace

TEST(OmplVersion, ResolvesInOrderCompiledInPackagePkgConfigNumbers)
{
    int pkgConfigCalls = 0;
    const auto pkgConfig = [&pkgConfigCalls]
    {
        ++pkgConfigCalls;
        return std::string("1.5.2\n");
    };
    EXPECT_EQ(resolveOmplVersion("1.6.0", "1.5.2", pkgConfig, "1.5.2").version, "1.6.0");
    EXPECT_EQ(resolveOmplVersion("1.6.0", "", pkgConfig, "").source, "ompl/config.h OMPL_VERSION");
    const OmplVersionInfo package = resolveOmplVersion("", " 1.5.1 ", pkgConfig, "1.5.0");
    EXPECT_EQ(package.version, "1.5.1");
    EXPECT_EQ(package.source, "OMPL's CMake package");
    EXPECT_EQ(pkgConfigCalls, 0) << "pkg-config runs only when needed";
    const OmplVersionInfo pc = resolveOmplVersion("  ", "", pkgConfig, "1.5.0");
    EXPECT_EQ(pc.version, "1.5.2");
    EXPECT_EQ(pc.source, "pkg-config");
    EXPECT_EQ(pkgConfigCalls, 1);
    const OmplVersionInfo numbers = resolveOmplVersion(
        "", "", [] { return std::string(); }, "1.5.0");
    EXPECT_EQ(numbers.version, "1.5.0");
    EXPECT_EQ(numbers.source, "ompl/config.h numbers");
    EXPECT_EQ(resolveOmplVersion("", "", nullptr, "1.4.2").version, "1.4.2");
}

TEST(OmplVersion, InstalledVersionAgreesWithPkgConfigAndConfigHeader)
{
    const OmplVersionInfo &v = omplVersion();
    EXPECT_FALSE(v.version.empty());
    EXPECT_EQ(v.version, configNumbers()) << "read from " << v.source;
    if (std::string(OMPL_VERSION).empty())  // Debian's: the version must come from the CMake package
    {
        EXPECT_EQ(v.source, "OMPL's CMake package");
    }
    const std::string pc = pkgConfigModversion("ompl");
    if (!pc.empty())
    {
        EXPECT_EQ(pc, v.version);
    }
    EXPECT_EQ(pkgConfigModversion("no-such-package-pathlab"), "");
    EXPECT_EQ(pkgConfigModversion("ompl; echo injected"), "") << "not a package name: never reaches the shell";
}

TEST(MachineInfo, ParsesProcFiles)
{
    const std::string cpuinfo =
        "processor\t: 0\nvendor_id\t: GenuineIntel\nmodel name\t: Intel(R) Xeon(R) CPU @ 2.20GHz\n\n"
        "processor\t: 1\nvendor_id\t: GenuineIntel\nmodel name\t: Intel(R) Xeon(R) CPU @ 2.20GHz\n";
    const std::string meminfo = "MemTotal:       24684544 kB\nMemFree:        20000000 kB\n";
    const MachineInfo m = parseMachineInfo(cpuinfo, meminfo);
    EXPECT_EQ(m.cpuModel, "Intel(R) Xeon(R) CPU @ 2.20GHz");
    EXPECT_EQ(m.logicalCores, 2u);
    EXPECT_DOUBLE_EQ(m.memoryMiB, 24684544.0 / 1024.0);

    // A Raspberry Pi's cpuinfo names no "model name" per processor but a "Hardware" line.
    const MachineInfo arm =
        parseMachineInfo("processor\t: 0\nprocessor\t: 1\nprocessor\t: 2\nHardware\t: BCM2835\n", "");
    EXPECT_EQ(arm.cpuModel, "BCM2835");
    EXPECT_EQ(arm.logicalCores, 3u);
    EXPECT_EQ(arm.memoryMiB, 0.0);
    EXPECT_EQ(parseMachineInfo("", "").cpuModel, "unknown CPU");
}

TEST(MachineInfo, ThisMachine)
{
    const MachineInfo m = machineInfo();
    EXPECT_GE(m.logicalCores, 1u);
    EXPECT_GT(m.memoryMiB, 64.0);
    EXPECT_FALSE(m.hostname.empty());
    EXPECT_EQ(m.kernel.rfind("Linux ", 0), 0u) << m.kernel;
}

TEST(LogHeader, LinesAndExperimentProperties)
{
    const std::vector<std::string> lines = logHeaderLines();
    ASSERT_EQ(lines.size(), 3u);
    EXPECT_EQ(lines[0], "OMPL version " + configNumbers());
    EXPECT_EQ(lines[1], "PathLab version " + pathlabVersion());
    EXPECT_EQ(pathlabVersion(), "0.1.0");  // CMakeLists.txt's project(VERSION)
    EXPECT_NE(lines[2].find(" logical cores, "), std::string::npos) << lines[2];
    EXPECT_NE(lines[2].find(" GiB memory"), std::string::npos) << lines[2];
    std::map<std::string, std::string> properties;
    for (const ExperimentProperty &p : experimentProperties())
    {
        EXPECT_EQ(p.name.find(' '), std::string::npos) << p.name;
        properties[p.name + " " + p.type] = p.value;
    }
    EXPECT_EQ(properties["pathlab_version STRING"], pathlabVersion());
    EXPECT_EQ(properties["ompl_version STRING"], configNumbers());
    EXPECT_EQ(properties["logical_cores INTEGER"], std::to_string(machineInfo().logicalCores));
}

TEST(LogHeader, FillsOnlyABlankVersionLine)
{
    const std::string v = omplVersion().version;
    EXPECT_EQ(withOmplVersionLine("OMPL version \nExperiment x\n"), "OMPL version " + v + "\nExperiment x\n");
    EXPECT_EQ(withOmplVersionLine("OMPL version"), "OMPL version " + v);
    EXPECT_EQ(withOmplVersionLine("OMPL version 1.4.0\nExperiment x\n"), "OMPL version 1.4.0\nExperiment x\n");
    EXPECT_EQ(withOmplVersionLine("Experiment x\nOMPL version \n"), "Experiment x\nOMPL version \n");
    EXPECT_EQ(withOmplVersionLine(""), "");
}

// End to end: a log written by OMPL's own Benchmark, with PathLab's experiment properties, its version line filled
// in, gives Planner Arena's database the version (instead of "OMPL version") and the machine columns.
TEST(LogHeader, OmplBenchmarkStatisticsReadsTheVersionAndProperties)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    ompl::geometric::SimpleSetup setup(space);
    setup.setStateValidityChecker([](const ob::State *) { return true; });
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    setup.setStartAndGoalStates(start, goal);
    ompl::tools::Benchmark benchmark(setup, "version_check");
    benchmark.addPlanner(std::make_shared<ompl::geometric::RRTConnect>(setup.getSpaceInformation()));
    for (const ExperimentProperty &p : experimentProperties())
        benchmark.addExperimentParameter(p.name, p.type, p.value);
    benchmark.benchmark(ompl::tools::Benchmark::Request(0.5, 1024, 1, 0.05, false, false, false));
    std::ostringstream written;
    ASSERT_TRUE(benchmark.saveResultsToStream(written));
    const std::string log = withOmplVersionLine(written.str());
    EXPECT_EQ(log.rfind("OMPL version " + omplVersion().version + "\n", 0), 0u) << log.substr(0, 80);

    const fs::path dir = fs::temp_directory_path() / ("pathlab_run_environment_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "version_check.log") << log;
    const Output stats =
        shell("ompl_benchmark_statistics " + (dir / "version_check.log").string() + " -d " + (dir / "db").string());
    ASSERT_EQ(stats.code, 0) << stats.text;
    const Output query = shell("sqlite3 " + (dir / "db").string() +
                               " \"SELECT version, pathlab_version, logical_cores FROM experiments\"");
    ASSERT_EQ(query.code, 0) << query.text;
    EXPECT_EQ(query.text, "OMPL " + omplVersion().version + "|" + pathlabVersion() + "|" +
                              std::to_string(machineInfo().logicalCores) + "\n");
    fs::remove_all(dir);
}
