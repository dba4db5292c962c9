#include "pathlab/core/ComparisonFolder.h"

#include <algorithm>
#include <set>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

MergedComparison mergeComparisonFolders(const std::vector<std::filesystem::path> &dirs)
{
    if (dirs.empty())
        throw Error("merge: no input folders");
    MergedComparison merged;
    merged.spec = readComparisonFile(dirs.front() / "comparison.cfg");
    const std::string text = comparisonFileText(merged.spec);
    std::set<std::size_t> seen;
    for (const auto &dir : dirs)
    {
        const ComparisonSpec other = readComparisonFile(dir / "comparison.cfg");
        if (comparisonFileText(other) != text)
            throw Error("merge: " + dir.string() + " ran a different comparison than " + dirs.front().string());
        for (auto &r : readRunRecords(dir))
            if (seen.insert(r.cell).second)
                merged.records.push_back(std::move(r));
    }
    std::sort(merged.records.begin(), merged.records.end(),
              [](const RunRecord &a, const RunRecord &b) { return a.cell < b.cell; });
    return merged;
}

}  // namespace pathlab::core
