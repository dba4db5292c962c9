// Grids as an OMPL user meets them (issue 18): the OccupancyGrid helper (cells and states, Moving AI's corner rule,
// the .map and .scen readers and their located errors), why a sampling motion check is wrong on a grid and the
// helper is not, AStar's lattice heuristics against Moving AI's optima and a plain reference A*, the lattice AStar
// reports, and setParam() refusing what a setter refuses.
//
// Links pathlab::planners only, as a third-party OMPL program would.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "../../bench/ReferenceAStar.h"
#include "GridMaps.h"
#include "pathlab/planners/AStar.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/BezierPaper.h"
#include "pathlab/planners/MovingAi.h"
#include "pathlab/planners/OccupancyGrid.h"
#include "pathlab/planners/SolveOutcome.h"
#include "pathlab/planners/WorkspaceAStar.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace pp = pathlab::planners;
using pp::OccupancyGrid;
using Cell = OccupancyGrid::Cell;

const bool kQuiet = []
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    return true;
}();

std::string dataFile(const std::string &name)
{
    return std::string(PATHLAB_TEST_DATA_DIR) + "/movingai/" + name;
}

ob::PlannerTerminationCondition seconds(double s)
{
    return ob::timedPlannerTerminationCondition(s);
}

/// AStar in lattice mode (any_angle off) on @p si, solving from cell @p start to cell @p goal.
struct GridSolve
{
    ob::PlannerStatus status;
    double length{-1.0};
    std::size_t expansions{0};
};

GridSolve solveOnGrid(const ob::SpaceInformationPtr &si, const OccupancyGrid &grid, Cell start, Cell goal,
                      const std::string &heuristic, const std::string &checkSubsteps = "10")
{
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(si->getStateSpace());
    ob::ScopedState<> g(si->getStateSpace());
    grid.cellCentre(start, s.get());
    grid.cellCentre(goal, g.get());
    pdef->setStartAndGoalStates(s, g);
    pp::AStar planner(si);
    EXPECT_TRUE(planner.params().setParam("any_angle", "0"));
    EXPECT_TRUE(planner.params().setParam("heuristic", heuristic));
    EXPECT_TRUE(planner.params().setParam("check_substeps", checkSubsteps));
    planner.setProblemDefinition(pdef);
    GridSolve out;
    out.status = planner.solve(seconds(30.0));
    if (out.status == ob::PlannerStatus::EXACT_SOLUTION)
        out.length = pdef->getSolutionPath()->as<og::PathGeometric>()->length();
    out.expansions = planner.getExpansionCount();
    return out;
}

// ---- The helper itself -------------------------------------------------------------------------------------

TEST(OccupancyGrid, CellsAndStatesRoundTrip)
{
    OccupancyGrid grid(7, 5, 0.5);
    grid.setOrigin({-1.0, 2.0, 0.0});
    auto space = grid.makeStateSpace();
    EXPECT_EQ(space->getDimension(), 2U);
    EXPECT_DOUBLE_EQ(space->getBounds().low[0], -1.0);
    EXPECT_DOUBLE_EQ(space->getBounds().high[0], 2.5);
    EXPECT_DOUBLE_EQ(space->getBounds().high[1], 4.5);
    ob::ScopedState<> s(space);
    for (int y = 0; y < 5; ++y)
        for (int x = 0; x < 7; ++x)
        {
            grid.cellCentre({x, y, 0}, s.get());
            const auto back = grid.cellAt(s.get());
            ASSERT_TRUE(back.has_value());
            EXPECT_EQ(*back, (Cell{x, y, 0}));
        }
    const double outside[2] = {2.6, 3.0};
    EXPECT_FALSE(grid.cellAt(outside).has_value());
}

