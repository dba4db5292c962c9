#pragma once
/// @file
/// A scene's obstacles placed in the world: roll-pitch-yaw rotations, obstacle poses, walls as boxes, and the
/// scene's obstacles as collision-checker obstacles.

#include <vector>

#include <Eigen/Geometry>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/Scene.h"

namespace pathlab::core
{

/// Rotation of roll-pitch-yaw angles (rad), URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d &rpy);
/// Inverse of rpyToRotation(): roll and yaw in (-pi, pi], pitch in [-pi/2, pi/2].
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d &rotation);

/// Pose of an obstacle's frame in the world: translation @ref SceneObstacle::position, rotation from rpy.
Eigen::Isometry3d obstaclePose(const SceneObstacle &obstacle);

/// A wall as a box: its size and its pose in the obstacle frame. The box runs along from → to with square
/// caps (length |to - from| + thickness: every point within thickness/2 of the segment, measured along and
/// across it), is `thickness` wide, and stands on z = 0 for `height`. A planar wall (height 0) is extruded
/// @p planarHeight, centred on z = 0, so a point robot in the plane meets it exactly on the 2-D rectangle and
/// an arm meets it as a tall prism.
struct WallBox
{
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};
WallBox wallBox(const WallShape &wall, double planarHeight = 2.0);

/// A mesh obstacle's collision shape: the file read through loadMesh() (once per process) or the inline
/// triangles, scaled, and its convex hull when asked for.
/// @throws Error citing the scene file, the obstacle's line and name, and the mesh file.
Shape meshShape(const Scene &scene, const SceneObstacle &obstacle, const MeshShape &mesh);

/// The scene's obstacles as collision-checker obstacles (walls become boxes via wallBox(), meshes are read), in
/// order. @throws Error for a mesh that cannot be read (meshShape()).
std::vector<Obstacle> collisionObstacles(const Scene &scene);

}  // namespace pathlab::core
