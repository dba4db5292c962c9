// The contract every planner PathLab ships or loads must keep (issue 3, "Contract tests for every planner";
// after OMPL's tests/base/PlannerTest.h and tests/geometric/2d/2denvs.cpp). Parametrized over every planner
// in a registry with origin PathLab or Plugin: ours, and the third-party fixture plugin loaded from its
// folder. OMPL's RRTConnect solves the same problems in the same tests, as the reference.
//
// Problems live in the unit square (RealVectorStateSpace(2), bounds [0, 1]²) with axis-aligned box
// obstacles. Workspace planners get an identity ToolKinematics: the tool point is the state itself.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/ToolKinematics.h"
#include "pathlab/planners/WorkspaceAStar.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace pp = pathlab::planners;
using pathlab::core::PlannerOrigin;
using pathlab::core::PlannerRegistry;
using Clock = std::chrono::steady_clock;

constexpr std::uint_fast32_t kSeed = 20240611;
/// The bound: a 0.1 s termination condition must make solve() return within 0.2 s.
constexpr double kPtcSeconds = 0.1;
// Scaled in sanitizer trees (PATHLAB_TEST_TIME_SCALE), as every time bound in the tests is.
constexpr double kReturnBoundSeconds = 0.2 * PATHLAB_TEST_TIME_SCALE;
/// Generous time for problems a planner is expected to solve.
constexpr double kSolveSeconds = 5.0;

// OMPL seeds every RNG from one process-wide generator, and setSeed() only takes effect before the first
// RNG exists; a global environment runs before any test allocates a planner (the test list itself only
// reads the registry's table).
class SeedEnvironment : public ::testing::Environment
{
public:
    void SetUp() override
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        ompl::RNG::setSeed(kSeed);
        ASSERT_EQ(ompl::RNG::getSeed(), kSeed) << "an RNG was created before the seed was set";
    }
};
[[maybe_unused]] ::testing::Environment *const kSeedEnvironment =
    ::testing::AddGlobalTestEnvironment(new SeedEnvironment);

// ---------------------------------------------------------------------------------------------------------
// Planners under test

/// PathLab's own planners, plus the third-party fixture loaded as a user's plugin would be.
const PlannerRegistry &contractRegistry()
{
    static const PlannerRegistry registry = []
    {
        PlannerRegistry r;
        r.loadPlugin(PATHLAB_TEST_THIRDPARTY_PLUGIN);
        return r;
    }();
    return registry;
}

struct ContractCase
{
    std::string planner;
    PlannerOrigin origin = PlannerOrigin::PathLab;
    /// Bezier only: plan in the workspace through the identity kinematics (use_workspace).
    bool workspace = false;
    std::string label;
};

void PrintTo(const ContractCase &c, std::ostream *os)
{
    *os << c.label;
}

std::vector<ContractCase> contractCases()
{
    std::vector<ContractCase> cases;
    for (const auto &factory : contractRegistry().planners())
    {
        // BezierPaper follows the control points it is given, not the problem: its contract is in
        // tests/planners/test_bezier_paper.cpp.
        if (factory.origin == PlannerOrigin::Ompl || factory.name == pathlab::core::kBezierPaperName)
            continue;
        cases.push_back({factory.name, factory.origin, false, factory.name});
        if (factory.name == "Bezier")
            cases.push_back({factory.name, factory.origin, true, "Bezier_workspace"});
    }
    return cases;
}

/// The tool point is the state: x, y of a planar point robot.
class IdentityKinematics : public pp::ToolKinematics
{
public:
    unsigned int workspaceDimension() const override
    {
        return 2;
    }
    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
        return {s->values[0], s->values[1], 0.0};
    }
    bool inverse(const Eigen::Vector3d &point, const ob::State *, ob::State *result) const override
    {
        if (point.x() < 0.0 || point.x() > 1.0 || point.y() < 0.0 || point.y() > 1.0)
            return false;  // outside the joint limits (the space's bounds)
        auto *s = result->as<ob::RealVectorStateSpace::StateType>();
        s->values[0] = point.x();
        s->values[1] = point.y();
        return true;
    }
};

