// guardedSolve() (plugins/src/SolveGuard.h, private): the edge of a PathLab planner's solve(). Whatever the body
// does (reports an outcome, throws a std::exception, throws anything else) or the problem is (not set), solve()
// returns statusOf() of a recorded outcome, logs its message once at the level the outcome calls for, and never
// throws.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include "SolveGuard.h"

namespace
{

namespace ob = ompl::base;
using namespace pathlab::planners;

/// Collects OMPL's messages, with their levels, while alive.
class MessageLog : public ompl::msg::OutputHandler
{
public:
    MessageLog() : previous_(ompl::msg::getOutputHandler()), level_(ompl::msg::getLogLevel())
    {
        ompl::msg::useOutputHandler(this);
        ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
    }

    ~MessageLog() override
    {
        ompl::msg::useOutputHandler(previous_);
        ompl::msg::setLogLevel(level_);
    }

    void log(const std::string &text, ompl::msg::LogLevel level, const char * /*filename*/, int /*line*/) override
    {
        messages.emplace_back(level, text);
    }

    std::vector<std::pair<ompl::msg::LogLevel, std::string>> messages;

private:
    ompl::msg::OutputHandler *previous_;
    ompl::msg::LogLevel level_;
};

/// A planner whose solve() body is whatever the test sets.
class ScriptedPlanner : public ob::Planner
{
public:
    explicit ScriptedPlanner(const ob::SpaceInformationPtr &si) : ob::Planner(si, "Scripted") {}

    template <class Body>
    ob::PlannerStatus run(Body &&body)
    {
        return guardedSolve(*this, report, std::forward<Body>(body), [this] { ++abandoned; });
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
    {
        return ob::PlannerStatus::UNKNOWN;
    }

    SolveReport report;
    int abandoned{0};
};

struct Fixture
{
    Fixture()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 1.0);
        si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> a(space);
        ob::ScopedState<> b(space);
        a = std::vector<double>{0.1, 0.1};
        b = std::vector<double>{0.9, 0.9};
        pdef->setStartAndGoalStates(a, b);
    }

    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
};

TEST(SolveGuard, AReportBecomesItsStatusAndOneLogLineAtItsLevel)
{
    struct Case
    {
        SolveOutcome outcome;
        ob::PlannerStatus::StatusType status;
        ompl::msg::LogLevel level;
    };
    const Case cases[] = {
        {SolveOutcome::ExactSolution, ob::PlannerStatus::EXACT_SOLUTION, ompl::msg::LOG_INFO},
        {SolveOutcome::Timeout, ob::PlannerStatus::TIMEOUT, ompl::msg::LOG_INFO},
        {SolveOutcome::NoPathAtResolution, ob::PlannerStatus::ABORT, ompl::msg::LOG_WARN},
        {SolveOutcome::CurveCollides, ob::PlannerStatus::ABORT, ompl::msg::LOG_WARN},
        {SolveOutcome::UnsupportedProblem, ob::PlannerStatus::ABORT, ompl::msg::LOG_ERROR},
        {SolveOutcome::InvalidGoal, ob::PlannerStatus::INVALID_GOAL, ompl::msg::LOG_ERROR},
    };
    Fixture f;
    for (const Case &c : cases)
    {
        SCOPED_TRACE(toString(c.outcome));
        ScriptedPlanner planner(f.si);
        planner.setProblemDefinition(f.pdef);
        MessageLog log;
        const ob::PlannerStatus status = planner.run([&] { return SolveReport{c.outcome, "because of this"}; });
        EXPECT_EQ(status, c.status);
        EXPECT_EQ(planner.report.outcome, c.outcome);
        EXPECT_EQ(planner.report.message, "because of this");
        EXPECT_EQ(planner.abandoned, 0);
        ASSERT_EQ(log.messages.size(), 1U);
        EXPECT_EQ(log.messages[0].first, c.level);
        EXPECT_EQ(log.messages[0].second, "Scripted: because of this");
    }
}

TEST(SolveGuard, AReportWithoutAMessageGetsTheOutcomesWords)
{
    Fixture f;
    ScriptedPlanner planner(f.si);
    planner.setProblemDefinition(f.pdef);
    planner.run([] { return SolveReport{SolveOutcome::NoPathAtResolution, ""}; });
    EXPECT_EQ(planner.report.message, "no path at this resolution");
}

TEST(SolveGuard, ExceptionsBecomeInternalErrorsAfterAbandoning)
{
    Fixture f;
    ScriptedPlanner planner(f.si);
    planner.setProblemDefinition(f.pdef);
    ob::PlannerStatus status;
    EXPECT_NO_THROW(status = planner.run([]() -> SolveReport { throw std::runtime_error("checker failure"); }));
    EXPECT_EQ(status, ob::PlannerStatus::CRASH);
    EXPECT_EQ(planner.report.outcome, SolveOutcome::InternalError);
    EXPECT_EQ(planner.report.message, "planning failed: checker failure");
    EXPECT_EQ(planner.abandoned, 1);

    EXPECT_NO_THROW(status = planner.run([]() -> SolveReport { throw 42; }));
    EXPECT_EQ(status, ob::PlannerStatus::CRASH);
    EXPECT_EQ(planner.report.outcome, SolveOutcome::InternalError);
    EXPECT_NE(planner.report.message.find("unknown exception"), std::string::npos) << planner.report.message;
    EXPECT_EQ(planner.abandoned, 2);
}

TEST(SolveGuard, AProblemCheckValidityRejectsIsUnsupportedAndTheBodyNeverRuns)
{
    Fixture f;
    ScriptedPlanner planner(f.si);  // no problem definition
    bool ran = false;
    ob::PlannerStatus status;
    EXPECT_NO_THROW(status = planner.run(
                        [&]
                        {
                            ran = true;
                            return SolveReport{SolveOutcome::ExactSolution, ""};
                        }));
    EXPECT_EQ(status, ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.report.outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_FALSE(planner.report.message.empty());
    EXPECT_FALSE(ran);
    EXPECT_EQ(planner.abandoned, 0);
}

TEST(SolveGuard, EachSolveStartsFromAFreshReport)
{
    Fixture f;
    ScriptedPlanner planner(f.si);
    planner.setProblemDefinition(f.pdef);
    planner.run([] { return SolveReport{SolveOutcome::Timeout, "first"}; });
    SolveOutcome seen = SolveOutcome::ExactSolution;
    planner.run(
        [&]
        {
            seen = planner.report.outcome;  // what the body sees of the last report
            return SolveReport{SolveOutcome::ExactSolution, "second"};
        });
    EXPECT_EQ(seen, SolveOutcome::None);
    EXPECT_EQ(planner.report.message, "second");
}

TEST(SolveGuard, FormatMessageFormatsLikePrintf)
{
    EXPECT_EQ(formatMessage("%s step %g after %zu", "lattice", 0.5, std::size_t{12}), "lattice step 0.5 after 12");
    EXPECT_EQ(formatMessage("%s", ""), "");
    EXPECT_EQ(formatMessage("%s", std::string(5000, 'x').c_str()).size(), 5000U);
}

}  // namespace
