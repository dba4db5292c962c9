#pragma once
/// @file
/// The edge of a PathLab planner's solve() (private header): the common pre-check, every exception caught and
/// reported, and the one way a SolveReport becomes the PlannerStatus returned and the line logged.
///
/// A planner's solve() is
/// @code
///     return guardedSolve(*this, report_, [&] { return searchBody(ptc); }, [&] { dropSearchState(); });
/// @endcode
/// where the body returns a SolveReport (outcome and message) instead of a PlannerStatus: statusOf() then picks
/// the status, so no planner chooses one by itself (the "PlannerStatus rule" in plugins/README.md).

#include <cstdarg>
#include <exception>
#include <string>
#include <utility>

#include <ompl/base/Planner.h>

#include "pathlab/planners/SolveOutcome.h"

namespace pathlab::planners
{

/// printf-style formatting of a report message.
std::string formatMessage(const char *format, ...) __attribute__((format(printf, 1, 2)));

/// Records @p report as how @p planner's solve() ended (into @p last), logs "<planner name>: <message>" through
/// OMPL's log (an error for bad input and internal errors, a warning when no path exists at this resolution or
/// the paper's curve collides, information otherwise) and returns statusOf(report.outcome).
ompl::base::PlannerStatus finishSolve(const ompl::base::Planner &planner, SolveReport &last, SolveReport report);

/// The plugin boundary itself: runs @p body (returning a PlannerStatus) and turns any exception into
/// @p onException(message), which must not throw. Every PathLab planner's solve() goes through here, directly or
/// through guardedSolve().
template <class Body, class OnException>
ompl::base::PlannerStatus catchAtSolveEdge(Body &&body, OnException &&onException) noexcept
{
    try
    {
        return body();
    }
    catch (const std::exception &e)
    {
        return onException(std::string(e.what()));
    }
    catch (...)
    {
        return onException(std::string("an unknown exception"));
    }
}

/**
   Runs @p body (returning a SolveReport) as the body of @p planner's solve(), so nothing is thrown across the
   plugin boundary and every ending is recorded and logged the same way:
   - @p last is reset to outcome None first;
   - Planner::checkValidity() (setup() when needed, then a problem definition with start states and a goal type
     the planner recognises) must pass: otherwise UnsupportedProblem with its message;
   - an exception from @p body (out of memory, a throwing validity checker or kinematics) calls @p abandon() (which
     must not throw: it drops whatever the failed solve left) and ends as InternalError with the exception's
     message.
*/
template <class Body, class Abandon>
ompl::base::PlannerStatus guardedSolve(ompl::base::Planner &planner, SolveReport &last, Body &&body,
                                       Abandon &&abandon) noexcept
{
    last = SolveReport{};
    try
    {
        planner.checkValidity();
    }
    catch (const std::exception &e)
    {
        return finishSolve(planner, last, {SolveOutcome::UnsupportedProblem, e.what()});
    }
    return catchAtSolveEdge(
        [&] { return finishSolve(planner, last, body()); },
        [&](const std::string &what)
        {
            abandon();
            return finishSolve(planner, last, {SolveOutcome::InternalError, "planning failed: " + what});
        });
}

}  // namespace pathlab::planners