/// What a planner needs beyond OMPL for a point problem: kinematics for workspace planners.
void configureForPointProblem(const ContractCase &c, ob::Planner &planner)
{
    auto kinematics = std::make_shared<IdentityKinematics>();
    if (auto *workspaceAStar = dynamic_cast<pp::WorkspaceAStar *>(&planner))
    {
        workspaceAStar->setToolKinematics(kinematics);
        workspaceAStar->setWorkspaceBounds({0.0, 0.0, 0.0}, {1.0, 1.0, 0.0});
    }
    if (auto *bezier = dynamic_cast<pp::Bezier *>(&planner); bezier && c.workspace)
    {
        bezier->setToolKinematics(kinematics);
        bezier->setUseWorkspace(true);
    }
}

// ---------------------------------------------------------------------------------------------------------
// Problems

struct Box
{
    double x0, y0, x1, y1;
    bool contains(double x, double y) const
    {
        return x >= x0 && x <= x1 && y >= y0 && y <= y1;
    }
};

struct Problem2D
{
    std::string name;
    std::vector<Box> boxes;
    double start[2];
    double goal[2];
};

const Problem2D kFree{"free", {}, {0.1, 0.1}, {0.9, 0.85}};
/// A wall from the bottom edge up to y = 0.75 between start and goal: the path must go over it.
const Problem2D kWall{"wall", {{0.45, 0.0, 0.55, 0.75}}, {0.2, 0.2}, {0.8, 0.2}};
/// The goal sits inside a closed square ring: no path exists.
const Problem2D kEnclosedGoal{
    "enclosed_goal",
    {{0.65, 0.65, 0.95, 0.70}, {0.65, 0.90, 0.95, 0.95}, {0.65, 0.65, 0.70, 0.95}, {0.90, 0.65, 0.95, 0.95}},
    {0.2, 0.2},
    {0.8, 0.8}};

double coord(const ob::State *state, int i)
{
    return state->as<ob::RealVectorStateSpace::StateType>()->values[i];
}

/// The validity function itself, used by the checker and called directly by the independent re-check.
bool isFree(const Problem2D &problem, const ob::State *state)
{
    const double x = coord(state, 0), y = coord(state, 1);
    if (x < 0.0 || x > 1.0 || y < 0.0 || y > 1.0)
        return false;
    return std::none_of(problem.boxes.begin(), problem.boxes.end(), [&](const Box &b) { return b.contains(x, y); });
}

struct Planning
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    ob::PlannerPtr planner;
    /// OMPL's RRTConnect, run beside the planner under test. Its specs are not under test: OMPL 1.5.2's
    /// RRTConnect returns APPROXIMATE_SOLUTION although its specs_.approximateSolutions is false.
    bool reference = false;
    std::string label;  ///< For messages: the planner's name, "(ws)" for a workspace variant.
};

ob::SpaceInformationPtr makeSpace(std::function<bool(const ob::State *)> validity)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::move(validity));
    si->setup();
    return si;
}

void setStartAndGoal(const Problem2D &problem, const ob::ProblemDefinitionPtr &pdef)
{
    ob::ScopedState<ob::RealVectorStateSpace> start(pdef->getSpaceInformation()->getStateSpace());
    ob::ScopedState<ob::RealVectorStateSpace> goal(pdef->getSpaceInformation()->getStateSpace());
    start[0] = problem.start[0];
    start[1] = problem.start[1];
    goal[0] = problem.goal[0];
    goal[1] = problem.goal[1];
    pdef->setStartAndGoalStates(start, goal);
}

