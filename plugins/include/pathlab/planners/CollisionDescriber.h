#pragma once
/// @file
/// Optional interface of a StateValidityChecker that names what an invalid state hits.

#include <string>

#include <ompl/base/State.h>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Optional interface for a StateValidityChecker that can name what an invalid state hits. When the checker
/// given to OMPL also derives from this class, the Bezier planners report the obstacle of each colliding
/// λ interval (BezierCurveIssue::obstacle). Core's FCL checker implements it; any program may.
class PATHLAB_PLANNERS_EXPORT CollisionDescriber
{
public:
    virtual ~CollisionDescriber();

    /// Names of what @p state collides with, e.g. "box 'table'"; empty when it collides with nothing.
    virtual std::string describeCollision(const ompl::base::State *state) const = 0;
};

}  // namespace pathlab::planners
