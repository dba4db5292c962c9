#pragma once
/// @file
/// FCL-backed OMPL validity checking for a RobotModel whose joints form a RealVectorStateSpace.

#include <atomic>
#include <cstdint>
#include <memory>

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

private:
    std::shared_ptr<const CollisionChecker> checker_;
    mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace pathlab::core
