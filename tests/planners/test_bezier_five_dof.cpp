// The Bezier planner on five degrees of freedom, the class of problem that used to time out, as a third-party
// OMPL program uses it: OMPL + the plugin library only.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "BezierTestSupport.h"
#include "FiveLinkChain.h"
#include "pathlab/planners/Bezier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::test;
using pathlab::planners::Bezier;
using pathlab::planners::ToolKinematics;

// ---- Five degrees of freedom: the class of problem that used to time out ---------------------------------
//
// The 5-joint Lab-Volt arm made the planner slow or time out: workspace curves needed inverse kinematics at
// every node and drifted around the arm's free joints, and its piecewise fits never converged. These problems
// have the same shape without PathLab's core: a planar 5-link chain with tool kinematics (more joints than
// tool coordinates) among discs, and a 5-D box with a wall that leaves one narrow window.

namespace
{

/// Counts validity checks, to compare the planners' work independently of the machine's load.
class CountingChecker : public ob::StateValidityChecker
{
public:
    CountingChecker(const ob::SpaceInformationPtr &si, std::function<bool(const double *)> free)
      : ob::StateValidityChecker(si), free_(std::move(free))
    {
    }
    bool isValid(const ob::State *state) const override
    {
        ++count_;
        return free_(state->as<ob::RealVectorStateSpace::StateType>()->values);
    }
    bool isFree(const double *q) const
    {
        return free_(q);
    }
    mutable std::size_t count_ = 0;

private:
    std::function<bool(const double *)> free_;
};

struct FiveDofProblem
{
    std::string name;
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    std::shared_ptr<CountingChecker> checker;
    std::shared_ptr<ToolKinematics> kinematics;  // set for the chain
    Eigen::VectorXd start, goal;
};

FiveDofProblem makeFiveDof(std::string name, const Eigen::VectorXd &lo, const Eigen::VectorXd &hi,
                           std::function<bool(const double *)> free, const Eigen::VectorXd &start,
                           const Eigen::VectorXd &goal, double resolution)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(5);
    ob::RealVectorBounds bounds(5);
    for (int i = 0; i < 5; ++i)
    {
        bounds.setLow(i, lo[i]);
        bounds.setHigh(i, hi[i]);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<CountingChecker>(si, std::move(free));
    si->setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(resolution);
    si->setup();
    return {std::move(name), si, startAndGoal(si, start, goal), checker, nullptr, start, goal};
}

/// The chain among five discs around it (FiveLinkChain.h); random but fixed by @p seed (the benchmark's arm
/// scenes).
FiveDofProblem chainAmongDiscs(unsigned int seed)
{
    const ChainProblem chain = chainProblem(seed);
    FiveDofProblem p = makeFiveDof("chain" + std::to_string(seed), Eigen::VectorXd::Constant(5, -M_PI),
                                   Eigen::VectorXd::Constant(5, M_PI), chain.free, chain.start, chain.goal, 0.005);
    p.kinematics = std::make_shared<FiveLinkChain>();
    return p;
}

/// [0, 1]^5 split by a wall 0.1 thick across x0 = 0.5 with one window, 0.3 wide in each of x1…x4 and off the
/// straight start–goal line: every path threads the window.
FiveDofProblem wallWithWindow()
{
    auto free = [](const double *q)
    {
        if (q[0] < 0.45 || q[0] > 0.55)
            return true;
        for (int i = 1; i < 5; ++i)
            if (q[i] < 0.6 || q[i] > 0.9)
                return false;
        return true;
    };
    Eigen::VectorXd start = Eigen::VectorXd::Constant(5, 0.5), goal = Eigen::VectorXd::Constant(5, 0.5);
    start[0] = 0.1;
    goal[0] = 0.9;
    return makeFiveDof("window", Eigen::VectorXd::Zero(5), Eigen::VectorXd::Ones(5), free, start, goal, 0.005);
}

/// Every segment re-checked at a tenth of the resolution with the validity function itself.
::testing::AssertionResult recheckFiveDof(const FiveDofProblem &p, const og::PathGeometric &path)
{
    if ((valuesOf(path.getState(0), 5) - p.start).norm() > 1e-9 ||
        !p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)))
        return ::testing::AssertionFailure() << "path does not join start and goal";
    const double fine = p.si->getStateSpace()->getLongestValidSegmentLength() / 10.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const Eigen::VectorXd a = valuesOf(path.getState(i), 5);
        const Eigen::VectorXd b = valuesOf(path.getState(i + 1), 5);
        const auto n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / fine)));
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::VectorXd q = a + (b - a) * (static_cast<double>(k) / n);
            if (!p.checker->isFree(q.data()))
                return ::testing::AssertionFailure() << "segment " << i << " invalid at " << k << "/" << n;
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace

/// A host's own DiscreteMotionValidator, as PathLab's (which adds a cancel check) is.
class DerivedMotionValidator : public ob::DiscreteMotionValidator
{
public:
    using ob::DiscreteMotionValidator::DiscreteMotionValidator;
};

TEST(BezierFiveDof, ADerivedDiscreteValidatorCostsNoExtraChecks)
{
    // The straight curve in free space: every node is checked once, whether the motion validator is OMPL's
    // DiscreteMotionValidator or derived from it. Bezier once tested the exact type, and on PathLab's arm
    // checked the nodes its probe had checked a second time.
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(5, -1.0), hi = Eigen::VectorXd::Constant(5, 1.0);
    Eigen::VectorXd start(5), goal(5);
    start << -0.8, -0.6, -0.4, -0.2, 0.0;
    goal << 0.8, 0.6, 0.4, 0.2, 0.1;
    std::size_t checks[2] = {0, 0};
    for (const bool derived : {false, true})
    {
        FiveDofProblem p = makeFiveDof(
            "free", lo, hi, [](const double *) { return true; }, start, goal, 0.005);
        if (derived)
        {
            p.si->setMotionValidator(std::make_shared<DerivedMotionValidator>(p.si.get()));
            p.si->setup();
        }
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        p.checker->count_ = 0;
        ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
        checks[derived ? 1 : 0] = p.checker->count_;
        const og::PathGeometric path = solutionOf(p);
        // + 1: OMPL's PlannerInputStates checks the goal once more when it hands it over.
        EXPECT_LE(p.checker->count_, path.getStateCount() + planner.lastStats().fineChecks + 1)
            << (derived ? "derived" : "OMPL's") << " validator";
    }
    EXPECT_EQ(checks[0], checks[1]);
}

TEST(BezierFiveDof, SolvedWithinAFewTimesRrtConnectsChecks)
{
    // N = 20 solves per problem with each planner (solve, clear, solve: the RNG moves on). Bounds: every
    // Bezier solve exact within 1 s and valid at 10x the resolution; the chain's curves are in joint space;
    // Bezier's median number of validity checks at most 6 times RRT-Connect's on the same problem (measured
    // over 6 seeds: 1.2 to 4.8 times, most of it the fine checks that make its paths valid at 10x the
    // resolution, which RRT-Connect's are not asked to be; the code this guards against timed out on the first
    // chain) and its median solve under 50 ms (measured: 0.2 to 1.6 ms).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::vector<FiveDofProblem> problems;
    for (unsigned int seed : {0u, 1u, 2u, 3u})
        problems.push_back(chainAmongDiscs(seed));
    problems.push_back(wallWithWindow());
    for (const FiveDofProblem &p : problems)
    {
        std::vector<double> checks[2];
        std::vector<double> millis;
        for (int planner = 0; planner < 2; ++planner)
        {
            ob::PlannerPtr solver;
            Bezier *bezier = nullptr;
            if (planner == 0)
            {
                auto b = std::make_shared<Bezier>(p.si);
                b->setToolKinematics(p.kinematics);  // nullptr for the box: joint space anyway
                bezier = b.get();
                solver = b;
            }
            else
                solver = std::make_shared<og::RRTConnect>(p.si);
            solver->setProblemDefinition(p.pdef);
            solver->setup();
            for (int run = 0; run < 20; ++run)
            {
                solver->clear();
                p.pdef->clearSolutionPaths();
                const std::size_t before = p.checker->count_;
                const auto t0 = std::chrono::steady_clock::now();
                const ob::PlannerStatus status = solver->solve(ob::timedPlannerTerminationCondition(1.0));
                const double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                checks[planner].push_back(static_cast<double>(p.checker->count_ - before));
                if (planner == 1)
                    continue;
                millis.push_back(ms);
                ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION)
                    << p.name << " run " << run << ": " << bezier->lastFailure().message;
                EXPECT_TRUE(recheckFiveDof(p, solutionOf(p))) << p.name << " run " << run;
                EXPECT_FALSE(bezier->lastCurveInWorkspace()) << p.name;
            }
        }
        auto median = [](std::vector<double> v)
        {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
        };
        std::cout << p.name << ": median checks Bezier " << median(checks[0]) << ", RRTConnect " << median(checks[1])
                  << "; Bezier median " << median(millis) << " ms\n";
        EXPECT_LE(median(checks[0]), 6.0 * median(checks[1])) << p.name;
        EXPECT_LT(median(millis), 50.0 * PATHLAB_TEST_TIME_SCALE) << p.name;
    }
}

