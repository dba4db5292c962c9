// The paper's Bézier curve through given control points (BezierPaper) as a third-party OMPL program uses it:
// OMPL + the plugin library only. Also the contract every PathLab planner keeps (tests/core/test_planner_contract.cpp)
// as it applies to a planner that follows the curve it is given rather than the problem.
#include <chrono>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "BezierTestSupport.h"
#include "pathlab/planners/BezierPaper.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::test;
using namespace pathlab::planners;

namespace
{

/// The paper's curve is not a valid path: ABORT (statusOf(CurveCollides)), the words in the report.
::testing::AssertionResult isCurveFailure(const ob::PlannerStatus &status, const BezierPaper &planner)
{
    if (status != ob::PlannerStatus::ABORT)
        return ::testing::AssertionFailure() << "status " << status.asString();
    if (planner.lastReport().outcome != SolveOutcome::CurveCollides)
        return ::testing::AssertionFailure() << "outcome " << toString(planner.lastReport().outcome);
    if (planner.lastReport().message != planner.lastFailure().message)
        return ::testing::AssertionFailure()
               << "report '" << planner.lastReport().message << "', failure '" << planner.lastFailure().message << "'";
    return ::testing::AssertionSuccess();
}

}  // namespace

// ---- The curve, valid or not ---------------------------------------------------------------------------

TEST(BezierPaper, CurveCrossingAnObstacleIsReportedWithItsInterval)
{
    // P(λ) = (0.1 + 0.8λ)(1, 1): a straight quadratic through the box [0.4, 0.6]², which it enters at
    // 0.1 + 0.8λ = 0.4 (λ = 0.375) and leaves at 0.1 + 0.8λ = 0.6 (λ = 0.625).
    const Problem p =
        makeProblem(2, 0.0, 1.0, {}, {{Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.6), "box 'center'"}},
                    Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    BezierPaper planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.9, 0.9)});
    EXPECT_TRUE(isCurveFailure(solveFor(planner, 1.0), planner));
    EXPECT_FALSE(p.pdef->hasSolution());
    const auto &failure = planner.lastFailure();
    ASSERT_EQ(failure.kind, BezierFailureKind::Collision);
    ASSERT_EQ(failure.issues.size(), 1u);
    EXPECT_NEAR(failure.issues[0].lambdaBegin, 0.375, 1e-6);
    EXPECT_NEAR(failure.issues[0].lambdaEnd, 0.625, 1e-6);
    EXPECT_EQ(failure.issues[0].obstacle, "box 'center'");
    // The interval, then the describer's own words in brackets (nothing added to them).
    EXPECT_NE(failure.message.find("collision for lambda in ["), std::string::npos) << failure.message;
    EXPECT_NE(failure.message.find(" (box 'center')"), std::string::npos) << failure.message;
    EXPECT_EQ(failure.message.find("hits"), std::string::npos) << failure.message;
    // The failing curve stays visible in the planner data, its colliding nodes tagged.
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    std::size_t invalid = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        invalid += data.getVertex(i).getTag() == BezierPaper::kInvalidNodeTag ? 1 : 0;
    EXPECT_GT(invalid, 0u);
}

TEST(BezierPaper, FreeCurveIsReturnedNodeByNode)
{
    // P0 (0.1, 0.1), P1 (0.9, 0.1), P2 (0.9, 0.9): x = 0.1 + 1.6λ − 0.8λ², y = 0.1 + 0.8λ²; where
    // y ∈ [0.4, 0.6] (λ ∈ [0.61, 0.79]) x > 0.77, so the curve passes right of the box.
    const Problem p = makeProblem(2, 0.0, 1.0, {}, {{Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.6), "box"}},
                                  Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    BezierPaper planner(p.si);
    planner.setProblemDefinition(p.pdef);
    const std::vector<Eigen::VectorXd> cp{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.1),
                                          Eigen::Vector2d(0.9, 0.9)};
    planner.setControlPoints(cp);
    planner.setNodes(50);
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(planner.lastFailure().failed());
    const og::PathGeometric path = solutionOf(p);
    EXPECT_GE(path.getStateCount(), 50u);
    EXPECT_TRUE(recheck(p, path));
    // Every state is a point of the paper's curve: x and y satisfy the parametric equations for one λ.
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const Eigen::VectorXd q = valuesOf(path.getState(i), 2);
        const double lambda = std::sqrt(std::max(0.0, (q.y() - 0.1) / 0.8));
        EXPECT_NEAR(q.x(), 0.1 + 1.6 * lambda - 0.8 * lambda * lambda, 1e-9);
    }
    EXPECT_EQ(planner.lastStats().method, BezierMethod::PaperCurve);
}

