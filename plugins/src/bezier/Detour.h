#pragma once
// Stage 2a of the Bezier planner: one free waypoint beside the straight curve's obstacle.

#include <functional>
#include <vector>

#include <ompl/base/StateSampler.h>

#include "CurveShaper.h"
#include "FineChecks.h"
#include "StateList.h"

namespace pathlab::planners::bezier
{

/// Fits and checks a curve around a waypoint sequence; true when it found one (and kept it).
using FitAround = std::function<bool(const std::vector<const ompl::base::State *> &)>;

/// After the straight curve failed at @p straight: a free waypoint W sampled around the middle of its first
/// failing run (rings of doubling radius, from half the run's length) such that both legs start → W → goal
/// pass a probe (linesValid() at the probe stride, both legs bisected together, so most blocked candidates cost
/// a few checks); @p fitAround then fits and checks the curve around start, W, goal (the legs only
/// probed). One obstacle across the straight curve is usually passed this way, with a path much shorter
/// than a tree search's. Spends at most kDetourBudget times the straight curve's checks. W is kept in @p store.
bool detour(const FineChecks &checks, ompl::base::StateSampler &sampler, const StraightCurveFailure &straight,
            const ompl::base::State *start, const ompl::base::State *goal, StateList &store,
            const FitAround &fitAround);

}  // namespace pathlab::planners::bezier
