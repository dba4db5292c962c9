#include "pathlab/core/FclStateValidityChecker.h"

#include <cmath>

#include <ompl/base/SpaceInformation.h>

namespace pathlab::core
{

FclStateValidityChecker::FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const CollisionChecker> checker)
  : ompl::base::StateValidityChecker(si), checker_(std::move(checker)), layout_(*si->getStateSpace())
{
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    specs_.hasValidDirectionComputation = false;
}

bool FclStateValidityChecker::isValid(const ompl::base::State *state) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!si_->satisfiesBounds(state))
        return false;
    return !checker_->inCollision(JointValues(layout_, state).data());
}

void FclStateValidityChecker::enableCertification(double radius, double coarseRadius)
{
    grown_.reset();
    grownCoarse_.reset();
    certifiedRadius_ = coarseRadius_ = certificationPadding_ = 0.0;
    if (radius > 0.0 && std::isfinite(radius))
    {
        certificationPadding_ = radius * checker_->motionBound();
        grown_ = checker_->grownForMotion(radius);
        certifiedRadius_ = radius;
    }
    if (coarseRadius > 0.0 && std::isfinite(coarseRadius))
    {
        grownCoarse_ = checker_->grownForMotion(coarseRadius);
        coarseRadius_ = coarseRadius;
    }
}

bool FclStateValidityChecker::certifyCoarse(const ompl::base::State *state) const
{
    if (!grownCoarse_)
        return false;
    checks_.fetch_add(1, std::memory_order_relaxed);
    return si_->satisfiesBounds(state) && !grownCoarse_->inCollision(JointValues(layout_, state).data());
}

FclStateValidityChecker::Certainty FclStateValidityChecker::certifyCoarseOrCheck(const ompl::base::State *state) const
{
    return certifyWith(grownCoarse_.get(), state);
}

FclStateValidityChecker::Certainty FclStateValidityChecker::certify(const ompl::base::State *state) const
{
    return certifyWith(grown_.get(), state);
}

FclStateValidityChecker::Certainty FclStateValidityChecker::certifyWith(const CollisionChecker *grown,
                                                                        const ompl::base::State *state) const
{
    if (grown == nullptr)
        return isValid(state) ? Certainty::Valid : Certainty::Invalid;
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!si_->satisfiesBounds(state))
        return Certainty::Invalid;
    switch (grown->certify(JointValues(layout_, state).data()))
    {
        case CollisionChecker::Certification::Colliding:
            return Certainty::Invalid;
        case CollisionChecker::Certification::Free:
            return Certainty::Valid;
        case CollisionChecker::Certification::Certified:
            return Certainty::Certified;
    }
    return Certainty::Invalid;
}

double FclStateValidityChecker::clearance(const ompl::base::State *state) const
{
    return checker_->clearance(JointValues(layout_, state).data());
}

std::string FclStateValidityChecker::describeCollision(const ompl::base::State *state) const
{
    const JointValues values(layout_, state);
    const double *q = values.data();
    const auto &joints = checker_->robot().joints();
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (!joints[i].continuous && (q[i] < joints[i].lower || q[i] > joints[i].upper))
            return "joint '" + joints[i].name + "' outside its limits";
    return checker_->check(q).describe();
}

}  // namespace pathlab::core
