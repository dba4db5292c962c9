// Acceptance tests of AStar, GridAStar and WorkspaceAStar (issue 3): known answers (Dijkstra, Moving AI optimal
// lengths, visibility graphs), OMPL planner behaviour (ptc, solve/clear/solve, approximate, no path, goal types,
// SO2 wrap-around, parameters) and an independent re-check of every returned path.
//
// Links pathlab::planners only, as a third-party OMPL program would.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <regex>
#include <stdexcept>
#include <string>
#include <typeinfo>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "AStarTestSupport.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/GridAStar.h"
#include "pathlab/planners/WorkspaceAStar.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::planners;
using namespace pathlab::test;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Fixed seeds for everything random in this file (OMPL's RNG must be seeded before its first use).
const bool kSeeded = []
{
    ompl::RNG::setSeed(20240613);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // thousands of solves: keep the log to errors
    return true;
}();

// ---------------------------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------------------------

/// Collects OMPL's messages while alive.
class MessageCapture : public ompl::msg::OutputHandler
{
public:
    MessageCapture() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
    {
        ompl::msg::useOutputHandler(this);
        ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
    }

    ~MessageCapture() override
    {
        ompl::msg::useOutputHandler(previous_);
        ompl::msg::setLogLevel(level_);
    }

    void log(const std::string &text, ompl::msg::LogLevel /*level*/, const char * /*filename*/, int /*line*/) override
    {
        messages_.push_back(text);
    }

    bool contains(const std::string &needle) const
    {
        for (const std::string &m : messages_)
            if (m.find(needle) != std::string::npos)
                return true;
        return false;
    }

private:
    ompl::msg::OutputHandler *previous_;
    ompl::msg::LogLevel level_;
    std::vector<std::string> messages_;
};

og::PathGeometric &solutionPath(const ob::ProblemDefinitionPtr &pdef)
{
    return *pdef->getSolutionPath()->as<og::PathGeometric>();
}

/// Independent re-check of a path: OMPL's own PathGeometric::check(), then every segment interpolated at
/// @p step (much finer than any motion validator used here) with isValid() at every sample.
void expectPathValid(const ob::SpaceInformationPtr &si, const og::PathGeometric &path, double step)
{
    ASSERT_GE(path.getStateCount(), 1U);
    EXPECT_TRUE(path.check());
    ob::State *probe = si->allocState();
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const ob::State *a = path.getState(i);
        const ob::State *b = path.getState(i + 1);
        const int n = std::max(1, static_cast<int>(std::ceil(si->distance(a, b) / step)));
        for (int k = 0; k <= n; ++k)
        {
            si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / n, probe);
            if (!si->isValid(probe))
            {
                ADD_FAILURE() << "invalid state on segment " << i << " at fraction " << static_cast<double>(k) / n;
                si->freeState(probe);
                return;
            }
        }
    }
    si->freeState(probe);
}

/// Exact check of a planar path against wall rectangles: no segment meets a closed rectangle.
void expectPathClearOfWalls(const og::PathGeometric &path, const std::vector<OrientedRect> &rects)
{
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        for (const OrientedRect &r : rects)
            EXPECT_FALSE(r.meets(xy(path.getState(i)), xy(path.getState(i + 1)))) << "segment " << i;
}

/// Distance from the path's last state to the problem's goal state.
double goalGap(const PlanarProblem &p, const og::PathGeometric &path)
{
    const auto *goal = p.pdef->getGoal()->as<ob::GoalState>();
    return p.si->distance(path.getState(path.getStateCount() - 1), goal->getState());
}

/// A state of a real-vector space from its values.
ob::ScopedState<> point(const ob::StateSpacePtr &space, const std::vector<double> &values)
{
    ob::ScopedState<> s(space);
    s = values;
    return s;
}

/// Runs @p solve with a termination condition that fires @p after seconds and returns how long solve() took to
/// return once the condition first reported true (the planner's reaction time, without the time spent before
/// the deadline). The best of @p attempts: a loaded machine can deschedule the process at any moment.
template <class Solve>
double reactionTime(double after, Solve &&solve, int attempts = 3)
{
    double best = kInf;
    for (int i = 0; i < attempts; ++i)
    {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point deadline =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(after));
        auto tripped = std::make_shared<Clock::time_point>(Clock::time_point::max());
        const ob::PlannerTerminationCondition ptc(
            [deadline, tripped]
            {
                const Clock::time_point now = Clock::now();
                if (now < deadline)
                    return false;
                if (*tripped == Clock::time_point::max())
                    *tripped = now;
                return true;
            });
        solve(ptc);
        best = std::min(best, std::chrono::duration<double>(Clock::now() - *tripped).count());
    }
    return best;
}

ob::PlannerTerminationCondition seconds(double s)
{
    return ob::timedPlannerTerminationCondition(s);
}

/// Dijkstra on a grid, written independently of GridAStar (std::priority_queue, no heuristic).
double gridDijkstra(const GridMap &m, GridCell s, GridCell g, bool eight, bool cornerCutting)
{
    if (m.isBlocked(s.x, s.y) || m.isBlocked(g.x, g.y))
        return kInf;
    std::vector<double> dist(static_cast<std::size_t>(m.width) * m.height, kInf);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    auto id = [&](int x, int y)
    {
        return y * m.width + x;
    };
    dist[id(s.x, s.y)] = 0.0;
    queue.push({0.0, id(s.x, s.y)});
    while (!queue.empty())
    {
        const auto [d, u] = queue.top();
        queue.pop();
        if (d > dist[u])
            continue;
        const int x = u % m.width;
        const int y = u / m.width;
        if (x == g.x && y == g.y)
            return d;
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
            {
                if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0))
                    continue;
                const int nx = x + dx;
                const int ny = y + dy;
                if (m.isBlocked(nx, ny))
                    continue;
                const bool diagonal = dx != 0 && dy != 0;
                if (diagonal && !cornerCutting && (m.isBlocked(x + dx, y) || m.isBlocked(x, y + dy)))
                    continue;
                const double nd = d + (diagonal ? std::sqrt(2.0) : 1.0);
                if (nd < dist[id(nx, ny)])
                {
                    dist[id(nx, ny)] = nd;
                    queue.push({nd, id(nx, ny)});
                }
            }
    }
    return kInf;
}

struct RandomGridQuery
{
    GridMap map;
    GridCell start;
    GridCell goal;
};

RandomGridQuery randomGrid(std::mt19937 &rng)
{
    std::uniform_int_distribution<int> size(4, 40);
    std::uniform_real_distribution<double> density(0.0, 0.45);
    for (;;)
    {
        RandomGridQuery q;
        q.map.width = size(rng);
        q.map.height = size(rng);
        const double p = density(rng);
        std::bernoulli_distribution blocked(p);
        q.map.blocked.resize(static_cast<std::size_t>(q.map.width) * q.map.height);
        std::vector<GridCell> free;
        for (int y = 0; y < q.map.height; ++y)
            for (int x = 0; x < q.map.width; ++x)
            {
                const bool b = blocked(rng);
                q.map.blocked[static_cast<std::size_t>(y) * q.map.width + x] = b ? 1 : 0;
                if (!b)
                    free.push_back({x, y});
            }
        if (free.size() < 2)
            continue;
        std::uniform_int_distribution<std::size_t> pick(0, free.size() - 1);
        q.start = free[pick(rng)];
        q.goal = free[pick(rng)];
        return q;
    }
}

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

