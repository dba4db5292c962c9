// The comparison statistics (Statistics.h) against known values. Reference p-values and intervals were computed
// once with SciPy 1.17.1 (Python 3, `pip install scipy`), which follows R here:
//   stats.mannwhitneyu(a, b, alternative='two-sided', method='exact' | 'asymptotic', use_continuity=True)
//   stats.fisher_exact(table, alternative='two-sided').pvalue
//   stats.binomtest(k, n).proportion_ci(0.95, 'exact')            (Clopper-Pearson)
// and are stored below as constants next to the call that produced them.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <boost/math/distributions/binomial.hpp>

#include "pathlab/core/Error.h"
#include "pathlab/core/Statistics.h"

using namespace pathlab::core;

namespace
{

std::vector<double> sinSample(int count, double frequency, double offset)
{
    std::vector<double> v;
    for (int i = 1; i <= count; ++i)
        v.push_back(10.0 * std::sin(frequency * i) + offset);
    return v;
}

std::vector<double> spread(int count, double from, double step)
{
    std::vector<double> v;
    for (int i = 0; i < count; ++i)
        v.push_back(from + step * i);
    return v;
}

}  // namespace

// Hollander & Wolfe's example in R's ?wilcox.test: x = permeability at delivery, y = at 12-26 weeks.
// wilcox.test(x, y, alternative = "greater") gives W = 35, p = 0.1272; two-sided doubles it.
TEST(MannWhitneyU, TextbookExampleExact)
{
    const std::vector<double> x{0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46};
    const std::vector<double> y{1.15, 0.88, 0.90, 0.74, 1.21};
    const RankTest t = mannWhitneyU(x, y);
    EXPECT_EQ(t.method, StatTest::MannWhitneyExact);
    EXPECT_FALSE(t.ties);
    EXPECT_DOUBLE_EQ(t.u, 35.0);
    EXPECT_NEAR(t.pValue, 0.2544122544122544, 1e-12);  // scipy method='exact'
    const RankTest swapped = mannWhitneyU(y, x);
    EXPECT_DOUBLE_EQ(swapped.u, 50.0 - 35.0);
    EXPECT_NEAR(swapped.pValue, t.pValue, 1e-12);
}

TEST(MannWhitneyU, ExactForMidSizedSamplesWithoutTies)
{
    // a3 = 10 sin(i), i = 1..20; b3 = 10 sin(1.7 i) + 3, i = 1..25 (closest pair 0.011 apart: no ties).
    const RankTest t = mannWhitneyU(sinSample(20, 1.0, 0.0), sinSample(25, 1.7, 3.0));
    EXPECT_EQ(t.method, StatTest::MannWhitneyExact);
    EXPECT_DOUBLE_EQ(t.u, 195.0);
    EXPECT_NEAR(t.pValue, 0.21550636225856742, 1e-10);  // scipy method='exact'
}

TEST(MannWhitneyU, TiesUseTheNormalApproximationWithTieAndContinuityCorrection)
{
    const std::vector<double> a{1, 2, 2, 3, 3, 3, 4};
    const std::vector<double> b{2, 3, 4, 4, 5, 5, 6, 7};
    const RankTest t = mannWhitneyU(a, b);
    EXPECT_EQ(t.method, StatTest::MannWhitneyNormal);
    EXPECT_TRUE(t.ties);
    EXPECT_DOUBLE_EQ(t.u, 8.5);
    EXPECT_NEAR(t.pValue, 0.025279736885893914, 1e-12);  // scipy method='asymptotic'

    const std::vector<double> ones{1, 1, 1, 1, 1}, almost{1, 1, 1, 1, 2};
    const RankTest nearlyAllTied = mannWhitneyU(ones, almost);
    EXPECT_DOUBLE_EQ(nearlyAllTied.u, 10.0);
    EXPECT_NEAR(nearlyAllTied.pValue, 0.4237107971667934, 1e-12);  // scipy method='asymptotic'
}

