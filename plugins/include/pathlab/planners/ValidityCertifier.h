#pragma once
/// @file
/// Optional interface of a StateValidityChecker that vouches for a neighbourhood of a state, not only the state.

#include <ompl/base/State.h>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/**
   A StateValidityChecker that also derives from this class can prove states near a checked one valid.
   certify(s) true means: every state within certifiedRadius() of s (in the state space's distance) that
   satisfies the space's bounds is valid. So a straight motion between two certified states at most
   2 * certifiedRadius() apart is valid along its whole length, not only at the states a discrete motion check
   samples; a planner needs to sample finely only where certify() says no. That is how the Bezier planner
   returns paths that pass a re-check at any finer resolution without sampling every segment finely
   (fine_checks). PathLab's FCL checker implements it with the robot grown by the farthest any of its points
   can move within the radius; any program may.
*/
class PATHLAB_PLANNERS_EXPORT ValidityCertifier
{
public:
    /// What certify() finds about a state.
    enum class Certainty
    {
        Invalid,   ///< the state is invalid (what isValid() would say)
        Valid,     ///< the state is valid; its neighbourhood may not be
        Certified  ///< every state within certifiedRadius() that satisfies the bounds is valid, this one too
    };

    virtual ~ValidityCertifier();

    /// The radius certify() vouches for, in the state space's distance; 0 when it vouches for nothing.
    virtual double certifiedRadius() const = 0;

    /// Checks @p state and, where it can, its neighbourhood, in one go: a planner that calls this instead of
    /// isValid() learns both for about the price of one check. Counts as one validity check.
    virtual Certainty certify(const ompl::base::State *state) const = 0;

    /// A larger radius that certifyCoarse() vouches for; 0 (the default) when there is none. It lets a planner
    /// skip whole stretches of a path: a polyline at most twice this long between two coarse-certified states
    /// lies in their two balls, so every state on it is valid without a check of its own.
    virtual double coarseRadius() const
    {
        return 0.0;
    }

    /// True when every state within coarseRadius() of @p state that satisfies the bounds is valid; false when
    /// that cannot be shown (which says nothing about @p state). Counts as one validity check.
    virtual bool certifyCoarse(const ompl::base::State * /*state*/) const
    {
        return false;
    }

    /// certifyCoarse() and, where it fails, the state's own validity, in one answer: Certified when every state
    /// within coarseRadius() is valid, else Valid or Invalid as isValid() would say. A motion check can then
    /// skip the stretches that coarse balls cover and check every other sample itself, at about one check per
    /// probe. The default asks certifyCoarse() and then certify() (two checks where the first fails); PathLab's
    /// checker answers in one pass.
    virtual Certainty certifyCoarseOrCheck(const ompl::base::State *state) const
    {
        if (certifyCoarse(state))
            return Certainty::Certified;
        return certify(state) == Certainty::Invalid ? Certainty::Invalid : Certainty::Valid;
    }
};

}  // namespace pathlab::planners
