#pragma once
/// @file
/// A serial or tree-shaped robot read from URDF (urdfdom): joints, limits, link geometry and forward
/// kinematics. Nothing here is specific to the Lab-Volt 5250.

#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "pathlab/core/Mesh.h"
#include "pathlab/core/PackagePath.h"

namespace pathlab::core
{

/// URDF files and strings larger than this are refused before parsing (robots are tens of kilobytes).
inline constexpr std::size_t kMaxUrdfBytes = 8u * 1024u * 1024u;
/// Deepest element nesting accepted in a URDF (the format needs 5: robot, link, collision, geometry, box).
/// TinyXML parses recursively, so deeper input would overflow the stack instead of failing.
inline constexpr int kMaxUrdfNesting = 64;

/// Shapes of link geometry and obstacles. Cone is an obstacle shape only (MoveIt scenes have cones; URDF does not).
enum class ShapeType
{
    Box,
    Sphere,
    Cylinder,
    Mesh,
    Cone
};

/// A shape in metres: box uses size (x, y, z); sphere uses radius; cylinder and cone use radius and length
/// (along the local z axis, centred, as in URDF, FCL and MoveIt); mesh uses mesh (scale already applied).
struct Shape
{
    ShapeType type = ShapeType::Box;
    Eigen::Vector3d size = Eigen::Vector3d::Zero();
    double radius = 0.0;
    double length = 0.0;
    /// The triangles of a mesh (shared: each file is read once per process, see loadMesh()).
    std::shared_ptr<const TriangleMesh> mesh;
    std::string meshUri;  ///< the file name as written (`package://...`), for messages and `pathlab check`
    /// Collide with the convex hull of the mesh (Qhull) instead of its triangles: faster, fills concavities.
    bool convexHull = false;
};

/// One collision or visual element of a link, placed in the link frame.
///
/// How to draw a visual mesh: for each part of `shape.mesh->parts`, the triangles `indices` over `positions`
/// with the per-vertex `normals`, placed at link pose * origin, in colorOf(part).
struct LinkGeometry
{
    Shape shape;
    Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
    Eigen::Vector4f rgba{0.7f, 0.7f, 0.7f, 1.0f};  ///< visual colour (collision elements keep the default)
    bool hasMaterial = false;                      ///< rgba came from a URDF `<material>`

    /// The colour of a mesh part: the file's own (DAE, OBJ material) when it has one, else rgba.
    Eigen::Vector4f colorOf(const MeshPart &part) const
    {
        return part.hasColor ? part.rgba : rgba;
    }
};

/// How loadUrdfFile() and loadUrdfString() find and read meshes.
struct UrdfLoadOptions
{
    /// Where `package://` mesh URIs are found (relative paths are relative to the URDF file).
    PackagePath packages = PackagePath::fromEnvironment();
    bool visualMeshes = true;  ///< read visual meshes (false: visual mesh elements are dropped; for planning only)
    bool convexHull = false;   ///< every collision mesh collides as its convex hull
};

/// Acceleration limit assumed when the URDF gives none: this many times the velocity limit, per second
/// (full speed in 0.5 s). URDF has no acceleration field; see JointInfo::acceleration.
inline constexpr double kDefaultAccelerationPerVelocity = 2.0;

/// An actuated joint (revolute, continuous or prismatic), in the order the planner's state uses.
struct JointInfo
{
    std::string name;
    std::string childLink;
    bool continuous = false;
    double lower = 0.0;     ///< rad (or m); -pi for continuous joints
    double upper = 0.0;     ///< rad (or m); +pi for continuous joints
    double velocity = 0.0;  ///< rad/s (or m/s), from the URDF `<limit velocity>`
    /// rad/s² (or m/s²). URDF has no such field, so PathLab reads the extension attribute
    /// `pathlab:acceleration` of `<limit>` (`<robot xmlns:pathlab="urn:pathlab:urdf">`; other URDF readers
    /// ignore it). Without it: kDefaultAccelerationPerVelocity × velocity (0 when the velocity is 0).
    double acceleration = 0.0;
    bool accelerationFromUrdf = false;  ///< true when `pathlab:acceleration` was given
};

/// A link, with the joint that connects it to its parent.
struct Link
{
    std::string name;
    int parent = -1;        ///< index in RobotModel::links(); -1 for the root
    int joint = -1;         ///< index in RobotModel::joints(); -1 for fixed (or root)
    std::string jointName;  ///< URDF joint name (fixed joints too); empty for the root
    Eigen::Isometry3d jointOrigin = Eigen::Isometry3d::Identity();  ///< parent frame to joint frame
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();                ///< unit axis in the joint frame
    bool prismatic = false;
    /// A mimic joint (URDF `<mimic>`) is no variable of its own (joint stays -1): its value is
    /// mimicMultiplier * q[mimicOf] + mimicOffset, with mimicOf an index in RobotModel::joints().
    int mimicOf = -1;
    double mimicMultiplier = 1.0;
    double mimicOffset = 0.0;
    /// The value a joint outside the planning joints was frozen at by RobotModel::restrictedTo() (its motion is
    /// then part of jointOrigin); 0 otherwise.
    double frozenValue = 0.0;
    bool frozen = false;
    std::vector<LinkGeometry> collision;
    std::vector<LinkGeometry> visual;
};

/// A robot loaded from URDF, with forward kinematics over its actuated joints.
///
/// joints() are the model's variables: the actuated (revolute, continuous, prismatic) joints that are not mimic
/// joints. Mimic joints follow their master inside forward kinematics; floating and planar joints are refused.
/// Links are stored parents-first (depth-first from the root, children in file order), so one forward
/// pass computes every pose; actuated joints are numbered in the same depth-first order. Thread-safe: all
/// const methods may be called concurrently. linkPoses(const double *, …) and toolPose() allocate nothing.
class RobotModel
{
public:
    /// Loads a URDF file. @p toolLink names the link whose origin is the tool point (empty: the root). Meshes are found through
    /// @p options (package path; relative to the URDF file).
    /// @throws Error naming the file (and the link or joint) when the URDF is unreadable, malformed, names a
    ///         mesh that cannot be found or read, lacks @p toolLink, has a floating or planar joint, is larger
    ///         than kMaxUrdfBytes or nests deeper than kMaxUrdfNesting.
    static RobotModel loadUrdfFile(const std::filesystem::path &path, const std::string &toolLink,
                                   const UrdfLoadOptions &options = {});