TEST(MannWhitneyU, LargeSamplesUseTheNormalApproximation)
{
    // a = 10 sin(i), i = 1..60; b = 10 sin(1.7 i) + 1, i = 1..55: 50 or more values, so no exact distribution.
    const std::vector<double> a = sinSample(60, 1.0, 0.0), b = sinSample(55, 1.7, 1.0);
    const RankTest t = mannWhitneyU(a, b);
    EXPECT_EQ(t.method, StatTest::MannWhitneyNormal);
    EXPECT_FALSE(t.ties);
    EXPECT_DOUBLE_EQ(t.u, 1510.0);
    EXPECT_NEAR(t.pValue, 0.4347730566975403, 1e-12);  // scipy method='asymptotic'

    // The same rounded to integers: many ties.
    std::vector<double> ra, rb;
    for (double v : a)
        ra.push_back(std::round(v));
    for (double v : b)
        rb.push_back(std::round(v));
    const RankTest tied = mannWhitneyU(ra, rb);
    EXPECT_TRUE(tied.ties);
    EXPECT_DOUBLE_EQ(tied.u, 1519.5);
    EXPECT_NEAR(tied.pValue, 0.4659336231998813, 1e-12);  // scipy method='asymptotic' on the rounded samples
}

TEST(MannWhitneyU, OneValueAllEqualAndEmptySamples)
{
    const std::vector<double> one{1.0}, two{2.0}, three{3.0}, five{1.0, 2.0, 4.0, 5.0, 6.0};
    EXPECT_DOUBLE_EQ(mannWhitneyU(one, two).u, 0.0);
    EXPECT_DOUBLE_EQ(mannWhitneyU(one, two).pValue, 1.0);  // scipy exact: 1.0
    EXPECT_DOUBLE_EQ(mannWhitneyU(three, five).u, 2.0);
    EXPECT_DOUBLE_EQ(mannWhitneyU(three, five).pValue, 1.0);  // scipy exact: 1.0

    const std::vector<double> low{1, 2, 3, 4}, high{5, 6, 7, 8};
    EXPECT_NEAR(mannWhitneyU(low, high).pValue, 0.02857142857142857, 1e-15);  // 2 / C(8, 4); scipy exact

    const std::vector<double> same{2, 2, 2};
    const RankTest allEqual = mannWhitneyU(same, same);
    EXPECT_DOUBLE_EQ(allEqual.u, 4.5);
    EXPECT_DOUBLE_EQ(allEqual.pValue, 1.0);  // scipy asymptotic: 1.0 (R: NaN, zero variance)

    const std::vector<double> none;
    const RankTest empty = mannWhitneyU(none, five);
    EXPECT_EQ(empty.method, StatTest::None);
    EXPECT_TRUE(std::isnan(empty.pValue));
    EXPECT_EQ(empty.countB, 5u);
}

TEST(MannWhitneyU, RefusesNaN)
{
    const std::vector<double> a{1.0, std::nan("")}, b{2.0};
    try
    {
        mannWhitneyU(a, b);
        FAIL() << "NaN accepted";
    }
    catch (const Error &e)
    {
        EXPECT_NE(std::string(e.what()).find("sample A holds NaN at position 1"), std::string::npos) << e.what();
    }
}

TEST(MannWhitneyU, SmallestPossiblePValue)
{
    EXPECT_NEAR(smallestRankTestPValue(3, 3), 0.1, 1e-12);         // 2 / C(6, 3)
    EXPECT_NEAR(smallestRankTestPValue(4, 4), 2.0 / 70.0, 1e-12);  // 2 / C(8, 4)
    EXPECT_DOUBLE_EQ(smallestRankTestPValue(1, 1), 1.0);
    EXPECT_DOUBLE_EQ(smallestRankTestPValue(0, 10), 1.0);
    EXPECT_LT(smallestRankTestPValue(1000, 1000), 1e-300);
}