TEST(OccupancyGrid, ADiagonalNeedsBothOrthogonalNeighboursFree)
{
    // . @      cells (0,0) (1,0)
    // . .            (0,1) (1,1)
    OccupancyGrid grid(2, 2);
    grid.setBlocked({1, 0, 0}, true);
    const double c00[2] = {0.5, 0.5};
    const double c11[2] = {1.5, 1.5};
    const double c01[2] = {0.5, 1.5};
    EXPECT_FALSE(grid.isSegmentFree(c00, c11)) << "(1,0) is blocked: the diagonal would cut its corner";
    EXPECT_TRUE(grid.isSegmentFree(c00, c01));
    EXPECT_TRUE(grid.isSegmentFree(c01, c11));
    // Two blocked cells meeting only at a corner: the diagonal between the free ones touches both at one point.
    OccupancyGrid corners(2, 2);
    corners.setBlocked({1, 0, 0}, true);
    corners.setBlocked({0, 1, 0}, true);
    EXPECT_FALSE(corners.isSegmentFree(c00, c11));
    // Off the lattice too: a segment grazing the blocked cell's corner touches it; one that passes clear does not.
    const double a[2] = {0.2, 0.0};
    const double b[2] = {0.9, 1.9};
    EXPECT_TRUE(grid.isSegmentFree(a, b));
    const double cornerStart[2] = {0.0, 2.0};
    const double cornerEnd[2] = {2.0, 0.0};  // passes exactly through (1, 1), a corner of blocked (1, 0)
    EXPECT_FALSE(grid.isSegmentFree(cornerStart, cornerEnd));
}

TEST(OccupancyGrid, ThreeDimensionalMovesNeedTheirWholeBlockFree)
{
    OccupancyGrid grid(3, 3, 3);
    grid.setBlocked({1, 0, 1}, true);
    const double a[3] = {0.5, 0.5, 0.5};
    const double b[3] = {1.5, 1.5, 1.5};  // the 2x2x2 block from (0,0,0) holds (1,0,1)
    const double c[3] = {0.5, 1.5, 1.5};  // its 1x2x2 block does not
    EXPECT_FALSE(grid.isSegmentFree(a, b));
    EXPECT_TRUE(grid.isSegmentFree(a, c));
    const double inBlocked[3] = {1.5, 0.5, 1.5};
    EXPECT_FALSE(grid.isPointFree(inBlocked));
    const double onFace[3] = {1.0, 0.5, 1.5};  // on the blocked cell's face: touching counts
    EXPECT_FALSE(grid.isPointFree(onFace));
}

TEST(OccupancyGrid, MotionValidatorReportsTheLastValidFraction)
{
    auto grid = std::make_shared<OccupancyGrid>(4, 1);
    grid->setBlocked({2, 0, 0}, true);
    const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(grid);
    ob::ScopedState<> a(si->getStateSpace());
    ob::ScopedState<> b(si->getStateSpace());
    grid->cellCentre({0, 0, 0}, a.get());
    grid->cellCentre({3, 0, 0}, b.get());
    ob::ScopedState<> last(si->getStateSpace());
    std::pair<ob::State *, double> lastValid{last.get(), 0.0};
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), lastValid));
    EXPECT_NEAR(lastValid.second, 1.5 / 3.0, 1e-6) << "x = 2 is where the blocked cell begins";
    EXPECT_NEAR(last[0], 2.0, 1e-6);
}

// ---- The readers: located errors ----------------------------------------------------------------------------

std::string mapError(const std::string &text)
{
    std::istringstream in(text);
    try
    {
        pp::movingai::parseMap(in, "crop.map");
    }
    catch (const pp::GridFileError &e)
    {
        return e.what();
    }
    return "no error";
}

TEST(MovingAiReader, ReadsTheArenaMapAndItsScenarios)
{
    const OccupancyGrid arena = pp::movingai::readMap(dataFile("arena.map"));
    EXPECT_EQ(arena.width(), 49);
    EXPECT_EQ(arena.height(), 49);
    const auto scenarios = pp::movingai::readScenarios(dataFile("arena.map.scen"));
    EXPECT_EQ(scenarios.size(), 130U);
    EXPECT_NO_THROW(pp::movingai::checkScenarios(scenarios, arena, "arena.map.scen"));
}

