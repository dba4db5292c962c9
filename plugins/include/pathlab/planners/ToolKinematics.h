#pragma once
/// @file
/// The one thing workspace planners need beyond OMPL: the tool point's kinematics.
/// A host program implements it for its robot (PathLab does it for the Lab-Volt 5250 in core).

#include <memory>

#include <Eigen/Core>
#include <ompl/base/State.h>

namespace pathlab::planners
{

/// Forward and inverse kinematics of a robot's tool point, in the planner's state space.
///
/// Workspace planners (WorkspaceAStar, BezierPaper with tool points, Bezier) plan over tool points and ask this
/// interface for the configuration of each node. Points are in the host's workspace units (PathLab: metres);
/// planar problems use x and y and leave z at 0. Implementations must be safe to call from several threads.
class ToolKinematics
{
public:
    virtual ~ToolKinematics() = default;

    /// 2 for a planar workspace, 3 for a spatial one.
    virtual unsigned int workspaceDimension() const = 0;

    /// Tool point of @p state.
    virtual Eigen::Vector3d forward(const ompl::base::State *state) const = 0;

    /// Writes into @p result a state whose tool point is @p point, choosing the inverse-kinematics branch
    /// nearest to @p seed (branch continuity along a path); @p seed may be nullptr.
    /// @return false when no configuration within the joint limits reaches @p point.
    virtual bool inverse(const Eigen::Vector3d &point, const ompl::base::State *seed,
                         ompl::base::State *result) const = 0;
};

using ToolKinematicsPtr = std::shared_ptr<ToolKinematics>;

}  // namespace pathlab::planners