/// @p planner on @p problem; @p validity replaces the problem's own validity function when given.
Planning makePlanning(const ContractCase &c, const Problem2D &problem,
                      std::function<bool(const ob::State *)> validity = {}, bool reference = false)
{
    Planning p;
    if (!validity)
        validity = [problem](const ob::State *s)
        {
            return isFree(problem, s);
        };
    p.si = makeSpace(std::move(validity));
    p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
    setStartAndGoal(problem, p.pdef);
    p.reference = reference;
    if (reference)
        p.planner = std::make_shared<og::RRTConnect>(p.si);
    else
    {
        p.planner = contractRegistry().allocate(c.planner, p.si);
        configureForPointProblem(c, *p.planner);
    }
    p.label = p.planner->getName() + (c.workspace && !reference ? "(ws)" : "");
    p.planner->setProblemDefinition(p.pdef);
    p.planner->setup();
    return p;
}

Planning makeReference(const Problem2D &problem, std::function<bool(const ob::State *)> validity = {})
{
    return makePlanning({}, problem, std::move(validity), true);
}

// ---------------------------------------------------------------------------------------------------------
// Checks

bool isStatus(ob::PlannerStatus status, ob::PlannerStatus::StatusType type)
{
    return ob::PlannerStatus::StatusType(status) == type;
}

/// OMPL 1.5.2's PlannerStatus::asString() calls ABORT "Unknown status"; this names every status.
std::string statusName(ob::PlannerStatus status)
{
    return isStatus(status, ob::PlannerStatus::ABORT) ? std::string("Abort") : status.asString();
}

/// Status and problem definition agree with each other and with the planner's specs.
void expectConsistent(const Planning &p, ob::PlannerStatus status)
{
    const ob::PlannerSpecs &specs = p.planner->getSpecs();
    EXPECT_FALSE(isStatus(status, ob::PlannerStatus::CRASH));
    EXPECT_FALSE(isStatus(status, ob::PlannerStatus::UNKNOWN)) << "solve() must return a specific status";
    if (!specs.approximateSolutions && !p.reference)
    {
        EXPECT_FALSE(isStatus(status, ob::PlannerStatus::APPROXIMATE_SOLUTION))
            << p.planner->getName() << " returned an approximate solution, but specs_.approximateSolutions is false";
    }
    if (isStatus(status, ob::PlannerStatus::EXACT_SOLUTION))
    {
        EXPECT_TRUE(p.pdef->hasExactSolution()) << "EXACT_SOLUTION, but no exact solution in the problem";
    }
    if (isStatus(status, ob::PlannerStatus::APPROXIMATE_SOLUTION))
    {
        EXPECT_TRUE(p.pdef->hasApproximateSolution()) << "APPROXIMATE_SOLUTION, but none in the problem";
    }
    if (status)
    {
        ASSERT_TRUE(p.pdef->getSolutionPath()) << status.asString() << " without a solution path";
        // Results and benchmark logs attribute solutions by this name.
        auto solutions = p.pdef->getSolutions();
        ASSERT_FALSE(solutions.empty());
        EXPECT_EQ(solutions.front().plannerName_, p.planner->getName());
    }
}

struct Timed
{
    ob::PlannerStatus status;
    double seconds = 0.0;
};

Timed timedSolve(const Planning &p, double seconds)
{
    auto t0 = Clock::now();
    ob::PlannerStatus status = p.planner->solve(ob::timedPlannerTerminationCondition(seconds));
    Timed out{status, std::chrono::duration<double>(Clock::now() - t0).count()};
    expectConsistent(p, status);
    return out;
}

