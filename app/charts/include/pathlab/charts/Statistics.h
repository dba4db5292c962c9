#pragma once
/// @file
/// The five numbers a box plot draws, computed the way the usual tools do, so PathLab's plots and
/// summary.md agree with numpy, R and matplotlib on the same data.
///
/// - Quantiles: linear interpolation between closest ranks (R type 7, numpy's default `linear`, Excel
///   QUARTILE.INC). For sorted x_0..x_{n-1} the p-quantile is at position h = (n - 1) p:
///   x_floor(h) + (h - floor(h)) (x_floor(h)+1 - x_floor(h)). Example {1..8}: Q1 = 2.75, median 4.5,
///   Q3 = 6.25.
/// - Whiskers (WhiskerRule::Tukey, the default, as matplotlib's `whis=1.5`): to the most extreme sample within
///   [Q1 - 1.5 IQR, Q3 + 1.5 IQR]; samples beyond are outliers. WhiskerRule::MinMax: whiskers at min and max,
///   no outliers.
/// - Non-finite samples (NaN, ±inf, e.g. the metric of a failed run) are dropped before anything else.

#include <cstddef>
#include <vector>

namespace pathlab::charts
{

/// Where the whiskers end.
enum class WhiskerRule
{
    Tukey,  ///< most extreme sample within 1.5 IQR of the box; the rest are outliers
    MinMax  ///< smallest and largest sample; no outliers
};

/// A box plot's numbers for one sample. All values are 0 when `count == 0`.
struct BoxStats
{
    std::size_t count = 0;      ///< finite samples used
    double lowerExtreme = 0.0;  ///< lower whisker end
    double lowerQuartile = 0.0;
    double median = 0.0;
    double upperQuartile = 0.0;
    double upperExtreme = 0.0;  ///< upper whisker end
    double min = 0.0;
    double max = 0.0;
    double mean = 0.0;
    std::vector<double> outliers;  ///< ascending; empty for WhiskerRule::MinMax

    bool empty() const
    {
        return count == 0;
    }
};

/// The p-quantile (0 <= p <= 1) of ascending, finite @p sorted by linear interpolation (R type 7).
/// Throws std::invalid_argument if @p sorted is empty or p is outside [0, 1].
double quantileSorted(const std::vector<double> &sorted, double p);

/// Box plot numbers of @p values (any order; non-finite values ignored).
BoxStats computeBoxStats(std::vector<double> values, WhiskerRule rule = WhiskerRule::Tukey);

}  // namespace pathlab::charts
