#include "pathlab/charts/Statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace pathlab::charts
{

double quantileSorted(const std::vector<double> &sorted, double p)
{
    if (sorted.empty())
        throw std::invalid_argument("quantileSorted: no samples");
    if (!(p >= 0.0 && p <= 1.0))
        throw std::invalid_argument("quantileSorted: p must be in [0, 1]");
    const double h = static_cast<double>(sorted.size() - 1) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

BoxStats computeBoxStats(std::vector<double> values, WhiskerRule rule)
{
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    BoxStats s;
    if (values.empty())
        return s;
    std::sort(values.begin(), values.end());
    s.count = values.size();
    s.min = values.front();
    s.max = values.back();
    s.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    s.lowerQuartile = quantileSorted(values, 0.25);
    s.median = quantileSorted(values, 0.5);
    s.upperQuartile = quantileSorted(values, 0.75);
    if (rule == WhiskerRule::MinMax)
    {
        s.lowerExtreme = s.min;
        s.upperExtreme = s.max;
        return s;
    }
    const double iqr = s.upperQuartile - s.lowerQuartile;
    const double lowFence = s.lowerQuartile - 1.5 * iqr;
    const double highFence = s.upperQuartile + 1.5 * iqr;
    // Whiskers end on data, not on the fences; the box edges bound them because the quartiles lie between
    // samples that are inside the fences.
    s.lowerExtreme = *std::lower_bound(values.begin(), values.end(), lowFence);
    s.upperExtreme = *(std::upper_bound(values.begin(), values.end(), highFence) - 1);
    for (const double v : values)
        if (v < lowFence || v > highFence)
            s.outliers.push_back(v);
    return s;
}

}  // namespace pathlab::charts