/// The path starts at the start, ends in the goal, passes PathGeometric::check(), and passes an independent
/// re-check: every segment interpolated at a tenth of the space's motion resolution, each point given to
/// the validity function directly (not through the planner's SpaceInformation).
::testing::AssertionResult validPath(const Problem2D &problem, const Planning &p, const og::PathGeometric &path)
{
    if (path.getStateCount() < 2)
        return ::testing::AssertionFailure() << "path has " << path.getStateCount() << " states";
    if (p.si->distance(path.getState(0), p.pdef->getStartState(0)) > 1e-9)
        return ::testing::AssertionFailure() << "path does not start at the start state";
    double distance = 0.0;
    if (!p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1), &distance))
        return ::testing::AssertionFailure() << "path ends " << distance << " from the goal";
    if (!path.check())
        return ::testing::AssertionFailure() << "PathGeometric::check() fails";
    const double step = p.si->getStateSpace()->getLongestValidSegmentLength() / 10.0;
    ob::ScopedState<> point(p.si);
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const ob::State *a = path.getState(i);
        const ob::State *b = path.getState(i + 1);
        const int n = std::max(1, static_cast<int>(std::ceil(p.si->distance(a, b) / step)));
        for (int k = 0; k <= n; ++k)
        {
            p.si->getStateSpace()->interpolate(a, b, static_cast<double>(k) / n, point.get());
            if (!isFree(problem, point.get()))
                return ::testing::AssertionFailure()
                       << "segment " << i << " passes through (" << coord(point.get(), 0) << ", "
                       << coord(point.get(), 1) << "), which the fine re-check finds invalid";
        }
    }
    return ::testing::AssertionSuccess();
}

/// Seconds of each attempt at solving a fresh copy of a problem under a kPtcSeconds condition, stopping at the
/// first attempt within kReturnBoundSeconds (at most three). The machine is shared: a descheduled process
/// can overrun once, but a planner that ignores the condition overruns every time.
std::vector<double> promptness(const std::function<Planning()> &make, ob::PlannerStatus &status)
{
    std::vector<double> attempts;
    for (int i = 0; i < 3; ++i)
    {
        Planning p = make();
        Timed t = timedSolve(p, kPtcSeconds);
        status = t.status;
        attempts.push_back(t.seconds);
        if (t.seconds <= kReturnBoundSeconds)
            break;
    }
    return attempts;
}

std::string describe(const std::vector<double> &attempts)
{
    std::string out;
    for (double a : attempts)
        out += (out.empty() ? "" : ", ") + std::to_string(a) + " s";
    return out;
}

void report(const std::string &what, double seconds, const std::string &detail = {})
{
    std::printf("[ measure  ] %-40s %9.6f s %s\n", what.c_str(), seconds, detail.c_str());
    ::testing::Test::RecordProperty(what, std::to_string(seconds));
}

class PlannerContract : public ::testing::TestWithParam<ContractCase>
{
protected:
    const ContractCase &param() const
    {
        return GetParam();
    }
    /// Third-party planners may be incomplete (a plugin may only know straight lines); PathLab's own must
    /// solve every solvable problem here.
    bool mustSolveObstacleProblems() const
    {
        return param().origin == PlannerOrigin::PathLab;
    }
};

// ---------------------------------------------------------------------------------------------------------
// The contract

TEST_P(PlannerContract, SolveClearSolve)
{
    Planning p = makePlanning(param(), kFree);
    p.planner->clear();
    EXPECT_TRUE(isStatus(timedSolve(p, kSolveSeconds).status, ob::PlannerStatus::EXACT_SOLUTION));
    p.planner->clear();
    p.pdef->clearSolutionPaths();
    EXPECT_TRUE(isStatus(timedSolve(p, kSolveSeconds).status, ob::PlannerStatus::EXACT_SOLUTION));
    ASSERT_TRUE(p.pdef->getSolutionPath());
    EXPECT_TRUE(validPath(kFree, p, *p.pdef->getSolutionPath()->as<og::PathGeometric>()));
    // A second solve without clear() continues from what the planner has (OMPL's PlannerTest does this).
    EXPECT_TRUE(isStatus(timedSolve(p, kSolveSeconds).status, ob::PlannerStatus::EXACT_SOLUTION));

    // A condition that is already true: return at once, without crashing, whatever the status.
    p.planner->clear();
    auto t0 = Clock::now();
    ob::PlannerStatus status = p.planner->solve(ob::plannerAlwaysTerminatingCondition());
    double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    expectConsistent(p, status);
    EXPECT_LT(seconds, kPtcSeconds * PATHLAB_TEST_TIME_SCALE)
        << "solve() with an always-true condition took " << seconds << " s";
    p.planner->clear();
    p.planner->clear();
    p.pdef->clearSolutionPaths();
    EXPECT_TRUE(isStatus(timedSolve(p, kSolveSeconds).status, ob::PlannerStatus::EXACT_SOLUTION));
}

