// Planning time of PathLab's planners on the paper's scenes, inside PathLab (FCL collision checks, the scene's
// motion validator, the settings configurePlanner() gives), beside OMPL's RRTConnect in the same run: the
// figures issue 3's speed targets name. One iteration is one solve() of a set-up planner, after clear().
//
//   build/bin/bench_plan --benchmark_min_time=0.5
//   build/bin/bench_plan --benchmark_filter='astar_case1/'
//   build/bin/bench_plan --param=Bezier.certify=0     (a planner parameter, for A/B runs; repeatable)
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "pathlab/core/Planning.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/core/PlannerRegistry.h"
#include "PaperProblems.h"
#include "pathlab/core/Problem.h"

namespace
{

namespace ob = ompl::base;

/// --param=PLANNER.NAME=VALUE options, by planner.
std::map<std::string, std::vector<std::pair<std::string, std::string>>> &plannerParams()
{
    static std::map<std::string, std::vector<std::pair<std::string, std::string>>> params;
    return params;
}

void configure(const pathlab::core::PlanningProblem &p, ob::Planner &planner, const std::string &name)
{
    pathlab::core::configurePlanner(p, planner);
    if (auto it = plannerParams().find(name); it != plannerParams().end())
        pathlab::core::applyPlannerParams(planner, it->second);
}
using pathlab::core::PlannerRegistry;
using pathlab::core::PlanningProblem;

void BM_Plan(benchmark::State &state, const std::string &scene, const std::string &plannerName)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const PlanningProblem &p = pathlab::bench::paperProblem(scene);
    ompl::geometric::SimpleSetupPtr setup = p.makeSetup();
    ob::PlannerPtr planner = PlannerRegistry::global().allocate(plannerName, p.spaceInformation());
    configure(p, *planner, plannerName);
    setup->setPlanner(planner);
    setup->setup();
    std::size_t solved = 0;
    std::uint64_t checks = 0;
    std::vector<double> seconds;  // per solve: the targets are medians
    // Bezier's own account of where its time goes (s per solve, summed over the iterations).
    double shaping = 0.0, search = 0.0, fit = 0.0, fine = 0.0, iterations = 0.0, states = 0.0, method = 0.0;
    const auto *bezier = dynamic_cast<const pathlab::planners::Bezier *>(planner.get());
    const auto *astar = dynamic_cast<const pathlab::planners::AStar *>(planner.get());
    double expansions = 0.0;
    for (auto _ : state)
    {
        setup->clear();  // the planner's and the problem definition's previous solution
        p.validityChecker()->resetCheckCount();
        const auto begin = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = setup->solve(ob::timedPlannerTerminationCondition(1.0));
        seconds.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
        checks += p.validityChecker()->checkCount();
        solved += status == ob::PlannerStatus::EXACT_SOLUTION ? 1 : 0;
        if (astar)
            expansions += static_cast<double>(astar->getExpansionCount());
        if (bezier)
        {
            const pathlab::planners::BezierStats &st = bezier->lastStats();
            shaping += st.shapingSeconds;
            search += st.searchSeconds;
            fit += st.fitSeconds;
            fine += static_cast<double>(st.fineChecks);
            iterations += st.shapingIterations;
            states += static_cast<double>(st.states);
            method += static_cast<double>(st.method);
        }
    }
    const auto n = static_cast<double>(state.iterations());
    state.counters["solved"] = static_cast<double>(solved) / n;
    std::nth_element(seconds.begin(), seconds.begin() + static_cast<std::ptrdiff_t>(seconds.size() / 2), seconds.end());
    state.counters["median_ms"] = 1e3 * seconds[seconds.size() / 2];
    state.counters["checks"] = static_cast<double>(checks) / n;
    if (astar)
        state.counters["expansions"] = expansions / n;
    if (bezier)
    {
        state.counters["fine_checks"] = fine / n;
        state.counters["shape_iters"] = iterations / n;
        state.counters["states"] = states / n;
        state.counters["method"] = method / n;
        state.counters["shape_ms"] = 1e3 * shaping / n;
        state.counters["search_ms"] = 1e3 * search / n;
        state.counters["fit_ms"] = 1e3 * fit / n;
    }
}

/// As `pathlab compare` runs a cell: a new planner every run, configured and set up, then one solve. The
/// time is the solve's alone (what OMPL's Benchmark reports); set-up is timed apart.
void BM_PlanFresh(benchmark::State &state, const std::string &scene, const std::string &plannerName)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const PlanningProblem &p = pathlab::bench::paperProblem(scene);
    std::vector<double> solveSeconds, setupSeconds;
    for (auto _ : state)
    {
        const auto t0 = std::chrono::steady_clock::now();
        ompl::geometric::SimpleSetupPtr setup = p.makeSetup();
        ob::PlannerPtr planner = PlannerRegistry::global().allocate(plannerName, p.spaceInformation());
        configure(p, *planner, plannerName);
        setup->setPlanner(planner);
        setup->setup();
        const auto t1 = std::chrono::steady_clock::now();
        benchmark::DoNotOptimize(setup->solve(ob::timedPlannerTerminationCondition(1.0)));
        const auto t2 = std::chrono::steady_clock::now();
        setupSeconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        solveSeconds.push_back(std::chrono::duration<double>(t2 - t1).count());
    }
    auto median = [](std::vector<double> v)
    {
        std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
        return v[v.size() / 2];
    };
    state.counters["median_ms"] = 1e3 * median(solveSeconds);
    state.counters["setup_ms"] = 1e3 * median(setupSeconds);
}

void registerAll()
{
    const char *scenes[] = {"astar_case1",  "astar_case2",     "astar_case3",     "bezier_case1",   "bezier_case2",
                            "bezier_case3", "astar_case1_arm", "astar_case2_arm", "astar_case3_arm"};
    for (const char *scene : scenes)
        for (const char *planner : {"AStar", "Bezier", "RRTConnect"})
            benchmark::RegisterBenchmark((std::string(scene) + "/" + planner).c_str(), BM_Plan, std::string(scene),
                                         std::string(planner))
                ->Unit(benchmark::kMillisecond);
    for (const char *scene : scenes)
        for (const char *planner : {"AStar", "Bezier", "RRTConnect"})
            benchmark::RegisterBenchmark((std::string("fresh/") + scene + "/" + planner).c_str(), BM_PlanFresh,
                                         std::string(scene), std::string(planner))
                ->Unit(benchmark::kMillisecond);
}

}  // namespace

int main(int argc, char **argv)
{
    // Our options first; the rest goes to Google Benchmark.
    int kept = 1;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const std::string prefix = "--param=";
        if (arg.rfind(prefix, 0) != 0)
        {
            argv[kept++] = argv[i];
            continue;
        }
        const std::string spec = arg.substr(prefix.size());
        const std::size_t dot = spec.find('.'), eq = spec.find('=');
        if (dot == std::string::npos || eq == std::string::npos || eq < dot)
        {
            std::fprintf(stderr, "bench_plan: %s: expected --param=PLANNER.NAME=VALUE\n", arg.c_str());
            return 1;
        }
        plannerParams()[spec.substr(0, dot)].emplace_back(spec.substr(dot + 1, eq - dot - 1), spec.substr(eq + 1));
    }
    argc = kept;
    registerAll();
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
