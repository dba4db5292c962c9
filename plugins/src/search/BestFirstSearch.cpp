#include "search/BestFirstSearch.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

namespace ob = ompl::base;

namespace pathlab::planners::search
{

std::vector<ob::State *> SearchGraph::validGoalStates(const ob::Goal &goal, bool &explicitStates) const
{
    std::vector<ob::State *> states;
    explicitStates = true;
    if (const auto *gs = dynamic_cast<const ob::GoalState *>(&goal))
        states.push_back(si_->cloneState(gs->getState()));
    else if (const auto *gss = dynamic_cast<const ob::GoalStates *>(&goal))
        for (std::size_t i = 0; i < gss->getStateCount(); ++i)
            states.push_back(si_->cloneState(gss->getState(static_cast<unsigned>(i))));
    else
    {
        explicitStates = false;
        if (goal.hasType(ob::GOAL_SAMPLEABLE_REGION))
        {
            const auto *sampleable = static_cast<const ob::GoalSampleableRegion *>(&goal);
            for (unsigned i = 0; i < tunables_.goalSamples && sampleable->canSample(); ++i)
            {
                ob::State *st = si_->allocState();
                sampleable->sampleGoal(st);
                states.push_back(st);
            }
        }
    }
    std::vector<ob::State *> valid;
    for (ob::State *st : states)
        if (si_->satisfiesBounds(st) && si_->isValid(st))
            valid.push_back(st);
        else
            si_->freeState(st);
    return valid;
}

}  // namespace pathlab::planners::search
