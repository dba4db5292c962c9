// Acceptance tests of GridAStar (issue 3): known answers (Dijkstra on a thousand random grids, Moving AI's
// optimal lengths), the weighted heuristic's bound, and grids of the wrong size.
//
// Links pathlab::planners only, as a third-party OMPL program would.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "PlannerTestHelpers.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::planners;
using namespace pathlab::test;

/// Checks a GridAStar path move by move and re-adds its cost.
void expectGridPathLegal(const GridMap &m, const GridSearchResult &r, GridCell s, GridCell g, bool eight,
                         bool cornerCutting)
{
    ASSERT_FALSE(r.path.empty());
    EXPECT_EQ(r.path.front(), s);
    EXPECT_EQ(r.path.back(), g);
    double cost = 0.0;
    for (std::size_t i = 0; i + 1 < r.path.size(); ++i)
    {
        const GridCell a = r.path[i];
        const GridCell b = r.path[i + 1];
        const int dx = b.x - a.x;
        const int dy = b.y - a.y;
        ASSERT_TRUE(std::abs(dx) <= 1 && std::abs(dy) <= 1 && (dx != 0 || dy != 0));
        const bool diagonal = dx != 0 && dy != 0;
        ASSERT_TRUE(eight || !diagonal);
        ASSERT_FALSE(m.isBlocked(b.x, b.y));
        if (diagonal && !cornerCutting)
        {
            ASSERT_FALSE(m.isBlocked(a.x + dx, a.y) || m.isBlocked(a.x, a.y + dy));
        }
        cost += diagonal ? std::sqrt(2.0) : 1.0;
    }
    EXPECT_NEAR(cost, r.cost, 1e-9);
}

TEST(GridAStar, MatchesDijkstraOnThousandRandomGrids)
{
    std::mt19937 rng(1);
    int reachable = 0;
    for (int trial = 0; trial < 1000; ++trial)
    {
        const RandomGridQuery q = randomGrid(rng);
        GridAStar astar(q.map.width, q.map.height, q.map.blocked);
        for (const auto &[eight, cut] : {std::pair{false, false}, std::pair{true, false}, std::pair{true, true}})
        {
            GridAStarSettings settings;
            settings.connectivity = eight ? GridConnectivity::Eight : GridConnectivity::Four;
            settings.cornerCutting = cut;
            astar.setSettings(settings);
            const double expected = gridDijkstra(q.map, q.start, q.goal, eight, cut);
            const GridSearchResult r = astar.search(q.start, q.goal);
            ASSERT_EQ(r.found, std::isfinite(expected)) << "trial " << trial;
            if (!r.found)
                continue;
            ++reachable;
            ASSERT_NEAR(r.cost, expected, 1e-9) << "trial " << trial << " eight " << eight << " cut " << cut;
            expectGridPathLegal(q.map, r, q.start, q.goal, eight, cut);
        }
    }
    EXPECT_GT(reachable, 1500);  // most queries have a path: the comparison is not vacuous
}

TEST(GridAStar, WeightedHeuristicIsBoundedSuboptimal)
{
    std::mt19937 rng(2);
    for (int trial = 0; trial < 200; ++trial)
    {
        const RandomGridQuery q = randomGrid(rng);
        GridAStar astar(q.map.width, q.map.height, q.map.blocked);
        GridAStarSettings settings;
        settings.heuristicWeight = 2.0;
        astar.setSettings(settings);
        const double expected = gridDijkstra(q.map, q.start, q.goal, true, false);
        const GridSearchResult r = astar.search(q.start, q.goal);
        ASSERT_EQ(r.found, std::isfinite(expected));
        if (r.found)
        {
            EXPECT_GE(r.cost, expected - 1e-9);
            EXPECT_LE(r.cost, 2.0 * expected + 1e-9);
        }
    }
}

TEST_F(MovingAi, ReaderReadsTheArenaMap)
{
    EXPECT_EQ(map_->width, 49);
    EXPECT_EQ(map_->height, 49);
    ASSERT_EQ(scenarios_.size(), 130U);
    EXPECT_EQ(scenarios_.front().startX, 19);
    EXPECT_EQ(scenarios_.front().startY, 26);
    EXPECT_EQ(scenarios_.front().goalY, 29);
    EXPECT_DOUBLE_EQ(scenarios_.front().optimalLength, 3.0);
    EXPECT_TRUE(map_->isBlocked(0, 0));   // 'T' tree
    EXPECT_FALSE(map_->isBlocked(3, 1));  // '.'
}

TEST_F(MovingAi, GridAStarReproducesAllOptimalOctileLengths)
{
    GridAStar astar(map_->width, map_->height, map_->blocked);  // defaults: 8-connected, no corner cutting
    for (const Scenario &s : scenarios_)
    {
        const GridSearchResult r = astar.search({s.startX, s.startY}, {s.goalX, s.goalY});
        ASSERT_TRUE(r.found);
        // The .scen lengths are printed with 8 decimals.
        EXPECT_NEAR(r.cost, s.optimalLength, 1e-7)
            << s.startX << "," << s.startY << " -> " << s.goalX << "," << s.goalY;
        expectGridPathLegal(*map_, r, {s.startX, s.startY}, {s.goalX, s.goalY}, true, false);
    }
}

TEST(GridAStar, RejectsAGridOfTheWrongSize)
{
    GridAStar grid;
    EXPECT_FALSE(grid.setGrid(3, 3, std::vector<std::uint8_t>(8, 0)));
    EXPECT_FALSE(grid.search({0, 0}, {1, 1}).found);
    EXPECT_TRUE(grid.setGrid(3, 3, std::vector<std::uint8_t>(9, 0)));
    EXPECT_NEAR(grid.search({0, 0}, {2, 2}).cost, 2.0 * std::sqrt(2.0), 1e-12);
}

}  // namespace
