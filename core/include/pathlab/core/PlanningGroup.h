#pragma once
/// @file
/// The joints a problem plans for: an SRDF planning group's variables (or, without an SRDF, every joint), and the
/// values every other joint holds. A planning state holds only the planning joints' values; expand() turns it into
/// a configuration of the whole robot.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "pathlab/core/RobotModel.h"
#include "pathlab/core/Scene.h"
#include "pathlab/core/Srdf.h"

namespace pathlab::core
{

/// Planning joints and held values over a full RobotModel.
struct PlanningGroup
{
    std::string name;  ///< the SRDF group; empty when the whole robot plans (no SRDF)
    /// Planning joints: indices in the full model's joints(), ascending (root to tip along a chain). Mimic joints
    /// are never among them (they follow their master) and neither are SRDF passive joints.
    std::vector<int> joints;
    /// A whole configuration (full model's dof() values): what joints outside the group hold (the scene's
    /// `robot.joints`, else RobotModel::defaultConfiguration()); the planning joints' entries are placeholders.
    std::vector<double> held;

    /// True when every joint of the robot plans (nothing held).
    bool wholeRobot() const
    {
        return joints.size() == held.size();
    }
    /// The full configuration for planning values @p planning (joints.size() values) into @p full (held.size()).
    void expand(const double *planning, double *full) const;
    std::vector<double> expand(const std::vector<double> &planning) const;
    /// The planning values of a full configuration.
    std::vector<double> planningValues(const std::vector<double> &full) const;
};

/// Builds the planning group @p group of @p srdf (or every joint without @p srdf; @p group must then be empty),
/// holding the joints of @p held at their values.
/// @throws Error (citing @p source, the scene) for an unknown group, a held joint the robot lacks or a mimic
///         joint held (its master is what to set), a value outside the joint's limits.
PlanningGroup makePlanningGroup(const RobotModel &full, const SrdfModel *srdf, const std::string &group,
                                const std::vector<JointValue> &held, const std::string &source);

/// The planning values of SRDF group state @p state of @p group, joints it does not name at their held value.
/// @throws Error naming the state and the groups that have states when there is no such state.
std::vector<double> groupStateValues(const RobotModel &full, const SrdfModel &srdf, const PlanningGroup &group,
                                     const std::string &state);

/// A scene's robot as a problem plans for it: the URDF robot with its meshes (resolved through the scene's
/// packages and the environment), its SRDF, the planning group, and the model restricted to the group.
struct SceneRobotModel
{
    std::shared_ptr<const RobotModel> full;      ///< every joint
    std::shared_ptr<const RobotModel> planning;  ///< the group's joints (the same as full when the whole robot plans)
    std::optional<SrdfModel> srdf;
    PlanningGroup group;
};

/// Loads @p robot of @p scene. The tool link is the scene's `tool_link`; with an SRDF and no `tool_link` in the
/// URDF ("tcp" by default), the link of the end effector attached to the group, else the group's last chain tip.
/// @throws Error citing the scene file and the robot field (urdf, srdf, group, joints) with the cause.
SceneRobotModel loadSceneRobot(const Scene &scene, const UrdfRobot &robot);

}  // namespace pathlab::core
