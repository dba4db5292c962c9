#include "pathlab/core/RunMatrix.h"

#include "pathlab/core/Error.h"

namespace pathlab::core
{

std::uint32_t runSeed(unsigned int baseSeed, const std::string &scene, const std::string &label, unsigned int run)
{
    // FNV-1a over the run's identity: stable across processes, platforms and shard layouts.
    std::uint32_t h = 2166136261u;
    auto mix = [&](const std::string &s)
    {
        for (unsigned char c : s)
        {
            h ^= c;
            h *= 16777619u;
        }
        h ^= 0xffu;
        h *= 16777619u;
    };
    mix(std::to_string(baseSeed));
    mix(scene);
    mix(label);
    mix(std::to_string(run));
    return h == 0 ? 1 : h;
}

std::vector<RunCell> runMatrix(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames)
{
    // Checked by division, so the product is formed only once it cannot overflow.
    if (spec.runs != 0 && !sceneNames.empty() &&
        (spec.planners.size() > kMaxComparisonCells / spec.runs ||
         spec.planners.size() * spec.runs > kMaxComparisonCells / sceneNames.size()))
        throw Error("comparison of " + std::to_string(sceneNames.size()) + " scenes x " +
                    std::to_string(spec.planners.size()) + " planner configurations x " + std::to_string(spec.runs) +
                    " runs is more than the " + std::to_string(kMaxComparisonCells) +
                    " runs PathLab does in one comparison");
    std::vector<RunCell> cells;
    cells.reserve(sceneNames.size() * spec.planners.size() * spec.runs);
    for (std::size_t s = 0; s < sceneNames.size(); ++s)
        for (std::size_t p = 0; p < spec.planners.size(); ++p)
            for (unsigned int r = 0; r < spec.runs; ++r)
                cells.push_back({cells.size(), s, p, r, runSeed(spec.seed, sceneNames[s], spec.planners[p].label, r)});
    return cells;
}

std::vector<RunCell> shardCells(const std::vector<RunCell> &cells, unsigned int k, unsigned int n)
{
    if (n == 0 || k == 0 || k > n)
        throw Error("--shard K/N needs 1 <= K <= N, got " + std::to_string(k) + "/" + std::to_string(n));
    std::vector<RunCell> out;
    for (const RunCell &c : cells)
        if (c.index % n == k - 1)
            out.push_back(c);
    return out;
}

}  // namespace pathlab::core