TEST(Median, OddEvenEmpty)
{
    const std::vector<double> odd{3, 1, 2}, even{4, 1, 3, 2}, none;
    EXPECT_DOUBLE_EQ(median(odd), 2.0);
    EXPECT_DOUBLE_EQ(median(even), 2.5);
    EXPECT_TRUE(std::isnan(median(none)));
}

// For an odd sample of n distinct values the bootstrap median is an order statistic, and P(median* <= x_(k)) =
// P(Binomial(n, k/n) >= (n+1)/2) exactly (Efron & Tibshirani, An Introduction to the Bootstrap, 1993, ch. 7). The
// percentile interval is then the order statistics where that distribution crosses 2.5 % and 97.5 %, which 10000
// resamples find unless a crossing is within Monte Carlo noise (checked: more than 4 standard errors away).
TEST(Bootstrap, MedianIntervalMatchesTheExactBootstrapDistribution)
{
    const std::vector<double> sample{4.1, 0.2, 7.7, 3.3, 9.0, 1.5, 5.6, 2.8, 6.4, 8.1, 0.9};
    std::vector<double> sorted = sample;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t n = sample.size();
    const BootstrapSettings settings;  // 10000 resamples, 95 %
    const double se = std::sqrt(0.025 * 0.975 / settings.resamples);
    std::size_t lowerIndex = n, upperIndex = n;
    for (std::size_t k = 1; k <= n; ++k)
    {
        const boost::math::binomial_distribution<double> draws(static_cast<double>(n), static_cast<double>(k) / n);
        const double cdf = k == n ? 1.0 : boost::math::cdf(boost::math::complement(draws, (n + 1) / 2 - 1.0));
        ASSERT_GT(std::fabs(cdf - 0.025), 4 * se) << "a crossing within Monte Carlo noise: choose another n";
        ASSERT_GT(std::fabs(cdf - 0.975), 4 * se);
        if (lowerIndex == n && cdf > 0.025)
            lowerIndex = k - 1;
        if (upperIndex == n && cdf > 0.975)
            upperIndex = k - 1;
    }
    EXPECT_EQ(lowerIndex, 2u);  // x_(3) and x_(9), 1-based, for n = 11
    EXPECT_EQ(upperIndex, 8u);
    const Interval interval = bootstrapMedianInterval(sample, settings);
    EXPECT_DOUBLE_EQ(interval.estimate, 4.1);
    EXPECT_DOUBLE_EQ(interval.lower, sorted[lowerIndex]);
    EXPECT_DOUBLE_EQ(interval.upper, sorted[upperIndex]);
    EXPECT_DOUBLE_EQ(interval.level, 0.95);
}

TEST(Bootstrap, FixedSeedReproducesAndAnotherSeedMayDiffer)
{
    const std::vector<double> sample = sinSample(30, 1.0, 0.0);
    const Interval first = bootstrapMedianInterval(sample);
    const Interval again = bootstrapMedianInterval(sample);
    EXPECT_EQ(first.lower, again.lower);
    EXPECT_EQ(first.upper, again.upper);
    BootstrapSettings fewer;
    fewer.resamples = 200;
    fewer.seed = 99;
    const Interval other = bootstrapMedianInterval(sample, fewer);
    EXPECT_TRUE(other.valid());
    EXPECT_LE(other.lower, other.estimate);
    EXPECT_GE(other.upper, other.estimate);
}

TEST(Bootstrap, ConstantOneValueAndEmptySamples)
{
    const std::vector<double> constant(8, 1.25), one{3.5}, none;
    const Interval c = bootstrapMedianInterval(constant);
    EXPECT_DOUBLE_EQ(c.lower, 1.25);
    EXPECT_DOUBLE_EQ(c.upper, 1.25);
    const Interval o = bootstrapMedianInterval(one);
    EXPECT_DOUBLE_EQ(o.estimate, 3.5);
    EXPECT_DOUBLE_EQ(o.lower, 3.5);
    EXPECT_DOUBLE_EQ(o.upper, 3.5);
    EXPECT_FALSE(bootstrapMedianInterval(none).valid());
    EXPECT_FALSE(bootstrapMedianDifferenceInterval(none, one).valid());
}

