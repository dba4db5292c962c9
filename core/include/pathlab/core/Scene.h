#pragma once
/// @file
/// A planning scene as plain aggregates: robot, workspace bounds, obstacles, start and goal, an optional
/// Bézier control polygon and planning settings. Read and written by SceneIO.h, placed in the world by
/// SceneGeometry.h; the file format is described in docs/scene-format.md.
///
/// Every quantity is held in SI units (metres, radians) whatever the file says; `Scene::units` remembers the
/// file's units so that saving writes the same units back. Start and goal are held as written (joint values,
/// a tool target or a point): turning a tool target into joints is inverse kinematics, done elsewhere.
///
/// Planar scenes (a `point: 2` robot) use the same 3-vectors with z = 0.

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "pathlab/core/Units.h"

namespace pathlab::core
{

/// The units a scene file is written in (`units: {length: mm, angle: deg}`); default metres and radians.
/// The units themselves and their conversions are in Units.h.
struct SceneUnits
{
    LengthUnit length = LengthUnit::Metre;
    AngleUnit angle = AngleUnit::Radian;

    bool operator==(const SceneUnits &) const = default;
};

/// Where something was written in its source file: 1-based line and column, 0 when unknown (a scene built in
/// code). Kept so later checks can cite the file (`scene.yaml:14:5: start: in collision ...`).
///
/// Provenance, not content: all marks compare equal, so a scene and its saved-and-reloaded copy are `==`.
struct SourceMark
{
    int line = 0;
    int column = 0;

    bool known() const
    {
        return line > 0;
    }
    bool operator==(const SourceMark &) const
    {
        return true;
    }
};

/// A joint held at a value (`robot: {joints: {panda_finger_joint1: 0.035}}`): a joint outside the planning group.
struct JointValue
{
    std::string name;
    double value = 0.0;  ///< rad (m for prismatic joints)
    bool operator==(const JointValue &) const = default;
};

/// A robot described by a URDF file (`robot: {urdf: ..., srdf: ..., group: panda_arm, tool_link: tcp}`).
struct UrdfRobot
{
    std::string urdf;                ///< the path as written in the file (relative to the scene file, or absolute)
    std::filesystem::path urdfPath;  ///< @ref urdf resolved against the scene file's folder, absolute and normal
    /// Link whose origin is the tool point. With an SRDF and no `tool_link` (the default "tcp" naming no link),
    /// the planning group's tip.
    std::string toolLink = "tcp";
    std::string srdf;                ///< as written; empty: no SRDF (the whole robot plans, sampled collision matrix)
    std::filesystem::path srdfPath;  ///< @ref srdf resolved like the URDF
    std::string group;               ///< SRDF planning group; empty: the SRDF's first group
    bool convexHull = false;         ///< collision meshes collide as their convex hulls
    std::vector<JointValue> joints;  ///< values of joints outside the group (others: 0, or mid-range)

    bool operator==(const UrdfRobot &o) const
    {
        return urdf == o.urdf && urdfPath == o.urdfPath && toolLink == o.toolLink && srdf == o.srdf &&
               group == o.group && convexHull == o.convexHull && joints == o.joints;
    }
};

/// A point (or ball) robot moving in the plane (`point: 2`) or in space (`point: 3`).
struct PointRobot
{
    int dimension = 2;    ///< 2 or 3
    double radius = 0.0;  ///< m; 0 is a true point

    bool operator==(const PointRobot &) const = default;
};

/// The scene's robot: a URDF arm or a point robot.
struct SceneRobot
{
    std::variant<UrdfRobot, PointRobot> model;
    SourceMark mark;  ///< the `robot:` value

    bool operator==(const SceneRobot &) const = default;
};

/// Axis-aligned bounds in metres. Required for point robots (their state space); for arms an optional
/// workspace box for the tool point. Planar scenes leave z at 0 in both corners.
struct WorkspaceBounds
{
    Eigen::Vector3d min = Eigen::Vector3d::Zero();
    Eigen::Vector3d max = Eigen::Vector3d::Zero();
    SourceMark mark;

