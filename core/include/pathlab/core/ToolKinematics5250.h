#pragma once
/// @file
/// The planners' ToolKinematics interface for the Lab-Volt 5250, on top of its closed-form IK.

#include <memory>
#include <optional>

#include "pathlab/core/JointStateSpace.h"
#include "pathlab/core/Kinematics.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::core
{

/// Settings of LabVolt5250ToolKinematics.
struct ToolKinematics5250Settings
{
    /// When set, every IK uses this tool pitch (rad; −π/2 = gripper down) instead of searching one.
    std::optional<double> fixedPitch;
    /// Without a seed, position-only IK prefers this pitch (gripper down).
    double preferredPitch = -M_PI / 2;
    /// Coarse pitch sweep of position-only IK (see LabVolt5250Kinematics::PositionOptions::samples).
    int pitchSamples = 120;
};

/// Tool-point kinematics of the Lab-Volt 5250 for workspace planners.
///
/// The OMPL state is one of makeJointStateSpace(model)'s, read through its JointStateLayout: joint i of
/// RobotModel::joints(), in radians. forward() is the URDF's forward kinematics of the tool link;
/// inverse() is the closed-form IK: position-only (pitch searched) or at the fixed pitch, returning the
/// branch nearest to the seed in joint space (the roll, which does not move the tool point, is kept from
/// the seed). Without a seed it takes the solution whose pitch is nearest the preferred pitch (front reach
/// and elbow up first on ties). Thread-safe: no mutable state.
class LabVolt5250ToolKinematics : public planners::ToolKinematics
{
public:
    /// @throws Error when @p model is not 5250-shaped (see LabVolt5250Kinematics).
    explicit LabVolt5250ToolKinematics(std::shared_ptr<const RobotModel> model,
                                       ToolKinematics5250Settings settings = ToolKinematics5250Settings());

    unsigned int workspaceDimension() const override
    {
        return 3;
    }
    Eigen::Vector3d forward(const ompl::base::State *state) const override;
    bool inverse(const Eigen::Vector3d &point, const ompl::base::State *seed, ompl::base::State *result) const override;

    const LabVolt5250Kinematics &kinematics() const
    {
        return kinematics_;
    }
    const RobotModel &model() const
    {
        return *model_;
    }
    const ToolKinematics5250Settings &settings() const
    {
        return settings_;
    }

private:
    std::shared_ptr<const RobotModel> model_;
    LabVolt5250Kinematics kinematics_;
    ToolKinematics5250Settings settings_;
    JointStateLayout layout_;
};

}  // namespace pathlab::core