std::shared_ptr<AStar> latticePlanner(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef,
                                      double resolution, bool anyAngle, const std::string &neighbors = "full")
{
    auto planner = std::make_shared<AStar>(si);
    planner->setResolution(resolution);
    planner->setAnyAngle(anyAngle);
    planner->setNeighbors(neighbors);
    planner->setProblemDefinition(pdef);
    planner->setup();
    return planner;
}

// ---------------------------------------------------------------------------------------------------------
// Known answers: Dijkstra, Moving AI
// ---------------------------------------------------------------------------------------------------------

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

TEST(AStar, LatticeCostMatchesDijkstraOnThousandRandomGrids)
{
    std::mt19937 rng(3);
    int reachable = 0;
    for (int trial = 0; trial < 1000; ++trial)
    {
        const RandomGridQuery q = randomGrid(rng);
        auto map = std::make_shared<GridMap>(q.map);
        const ob::SpaceInformationPtr si = makeGridSpaceInformation(map);
        // "full" neighbours with exact motion checks are 8-connected without corner cutting; "axis" is
        // 4-connected. Lazy edge checking alternates: it must not change the cost.
        for (const bool full : {true, false})
        {
            const double expected = gridDijkstra(q.map, q.start, q.goal, full, false);
            auto pdef = makeGridProblem(si, q.start.x, q.start.y, q.goal.x, q.goal.y);
            auto planner = latticePlanner(si, pdef, 1.0, false, full ? "full" : "axis");
            planner->setLazyEdges(trial % 2 == 1);
            const ob::PlannerStatus status = planner->solve(seconds(10.0));
            if (!std::isfinite(expected))
            {
                ASSERT_EQ(status, ob::PlannerStatus::ABORT) << "trial " << trial;
                EXPECT_EQ(planner->lastReport().outcome, SolveOutcome::NoPathAtResolution);
                continue;
            }
            ++reachable;
            ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "trial " << trial;
            const og::PathGeometric &path = solutionPath(pdef);
            ASSERT_NEAR(path.length(), expected, 1e-9) << "trial " << trial << " full " << full;
            EXPECT_TRUE(path.check());
            if (trial % 10 == 0)
                expectPathValid(si, path, 0.05);
        }
    }
    EXPECT_GT(reachable, 1000);
}

class MovingAi : public ::testing::Test
{
protected:
    void SetUp() override
    {
        const std::string dir = std::string(PATHLAB_TEST_DATA_DIR) + "/movingai/";
        map_ = std::make_shared<GridMap>(readMovingAiMap(dir + "arena.map"));
        scenarios_ = readMovingAiScenarios(dir + "arena.map.scen");
    }

    std::shared_ptr<GridMap> map_;
    std::vector<Scenario> scenarios_;
};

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

TEST_F(MovingAi, OmplAStarReproducesAllOptimalOctileLengths)
{
    const ob::SpaceInformationPtr si = makeGridSpaceInformation(map_);
    for (const Scenario &s : scenarios_)
    {
        auto pdef = makeGridProblem(si, s.startX, s.startY, s.goalX, s.goalY);
        auto planner = latticePlanner(si, pdef, 1.0, false);
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric &path = solutionPath(pdef);
        EXPECT_NEAR(path.length(), s.optimalLength, 1e-7)
            << s.startX << "," << s.startY << " -> " << s.goalX << "," << s.goalY;
        expectPathValid(si, path, 0.05);
    }
}

// ---------------------------------------------------------------------------------------------------------
// The paper's planar cases against the visibility graph
// ---------------------------------------------------------------------------------------------------------

TEST(PaperCases, VisibilityGraphIsSane)
{
    // Sanity of the reference itself: no walls gives the straight line; the paths avoid the walls.
    EXPECT_NEAR(visibilityGraphLength({}, {0, 0}, {30, 40}), 50.0, 1e-12);
    for (const PlanarCase &c : paperCases())
    {
        std::vector<OrientedRect> rects;
        for (const Wall &w : c.walls)
            rects.push_back(wallRect(w));
        std::vector<Eigen::Vector2d> path;
        const double length = visibilityGraphLength(rects, c.start, c.goal, &path);
        EXPECT_GT(length, (c.goal - c.start).norm() + 1.0) << c.name << ": the walls must block the straight line";
        path.insert(path.begin(), c.start);
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            for (const OrientedRect &r : rects)
                EXPECT_FALSE(r.meets(path[i], path[i + 1], 1e-6)) << c.name;
    }
}

TEST(PaperCases, AnyAngleWithinOnePercentOfShortestPath)
{
    for (const bool exact : {true, false})
        for (const PlanarCase &c : paperCases())
        {
            // exact: WallMotionValidator. Otherwise OMPL's DiscreteMotionValidator every 0.14 units, with the
            // checked walls grown by 0.1 (more than half that step) so the path clears the true walls.
            PlanarProblem p = makePlanarProblem(c, exact, 0.001, exact ? 0.0 : 0.1);
            const double shortest = visibilityGraphLength(p.rects, c.start, c.goal);
            auto planner = std::make_shared<AStar>(p.si);  // defaults: any-angle, tightened path
            if (!exact)
                planner->setResolution(1.0);  // the default follows the checking resolution (0.001 -> 0.1 here)
            planner->setProblemDefinition(p.pdef);
            planner->setup();
            ASSERT_EQ(planner->getLatticeResolution(), (std::vector<double>{1.0, 1.0}));
            ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION) << c.name;
            const og::PathGeometric &path = solutionPath(p.pdef);
            const double length = path.length();
            std::cout << c.name << (exact ? " exact" : " discrete") << ": AStar " << length << ", shortest " << shortest
                      << " (+" << 100.0 * (length / shortest - 1.0) << "%), " << planner->getExpansionCount()
                      << " expansions, " << path.getStateCount() << " states\n";
            EXPECT_GE(length, shortest - 1e-9) << c.name;
            EXPECT_LE(length, 1.01 * shortest) << c.name;
            EXPECT_LT(goalGap(p, path), 1e-12);
            EXPECT_TRUE(path.check());
            if (exact)
                expectPathValid(p.si, path, 0.01);
            expectPathClearOfWalls(path, p.rects);  // exact segment test against the true walls
        }
}

TEST(PaperCases, LatticeModeIsOctileBounded)
{
    for (const PlanarCase &c : paperCases())
        for (const bool lazy : {false, true})
        {
            PlanarProblem p = makePlanarProblem(c);
            const double shortest = visibilityGraphLength(p.rects, c.start, c.goal);
            auto planner = latticePlanner(p.si, p.pdef, 1.0, false);
            planner->setLazyEdges(lazy);
            ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION) << c.name;
            const og::PathGeometric &path = solutionPath(p.pdef);
            // An 8-connected path is at most 1/cos(22.5°) = 1.0824 times the Euclidean length of the same route.
            EXPECT_GE(path.length(), shortest - 1e-9);
            EXPECT_LE(path.length(), 1.0824 * shortest + 2.0) << c.name;
            expectPathValid(p.si, path, 0.05);
            expectPathClearOfWalls(path, p.rects);
        }
}

TEST(PaperCases, LazyEdgesAnyAngleStaysValid)
{
    for (const PlanarCase &c : paperCases())
    {
        PlanarProblem p = makePlanarProblem(c);
        const double shortest = visibilityGraphLength(p.rects, c.start, c.goal);
        auto planner = std::make_shared<AStar>(p.si);
        planner->setLazyEdges(true);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION) << c.name;
        const og::PathGeometric &path = solutionPath(p.pdef);
        EXPECT_LE(path.length(), 1.01 * shortest) << c.name;
        expectPathValid(p.si, path, 0.05);
        expectPathClearOfWalls(path, p.rects);
    }
}