TEST(Bootstrap, DifferenceOfMedians)
{
    const std::vector<double> five(6, 5.0), three(4, 3.0);
    const Interval d = bootstrapMedianDifferenceInterval(five, three);
    EXPECT_DOUBLE_EQ(d.estimate, 2.0);
    EXPECT_DOUBLE_EQ(d.lower, 2.0);
    EXPECT_DOUBLE_EQ(d.upper, 2.0);

    const std::vector<double> a = sinSample(25, 1.0, 0.0);
    std::vector<double> shifted;
    for (double v : a)
        shifted.push_back(v + 10.0);
    const Interval s = bootstrapMedianDifferenceInterval(a, shifted);
    EXPECT_NEAR(s.estimate, -10.0, 1e-12);
    EXPECT_LT(s.lower, -10.0);
    EXPECT_GT(s.upper, -10.0);
    EXPECT_LT(s.upper, 0.0) << "a shift of 10 against a spread of 20 is resolved with 25 values each";
}

TEST(Bootstrap, RefusesBadSettings)
{
    const std::vector<double> sample{1, 2, 3};
    BootstrapSettings level;
    level.level = 1.0;
    EXPECT_THROW(bootstrapMedianInterval(sample, level), Error);
    BootstrapSettings none;
    none.resamples = 0;
    EXPECT_THROW(bootstrapMedianInterval(sample, none), Error);
}

TEST(FisherExactTest, KnownTables)
{
    // Fisher's lady tasting tea (R's ?fisher.test: TeaTasting, two-sided p = 0.4857).
    EXPECT_NEAR(fisherExactTest(3, 4, 1, 4), 0.48571428571428565, 1e-12);
    // SciPy's documentation example, [[1, 9], [11, 3]].
    EXPECT_NEAR(fisherExactTest(1, 10, 11, 14), 0.0027594561852200836, 1e-12);
    EXPECT_NEAR(fisherExactTest(20, 20, 12, 20), 0.003276003276003276, 1e-12);  // [[20, 0], [12, 8]]
    EXPECT_NEAR(fisherExactTest(5, 5, 0, 5), 0.007936507936507938, 1e-12);      // [[5, 0], [0, 5]]
    EXPECT_NEAR(fisherExactTest(7, 20, 15, 20), 0.02484172037782329, 1e-12);    // [[7, 13], [15, 5]]
    EXPECT_DOUBLE_EQ(fisherExactTest(0, 5, 0, 5), 1.0);                         // [[0, 5], [0, 5]]
    EXPECT_DOUBLE_EQ(fisherExactTest(20, 20, 20, 20), 1.0);
    EXPECT_DOUBLE_EQ(fisherExactTest(0, 0, 3, 5), 1.0);
    EXPECT_THROW(fisherExactTest(6, 5, 0, 5), Error);
}

TEST(ClopperPearson, KnownIntervals)
{
    struct Case
    {
        unsigned int k, n;
        double lower, upper;  // scipy binomtest(k, n).proportion_ci(0.95, 'exact')
    };
    for (const Case &c :
         {Case{7, 20, 0.1539092047845412, 0.5921885345328283}, Case{0, 10, 0.0, 0.30849710781876294},
          Case{10, 10, 0.6915028921812371, 1.0}, Case{1, 1, 0.025000000000000022, 1.0}, Case{0, 1, 0.0, 0.975},
          Case{19, 20, 0.7512672372279723, 0.998734910502044}, Case{50, 100, 0.39832112950330095, 0.6016788704966991}})
    {
        const Interval i = clopperPearsonInterval(c.k, c.n);
        EXPECT_NEAR(i.lower, c.lower, 1e-12) << c.k << "/" << c.n;
        EXPECT_NEAR(i.upper, c.upper, 1e-12) << c.k << "/" << c.n;
        EXPECT_DOUBLE_EQ(i.estimate, static_cast<double>(c.k) / c.n);
    }
    EXPECT_FALSE(clopperPearsonInterval(0, 0).valid());
    EXPECT_THROW(clopperPearsonInterval(3, 2), Error);
    EXPECT_THROW(clopperPearsonInterval(1, 2, 0.0), Error);
}

