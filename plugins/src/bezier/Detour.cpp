#include "Detour.h"

#include <algorithm>

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

namespace
{

constexpr double kDetourBudget = 3.0;  // at most 3 straight curves' worth of checks
constexpr int kDetourPulls = 1;        // bisection steps pulling a detour waypoint in

}  // namespace

bool detour(const FineChecks &checks, ob::StateSampler &sampler, const StraightCurveFailure &straight,
            const ob::State *start, const ob::State *goal, StateList &store, const FitAround &fitAround)
{
    if (!straight.around)
        return false;
    const ob::SpaceInformation *si = checks.si();
    const ob::PlannerTerminationCondition &ptc = checks.ptc();
    const unsigned int stride = checks.probeStride();
    const double lineChecks = std::max(16.0, si->distance(start, goal) / checks.segment());
    const auto budget = static_cast<std::size_t>(kDetourBudget * lineChecks);
    const std::size_t checksBefore = checks.stats().checks;
    StateList scratch(si);
    double radius = std::max(2.0 * checks.jointStep(), 0.5 * straight.run);
    const double limit = 2.0 * si->getMaximumExtent();
    for (int ring = 0; ring < 16 && radius <= limit; ++ring, radius *= 2.0)
        for (int k = 0; k < 3; ++k)
        {
            if (ptc || checks.stats().checks - checksBefore >= budget)
                return false;
            ob::State *w = store.push();
            sampler.sampleUniformNear(w, straight.around, radius);
            if (!si->satisfiesBounds(w) || !checks.valid(w) || !checks.linesValid({{start, w}, {w, goal}}, stride))
            {
                store.pop();
                continue;
            }
            // Pull W towards the straight curve while both legs still pass (bisection): a shorter path.
            ob::State *pulled = scratch.empty() ? scratch.push() : scratch[0];
            ob::State *from = scratch.size() < 2 ? scratch.push() : scratch[1];
            si->copyState(from, w);
            double lo = 0.0;
            double hi = 1.0;
            for (int pull = 0; pull < kDetourPulls && !ptc; ++pull)
            {
                const double t = 0.5 * (lo + hi);
                si->getStateSpace()->interpolate(from, straight.around, t, pulled);
                if (checks.valid(pulled) && checks.linesValid({{start, pulled}, {pulled, goal}}, stride))
                {
                    lo = t;
                    si->copyState(w, pulled);
                }
                else
                    hi = t;
            }
            if (fitAround({start, w, goal}))
                return true;
        }
    return false;
}

}  // namespace pathlab::planners::bezier
