#pragma once
/// @file
/// FCL-backed OMPL validity checking for a RobotModel whose joints form a RealVectorStateSpace.

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/planners/CollisionDescriber.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace pathlab::core
{

/// Joint state space of @p robot: one real dimension per actuated joint, bounded by the URDF limits
/// (continuous joints by [-pi, pi]), with dimension names set to the joint names.
std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointStateSpace(const RobotModel &robot);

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
    std::shared_ptr<const CollisionChecker> grown_;        // for certify()
    std::shared_ptr<const CollisionChecker> grownCoarse_;  // for certifyCoarse() and certifyCoarseOrCheck()
    double certifiedRadius_ = 0.0;
    double coarseRadius_ = 0.0;
    double certificationPadding_ = 0.0;
    mutable std::atomic<std::uint64_t> checks_{0};
};

/// Reproducible randomness for one thread's plan while other threads plan too.
///
/// OMPL 1.5.2 seeds every RNG, when it is constructed, from one process-wide seed generator
/// (ompl::RNG::setSeed() reseeds it). Planners construct their RNGs when allocated and set up, and their state
/// samplers (each with its own RNG) lazily inside solve(). With several threads planning at once the draws
/// from that generator interleave at random, so a fixed seed alone reproduces nothing. A SeedScope fixes both:
///   - from construction until release() it holds a process-wide lock and reseeds OMPL's generator, so the
///     planner and setup allocated meanwhile draw the same seeds as in a single-threaded run;
///   - until destruction, every state sampler that this thread allocates from a space prepared with
///     useSeededSamplers() gets its RNG seeded from (seed, how many samplers this scope has allocated), not
///     from the generator.
/// What stays nondeterministic: planners that start their own threads (CForest, AnytimePathShortening, PRM's
/// roadmap thread, pRRT, pSBL) or construct RNGs in solve() other than through samplers, and any planner that
/// stops on the time limit rather than on a solution.
class SeedScope
{
public:
    explicit SeedScope(std::uint32_t seed);
    ~SeedScope();
    SeedScope(const SeedScope &) = delete;
    SeedScope &operator=(const SeedScope &) = delete;
    /// Ends the locked part (call once the planner is allocated and set up); the sampler seeding stays.
    void release();

private:
    std::unique_lock<std::recursive_mutex> lock_;
    const void *previous_ = nullptr;
};

/// Installs a sampler allocator on @p space: RealVectorStateSampler seeded from the calling thread's SeedScope
/// when one is active, else from OMPL's generator as usual. Sampler construction is serialized with
/// SeedScope's locked part, so unseeded threads cannot shift a seeded thread's draws.
void useSeededSamplers(ompl::base::StateSpace &space);

/// While alive, StoppableMotionValidator answers "invalid" on this thread without checking once @p stop
/// holds. A planner in the middle of a long batch of motion checks (FMT*'s neighbourhood expansion checks
/// dozens of motions between two looks at its termination condition) then reaches its own check within
/// microseconds, so cancel and deadline take effect promptly for every planner. It can only reject motions,
/// never accept one, and plan() re-checks every path independently anyway. States are not rejected: some
/// OMPL planners assert that a state they found valid stays valid (SPARStwo::addGuard).
class StopChecksScope
{
public:
    explicit StopChecksScope(const ompl::base::PlannerTerminationCondition &stop);
    ~StopChecksScope();
    StopChecksScope(const StopChecksScope &) = delete;
    StopChecksScope &operator=(const StopChecksScope &) = delete;

private:
    const ompl::base::PlannerTerminationCondition *previous_;
};

/// Whether the calling thread's StopChecksScope condition holds: motion validators then reject at once.
bool motionChecksStopped();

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