/// Counts isValid() calls, answering as the paper's walls do.
class CountingWallChecker : public WallValidityChecker
{
public:
    using WallValidityChecker::WallValidityChecker;
    bool isValid(const ob::State *s) const override
    {
        ++calls;
        return WallValidityChecker::isValid(s);
    }
    mutable std::size_t calls = 0;
};

TEST(PaperCases, LazyEdgesCheckOnlyTheNodesTheSearchReaches)
{
    // With lazy edges a node's validity is left to the motion check from its parent when it is popped (a
    // motion includes its end state): a node that is created but never popped costs no check, and a popped
    // one costs a state check of its own only when that motion fails. Eager edges check every node created.
    for (const PlanarCase &c : paperCases())
        for (const bool lazy : {true, false})
        {
            PlanarProblem p = makePlanarProblem(c);  // WallMotionValidator: isValid(s2) plus the exact sweep
            auto checker = std::make_shared<CountingWallChecker>(p.si.get(), p.rects);
            p.si->setStateValidityChecker(checker);
            auto planner = std::make_shared<AStar>(p.si);
            planner->setResolution(1.0);
            planner->setLazyEdges(lazy);
            planner->setCheckSubsteps(1);  // no dense samples between the validator's: every check is counted above
            planner->setProblemDefinition(p.pdef);
            planner->setup();
            const auto *motions = p.si->getMotionValidator().get();
            const std::size_t motionsBefore = motions->getValidMotionCount() + motions->getInvalidMotionCount();
            const std::size_t failedBefore = motions->getInvalidMotionCount();
            checker->calls = 0;
            ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION) << c.name;
            const std::size_t motionChecks =
                motions->getValidMotionCount() + motions->getInvalidMotionCount() - motionsBefore;
            const std::size_t failedMotions = motions->getInvalidMotionCount() - failedBefore;
            ASSERT_GE(checker->calls, motionChecks);
            const std::size_t stateChecks = checker->calls - motionChecks;  // isValid() outside checkMotion()
            if (lazy)
                EXPECT_LE(stateChecks, failedMotions + 2)
                    << c.name << ": " << planner->getExpansionCount() << " expansions";
            else
                EXPECT_GT(stateChecks, planner->getExpansionCount()) << c.name;  // every node created: more
        }
}

/// The states of a path, for recheckPath().
std::vector<const ob::State *> statesOf(const og::PathGeometric &path)
{
    std::vector<const ob::State *> states;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        states.push_back(path.getState(i));
    return states;
}

TEST(PaperCases, PathsPassTenfoldRecheckWithTheDiscreteChecker)
{
    // PathLab's set-up: OMPL's DiscreteMotionValidator every 0.354 units and the true walls (no margin). Theta*
    // shortcuts and tightened bends graze wall corners between the validator's samples; PathLab re-checks every
    // returned path at 10x that resolution with the exact point test and counts a failure as unsolved. Every
    // configuration must pass it (check_substeps 10 replicates it; tightening also keeps a small margin).
    for (const PlanarCase &c : paperCases())
        for (const bool lazy : {false, true})
            for (const bool anyAngle : {true, false})
            {
                SCOPED_TRACE(c.name + (lazy ? " lazy" : " eager") + (anyAngle ? " any-angle" : " lattice"));
                PlanarProblem p = makePathLabPlanarProblem(c);
                auto planner = std::make_shared<AStar>(p.si);
                // A quarter-unit lattice: with a sampled validator, tightening stops a margin short of each wall
                // corner, which on the default 1-unit lattice leaves case 2 1.4% over the shortest path.
                planner->setResolution(0.25);
                planner->setLazyEdges(lazy);
                planner->setAnyAngle(anyAngle);
                planner->setProblemDefinition(p.pdef);
                planner->setup();
                ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
                const og::PathGeometric &path = solutionPath(p.pdef);
                const WallValidityChecker exact(p.si.get(), p.rects);
                EXPECT_EQ(recheckPath(p.si, statesOf(path), exact, 10), "");
                EXPECT_TRUE(path.check());
                EXPECT_LT(goalGap(p, path), 1e-12);
                const double shortest = visibilityGraphLength(p.rects, c.start, c.goal);
                EXPECT_LE(path.length(), (anyAngle ? 1.01 : 1.0824) * shortest + (anyAngle ? 0.0 : 2.0));
            }
}

TEST(PaperCases, WorkspaceAStarPassesTenfoldRecheckWithTheDiscreteChecker)
{
    // The same for the workspace grid (a point robot: identity kinematics): its diagonal moves can cut wall
    // corners between the validator's samples (case 2 at step 0.7 did).
    class Identity : public ToolKinematics
    {
    public:
        unsigned int workspaceDimension() const override
        {
            return 2;
        }
        Eigen::Vector3d forward(const ob::State *s) const override
        {
            return {xy(s).x(), xy(s).y(), 0.0};
        }
        bool inverse(const Eigen::Vector3d &point, const ob::State *, ob::State *result) const override
        {
            double *v = result->as<ob::RealVectorStateSpace::StateType>()->values;
            v[0] = point.x();
            v[1] = point.y();
            return point.x() >= kPlanarLow && point.x() <= kPlanarHigh && point.y() >= kPlanarLow &&
                   point.y() <= kPlanarHigh;
        }
    };
    for (const PlanarCase &c : paperCases())
        for (const double resolution : {0.0, 0.5, 0.7, 1.0, 1.4, 2.0})
        {
            SCOPED_TRACE(c.name + " resolution " + std::to_string(resolution));
            PlanarProblem p = makePathLabPlanarProblem(c);
            auto planner = std::make_shared<WorkspaceAStar>(p.si, std::make_shared<Identity>());
            planner->setResolution(resolution);
            planner->setProblemDefinition(p.pdef);
            planner->setup();
            ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
            const og::PathGeometric &path = solutionPath(p.pdef);
            const WallValidityChecker exact(p.si.get(), p.rects);
            EXPECT_EQ(recheckPath(p.si, statesOf(path), exact, 10), "");
            EXPECT_TRUE(path.check());
            EXPECT_LT(goalGap(p, path), 1e-12);
            // The default step: 1/30 of the start-goal distance.
            const double defaultStep = (c.goal - c.start).norm() / 30.0;
            EXPECT_DOUBLE_EQ(planner->getLastResolution(), resolution > 0.0 ? resolution : defaultStep);
        }
}

TEST(PaperCases, WithoutDenseChecksTheRecheckFails)
{
    // The control for the two tests above: check_substeps 1 (checkMotion() alone) returns paths that fail the
    // re-check on these cases, so the dense check is what makes them pass.
    int failures = 0;
    for (const PlanarCase &c : paperCases())
    {
        PlanarProblem p = makePathLabPlanarProblem(c);
        auto planner = std::make_shared<AStar>(p.si);
        planner->setCheckSubsteps(1);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const WallValidityChecker exact(p.si.get(), p.rects);
        failures += recheckPath(p.si, statesOf(solutionPath(p.pdef)), exact, 10).empty() ? 0 : 1;
    }
    EXPECT_GE(failures, 2);
}

