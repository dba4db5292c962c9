#pragma once
// What the Bezier planners and the smoother keep of how their last run ended: the SolveOutcome with its line
// for people, and the detailed BezierFailure; logged once, through OMPL's output handler.

#include <exception>
#include <string>
#include <vector>

#include <ompl/base/PlannerStatus.h>

#include "pathlab/planners/BezierFailure.h"
#include "SolveGuard.h"
#include "pathlab/planners/SolveOutcome.h"

namespace pathlab::planners::bezier
{

/// "what: kind for lambda in [a, b] of segment s (obstacle); ..." for every issue.
std::string describeIssues(const char *what, const std::vector<BezierCurveIssue> &issues);

/// The outcome and failure report of the last run.
class SolveRecord
{
public:
    void reset()
    {
        failure_ = BezierFailure{};
        report_ = SolveReport{};
    }
    /// Records a run that returned no path and logs it (a timeout as information, anything else as an error).
    /// An empty message is made from the failure's issues. Returns @p outcome.
    SolveOutcome fail(const std::string &who, SolveOutcome outcome, BezierFailure failure);
    /// Records a run that returned a path, with @p message saying what it is.
    SolveOutcome succeed(std::string message);

    const BezierFailure &failure() const
    {
        return failure_;
    }
    const SolveReport &report() const
    {
        return report_;
    }

private:
    BezierFailure failure_;
    SolveReport report_;
};

/// Runs @p run, which returns a SolveOutcome, and returns its PlannerStatus (statusOf()). Nothing may throw
/// across the plugin boundary (catchAtSolveEdge(), SolveGuard.h): an exception becomes InternalError (CRASH) with
/// its message, recorded and logged as the Bezier planners record every ending.
template <class Run>
ompl::base::PlannerStatus guardedRun(SolveRecord &record, const std::string &who, Run &&run)
{
    return catchAtSolveEdge([&] { return ompl::base::PlannerStatus(statusOf(run())); },
                            [&](const std::string &what)
                            {
                                return ompl::base::PlannerStatus(
                                    statusOf(record.fail(who, SolveOutcome::InternalError,
                                                         {BezierFailureKind::InvalidInput, "exception: " + what, {}})));
                            });
}

}  // namespace pathlab::planners::bezier
