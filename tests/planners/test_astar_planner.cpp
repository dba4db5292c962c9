// Acceptance tests of AStar as an OMPL planner (issue 3): solve/clear/solve, no path at this resolution, approximate
// solutions, the termination condition, outcomes and their reports, never throwing, SO2 and SE2 wrap-around, goal
// types, several start states and parameters. Known answers and the paper's cases are in test_astar.cpp.
//
// Links pathlab::planners only, as a third-party OMPL program would.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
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

#include "PlannerTestHelpers.h"
#include "pathlab/planners/AStar.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::planners;
using namespace pathlab::test;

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
    // A value the setter refuses leaves the setting as it was, and setParam() says so (issue 18).
    EXPECT_FALSE(planner.setCheckSubsteps(0));
    EXPECT_EQ(planner.getCheckSubsteps(), 4U);
    EXPECT_FALSE(planner.params().setParam("check_substeps", "0"));
    EXPECT_FALSE(planner.params().setParam("neighbors", "bogus"));
    EXPECT_EQ(planner.getNeighbors(), "axis");
    EXPECT_TRUE(planner.params().setParam("neighbors", "auto"));
    EXPECT_EQ(planner.getNeighbors(), "auto");
    EXPECT_EQ(planner.getName(), "AStar");
    EXPECT_EQ(planner.getSpecs().recognizedGoal, ob::GOAL_ANY);
    EXPECT_TRUE(planner.getSpecs().approximateSolutions);
    EXPECT_FALSE(planner.getSpecs().optimizingPaths);
}

}  // namespace