TEST(AStar, DenseCheckCatchesWhatTheValidatorMisses)
{
    // A post of radius 0.15 at (10.5, 10.5) on the diagonal from (0, 0) to (20, 20), OMPL's DiscreteMotionValidator
    // every 2 units: it checks a unit lattice diagonal at its ends only and the start-goal line every 1.9, so the
    // search's checks miss the post. The dense check (every 0.2 units) cannot: the post's chord on both is 0.3.
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 20.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const Eigen::Vector2d post(10.5, 10.5);
    si->setStateValidityChecker([post](const ob::State *s) { return (xy(s) - post).norm() > 0.15; });
    si->setStateValidityCheckingResolution(2.0 / space->getMaximumExtent());
    si->setup();
    ASSERT_TRUE(si->checkMotion(point(space, {10.0, 10.0}).get(), point(space, {11.0, 11.0}).get()));
    ASSERT_TRUE(si->checkMotion(point(space, {0.0, 0.0}).get(), point(space, {20.0, 20.0}).get()));
    for (const bool anyAngle : {false, true})
    {
        SCOPED_TRACE(anyAngle ? "any-angle" : "lattice");
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->setStartAndGoalStates(point(space, {0.0, 0.0}), point(space, {20.0, 20.0}));
        auto planner = latticePlanner(si, pdef, 1.0, anyAngle);
        MessageCapture capture;
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric &path = solutionPath(pdef);
        EXPECT_EQ(recheckPath(si, statesOf(path), *si->getStateValidityChecker(), 10), "");
        // The lattice-optimal path is the diagonal itself, whose edge through the post fails only the dense check:
        // the search runs again with dense edge checks.
        if (!anyAngle)
        {
            EXPECT_TRUE(capture.contains("searching again"));
        }
        EXPECT_GT(path.length(), 20.0 * std::sqrt(2.0));
        EXPECT_LT(path.length(), 20.0 * std::sqrt(2.0) + (anyAngle ? 0.1 : 1.0));
        // With check_substeps 1 the path goes through the post.
        planner->setCheckSubsteps(1);
        pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NE(recheckPath(si, statesOf(solutionPath(pdef)), *si->getStateValidityChecker(), 10), "");
    }
}

// ---------------------------------------------------------------------------------------------------------
// High-dimensional joint spaces
// ---------------------------------------------------------------------------------------------------------

