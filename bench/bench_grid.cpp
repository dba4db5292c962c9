// AStar on grids as an OMPL user meets it (issue 18): through SimpleSetup, with the OccupancyGrid helper's exact
// validator, in lattice mode (any_angle 0; the resolution the grid implies), against a plain binary-heap A*
// (bench/ReferenceAStar.h) on the same queries in the same run. Maps: 512² mazes (corridors 1 and 4 wide) and a
// random map (25 % blocked) generated deterministically (tests/planners/GridMaps.h), and Moving AI's arena map with
// its 130 queries (tests/data/movingai/).
//
//   bench_grid --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// One iteration solves every query of a map. BM_SetUp_* time a one-step query: what a solve costs besides its
// search, with a SimpleSetup reused across queries and with a fresh planner per query.
// Instruction counts for the same work: bench/callgrind_grid.sh.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "../tests/planners/GridMaps.h"
#include "ReferenceAStar.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/GridAStar.h"
#include "pathlab/planners/MovingAi.h"
#include "pathlab/planners/OccupancyGrid.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace pp = pathlab::planners;
using pathlab::test::GeneratedMap;
using pathlab::test::GridQuery;

constexpr int kQueriesPerMap = 20;

const std::vector<GeneratedMap> &maps()
{
    static const std::vector<GeneratedMap> all = []
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::vector<GeneratedMap> m = pathlab::test::generatedMaps(kQueriesPerMap);
        const std::string dir = std::string(PATHLAB_SOURCE_DIR) + "/tests/data/movingai/";
        GeneratedMap arena{"arena", pp::movingai::readMap(dir + "arena.map"), {}};
        for (const pp::movingai::Scenario &s : pp::movingai::readScenarios(dir + "arena.map.scen"))
            arena.queries.push_back({s.start, s.goal});
        m.push_back(std::move(arena));
        return m;
    }();
    return all;
}

/// AStar through a SimpleSetup that lives across queries, as a program answering many queries on one map would.
class OmplGridPlanner
{
public:
    explicit OmplGridPlanner(const pp::OccupancyGrid &grid, bool lazyEdges = true)
      : grid_(std::make_shared<pp::OccupancyGrid>(grid)), ss_(pp::makeGridSpaceInformation(grid_))
    {
        planner_ = std::make_shared<pp::AStar>(ss_.getSpaceInformation());
        planner_->setAnyAngle(false);
        planner_->setLazyEdges(lazyEdges);
        ss_.setPlanner(planner_);
        ss_.setup();
    }

    /// Solves one query; the path's length, or -1.
    double solve(const GridQuery &q)
    {
        ob::ScopedState<> start(ss_.getStateSpace());
        ob::ScopedState<> goal(ss_.getStateSpace());
        grid_->cellCentre(q.start, start.get());
        grid_->cellCentre(q.goal, goal.get());
        ss_.setStartAndGoalStates(start, goal);
        ss_.getProblemDefinition()->clearSolutionPaths();
        if (ss_.solve(ob::timedPlannerTerminationCondition(60.0)) != ob::PlannerStatus::EXACT_SOLUTION)
            return -1.0;
        return ss_.getSolutionPath().length();
    }

    std::size_t expansions() const
    {
        return planner_->getExpansionCount();
    }

private:
    std::shared_ptr<pp::OccupancyGrid> grid_;
    og::SimpleSetup ss_;
    std::shared_ptr<pp::AStar> planner_;
};

const GeneratedMap &mapAt(const benchmark::State &state)
{
    return maps()[static_cast<std::size_t>(state.range(0))];
}

void setMapLabel(benchmark::State &state, std::size_t expansions, double length)
{
    const GeneratedMap &m = mapAt(state);
    state.SetLabel(m.name);
    state.counters["queries"] = static_cast<double>(m.queries.size());
    state.counters["expansions"] = static_cast<double>(expansions);
    state.counters["length"] = length;
}

void BM_Reference(benchmark::State &state)
{
    const GeneratedMap &m = mapAt(state);
    pathlab::bench::ReferenceAStar reference(m.grid);
    std::size_t expansions = 0;
    double length = 0.0;
    for (auto _ : state)
    {
        expansions = 0;
        length = 0.0;
        for (const GridQuery &q : m.queries)
        {
            const pathlab::bench::ReferenceResult r = reference.search(q.start, q.goal);
            expansions += r.expansions;
            length += r.cost;
        }
    }
    setMapLabel(state, expansions, length);
}

void runAStar(benchmark::State &state, bool lazyEdges)
{
    const GeneratedMap &m = mapAt(state);
    OmplGridPlanner planner(m.grid, lazyEdges);
    std::size_t expansions = 0;
    double length = 0.0;
    for (auto _ : state)
    {
        expansions = 0;
        length = 0.0;
        for (const GridQuery &q : m.queries)
        {
            length += planner.solve(q);
            expansions += planner.expansions();
        }
    }
    setMapLabel(state, expansions, length);
}

void BM_AStar(benchmark::State &state)
{
    runAStar(state, true);
}

void BM_AStar_EagerEdges(benchmark::State &state)
{
    runAStar(state, false);
}

