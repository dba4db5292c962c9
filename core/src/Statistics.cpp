#include "pathlab/core/Statistics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/hypergeometric.hpp>
#include <boost/math/distributions/normal.hpp>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void requireNoNaN(std::span<const double> values, const char *what, const char *sample)
{
    for (std::size_t i = 0; i < values.size(); ++i)
        if (std::isnan(values[i]))
            throw Error(std::string(what) + ": sample " + sample + " holds NaN at position " + std::to_string(i) +
                        " (leave out runs without a value)");
}

std::string number(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.4g", value);
    return text;
}

/// Counts of U = 0 .. m·n under the null hypothesis, for samples of m and n distinct values: c(i, j, u) =
/// c(i − 1, j, u − j) + c(i, j − 1, u) (the largest of the i + j values belongs to A, beating all j of B, or to
/// B). Additions only, so the counts (up to C(98, 49) ≈ 2.5e28) keep double's relative precision.
std::vector<double> rankSumCounts(std::size_t m, std::size_t n)
{
    // previous[j]: counts for (i - 1, j); current[j]: for (i, j).
    std::vector<std::vector<double>> previous(n + 1, std::vector<double>{1.0});
    for (std::size_t i = 1; i <= m; ++i)
    {
        std::vector<std::vector<double>> current(n + 1);
        current[0] = {1.0};
        for (std::size_t j = 1; j <= n; ++j)
        {
            std::vector<double> &c = current[j];
            c.assign(i * j + 1, 0.0);
            for (std::size_t u = 0; u < previous[j].size(); ++u)
                c[u + j] += previous[j][u];
            for (std::size_t u = 0; u < current[j - 1].size(); ++u)
                c[u] += current[j - 1][u];
        }
        previous = std::move(current);
    }
    return previous[n];
}

/// Type 7 quantile of sorted values.
double sortedQuantile(const std::vector<double> &sorted, double p)
{
    const double h = (static_cast<double>(sorted.size()) - 1.0) * p;
    const auto lo = static_cast<std::size_t>(std::floor(h));
    if (lo + 1 >= sorted.size())
        return sorted.back();
    return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[lo + 1] - sorted[lo]);
}

/// Median of @p values, reordering them.
double medianInPlace(std::vector<double> &values)
{
    const std::size_t n = values.size();
    const auto mid = values.begin() + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(values.begin(), mid, values.end());
    if (n % 2 == 1)
        return *mid;
    return 0.5 * (*mid + *std::max_element(values.begin(), mid));
}

/// Medians of resamples with replacement, reproducibly: mt19937_64 is specified to the bit, and so is this bounded
/// draw, unlike std::uniform_int_distribution. A resample is kept as how
/// often it drew each of the sorted values, so its median is a walk over those counts: O(n), no sort.
class Resampler
{
public:
    explicit Resampler(std::uint64_t seed) : engine_(seed) {}

    /// Median of one resample of @p sorted (ascending).
    double resampledMedian(const std::vector<double> &sorted)
    {
        const std::size_t n = sorted.size();
        counts_.assign(n, 0);
        for (std::size_t i = 0; i < n; ++i)
            ++counts_[below(n)];
        // The values at ranks (n - 1) / 2 and n / 2 (0-based) of the resample; equal for odd n.
        const std::size_t lowRank = (n - 1) / 2, highRank = n / 2;
        std::size_t seen = 0, i = 0;
        while (seen + counts_[i] <= lowRank)
            seen += counts_[i++];
        const double low = sorted[i];
        while (seen + counts_[i] <= highRank)
            seen += counts_[i++];
        return 0.5 * (low + sorted[i]);
    }

private:
    /// Uniform in [0, n): Lemire's multiply-and-shift with rejection (ACM TOMACS 2019), no division in the common
    /// case (a 64-bit division per draw took most of the time).
    std::uint64_t below(std::uint64_t n)
    {
        __extension__ using Wide = unsigned __int128;  // GCC and Clang; -Wpedantic would flag the bare type
        Wide m = static_cast<Wide>(engine_()) * n;
        auto low = static_cast<std::uint64_t>(m);
        if (low < n)
        {
            const std::uint64_t threshold = (0 - n) % n;
            while (low < threshold)
            {
                m = static_cast<Wide>(engine_()) * n;
                low = static_cast<std::uint64_t>(m);
            }
        }
        return static_cast<std::uint64_t>(m >> 64);
    }

