#pragma once
/// @file
/// A comparison's output folder as other comparisons see it: `comparison.cfg` says which comparison ran there,
/// `runs/*.jsonl` holds its records (readRunRecords()). Shards and resumed runs are joined through it.

#include <filesystem>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/RunRecord.h"

namespace pathlab::core
{

/// The records of several folders that ran one comparison, and that comparison.
struct MergedComparison
{
    ComparisonSpec spec;             ///< the first folder's comparison.cfg
    std::vector<RunRecord> records;  ///< the first record of each cell found, by cell index
};

/// Joins the records of @p dirs (`pathlab merge`). @throws Error when there is no folder, a comparison.cfg is
/// missing or malformed, or a folder ran a different comparison than the first (their comparison.cfg differ).
MergedComparison mergeComparisonFolders(const std::vector<std::filesystem::path> &dirs);

}  // namespace pathlab::core