void BM_GridAStar(benchmark::State &state)
{
    const GeneratedMap &m = mapAt(state);
    pp::GridAStar grid(m.grid.width(), m.grid.height(), m.grid.cells());
    std::size_t expansions = 0;
    double length = 0.0;
    for (auto _ : state)
    {
        expansions = 0;
        length = 0.0;
        for (const GridQuery &q : m.queries)
        {
            const pp::GridSearchResult r = grid.search({q.start.x, q.start.y}, {q.goal.x, q.goal.y});
            expansions += r.expansions;
            length += r.cost;
        }
    }
    setMapLabel(state, expansions, length);
}

void mapArguments(benchmark::internal::Benchmark *b)
{
    for (std::size_t i = 0; i < 4; ++i)
        b->Arg(static_cast<int>(i));
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Reference)->Apply(mapArguments);
BENCHMARK(BM_AStar)->Apply(mapArguments);
BENCHMARK(BM_AStar_EagerEdges)->Apply(mapArguments);
BENCHMARK(BM_GridAStar)->Apply(mapArguments);

/// A query one cell long on the random map: the solve is its set-up, the search is one expansion.
GridQuery oneStep(const pp::OccupancyGrid &grid, int i)
{
    for (int y = i % 500;; y = (y + 7) % 510)
        for (int x = 0; x + 1 < grid.width(); ++x)
            if (!grid.isBlocked({x, y, 0}) && !grid.isBlocked({x + 1, y, 0}))
                return {{x, y, 0}, {x + 1, y, 0}};
}

void BM_SetUp_ReusedSimpleSetup(benchmark::State &state)
{
    const pp::OccupancyGrid &grid = maps()[2].grid;  // random512-25
    OmplGridPlanner planner(grid);
    std::vector<GridQuery> queries;
    for (int i = 0; i < 64; ++i)
        queries.push_back(oneStep(grid, i));
    std::size_t i = 0;
    for (auto _ : state)
        benchmark::DoNotOptimize(planner.solve(queries[i++ % queries.size()]));
    state.SetLabel("random512-25, one-cell queries");
}
BENCHMARK(BM_SetUp_ReusedSimpleSetup)->Unit(benchmark::kMicrosecond);

void BM_SetUp_FreshPlanner(benchmark::State &state)
{
    const auto grid = std::make_shared<pp::OccupancyGrid>(maps()[2].grid);
    og::SimpleSetup ss(pp::makeGridSpaceInformation(grid));
    std::vector<GridQuery> queries;
    for (int i = 0; i < 64; ++i)
        queries.push_back(oneStep(*grid, i));
    std::size_t i = 0;
    for (auto _ : state)
    {
        const GridQuery &q = queries[i++ % queries.size()];
        ob::ScopedState<> start(ss.getStateSpace());
        ob::ScopedState<> goal(ss.getStateSpace());
        grid->cellCentre(q.start, start.get());
        grid->cellCentre(q.goal, goal.get());
        ss.clear();
        ss.setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<pp::AStar>(ss.getSpaceInformation());
        planner->setAnyAngle(false);
        ss.setPlanner(planner);
        benchmark::DoNotOptimize(ss.solve(ob::timedPlannerTerminationCondition(60.0)));
    }
    state.SetLabel("random512-25, one-cell queries, new AStar each");
}
BENCHMARK(BM_SetUp_FreshPlanner)->Unit(benchmark::kMicrosecond);

/// One pass of @p solver over @p map's queries, for callgrind (bench/callgrind_grid.sh toggles collection on this
/// function). The planners and maps are built before it runs.
[[gnu::noinline]] double countedPass(const std::string &solver, const GeneratedMap &map, OmplGridPlanner *astar,
                                     pathlab::bench::ReferenceAStar *reference)
{
    double length = 0.0;
    for (const GridQuery &q : map.queries)
        length += solver == "reference" ? reference->search(q.start, q.goal).cost : astar->solve(q);
    return length;
}

/// `bench_grid --once SOLVER MAP`: SOLVER reference, astar (lazy edges) or astar-eager; MAP a name of maps().
int runOnce(const std::string &solver, const std::string &mapName)
{
    for (const GeneratedMap &m : maps())
    {
        if (m.name != mapName)
            continue;
        pathlab::bench::ReferenceAStar reference(m.grid);
        OmplGridPlanner astar(m.grid, solver != "astar-eager");
        if (solver != "reference" && solver != "astar" && solver != "astar-eager")
            break;
        std::printf("%s %s %zu queries, total length %.6f\n", solver.c_str(), m.name.c_str(), m.queries.size(),
                    countedPass(solver, m, &astar, &reference));
        return 0;
    }
    std::fprintf(stderr, "bench_grid --once: SOLVER is reference, astar or astar-eager; MAP one of:");
    for (const GeneratedMap &m : maps())
        std::fprintf(stderr, " %s", m.name.c_str());
    std::fprintf(stderr, "\n");
    return 2;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc == 4 && std::strcmp(argv[1], "--once") == 0)
        return runOnce(argv[2], argv[3]);
    maps();  // generated before any timing
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