TEST(MovingAiReader, ErrorsNameTheFileAndLine)
{
    EXPECT_EQ(mapError("type octile\nheight 2\nwidth 3\nmap\n...\n..\n"),
              "crop.map:6: row 1 has 2 cells, the header says width 3");
    EXPECT_EQ(mapError("type octile\nheight 1\nwidth 3\nmap\n.x.\n"),
              "crop.map:5: unknown terrain 'x' in column 1 (known: . G S free, @ O T W blocked)");
    EXPECT_EQ(mapError("type octile\nheight 1\nmap\n...\n"), "crop.map:3: the header has no 'width' line");
    EXPECT_EQ(mapError("type octile\nheight 2\nwidth 1\nmap\n.\n"), "crop.map: the file ends after 1 of 2 rows");
    EXPECT_EQ(mapError("type octile\nheight 1\nwidth 1\nmap\n.\n@\n"),
              "crop.map:6: more rows than the header's height 1");
    EXPECT_EQ(mapError("type octile\nheight -4\n"),
              "crop.map:2: height must be a whole number from 1 to 65536, got '-4'");

    std::istringstream scen("version 1\n0\tarena.map\t49\t49\t1\t2\t3\tfour\t5.0\n");
    try
    {
        pp::movingai::parseScenarios(scen, "arena.scen");
        ADD_FAILURE() << "a bad goal y was read";
    }
    catch (const pp::GridFileError &e)
    {
        EXPECT_EQ(e.line(), 2);
        EXPECT_STREQ(e.what(), "arena.scen:2: goal y must be a whole number >= 0, got 'four'");
    }
    EXPECT_THROW(pp::movingai::readMap(dataFile("no_such.map")), pp::GridFileError);
}

// ---- The hazard: a sampling motion check cannot see a corner ------------------------------------------------

TEST(GridHazard, SamplingCutsCornersOnTheArenaMapTheGridValidatorDoesNot)
{
    // The set-up examples/plan2d had before the grid helper: a validity checker only, so OMPL's sampling
    // DiscreteMotionValidator checks motions. On the 49x49 arena map a diagonal move (length √2) is sampled at
    // 1/3 and 2/3 of it (1 % of the space's extent, 0.69, per step), never at its midpoint, the one point where it
    // touches a blocked corner cell: paths come back through corners Moving AI forbids, shorter than the optimum
    // (13 of the 130 queries, with check_substeps 1, 3 or 10). This is the documented wrong
    // set-up (plugins/README.md, "Grids"); the grid helper's exact validator is the right one.
    const auto arena = std::make_shared<OccupancyGrid>(pp::movingai::readMap(dataFile("arena.map")));
    const auto scenarios = pp::movingai::readScenarios(dataFile("arena.map.scen"));

    auto sampling = std::make_shared<ob::SpaceInformation>(arena->makeStateSpace());
    sampling->setStateValidityChecker(std::make_shared<pp::OccupancyGridValidityChecker>(sampling.get(), arena));
    sampling->setup();
    const ob::SpaceInformationPtr exact = pp::makeGridSpaceInformation(arena);

    const char *substeps[3] = {"1", "3", "10"};
    int shorter[3] = {0, 0, 0};
    for (const auto &s : scenarios)
    {
        for (const int i : {0, 1, 2})
        {
            const GridSolve wrong = solveOnGrid(sampling, *arena, s.start, s.goal, "auto", substeps[i]);
            ASSERT_EQ(wrong.status, ob::PlannerStatus::EXACT_SOLUTION) << "line " << s.line;
            if (wrong.length < s.optimalLength - 1e-6)
                ++shorter[i];
        }
        const GridSolve right = solveOnGrid(exact, *arena, s.start, s.goal, "auto");
        ASSERT_EQ(right.status, ob::PlannerStatus::EXACT_SOLUTION) << "line " << s.line;
        EXPECT_NEAR(right.length, s.optimalLength, 1e-6) << "line " << s.line;
    }
    std::cout << "sampling set-up, shorter than optimal: " << shorter[0] << " of 130 with check_substeps 1, "
              << shorter[1] << " with 3, " << shorter[2] << " with 10 (the default)\n";
    for (const int i : {0, 1, 2})
        EXPECT_GE(shorter[i], 10) << "check_substeps " << substeps[i];
}

