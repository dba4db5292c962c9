// The words PathLab prints for statuses (StatusWords.h): OMPL's, except ABORT, which OMPL 1.5.2 cannot name.
#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "pathlab/core/StatusWords.h"
#include "pathlab/planners/AStar.h"

namespace ob = ompl::base;
using pathlab::core::outcomeWords;
using pathlab::core::statusWords;

TEST(StatusWords, AbortIsNamedWithTheOutcomeOtherStatusesAreOmpls)
{
    EXPECT_EQ(statusWords(ob::PlannerStatus::EXACT_SOLUTION), "Exact solution");
    EXPECT_EQ(statusWords(ob::PlannerStatus::TIMEOUT, "ignored for statuses OMPL names"), "Timeout");
    EXPECT_EQ(statusWords(ob::PlannerStatus::ABORT), "Abort");
    EXPECT_EQ(statusWords(ob::PlannerStatus::ABORT, "no path at this resolution"), "Abort: no path at this resolution");
    EXPECT_NE(statusWords(ob::PlannerStatus::ABORT), statusWords(ob::PlannerStatus::UNKNOWN));
}

TEST(StatusWords, OutcomeWordsComeFromPathLabsPlannersOnly)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    ompl::geometric::RRTConnect stock(si);
    EXPECT_EQ(outcomeWords(stock), "");
    pathlab::planners::AStar astar(si);
    EXPECT_EQ(outcomeWords(astar), "") << "no solve yet: no outcome";
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space), goal(space);
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    pdef->setStartAndGoalStates(start, goal);
    astar.setProblemDefinition(pdef);
    astar.setup();
    ASSERT_EQ(astar.solve(ob::timedPlannerTerminationCondition(5.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(outcomeWords(astar), "exact solution");
}
