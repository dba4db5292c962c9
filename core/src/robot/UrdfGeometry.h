#pragma once
// A URDF <collision> or <visual> element as a LinkGeometry: primitives checked, meshes resolved through the
// package path and read (once per process) with their scale. Private to core/src/robot/.

#include <string>

#include <urdf_model/link.h>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core::detail
{

/// Where the element is and how to read its mesh.
struct GeometryContext
{
    std::string source;  ///< the URDF file (or loadUrdfString()'s source name): what relative paths start from
    std::string field;   ///< "link 'x' <collision>"
    const UrdfLoadOptions *options = nullptr;
    bool collision = false;  ///< collision geometry (convex hull when the options ask for it)
};

/// @throws Error naming the source and field: no geometry, a non-positive size, a non-finite origin, a mesh that
///         cannot be found or read.
LinkGeometry toGeometry(const urdf::GeometrySharedPtr &geometry, const urdf::Pose &origin,
                        const GeometryContext &context);

}  // namespace pathlab::core::detail