/// The check: only the start and goal states are valid, so no motion is; a 0.1 s condition must
/// make solve() return within 0.2 s. RRTConnect runs the same test as the reference.
TEST_P(PlannerContract, ReturnsPromptlyWhenOnlyStartAndGoalAreValid)
{
    const Problem2D &problem = kFree;
    auto onlyEndpoints = [problem](const ob::State *s)
    {
        const double x = coord(s, 0), y = coord(s, 1);
        return (x == problem.start[0] && y == problem.start[1]) || (x == problem.goal[0] && y == problem.goal[1]);
    };
    for (bool reference : {false, true})
    {
        ob::PlannerStatus status;
        std::string label;
        auto attempts = promptness(
            [&]
            {
                Planning p =
                    reference ? makeReference(problem, onlyEndpoints) : makePlanning(param(), problem, onlyEndpoints);
                label = p.label;
                return p;
            },
            status);
        report(label + " only-start-goal", attempts.back(), statusName(status) + " after " + describe(attempts));
        EXPECT_LE(attempts.back(), kReturnBoundSeconds) << label << " returned after " << describe(attempts);
        EXPECT_FALSE(isStatus(status, ob::PlannerStatus::EXACT_SOLUTION)) << "no valid motion exists";
    }
}

/// No path exists (the goal is walled in) and the validity checker says so only state by state: planners
/// that keep searching must still stop at the condition.
TEST_P(PlannerContract, ReturnsPromptlyWhenTheGoalIsEnclosed)
{
    for (bool reference : {false, true})
    {
        ob::PlannerStatus status;
        std::string label;
        auto attempts = promptness(
            [&]
            {
                Planning p = reference ? makeReference(kEnclosedGoal) : makePlanning(param(), kEnclosedGoal);
                label = p.label;
                return p;
            },
            status);
        report(label + " enclosed-goal", attempts.back(), statusName(status) + " after " + describe(attempts));
        EXPECT_LE(attempts.back(), kReturnBoundSeconds) << label << " returned after " << describe(attempts);
        EXPECT_FALSE(isStatus(status, ob::PlannerStatus::EXACT_SOLUTION)) << "no path exists";
    }
}

/// Splits OMPL's range hint "lo:hi" or "lo:step:hi" and checks @p value lies in it; "a,b,c" lists values.
::testing::AssertionResult inSuggestedRange(const std::string &value, const std::string &range)
{
    std::vector<std::string> parts;
    const char separator = range.find(':') != std::string::npos ? ':' : ',';
    std::stringstream stream(range);
    for (std::string part; std::getline(stream, part, separator);)
        parts.push_back(part);
    if (separator == ',')
    {
        // A generic GUI turns a list into a choice and "lo:step:hi" into a spin box. One word is a free-form
        // parameter's suggestion (AStar's resolutions: "auto" or a typed list), so it must be the default.
        if (parts.size() < 2)
        {
            if (value == range)
                return ::testing::AssertionSuccess();
            return ::testing::AssertionFailure()
                   << "one-word hint '" << range << "' is not the default '" << value << "' (nor lo:hi, nor a list)";
        }
        if (std::find(parts.begin(), parts.end(), value) != parts.end())
            return ::testing::AssertionSuccess();
        return ::testing::AssertionFailure() << "'" << value << "' is not one of '" << range << "'";
    }
    if (parts.size() < 2 || parts.size() > 3)
        return ::testing::AssertionFailure() << "malformed range '" << range << "'";
    try
    {
        const double lo = std::stod(parts.front()), hi = std::stod(parts.back()), v = std::stod(value);
        if (lo > hi)
            return ::testing::AssertionFailure() << "empty range '" << range << "'";
        if (v < lo || v > hi)
            return ::testing::AssertionFailure() << "default " << value << " outside '" << range << "'";
    }
    catch (const std::exception &)
    {
        return ::testing::AssertionFailure() << "'" << value << "' or '" << range << "' is not numeric";
    }
    return ::testing::AssertionSuccess();
}

