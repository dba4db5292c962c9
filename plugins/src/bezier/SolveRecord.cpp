#include "SolveRecord.h"

#include <sstream>
#include <utility>

#include <ompl/util/Console.h>

namespace pathlab::planners::bezier
{

std::string describeIssues(const char *what, const std::vector<BezierCurveIssue> &issues)
{
    std::ostringstream out;
    out << what;
    for (std::size_t i = 0; i < issues.size(); ++i)
    {
        const BezierCurveIssue &issue = issues[i];
        out << (i == 0 ? ": " : "; ") << toString(issue.kind) << " for lambda in [" << issue.lambdaBegin << ", "
            << issue.lambdaEnd << "]";
        if (issue.segment > 0)
            out << " of segment " << issue.segment;
        if (!issue.obstacle.empty())
            out << " (" << issue.obstacle << ")";  // the describer's words, e.g. "link 'a' hits obstacle 'b'"
    }
    return out.str();
}

SolveOutcome SolveRecord::fail(const std::string &who, SolveOutcome outcome, BezierFailure failure)
{
    failure_ = std::move(failure);
    if (failure_.message.empty())
        failure_.message = describeIssues(toString(failure_.kind), failure_.issues);
    report_ = SolveReport{outcome, failure_.message};
    if (failure_.kind == BezierFailureKind::Timeout)
        OMPL_INFORM("%s: %s", who.c_str(), failure_.message.c_str());
    else
        OMPL_ERROR("%s: %s", who.c_str(), failure_.message.c_str());
    return outcome;
}

SolveOutcome SolveRecord::succeed(std::string message)
{
    failure_ = BezierFailure{};
    report_ = SolveReport{SolveOutcome::ExactSolution, std::move(message)};
    return SolveOutcome::ExactSolution;
}

}  // namespace pathlab::planners::bezier
