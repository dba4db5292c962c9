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

}  // namespace pathlab::core