TEST_P(PlannerContract, ParametersRoundTripAndOfferRanges)
{
    Planning p = makePlanning(param(), kFree);
    const auto &params = p.planner->params().getParams();
    EXPECT_FALSE(params.empty()) << "a planner with tunables must declare them (declareParam)";
    for (const auto &[name, parameter] : params)
    {
        SCOPED_TRACE("parameter " + name);
        const std::string value = parameter->getValue();
        // Generic GUIs (PathLab's panel, OMPL.app) build a widget from the hint and hide a parameter without one.
        EXPECT_FALSE(parameter->getRangeSuggestion().empty()) << "no range suggestion";
        if (!parameter->getRangeSuggestion().empty())
        {
            EXPECT_TRUE(inSuggestedRange(value, parameter->getRangeSuggestion()));
        }
        EXPECT_TRUE(p.planner->params().setParam(name, value)) << "setParam(" << name << ", '" << value << "')";
        EXPECT_EQ(parameter->getValue(), value);
    }
    // The round trip changed nothing that matters: the planner still solves.
    p.planner->clear();
    EXPECT_TRUE(isStatus(timedSolve(p, kSolveSeconds).status, ob::PlannerStatus::EXACT_SOLUTION));
}

/// approximateSolutions: a planner whose specs say false never returns APPROXIMATE_SOLUTION (checked on
/// every solve in this file); one that can, when switched to it, must say so in its specs.
TEST_P(PlannerContract, ApproximateSolutionsAsTheSpecsSay)
{
    for (const Problem2D *problem : {&kFree, &kWall, &kEnclosedGoal})
    {
        SCOPED_TRACE(problem->name);
        Planning p = makePlanning(param(), *problem);
        timedSolve(p, kPtcSeconds);  // expectConsistent() does the check
    }
    Planning p = makePlanning(param(), kEnclosedGoal);
    if (p.planner->params().hasParam("approximate_solutions"))
    {
        ASSERT_TRUE(p.planner->params().setParam("approximate_solutions", "1"));
        p.planner->clear();
        Timed t = timedSolve(p, kPtcSeconds);
        if (isStatus(t.status, ob::PlannerStatus::APPROXIMATE_SOLUTION))
        {
            EXPECT_TRUE(p.planner->getSpecs().approximateSolutions);
        }
        EXPECT_TRUE(p.planner->getSpecs().approximateSolutions)
            << "an approximate_solutions parameter, but specs_.approximateSolutions is false";
    }
}

/// optimizingPaths: a planner that does not optimize returns as soon as it has a path, even when the
/// objective is never satisfied (OMPL's default cost threshold); every planner returns early once the
/// objective's threshold is met.
TEST_P(PlannerContract, StopsAtTheFirstSolutionUnlessOptimizing)
{
    const bool optimizing = makePlanning(param(), kFree).planner->getSpecs().optimizingPaths;
    {
        Planning p = makePlanning(param(), kWall);
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(p.si);
        objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
        p.pdef->setOptimizationObjective(objective);
        Timed t = timedSolve(p, 2.0);
        if (mustSolveObstacleProblems() || t.status)
        {
            EXPECT_TRUE(isStatus(t.status, ob::PlannerStatus::EXACT_SOLUTION)) << statusName(t.status);
            EXPECT_LT(t.seconds, 1.0 * PATHLAB_TEST_TIME_SCALE)
                << "any path meets the objective, yet solve() took " << t.seconds << " s";
        }
    }
    if (!optimizing)
    {
        Planning p = makePlanning(param(), kWall);
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(p.si);
        objective->setCostThreshold(ob::Cost(0.0));  // unreachable: only time would stop an optimizer
        p.pdef->setOptimizationObjective(objective);
        Timed t = timedSolve(p, 2.0);
        if (mustSolveObstacleProblems() || t.status)
        {
            EXPECT_TRUE(isStatus(t.status, ob::PlannerStatus::EXACT_SOLUTION)) << statusName(t.status);
            EXPECT_LT(t.seconds, 1.0 * PATHLAB_TEST_TIME_SCALE)
                << "specs_.optimizingPaths is false, yet solve() used " << t.seconds << " s of 2 s";
        }
    }
}

