#include "pathlab/core/RunStatistics.h"

#include <algorithm>
#include <cmath>

namespace pathlab::core
{

Quartiles quartiles(std::vector<double> values)
{
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    Quartiles q;
    q.count = values.size();
    if (values.empty())
        return q;
    std::sort(values.begin(), values.end());
    auto at = [&](double p)
    {
        const double h = p * static_cast<double>(values.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(h));
        const std::size_t hi = std::min(lo + 1, values.size() - 1);
        return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
    };
    q.min = values.front();
    q.max = values.back();
    q.q1 = at(0.25);
    q.median = at(0.5);
    q.q3 = at(0.75);
    return q;
}

std::map<std::pair<std::string, std::string>, const RunRecord *> bestRuns(const std::vector<RunRecord> &records)
{
    std::map<std::pair<std::string, std::string>, const RunRecord *> best;
    for (const RunRecord &r : records)
    {
        if (!r.solved() || r.jointPath.empty())
            continue;
        auto &slot = best[{r.scene, r.label}];
        if (!slot || r.number("joint path length") < slot->number("joint path length"))
            slot = &r;
    }
    return best;
}

}  // namespace pathlab::core