TEST(Verdict, DeterministicPlannersAreComparedWithoutATest)
{
    const std::vector<double> astar(5, 1.47), other(5, 0.95);
    const Verdict v = compareMetric(astar, other, Better::Lower);
    EXPECT_EQ(v.kind, VerdictKind::BBetter);
    EXPECT_TRUE(v.deterministic);
    EXPECT_EQ(v.test, StatTest::None);
    EXPECT_TRUE(std::isnan(v.pValue));
    EXPECT_DOUBLE_EQ(v.difference.estimate, 0.52);
    EXPECT_NE(v.reason.find("deterministic"), std::string::npos);
    const std::string words = describeVerdict(v, "AStar", "Bezier");
    EXPECT_NE(words.find("Bezier better"), std::string::npos) << words;
    EXPECT_NE(words.find("every run of AStar gave 1.47"), std::string::npos) << words;

    const std::vector<double> close(5, 1.475);
    const Verdict same = compareMetric(astar, close, Better::Lower);
    EXPECT_EQ(same.kind, VerdictKind::NoPracticalDifference);
    EXPECT_TRUE(same.deterministic);
}

TEST(Verdict, RoundingNoiseIsNoPracticalDifferenceWithANoiseFloor)
{
    // The straight-line scene: smoothness 1.6e-10 against 3.7e-10 in every run.
    const std::vector<double> bezier(20, 1.6e-10), astar(20, 3.7e-10);
    EXPECT_EQ(compareMetric(bezier, astar, Better::Lower).kind, VerdictKind::ABetter)
        << "without a noise floor the values differ by 57 %";
    VerdictSettings settings;
    settings.noiseFloor = 1e-9;
    const Verdict v = compareMetric(bezier, astar, Better::Lower, settings);
    EXPECT_EQ(v.kind, VerdictKind::NoPracticalDifference);
}

TEST(Verdict, SmallRelativeDifferenceIsNoPracticalDifferenceWhateverThePValue)
{
    // "1.02 s vs 1.02 s": two samples 0.2 % apart, so tight that the rank test separates them completely.
    const std::vector<double> a = spread(20, 1.0190, 0.00001), b = spread(20, 1.0210, 0.00001);
    const Verdict v = compareMetric(a, b, Better::Lower);
    EXPECT_EQ(v.kind, VerdictKind::NoPracticalDifference);
    EXPECT_LT(v.pValue, 1e-6) << "significant, yet not a practical difference";
    EXPECT_EQ(v.test, StatTest::MannWhitneyExact);
    EXPECT_LT(v.relativeDifference, 0.01);
}

TEST(Verdict, SignificantDifferenceNamesTheBetterSample)
{
    const std::vector<double> fast = spread(20, 0.30, 0.005), slow = spread(20, 1.00, 0.01);
    const Verdict v = compareMetric(fast, slow, Better::Lower);
    EXPECT_EQ(v.kind, VerdictKind::ABetter);
    EXPECT_FALSE(v.deterministic);
    EXPECT_LT(v.pValue, 1e-10);
    EXPECT_LT(v.difference.upper, 0.0);
    EXPECT_TRUE(v.intervalA.valid());
    const Verdict higher = compareMetric(fast, slow, Better::Higher);
    EXPECT_EQ(higher.kind, VerdictKind::BBetter) << "clearance: higher is better";
    const std::string words = describeVerdict(v, "Bezier", "RRTConnect");
    EXPECT_NE(words.find("Bezier better"), std::string::npos) << words;
    EXPECT_NE(words.find("Mann-Whitney U (exact), p = "), std::string::npos) << words;
    EXPECT_NE(words.find("95 % bootstrap percentile intervals"), std::string::npos) << words;
}

