#pragma once
/// @file
/// FCL-backed collision checking and clearance for a RobotModel among static obstacles.

#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "pathlab/core/RobotModel.h"

namespace pathlab::core
{

/// A static obstacle in the robot's root frame (metres): a primitive, a cone or a mesh (Shape).
struct Obstacle
{
    std::string name;
    Shape shape;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// Why a pair of links is never checked against each other (MoveIt setup assistant's categories).
enum class DisabledReason
{
    Adjacent,  ///< joined by a joint (possibly through links without geometry)
    Never,     ///< never touched in any sampled configuration
    Always,    ///< touched in every sampled configuration
    Declared   ///< disabled by the user
};

/// A pair of links excluded from self-collision checking.
struct DisabledPair
{
    std::string first;
    std::string second;
    DisabledReason reason = DisabledReason::Adjacent;
};

/// How the checker is built.
struct CollisionSettings
{
    double padding = 0.0;              ///< m added around every robot collision primitive
    bool selfCollision = true;         ///< check non-adjacent link pairs
    int selfCollisionSamples = 10000;  ///< configurations sampled to find never/always pairs
    /// Sample the self-collision matrix (never/always pairs). False: every pair that is not adjacent or
    /// declared is checked, as when an SRDF's disabled pairs are the whole list (MoveIt's rule).
    bool sampleMatrix = true;
    unsigned int selfCollisionSeed = 1;                              ///< fixed, so the matrix is the same on every run
    std::vector<std::pair<std::string, std::string>> disabledPairs;  ///< declared by the user
};

/// What to compute in CollisionChecker::check().
struct CollisionQuery
{
    bool allContacts = false;  ///< false: stop at the first colliding pair
    bool self = true;          ///< include self-collision
};

/// One colliding pair: a robot link and an obstacle, or two robot links.
struct CollisionPair
{
    std::string link;
    std::string other;  ///< obstacle name, or the other link for self-collision
    bool self = false;
};

/// Result of CollisionChecker::check().
struct CollisionReport
{
    bool collision = false;
    std::vector<CollisionPair> pairs;
    /// "link 'forearm' hits obstacle 'box1'"; empty when free.
    std::string describe() const;
};

/// Closest robot-obstacle pair (from FCL distance).
struct DistanceReport
{
    double distance = 0.0;  ///< m; 0 when colliding
    std::string link;
    std::string obstacle;
    Eigen::Vector3d pointOnLink = Eigen::Vector3d::Zero();
    Eigen::Vector3d pointOnObstacle = Eigen::Vector3d::Zero();
};

/// Checks a RobotModel against static obstacles (through an FCL broadphase manager) and itself.
///
/// All const methods are thread-safe: each call borrows per-thread FCL objects from an internal pool, so
/// OMPL's parallel planners and benchmark threads can share one checker.
class CollisionChecker
{
public:
    CollisionChecker(std::shared_ptr<const RobotModel> robot, std::vector<Obstacle> obstacles,
                     CollisionSettings settings = {});
    ~CollisionChecker();
    CollisionChecker(const CollisionChecker &) = delete;
    CollisionChecker &operator=(const CollisionChecker &) = delete;

    const RobotModel &robot() const
    {
        return *robot_;
    }
    const std::shared_ptr<const RobotModel> &robotPtr() const
    {
        return robot_;
    }
    const std::vector<Obstacle> &obstacles() const
    {
        return obstacles_;
    }
    const CollisionSettings &settings() const
    {
        return settings_;
    }

    /// True when the configuration @p q (dof() values) touches an obstacle or itself. The fast path.
    bool inCollision(const double *q) const;
    /// Full report naming the colliding link(s) and obstacle(s).
    CollisionReport check(const double *q, const CollisionQuery &query = {}) const;
    /// Distance from the robot to the nearest obstacle (0 when colliding; +inf without obstacles).
    double clearance(const double *q) const;
    /// Like clearance(), naming the closest pair and the witness points.
    DistanceReport distance(const double *q) const;

