// The Bezier planner as a third-party OMPL program uses it: OMPL + the plugin library only.
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "BezierTestSupport.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::test;
using namespace pathlab::planners;

// ---- Random cluttered scenes ---------------------------------------------------------------------------

TEST(BezierPlanner, RandomClutteredScenesGiveValidPaths)
{
    // N = 100 scenes (50 in 2D, 50 in 3D), fixed seeds. Bound: every scene solved within 2 s and every
    // returned path valid at a tenth of the planner's resolution.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    int single = 0;
    int piecewise = 0;
    int coarseGrazing = 0;
    for (unsigned int seed = 0; seed < 100; ++seed)
    {
        const Problem p = randomScene(seed);
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        planner.setup();
        const ob::PlannerStatus status = solveFor(planner, 2.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION)
            << "scene " << seed << ": " << planner.lastFailure().message;
        const og::PathGeometric path = solutionOf(p);
        EXPECT_TRUE(recheck(p, path)) << "scene " << seed << " method " << static_cast<int>(planner.lastStats().method);
        // Densified: every segment is one validity check of checkMotion().
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            ASSERT_LE(p.si->distance(path.getState(i), path.getState(i + 1)),
                      p.si->getStateSpace()->getLongestValidSegmentLength() * (1 + 1e-9));
        // Piecewise curves are C2 at every join.
        const auto &curve = planner.lastCurve();
        for (std::size_t j = 0; j + 1 < curve.segmentCount(); ++j)
            ASSERT_GE(curve.continuityAt(j, 2, 1e-7), 2) << "scene " << seed << " join " << j;
        (planner.lastStats().method == BezierMethod::SingleCurve ? single : piecewise)++;

        // With check_substeps = 1 the planner relies on checkMotion() alone: its paths are valid at the space's
        // resolution (PathGeometric::check()), but may graze obstacles between those samples.
        p.pdef->clearSolutionPaths();
        Bezier coarse(p.si);
        coarse.setProblemDefinition(p.pdef);
        coarse.setCheckSubsteps(1);
        ASSERT_EQ(solveFor(coarse, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << seed;
        og::PathGeometric coarsePath = solutionOf(p);
        EXPECT_TRUE(coarsePath.check()) << "scene " << seed;
        coarseGrazing += recheck(p, coarsePath) ? 0 : 1;
    }
    std::cout << "single curve: " << single << ", piecewise: " << piecewise
              << "; with check_substeps = 1, paths failing the 10x re-check: " << coarseGrazing << "/100\n";
}

TEST(BezierPlanner, CertifiedNodesLeaveFineChecksToTheStepsNearContacts)
{
    // The 100 random scenes again, with a validity checker that is also a ValidityCertifier (exact balls of
    // half the space's longest valid segment). Every step of a returned path is then either certified at both
    // ends, so free along its whole length, or fine-checked: the paths pass a 10x re-check, and fine checks go
    // to the few steps near contacts. A checker that certifies nothing gets fine checks on every step.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::size_t fineCertified = 0, fineNever = 0, statesCertified = 0;
    for (unsigned int seed = 0; seed < 100; ++seed)
    {
        for (const bool never : {false, true})
        {
            Problem p = randomScene(seed);
            const auto *plain = dynamic_cast<const SceneChecker *>(p.si->getStateValidityChecker().get());
            ASSERT_NE(plain, nullptr);
            auto certifying = std::make_shared<CertifyingSceneChecker>(
                p.si, plain->spheres(), plain->boxes(), 0.5 * p.si->getStateSpace()->getLongestValidSegmentLength(),
                never);
            p.si->setStateValidityChecker(certifying);
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setup();
            ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << seed;
            const og::PathGeometric path = solutionOf(p);
            EXPECT_TRUE(recheck(p, path)) << "scene " << seed << (never ? " (nothing certified)" : "");
            EXPECT_GT(certifying->calls, 0u);
            const std::size_t fine = planner.lastStats().fineChecks;
            if (never)
            {
                // Every step of the path has had its interior points at check_substeps times the resolution
                // checked (and other curves' steps may have had theirs).
                const double spacing = p.si->getStateSpace()->getLongestValidSegmentLength() /
                                       static_cast<double>(planner.getCheckSubsteps());
                std::size_t interior = 0;
                for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
                    interior += static_cast<std::size_t>(
                                    std::ceil(p.si->distance(path.getState(i), path.getState(i + 1)) / spacing)) -
                                1;
                EXPECT_GE(fine, interior) << "scene " << seed;
                fineNever += fine;
            }
            else
            {
                fineCertified += fine;
                statesCertified += path.getStateCount();
            }
        }
    }
    std::cout << "fine checks: " << fineCertified << " with certificates (" << statesCertified << " path states), "
              << fineNever << " without\n";
    EXPECT_LT(fineCertified * 4, fineNever);

    // certify=0: the certifier is never asked.
    Problem p = randomScene(3);
    const auto *plain = dynamic_cast<const SceneChecker *>(p.si->getStateValidityChecker().get());
    auto certifying = std::make_shared<CertifyingSceneChecker>(p.si, plain->spheres(), plain->boxes(), 0.001);
    p.si->setStateValidityChecker(certifying);
    Bezier planner(p.si);
    planner.params().setParam("certify", "0");
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(certifying->calls, 0u);
}

TEST(BezierPlanner, CoarseCertificatesSkipWholeStretches)
{
    // With a coarse radius of two segments as well, stretches of four nodes between coarse-certified ends
    // need no checks; every path still passes the 10x re-check. Each pair of runs draws the same random numbers
    // (OMPL reseeded before each planner, hence no log: OMPL reports re-seeding after start as an error).
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::size_t checksFine = 0, checksCoarse = 0, coarseCalls = 0;
    for (unsigned int seed = 0; seed < 100; ++seed)
        for (const bool coarse : {false, true})
        {
            ompl::RNG::setSeed(5000 + seed);
            Problem p = randomScene(seed);
            const auto *plain = dynamic_cast<const SceneChecker *>(p.si->getStateValidityChecker().get());
            ASSERT_NE(plain, nullptr);
            const double segment = p.si->getStateSpace()->getLongestValidSegmentLength();
            auto certifying = std::make_shared<CertifyingSceneChecker>(
                p.si, plain->spheres(), plain->boxes(), 0.5 * segment, false, coarse ? 2.0 * segment : 0.0);
            p.si->setStateValidityChecker(certifying);
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << seed;
            EXPECT_TRUE(recheck(p, solutionOf(p))) << "scene " << seed << (coarse ? " (coarse)" : "");
            (coarse ? checksCoarse : checksFine) += planner.lastStats().checks;
            if (coarse)
                coarseCalls += certifying->coarseCalls;
            else
                EXPECT_EQ(certifying->coarseCalls, 0u);
        }
    std::cout << "cluttered scenes, checks: " << checksFine << " with fine certificates, " << checksCoarse
              << " with coarse ones too (" << coarseCalls << " coarse)\n";
    EXPECT_GT(coarseCalls, 0u);
    // In clutter, where coarse balls rarely fit, trying them costs little.
    EXPECT_LT(checksCoarse, checksFine + checksFine / 50);

    // In open space they save most checks: one obstacle in the way, a sphere in the unit square.
    std::size_t open[2] = {0, 0};
    for (const bool coarse : {false, true})
    {
        ompl::RNG::setSeed(77);
        Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.15, "ball"}}, {},
                                Eigen::Vector2d(0.05, 0.45), Eigen::Vector2d(0.95, 0.55));
        const double segment = p.si->getStateSpace()->getLongestValidSegmentLength();
        p.si->setStateValidityChecker(std::make_shared<CertifyingSceneChecker>(
            p.si, std::vector<Sphere>{{Eigen::Vector2d(0.5, 0.5), 0.15, "ball"}}, std::vector<Box>{}, 0.5 * segment,
            false, coarse ? 2.0 * segment : 0.0));
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(recheck(p, solutionOf(p)));
        open[coarse ? 1 : 0] = planner.lastStats().checks;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::cout << "one obstacle, checks: " << open[0] << " with fine certificates, " << open[1] << " with coarse ones\n";
    EXPECT_LT(open[1] * 3, open[0] * 2);  // a third fewer at least
}