TEST(BezierPaper, PaperTablesInMillimetres)
{
    // Tables 1–3 as points of R³ (mm): free space → the curves are returned; with a sphere at P(0.5) the
    // planner reports a collision around λ = 0.5.
    const std::vector<std::vector<Eigen::VectorXd>> tables = {
        {Eigen::Vector3d(262.5, 80, 130), Eigen::Vector3d(302.5, 180, 180), Eigen::Vector3d(162.5, 230, 130),
         Eigen::Vector3d(362.5, 280, 280)},
        {Eigen::Vector3d(180, 80, 130), Eigen::Vector3d(180, 230, 330), Eigen::Vector3d(330, 280, 230),
         Eigen::Vector3d(330, 330, 430), Eigen::Vector3d(180, 380, 430)},
        {Eigen::Vector3d(330, 80, 110), Eigen::Vector3d(80, 130, 230), Eigen::Vector3d(230, 230, 330),
         Eigen::Vector3d(330, 280, 380), Eigen::Vector3d(130, 330, 280), Eigen::Vector3d(230, 380, 255)}};
    for (std::size_t c = 0; c < tables.size(); ++c)
    {
        const BezierCurve curve(tables[c]);
        {
            const Problem p = makeProblem(3, 0.0, 500.0, {}, {}, tables[c].front(), tables[c].back());
            BezierPaper planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setControlPoints(tables[c]);
            ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << "case " << c + 1;
            EXPECT_TRUE(recheck(p, solutionOf(p)));
        }
        {
            const Problem p = makeProblem(3, 0.0, 500.0, {{curve.evaluate(0.5), 20.0, "obstacle"}}, {},
                                          tables[c].front(), tables[c].back());
            BezierPaper planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setControlPoints(tables[c]);
            EXPECT_TRUE(isCurveFailure(solveFor(planner, 1.0), planner));
            ASSERT_EQ(planner.lastFailure().issues.size(), 1u) << "case " << c + 1;
            const auto &issue = planner.lastFailure().issues[0];
            EXPECT_EQ(issue.kind, BezierFailureKind::Collision);
            EXPECT_LT(issue.lambdaBegin, 0.5);
            EXPECT_GT(issue.lambdaEnd, 0.5);
            // The interval ends are on the sphere's surface (bisection to 1e-9 in λ).
            EXPECT_NEAR((curve.evaluate(issue.lambdaBegin) - curve.evaluate(0.5)).norm(), 20.0, 1e-3);
            EXPECT_NEAR((curve.evaluate(issue.lambdaEnd) - curve.evaluate(0.5)).norm(), 20.0, 1e-3);
        }
    }
}

TEST(BezierPaper, StartMismatchAndBadInputAreReported)
{
    const Problem p = makeProblem(2, 0.0, 1.0, {}, {}, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    BezierPaper planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(0.9, 0.9)});
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::StartMismatch);
    planner.setControlPoints({Eigen::Vector3d(0.1, 0.1, 0.0), Eigen::Vector3d(0.9, 0.9, 0.0)});
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::InvalidInput);
    planner.setControlPoints({Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.5, 0.9)});
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::GoalMismatch);
}

// ---- Workspace curves through tool kinematics ------------------------------------------------------------

TEST(BezierPaperWorkspace, PaperCurvesThroughTheArmKinematics)
{
    const Eigen::Vector2d s(1.2, -0.8), g(1.2, 0.8);
    const ArmProblem p = makeArmProblem({{Eigen::Vector2d(1.6, 0.0), 0.15, "post"}}, s, g);
    const auto owned = armPlanner<BezierPaper>(p);
    BezierPaper &planner = *owned;

    // Free: P1 (1.0, 0) keeps the tool at x ≤ 1.2 (P(0.5) = (S + 2P1 + G)/4 = (1.1, 0)), the links within
    // radius 1.2 of the base, and the post at radius 1.45 or more.
    planner.setControlPoints({s, Eigen::Vector2d(1.0, 0.0), g});
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << planner.lastFailure().message;
    const og::PathGeometric path = solutionOf(p);
    EXPECT_TRUE(recheckArm(p, path));
    const BezierCurve curve({s, Eigen::Vector2d(1.0, 0.0), g});
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        // The tool is on the curve: x(λ) = 1.2 − 0.4λ(1−λ), y(λ) = −0.8 + 1.6λ.
        const Eigen::Vector2d t = p.arm->forward(path.getState(i)).head<2>();
        const double lambda = (t.y() + 0.8) / 1.6;
        EXPECT_NEAR(t.x(), 1.2 - 0.4 * lambda * (1 - lambda), 1e-9);
    }
    // Branch continuity: no joint jumps between consecutive states.
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_LE(p.si->distance(path.getState(i), path.getState(i + 1)),
                  p.si->getStateSpace()->getLongestValidSegmentLength() * (1 + 1e-9));

    // Through the post: P1 (2.0, 0) puts P(0.5) = (1.6, 0) at the post's centre.
    planner.setControlPoints({s, Eigen::Vector2d(2.0, 0.0), g});
    EXPECT_TRUE(isCurveFailure(solveFor(planner, 1.0), planner));
    ASSERT_FALSE(planner.lastFailure().issues.empty());
    const auto &hit = planner.lastFailure().issues.front();
    EXPECT_EQ(hit.kind, BezierFailureKind::Collision);
    EXPECT_LT(hit.lambdaBegin, 0.5);
    EXPECT_GT(hit.lambdaEnd, 0.5);
    EXPECT_EQ(hit.obstacle, "post");
}