// ---- The lattice heuristics against the optimum and a reference A* -------------------------------------------

TEST(GridHeuristics, ArenaQueriesAreOptimalWithEveryHeuristicAndAutoExpandsLikeOctileAStar)
{
    const auto arena = std::make_shared<OccupancyGrid>(pp::movingai::readMap(dataFile("arena.map")));
    const auto scenarios = pp::movingai::readScenarios(dataFile("arena.map.scen"));
    const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(arena);
    pathlab::bench::ReferenceAStar reference(*arena);
    std::size_t referenceExpansions = 0;
    std::size_t autoExpansions = 0;
    std::size_t euclideanExpansions = 0;
    for (const auto &s : scenarios)
    {
        const pathlab::bench::ReferenceResult r = reference.search(s.start, s.goal);
        ASSERT_TRUE(r.found);
        EXPECT_NEAR(r.cost, s.optimalLength, 1e-6) << "the reference A* itself, line " << s.line;
        referenceExpansions += r.expansions;
        for (const std::string heuristic : {"auto", "euclidean", "octile"})
        {
            const GridSolve g = solveOnGrid(si, *arena, s.start, s.goal, heuristic);
            ASSERT_EQ(g.status, ob::PlannerStatus::EXACT_SOLUTION) << heuristic << " line " << s.line;
            EXPECT_NEAR(g.length, s.optimalLength, 1e-6) << heuristic << " line " << s.line;
            if (heuristic == "auto")
                autoExpansions += g.expansions;
            else if (heuristic == "euclidean")
                euclideanExpansions += g.expansions;
        }
    }
    std::cout << "arena, 130 queries: expansions reference (octile) " << referenceExpansions << ", AStar auto "
              << autoExpansions << ", AStar euclidean " << euclideanExpansions << "\n";
    EXPECT_LE(static_cast<double>(autoExpansions), 1.15 * static_cast<double>(referenceExpansions));
    EXPECT_LT(autoExpansions, euclideanExpansions);
}

TEST(GridHeuristics, GeneratedMapsMatchTheReferenceAStar)
{
    // One long query per generated 512² map (maze corridors 1 and 4 wide, 25 % random): enough to catch a wrong cost
    // or a heuristic that overestimates, quick enough for the sanitizer tree. bench_grid runs 20 per map and reports
    // both planners' total lengths.
    for (const pathlab::test::GeneratedMap &m : pathlab::test::generatedMaps(1))
    {
        const auto grid = std::make_shared<OccupancyGrid>(m.grid);
        const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(grid);
        pathlab::bench::ReferenceAStar reference(*grid);
        for (const pathlab::test::GridQuery &q : m.queries)
        {
            const pathlab::bench::ReferenceResult r = reference.search(q.start, q.goal);
            ASSERT_TRUE(r.found) << m.name;
            const GridSolve g = solveOnGrid(si, *grid, q.start, q.goal, "auto");
            ASSERT_EQ(g.status, ob::PlannerStatus::EXACT_SOLUTION) << m.name;
            EXPECT_NEAR(g.length, r.cost, 1e-6) << m.name;
            EXPECT_LE(static_cast<double>(g.expansions), 1.15 * static_cast<double>(r.expansions)) << m.name;
        }
    }
}

