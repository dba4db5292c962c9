// BezierSmoother: another planner's path made smooth and collision-free, as a third-party OMPL program uses it
// (OMPL + the plugin library only).
#include <memory>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "BezierTestSupport.h"
#include "pathlab/planners/BezierSmoother.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::test;
using namespace pathlab::planners;

TEST(BezierSmoothing, JaggedPathBecomesAValidC2Curve)
{
    const Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.2, "ball"}},
                                  {{Eigen::Vector2d(0.15, 0.55), Eigen::Vector2d(0.3, 0.95), "box"}},
                                  Eigen::Vector2d(0.05, 0.05), Eigen::Vector2d(0.95, 0.95));
    // A jagged path: RRT-Connect with a short range, no simplification.
    auto rrt = std::make_shared<og::RRTConnect>(p.si);
    rrt->setRange(0.05);
    rrt->setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(*rrt, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric jagged = solutionOf(p);
    ASSERT_GT(jagged.getStateCount(), 10u);

    for (bool shortcut : {true, false})
    {
        BezierSmoother smoother(p.si);
        BezierSettings settings;
        settings.shortcut = shortcut;
        smoother.setSettings(settings);
        og::PathGeometric smooth(p.si);
        ASSERT_EQ(smoother.smooth(jagged, smooth, 1.0), ob::PlannerStatus::EXACT_SOLUTION)
            << smoother.lastFailure().message;
        EXPECT_TRUE(recheck(p, smooth)) << "shortcut " << shortcut;
        EXPECT_EQ(smoother.lastStats().method, BezierMethod::Smoothing);
        EXPECT_EQ(smoother.lastReport().outcome, SolveOutcome::ExactSolution);
        const auto &curve = smoother.lastCurve();
        ASSERT_GT(curve.segmentCount(), 0u);
        for (std::size_t j = 0; j + 1 < curve.segmentCount(); ++j)
            EXPECT_GE(curve.continuityAt(j, 2, 1e-7), 2);
    }
}

TEST(BezierSmoothing, APathItCannotTakeIsUnsupportedNotTimeout)
{
    const Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.2, "ball"}}, {},
                                  Eigen::Vector2d(0.05, 0.05), Eigen::Vector2d(0.95, 0.95));
    BezierSmoother smoother(p.si);
    og::PathGeometric output(p.si);
    og::PathGeometric single(p.si, p.pdef->getStartState(0));
    EXPECT_EQ(smoother.smooth(single, output, 1.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(smoother.lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_NE(smoother.lastReport().message.find("at least two states"), std::string::npos);
    // Straight through the ball: its one edge is invalid.
    og::PathGeometric through(p.si, p.pdef->getStartState(0), p.pdef->getGoal()->as<ob::GoalState>()->getState());
    EXPECT_EQ(smoother.smooth(through, output, 1.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(smoother.lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_EQ(smoother.lastFailure().kind, BezierFailureKind::InvalidInput);
    EXPECT_NE(smoother.lastFailure().message.find("edge 0-1"), std::string::npos) << smoother.lastFailure().message;
}
