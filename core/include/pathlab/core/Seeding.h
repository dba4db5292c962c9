#pragma once
/// @file
/// The one way PathLab seeds OMPL's randomness for a plan or a comparison run (SeedScope), and the sampler
/// allocator that makes seeded plans reproducible while other threads plan too (useSeededSamplers).

#include <cstdint>
#include <memory>
#include <mutex>

#include <ompl/base/StateSpace.h>

namespace pathlab::core
{

/// Where the state samplers that a thread allocates inside a SeedScope draw their seeds from.
enum class SamplerSeeding
{
    /// From the scope's own stream, (seed, how many samplers this scope has allocated): reproducible while
    /// other threads plan too. plan() seeds this way.
    ScopeStream,
    /// From OMPL's process-wide generator, as plain OMPL does: reproducible while no other thread draws from it.
    /// Comparison runs seed this way (one run at a time per process), so their results stay those every
    /// earlier comparison recorded (resumed and merged comparisons mix old and new records).
    ProcessGenerator,
};

/// Reproducible randomness for one thread's plan or comparison run.
///
/// OMPL 1.5.2 seeds every RNG, when it is constructed, from one process-wide seed generator
/// (ompl::RNG::setSeed() reseeds it). Planners construct their RNGs when allocated and set up, and their state
/// samplers (each with its own RNG) lazily inside solve(). With several threads planning at once the draws
/// from that generator interleave at random, so a fixed seed alone reproduces nothing. A SeedScope fixes both:
///   - from construction until release() it holds a process-wide lock and reseeds OMPL's generator (seed 0
///     counts as 1, which OMPL refuses), so the planner and setup allocated meanwhile draw the same seeds as in
///     a single-threaded run;
///   - with SamplerSeeding::ScopeStream, until destruction, every state sampler that this thread allocates
///     from a space prepared with useSeededSamplers() gets its RNG seeded from (seed, how many samplers this
///     scope has allocated), not from the generator. With ProcessGenerator they draw from the generator.
/// What stays nondeterministic: planners that start their own threads (CForest, AnytimePathShortening, PRM's
/// roadmap thread, pRRT, pSBL) or construct RNGs in solve() other than through samplers, and any planner that
/// stops on the time limit rather than on a solution.
class SeedScope
{
public:
    explicit SeedScope(std::uint32_t seed, SamplerSeeding samplers = SamplerSeeding::ScopeStream);
    ~SeedScope();
    SeedScope(const SeedScope &) = delete;
    SeedScope &operator=(const SeedScope &) = delete;
    /// Ends the locked part (call once the planner is allocated and set up); the sampler seeding stays.
    void release();

    struct Stream;  ///< a thread's sampler-seed stream (Seeding.cpp)

private:
    std::unique_lock<std::recursive_mutex> lock_;
    std::unique_ptr<Stream> stream_;  // null with SamplerSeeding::ProcessGenerator
    Stream *previous_ = nullptr;      // the thread's stream before this scope (nested scopes)
};

/// Reseeds OMPL's process-wide seed generator (seed 0 counts as 1), for a program that seeds once before it
/// loads anything: loading a problem already draws samples (OMPL's state-space sanity checks). `pathlab plan
/// --seed` and `pathlab demo` seed this way; plans and comparison runs use SeedScope.
void seedProcessGenerator(std::uint32_t seed);

/// Installs a sampler allocator on @p space: RealVectorStateSampler (a joint space with continuous joints: a
/// CompoundStateSampler of real-vector and SO2 samplers) seeded from the calling thread's SeedScope stream when
/// one is active, else from OMPL's generator as usual. Sampler construction is serialized with
/// SeedScope's locked part, so unseeded threads cannot shift a seeded thread's draws.
void useSeededSamplers(ompl::base::StateSpace &space);

}  // namespace pathlab::core
