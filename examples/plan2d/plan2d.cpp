// Solves 2D problems with PathLab's planners through OMPL's SimpleSetup, exactly as with any OMPL planner:
// - the unit square with a box in the middle, with AStar and Bezier and your own validity checker;
// - an occupancy grid (a Moving AI .map file, or a small map built in) with AStar on the grid's cells, set up with
//   the OccupancyGrid helper: its exact motion validator keeps diagonal moves from cutting corners, which OMPL's
//   sampling motion check cannot promise on a grid (plugins/README.md, "Grids").
// Usage: plan2d [MAP.map START_X START_Y GOAL_X GOAL_Y]
// Exit status: 0 when every planner found an exact solution whose path passes PathGeometric::check(), 1 otherwise,
// 2 on bad arguments or an unreadable map.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <memory>
#include <sstream>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pathlab/planners/AStar.h>
#include <pathlab/planners/Bezier.h>
#include <pathlab/planners/MovingAi.h>
#include <pathlab/planners/OccupancyGrid.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{

// The obstacle: a box from (0.4, 0.2) to (0.6, 0.8); start and goal on either side of it.
bool isFree(const ob::State *state)
{
    const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
    const double x = s->values[0], y = s->values[1];
    return !(x >= 0.4 && x <= 0.6 && y >= 0.2 && y <= 0.8);
}

bool solveWith(const ob::PlannerPtr &planner, og::SimpleSetup &ss)
{
    ss.clear();
    ss.setPlanner(planner);
    // A timed condition rather than solve(double): no monitoring thread, so sub-millisecond times are honest.
    ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(5.0));
    const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
    const bool valid = exact && ss.getSolutionPath().check();
    std::printf("%-8s %-16s time %.6f s, length %.4f, %zu states, path check %s\n", planner->getName().c_str(),
                status.asString().c_str(), ss.getLastPlanComputationTime(), exact ? ss.getSolutionPath().length() : 0.0,
                exact ? ss.getSolutionPath().getStateCount() : 0, valid ? "passed" : "FAILED");
    return valid;
}

// A small map in Moving AI's format: two rooms joined by a door, and pairs of blocked cells that meet only at a
// corner, which a sampling motion check lets diagonal moves slip through.
const char *kBuiltInMap =
    "type octile\n"
    "height 8\n"
    "width 12\n"
    "map\n"
    "............\n"
    "..@.....@...\n"
    "...@...@....\n"
    "@@@@@.@@@@@@\n"
    "....@.@.....\n"
    "...@...@....\n"
    "..@.....@...\n"
    "............\n";

bool solveOnGrid(const pathlab::planners::OccupancyGrid &map, pathlab::planners::OccupancyGrid::Cell from,
                 pathlab::planners::OccupancyGrid::Cell to)
{
    namespace pp = pathlab::planners;
    auto grid = std::make_shared<pp::OccupancyGrid>(map);
    og::SimpleSetup ss(grid->makeStateSpace());
    pp::useOccupancyGrid(*ss.getSpaceInformation(), grid);  // validity checker and exact motion validator
    ob::ScopedState<> start(ss.getStateSpace()), goal(ss.getStateSpace());
    grid->cellCentre(from, start.get());  // lattice nodes are cell centres: start at one
    grid->cellCentre(to, goal.get());
    ss.setStartAndGoalStates(start, goal);
    auto astar = std::make_shared<pp::AStar>(ss.getSpaceInformation());
    astar->setAnyAngle(false);  // moves between neighbouring cells only; the resolution defaults to the cell size
    std::printf("grid %dx%d, (%d, %d) to (%d, %d):\n", grid->width(), grid->height(), from.x, from.y, to.x, to.y);
    const bool ok = solveWith(astar, ss);
    std::printf("         heuristic %s, %zu expansions\n", pp::AStar::toString(astar->getEffectiveHeuristic()),
                astar->getExpansionCount());
    return ok;
}

}  // namespace

int main(int argc, char **argv)
{
    namespace pp = pathlab::planners;
    if (argc != 1 && argc != 6)
    {
        std::fprintf(stderr, "usage: %s [MAP.map START_X START_Y GOAL_X GOAL_Y]\n", argv[0]);
        return 2;
    }
    pp::OccupancyGrid map;
    pp::OccupancyGrid::Cell from{0, 7, 0};
    pp::OccupancyGrid::Cell to{11, 0, 0};
    try
    {
        if (argc == 6)
        {
            map = pp::movingai::readMap(argv[1]);
            from = {std::atoi(argv[2]), std::atoi(argv[3]), 0};
            to = {std::atoi(argv[4]), std::atoi(argv[5]), 0};
        }
        else
        {
            std::istringstream text(kBuiltInMap);
            map = pp::movingai::parseMap(text, "built-in map");
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "plan2d: %s\n", e.what());
        return 2;
    }
    if (map.isBlocked(from) || map.isBlocked(to))
    {
        std::fprintf(stderr, "plan2d: start and goal must be free cells of the map\n");
        return 2;
    }

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);  // Bezier samples with OMPL's RNG: fix the seed for a repeatable run

    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(isFree);
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.1;
    start[1] = 0.5;
    goal[0] = 0.9;
    goal[1] = 0.5;
    ss.setStartAndGoalStates(start, goal);

    auto astar = std::make_shared<pathlab::planners::AStar>(ss.getSpaceInformation());
    astar->setResolution(0.01);   // lattice step (0 derives it from the space)
    astar->setNeighbors("full");  // 8-connected in the plane
    auto bezier = std::make_shared<pathlab::planners::Bezier>(ss.getSpaceInformation());
    bezier->params().setParam("segment_degree", "3");  // parameters also work by name, as in OMPL

    std::printf("unit square with a box:\n");
    const bool astarOk = solveWith(astar, ss);
    const bool bezierOk = solveWith(bezier, ss);
    const bool gridOk = solveOnGrid(map, from, to);
    return astarOk && bezierOk && gridOk ? 0 : 1;
}