    /// Whether a sphere of @p radius (plus the padding) swept along the segment @p from – @p to, i.e. a capsule,
    /// is clear of every obstacle: an exact motion check for a robot that is one translating sphere (a point
    /// robot), where sampled checks can step over an obstacle thinner than their spacing. A zero-length segment
    /// is the sphere itself. Points in metres.
    bool capsuleFree(const Eigen::Vector3d &from, const Eigen::Vector3d &to, double radius) const;

    /// Per robot primitive (in URDF order), an upper bound, in metres per unit of joint-space (Euclidean)
    /// distance, on how far any of its points moves over a straight joint motion, whatever the configuration:
    /// a motion of length d moves no point of primitive i farther than elementMotionBounds()[i] * d. From the
    /// kinematic chain's offsets and the primitives' sizes, so it is loose (the 5250's gripper: 1.4 m/rad,
    /// against 0.85 for the worst of 5,000 random motions) but always holds. A primitive on the root link: 0.
    std::vector<double> elementMotionBounds() const;
    /// The largest of elementMotionBounds(): no point of the robot moves farther than motionBound() * d.
    double motionBound() const;

    /// A checker for the same robot and obstacles with every robot primitive i grown by
    /// @p radius * elementMotionBounds()[i], and the same self-collision pairs (not a matrix sampled again with
    /// the larger robot). If it finds the robot free at q, this checker finds it free at every configuration
    /// within @p radius of q: no primitive moves farther than it was grown, so none reaches an obstacle, and
    /// two primitives approach each other by at most the sum of their growths.
    std::shared_ptr<const CollisionChecker> grownForMotion(double radius) const;

    /// What certify() finds.
    enum class Certification
    {
        Colliding,  ///< the robot at the base checker's size is in collision
        Free,       ///< it is free, but the grown robot touches something
        Certified   ///< the grown robot is free: so is the robot within the radius it was grown for
    };
    /// On a checker made by grownForMotion(): the grown robot's check, and where it touches something, the base
    /// robot's check of just those pairs, in one pass (one forward kinematics; the base primitives are placed
    /// only when needed). On any other checker: Colliding or Certified by inCollision().
    Certification certify(const double *q) const;

    /// Link pairs excluded from self-collision, and why.
    const std::vector<DisabledPair> &disabledPairs() const
    {
        return disabledPairs_;
    }
    /// Link pairs that are checked (indices into robot().links()).
    const std::vector<std::pair<int, int>> &selfCheckedPairs() const
    {
        return selfPairs_;
    }

private:
    struct Element;
    struct Context;
    struct ContextLease;

    CollisionChecker(const CollisionChecker &base, const std::vector<double> &extraPadding);  // grownForMotion()
    void buildGeometry(const std::vector<double> *extraPadding = nullptr);
    ContextLease lease() const;
    void place(Context &context, const double *q) const;
    bool selfCollide(Context &context, const CollisionQuery &query, CollisionReport *report) const;
    void computeSelfCollisionPairs();

    std::shared_ptr<const RobotModel> robot_;
    std::vector<Obstacle> obstacles_;
    CollisionSettings settings_;

    struct Fcl;
    std::unique_ptr<Fcl> fcl_;           ///< obstacle objects and their broadphase manager (read-only after build)
    std::vector<Element> elements_;      ///< robot collision primitives
    std::vector<Element> baseElements_;  ///< grownForMotion(): the base checker's primitives
    std::vector<std::vector<int>> linkElements_;  ///< per link, indices into elements_
    std::vector<std::pair<int, int>> selfPairs_;
    std::vector<DisabledPair> disabledPairs_;

    mutable std::mutex poolMutex_;
    mutable std::vector<std::unique_ptr<Context>> pool_;
};

}  // namespace pathlab::core
