// AStar and WorkspaceAStar on PathLab's paper scenes (planar point robot and the 5-DOF Lab-Volt 5250), beside
// OMPL's RRTConnect, through the same set-up as `pathlab plan` (PlanningProblem, configurePlanner, FCL
// validity, DiscreteMotionValidator at PathLab's motion resolution) and the same independent re-check at 10x
// that resolution (recheckPath).
//
//   bench_astar_arm [--runs N] [--time S] [--planners AStar,WorkspaceAStar,RRTConnect]
//                   [--param PLANNER.NAME=VALUE]... [--recheck N] [--verbose] [scene.yaml ...]
//
// Without scenes it runs scenes/paper/*.yaml. --recheck N re-checks at N times the resolution (default 10, as
// PathLab does; other values test robustness beyond the samples PathLab's re-check takes). Per scene and planner it prints the median thread CPU time and
// wall time of solve() (over all runs; a run that times out counts with its full time), the share of runs that
// solved exactly, the share of solved runs whose path passed the re-check, and the median joint path length
// (rad; point robots: scene units) and validity checks. The machine is shared, so CPU time is the figure to
// compare; wall time is printed beside it. Not a Google Benchmark program: each run is one plan from scratch
// (new planner), as `pathlab compare` does it; OMPL is seeded once at start-up.

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <time.h>

#include <CLI/CLI.hpp>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/Planning.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Problem.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/WorkspaceAStar.h"

#include "BenchCli.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace core = pathlab::core;

