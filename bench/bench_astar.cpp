// AStar speed (issue 3): node expansions per second of the grid core on 1024² grids (target ≥ 5 million/s),
// and the paper's three planar cases solved by AStar and by OMPL's RRTConnect on the same problem (target:
// AStar under 1 ms per case).
//
//   bench_astar --benchmark_counters_tabular=true
//
// Solves are timed with timedPlannerTerminationCondition, not solve(double), which starts a thread per call.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "../tests/planners/AStarTestSupport.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/GridAStar.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using pathlab::planners::AStar;
using pathlab::planners::GridAStar;
using pathlab::planners::GridAStarSettings;
using pathlab::planners::GridCell;
using pathlab::planners::GridSearchResult;

const bool kQuiet = []
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);
    return true;
}();

constexpr int kSide = 1024;

struct GridQuery
{
    std::vector<std::uint8_t> blocked;
    GridCell start;
    GridCell goal;
};

/// 1024² grid with the given share of random blocked cells (fixed seed); start near one corner, goal the cell
/// reachable from it (8-connected, no corner cutting) nearest the opposite corner, so the search is long.
GridQuery makeGrid(double density)
{
    GridQuery q;
    std::mt19937 rng(12345);
    std::bernoulli_distribution blocked(density);
    q.blocked.resize(static_cast<std::size_t>(kSide) * kSide);
    for (auto &b : q.blocked)
        b = blocked(rng) ? 1 : 0;
    auto free = [&](int x, int y)
    {
        return x >= 0 && y >= 0 && x < kSide && y < kSide && q.blocked[static_cast<std::size_t>(y) * kSide + x] == 0;
    };
    q.start = {0, 0};
    while (!free(q.start.x, q.start.y))
        ++q.start.x;
    // Breadth-first flood with the same move rule as the search.
    std::vector<std::uint8_t> seen(q.blocked.size(), 0);
    std::deque<GridCell> queue{q.start};
    seen[static_cast<std::size_t>(q.start.y) * kSide + q.start.x] = 1;
    q.goal = q.start;
    long best = 0;
    while (!queue.empty())
    {
        const GridCell c = queue.front();
        queue.pop_front();
        if (static_cast<long>(c.x) + c.y > best)
        {
            best = static_cast<long>(c.x) + c.y;
            q.goal = c;
        }
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
                const int nx = c.x + dx;
                const int ny = c.y + dy;
                if ((dx == 0 && dy == 0) || !free(nx, ny) || seen[static_cast<std::size_t>(ny) * kSide + nx] != 0)
                    continue;
                if (dx != 0 && dy != 0 && (!free(c.x + dx, c.y) || !free(c.x, c.y + dy)))
                    continue;
                seen[static_cast<std::size_t>(ny) * kSide + nx] = 1;
                queue.push_back({nx, ny});
            }
    }
    return q;
}

void runGrid(benchmark::State &state, const GridQuery &q, const GridAStarSettings &settings)
{
    GridAStar astar(kSide, kSide, q.blocked);
    astar.setSettings(settings);
    std::size_t expansions = 0;
    GridSearchResult r;
    for (auto _ : state)
    {
        r = astar.search(q.start, q.goal);
        benchmark::DoNotOptimize(r.cost);
        expansions += r.expansions;
    }
    if (!r.found)
        state.SkipWithError("no path");
    state.counters["expansions_per_s"] =
        benchmark::Counter(static_cast<double>(expansions), benchmark::Counter::kIsRate);
    state.counters["expansions"] = static_cast<double>(r.expansions);
    state.counters["cost"] = r.cost;
}

/// Random obstacles, density in percent; A* corner to corner, 8-connected, no corner cutting.
void BM_GridAStar_Random1024(benchmark::State &state)
{
    static std::vector<GridQuery> grids(101);
    const auto percent = static_cast<std::size_t>(state.range(0));
    if (grids[percent].blocked.empty())
        grids[percent] = makeGrid(static_cast<double>(percent) / 100.0);
    runGrid(state, grids[percent], GridAStarSettings{});
}
BENCHMARK(BM_GridAStar_Random1024)->Arg(20)->Arg(25)->Arg(30)->Unit(benchmark::kMillisecond);

