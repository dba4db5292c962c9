#pragma once
// What a BezierCurvePlanner's solve() fills: the last solve's results and the spare states kept between solves.

#include <memory>

#include "LastSolve.h"
#include "StateList.h"
#include "pathlab/planners/BezierCurvePlanner.h"

namespace pathlab::planners
{

struct BezierCurvePlanner::Results
{
    explicit Results(const ompl::base::SpaceInformationPtr &si) : last(si) {}
    bezier::LastSolve last;
    std::unique_ptr<bezier::StateCache> stateCache;  // spare states, from solve to solve

    bezier::StateCache *cache(const ompl::base::SpaceInformation *si)
    {
        if (!stateCache)
            stateCache = std::make_unique<bezier::StateCache>(si);
        return stateCache.get();
    }
};

}  // namespace pathlab::planners
