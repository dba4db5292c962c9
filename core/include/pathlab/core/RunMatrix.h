#pragma once
/// @file
/// The run matrix of a comparison: scenes x planner configurations x runs, each cell with its own seed, in a
/// fixed order that jobs, shards and machines all agree on.

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"

namespace pathlab::core
{

/// One cell of the run matrix.
struct RunCell
{
    std::size_t index = 0;  ///< position in the full matrix (scene-major, then planner, then run)
    std::size_t scene = 0;
    std::size_t planner = 0;
    unsigned int run = 0;
    std::uint32_t seed = 0;
};

/// Every cell, in a fixed order that does not depend on jobs or shards.
/// @throws Error when the matrix has more than kMaxComparisonCells cells.
std::vector<RunCell> runMatrix(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames);
/// The cells of shard @p k (1-based) of @p n: those whose index % n == k - 1.
std::vector<RunCell> shardCells(const std::vector<RunCell> &cells, unsigned int k, unsigned int n);
/// Seed of one run: a hash of the base seed, the scene name, the planner label and the run number, so a run
/// gets the same seed whichever process, thread or shard executes it.
std::uint32_t runSeed(unsigned int baseSeed, const std::string &scene, const std::string &label, unsigned int run);

}  // namespace pathlab::core