/// Open grid. heuristic_weight 0 (Dijkstra) expands every cell: raw throughput; weight 1 goes straight.
void BM_GridAStar_Open1024(benchmark::State &state)
{
    static const GridQuery open = makeGrid(0.0);
    GridAStarSettings settings;
    settings.heuristicWeight = static_cast<double>(state.range(0));
    runGrid(state, open, settings);
}
BENCHMARK(BM_GridAStar_Open1024)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// 4-connected on the 25% grid.
void BM_GridAStar_Random1024_FourConnected(benchmark::State &state)
{
    static const GridQuery grid = makeGrid(0.25);
    GridAStarSettings settings;
    settings.connectivity = pathlab::planners::GridConnectivity::Four;
    runGrid(state, grid, settings);
}
BENCHMARK(BM_GridAStar_Random1024_FourConnected)->Unit(benchmark::kMillisecond);

// ---- the paper's planar cases -----------------------------------------------------------------------------

enum class Checker
{
    Exact = 0,     // WallMotionValidator: exact segment/rectangle test
    Discrete = 1,  // OMPL's DiscreteMotionValidator every 0.14 units, walls grown by 0.1
};

pathlab::test::PlanarProblem paperProblem(int index, Checker checker)
{
    const pathlab::test::PlanarCase c = pathlab::test::paperCases()[static_cast<std::size_t>(index)];
    return checker == Checker::Exact ? pathlab::test::makePlanarProblem(c) :
                                       pathlab::test::makePlanarProblem(c, false, 0.001, 0.1);
}

void solveRepeatedly(benchmark::State &state, const pathlab::test::PlanarProblem &p, ob::Planner &planner)
{
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    double length = 0.0;
    std::size_t solved = 0;
    std::size_t runs = 0;
    for (auto _ : state)
    {
        planner.clear();
        p.pdef->clearSolutionPaths();
        const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(1.0));
        ++runs;
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            ++solved;
            length += p.pdef->getSolutionPath()->as<og::PathGeometric>()->length();
        }
    }
    state.counters["solved_share"] = static_cast<double>(solved) / static_cast<double>(runs);
    state.counters["mean_length"] = solved > 0 ? length / static_cast<double>(solved) : 0.0;
}

/// Args: case index (0..2), checker (0 exact, 1 discrete), any_angle (1 default, 0 lattice).
void BM_Paper_AStar(benchmark::State &state)
{
    const pathlab::test::PlanarProblem p =
        paperProblem(static_cast<int>(state.range(0)), static_cast<Checker>(state.range(1)));
    AStar planner(p.si);
    planner.setResolution(1.0);  // the paper's 1-unit grid (the default gives it only for the default checker)
    planner.setAnyAngle(state.range(2) != 0);
    solveRepeatedly(state, p, planner);
    state.counters["expansions"] = static_cast<double>(planner.getExpansionCount());
}
BENCHMARK(BM_Paper_AStar)
    ->ArgsProduct({{0, 1, 2}, {0, 1}, {1}})
    ->ArgsProduct({{0, 1, 2}, {0}, {0}})
    ->ArgNames({"case", "discrete", "any_angle"})
    ->Unit(benchmark::kMicrosecond);

/// Args: case index, checker.
void BM_Paper_RRTConnect(benchmark::State &state)
{
    const pathlab::test::PlanarProblem p =
        paperProblem(static_cast<int>(state.range(0)), static_cast<Checker>(state.range(1)));
    og::RRTConnect planner(p.si);
    solveRepeatedly(state, p, planner);
}
BENCHMARK(BM_Paper_RRTConnect)
    ->ArgsProduct({{0, 1, 2}, {0, 1}})
    ->ArgNames({"case", "discrete"})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
