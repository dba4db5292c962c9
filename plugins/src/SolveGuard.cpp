#include "SolveGuard.h"

#include <cstdio>
#include <vector>

#include <ompl/util/Console.h>

namespace ob = ompl::base;

namespace pathlab::planners
{

std::string formatMessage(const char *format, ...)
{
    std::va_list args;
    va_start(args, format);
    std::va_list again;
    va_copy(again, args);
    const int length = std::vsnprintf(nullptr, 0, format, args);
    va_end(args);
    std::string text;
    if (length > 0)
    {
        std::vector<char> buffer(static_cast<std::size_t>(length) + 1);
        std::vsnprintf(buffer.data(), buffer.size(), format, again);
        text.assign(buffer.data(), static_cast<std::size_t>(length));
    }
    va_end(again);
    return text;
}

ob::PlannerStatus finishSolve(const ob::Planner &planner, SolveReport &last, SolveReport report)
{
    last = std::move(report);
    if (last.message.empty())
        last.message = toString(last.outcome);
    const char *name = planner.getName().c_str();
    switch (last.outcome)
    {
        case SolveOutcome::InvalidStart:
        case SolveOutcome::InvalidGoal:
        case SolveOutcome::UnrecognizedGoal:
        case SolveOutcome::UnsupportedProblem:
        case SolveOutcome::InternalError:
            OMPL_ERROR("%s: %s", name, last.message.c_str());
            break;
        case SolveOutcome::NoPathAtResolution:
        case SolveOutcome::CurveCollides:
            OMPL_WARN("%s: %s", name, last.message.c_str());
            break;
        case SolveOutcome::None:
        case SolveOutcome::ExactSolution:
        case SolveOutcome::ApproximateSolution:
        case SolveOutcome::Timeout:
            OMPL_INFORM("%s: %s", name, last.message.c_str());
            break;
    }
    return statusOf(last.outcome);
}

}  // namespace pathlab::planners
