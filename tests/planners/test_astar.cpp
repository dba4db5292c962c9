// Acceptance tests of AStar (issue 3): known answers (Dijkstra, Moving AI optimal lengths, visibility graphs), the
// paper's cases and 5-joint chains under an independent re-check of every returned path, and the dense check. AStar
// as an OMPL planner (ptc, solve/clear/solve, outcomes, goal types, parameters) is test_astar_planner.cpp; GridAStar
// and WorkspaceAStar have programs of their own (test_grid_astar.cpp, test_workspace_astar.cpp).
//
// Links pathlab::planners only, as a third-party OMPL program would.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/goals/GoalState.h>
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
// Known answers: Dijkstra, Moving AI
// ---------------------------------------------------------------------------------------------------------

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
                expectPassesTenfoldRecheck(p, path);
                const double shortest = visibilityGraphLength(p.rects, c.start, c.goal);
                EXPECT_LE(path.length(), (anyAngle ? 1.01 : 1.0824) * shortest + (anyAngle ? 0.0 : 2.0));
            }
}

TEST(PaperCases, WithoutDenseChecksTheRecheckFails)
{
    // The control for the test above (and WorkspaceAStar's in test_workspace_astar.cpp): check_substeps 1
    // (checkMotion() alone) returns paths that fail the re-check on these cases, so the dense check is what makes
    // them pass.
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
    // the first N = 8 problems with heuristic_weight 2 (bounded-suboptimal; typically 10–800 ms each), and two of
    // them with the defaults. The 60 s limit only stops a hang: this is not a speed test (bench_astar_arm is), and
    // on a loaded 2-core machine a 5 s limit failed it. Every path passes the 10x re-check with the exact validity function.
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
        const ob::PlannerStatus status = planner->solve(seconds(60.0 * PATHLAB_TEST_TIME_SCALE));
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

}  // namespace