    bool operator==(const WorkspaceBounds &) const = default;
};

/// Box centred on the obstacle frame; edge lengths along its x, y, z axes (m).
struct BoxShape
{
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    bool operator==(const BoxShape &) const = default;
};

/// Sphere centred on the obstacle frame (m).
struct SphereShape
{
    double radius = 0.0;
    bool operator==(const SphereShape &) const = default;
};

/// Cylinder centred on the obstacle frame with its axis along local z, as in URDF, FCL and MoveIt (m).
struct CylinderShape
{
    double radius = 0.0;
    double length = 0.0;
    bool operator==(const CylinderShape &) const = default;
};

/// A straight wall from @ref from to @ref to in the obstacle frame's x-y plane (m).
///
/// The segment thickened by @ref thickness with square caps (it reaches thickness/2 past each end). With a
/// @ref height it is a box standing on the obstacle frame's z = 0 plane, that tall. Without one (0, the
/// planar case) it is the 2-D rectangle, extruded 1 m above and below the plane when checked in 3-D. See
/// wallBox() in SceneGeometry.h.
struct WallShape
{
    Eigen::Vector2d from = Eigen::Vector2d::Zero();
    Eigen::Vector2d to = Eigen::Vector2d::Zero();
    double thickness = 0.0;
    double height = 0.0;  ///< m; 0: a planar wall (no height written)
    bool operator==(const WallShape &) const = default;
};

/// A cone centred on the obstacle frame with its axis along local z, apex towards +z (FCL and MoveIt) (m).
struct ConeShape
{
    double radius = 0.0;
    double length = 0.0;
    bool operator==(const ConeShape &) const = default;
};

/// A triangle mesh in the obstacle frame: a file (`mesh: {file: ..., scale: ...}`: STL, OBJ or DAE; `package://`,
/// `file://` or a path relative to the scene file), or triangles written in the scene (an imported MoveIt mesh).
struct MeshShape
{
    std::string file;                                 ///< as written; empty for an inline mesh
    std::filesystem::path path;                       ///< @ref file resolved (provenance: not compared)
    Eigen::Vector3d scale = Eigen::Vector3d::Ones();  ///< per axis, unitless (a file's numbers are metres)
    std::vector<Eigen::Vector3d> vertices;            ///< inline mesh, m
    std::vector<std::array<std::uint32_t, 3>> triangles;
    bool convexHull = false;  ///< collide with the convex hull

    bool operator==(const MeshShape &o) const
    {
        return file == o.file && scale == o.scale && vertices == o.vertices && triangles == o.triangles &&
               convexHull == o.convexHull;
    }
};

/// One of the obstacle shapes a scene file can hold.
using ObstacleGeometry = std::variant<BoxShape, SphereShape, CylinderShape, WallShape, MeshShape, ConeShape>;

/// A static obstacle of a scene (named SceneObstacle because collision's `Obstacle` is the placed FCL-ready
/// primitive; collisionObstacles() in SceneGeometry.h converts).
struct SceneObstacle
{
    std::string name;  ///< unique in the scene; "obstacle<N>" (N = 1-based list position) when not written
    ObstacleGeometry geometry;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, in the robot's root (world) frame
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();       ///< rad; URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll)
    std::optional<Eigen::Vector4d> color;                ///< RGBA in [0, 1]
    SourceMark mark;                                     ///< the list entry

    bool operator==(const SceneObstacle &) const = default;
};

/// Start or goal given as joint values (rad; for prismatic joints, m when the scene's angle unit is rad).
struct JointTarget
{
    std::vector<double> joints;
    bool operator==(const JointTarget &) const = default;
};

/// A tool orientation as written (`orientation: {rpy: [r, p, y]}` or `{quaternion: [x, y, z, w]}`): exactly one
/// of the two is set.
struct ToolOrientation
{
    /// rad; URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll), about the robot root's fixed axes
    std::optional<Eigen::Vector3d> rpy;
    /// x, y, z, w (ROS order), as written: the reader takes norms within 1e-3 of 1, rotation() normalizes
    std::optional<Eigen::Vector4d> quaternion;

    /// The rotation of the tool link's frame in the robot's root frame.
    Eigen::Matrix3d rotation() const;
    bool operator==(const ToolOrientation &) const = default;
};

/// Start or goal given as a tool point, optionally with an orientation (any arm) or with the 5250's tool pitch and
/// roll; resolved by inverse kinematics. Position only (no orientation, no pitch): the IK chooses one (the 5250's
/// searches a pitch). The tolerances say how far a goal configuration's tool pose may be from the target.
struct ToolTarget
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, robot root frame
    std::optional<double> pitch;                         ///< rad (5250-shaped arms)
    std::optional<double> roll;                          ///< rad (5250-shaped arms)
    std::optional<ToolOrientation> orientation{};        ///< the tool link's orientation (any arm)
    std::optional<double> positionTolerance{};           ///< m, > 0; default kDefaultGoalPositionTolerance
    std::optional<double> orientationTolerance{};        ///< rad, > 0; default kDefaultGoalOrientationTolerance
    bool operator==(const ToolTarget &) const = default;
};

