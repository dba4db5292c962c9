#pragma once
/// @file
/// The statistics behind a comparison's claims: the Mann–Whitney U rank test, percentile-bootstrap intervals for
/// a median and a difference of medians, Fisher's exact test and Clopper–Pearson intervals for success rates, and
/// a verdict on two samples of a metric that claims no more than the data shows. The distributions come from
/// Boost.Math (normal, hypergeometric, beta).

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

namespace pathlab::core
{

/// Both samples must have fewer values than this for mannWhitneyU() to use the exact null distribution (R's
/// wilcox.test rule); with more, the normal approximation is accurate to about 1e-3 in the p-value.
inline constexpr std::size_t kExactRankTestLimit = 50;

/// How a p-value was computed.
enum class StatTest
{
    None,               ///< no test ran (too few values, deterministic samples)
    MannWhitneyExact,   ///< Mann–Whitney U, exact null distribution (no ties, both samples < kExactRankTestLimit)
    MannWhitneyNormal,  ///< Mann–Whitney U, normal approximation with tie and continuity correction
    FisherExact,        ///< Fisher's exact test on a 2×2 table
};
/// "Mann–Whitney U (exact)", "Mann–Whitney U (normal approximation)", "Fisher's exact test", "no test".
std::string statTestName(StatTest test);

/// A two-sided Mann–Whitney U (Wilcoxon rank-sum) test of two independent samples.
struct RankTest
{
    std::size_t countA = 0;
    std::size_t countB = 0;
    /// U of sample A: the pairs (a, b) with a > b plus half those with a == b (R's W, SciPy's U1). Its mean under
    /// the null hypothesis is countA·countB/2; above it, A's values tend to be the larger.
    double u = std::numeric_limits<double>::quiet_NaN();
    /// Two-sided p-value. NaN when a sample is empty; 1 when every value of both samples is the same.
    double pValue = std::numeric_limits<double>::quiet_NaN();
    StatTest method = StatTest::None;
    bool ties = false;  ///< some value occurs more than once in the pooled samples
};

/// Two-sided Mann–Whitney U test, as R's `wilcox.test(a, b)` (correct = TRUE): the exact null distribution when
/// both samples have fewer than kExactRankTestLimit values and there are no ties, otherwise the normal
/// approximation with the tie-corrected variance and a continuity correction of 1/2. The exact p-value is
/// min(1, 2·min(P(U ≤ u), P(U ≥ u))). @throws Error when a value is NaN (naming the sample and position).
RankTest mannWhitneyU(std::span<const double> a, std::span<const double> b);

/// The smallest two-sided p-value a Mann–Whitney test of samples of these sizes can give (no ties):
/// 2 / C(countA + countB, countA), capped at 1. Below alpha only with enough runs: 3 and 3 runs give 0.1, 4 and 4
/// give 0.029. 1 when a sample is empty.
double smallestRankTestPValue(std::size_t countA, std::size_t countB);

/// The median (mean of the two middle values for an even count); NaN for no values.
double median(std::span<const double> values);

/// How bootstrap intervals resample: a fixed seed and a stated number of resamples, so the same data give the
/// same interval in every run, on every machine (std::mt19937_64 and PathLab's own bounded draw, both fully
/// specified, unlike the standard library's distributions).
struct BootstrapSettings
{
    unsigned int resamples = 10000;
    double level = 0.95;  ///< coverage of the interval, in (0, 1)
    std::uint64_t seed = 20170617;
};

/// An estimate with an interval around it. All NaN when there were no values.
struct Interval
{
    double estimate = std::numeric_limits<double>::quiet_NaN();
    double lower = std::numeric_limits<double>::quiet_NaN();
    double upper = std::numeric_limits<double>::quiet_NaN();
    double level = 0.95;
    bool valid() const
    {
        return estimate == estimate && lower == lower && upper == upper;
    }
};

/// Percentile bootstrap interval for the median: @p settings.resamples resamples of @p values with replacement,
/// the median of each, and the (1 − level)/2 and (1 + level)/2 quantiles of those medians (linear interpolation,
/// type 7). Percentile, not BCa: the bootstrap distribution of a median is discrete (it takes only the sample's
/// values and midpoints of pairs), so BCa's jackknife acceleration estimate is unreliable for it. One value gives
/// [v, v]. @throws Error for a NaN value or settings out of range.
Interval bootstrapMedianInterval(std::span<const double> values, const BootstrapSettings &settings = {});
/// The same for median(a) − median(b), resampling each sample on its own. Invalid when either is empty.
Interval bootstrapMedianDifferenceInterval(std::span<const double> a, std::span<const double> b,
                                           const BootstrapSettings &settings = {});

/// Two-sided Fisher's exact test of successesA/trialsA against successesB/trialsB: the probability, under the
/// hypergeometric distribution of the 2×2 table with both margins fixed, of every table no more likely than the
/// observed one (R's fisher.test, with its relative tolerance of 1e-7 for ties in probability). 1 when there are
/// no trials or no variation. @throws Error when successes exceed trials.
double fisherExactTest(unsigned int successesA, unsigned int trialsA, unsigned int successesB, unsigned int trialsB);

/// Exact binomial (Clopper–Pearson) interval for a success rate: the beta quantiles B((1 − level)/2; k, n − k + 1)
/// and B((1 + level)/2; k + 1, n − k), with 0 and 1 at the ends (R's binom.test). Estimate k/n. Invalid (NaN) for
/// no trials. @throws Error when successes exceed trials or level is outside (0, 1).
Interval clopperPearsonInterval(unsigned int successes, unsigned int trials, double level = 0.95);

/// Which values of a metric are better.
enum class Better
{
    Lower,   ///< time, path length, jerk, ...
    Higher,  ///< clearance, success rate
};

/// What a comparison of A and B may say.
enum class VerdictKind
{
    ABetter,
    BBetter,
    NoPracticalDifference,  ///< the values differ by less than the practical threshold, whatever the p-value
    CannotTell,             ///< too few runs, or the difference is not significant
};
/// "A better", "B better", "no practical difference", "cannot tell".
std::string verdictKindWords(VerdictKind kind);

/// The rules of a verdict.
struct VerdictSettings
{
    double alpha = 0.05;  ///< significance level of the two-sided test
    /// Relative difference |vA − vB| / max(|vA|, |vB|) under which A and B are "no practical difference",
    /// significant or not.
    double practicalThreshold = 0.01;
    /// Absolute difference at or under which A and B are "no practical difference": rounding noise of a metric
    /// whose values can be near zero (smoothness of straight paths, 1e-10 against 3e-10). 0: none.
    double noiseFloor = 0.0;
    /// Fewer runs than this in either sample: "cannot tell", whatever the values (one run cannot show either a
    /// difference or that a planner is deterministic).
    std::size_t minRuns = 2;
    BootstrapSettings bootstrap;
};

/// A verdict on A against B with its evidence.
struct Verdict
{
    VerdictKind kind = VerdictKind::CannotTell;
    /// Every run of A gave one value and every run of B gave one value (at least minRuns each): the values were
    /// compared directly, without a test (there is no sampling variation to test against).
    bool deterministic = false;
    std::size_t countA = 0;  ///< runs (compareMetric) or trials (compareSuccessRates) of A
    std::size_t countB = 0;
    double valueA = std::numeric_limits<double>::quiet_NaN();  ///< median of A (compareMetric) or A's success rate
    double valueB = std::numeric_limits<double>::quiet_NaN();
    Interval intervalA;   ///< bootstrap interval of A's median, or Clopper–Pearson interval of A's rate
    Interval intervalB;   ///< the same for B
    Interval difference;  ///< valueA − valueB with its bootstrap interval (compareMetric only)
    /// |valueA − valueB| / max(|valueA|, |valueB|); 0 when both are 0, NaN without values.
    double relativeDifference = std::numeric_limits<double>::quiet_NaN();
    double pValue = std::numeric_limits<double>::quiet_NaN();  ///< NaN when no test ran
    StatTest test = StatTest::None;
    std::string reason;  ///< why this verdict, in words ("p = 0.0031 < 0.05", "too few runs: 1 and 20")
};

/// Compares two samples of a metric (one value per run; leave out unsolved runs' NaN). In this order:
/// fewer than minRuns in either: cannot tell; both deterministic: the values compared directly; relative
/// difference of medians under practicalThreshold, or absolute at or under noiseFloor: no practical difference;
/// sizes too small for the test to reach alpha (smallestRankTestPValue()): cannot tell; Mann–Whitney p < alpha
/// with the medians on the same side as the ranks: the one with the better median; otherwise cannot tell.
/// @throws Error for a NaN value.
Verdict compareMetric(std::span<const double> a, std::span<const double> b, Better better,
                      const VerdictSettings &settings = {});

/// Compares two success rates (higher is better) with Fisher's exact test; Clopper–Pearson intervals for each.
/// Rates within the practical threshold of each other (identical ones included) are no practical difference.
/// @throws Error when successes exceed trials.
Verdict compareSuccessRates(unsigned int successesA, unsigned int trialsA, unsigned int successesB,
                            unsigned int trialsB, const VerdictSettings &settings = {});

/// One line for a report: "RRTConnect better: median 0.00041 [0.00038, 0.00047] against 0.0012 [0.0011, 0.0013],
/// difference −0.00079 [−0.00088, −0.00069]; Mann–Whitney U (exact), p = 0.00018 < 0.05". Names the planners
/// in place of A and B.
std::string describeVerdict(const Verdict &verdict, std::string_view nameA, std::string_view nameB);

}  // namespace pathlab::core