    /// Loads URDF text; @p sourceName is used in error messages and relative mesh paths are relative to it.
    static RobotModel loadUrdfString(const std::string &xml, const std::string &toolLink,
                                     const std::string &sourceName = "<urdf>", const UrdfLoadOptions &options = {});

    /// The same robot with only @p variables (indices in joints(), any order; kept in joints() order) left as
    /// variables: every other joint is frozen at its value in @p configuration (dof() values), and mimic joints
    /// of frozen masters with it. Links, names and geometry are unchanged, so frozen links still collide.
    /// @throws Error for an index out of range or a configuration of the wrong size.
    RobotModel restrictedTo(const std::vector<int> &variables, const std::vector<double> &configuration) const;

    /// The same robot with @p link as its tool link. @throws Error when there is no such link.
    RobotModel withToolLink(const std::string &link) const;

    /// A default value per joint: 0 when within the limits, else the middle of them (MoveIt's rule).
    std::vector<double> defaultConfiguration() const;

    const std::string &name() const
    {
        return name_;
    }
    const std::filesystem::path &urdfPath() const
    {
        return urdfPath_;
    }
    /// The file path, or loadUrdfString()'s sourceName: what error messages about this model cite.
    const std::string &sourceName() const
    {
        return sourceName_;
    }
    std::size_t dof() const
    {
        return joints_.size();
    }
    const std::vector<JointInfo> &joints() const
    {
        return joints_;
    }
    const std::vector<Link> &links() const
    {
        return links_;
    }
    int toolLink() const
    {
        return toolLink_;
    }
    /// Index of the link called @p name, or -1.
    int linkIndex(const std::string &name) const;
    /// Index (in joints()) of the actuated joint called @p name, or -1.
    int jointIndex(const std::string &name) const;
    /// Link indices from the root to the tool link, both included.
    const std::vector<int> &toolChain() const
    {
        return toolChain_;
    }

    /// Pose of every link in the root frame: @p poses gets links().size() entries. @p q holds dof() values.
    void linkPoses(const double *q, Eigen::Isometry3d *poses) const;
    std::vector<Eigen::Isometry3d> linkPoses(const Eigen::VectorXd &q) const;
    /// Pose of the tool link in the root frame.
    Eigen::Isometry3d toolPose(const double *q) const;
    Eigen::Isometry3d toolPose(const Eigen::VectorXd &q) const
    {
        return toolPose(q.data());
    }
    /// Position of the tool link in the root frame: toolPose(q).translation(), without the rotations when the
    /// tool chain only translates (a point robot's prismatic joints: one add per joint).
    Eigen::Vector3d toolPosition(const double *q) const;

    /// True when every joint value is within its limits (continuous joints always are), with tolerance.
    bool withinLimits(const double *q, double tolerance = 1e-9) const;

private:
    /// How a joint moves its child frame, precomputed so forward kinematics does no branching on axis
    /// vectors: rotations about ±x, ±y, ±z (the usual case) update two columns only.
    enum class Motion : unsigned char
    {
        Fixed,
        RotX,
        RotY,
        RotZ,
        RotAxis,  ///< rotation about a general axis
        Translate
    };
    /// One step of forward kinematics: apply a fixed transform, then the joint motion.
    struct FkStep
    {
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
        Eigen::Vector3d translation = Eigen::Vector3d::Zero();
        Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
        bool pureTranslation = true;  ///< rotation is the identity
        Motion motion = Motion::Fixed;
        double sign = 1.0;   ///< for RotX/Y/Z: +1 or -1 (axis points along -x, -y or -z)
        int joint = -1;      ///< index into q; -1 when fixed
        int parent = -1;     ///< linkPoses(): parent link index
        bool mimic = false;  ///< the joint value is multiplier * q[joint] + offset
        double multiplier = 1.0;
        double offset = 0.0;
    };

    void buildKinematics();
    void setToolLink(const std::string &toolLink);  // and the tool chain and kinematics
    static double valueOf(const FkStep &step, const double *q)
    {
        // Plain joints read q as is (bit for bit what they did before mimic joints existed).
        return step.mimic ? step.multiplier * q[step.joint] + step.offset : q[step.joint];
    }
    static void applyStep(const FkStep &step, const double *q, Eigen::Matrix3d &rotation, Eigen::Vector3d &translation);

    std::string name_;
    std::filesystem::path urdfPath_;
    std::string sourceName_;
    std::vector<JointInfo> joints_;
    std::vector<Link> links_;
    std::vector<int> toolChain_;  ///< link indices from the root to the tool link
    int toolLink_ = -1;
    std::vector<FkStep> linkSteps_;  ///< one per link, parallel to links_
    std::vector<FkStep> toolSteps_;  ///< tool chain with fixed joints folded into the next step
    /// Every tool step is a pure translation, fixed or prismatic: the rotations stay the identity, and
    /// toolPosition() adds the translations in toolPose()'s order (the same result to the last bit).
    bool toolTranslatesOnly_ = false;
};

}  // namespace pathlab::core