TEST(GridHeuristics, AutoPicksManhattanOnAxisNeighboursAndEuclideanWithAnyAngle)
{
    const auto arena = std::make_shared<OccupancyGrid>(pp::movingai::readMap(dataFile("arena.map")));
    const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(arena);
    const auto scenarios = pp::movingai::readScenarios(dataFile("arena.map.scen"));
    const auto &s = scenarios.back();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> a(si->getStateSpace());
    ob::ScopedState<> b(si->getStateSpace());
    arena->cellCentre(s.start, a.get());
    arena->cellCentre(s.goal, b.get());
    pdef->setStartAndGoalStates(a, b);
    pp::AStar planner(si);
    planner.setProblemDefinition(pdef);
    ASSERT_TRUE(planner.params().setParam("any_angle", "0"));
    ASSERT_TRUE(planner.params().setParam("neighbors", "axis"));
    ASSERT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.getEffectiveHeuristic(), pp::AStarHeuristic::Manhattan);
    // 4-connected: the path is a Manhattan path, never shorter than the 8-connected optimum.
    EXPECT_GE(pdef->getSolutionPath()->length(), s.optimalLength - 1e-9);
    pdef->clearSolutionPaths();
    planner.clear();
    ASSERT_TRUE(planner.params().setParam("any_angle", "1"));
    ASSERT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.getEffectiveHeuristic(), pp::AStarHeuristic::Euclidean);
}

// ---- The lattice AStar used: getPlannerData() --------------------------------------------------------------

TEST(GridLattice, PlannerDataShowsTheCellLatticeAndHowItWasChosen)
{
    const auto grid = std::make_shared<OccupancyGrid>(pathlab::test::makeRandomMap(512, 25, 25));
    const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(grid);
    pp::AStar planner(si);
    {
        ob::PlannerData before(si);
        planner.getPlannerData(before);
        EXPECT_EQ(before.properties["lattice_steps"], "1 1");
        EXPECT_EQ(before.properties["lattice_rule"], "resolution 0: the occupancy grid's cell size");
    }
    // The same map without the grid helper's checker: 1 % of the extent, 5.12 cells, not the map's grid.
    auto plain = std::make_shared<ob::SpaceInformation>(grid->makeStateSpace());
    plain->setStateValidityChecker([](const ob::State *) { return true; });
    plain->setup();
    pp::AStar onPlain(plain);
    ob::PlannerData data(plain);
    onPlain.getPlannerData(data);
    EXPECT_EQ(data.properties["lattice_steps"], "5.12 5.12");
    EXPECT_EQ(data.properties["lattice_rule"], "resolution 0: 1% of each dimension's extent");
}

// ---- Statuses and parameters --------------------------------------------------------------------------------

TEST(PlannerParameters, SetParamReturnsFalseOnAValueTheSetterRefuses)
{
    const auto grid = std::make_shared<OccupancyGrid>(8, 8);
    const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(grid);
    pp::AStar astar(si);
    ob::ParamSet &p = astar.params();
    for (const auto &[name, value] : std::vector<std::pair<std::string, std::string>>{
             {"neighbors", "bogus"},
             {"heuristic", "bogus"},
             {"resolution", "-1"},
             {"resolution", "1.5x"},
             {"resolution", "nan"},
             {"resolutions", "1 -2"},
             {"check_substeps", "0"},
             {"check_substeps", "33"},
             {"check_substeps", "-1"},
             {"goal_samples", "0"},
             {"heuristic_weight", "-0.5"},
             {"any_angle", "yes"},
             {"lazy_edges", "2"},
         })
    {
        // No lambda here: clang 14 cannot capture a structured binding.
        std::string before;
        p.getParam(name, before);
        EXPECT_FALSE(p.setParam(name, value)) << name << " = " << value;
        std::string after;
        p.getParam(name, after);
        EXPECT_EQ(after, before) << name << " changed on a refused value";
    }
    EXPECT_TRUE(p.setParam("neighbors", "axis"));
    EXPECT_TRUE(p.setParam("heuristic", "manhattan"));
    EXPECT_TRUE(p.setParam("resolution", "0.5"));
    EXPECT_TRUE(p.setParam("check_substeps", "32"));
    EXPECT_TRUE(p.setParam("any_angle", "false"));
    EXPECT_EQ(astar.getHeuristic(), "manhattan");
    EXPECT_EQ(astar.getCheckSubsteps(), 32U);

    pp::Bezier bezier(si);
    EXPECT_FALSE(bezier.params().setParam("nodes", "1"));
    EXPECT_FALSE(bezier.params().setParam("segment_degree", "9"));
    EXPECT_TRUE(bezier.params().setParam("nodes", "40"));
    pp::BezierPaper paper(si);
    EXPECT_FALSE(paper.params().setParam("resolution", "0"));
    EXPECT_FALSE(paper.params().setParam("endpoint_tolerance", "-1"));
    pp::WorkspaceAStar workspace(si, nullptr);
    EXPECT_FALSE(workspace.params().setParam("resolution", "-1"));
    EXPECT_FALSE(workspace.params().setParam("workspace_min_x", "inf"));
    EXPECT_TRUE(workspace.params().setParam("workspace_min_x", "-2.5"));
}

