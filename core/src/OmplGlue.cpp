#include "pathlab/core/OmplGlue.h"

#include <cmath>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/tools/config/MagicConstants.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace pathlab::core
{

namespace
{

std::recursive_mutex &seedMutex()
{
    static std::recursive_mutex mutex;
    return mutex;
}

/// The calling thread's active SeedScope stream.
struct SeedStream
{
    std::uint32_t seed = 0;
    std::uint64_t next = 0;
};
thread_local SeedStream *tlsStream = nullptr;
thread_local const ompl::base::PlannerTerminationCondition *tlsStop = nullptr;

std::uint32_t mix(std::uint64_t x)
{
    // splitmix64's finalizer: nearby (seed, n) pairs give unrelated sampler seeds.
    x += 0x9e3779b97f4a7c15ULL;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<std::uint32_t>(x ^ (x >> 31));
}

class SeededRealVectorSampler : public ompl::base::RealVectorStateSampler
{
public:
    SeededRealVectorSampler(const ompl::base::StateSpace *space, std::uint32_t seed)
      : ompl::base::RealVectorStateSampler(space)
    {
        rng_.setLocalSeed(seed);
    }
};

/// OMPL 1.5.2's RealVectorIdentityProjectionEvaluator, the default projection of 1- and 2-D spaces, keeps
/// its copy size in bytes and projects that many doubles: KPIECE1, BKPIECE1, LBKPIECE1, SBL, ProjEST, PDST
/// abort in Eigen (or read past the state) on planar point-robot scenes. This is the same projection, right.
class IdentityProjection : public ompl::base::ProjectionEvaluator
{
public:
    explicit IdentityProjection(const ompl::base::StateSpace *space) : ompl::base::ProjectionEvaluator(space) {}
    unsigned int getDimension() const override
    {
        return space_->getDimension();
    }
    void defaultCellSizes() override
    {
        bounds_ = space_->as<ompl::base::RealVectorStateSpace>()->getBounds();
        cellSizes_.resize(getDimension());
        for (unsigned int i = 0; i < getDimension(); ++i)
            cellSizes_[i] = (bounds_.high[i] - bounds_.low[i]) / ompl::magic::PROJECTION_DIMENSION_SPLITS;
    }
    void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
    {
        const double *values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < getDimension(); ++i)
            projection[i] = values[i];
    }
};

class JointStateSpace : public ompl::base::RealVectorStateSpace
{
public:
    using ompl::base::RealVectorStateSpace::RealVectorStateSpace;
    void registerProjections() override
    {
        if (getDimension() > 2)
            ompl::base::RealVectorStateSpace::registerProjections();
        else if (getDimension() > 0)
            registerDefaultProjection(std::make_shared<IdentityProjection>(this));
    }
};

}  // namespace

SeedScope::SeedScope(std::uint32_t seed) : lock_(seedMutex())
{
    // setSeed() logs an error once any RNG exists but still reseeds the generator, which is what is wanted.
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
    ompl::msg::setLogLevel(level);
    previous_ = tlsStream;
    tlsStream = new SeedStream{seed, 0};
}

SeedScope::~SeedScope()
{
    delete tlsStream;
    tlsStream = static_cast<SeedStream *>(const_cast<void *>(previous_));
}

void SeedScope::release()
{
    if (lock_.owns_lock())
        lock_.unlock();
}

StopChecksScope::StopChecksScope(const ompl::base::PlannerTerminationCondition &stop) : previous_(tlsStop)
{
    tlsStop = &stop;
}

StopChecksScope::~StopChecksScope()
{
    tlsStop = previous_;
}

bool motionChecksStopped()
{
    return tlsStop != nullptr && (*tlsStop)();
}

namespace
{

/// When the thread's StopChecksScope condition holds, a motion with lastValid fails at its first state.
/// @return true when stopped (and @p lastValid then says so).
bool stoppedAtStart(const ompl::base::SpaceInformation &si, const ompl::base::State *s1,
                    std::pair<ompl::base::State *, double> &lastValid)
{
    if (!motionChecksStopped())
        return false;
    if (lastValid.first != nullptr)
        si.copyState(lastValid.first, s1);
    lastValid.second = 0.0;
    return true;
}

}  // namespace

bool StoppableMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    return !motionChecksStopped() && ompl::base::DiscreteMotionValidator::checkMotion(s1, s2);
}

bool StoppableMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                           std::pair<ompl::base::State *, double> &lastValid) const
{
    return !stoppedAtStart(*si_, s1, lastValid) && ompl::base::DiscreteMotionValidator::checkMotion(s1, s2, lastValid);
}

void useSeededSamplers(ompl::base::StateSpace &space)
{
    space.setStateSamplerAllocator(
        [](const ompl::base::StateSpace *s) -> ompl::base::StateSamplerPtr
        {
            std::lock_guard<std::recursive_mutex> lock(seedMutex());
            if (tlsStream == nullptr)
                return s->allocDefaultStateSampler();
            const std::uint64_t n = tlsStream->next++;
            return std::make_shared<SeededRealVectorSampler>(s, mix((std::uint64_t{tlsStream->seed} << 32) ^ n));
        });
}

std::shared_ptr<ompl::base::RealVectorStateSpace> makeJointStateSpace(const RobotModel &robot)
{
    const auto &joints = robot.joints();
    auto space = std::make_shared<JointStateSpace>(static_cast<unsigned int>(joints.size()));
    ompl::base::RealVectorBounds bounds(static_cast<unsigned int>(joints.size()));
    for (std::size_t i = 0; i < joints.size(); ++i)
    {
        bounds.setLow(i, joints[i].continuous ? -M_PI : joints[i].lower);
        bounds.setHigh(i, joints[i].continuous ? M_PI : joints[i].upper);
        space->setDimensionName(static_cast<unsigned int>(i), joints[i].name);
    }
    space->setBounds(bounds);
    space->setName(robot.name() + "_joints");
    return space;
}

