#include "pathlab/core/ToolKinematics5250.h"

#include <algorithm>
#include <optional>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

const RobotModel &checked(const std::shared_ptr<const RobotModel> &model)
{
    if (!model)
        throw Error("LabVolt5250ToolKinematics: no robot model");
    return *model;
}

}  // namespace

LabVolt5250ToolKinematics::LabVolt5250ToolKinematics(std::shared_ptr<const RobotModel> model,
                                                     ToolKinematics5250Settings settings)
  : model_(std::move(model)), kinematics_(checked(model_)), settings_(settings), layout_(JointStateLayout::of(*model_))
{
}

Eigen::Vector3d LabVolt5250ToolKinematics::forward(const ompl::base::State *state) const
{
    return model_->toolPosition(JointValues(layout_, state).data());
}

bool LabVolt5250ToolKinematics::inverse(const Eigen::Vector3d &point, const ompl::base::State *seed,
                                        ompl::base::State *result) const
{
    using K = LabVolt5250Kinematics;
    K::Joints seedJoints{};
    std::optional<JointValues> seedRead;
    if (seed)
        seedRead.emplace(layout_, seed);
    const double *seedValues = seedRead ? seedRead->data() : nullptr;
    if (seedValues)
        seedJoints = kinematics_.fromModel(seedValues);

    K::Result solutions;
    if (settings_.fixedPitch)
    {
        K::Target target;
        target.position = point;
        target.pitch = *settings_.fixedPitch;
        target.roll = seedValues ? seedJoints[4] : 0.0;
        solutions = kinematics_.solve(target);
        // The roll does not move the tool point: keep the seed's on every branch for continuity.
        if (seedValues)
            for (std::size_t i = 0; i < solutions.count; ++i)
                solutions.solutions[i].q[4] = seedJoints[4];
    }
    else
    {
        K::PositionOptions options;
        options.preferredPitch = settings_.preferredPitch;
        options.seed = seedValues ? seedJoints.data() : nullptr;
        options.samples = settings_.pitchSamples;
        options.allBranches = false;  // only the nearest is used
        solutions = kinematics_.solvePosition(point, options);
    }
    if (!solutions.ok())
        return false;

    // Position-only results come best first; a fixed pitch needs the explicit nearest-to-seed choice.
    const int chosen = seedValues ? K::nearest(solutions, seedJoints) : 0;
    // Contiguous states are written in place (seed and result may be one state); others through a copy.
    std::vector<double> copy;
    double *out = nullptr;
    if (layout_.contiguous())
        out = result->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    else
    {
        copy.resize(model_->dof());
        out = copy.data();
    }
    const std::size_t dof = model_->dof();
    // Joints off the 5-axis chain (none on the 5250) keep the seed's values.
    if (seedValues && seedValues != out)
        std::copy(seedValues, seedValues + dof, out);
    else if (!seedValues)
        std::fill(out, out + dof, 0.0);
    kinematics_.toModel(solutions[static_cast<std::size_t>(chosen)].q, out);
    if (!layout_.contiguous())
        layout_.write(out, result);
    return true;
}

}  // namespace pathlab::core