TEST(Verdict, NotSignificantOrTooFewRunsCannotTell)
{
    // Interleaved samples whose medians differ by 10 %.
    const std::vector<double> a{1.0, 1.3, 0.7, 1.6, 0.9, 1.2}, b{1.1, 1.4, 0.8, 1.7, 1.0, 1.5};
    const Verdict v = compareMetric(a, b, Better::Lower);
    EXPECT_EQ(v.kind, VerdictKind::CannotTell);
    EXPECT_GT(v.pValue, 0.05);
    EXPECT_NE(v.reason.find("not significant"), std::string::npos) << v.reason;

    const std::vector<double> one{1.0}, other{2.0};
    const Verdict single = compareMetric(one, other, Better::Lower);
    EXPECT_EQ(single.kind, VerdictKind::CannotTell) << "one run shows neither a difference nor determinism";
    EXPECT_FALSE(single.deterministic);
    EXPECT_NE(single.reason.find("too few runs"), std::string::npos);

    const std::vector<double> low{1.0, 1.1, 1.2}, high{5.0, 5.1, 5.2};
    const Verdict three = compareMetric(low, high, Better::Lower);
    EXPECT_EQ(three.kind, VerdictKind::CannotTell) << "3 and 3 runs cannot give p < 0.05";
    EXPECT_NE(three.reason.find("smallest possible is 0.1"), std::string::npos) << three.reason;

    const std::vector<double> none;
    EXPECT_EQ(compareMetric(none, high, Better::Lower).kind, VerdictKind::CannotTell);
    EXPECT_THROW(compareMetric(std::vector<double>{std::nan("")}, high, Better::Lower), Error);
}

TEST(Verdict, RanksAndMediansThatDisagreeCannotTell)
{
    // A: 36 values near 2 and 24 near 20; B: 24 near 0 and 36 near 3. A's median (about 2) is below B's (about 3),
    // yet A beats B in 64 % of the pairs (p about 0.01).
    std::vector<double> a = spread(36, 2.0, 0.001), b = spread(24, 0.0, 0.001);
    for (double v : spread(24, 20.0, 0.001))
        a.push_back(v);
    for (double v : spread(36, 3.0, 0.001))
        b.push_back(v);
    const Verdict v = compareMetric(a, b, Better::Lower);
    EXPECT_LT(v.pValue, 0.05);
    EXPECT_LT(v.valueA, v.valueB);
    EXPECT_EQ(v.kind, VerdictKind::CannotTell);
    EXPECT_NE(v.reason.find("disagree"), std::string::npos) << v.reason;
}

TEST(Verdict, SuccessRates)
{
    const Verdict all = compareSuccessRates(20, 20, 20, 20);
    EXPECT_EQ(all.kind, VerdictKind::NoPracticalDifference);
    EXPECT_DOUBLE_EQ(all.pValue, 1.0);

    const Verdict better = compareSuccessRates(20, 20, 12, 20);
    EXPECT_EQ(better.kind, VerdictKind::ABetter);
    EXPECT_NEAR(better.pValue, 0.003276003276003276, 1e-12);
    EXPECT_NEAR(better.intervalB.lower, 0.36052, 1e-4);  // Clopper-Pearson of 12/20: [0.3605, 0.8088]
    EXPECT_EQ(better.test, StatTest::FisherExact);
    const std::string words = describeVerdict(better, "AStar", "RRTConnect");
    EXPECT_NE(words.find("AStar better: success rate 1 [0.8316, 1] against 0.6 [0.3605, 0.8088]"), std::string::npos)
        << words;

    EXPECT_EQ(compareSuccessRates(19, 20, 20, 20).kind, VerdictKind::CannotTell);
    EXPECT_EQ(compareSuccessRates(12, 20, 20, 20).kind, VerdictKind::BBetter);
    EXPECT_EQ(compareSuccessRates(0, 0, 5, 5).kind, VerdictKind::CannotTell);
    EXPECT_EQ(compareSuccessRates(0, 5, 0, 5).kind, VerdictKind::NoPracticalDifference);
}