    std::mt19937_64 engine_;
    std::vector<std::uint32_t> counts_;
};

std::vector<double> sortedCopy(std::span<const double> values)
{
    std::vector<double> sorted(values.begin(), values.end());
    std::sort(sorted.begin(), sorted.end());
    return sorted;
}

void checkBootstrapSettings(const BootstrapSettings &settings)
{
    if (settings.resamples < 1)
        throw Error("bootstrap: resamples must be at least 1");
    if (!(settings.level > 0.0 && settings.level < 1.0))
        throw Error("bootstrap: level must be in (0, 1), got " + number(settings.level));
}

Interval percentileInterval(std::vector<double> &draws, double estimate, double level)
{
    std::sort(draws.begin(), draws.end());
    Interval interval;
    interval.estimate = estimate;
    interval.level = level;
    interval.lower = sortedQuantile(draws, (1.0 - level) / 2.0);
    interval.upper = sortedQuantile(draws, (1.0 + level) / 2.0);
    return interval;
}

bool allEqual(std::span<const double> values)
{
    return std::adjacent_find(values.begin(), values.end(), std::not_equal_to<>()) == values.end();
}

double relativeDifferenceOf(double a, double b)
{
    const double scale = std::max(std::fabs(a), std::fabs(b));
    if (scale == 0.0)
        return 0.0;
    return std::fabs(a - b) / scale;
}

bool practicallyEqual(double a, double b, const VerdictSettings &settings)
{
    return relativeDifferenceOf(a, b) < settings.practicalThreshold || std::fabs(a - b) <= settings.noiseFloor;
}

/// A or B better, the side of the better value.
VerdictKind betterSide(double valueA, double valueB, Better better)
{
    const bool aLower = valueA < valueB;
    return aLower == (better == Better::Lower) ? VerdictKind::ABetter : VerdictKind::BBetter;
}

std::string percent(double fraction)
{
    return number(100.0 * fraction) + " %";
}

}  // namespace

std::string statTestName(StatTest test)
{
    switch (test)
    {
        case StatTest::MannWhitneyExact:
            return "Mann-Whitney U (exact)";
        case StatTest::MannWhitneyNormal:
            return "Mann-Whitney U (normal approximation)";
        case StatTest::FisherExact:
            return "Fisher's exact test";
        case StatTest::None:
            break;
    }
    return "no test";
}