FclStateValidityChecker::FclStateValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                                 std::shared_ptr<const CollisionChecker> checker)
  : ompl::base::StateValidityChecker(si), checker_(std::move(checker))
{
    specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    specs_.hasValidDirectionComputation = false;
}

bool FclStateValidityChecker::isValid(const ompl::base::State *state) const
{
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!si_->satisfiesBounds(state))
        return false;
    return !checker_->inCollision(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
}

void FclStateValidityChecker::enableCertification(double radius, double coarseRadius)
{
    grown_.reset();
    grownCoarse_.reset();
    certifiedRadius_ = coarseRadius_ = certificationPadding_ = 0.0;
    if (radius > 0.0 && std::isfinite(radius))
    {
        certificationPadding_ = radius * checker_->motionBound();
        grown_ = checker_->grownForMotion(radius);
        certifiedRadius_ = radius;
    }
    if (coarseRadius > 0.0 && std::isfinite(coarseRadius))
    {
        grownCoarse_ = checker_->grownForMotion(coarseRadius);
        coarseRadius_ = coarseRadius;
    }
}

bool FclStateValidityChecker::certifyCoarse(const ompl::base::State *state) const
{
    if (!grownCoarse_)
        return false;
    checks_.fetch_add(1, std::memory_order_relaxed);
    return si_->satisfiesBounds(state) &&
           !grownCoarse_->inCollision(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
}

FclStateValidityChecker::Certainty FclStateValidityChecker::certifyCoarseOrCheck(const ompl::base::State *state) const
{
    return certifyWith(grownCoarse_.get(), state);
}

FclStateValidityChecker::Certainty FclStateValidityChecker::certify(const ompl::base::State *state) const
{
    return certifyWith(grown_.get(), state);
}

FclStateValidityChecker::Certainty FclStateValidityChecker::certifyWith(const CollisionChecker *grown,
                                                                        const ompl::base::State *state) const
{
    if (grown == nullptr)
        return isValid(state) ? Certainty::Valid : Certainty::Invalid;
    checks_.fetch_add(1, std::memory_order_relaxed);
    if (!si_->satisfiesBounds(state))
        return Certainty::Invalid;
    switch (grown->certify(state->as<ompl::base::RealVectorStateSpace::StateType>()->values))
    {
        case CollisionChecker::Certification::Colliding:
            return Certainty::Invalid;
        case CollisionChecker::Certification::Free:
            return Certainty::Valid;
        case CollisionChecker::Certification::Certified:
            return Certainty::Certified;
    }
    return Certainty::Invalid;
}

double FclStateValidityChecker::clearance(const ompl::base::State *state) const
{
    return checker_->clearance(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
}

}  // namespace pathlab::core

namespace pathlab::core
{

std::string FclStateValidityChecker::describeCollision(const ompl::base::State *state) const
{
    const double *q = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const auto &joints = checker_->robot().joints();
    for (std::size_t i = 0; i < joints.size(); ++i)
        if (!joints[i].continuous && (q[i] < joints[i].lower || q[i] > joints[i].upper))
            return "joint '" + joints[i].name + "' outside its limits";
    return checker_->check(q).describe();
}

SweptSphereMotionValidator::SweptSphereMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                                       std::shared_ptr<const FclStateValidityChecker> validity,
                                                       double radius)
  : ompl::base::MotionValidator(si), validity_(std::move(validity)), radius_(radius)
{
}

Eigen::Vector3d SweptSphereMotionValidator::centre(const ompl::base::State *state) const
{
    return validity_->checker().robot().toolPosition(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
}

bool SweptSphereMotionValidator::sweepFree(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    validity_->countCheck();
    return validity_->checker().capsuleFree(centre(s1), centre(s2), radius_);
}

// OMPL's valid_/invalid_ motion counters are plain integers, which threads sharing one validator would race
// on (TSan: the eight-thread test); PathLab counts checks in FclStateValidityChecker, atomically, instead.
bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const
{
    // OMPL's contract: s1 is valid; s2 and everything between must be checked. The swept capsule contains the
    // sphere at s2, so the sweep checks s2's collisions too and only its bounds are left (one check, not two).
    return !motionChecksStopped() && si_->satisfiesBounds(s2) && sweepFree(s1, s2);
}

bool SweptSphereMotionValidator::checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                                             std::pair<ompl::base::State *, double> &lastValid) const
{
    if (stoppedAtStart(*si_, s1, lastValid))
        return false;
    if (si_->satisfiesBounds(s2) && sweepFree(s1, s2))
        return true;
    // The bounds are a box and s1 is inside it, so only obstacles end the free part: bisect for its end.
    ompl::base::State *probe = si_->allocState();
    double lo = 0.0, hi = 1.0;
    while (hi - lo > 1e-6)
    {
        const double mid = 0.5 * (lo + hi);
        si_->getStateSpace()->interpolate(s1, s2, mid, probe);
        (si_->satisfiesBounds(probe) && sweepFree(s1, probe) ? lo : hi) = mid;
    }
    if (lastValid.first != nullptr)
        si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
    lastValid.second = lo;
    si_->freeState(probe);
    return false;
}

}  // namespace pathlab::core