namespace
{

double threadCpuSeconds()
{
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct Run
{
    bool solved{false};
    bool recheck{false};
    double cpu{0.0};
    double wall{0.0};
    double length{0.0};
    double checks{0.0};
    double expansions{0.0};
    std::string message;
};

Run runOnce(const core::PlanningProblem &problem, const std::string &plannerName,
            const std::vector<std::pair<std::string, std::string>> &params, double timeLimit, int recheck)
{
    og::SimpleSetupPtr setup = problem.makeSetup();
    ob::PlannerPtr planner = core::PlannerRegistry::global().allocate(plannerName, problem.spaceInformation());
    core::configurePlanner(problem, *planner);
    core::applyPlannerParams(*planner, params);
    setup->setPlanner(planner);
    setup->setup();
    problem.validityChecker()->resetCheckCount();
    Run r;
    const double cpu0 = threadCpuSeconds();
    const auto wall0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = setup->solve(ob::timedPlannerTerminationCondition(timeLimit));
    r.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    r.cpu = threadCpuSeconds() - cpu0;
    r.checks = static_cast<double>(problem.validityChecker()->checkCount());
    if (const auto *a = dynamic_cast<const pathlab::planners::AStar *>(planner.get()))
        r.expansions = static_cast<double>(a->getExpansionCount());
    if (const auto *w = dynamic_cast<const pathlab::planners::WorkspaceAStar *>(planner.get()))
        r.expansions = static_cast<double>(w->getExpansionCount());
    r.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    if (!r.solved)
    {
        r.message = status.asString();
        return r;
    }
    og::PathGeometric &path = setup->getSolutionPath();
    r.length = problem.pointRobot() ? problem.toSceneLength(path.length()) : path.length();
    const unsigned int dof = problem.spaceInformation()->getStateDimension();
    std::vector<std::vector<double>> joints;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const double *v = path.getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
        joints.emplace_back(v, v + dof);
    }
    r.message = core::recheckPath(problem, joints, recheck);
    r.recheck = r.message.empty();
    return r;
}

using pathlab::bench::numberIn;

int run(int argc, char **argv)
{
    int runs = 5;
    int recheck = 10;
    double timeLimit = 5.0;
    bool verbose = false;
    std::vector<std::string> planners{"AStar", "WorkspaceAStar", "RRTConnect"};
    std::vector<std::string> paramTexts;
    std::map<std::string, std::vector<std::pair<std::string, std::string>>> params;
    std::vector<std::filesystem::path> scenes;
    CLI::App app{"AStar, WorkspaceAStar and OMPL's planners on PathLab's scenes, with an independent re-check"};
    app.add_option("--runs", runs, "Plans per scene and planner")->capture_default_str()->check(numberIn(1, 1e6));
    app.add_option("--time", timeLimit, "Time limit per plan in seconds")
        ->capture_default_str()
        ->check(numberIn(1e-6, 3600));
    app.add_option("--planners", planners, "Planners to run")
        ->delimiter(',')
        ->allow_extra_args(false)
        ->capture_default_str();
    app.add_option("--param", paramTexts, "A planner parameter PLANNER.NAME=VALUE (repeatable)")
        ->allow_extra_args(false);
    app.add_option("--recheck", recheck, "Re-check paths at this many times PathLab's motion resolution")
        ->capture_default_str()
        ->check(numberIn(1, 1000));
    app.add_flag("--verbose", verbose, "Print every run and OMPL's informational messages");
    app.add_option("scenes", scenes, "Scene files (default: scenes/paper/*.yaml)");
    try
    {
        app.parse(argc, argv);
        for (const std::string &p : paramTexts)
        {
            const std::size_t dot = p.find('.');
            const std::size_t eq = p.find('=');
            if (dot == std::string::npos || eq == std::string::npos || eq < dot)
                throw CLI::ValidationError("--param", "wants PLANNER.NAME=VALUE, got '" + p + "'");
            params[p.substr(0, dot)].emplace_back(p.substr(dot + 1, eq - dot - 1), p.substr(eq + 1));
        }
    }
    catch (const CLI::ParseError &e)
    {
        return app.exit(e);
    }
    if (scenes.empty())
    {
        for (const auto &e :
             std::filesystem::directory_iterator(std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes" / "paper"))
            if (e.path().extension() == ".yaml")
                scenes.push_back(e.path());
        std::sort(scenes.begin(), scenes.end());
    }
    ompl::msg::setLogLevel(verbose ? ompl::msg::LOG_INFO : ompl::msg::LOG_ERROR);
    // OMPL's seed takes effect only before the first random number: once, here. Runs differ (RRTConnect), and
    // the sequence is the same from one invocation of this program to the next.
    ompl::RNG::setSeed(1);

    std::printf("%-18s %-15s %6s %7s %10s %10s %10s %9s %10s\n", "scene", "planner", "solved", "recheck", "cpu_med_s",
                "wall_med_s", "length_med", "checks", "expansions");
    for (const auto &file : scenes)
    {
        const core::PlanningProblem problem = core::PlanningProblem::load(file);
        for (const std::string &planner : planners)
        {
            std::vector<double> cpu, wall, length, checks, expansions;
            int solved = 0;
            int valid = 0;
            std::string firstFailure;
            for (int r = 0; r < runs; ++r)
            {
                const Run run = runOnce(problem, planner, params[planner], timeLimit, recheck);
                cpu.push_back(run.cpu);
                wall.push_back(run.wall);
                checks.push_back(run.checks);
                expansions.push_back(run.expansions);
                if (run.solved)
                {
                    ++solved;
                    length.push_back(run.length);
                    if (run.recheck)
                        ++valid;
                }
                if ((!run.solved || !run.recheck) && firstFailure.empty())
                    firstFailure = run.message;
                if (verbose)
                    std::printf("  run %d: %s cpu %.6f wall %.6f length %.4f %s\n", r, run.solved ? "solved" : "failed",
                                run.cpu, run.wall, run.length, run.message.c_str());
            }
            std::printf("%-18s %-15s %3d/%-2d %3d/%-3d %10.4f %10.4f %10.4f %9.0f %10.0f%s%s\n",
                        file.stem().string().c_str(), planner.c_str(), solved, runs, valid, solved, median(cpu),
                        median(wall), median(length), median(checks), median(expansions),
                        firstFailure.empty() ? "" : "  first failure: ", firstFailure.c_str());
            std::fflush(stdout);
        }
    }
    return 0;
}

}  // namespace

int main(int argc, char **argv)
{
    // A scene that does not load, or a planner or parameter PathLab does not know, ends the run with its
    // message (file, line, field), not with std::terminate.
    try
    {
        return run(argc, argv);
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "bench_astar_arm: %s\n", e.what());
        return 1;
    }
}
