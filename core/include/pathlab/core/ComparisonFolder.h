#pragma once
/// @file
/// A comparison's output folder as other comparisons see it: `comparison.cfg` says which comparison ran there,
/// `runs/*.jsonl` holds its records (readRunRecords()). Shards and resumed runs are joined through it.

#include <filesystem>
#include <vector>

#include "pathlab/core/ComparisonRunner.h"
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
/// missing or malformed, or a folder ran a different comparison than the first (their comparison.cfg differ,
/// or their recorded inputs: the message names the file).
MergedComparison mergeComparisonFolders(const std::vector<std::filesystem::path> &dirs);

/// Checks every record of @p records against @p comparison's run matrix: its cell is one of the comparison's
/// runnable cells, with that cell's scene, label, planner, run and seed, and its input hashes are the ones
/// @p comparison's spec recorded (when it recorded any). So a record of another comparison, an edited scene or a
/// made-up cell cannot hide a missing run or land in results.csv. @throws Error naming the record's file and line.
void verifyRunRecords(const LoadedComparison &comparison, const std::vector<RunRecord> &records);

/// Makes @p out (and `out/runs`) ready to hold a comparison. @throws Error, naming it, when @p out is empty, is
/// not a folder (a file, a device) or cannot be created or written (a read-only or virtual file system).
void makeComparisonFolder(const std::filesystem::path &out);

/// An exclusive advisory lock (flock(2)) on a comparison folder, held while a comparison or merge writes into it,
/// so that a second process cannot mix its runs in. The lock file `.pathlab.lock` in the folder says who holds
/// it (pid and command line); the lock goes with the process, however it ends.
class ComparisonFolderLock
{
public:
    /// Takes the lock of @p folder (which exists). @throws JobFailed naming the holder when another process holds
    /// it; Error when the lock file cannot be made.
    explicit ComparisonFolderLock(const std::filesystem::path &folder);
    ~ComparisonFolderLock();
    ComparisonFolderLock(const ComparisonFolderLock &) = delete;
    ComparisonFolderLock &operator=(const ComparisonFolderLock &) = delete;

private:
    int fd_ = -1;
};

}  // namespace pathlab::core
