#pragma once
// The FCL side of collision checking: FCL geometry for a Shape (primitives, meshes as OBBRSS bounding-volume
// trees or convex hulls, cones) and the collision object PathLab places. Private to core/src/.

#include <memory>

#include <fcl/geometry/collision_geometry.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/narrowphase/collision_object.h>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core::detail
{

/// FCL geometry of @p shape grown by @p padding on every side (primitives exactly; a mesh by moving each of its
/// welded vertices out along its normal, as MoveIt pads meshes). With @p growth > 0 a mesh becomes the convex box
/// around its local bounds grown by padding + growth: a shape that contains the mesh grown by that much, for
/// CollisionChecker::grownForMotion(), whose bounds must hold, not be tight.
std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(const Shape &shape, double padding, double growth = 0.0);

/// Every FCL object PathLab makes. FCL's computeAABB() bounds a rotated object by the cube around its local
/// box's bounding sphere: for the 5250's upper arm (45 x 8 x 7.5 cm) that cube is 46 cm wide, and for a wall
/// turned 68 degrees it spans the whole table, so the broad phase handed near misses to the OBB test and the
/// narrow phase on most checks. Here the world AABB is the tight box around the rotated local box, and the
/// world OBB (FCL's own OBBd) is computed once per placement instead of once per pair tested.
class PlacedObject : public fcl::CollisionObjectd
{
public:
    using fcl::CollisionObjectd::CollisionObjectd;

    /// Sets the pose, the tight world AABB, and forgets the OBB.
    void place(const Eigen::Isometry3d &pose)
    {
        setTransform(pose);
        const fcl::AABBd &local = collisionGeometry()->aabb_local;
        const Eigen::Vector3d half = 0.5 * (local.max_ - local.min_);
        const Eigen::Vector3d centre = pose * local.center();
        // A sphere's local box is the same in every orientation.
        const Eigen::Vector3d reach =
            getNodeType() == fcl::GEOM_SPHERE ? half : Eigen::Vector3d(pose.linear().cwiseAbs() * half);
        aabb.min_ = centre - reach;
        aabb.max_ = centre + reach;
        obbValid_ = false;
    }

    /// World AABB overlap, inline (FCL's getAABB() and AABB::overlap() are out-of-line calls into libfcl, and
    /// the self-collision loop asks this for every link pair on every check).
    bool aabbOverlaps(const PlacedObject &other) const
    {
        return (aabb.min_.array() <= other.aabb.max_.array()).all() &&
               (other.aabb.min_.array() <= aabb.max_.array()).all();
    }

    /// The geometry's local AABB carried by the pose: an OBB that contains the object.
    const fcl::OBBd &worldObb() const
    {
        if (!obbValid_)
        {
            const fcl::AABBd &local = collisionGeometry()->aabb_local;
            obb_.axis = getRotation();
            obb_.To = getTransform() * local.center();
            obb_.extent = 0.5 * (local.max_ - local.min_);
            obbValid_ = true;
        }
        return obb_;
    }

private:
    mutable fcl::OBBd obb_;
    mutable bool obbValid_ = false;
};

}  // namespace pathlab::core::detail