RankTest mannWhitneyU(std::span<const double> a, std::span<const double> b)
{
    requireNoNaN(a, "Mann-Whitney U", "A");
    requireNoNaN(b, "Mann-Whitney U", "B");
    RankTest result;
    result.countA = a.size();
    result.countB = b.size();
    if (a.empty() || b.empty())
        return result;

    // Pooled values with midranks; tieTerm = Σ (t³ − t) over groups of t equal values.
    std::vector<std::pair<double, bool>> pooled;  // value, from A
    pooled.reserve(a.size() + b.size());
    for (double v : a)
        pooled.emplace_back(v, true);
    for (double v : b)
        pooled.emplace_back(v, false);
    std::sort(pooled.begin(), pooled.end(), [](const auto &x, const auto &y) { return x.first < y.first; });
    const double total = static_cast<double>(pooled.size());
    double rankSumA = 0.0, tieTerm = 0.0;
    for (std::size_t i = 0; i < pooled.size();)
    {
        std::size_t j = i;
        while (j < pooled.size() && pooled[j].first == pooled[i].first)
            ++j;
        const double t = static_cast<double>(j - i);
        const double midrank = (static_cast<double>(i + 1) + static_cast<double>(j)) / 2.0;
        for (std::size_t k = i; k < j; ++k)
            if (pooled[k].second)
                rankSumA += midrank;
        tieTerm += t * t * t - t;
        i = j;
    }
    const double m = static_cast<double>(a.size()), n = static_cast<double>(b.size());
    result.u = rankSumA - m * (m + 1.0) / 2.0;
    result.ties = tieTerm > 0.0;

    if (!result.ties && a.size() < kExactRankTestLimit && b.size() < kExactRankTestLimit)
    {
        result.method = StatTest::MannWhitneyExact;
        const std::vector<double> counts = rankSumCounts(a.size(), b.size());
        const auto u = static_cast<std::size_t>(std::llround(result.u));
        double below = 0.0, above = 0.0, all = 0.0;
        for (std::size_t k = 0; k < counts.size(); ++k)
        {
            all += counts[k];
            if (k <= u)
                below += counts[k];
            if (k >= u)
                above += counts[k];
        }
        result.pValue = std::min(1.0, 2.0 * std::min(below, above) / all);
        return result;
    }

    result.method = StatTest::MannWhitneyNormal;
    const double variance = m * n / 12.0 * ((total + 1.0) - tieTerm / (total * (total - 1.0)));
    if (!(variance > 0.0))  // every value the same: no evidence of any difference
    {
        result.pValue = 1.0;
        return result;
    }
    const double shift = result.u - m * n / 2.0;
    // Continuity correction: half a step of U towards the mean (none when U is at the mean, as in R).
    const double z = std::fabs(std::fabs(shift) - (shift == 0.0 ? 0.0 : 0.5)) / std::sqrt(variance);
    const boost::math::normal_distribution<double> standard;
    result.pValue = std::min(1.0, 2.0 * boost::math::cdf(boost::math::complement(standard, z)));
    return result;
}

double smallestRankTestPValue(std::size_t countA, std::size_t countB)
{
    if (countA == 0 || countB == 0)
        return 1.0;
    // log C(a + b, a) through lgamma: exact enough for a threshold, and finite for any count.
    const double a = static_cast<double>(countA), b = static_cast<double>(countB);
    const double logChoose = std::lgamma(a + b + 1.0) - std::lgamma(a + 1.0) - std::lgamma(b + 1.0);
    return std::min(1.0, 2.0 * std::exp(-logChoose));
}

double median(std::span<const double> values)
{
    if (values.empty())
        return kNaN;
    std::vector<double> copy(values.begin(), values.end());
    return medianInPlace(copy);
}

Interval bootstrapMedianInterval(std::span<const double> values, const BootstrapSettings &settings)
{
    requireNoNaN(values, "bootstrap", "A");
    checkBootstrapSettings(settings);
    if (values.empty())
        return Interval{kNaN, kNaN, kNaN, settings.level};
    const std::vector<double> sorted = sortedCopy(values);
    Resampler resampler(settings.seed);
    std::vector<double> draws(settings.resamples);
    for (double &d : draws)
        d = resampler.resampledMedian(sorted);
    return percentileInterval(draws, median(values), settings.level);
}

Interval bootstrapMedianDifferenceInterval(std::span<const double> a, std::span<const double> b,
                                           const BootstrapSettings &settings)
{
    requireNoNaN(a, "bootstrap", "A");
    requireNoNaN(b, "bootstrap", "B");
    checkBootstrapSettings(settings);
    if (a.empty() || b.empty())
        return Interval{kNaN, kNaN, kNaN, settings.level};
    const std::vector<double> sortedA = sortedCopy(a), sortedB = sortedCopy(b);
    Resampler resampler(settings.seed);
    std::vector<double> draws(settings.resamples);
    for (double &d : draws)
    {
        const double ma = resampler.resampledMedian(sortedA);
        d = ma - resampler.resampledMedian(sortedB);
    }
    return percentileInterval(draws, median(a) - median(b), settings.level);
}

