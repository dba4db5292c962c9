// Solves a 2D problem (the unit square with a box in the middle) with PathLab's AStar and Bezier planners
// through OMPL's SimpleSetup, exactly as with any OMPL planner.
// Exit status: 0 when both planners found an exact solution whose path passes PathGeometric::check(), 1 otherwise.
#include <cstdio>
#include <memory>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pathlab/planners/AStar.h>
#include <pathlab/planners/Bezier.h>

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

}  // namespace

int main()
{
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

    const bool astarOk = solveWith(astar, ss);
    const bool bezierOk = solveWith(bezier, ss);
    return astarOk && bezierOk ? 0 : 1;
}
