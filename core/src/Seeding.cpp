#include "pathlab/core/Seeding.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace pathlab::core
{

struct SeedScope::Stream
{
    std::uint32_t seed = 0;
    std::uint64_t next = 0;  ///< samplers allocated so far
};

namespace
{

std::recursive_mutex &seedMutex()
{
    static std::recursive_mutex mutex;
    return mutex;
}

/// The calling thread's active SeedScope stream, if any.
thread_local SeedScope::Stream *tlsStream = nullptr;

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

class SeededSO2Sampler : public ompl::base::SO2StateSampler
{
public:
    SeededSO2Sampler(const ompl::base::StateSpace *space, std::uint32_t seed) : ompl::base::SO2StateSampler(space)
    {
        rng_.setLocalSeed(seed);
    }
};

/// A sampler of @p space seeded with @p seed: real vectors, or a compound of real vectors and SO2 angles (the joint
/// space of a robot with continuous joints), each part seeded from @p seed and its index.
ompl::base::StateSamplerPtr seededSampler(const ompl::base::StateSpace *space, std::uint32_t seed)
{
    const auto *compound = dynamic_cast<const ompl::base::CompoundStateSpace *>(space);
    if (compound == nullptr)
        return std::make_shared<SeededRealVectorSampler>(space, seed);
    auto sampler = std::make_shared<ompl::base::CompoundStateSampler>(space);
    for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
    {
        const ompl::base::StateSpace *sub = compound->getSubspace(i).get();
        const std::uint32_t partSeed = mix((std::uint64_t{seed} << 32) ^ (i + 1));
        if (dynamic_cast<const ompl::base::SO2StateSpace *>(sub) != nullptr)
            sampler->addSampler(std::make_shared<SeededSO2Sampler>(sub, partSeed), compound->getSubspaceWeight(i));
        else
            sampler->addSampler(seededSampler(sub, partSeed), compound->getSubspaceWeight(i));
    }
    return sampler;
}

/// Reseeds OMPL's process-wide seed generator; the caller holds seedMutex(). setSeed() logs an error once any RNG
/// exists but still reseeds the generator, which is what is wanted: the message would only mislead, so it is
/// silenced for this call. Seed 0, which OMPL refuses, counts as 1.
void reseedGenerator(std::uint32_t seed)
{
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed == 0 ? 1 : seed);
    ompl::msg::setLogLevel(level);
}

}  // namespace

void seedProcessGenerator(std::uint32_t seed)
{
    const std::lock_guard<std::recursive_mutex> lock(seedMutex());
    reseedGenerator(seed);
}

SeedScope::SeedScope(std::uint32_t seed, SamplerSeeding samplers) : lock_(seedMutex())
{
    reseedGenerator(seed);
    previous_ = tlsStream;
    if (samplers == SamplerSeeding::ScopeStream)
        stream_ = std::make_unique<Stream>(Stream{seed, 0});
    tlsStream = stream_.get();
}

SeedScope::~SeedScope()
{
    tlsStream = previous_;
}

void SeedScope::release()
{
    if (lock_.owns_lock())
        lock_.unlock();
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
            return seededSampler(s, mix((std::uint64_t{tlsStream->seed} << 32) ^ n));
        });
}

}  // namespace pathlab::core