double fisherExactTest(unsigned int successesA, unsigned int trialsA, unsigned int successesB, unsigned int trialsB)
{
    if (successesA > trialsA || successesB > trialsB)
        throw Error("Fisher's exact test: " + std::to_string(successesA) + "/" + std::to_string(trialsA) + " and " +
                    std::to_string(successesB) + "/" + std::to_string(trialsB) + ": more successes than trials");
    const unsigned int successes = successesA + successesB, trials = trialsA + trialsB;
    if (trials == 0 || successes == 0 || successes == trials || trialsA == 0 || trialsB == 0)
        return 1.0;
    // Successes in A, given all margins: hypergeometric (r = all successes, n = A's trials, N = all trials).
    const boost::math::hypergeometric_distribution<double> table(successes, trialsA, trials);
    const unsigned int lo = successes > trialsB ? successes - trialsB : 0;
    const unsigned int hi = std::min(successes, trialsA);
    const double observed = boost::math::pdf(table, successesA) * (1.0 + 1e-7);
    double p = 0.0;
    for (unsigned int k = lo; k <= hi; ++k)
        if (const double pk = boost::math::pdf(table, k); pk <= observed)
            p += pk;
    return std::min(1.0, p);
}

Interval clopperPearsonInterval(unsigned int successes, unsigned int trials, double level)
{
    if (successes > trials)
        throw Error("Clopper-Pearson interval: " + std::to_string(successes) + " successes in " +
                    std::to_string(trials) + " trials");
    if (!(level > 0.0 && level < 1.0))
        throw Error("Clopper-Pearson interval: level must be in (0, 1), got " + number(level));
    Interval interval{kNaN, kNaN, kNaN, level};
    if (trials == 0)
        return interval;
    const double k = successes, n = trials, alpha = 1.0 - level;
    interval.estimate = k / n;
    interval.lower =
        successes == 0 ? 0.0 : boost::math::quantile(boost::math::beta_distribution<double>(k, n - k + 1.0), alpha / 2);
    interval.upper = successes == trials ?
                         1.0 :
                         boost::math::quantile(boost::math::beta_distribution<double>(k + 1.0, n - k), 1.0 - alpha / 2);
    return interval;
}

std::string verdictKindWords(VerdictKind kind)
{
    switch (kind)
    {
        case VerdictKind::ABetter:
            return "A better";
        case VerdictKind::BBetter:
            return "B better";
        case VerdictKind::NoPracticalDifference:
            return "no practical difference";
        case VerdictKind::CannotTell:
            break;
    }
    return "cannot tell";
}

