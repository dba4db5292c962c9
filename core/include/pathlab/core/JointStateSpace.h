#pragma once
/// @file
/// The OMPL state space of a RobotModel's joints.

#include <memory>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core
{

/// Joint state space of @p robot: one real dimension per actuated joint, bounded by the URDF limits
/// (continuous joints by [-pi, pi]), with dimension names set to the joint names. Its default projection of
/// 1- and 2-D spaces is the identity (OMPL 1.5.2's own one reads the wrong number of values).
std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointStateSpace(const RobotModel &robot);

}  // namespace pathlab::core
