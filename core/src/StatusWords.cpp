#include "pathlab/core/StatusWords.h"

#include "pathlab/planners/SolveOutcome.h"

namespace ob = ompl::base;

namespace pathlab::core
{

std::string statusWords(ob::PlannerStatus::StatusType status, std::string_view outcome)
{
    if (status != ob::PlannerStatus::ABORT)
        return ob::PlannerStatus(status).asString();
    std::string words(kAbortWord);
    if (!outcome.empty())
        words.append(": ").append(outcome);
    return words;
}

std::string outcomeWords(const ob::Planner &planner)
{
    const auto *reporter = dynamic_cast<const planners::OutcomeReporter *>(&planner);
    if (!reporter || reporter->lastReport().outcome == planners::SolveOutcome::None)
        return {};
    return planners::toString(reporter->lastReport().outcome);
}

}  // namespace pathlab::core
