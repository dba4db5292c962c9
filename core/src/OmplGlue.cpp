#include "pathlab/core/OmplGlue.h"

#include <cmath>

#include <ompl/base/SpaceInformation.h>

namespace pathlab::core {

std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointStateSpace(const RobotModel &robot)
{
    const auto &joints = robot.joints();
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(static_cast<unsigned int>(joints.size()));
    ompl::base::RealVectorBounds bounds(static_cast<unsigned int>(joints.size()));
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        bounds.setLow(i, joints[i].continuous ? -M_PI : joints[i].lower);
        bounds.setHigh(i, joints[i].continuous ? M_PI : joints[i].upper);
        space->setDimensionName(static_cast<unsigned int>(i), joints[i].name);
    }
    space->setBounds(bounds);
    space->setName(robot.name() + "_joints");
    return space;
}

FclStateValidityChecker::FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const CollisionChecker> checker)
  : ompl::base::StateValidityChecker(si), checker_(std::move(checker))
{
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    specs_.hasValidDirectionComputation = false;
}

bool FclStateValidityChecker::isValid(const ompl::base::State *state) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!si_->satisfiesBounds(state))
        return false;
    return !checker_->inCollision(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
}

double FclStateValidityChecker::clearance(const ompl::base::State *state) const
{
    return checker_->clearance(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
}

}  // namespace pathlab::core

namespace pathlab::core {

std::string FclStateValidityChecker::describeCollision(const ompl::base::State *state) const
{
    const double *q = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const auto &joints = checker_->robot().joints();
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (!joints[i].continuous && (q[i] < joints[i].lower || q[i] > joints[i].upper))
            return "joint '" + joints[i].name + "' outside its limits";
    return checker_->check(q).describe();
}

SweptSphereMotionValidator::SweptSphereMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                       std::shared_ptr<const FclStateValidityChecker> validity,
                                                       double radius)
  : ompl::base::MotionValidator(si), validity_(std::move(validity)), radius_(radius)
{
}

Eigen::Vector3d SweptSphereMotionValidator::centre(const ompl::base::State *state) const
{
    return validity_->checker().robot().toolPose(state->as<ompl::base::RealVectorStateSpace::StateType>()->values)
        .translation();
}

bool SweptSphereMotionValidator::sweepFree(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    validity_->countCheck();
    return validity_->checker().capsuleFree(centre(s1), centre(s2), radius_);
}

bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    // OMPL's contract: s1 is valid; s2 and everything between must be checked.
    if (!si_->isValid(s2) || !sweepFree(s1, s2))
    {
        ++invalid_;
        return false;
    }
    ++valid_;
    return true;
}

bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                             std::pair<ompl::base::State *, double> &lastValid) const
{
    if (si_->satisfiesBounds(s2) && sweepFree(s1, s2))
    {
        ++valid_;
        return true;
    }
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
    ++invalid_;
    return false;
}

}  // namespace pathlab::core