Verdict compareMetric(std::span<const double> a, std::span<const double> b, Better better,
                      const VerdictSettings &settings)
{
    requireNoNaN(a, "comparison", "A");
    requireNoNaN(b, "comparison", "B");
    Verdict v;
    v.countA = a.size();
    v.countB = b.size();
    v.valueA = median(a);
    v.valueB = median(b);
    v.intervalA = bootstrapMedianInterval(a, settings.bootstrap);
    v.intervalB = bootstrapMedianInterval(b, settings.bootstrap);
    v.difference = bootstrapMedianDifferenceInterval(a, b, settings.bootstrap);
    if (!a.empty() && !b.empty())
        v.relativeDifference = relativeDifferenceOf(v.valueA, v.valueB);
    if (a.size() < settings.minRuns || b.size() < settings.minRuns)
    {
        v.reason = "too few runs: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) + " (at least " +
                   std::to_string(settings.minRuns) + " each)";
        return v;
    }
    const bool equal = practicallyEqual(v.valueA, v.valueB, settings);
    if (allEqual(a) && allEqual(b))
    {
        v.deterministic = true;
        v.kind = equal ? VerdictKind::NoPracticalDifference : betterSide(v.valueA, v.valueB, better);
        v.reason = "deterministic: every run of A gave " + number(v.valueA) + ", every run of B " + number(v.valueB);
        return v;
    }
    const RankTest test = mannWhitneyU(a, b);
    v.test = test.method;
    v.pValue = test.pValue;
    const std::string pWords = "p = " + number(test.pValue);
    if (equal)
    {
        v.kind = VerdictKind::NoPracticalDifference;
        v.reason = "medians differ by " + percent(v.relativeDifference) + ", under the practical threshold of " +
                   percent(settings.practicalThreshold) + " (" + pWords + ")";
        return v;
    }
    if (const double smallest = smallestRankTestPValue(a.size(), b.size()); smallest >= settings.alpha)
    {
        v.reason = "too few runs: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                   " cannot give p < " + number(settings.alpha) + " (the smallest possible is " + number(smallest) +
                   ")";
        return v;
    }
    if (!(test.pValue < settings.alpha))
    {
        v.reason = "not significant: " + pWords + " >= " + number(settings.alpha);
        return v;
    }
    const bool ranksSayALarger = test.u > static_cast<double>(a.size() * b.size()) / 2.0;
    if (ranksSayALarger != (v.valueA > v.valueB))
    {
        v.reason = "the ranks (" + pWords + ") and the medians disagree on which is larger";
        return v;
    }
    v.kind = betterSide(v.valueA, v.valueB, better);
    v.reason = pWords + " < " + number(settings.alpha);
    return v;
}

Verdict compareSuccessRates(unsigned int successesA, unsigned int trialsA, unsigned int successesB,
                            unsigned int trialsB, const VerdictSettings &settings)
{
    Verdict v;
    v.pValue = fisherExactTest(successesA, trialsA, successesB, trialsB);
    v.test = StatTest::FisherExact;
    v.countA = trialsA;
    v.countB = trialsB;
    v.intervalA = clopperPearsonInterval(successesA, trialsA);
    v.intervalB = clopperPearsonInterval(successesB, trialsB);
    v.valueA = v.intervalA.estimate;
    v.valueB = v.intervalB.estimate;
    if (trialsA > 0 && trialsB > 0)
    {
        v.relativeDifference = relativeDifferenceOf(v.valueA, v.valueB);
        v.difference.estimate = v.valueA - v.valueB;
    }
    if (trialsA < settings.minRuns || trialsB < settings.minRuns)
    {
        v.reason = "too few runs: " + std::to_string(trialsA) + " and " + std::to_string(trialsB) + " (at least " +
                   std::to_string(settings.minRuns) + " each)";
        return v;
    }
    const std::string pWords = "p = " + number(v.pValue);
    if (practicallyEqual(v.valueA, v.valueB, settings))
    {
        v.kind = VerdictKind::NoPracticalDifference;
        v.reason = "success rates differ by " + percent(v.relativeDifference) + ", under the practical threshold of " +
                   percent(settings.practicalThreshold) + " (" + pWords + ")";
        return v;
    }
    if (!(v.pValue < settings.alpha))
    {
        v.reason = "not significant: " + pWords + " >= " + number(settings.alpha);
        return v;
    }
    v.kind = betterSide(v.valueA, v.valueB, Better::Higher);
    v.reason = pWords + " < " + number(settings.alpha);
    return v;
}

std::string describeVerdict(const Verdict &verdict, std::string_view nameA, std::string_view nameB)
{
    std::string text;
    switch (verdict.kind)
    {
        case VerdictKind::ABetter:
            text = std::string(nameA) + " better";
            break;
        case VerdictKind::BBetter:
            text = std::string(nameB) + " better";
            break;
        default:
            text = verdictKindWords(verdict.kind);
    }
    const auto interval = [](const Interval &i)
    {
        return number(i.estimate) + (i.valid() ? " [" + number(i.lower) + ", " + number(i.upper) + "]" : "");
    };
    const bool rates = verdict.test == StatTest::FisherExact;
    text += std::string(": ") + (rates ? "success rate " : "median ") + interval(verdict.intervalA) + " against " +
            interval(verdict.intervalB);
    if (verdict.intervalA.valid() || verdict.intervalB.valid())
        text += " (" + number(100.0 * verdict.intervalA.level) + " % " +
                (rates ? "Clopper-Pearson" : "bootstrap percentile") + " intervals)";
    if (verdict.difference.valid())
        text += ", difference " + interval(verdict.difference);
    if (verdict.test != StatTest::None)
        text += "; " + statTestName(verdict.test) + ", p = " + number(verdict.pValue);
    // The reason names the samples A and B; the report names the planners.
    std::string reason = verdict.reason;
    for (const auto &[from, to] : {std::pair<std::string, std::string_view>{"run of A", nameA},
                                   std::pair<std::string, std::string_view>{"run of B", nameB}})
        if (const auto at = reason.find(from); at != std::string::npos)
            reason.replace(at, from.size(), "run of " + std::string(to));
    return text + "; " + reason;
}

}  // namespace pathlab::core