namespace
{

/// Runs @p solve with a termination condition that turns true @p after seconds and returns how long solve()
/// took to return after that moment: the time to notice (the planner polls the condition between checks) and
/// to unwind. The best of @p attempts: a loaded machine can deschedule the process at any moment.
template <class Solve>
double reactionTime(double after, Solve &&solve, int attempts = 3, double *worst = nullptr)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < attempts; ++i)
    {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point deadline =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(after));
        const ob::PlannerTerminationCondition ptc([deadline] { return Clock::now() >= deadline; });
        solve(ptc);
        const double reaction = std::chrono::duration<double>(Clock::now() - deadline).count();
        best = std::min(best, reaction);
        if (worst)
            *worst = std::max(*worst, reaction);
    }
    return best;
}

}  // namespace

TEST(BezierPlanner, ReturnsWithinMillisecondsOfTheTermination)
{
    // Checks made slow (20 µs each, ten times an FCL arm check) so that every stage is still running when the
    // condition turns true at 2, 5 or 20 ms: the planner must notice within a few checks wherever it is.
    // Bound: the best of 3 reactions, from the moment the condition turned true to solve()'s return, under 10 ms.
    // Measured (loaded 2-core machine): best 0.02 to 3.9 ms, worst of 3 up to 7 ms. The slowest stage is the
    // joint-space connect search, whose single motion checks (up to range / resolution ≈ 200 states, 4 ms at
    // 20 µs) cannot be interrupted, as in OMPL's RRTConnect; with real 2 µs checks that is 0.4 ms.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (double after : {0.002, 0.005, 0.02})
        for (bool chain : {true, false})
        {
            FiveDofProblem p = chain ? chainAmongDiscs(2) : wallWithWindow();
            auto slow = std::make_shared<CountingChecker>(p.si,
                                                          [checker = p.checker](const double *q)
                                                          {
                                                              const auto until = std::chrono::steady_clock::now() +
                                                                                 std::chrono::microseconds(20);
                                                              while (std::chrono::steady_clock::now() < until)
                                                              {
                                                              }
                                                              return checker->isFree(q);
                                                          });
            p.si->setStateValidityChecker(slow);
            Bezier planner(p.si);
            planner.setToolKinematics(p.kinematics);
            planner.setProblemDefinition(p.pdef);
            planner.setup();
            double worst = 0.0;
            const double reaction = reactionTime(
                after,
                [&](const ob::PlannerTerminationCondition &ptc)
                {
                    planner.clear();
                    p.pdef->clearSolutionPaths();
                    planner.solve(ptc);
                },
                3, &worst);
            std::cout << p.name << ", condition at " << 1000.0 * after << " ms: returned " << 1000.0 * reaction
                      << " ms after it fired (worst of 3: " << 1000.0 * worst << " ms)\n";
            EXPECT_LT(reaction, 0.010 * PATHLAB_TEST_TIME_SCALE)
                << p.name << ": returned " << 1000.0 * reaction << " ms after the condition fired at " << 1000.0 * after
                << " ms";
        }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}
