#pragma once
/// @file
/// GoogleTest helpers the A* test programs share (test_grid_astar, test_astar, test_workspace_astar): message
/// capture, independent path checks, termination conditions and reaction times, reference searches on grids, and
/// the problems several of them solve. AStarTestSupport.h holds the problems themselves (GoogleTest-free, for the
/// benchmark too).

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <queue>
#include <random>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "AStarTestSupport.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/GridAStar.h"

namespace pathlab::test
{

namespace og = ompl::geometric;
using planners::AStar;
using planners::GridCell;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

// Fixed seeds for everything random in these programs (OMPL's RNG must be seeded before its first use).
inline const bool kSeeded = []
{
    ompl::RNG::setSeed(20240613);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);  // thousands of solves: keep the log to errors
    return true;
}();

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

inline og::PathGeometric &solutionPath(const ob::ProblemDefinitionPtr &pdef)
{
    return *pdef->getSolutionPath()->as<og::PathGeometric>();
}

/// Independent re-check of a path: OMPL's own PathGeometric::check(), then every segment interpolated at
/// @p step (much finer than any motion validator used here) with isValid() at every sample.
inline void expectPathValid(const ob::SpaceInformationPtr &si, const og::PathGeometric &path, double step)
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
inline void expectPathClearOfWalls(const og::PathGeometric &path, const std::vector<OrientedRect> &rects)
{
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        for (const OrientedRect &r : rects)
            EXPECT_FALSE(r.meets(xy(path.getState(i)), xy(path.getState(i + 1)))) << "segment " << i;
}

/// Distance from the path's last state to the problem's goal state.
inline double goalGap(const PlanarProblem &p, const og::PathGeometric &path)
{
    const auto *goal = p.pdef->getGoal()->as<ob::GoalState>();
    return p.si->distance(path.getState(path.getStateCount() - 1), goal->getState());
}

/// A state of a real-vector space from its values.
inline ob::ScopedState<> point(const ob::StateSpacePtr &space, const std::vector<double> &values)
{
    ob::ScopedState<> s(space);
    s = values;
    return s;
}

/// Runs @p solve with a termination condition that fires @p after seconds and returns how long solve() took to
/// return once the condition first reported true (the planner's reaction time, without the time spent before
/// the deadline). The best of @p attempts: a loaded machine can deschedule the process at any moment.
template <class Solve>
inline double reactionTime(double after, Solve &&solve, int attempts = 3)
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

inline ob::PlannerTerminationCondition seconds(double s)
{
    return ob::timedPlannerTerminationCondition(s);
}

/// Dijkstra on a grid, written independently of GridAStar (std::priority_queue, no heuristic).
inline double gridDijkstra(const GridMap &m, GridCell s, GridCell g, bool eight, bool cornerCutting)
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

inline RandomGridQuery randomGrid(std::mt19937 &rng)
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

inline std::shared_ptr<AStar> latticePlanner(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef,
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

/// The states of a path, for recheckPath().
inline std::vector<const ob::State *> statesOf(const og::PathGeometric &path)
{
    std::vector<const ob::State *> states;
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        states.push_back(path.getState(i));
    return states;
}

/// The paper's case 1 with the goal sealed in a box of walls.
inline PlanarProblem enclosedGoalProblem()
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

/// A big 3D lattice whose goal is sealed in a shell: the search floods until the termination condition.
struct SealedCube
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
};

inline SealedCube sealedCube()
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

template <class PlannerT>
inline void expectParamsRoundTrip(PlannerT &planner, const std::vector<std::string> &withoutRange)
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

/// PathLab's tenfold re-check of a path of the paper's planar problem @p p against the true walls, OMPL's own check,
/// and the path ending exactly at the goal.
inline void expectPassesTenfoldRecheck(const PlanarProblem &p, const og::PathGeometric &path)
{
    const WallValidityChecker exact(p.si.get(), p.rects);
    EXPECT_EQ(recheckPath(p.si, statesOf(path), exact, 10), "");
    EXPECT_TRUE(path.check());
    EXPECT_LT(goalGap(p, path), 1e-12);
}

}  // namespace pathlab::test