TEST(BezierPlanner, FreeSpaceIsTheStraightCurve)
{
    const Problem p = makeProblem(3, 0.0, 1.0, {}, {}, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.9, 0.8, 0.7));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.lastStats().method, BezierMethod::SingleCurve);
    EXPECT_EQ(planner.lastCurve().segment(0).degree(), 1u);
    EXPECT_TRUE(recheck(p, solutionOf(p)));
}

TEST(BezierPlanner, OneObstacleIsAvoidedByShapingOneCurve)
{
    // A ball on the straight line: one curve bent around it should do. Randomised, so N = 50 solves; bound:
    // every path valid, and at least 45 of them (90 %) a single curve (measured: ~99 %).
    const Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.15, "ball"}}, {},
                                  Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    int single = 0;
    for (int run = 0; run < 50; ++run)
    {
        planner.clear();
        p.pdef->clearSolutionPaths();
        ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(recheck(p, solutionOf(p)));
        if (planner.lastStats().method == BezierMethod::SingleCurve)
        {
            ++single;
            EXPECT_GE(planner.lastCurve().segment(0).degree(), 2u);
        }
    }
    EXPECT_GE(single, 45);
}

TEST(BezierPlanner, PaperAStarLayoutsAreSolved)
{
    // The paper's planar A* cases: start (0, 0), bounds [0, 100]², walls 2 units thick.
    // A wall of thickness 2 as a chain of radius-1 spheres (a capsule), which also covers the diagonal ones.
    auto wall =
        [](std::vector<Sphere> &out, const Eigen::Vector2d &a, const Eigen::Vector2d &b, const std::string &name)
    {
        const int n = static_cast<int>(std::ceil((b - a).norm() / 0.5));
        for (int i = 0; i <= n; ++i)
            out.push_back({a + (b - a) * (static_cast<double>(i) / n), 1.0, name});
    };
    struct Case
    {
        std::vector<Sphere> walls;
        Eigen::Vector2d goal;
    };
    std::vector<Case> cases(3);
    wall(cases[0].walls, {20, 40}, {40, 20}, "wall 1");
    wall(cases[0].walls, {20, 50}, {60, 50}, "wall 2");
    cases[0].goal = {70, 60};
    wall(cases[1].walls, {20, 10}, {20, 50}, "wall 1");
    wall(cases[1].walls, {20, 10}, {50, 10}, "wall 2");
    cases[1].goal = {40, 30};
    wall(cases[2].walls, {30, 60}, {50, 10}, "wall 1");
    cases[2].goal = {60, 40};
    for (std::size_t c = 0; c < cases.size(); ++c)
    {
        const Problem p = makeProblem(2, 0.0, 100.0, cases[c].walls, {}, Eigen::Vector2d(0, 0), cases[c].goal);
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << "case " << c + 1;
        EXPECT_TRUE(recheck(p, solutionOf(p))) << "case " << c + 1;
    }
}

