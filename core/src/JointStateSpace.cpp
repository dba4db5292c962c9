#include "pathlab/core/JointStateSpace.h"

#include <cmath>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/tools/config/MagicConstants.h>

namespace pathlab::core
{

namespace
{

/// OMPL 1.5.2's RealVectorIdentityProjectionEvaluator, the default projection of 1- and 2-D spaces, keeps
/// its copy size in bytes and projects that many doubles: KPIECE1, BKPIECE1, LBKPIECE1, SBL, ProjEST, PDST
/// abort in Eigen (or read past the state) on planar point-robot scenes. This is the same projection, right.
class IdentityProjection : public ompl::base::ProjectionEvaluator
{
public:
    explicit IdentityProjection(const ompl::base::StateSpace *space) : ompl::base::ProjectionEvaluator(space) {}
    unsigned int getDimension() const override
    {
        return space_->getDimension();
    }
    void defaultCellSizes() override
    {
        bounds_ = space_->as<ompl::base::RealVectorStateSpace>()->getBounds();
        cellSizes_.resize(getDimension());
        for (unsigned int i = 0; i < getDimension(); ++i)
            cellSizes_[i] = (bounds_.high[i] - bounds_.low[i]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
    }
    void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
    {
        const double *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < getDimension(); ++i)
            projection[i] = values[i];
    }
};

class JointStateSpace : public ompl::base::RealVectorStateSpace
{
public:
    using ompl::base::RealVectorStateSpace::RealVectorStateSpace;
    void registerProjections() override
    {
        if (getDimension() > 2)
            ompl::base::RealVectorStateSpace::registerProjections();
        else if (getDimension() > 0)
            registerDefaultProjection(std::make_shared<IdentityProjection>(this));
    }
};

}  // namespace

std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointStateSpace(const RobotModel &robot)
{
    const auto &joints = robot.joints();
    auto space = std::make_shared<JointStateSpace>(static_cast<unsigned int>(joints.size()));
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

}  // namespace pathlab::core
