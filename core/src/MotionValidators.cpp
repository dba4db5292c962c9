#include "pathlab/core/MotionValidators.h"

#include <ompl/base/SpaceInformation.h>

namespace pathlab::core
{

namespace
{

/// When the thread's StopChecksScope condition holds, a motion with lastValid fails at its first state.
/// @return true when stopped (and @p lastValid then says so).
bool stoppedAtStart(const ompl::base::SpaceInformation &si, const ompl::base::State *s1,
                    std::pair<ompl::base::State *, double> &lastValid)
{
    if (!motionChecksStopped())
        return false;
    if (lastValid.first != nullptr)
        si.copyState(lastValid.first, s1);
    lastValid.second = 0.0;
    return true;
}

}  // namespace

bool StoppableMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    return !motionChecksStopped() && ompl::base::DiscreteMotionValidator::checkMotion(s1, s2);
}

bool StoppableMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                           std::pair<ompl::base::State *, double> &lastValid) const
{
    return !stoppedAtStart(*si_, s1, lastValid) && ompl::base::DiscreteMotionValidator::checkMotion(s1, s2, lastValid);
}

SweptSphereMotionValidator::SweptSphereMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                       std::shared_ptr<const FclStateValidityChecker> validity,
                                                       double radius)
  : ompl::base::MotionValidator(si), validity_(std::move(validity)), radius_(radius)
{
}

Eigen::Vector3d SweptSphereMotionValidator::centre(const ompl::base::State *state) const
{
    return validity_->checker().robot().toolPosition(JointValues(validity_->layout(), state).data());
}

bool SweptSphereMotionValidator::sweepFree(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    validity_->countCheck();
    return validity_->checker().capsuleFree(centre(s1), centre(s2), radius_);
}

// OMPL's valid_/invalid_ motion counters are plain integers, which threads sharing one validator would race
// on (TSan: the eight-thread test); PathLab counts checks in FclStateValidityChecker, atomically, instead.
bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    // OMPL's contract: s1 is valid; s2 and everything between must be checked. The swept capsule contains the
    // sphere at s2, so the sweep checks s2's collisions too and only its bounds are left (one check, not two).
    return !motionChecksStopped() && si_->satisfiesBounds(s2) && sweepFree(s1, s2);
}

bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                             std::pair<ompl::base::State *, double> &lastValid) const
{
    if (stoppedAtStart(*si_, s1, lastValid))
        return false;
    if (si_->satisfiesBounds(s2) && sweepFree(s1, s2))
        return true;
    // The bounds are a box and s1 is inside it, so only obstacles end the free part: bisect for its end.
    ompl::base::State *probe = si_->allocState();
    double lo = 0.0, hi = 1.0;
    while (hi - lo > 1e-6)
    {
        const double mid = 0.5 * (lo + hi);
        si_->getStateSpace()->interpolate(s1, s2, mid, probe);
        (si_->satisfiesBounds(probe) && sweepFree(s1, probe) ? lo : hi) = mid;
    }
    if (lastValid.first != nullptr)
        si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
    lastValid.second = lo;
    si_->freeState(probe);
    return false;
}

}  // namespace pathlab::core