TEST(BezierPaperWorkspace, UnreachableToolPointsAreReported)
{
    // P1 (3, 0) gives P(0.5) = (2.1, 0), beyond the arm's reach of 2; reach is lost where |P(λ)| = 2.
    const Eigen::Vector2d s(1.2, -0.8), g(1.2, 0.8);
    const ArmProblem p = makeArmProblem({}, s, g);
    const auto owned = armPlanner<BezierPaper>(p);
    BezierPaper &planner = *owned;
    planner.setControlPoints({s, Eigen::Vector2d(3.0, 0.0), g});
    EXPECT_TRUE(isCurveFailure(solveFor(planner, 1.0), planner));
    ASSERT_EQ(planner.lastFailure().issues.size(), 1u) << planner.lastFailure().message;
    const auto &issue = planner.lastFailure().issues[0];
    EXPECT_EQ(issue.kind, BezierFailureKind::Unreachable);
    const BezierCurve curve({s, Eigen::Vector2d(3.0, 0.0), g});
    EXPECT_NEAR(curve.evaluate(issue.lambdaBegin).norm(), 2.0, 1e-6);
    EXPECT_NEAR(curve.evaluate(issue.lambdaEnd).norm(), 2.0, 1e-6);
    EXPECT_NEAR(issue.lambdaBegin + issue.lambdaEnd, 1.0, 1e-6);  // the curve is symmetric about λ = 0.5
}

// ---- The contract of a PathLab planner, for one that follows the curve it is given -----------------------

namespace
{

const Eigen::Vector2d kStart(0.1, 0.1), kGoal(0.9, 0.9);
const Eigen::Vector2d kAround(0.9, 0.1);  // P1 of a quadratic that passes right of the box in the middle

Problem boxInTheMiddle()
{
    return makeProblem(2, 0.0, 1.0, {}, {{Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.6), "box"}}, kStart, kGoal);
}

}  // namespace

TEST(BezierPaperContract, SolveClearSolveAndPlannerData)
{
    const Problem p = boxInTheMiddle();
    BezierPaper planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({kStart, kAround, kGoal});
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(recheck(p, solutionOf(p)));
    EXPECT_EQ(p.pdef->getSolutions().front().plannerName_, "BezierPaper");
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    EXPECT_TRUE(isSolvedCurveData(data));
    std::size_t polygon = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        polygon += data.getVertex(i).getTag() == BezierPaper::kControlPointTag ? 1 : 0;
    EXPECT_EQ(polygon, 3u);  // P0, P1, P2

    planner.clear();
    ob::PlannerData cleared(p.si);
    planner.getPlannerData(cleared);
    EXPECT_EQ(cleared.numVertices(), 0u);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::None);
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    // And solve again without clear().
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::ExactSolution);
    EXPECT_EQ(planner.lastStats().method, BezierMethod::PaperCurve);
}

TEST(BezierPaperContract, ParametersRoundTripAndOfferRanges)
{
    const Problem p = boxInTheMiddle();
    BezierPaper planner(p.si);
    std::vector<std::string> names;
    for (const auto &[name, param] : planner.params().getParams())
    {
        names.push_back(name);
        EXPECT_FALSE(param->getRangeSuggestion().empty()) << name;
        const std::string value = param->getValue();
        EXPECT_TRUE(planner.params().setParam(name, value)) << name;
        EXPECT_EQ(param->getValue(), value) << name;
    }
    EXPECT_EQ(names, (std::vector<std::string>{"arc_length_nodes", "check_substeps", "endpoint_tolerance", "nodes",
                                               "resolution", "use_workspace"}));
    EXPECT_TRUE(planner.params().setParam("nodes", "50"));
    EXPECT_EQ(planner.getNodes(), 50u);
    // Below the range's low end (2): refused, the setting unchanged, and setParam() says so (issue 18).
    EXPECT_FALSE(planner.setNodes(1));
    EXPECT_EQ(planner.getNodes(), 50u);
    EXPECT_FALSE(planner.params().setParam("nodes", "1"));
    EXPECT_EQ(planner.getNodes(), 50u);
}