/// canReportIntermediateSolutions: without it, the problem's intermediate-solution callback is never called.
TEST_P(PlannerContract, IntermediateSolutionsAsTheSpecsSay)
{
    Planning p = makePlanning(param(), kWall);
    int calls = 0;
    p.pdef->setIntermediateSolutionCallback(
        [&calls](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost) { ++calls; });
    timedSolve(p, kSolveSeconds);
    if (!p.planner->getSpecs().canReportIntermediateSolutions)
    {
        EXPECT_EQ(calls, 0) << "specs_.canReportIntermediateSolutions is false";
    }
}

/// A region that can only be tested (not sampled): within 0.05 of (0.9, 0.85).
class DiscGoal : public ob::GoalRegion
{
public:
    explicit DiscGoal(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si)
    {
        threshold_ = 0.05;
    }
    double distanceGoal(const ob::State *state) const override
    {
        return std::hypot(coord(state, 0) - 0.9, coord(state, 1) - 0.85);
    }
};

/// recognizedGoal: a planner solves the goal types its specs name and refuses the others with
/// UNRECOGNIZED_GOAL_TYPE (as OMPL's RRTConnect does), instead of crashing or misreading them.
TEST_P(PlannerContract, GoalTypesAsTheSpecsSay)
{
    {
        SCOPED_TRACE("GoalRegion without sampling");
        Planning p = makePlanning(param(), kFree);
        auto goal = std::make_shared<DiscGoal>(p.si);
        p.pdef->setGoal(goal);
        p.planner->clear();
        Timed t = timedSolve(p, kSolveSeconds);
        if (goal->hasType(p.planner->getSpecs().recognizedGoal))
        {
            ASSERT_TRUE(isStatus(t.status, ob::PlannerStatus::EXACT_SOLUTION)) << statusName(t.status);
            const auto *path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
            EXPECT_TRUE(goal->isSatisfied(path->getState(path->getStateCount() - 1)));
            EXPECT_TRUE(path->check());
        }
        else
            EXPECT_TRUE(isStatus(t.status, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)) << statusName(t.status);
    }
    {
        // Every planner here takes sampleable goals; GoalStates with one unreachable (walled-in) state.
        SCOPED_TRACE("GoalStates, the first one enclosed");
        Planning p = makePlanning(param(), kEnclosedGoal);
        auto goal = std::make_shared<ob::GoalStates>(p.si);
        ob::ScopedState<ob::RealVectorStateSpace> enclosed(p.si), reachable(p.si);
        enclosed[0] = 0.8;
        enclosed[1] = 0.8;
        reachable[0] = 0.3;
        reachable[1] = 0.9;
        goal->addState(enclosed);
        goal->addState(reachable);
        p.pdef->setGoal(goal);
        p.planner->clear();
        ASSERT_TRUE(goal->hasType(p.planner->getSpecs().recognizedGoal));
        Timed t = timedSolve(p, kSolveSeconds);
        ASSERT_TRUE(isStatus(t.status, ob::PlannerStatus::EXACT_SOLUTION)) << statusName(t.status);
        const auto *path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
        EXPECT_LT(p.si->distance(path->getState(path->getStateCount() - 1), reachable.get()), 1e-9);
        EXPECT_TRUE(validPath(kEnclosedGoal, p, *path));
    }
}

