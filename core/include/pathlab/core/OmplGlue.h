#pragma once
/// @file
/// FCL-backed OMPL validity checking for a RobotModel whose joints form a RealVectorStateSpace.

#include <atomic>
#include <cstdint>
#include <memory>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/planners/Bezier.h"

namespace pathlab::core {

/// Joint state space of @p robot: one real dimension per actuated joint, bounded by the URDF limits
/// (continuous joints by [-pi, pi]), with dimension names set to the joint names.
std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointStateSpace(const RobotModel &robot);

/// State validity through CollisionChecker: a state is valid when it is within bounds and collision-free.
/// clearance() is FCL's distance to the nearest obstacle. Counts the checks it performs (for metrics).
/// As a planners::CollisionDescriber it names what an invalid state hits, so planners can report it.
class FclStateValidityChecker : public ompl::base::StateValidityChecker, public planners::CollisionDescriber
{
public:
    FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                            std::shared_ptr<const CollisionChecker> checker);

    bool isValid(const ompl::base::State *state) const override;
    double clearance(const ompl::base::State *state) const override;
    /// "link 'forearm' hits obstacle 'box1'", "joint 'elbow' outside its limits", or empty when valid.
    std::string describeCollision(const ompl::base::State *state) const override;

    const CollisionChecker &checker() const { return *checker_; }
    std::uint64_t checkCount() const { return checks_.load(std::memory_order_relaxed); }
    void resetCheckCount() { checks_.store(0, std::memory_order_relaxed); }
    /// Counts one check made without isValid() (a swept-volume motion check).
    void countCheck() const { checks_.fetch_add(1, std::memory_order_relaxed); }

private:
    std::shared_ptr<const CollisionChecker> checker_;
    mutable std::atomic<std::uint64_t> checks_{0};
};

/// Exact motion checking for a point robot (one sphere on prismatic joints, so a straight joint-space motion
/// is a straight tool-point motion): the end state is checked with isValid() (bounds, collision), and the
/// motion with one swept-sphere test, CollisionChecker::capsuleFree(), instead of states sampled every
/// resolution step. Exact, so no obstacle is stepped over, and one check per motion however long: Theta*-style
/// line-of-sight checks and path shortening cost the same for long and short motions. Each motion counts as
/// two checks in the validity checker's count (end state, sweep).
class SweptSphereMotionValidator : public ompl::base::MotionValidator
{
public:
    /// @p radius: the robot's sphere (m, unpadded; the checker adds its padding).
    SweptSphereMotionValidator(const ompl::base::SpaceInformationPtr &si,
                               std::shared_ptr<const FclStateValidityChecker> validity, double radius);

    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
    /// On failure, @p lastValid holds the furthest state (found by bisection to 1e-6 of the motion) whose motion
    /// from @p s1 is free, and its fraction of the motion.
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                     std::pair<ompl::base::State *, double> &lastValid) const override;

private:
    Eigen::Vector3d centre(const ompl::base::State *state) const;
    bool sweepFree(const ompl::base::State *s1, const ompl::base::State *s2) const;

    std::shared_ptr<const FclStateValidityChecker> validity_;
    double radius_;
};

}  // namespace pathlab::core
