#include "pathlab/planners/SolveOutcome.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

ob::PlannerStatus::StatusType statusOf(SolveOutcome outcome)
{
    switch (outcome)
    {
        case SolveOutcome::None:
            return ob::PlannerStatus::UNKNOWN;
        case SolveOutcome::ExactSolution:
            return ob::PlannerStatus::EXACT_SOLUTION;
        case SolveOutcome::ApproximateSolution:
            return ob::PlannerStatus::APPROXIMATE_SOLUTION;
        case SolveOutcome::Timeout:
            return ob::PlannerStatus::TIMEOUT;
        case SolveOutcome::InvalidStart:
            return ob::PlannerStatus::INVALID_START;
        case SolveOutcome::InvalidGoal:
            return ob::PlannerStatus::INVALID_GOAL;
        case SolveOutcome::UnrecognizedGoal:
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        case SolveOutcome::NoPathAtResolution:
        case SolveOutcome::CurveCollides:
        case SolveOutcome::UnsupportedProblem:
            return ob::PlannerStatus::ABORT;
        case SolveOutcome::InternalError:
            return ob::PlannerStatus::CRASH;
    }
    return ob::PlannerStatus::UNKNOWN;
}

const char *toString(SolveOutcome outcome)
{
    switch (outcome)
    {
        case SolveOutcome::None:
            return "none";
        case SolveOutcome::ExactSolution:
            return "exact solution";
        case SolveOutcome::ApproximateSolution:
            return "approximate solution";
        case SolveOutcome::Timeout:
            return "timeout";
        case SolveOutcome::InvalidStart:
            return "invalid start";
        case SolveOutcome::InvalidGoal:
            return "invalid goal";
        case SolveOutcome::UnrecognizedGoal:
            return "unrecognized goal type";
        case SolveOutcome::NoPathAtResolution:
            return "no path at this resolution";
        case SolveOutcome::CurveCollides:
            return "paper curve collides";
        case SolveOutcome::UnsupportedProblem:
            return "unsupported problem";
        case SolveOutcome::InternalError:
            return "internal error";
    }
    return "unknown outcome";
}

OutcomeReporter::~OutcomeReporter() = default;

}  // namespace pathlab::planners