TEST_P(PlannerContract, PlannerDataAfterSolve)
{
    Planning p = makePlanning(param(), kWall);
    Timed t = timedSolve(p, kSolveSeconds);
    if (!mustSolveObstacleProblems() && !t.status)
    {
        p = makePlanning(param(), kFree);
        t = timedSolve(p, kSolveSeconds);
    }
    ASSERT_TRUE(isStatus(t.status, ob::PlannerStatus::EXACT_SOLUTION)) << statusName(t.status);
    ob::PlannerData data(p.si);
    p.planner->getPlannerData(data);
    EXPECT_GT(data.numVertices(), 0u);
    EXPECT_GT(data.numEdges(), 0u);
    EXPECT_GE(data.numStartVertices(), 1u) << "start vertices are marked, as OMPL's planners do";
    EXPECT_GE(data.numGoalVertices(), 1u) << "goal vertices are marked, as OMPL's planners do";
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        ASSERT_NE(data.getVertex(i).getState(), nullptr);
    // After clear() the planner forgets its search.
    p.planner->clear();
    ob::PlannerData cleared(p.si);
    p.planner->getPlannerData(cleared);
    EXPECT_LT(cleared.numVertices(), data.numVertices());
}

/// Free space and a wall: solved, and the paths pass check() and the fine re-check; RRTConnect solves the
/// same problems in the same test and its paths pass the same checks.
TEST_P(PlannerContract, SolvesFreeAndWallProblemsBesideRRTConnect)
{
    for (const Problem2D *problem : {&kFree, &kWall})
    {
        SCOPED_TRACE(problem->name);
        for (bool reference : {false, true})
        {
            Planning p = reference ? makeReference(*problem) : makePlanning(param(), *problem);
            Timed t = timedSolve(p, kSolveSeconds);
            const std::string who = p.label + " " + problem->name;
            if (!reference && !mustSolveObstacleProblems() && !problem->boxes.empty() && !t.status)
            {
                report(who, t.seconds, statusName(t.status) + " (plugin planners may be incomplete)");
                continue;
            }
            ASSERT_TRUE(isStatus(t.status, ob::PlannerStatus::EXACT_SOLUTION)) << who << ": " << statusName(t.status);
            const auto *path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
            report(who, t.seconds, "length " + std::to_string(path->length()));
            if (reference)
            {
                // The issue asks check() of the reference; the fine re-check is the planners' own contract
                // (RRTConnect, too, validates motions only at the space's resolution), so it is only logged.
                EXPECT_TRUE(path->check()) << who;
                if (auto fine = validPath(*problem, p, *path); !fine)
                    std::printf("[ note     ] %s: %s\n", who.c_str(), fine.message());
            }
            else
                EXPECT_TRUE(validPath(*problem, p, *path)) << who;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Registered, PlannerContract, ::testing::ValuesIn(contractCases()),
                         [](const ::testing::TestParamInfo<ContractCase> &info) { return info.param.label; });

// The parametrized suite is only as good as its list: it must hold all of ours and the plugin.
TEST(PlannerContractList, CoversPathLabPlannersAndThePlugin)
{
    std::vector<std::string> labels;
    for (const auto &c : contractCases())
        labels.push_back(c.label);
    for (const char *expected : {"AStar", "WorkspaceAStar", "Bezier", "StraightLine"})
        EXPECT_NE(std::find(labels.begin(), labels.end(), expected), labels.end()) << expected;
    EXPECT_TRUE(contractRegistry().loadErrors().empty());
    const auto *straightLine = contractRegistry().find("StraightLine");
    ASSERT_NE(straightLine, nullptr);
    EXPECT_EQ(straightLine->origin, PlannerOrigin::Plugin);
}

}  // namespace