// ---- Workspace curves through tool kinematics ------------------------------------------------------------

TEST(BezierWorkspace, PlansAroundAnObstacleInTheWorkspace)
{
    const Eigen::Vector2d s(1.2, -0.8), g(1.2, 0.8);
    const ArmProblem p = makeArmProblem({{Eigen::Vector2d(1.25, 0.0), 0.2, "post"}}, s, g);
    const auto owned = armPlanner<Bezier>(p);
    Bezier &planner = *owned;
    ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << planner.lastFailure().message;
    EXPECT_TRUE(planner.lastCurveInWorkspace());
    EXPECT_TRUE(recheckArm(p, solutionOf(p)));
}

// ---- Termination, life cycle ----------------------------------------------------------------------

TEST(BezierPlanner, TerminationConditionIsHonoured)
{
    // Only the start and the goal are valid: nothing can be found, and a 0.1 s solve must end by 0.2 s.
    class OnlyEnds : public ob::StateValidityChecker
    {
    public:
        OnlyEnds(const ob::SpaceInformationPtr &si, Eigen::VectorXd a, Eigen::VectorXd b)
          : ob::StateValidityChecker(si), a_(std::move(a)), b_(std::move(b))
        {
        }
        bool isValid(const ob::State *s) const override
        {
            const Eigen::VectorXd q = valuesOf(s, 2);
            return (q - a_).norm() < 1e-12 || (q - b_).norm() < 1e-12;
        }

    private:
        Eigen::VectorXd a_, b_;
    };
    Problem p = makeProblem(2, 0.0, 1.0, {}, {}, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    p.si->setStateValidityChecker(std::make_shared<OnlyEnds>(p.si, p.start, p.goal));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(0.1));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(elapsed, 0.2 * PATHLAB_TEST_TIME_SCALE);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::Timeout);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::Timeout);
}

// ---- How solve() ends: the PlannerStatus rule (plugins/README.md) ----------------------------------------

TEST(BezierStatusRule, ASpaceTheCurvesCannotLiveInIsAbortNotTimeout)
{
    // Joint-space curves need real vectors and SO(2) angles: on SO(3) without tool kinematics no amount of time
    // helps.
    const Problem p = rotationProblem();
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_NE(planner.lastReport().message.find("need a space of real vectors and SO2 angles"), std::string::npos)
        << planner.lastReport().message;
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::InvalidInput);
    EXPECT_EQ(planner.lastFailure().message, planner.lastReport().message);
}

TEST(BezierStatusRule, AnExceptionIsACrashWithItsMessage)
{
    Problem p = makeProblem(2, 0.0, 1.0, {}, {}, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    p.si->setStateValidityChecker([](const ob::State *) -> bool { throw std::runtime_error("checker broke"); });
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::CRASH);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::InternalError);
    EXPECT_NE(planner.lastReport().message.find("checker broke"), std::string::npos) << planner.lastReport().message;
}