/// The Lab-Volt 5250's joint space (limits of its URDF) with PathLab's arm motion resolution, all valid.
ob::SpaceInformationPtr labVoltJointSpace(unsigned int joints = 5)
{
    const double limits[][2] = {{-2.705260, 2.705260}, {-0.523599, 2.094395}, {-2.268928, 1.745329},
                                {-1.745329, 1.745329}, {-M_PI, M_PI},         {-M_PI, M_PI},
                                {-M_PI, M_PI}};
    auto space = std::make_shared<ob::RealVectorStateSpace>(joints);
    ob::RealVectorBounds bounds(joints);
    for (unsigned i = 0; i < joints; ++i)
    {
        bounds.setLow(i, limits[i][0]);
        bounds.setHigh(i, limits[i][1]);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setStateValidityCheckingResolution(0.005 / space->getMaximumExtent());
    si->setup();
    return si;
}

TEST(AStar, DefaultLatticeIsBoundedInHighDimensions)
{
    // 5 joints checked every 0.005 rad: extent x fraction would be ~2000 steps per joint (10^16 nodes). The
    // default raises every step to one common step that keeps the lattice within kDefaultLatticeNodes.
    const ob::SpaceInformationPtr si = labVoltJointSpace();
    AStar planner(si);
    const std::vector<double> steps = planner.getLatticeResolution();
    ASSERT_EQ(steps.size(), 5U);
    const ob::RealVectorBounds &b = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    double nodes = 1.0;
    for (std::size_t i = 0; i < steps.size(); ++i)
    {
        EXPECT_DOUBLE_EQ(steps[i], steps[0]);
        nodes *= std::floor((b.high[i] - b.low[i]) / steps[i] + 1e-9) + 1.0;
    }
    std::cout << "default 5-joint lattice step " << steps[0] << " rad, " << nodes << " nodes\n";
    EXPECT_LE(nodes, AStar::kDefaultLatticeNodes);
    EXPECT_GT(nodes, AStar::kDefaultLatticeNodes / 2.0);
    EXPECT_GT(steps[0], 0.1);
    EXPECT_LT(steps[0], 0.2);
    EXPECT_EQ(planner.getEffectiveNeighbors(), AStarNeighbors::Full);
    // An explicit resolution is taken as it is.
    planner.setResolution(0.01);
    EXPECT_EQ(planner.getLatticeResolution(), std::vector<double>(5, 0.01));

    // Seven joints: the axis neighbour set (2186 full neighbours would each cost a validity check).
    AStar seven(labVoltJointSpace(7));
    EXPECT_EQ(seven.getEffectiveNeighbors(), AStarNeighbors::Axis);
    seven.setNeighbors("full");
    EXPECT_EQ(seven.getEffectiveNeighbors(), AStarNeighbors::Full);

    // Small lattices keep extent x fraction, but no finer than 1% of the extent: PathLab's planar scenes check
    // motions every 0.25% of the bounds' diagonal, and their lattice is 1 unit on 100 (100 x 100 nodes).
    PlanarProblem p = makePathLabPlanarProblem(paperCases()[0]);
    AStar planar(p.si);
    EXPECT_EQ(planar.getLatticeResolution(), (std::vector<double>{1.0, 1.0}));
    // A coarser checking resolution (OMPL's 1% default is the floor) gives a coarser lattice.
    p.si->setStateValidityCheckingResolution(0.05);
    AStar coarse(p.si);
    EXPECT_NEAR(coarse.getLatticeResolution()[0], 0.05 * 100.0, 1e-12);
    EXPECT_EQ(planar.getEffectiveNeighbors(), AStarNeighbors::Full);
}

TEST(AStar, FiveJointChainsPassTheRecheck)
{
    // Random 5-joint chains among discs (fixed seeds) with PathLab's arm set-up (DiscreteMotionValidator every
    // 0.005 rad). Joints span [−π, π] and start and goal are 3–7 rad apart, harder than the 5250's paper scenes:
    // the first N = 8 problems with heuristic_weight 2 (bounded-suboptimal; typically 10–800 ms each, bound 5 s),
    // and two of them with the defaults. Every path passes the 10x re-check with the exact validity function.
    struct Run
    {
        unsigned seed;
        double weight;
    };
    std::vector<Run> runs;
    for (unsigned seed = 0; seed < 8; ++seed)
        runs.push_back({seed, 2.0});
    runs.push_back({4, 1.0});
    runs.push_back({7, 1.0});
    for (const Run &run : runs)
    {
        SCOPED_TRACE("chain " + std::to_string(run.seed) + " weight " + std::to_string(run.weight));
        PlanarProblem p = makeChainProblem(run.seed);
        auto planner = std::make_shared<AStar>(p.si);
        planner->setHeuristicWeight(run.weight);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        const auto t0 = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = planner->solve(seconds(5.0 * PATHLAB_TEST_TIME_SCALE));
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "after " << elapsed << " s";
        const og::PathGeometric &path = solutionPath(p.pdef);
        EXPECT_EQ(recheckPath(p.si, statesOf(path), *p.si->getStateValidityChecker(), 10), "");
        EXPECT_TRUE(path.check());
        EXPECT_TRUE(p.si->equalStates(path.getState(path.getStateCount() - 1),
                                      p.pdef->getGoal()->as<ob::GoalState>()->getState()));
        std::cout << "chain " << run.seed << " weight " << run.weight << ": " << 1000.0 * elapsed << " ms, "
                  << planner->getExpansionCount() << " expansions, length " << path.length() << " rad, "
                  << path.getStateCount() << " states\n";
    }
}

// ---------------------------------------------------------------------------------------------------------
// OMPL planner behaviour
// ---------------------------------------------------------------------------------------------------------

TEST(AStar, SolveClearSolveGivesTheSamePath)
{
    PlanarProblem p = makePlanarProblem(paperCases()[0]);
    auto planner = std::make_shared<AStar>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(seconds(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric first = solutionPath(p.pdef);

    ob::PlannerData data(p.si);
    planner->getPlannerData(data);
    EXPECT_GT(data.numVertices(), 10U);
    EXPECT_GT(data.numEdges(), 10U);
    EXPECT_EQ(data.numStartVertices(), 1U);
    EXPECT_EQ(data.numGoalVertices(), 1U);

    planner->clear();
    ob::PlannerData empty(p.si);
    planner->getPlannerData(empty);
    EXPECT_EQ(empty.numVertices(), 0U);

    for (int round = 0; round < 2; ++round)  // after clear(), and again without clear()
    {
        p.pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(seconds(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric &again = solutionPath(p.pdef);
        ASSERT_EQ(again.getStateCount(), first.getStateCount());
        for (std::size_t i = 0; i < first.getStateCount(); ++i)
            EXPECT_TRUE(p.si->equalStates(first.getState(i), again.getState(i)));
    }

    // A fresh planner is deterministic too.
    PlanarProblem q = makePlanarProblem(paperCases()[0]);
    auto other = std::make_shared<AStar>(q.si);
    other->setProblemDefinition(q.pdef);
    other->setup();
    ASSERT_EQ(other->solve(seconds(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_DOUBLE_EQ(solutionPath(q.pdef).length(), first.length());
}

/// The paper's case 1 with the goal sealed in a box of walls.
PlanarProblem enclosedGoalProblem()
{
    PlanarCase c = paperCases()[0];
    const Eigen::Vector2d g = c.goal;
    const double h = 5.0;
    c.walls.push_back({g + Eigen::Vector2d(-h, -h), g + Eigen::Vector2d(h, -h)});
    c.walls.push_back({g + Eigen::Vector2d(h, -h), g + Eigen::Vector2d(h, h)});
    c.walls.push_back({g + Eigen::Vector2d(h, h), g + Eigen::Vector2d(-h, h)});
    c.walls.push_back({g + Eigen::Vector2d(-h, h), g + Eigen::Vector2d(-h, -h)});
    return makePlanarProblem(c);
}

TEST(AStar, ReportsNoPathAtThisResolution)
{
    PlanarProblem p = enclosedGoalProblem();
    auto planner = std::make_shared<AStar>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    MessageCapture capture;
    EXPECT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner->lastReport().outcome, SolveOutcome::NoPathAtResolution);
    EXPECT_TRUE(capture.contains("no path at this resolution"));
    EXPECT_FALSE(p.pdef->hasSolution());
}

TEST(AStar, ApproximateSolutionWhenAskedFor)
{
    PlanarProblem p = enclosedGoalProblem();
    auto planner = std::make_shared<AStar>(p.si);
    planner->setApproximateSolutions(true);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    EXPECT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(planner->lastReport().outcome, SolveOutcome::ApproximateSolution);
    ASSERT_TRUE(p.pdef->hasApproximateSolution());
    const og::PathGeometric &path = solutionPath(p.pdef);
    expectPathValid(p.si, path, 0.05);
    expectPathClearOfWalls(path, p.rects);
    // The closest reachable node is just outside the sealed box (walls 1 unit thick on each side of ±5).
    const double gap = goalGap(p, path);
    EXPECT_GT(gap, 6.0);
    EXPECT_LT(gap, 7.5);
}

/// A big 3D lattice whose goal is sealed in a shell: the search floods until the termination condition.
struct SealedCube
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
};

SealedCube sealedCube()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(0.0, 1000.0);
    SealedCube c;
    c.si = std::make_shared<ob::SpaceInformation>(space);
    c.si->setStateValidityChecker(
        [](const ob::State *s)
        {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            double m = 0.0;
            for (int i = 0; i < 3; ++i)
                m = std::max(m, std::abs(v->values[i] - 900.0));
            return m < 2.0 || m > 3.0;  // a closed shell around (900, 900, 900)
        });
    c.si->setup();
    c.pdef = std::make_shared<ob::ProblemDefinition>(c.si);
    ob::ScopedState<> start(space);
    start[0] = start[1] = start[2] = 10.0;
    ob::ScopedState<> goal(space);
    goal[0] = goal[1] = goal[2] = 900.0;
    c.pdef->setStartAndGoalStates(start, goal);
    return c;
}

TEST(AStar, HonoursTheTerminationCondition)
{
    for (const bool approximate : {false, true})
    {
        SealedCube c = sealedCube();
        auto planner = std::make_shared<AStar>(c.si);
        planner->setResolution(1.0);  // 10^9 lattice nodes: hashed node index
        planner->setApproximateSolutions(approximate);
        planner->setProblemDefinition(c.pdef);
        planner->setup();
        ob::PlannerStatus status;
        // The deadline scales with the build: an ASan tree on a loaded 2-core machine expanded only 559 nodes in
        // 50 ms, and the expansion count below is what shows the search really ran before it was stopped.
        const double reaction = reactionTime(0.05 * PATHLAB_TEST_TIME_SCALE,
                                             [&](const ob::PlannerTerminationCondition &ptc)
                                             {
                                                 c.pdef->clearSolutionPaths();
                                                 status = planner->solve(ptc);
                                             });
        EXPECT_LT(reaction, 0.01 * PATHLAB_TEST_TIME_SCALE)
            << "returned " << 1000.0 * reaction << " ms after the condition fired";
        std::cout << "AStar returned " << 1000.0 * reaction << " ms after the termination condition fired\n";
        EXPECT_GT(planner->getExpansionCount(), 1000U);
        if (approximate)
        {
            EXPECT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
            ASSERT_TRUE(c.pdef->hasApproximateSolution());
            expectPathValid(c.si, solutionPath(c.pdef), 0.5);
        }
        else
        {
            EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
            EXPECT_EQ(planner->lastReport().outcome, SolveOutcome::Timeout);
            EXPECT_FALSE(c.pdef->hasSolution());
        }
    }
}

TEST(AStar, ReturnsPromptlyWhenOnlyStartAndGoalAreValid)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        [](const ob::State *s)
        {
            const auto *v = s->as<ob::RealVectorStateSpace::StateType>();
            return (v->values[0] == 0.1 && v->values[1] == 0.1) || (v->values[0] == 0.9 && v->values[1] == 0.9);
        });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(point(space, {0.1, 0.1}), point(space, {0.9, 0.9}));
    auto planner = std::make_shared<AStar>(si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = planner->solve(seconds(0.1));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              0.2 * PATHLAB_TEST_TIME_SCALE);
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner->lastReport().outcome, SolveOutcome::NoPathAtResolution);
}

TEST(AStar, InvalidStartAndUnsupportedSpace)
{
    PlanarCase c = paperCases()[0];
    c.start = {30.0, 30.0};  // inside the diagonal wall
    PlanarProblem p = makePlanarProblem(c);
    auto planner = std::make_shared<AStar>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    EXPECT_EQ(planner->solve(seconds(1.0)), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(planner->lastReport().outcome, SolveOutcome::InvalidStart);

    auto so3 = std::make_shared<ob::SO3StateSpace>();
    auto si = std::make_shared<ob::SpaceInformation>(so3);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> a(so3);
    ob::ScopedState<> b(so3);
    a.random();
    b.random();
    pdef->setStartAndGoalStates(a, b);
    auto rotations = std::make_shared<AStar>(si);
    rotations->setProblemDefinition(pdef);
    rotations->setup();
    EXPECT_EQ(rotations->solve(seconds(1.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(rotations->lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_NE(rotations->lastReport().message.find("unsupported subspace"), std::string::npos)
        << rotations->lastReport().message;
}

TEST(AStar, NeverThrowsOutOfSolve)
{
    PlanarProblem p = makePlanarProblem(paperCases()[0]);
    auto si = std::make_shared<ob::SpaceInformation>(p.si->getStateSpace());
    int calls = 0;
    si->setStateValidityChecker(
        [&calls](const ob::State *) -> bool
        {
            if (++calls > 100)
                throw std::runtime_error("checker failure");
            return true;
        });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(point(si->getStateSpace(), {0.0, 0.0}), point(si->getStateSpace(), {70.0, 60.0}));
    AStar planner(si);
    planner.setAnyAngle(false);
    planner.setProblemDefinition(pdef);
    planner.setup();
    ob::PlannerStatus status;
    EXPECT_NO_THROW(status = planner.solve(seconds(1.0)));
    EXPECT_EQ(status, ob::PlannerStatus::CRASH);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::InternalError);
    EXPECT_NE(planner.lastReport().message.find("checker failure"), std::string::npos) << planner.lastReport().message;

    AStar unset(si);  // no problem definition: checkValidity() would throw
    EXPECT_NO_THROW(status = unset.solve(seconds(1.0)));
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    EXPECT_EQ(unset.lastReport().outcome, SolveOutcome::UnsupportedProblem);

    GridAStar grid;
    EXPECT_FALSE(grid.setGrid(3, 3, std::vector<std::uint8_t>(8, 0)));
    EXPECT_FALSE(grid.search({0, 0}, {1, 1}).found);
    EXPECT_TRUE(grid.setGrid(3, 3, std::vector<std::uint8_t>(9, 0)));
    EXPECT_NEAR(grid.search({0, 0}, {2, 2}).cost, 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(AStar, So2WrapsAroundPi)
{
    auto space = std::make_shared<ob::SO2StateSpace>();
    for (const bool blockPi : {false, true})
        for (const bool anyAngle : {true, false})
        {
            auto si = std::make_shared<ob::SpaceInformation>(space);
            si->setStateValidityChecker(
                [blockPi](const ob::State *s)
                { return !blockPi || std::abs(s->as<ob::SO2StateSpace::StateType>()->value) < 3.1; });
            si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<ob::SO2StateSpace> start(space);
            ob::ScopedState<ob::SO2StateSpace> goal(space);
            start->value = 3.0;
            goal->value = -3.0;
            pdef->setStartAndGoalStates(start, goal);
            auto planner = std::make_shared<AStar>(si);
            planner->setAnyAngle(anyAngle);
            planner->setProblemDefinition(pdef);
            planner->setup();
            ASSERT_EQ(planner->solve(seconds(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
            const og::PathGeometric &path = solutionPath(pdef);
            // Across ±π: 2π − 6 ≈ 0.283; with ±π blocked, the long way through 0: 6.
            EXPECT_NEAR(path.length(), blockPi ? 6.0 : 2.0 * M_PI - 6.0, 1e-9) << blockPi << anyAngle;
            expectPathValid(si, path, 0.001);
        }
}

TEST(AStar, Se2PathCrossesPiTheShortWay)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(100.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // A post to go around, x in (18, 22), y < 12. Motions are checked every 0.14; the planner's post is grown
    // by 0.1 (over half that step) and paths are re-checked against the true post every 0.01.
    auto post = [](const ob::State *s, double margin)
    {
        const auto *st = s->as<ob::SE2StateSpace::StateType>();
        return !(st->getX() > 18.0 - margin && st->getX() < 22.0 + margin && st->getY() < 12.0 + margin);
    };
    si->setStateValidityChecker([post](const ob::State *s) { return post(s, 0.1); });
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    auto truth = std::make_shared<ob::SpaceInformation>(space);
    truth->setStateValidityChecker([post](const ob::State *s) { return post(s, 0.0); });
    truth->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE2StateSpace> start(space);
    ob::ScopedState<ob::SE2StateSpace> goal(space);
    start->setXY(10.0, 10.0);
    start->setYaw(3.0);
    goal->setXY(30.0, 10.0);
    goal->setYaw(-3.0);
    pdef->setStartAndGoalStates(start, goal);
    for (const bool anyAngle : {true, false})
    {
        pdef->clearSolutionPaths();
        auto planner = std::make_shared<AStar>(si);
        planner->setAnyAngle(anyAngle);
        planner->setResolutions("1 1 0.0628");  // 100 yaw steps per turn
        planner->setProblemDefinition(pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const og::PathGeometric &path = solutionPath(pdef);
        // Yaw stays near ±π: the path turns through π, never through 0.
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            EXPECT_GT(std::abs(path.getState(i)->as<ob::SE2StateSpace::StateType>()->getYaw()), 2.5) << i;
        // xy detour around the post (> 20) plus the yaw change the short way (≥ 0.283), well below the long way
        // (≥ 20 + 5.7). Theta* with SE2's sum metric need not be straight in yaw: about 21 any-angle, 22.6 on
        // the lattice.
        EXPECT_LT(path.length(), 24.0);
        EXPECT_TRUE(path.check());
        og::PathGeometric copy(truth);
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            copy.append(path.getState(i));
        expectPathValid(truth, copy, 0.01);
    }
}

/// Disc goal region that can be sampled.
class DiscGoal : public ob::GoalSampleableRegion
{
public:
    DiscGoal(const ob::SpaceInformationPtr &si, Eigen::Vector2d centre, double radius)
      : ob::GoalSampleableRegion(si), centre_(std::move(centre)), radius_(radius), rng_(7)
    {
        // OMPL's default threshold (machine epsilon): GoalRegion::isSatisfied tests distanceGoal < threshold.
    }

    double distanceGoal(const ob::State *s) const override
    {
        return std::max(0.0, (xy(s) - centre_).norm() - radius_);
    }

    void sampleGoal(ob::State *s) const override
    {
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        Eigen::Vector2d p;
        do
            p = {u(rng_), u(rng_)};
        while (p.norm() > 1.0);
        p = centre_ + radius_ * p;
        auto *v = s->as<ob::RealVectorStateSpace::StateType>();
        v->values[0] = p.x();
        v->values[1] = p.y();
    }

    unsigned int maxSampleCount() const override
    {
        return std::numeric_limits<unsigned int>::max();
    }

private:
    Eigen::Vector2d centre_;
    double radius_;
    mutable std::mt19937 rng_;
};

/// Half-plane x >= 80: a region without samples.
class HalfPlaneGoal : public ob::GoalRegion
{
public:
    explicit HalfPlaneGoal(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si) {}

    double distanceGoal(const ob::State *s) const override
    {
        return std::max(0.0, 80.0 - xy(s).x());
    }
};

/// Quadrant x >= 50, y >= 50 tested with isSatisfied only (GOAL_ANY).
class QuadrantGoal : public ob::Goal
{
public:
    explicit QuadrantGoal(const ob::SpaceInformationPtr &si) : ob::Goal(si) {}

    bool isSatisfied(const ob::State *s) const override
    {
        return xy(s).x() >= 50.0 && xy(s).y() >= 50.0;
    }
};

TEST(AStar, GoalTypes)
{
    PlanarCase open{"open", {}, {0, 0}, {0, 0}};
    PlanarProblem p = makePlanarProblem(open);
    auto solve = [&](const ob::GoalPtr &goal) -> const og::PathGeometric &
    {
        const ob::Goal &goalRef = *goal;  // typeid of a plain reference: no side effect to warn about
        SCOPED_TRACE(typeid(goalRef).name());
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        p.pdef->addStartState(point(p.si->getStateSpace(), {0.0, 0.0}));
        p.pdef->setGoal(goal);
        auto planner = std::make_shared<AStar>(p.si);
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        EXPECT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(p.pdef->hasExactSolution());
        expectPathValid(p.si, solutionPath(p.pdef), 0.05);
        EXPECT_TRUE(goal->isSatisfied(solutionPath(p.pdef).getStates().back()));
        return solutionPath(p.pdef);
    };

    {  // GoalState off the lattice: joined through a checked motion, the path ends exactly there.
        auto goal = std::make_shared<ob::GoalState>(p.si);
        goal->setState(point(p.si->getStateSpace(), {37.25, 12.5}));
        const og::PathGeometric &path = solve(goal);
        EXPECT_NEAR(path.length(), std::hypot(37.25, 12.5), 1e-9);
    }
    {  // GoalStates: the nearer one wins.
        auto goal = std::make_shared<ob::GoalStates>(p.si);
        goal->addState(point(p.si->getStateSpace(), {90.0, 90.0}));
        goal->addState(point(p.si->getStateSpace(), {20.0, 10.0}));
        const og::PathGeometric &path = solve(goal);
        EXPECT_NEAR(path.length(), std::hypot(20.0, 10.0), 1e-9);
    }
    {  // A sampleable region.
        const og::PathGeometric &path = solve(std::make_shared<DiscGoal>(p.si, Eigen::Vector2d(60, 60), 5.0));
        EXPECT_GE(path.length(), std::hypot(60.0, 60.0) - 5.0 - 1e-9);
        EXPECT_LE(path.length(), std::hypot(60.0, 60.0) - 5.0 + 1.5);
    }
    {  // A region without samples (isSatisfied on lattice nodes, heuristic from distanceGoal).
        const og::PathGeometric &path = solve(std::make_shared<HalfPlaneGoal>(p.si));
        EXPECT_NEAR(path.length(), 80.0, 1e-9);
    }
    {  // Any goal: isSatisfied only (no heuristic: Dijkstra order).
        const og::PathGeometric &path = solve(std::make_shared<QuadrantGoal>(p.si));
        EXPECT_GE(path.length(), std::hypot(50.0, 50.0) - 1e-9);
        EXPECT_LE(path.length(), std::hypot(50.0, 50.0) * 1.01);
    }
}

TEST(AStar, SeveralStartStates)
{
    PlanarCase open{"open", {}, {0, 0}, {0, 0}};
    PlanarProblem p = makePlanarProblem(open);
    p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    p.pdef->addStartState(point(p.si->getStateSpace(), {0.0, 0.0}));
    p.pdef->addStartState(point(p.si->getStateSpace(), {50.3, 2.7}));  // off the lattice
    p.pdef->setGoalState(point(p.si->getStateSpace(), {60.0, 5.0}));
    auto planner = std::make_shared<AStar>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(seconds(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = solutionPath(p.pdef);
    EXPECT_NEAR(path.length(), std::hypot(60.0 - 50.3, 5.0 - 2.7), 1e-9);
    expectPathValid(p.si, path, 0.05);
}

template <class PlannerT>
void expectParamsRoundTrip(PlannerT &planner, const std::vector<std::string> &withoutRange)
{
    const std::regex snake("[a-z]+(_[a-z]+)*");
    std::vector<std::string> names;
    planner.params().getParamNames(names);
    EXPECT_FALSE(names.empty());
    for (const std::string &name : names)
    {
        EXPECT_TRUE(std::regex_match(name, snake)) << name;
        const std::string value = planner.params()[name].getValue();
        EXPECT_TRUE(planner.params().setParam(name, value)) << name << " = '" << value << "'";
        EXPECT_EQ(planner.params()[name].getValue(), value) << name;
        if (std::find(withoutRange.begin(), withoutRange.end(), name) == withoutRange.end())
        {
            EXPECT_FALSE(planner.params()[name].getRangeSuggestion().empty()) << name;
        }
    }
}

TEST(AStar, ParametersRoundTrip)
{
    PlanarProblem p = makePlanarProblem(paperCases()[0]);
    AStar planner(p.si);
    expectParamsRoundTrip(planner, {});
    EXPECT_EQ(planner.getResolutions(), "auto");
    EXPECT_TRUE(planner.params().setParam("neighbors", "axis"));
    EXPECT_EQ(planner.getNeighbors(), "axis");
    EXPECT_TRUE(planner.params().setParam("resolutions", "0.5 2"));
    EXPECT_EQ(planner.getResolutions(), "0.5 2");
    EXPECT_TRUE(planner.params().setParam("any_angle", "0"));
    EXPECT_FALSE(planner.getAnyAngle());
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    EXPECT_EQ(planner.getLatticeResolution(), (std::vector<double>{0.5, 2.0}));
    EXPECT_TRUE(planner.params().setParam("check_substeps", "4"));
    EXPECT_EQ(planner.getCheckSubsteps(), 4U);
    planner.setCheckSubsteps(0);
    EXPECT_EQ(planner.getCheckSubsteps(), 1U);
    EXPECT_TRUE(planner.params().setParam("neighbors", "auto"));
    EXPECT_EQ(planner.getNeighbors(), "auto");
    EXPECT_EQ(planner.getName(), "AStar");
    EXPECT_EQ(planner.getSpecs().recognizedGoal, ob::GOAL_ANY);
    EXPECT_TRUE(planner.getSpecs().approximateSolutions);
    EXPECT_FALSE(planner.getSpecs().optimizingPaths);
}

// ---------------------------------------------------------------------------------------------------------
// WorkspaceAStar
// ---------------------------------------------------------------------------------------------------------

/// A planar point robot: the configuration is the tool point.
class IdentityKinematics : public ToolKinematics
{
public:
    explicit IdentityKinematics(ob::SpaceInformation *si) : si_(si) {}

    unsigned int workspaceDimension() const override
    {
        return 2;
    }

    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const Eigen::Vector2d p = xy(state);
        return {p.x(), p.y(), 0.0};
    }

    bool inverse(const Eigen::Vector3d &point, const ob::State * /*seed*/, ob::State *result) const override
    {
        auto *v = result->as<ob::RealVectorStateSpace::StateType>();
        v->values[0] = point.x();
        v->values[1] = point.y();
        return si_->satisfiesBounds(result);
    }

private:
    ob::SpaceInformation *si_;
};

/// Planar two-link arm with unit links, joints (q1, q2) in [-π, π]; analytic IK with the elbow branch nearest
/// the seed.
class TwoLinkArm : public ToolKinematics
{
public:
    static constexpr double kL1 = 1.0;
    static constexpr double kL2 = 1.0;

    unsigned int workspaceDimension() const override
    {
        return 2;
    }

    static Eigen::Vector2d elbow(const ob::State *s)
    {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {kL1 * std::cos(q[0]), kL1 * std::sin(q[0])};
    }

    static Eigen::Vector2d tool(const ob::State *s)
    {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return elbow(s) + Eigen::Vector2d(kL2 * std::cos(q[0] + q[1]), kL2 * std::sin(q[0] + q[1]));
    }

    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const Eigen::Vector2d t = tool(state);
        return {t.x(), t.y(), 0.0};
    }

    bool inverse(const Eigen::Vector3d &p, const ob::State *seed, ob::State *result) const override
    {
        const double c2 = (p.x() * p.x() + p.y() * p.y() - kL1 * kL1 - kL2 * kL2) / (2.0 * kL1 * kL2);
        if (std::abs(c2) > 1.0)
            return false;
        double best = kInf;
        double *out = result->as<ob::RealVectorStateSpace::StateType>()->values;
        for (const double sign : {1.0, -1.0})
        {
            const double q2 = sign * std::acos(c2);
            const double q1 = std::remainder(
                std::atan2(p.y(), p.x()) - std::atan2(kL2 * std::sin(q2), kL1 + kL2 * std::cos(q2)), 2.0 * M_PI);
            double d = sign > 0.0 ? 0.0 : 1.0;  // without a seed: elbow branch q2 >= 0
            if (seed != nullptr)
            {
                const double *s = seed->as<ob::RealVectorStateSpace::StateType>()->values;
                d = std::hypot(q1 - s[0], q2 - s[1]);
            }
            if (d < best)
            {
                best = d;
                out[0] = q1;
                out[1] = q2;
            }
        }
        return true;
    }
};

TEST(WorkspaceAStar, PointRobotMatchesTheLattice)
{
    for (const PlanarCase &c : paperCases())
    {
        PlanarProblem p = makePlanarProblem(c);
        auto planner = std::make_shared<WorkspaceAStar>(p.si, std::make_shared<IdentityKinematics>(p.si.get()));
        planner->setResolution(1.0);
        planner->setWorkspaceBounds({0.0, 0.0, 0.0}, {100.0, 100.0, 0.0});
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION) << c.name;
        const og::PathGeometric path = solutionPath(p.pdef);
        expectPathValid(p.si, path, 0.05);
        expectPathClearOfWalls(path, p.rects);
        EXPECT_LT(goalGap(p, path), 1e-12);

        // Same 8-connected grid as AStar's lattice mode (both anchored at the start, step 1): same optimum.
        PlanarProblem q = makePlanarProblem(c);
        auto lattice = latticePlanner(q.si, q.pdef, 1.0, false);
        ASSERT_EQ(lattice->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(path.length(), solutionPath(q.pdef).length(), 1e-9) << c.name;

        ob::PlannerData data(p.si);
        planner->getPlannerData(data);
        EXPECT_GT(data.numEdges(), 10U);
    }
}

TEST(WorkspaceAStar, TwoLinkArmAroundADisc)
{
    const Eigen::Vector2d centre(1.35, 0.0);
    const double radius = 0.2;
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-M_PI, M_PI);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // Links against the disc grown by a margin; motions checked every 0.009 rad, over which a link point moves at
    // most 0.018, so it can clip the grown disc by well under the 0.01 margin between samples. Paths are
    // re-checked against the true disc 20 times finer.
    auto clear = [centre, radius](const ob::State *s, double margin)
    {
        const Eigen::Vector2d e = TwoLinkArm::elbow(s);
        const Eigen::Vector2d t = TwoLinkArm::tool(s);
        return segmentPointDistance({0.0, 0.0}, e, centre) > radius + margin &&
               segmentPointDistance(e, t, centre) > radius + margin;
    };
    si->setStateValidityChecker([clear](const ob::State *s) { return clear(s, 0.01); });
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    auto truth = std::make_shared<ob::SpaceInformation>(space);
    truth->setStateValidityChecker([clear](const ob::State *s) { return clear(s, 0.0); });
    truth->setup();
    auto arm = std::make_shared<TwoLinkArm>();
    ob::ScopedState<> start(space);
    ob::ScopedState<> goal(space);
    ASSERT_TRUE(arm->inverse({1.3, -0.9, 0.0}, nullptr, start.get()));
    ASSERT_TRUE(arm->inverse({1.3, 0.9, 0.0}, nullptr, goal.get()));
    ASSERT_TRUE(si->isValid(start.get()));
    ASSERT_TRUE(si->isValid(goal.get()));
    // The straight tool line x = 1.3 crosses the disc.
    ASSERT_LT(std::abs(centre.x() - 1.3), radius);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);

    WorkspaceAStar planner(si);
    planner.setToolKinematics(arm);
    planner.setResolution(0.05);
    planner.setWorkspaceBounds({-2.0, -2.0, 0.0}, {2.0, 2.0, 0.0});
    planner.setProblemDefinition(pdef);
    planner.setup();
    ASSERT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = solutionPath(pdef);
    EXPECT_TRUE(path.check());
    og::PathGeometric copy(truth);
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        copy.append(path.getState(i));
    expectPathValid(truth, copy, 0.0005);
    EXPECT_TRUE(si->equalStates(path.getState(path.getStateCount() - 1), goal.get()));
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        // Branch continuity: consecutive configurations stay close (no elbow flips).
        EXPECT_LT(si->distance(path.getState(i), path.getState(i + 1)), 0.5) << i;
        // The tool moves one grid step (or the final join) at a time.
        EXPECT_LT((arm->forward(path.getState(i + 1)) - arm->forward(path.getState(i))).norm(),
                  0.05 * std::sqrt(2.0) + 1e-9);
    }
}

TEST(WorkspaceAStar, WithoutKinematicsReportsAndNeverCrashes)
{
    PlanarProblem p = makePlanarProblem(paperCases()[0]);
    WorkspaceAStar planner(p.si);
    planner.setProblemDefinition(p.pdef);
    MessageCapture capture;
    EXPECT_NO_THROW(planner.setup());
    EXPECT_TRUE(capture.contains("ToolKinematics"));
    EXPECT_EQ(planner.solve(seconds(1.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_NE(planner.lastReport().message.find("ToolKinematics"), std::string::npos) << planner.lastReport().message;
    EXPECT_FALSE(p.pdef->hasSolution());
    planner.clear();
    EXPECT_EQ(planner.solve(seconds(1.0)), ob::PlannerStatus::ABORT);
}

TEST(WorkspaceAStar, NoPathTimeoutAndParameters)
{
    PlanarProblem p = enclosedGoalProblem();
    WorkspaceAStar planner(p.si, std::make_shared<IdentityKinematics>(p.si.get()));
    expectParamsRoundTrip(planner, {});
    planner.setResolution(1.0);
    planner.setWorkspaceBounds({0.0, 0.0, 0.0}, {100.0, 100.0, 0.0});
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    {
        MessageCapture capture;
        EXPECT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::ABORT);
        EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::NoPathAtResolution);
        EXPECT_TRUE(capture.contains("no path at this resolution"));
    }
    planner.setApproximateSolutions(true);
    EXPECT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    expectPathValid(p.si, solutionPath(p.pdef), 0.05);

    SealedCube c = sealedCube();
    // A 3D point robot: 26-connected grid.
    class Point3 : public ToolKinematics
    {
    public:
        unsigned int workspaceDimension() const override
        {
            return 3;
        }
        Eigen::Vector3d forward(const ob::State *s) const override
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return {v[0], v[1], v[2]};
        }
        bool inverse(const Eigen::Vector3d &point, const ob::State *, ob::State *result) const override
        {
            double *v = result->as<ob::RealVectorStateSpace::StateType>()->values;
            for (int i = 0; i < 3; ++i)
                v[i] = point[i];
            return point.minCoeff() >= 0.0 && point.maxCoeff() <= 1000.0;
        }
    };
    WorkspaceAStar cube(c.si, std::make_shared<Point3>());
    cube.setResolution(1.0);
    cube.setWorkspaceBounds({0.0, 0.0, 0.0}, {1000.0, 1000.0, 1000.0});
    cube.setProblemDefinition(c.pdef);
    cube.setup();
    ob::PlannerStatus status;
    const double reaction =
        reactionTime(0.05, [&](const ob::PlannerTerminationCondition &ptc) { status = cube.solve(ptc); });
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(reaction, 0.01 * PATHLAB_TEST_TIME_SCALE)
        << "returned " << 1000.0 * reaction << " ms after the condition fired";
}

}  // namespace
