#pragma once
/// @file
/// PathLab's OMPL motion validators: arms check sampled states (StoppableMotionValidator), point robots sweep
/// their sphere exactly (SweptSphereMotionValidator). Both stop checking once the thread's StopChecksScope
/// condition holds.

#include <memory>
#include <utility>

#include <Eigen/Core>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/MotionValidator.h>

#include "pathlab/core/FclStateValidityChecker.h"
#include "pathlab/core/StopChecksScope.h"

namespace pathlab::core
{

/// OMPL's DiscreteMotionValidator that rejects every motion once the calling thread's StopChecksScope
/// condition holds. PlanningProblem installs it for arms.
class StoppableMotionValidator : public ompl::base::DiscreteMotionValidator
{
public:
    using ompl::base::DiscreteMotionValidator::DiscreteMotionValidator;
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                     std::pair<ompl::base::State *, double> &lastValid) const override;
};

/// Exact motion checking for a point robot (one sphere on prismatic joints, so a straight joint-space motion
/// is a straight tool-point motion): the end state's bounds are tested, and the motion with one swept-sphere
/// test, CollisionChecker::capsuleFree(), whose capsule contains the end state's sphere, instead of states
/// sampled every resolution step. Exact, so no obstacle is stepped over, and one check per motion however
/// long: Theta*-style line-of-sight checks and path shortening cost the same for long and short motions. Each
/// motion counts as one check in the validity checker's count. Like StoppableMotionValidator, it rejects every
/// motion once the thread's StopChecksScope condition holds. PlanningProblem installs it for point robots.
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