/// Start or goal given as a named state of the SRDF planning group (`{state: ready}`).
struct NamedStateTarget
{
    std::string name;
    bool operator==(const NamedStateTarget &) const = default;
};

/// Default `position_tolerance` of a tool target (m): MoveIt's goal position tolerance.
inline constexpr double kDefaultGoalPositionTolerance = 1e-4;
/// Default `orientation_tolerance` of a tool target (rad): MoveIt's goal orientation tolerance.
inline constexpr double kDefaultGoalOrientationTolerance = 1e-3;

/// Start or goal of a point robot (m; z = 0 in planar scenes).
struct PointTarget
{
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    bool operator==(const PointTarget &) const = default;
};

/// A start or goal as written in the scene file (unresolved).
struct SceneTarget
{
    std::variant<JointTarget, ToolTarget, PointTarget, NamedStateTarget> value;
    SourceMark mark;  ///< the `start:` / `goal:` value

    bool operator==(const SceneTarget &) const = default;
};

/// The paper's Bézier control polygon: tool points P0 … Pn (m).
struct BezierSpec
{
    std::vector<Eigen::Vector3d> controlPoints;
    SourceMark mark;

    bool operator==(const BezierSpec &) const = default;
};

/// Optional planning settings; unset fields take the planner set-up's documented defaults.
struct ScenePlanning
{
    /// Motion-check resolution as a fraction of the state space's maximum extent: the meaning of OMPL's
    /// `StateSpace::setLongestValidSegmentFraction` (what `SpaceInformation::setStateValidityCheckingResolution`
    /// sets): the longest segment assumed valid between two checked states. Unitless, in (0, 1].
    std::optional<double> motionResolution;
    std::optional<double> padding;       ///< m added around the robot's collision geometry, >= 0
    std::optional<double> timeLimit;     ///< s, > 0
    std::optional<std::string> planner;  ///< OMPL planner name, e.g. "RRTConnect"
    std::optional<unsigned int> seed;    ///< RNG seed for reproducible runs
    SourceMark mark;

    bool operator==(const ScenePlanning &) const = default;
};

/// A whole scene. Compare with `==` (source marks and file provenance are ignored).
struct Scene
{
    std::string name;
    std::string description;  ///< free text; empty when absent
    SceneUnits units;         ///< units of the file (everything here is SI)
    SceneRobot robot;
    std::optional<WorkspaceBounds> bounds;
    std::vector<SceneObstacle> obstacles;
    std::optional<SceneTarget> start;
    std::optional<SceneTarget> goal;
    std::optional<BezierSpec> bezier;
    ScenePlanning planning;
    /// Folders searched first for `package://` URIs (`packages: [...]`), as written: relative to the scene file.
    std::vector<std::string> packages;

    /// Name of the file the scene came from, as used in error messages ("scenes/paper/x.yaml"); provenance.
    std::string sourceName;
    /// Folder relative URDF paths were resolved against; provenance.
    std::filesystem::path baseDir;

    /// @ref packages resolved against baseDir, then the environment's package path (PackagePath.h's order).
    std::vector<std::filesystem::path> packageFolders() const
    {
        std::vector<std::filesystem::path> out;
        for (const std::string &p : packages)
        {
            std::filesystem::path folder(p);
            out.push_back((folder.is_relative() ? baseDir / folder : folder).lexically_normal());
        }
        return out;
    }

    /// True for a `point: 2` robot: the scene lives in the x-y plane.
    bool planar() const
    {
        const auto *point = std::get_if<PointRobot>(&robot.model);
        return point != nullptr && point->dimension == 2;
    }
    const UrdfRobot *urdfRobot() const
    {
        return std::get_if<UrdfRobot>(&robot.model);
    }
    const PointRobot *pointRobot() const
    {
        return std::get_if<PointRobot>(&robot.model);
    }

    /// Content equality; ignores sourceName, baseDir and every SourceMark.
    bool operator==(const Scene &other) const
    {
        return name == other.name && description == other.description && units == other.units && robot == other.robot &&
               bounds == other.bounds && obstacles == other.obstacles && start == other.start && goal == other.goal &&
               bezier == other.bezier && planning == other.planning && packages == other.packages;
    }
};

}  // namespace pathlab::core