// Issue 18 found Bezier refusing SE(2) with TIMEOUT; since issue 15 its joint-space curves take SO(2) angles the
// short way round, so SE(2) is a space it plans in, and a space it cannot take (SO(3)) is refused as unsupported.
TEST(PlannerStatuses, BezierPlansInSE2TheShortWayRoundAndRefusesSO3AsUnsupported)
{
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0.0);
    bounds.setHigh(10.0);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SE2StateSpace> a(space);
    ob::ScopedState<ob::SE2StateSpace> b(space);
    a->setXY(1.0, 1.0);
    a->setYaw(3.0);
    b->setXY(9.0, 9.0);
    b->setYaw(-3.0);
    pdef->setStartAndGoalStates(a, b);
    pp::Bezier planner(si);
    planner.setProblemDefinition(pdef);
    ASSERT_EQ(planner.solve(seconds(1.0)), ob::PlannerStatus::EXACT_SOLUTION) << planner.lastReport().message;
    auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
    ASSERT_TRUE(path->check());
    // The yaw turns 2*pi - 6 = 0.28 rad through +-pi, not 6 rad through 0.
    double turned = 0.0;
    for (std::size_t i = 1; i < path->getStateCount(); ++i)
    {
        const double from = path->getState(i - 1)->as<ob::SE2StateSpace::StateType>()->getYaw();
        const double to = path->getState(i)->as<ob::SE2StateSpace::StateType>()->getYaw();
        turned += std::abs(std::remainder(to - from, 2.0 * M_PI));
    }
    EXPECT_NEAR(turned, 2.0 * M_PI - 6.0, 1e-6);

    auto rotations = std::make_shared<ob::SO3StateSpace>();
    auto rsi = std::make_shared<ob::SpaceInformation>(rotations);
    rsi->setStateValidityChecker([](const ob::State *) { return true; });
    rsi->setup();
    auto rpdef = std::make_shared<ob::ProblemDefinition>(rsi);
    ob::ScopedState<ob::SO3StateSpace> r0(rotations), r1(rotations);
    r0->setIdentity();
    r1->setAxisAngle(0.0, 0.0, 1.0, 1.0);
    rpdef->setStartAndGoalStates(r0, r1);
    pp::Bezier refusing(rsi);
    refusing.setProblemDefinition(rpdef);
    EXPECT_EQ(refusing.solve(seconds(1.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(refusing.lastReport().outcome, pp::SolveOutcome::UnsupportedProblem);
    EXPECT_NE(refusing.lastReport().message.find("need a space of real vectors and SO2 angles"), std::string::npos)
        << refusing.lastReport().message;
}

TEST(PlannerStatuses, NoPathOnTheGridIsAbortNoPathAtResolution)
{
    auto grid = std::make_shared<OccupancyGrid>(5, 5);
    for (int y = 0; y < 5; ++y)
        grid->setBlocked({2, y, 0}, true);  // a wall across the map
    const ob::SpaceInformationPtr si = pp::makeGridSpaceInformation(grid);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> a(si->getStateSpace());
    ob::ScopedState<> b(si->getStateSpace());
    grid->cellCentre({0, 0, 0}, a.get());
    grid->cellCentre({4, 4, 0}, b.get());
    pdef->setStartAndGoalStates(a, b);
    pp::AStar planner(si);
    planner.setProblemDefinition(pdef);
    EXPECT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.lastReport().outcome, pp::SolveOutcome::NoPathAtResolution);
    EXPECT_STREQ(pp::toString(planner.lastReport().outcome), "no path at this resolution");
}

}  // namespace