TEST(BezierStatusRule, TheReportFollowsSolveAndClear)
{
    const Problem p = makeProblem(2, 0.0, 1.0, {}, {}, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    const ob::PlannerPtr planner = std::make_shared<Bezier>(p.si);
    // A host that knows only ompl::base::Planner reads the outcome through the interface.
    const auto *reporter = dynamic_cast<const pathlab::planners::OutcomeReporter *>(planner.get());
    ASSERT_NE(reporter, nullptr);
    EXPECT_EQ(reporter->lastReport().outcome, SolveOutcome::None);
    planner->setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(*planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(reporter->lastReport().outcome, SolveOutcome::ExactSolution);
    EXPECT_NE(reporter->lastReport().message.find("Bezier segment"), std::string::npos)
        << reporter->lastReport().message;
    planner->clear();
    EXPECT_EQ(reporter->lastReport().outcome, SolveOutcome::None);
}

TEST(BezierPlanner, SolveClearSolveAndPlannerData)
{
    const Problem p = randomScene(4);
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    EXPECT_TRUE(isSolvedCurveData(data));
    {
        // The curve's nodes are the returned path's states, in order, from its start to its goal (asked twice:
        // the planner builds them once and keeps them for PlannerData's pointers).
        const og::PathGeometric path = solutionOf(p);
        ob::PlannerData again(p.si);
        planner.getPlannerData(again);
        for (const ob::PlannerData *d : {&data, &again})
        {
            std::vector<const ob::State *> nodes;
            for (unsigned int v = 0; v < d->numVertices(); ++v)
                if (d->getVertex(v).getTag() != Bezier::kControlPointTag)
                    nodes.push_back(d->getVertex(v).getState());
            ASSERT_EQ(nodes.size(), path.getStateCount());
            for (std::size_t i = 0; i < nodes.size(); ++i)
                EXPECT_EQ(p.si->distance(nodes[i], path.getState(static_cast<unsigned int>(i))), 0.0) << "node " << i;
            EXPECT_EQ(d->getStartVertex(0).getState(), nodes.front());
            EXPECT_EQ(d->getGoalVertex(0).getState(), nodes.back());
        }
    }
    planner.clear();
    ob::PlannerData empty(p.si);
    planner.getPlannerData(empty);
    EXPECT_EQ(empty.numVertices(), 0u);
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(recheck(p, solutionOf(p)));
    // And solve again without clear().
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(BezierPlanner, ParametersRoundTrip)
{
    const Problem p = randomScene(0);
    Bezier planner(p.si);
    const auto &params = planner.params().getParams();
    for (const char *name : {"nodes", "resolution", "max_degree", "max_iterations", "segment_degree", "use_workspace",
                             "range", "shortcut", "check_substeps"})
        EXPECT_TRUE(params.count(name)) << name;
    // The paper's curve's own parameters belong to BezierPaper.
    for (const char *name : {"arc_length_nodes", "endpoint_tolerance"})
        EXPECT_FALSE(params.count(name)) << name;
    for (const auto &[name, param] : params)
    {
        EXPECT_FALSE(param->getRangeSuggestion().empty()) << name;
        const std::string value = param->getValue();
        EXPECT_TRUE(planner.params().setParam(name, value)) << name;
        EXPECT_EQ(param->getValue(), value) << name;
    }
    EXPECT_TRUE(planner.params().setParam("segment_degree", "5"));
    EXPECT_EQ(planner.getSegmentDegree(), 5u);
}

TEST(BezierPlanner, DeterministicForASeed)
{
    // Scenes that need the waypoint search (the random part) in 2D and 3D; same seed, same path.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // re-seeding after start is deliberate here
    int searched = 0;
    for (unsigned int scene : {2u, 7u, 10u, 13u})
    {
        std::vector<std::vector<double>> runs[2];
        BezierMethod method = BezierMethod::None;
        for (auto &run : runs)
        {
            ompl::RNG::setSeed(42);
            const Problem p = randomScene(scene);
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setMaxIterations(0);  // straight to the waypoint search
            ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION);
            method = planner.lastStats().method;
            const og::PathGeometric path = solutionOf(p);
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                const Eigen::VectorXd q = valuesOf(path.getState(i), p.si->getStateDimension());
                run.emplace_back(q.data(), q.data() + q.size());
            }
        }
        EXPECT_EQ(runs[0], runs[1]) << "scene " << scene;
        searched += method == BezierMethod::PiecewiseCurve ? 1 : 0;
    }
    EXPECT_GT(searched, 0) << "no scene exercised the random waypoint search";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}
