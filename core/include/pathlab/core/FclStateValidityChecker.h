#pragma once
/// @file
/// FCL-backed OMPL state validity checking for a RobotModel's joint state space (JointStateSpace.h).

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include <ompl/base/StateValidityChecker.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/JointStateSpace.h"
#include "pathlab/planners/CollisionDescriber.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace pathlab::core
{

/// State validity through CollisionChecker: a state is valid when it is within bounds and collision-free.
/// clearance() is FCL's distance to the nearest obstacle. Counts the checks it performs (for metrics).
/// As a planners::CollisionDescriber it names what an invalid state hits, so planners can report it. As a
/// planners::ValidityCertifier, once enableCertification() was called, it vouches for every state within a
/// radius of a state where the robot, each primitive grown by the farthest it can move within that radius
/// (CollisionChecker::grownForMotion()), is free.
class FclStateValidityChecker : public ompl::base::StateValidityChecker,
                                public planners::CollisionDescriber,
                                public planners::ValidityCertifier
{
public:
    FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const CollisionChecker> checker);

    /// Makes certify() vouch for joint-space balls of @p radius and certifyCoarse() for balls of
    /// @p coarseRadius (0 turns either off): builds the checker's grownForMotion() twins.
    void enableCertification(double radius, double coarseRadius = 0.0);
    double certifiedRadius() const override
    {
        return certifiedRadius_;
    }
    double coarseRadius() const override
    {
        return coarseRadius_;
    }
    /// Within bounds and free with the robot grown for coarseRadius(). Counts as a check.
    bool certifyCoarse(const ompl::base::State *state) const override;
    /// The coarse twin's certify(): the grown check, and the robot's own check of just the pairs it touches.
    Certainty certifyCoarseOrCheck(const ompl::base::State *state) const override;
    /// Invalid (out of bounds or colliding), Valid, or Certified (free with the grown robot), through
    /// CollisionChecker::certify(). Counts as a check.
    Certainty certify(const ompl::base::State *state) const override;
    /// The most any grown primitive reaches beyond the robot's (m): radius * motionBound(); 0 when off.
    double certificationPadding() const
    {
        return certificationPadding_;
    }

    bool isValid(const ompl::base::State *state) const override;
    double clearance(const ompl::base::State *state) const override;
    /// "link 'forearm' hits obstacle 'box1'", "joint 'elbow' outside its limits", or empty when valid.
    std::string describeCollision(const ompl::base::State *state) const override;

    const CollisionChecker &checker() const
    {
        return *checker_;
    }
    /// How this checker reads joint values from states.
    const JointStateLayout &layout() const
    {
        return layout_;
    }
    std::uint64_t checkCount() const
    {
        return checks_.load(std::memory_order_relaxed);
    }
    void resetCheckCount()
    {
        checks_.store(0, std::memory_order_relaxed);
    }
    /// Counts one check made without isValid() (a swept-volume motion check).
    void countCheck() const
    {
        checks_.fetch_add(1, std::memory_order_relaxed);
    }

private:
    /// certify() and certifyCoarseOrCheck(): @p grown's one-pass certify(), or isValid() without a twin.
    Certainty certifyWith(const CollisionChecker *grown, const ompl::base::State *state) const;

    std::shared_ptr<const CollisionChecker> checker_;
    JointStateLayout layout_;
    std::shared_ptr<const CollisionChecker> grown_;        // for certify()
    std::shared_ptr<const CollisionChecker> grownCoarse_;  // for certifyCoarse() and certifyCoarseOrCheck()
    double certifiedRadius_ = 0.0;
    double coarseRadius_ = 0.0;
    double certificationPadding_ = 0.0;
    mutable std::atomic<std::uint64_t> checks_{0};
};

}  // namespace pathlab::core