TEST(BezierPaperContract, AnyGoalItsCurveEndsInIsSolved)
{
    // specs_.recognizedGoal is GOAL_ANY: the curve's last node is tested with isSatisfied(), nothing is sampled.
    class Disc : public ob::GoalRegion
    {
    public:
        explicit Disc(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si)
        {
            threshold_ = 0.05;
        }
        double distanceGoal(const ob::State *state) const override
        {
            return (valuesOf(state, 2) - Eigen::Vector2d(0.9, 0.88)).norm();
        }
    };
    const Problem p = boxInTheMiddle();
    BezierPaper planner(p.si);
    EXPECT_EQ(planner.getSpecs().recognizedGoal, ob::GOAL_ANY);
    p.pdef->setGoal(std::make_shared<Disc>(p.si));
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({kStart, kAround, kGoal});
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << planner.lastReport().message;
    planner.setControlPoints({kStart, kAround, Eigen::Vector2d(0.9, 0.6)});
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::InvalidGoal);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::GoalMismatch);
}

// ---- How solve() ends: the PlannerStatus rule (plugins/README.md) ----------------------------------------

TEST(BezierPaperStatusRule, WithoutControlPointsTheProblemIsUnsupported)
{
    const Problem p = boxInTheMiddle();
    const ob::PlannerPtr planner = std::make_shared<BezierPaper>(p.si);
    planner->setProblemDefinition(p.pdef);
    // A host that knows only ompl::base::Planner reads why through the interfaces.
    const auto *reporter = dynamic_cast<const pathlab::planners::OutcomeReporter *>(planner.get());
    const auto *failures = dynamic_cast<const pathlab::planners::BezierFailureReporter *>(planner.get());
    ASSERT_NE(reporter, nullptr);
    ASSERT_NE(failures, nullptr);
    EXPECT_EQ(reporter->lastReport().outcome, SolveOutcome::None);
    EXPECT_EQ(solveFor(*planner, 1.0), ob::PlannerStatus::ABORT);
    EXPECT_EQ(reporter->lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_NE(reporter->lastReport().message.find("setControlPoints"), std::string::npos)
        << reporter->lastReport().message;
    EXPECT_EQ(failures->lastFailure().kind, BezierFailureKind::InvalidInput);
    EXPECT_FALSE(p.pdef->hasSolution());
}

TEST(BezierPaperStatusRule, BadInputIsUnsupportedNotTimeout)
{
    {
        SCOPED_TRACE("one control point");
        const Problem p = boxInTheMiddle();
        BezierPaper planner(p.si);
        planner.setProblemDefinition(p.pdef);
        planner.setControlPoints({kStart});
        EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::ABORT);
        EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::UnsupportedProblem);
        EXPECT_NE(planner.lastReport().message.find("at least two control points"), std::string::npos);
    }
    {
        // Joint values need real vectors and SO(2) angles (issue 15 made SO(2) one of them).
        SCOPED_TRACE("SO(3)");
        const Problem p = rotationProblem();
        BezierPaper planner(p.si);
        planner.setProblemDefinition(p.pdef);
        planner.setControlPoints({p.start, p.goal});
        EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::ABORT);
        EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::UnsupportedProblem);
        EXPECT_NE(planner.lastReport().message.find("need a space of real vectors and SO2 angles"), std::string::npos)
            << planner.lastReport().message;
    }
}

TEST(BezierPaperStatusRule, ACollidingCurveIsAbortAndPromptWhenOnlyTheEndsAreValid)
{
    // Only the start and the goal are valid: the straight curve fails at its first node, whatever the time.
    Problem p = boxInTheMiddle();
    const Eigen::Vector2d start = kStart, goal = kGoal;
    p.si->setStateValidityChecker(
        [start, goal](const ob::State *s)
        {
            const Eigen::VectorXd q = valuesOf(s, 2);
            return (q - start).norm() < 1e-12 || (q - goal).norm() < 1e-12;
        });
    p.si->setup();
    BezierPaper planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({kStart, kGoal});
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_TRUE(isCurveFailure(solveFor(planner, 0.1), planner));
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              0.2 * PATHLAB_TEST_TIME_SCALE);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::Collision);
}

TEST(BezierPaperStatusRule, TimeoutOnlyWhenTheConditionFires)
{
    const Problem p = boxInTheMiddle();
    BezierPaper planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({kStart, kAround, kGoal});
    const auto t0 = std::chrono::steady_clock::now();
    EXPECT_EQ(planner.solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              0.1 * PATHLAB_TEST_TIME_SCALE);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::Timeout);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::Timeout);
    EXPECT_FALSE(p.pdef->hasSolution());
}
