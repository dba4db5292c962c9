// Known answers for the Bézier geometry (paper, section 2.1, Eq. 2–10; Tables 1–3).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "pathlab/planners/BezierCurve.h"

using pathlab::planners::bernstein;
using pathlab::planners::bernsteinBasis;
using pathlab::planners::BezierCurve;
using pathlab::planners::binomial;
using pathlab::planners::BSpline;
using pathlab::planners::PiecewiseBezier;

namespace
{

Eigen::VectorXd v3(double x, double y, double z)
{
    return Eigen::Vector3d(x, y, z);
}

void expectNear(const Eigen::VectorXd &actual, const Eigen::VectorXd &expected, double tolerance)
{
    ASSERT_EQ(actual.size(), expected.size());
    for (Eigen::Index i = 0; i < actual.size(); ++i)
        EXPECT_NEAR(actual[i], expected[i], tolerance) << "coordinate " << i;
}

BezierCurve randomCurve(std::mt19937 &gen, unsigned int degree, unsigned int dimension)
{
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    std::vector<Eigen::VectorXd> points;
    for (unsigned int i = 0; i <= degree; ++i)
    {
        Eigen::VectorXd p(dimension);
        for (unsigned int k = 0; k < dimension; ++k)
            p[k] = u(gen);
        points.push_back(p);
    }
    return BezierCurve(points);
}

// Table 1, case 1: cubic (n = 3), mm.
BezierCurve paperCase1()
{
    return BezierCurve(std::vector<Eigen::VectorXd>{v3(262.5, 80, 130), v3(302.5, 180, 180), v3(162.5, 230, 130),
                                                    v3(362.5, 280, 280)});
}
// Table 2, case 2: quartic (n = 4), mm.
BezierCurve paperCase2()
{
    return BezierCurve(std::vector<Eigen::VectorXd>{v3(180, 80, 130), v3(180, 230, 330), v3(330, 280, 230),
                                                    v3(330, 330, 430), v3(180, 380, 430)});
}
// Table 3, case 3: quintic (n = 5), mm.
BezierCurve paperCase3()
{
    return BezierCurve(std::vector<Eigen::VectorXd>{v3(330, 80, 110), v3(80, 130, 230), v3(230, 230, 330),
                                                    v3(330, 280, 380), v3(130, 330, 280), v3(230, 380, 255)});
}

}  // namespace

TEST(BezierBasis, BinomialCoefficientsAreExact)
{
    EXPECT_EQ(binomial(0, 0), 1.0);
    EXPECT_EQ(binomial(5, 2), 10.0);
    EXPECT_EQ(binomial(10, 5), 252.0);
    EXPECT_EQ(binomial(4, 5), 0.0);
    EXPECT_EQ(binomial(56, 28), 7648690600760440.0);  // largest central coefficient below 2^53
}

TEST(BezierBasis, BernsteinSumsToOneAndIsNonNegative)
{
    for (unsigned int n = 0; n <= 24; ++n)
        for (int k = 0; k <= 100; ++k)
        {
            const double lambda = k / 100.0;
            const Eigen::VectorXd b = bernsteinBasis(n, lambda);
            EXPECT_NEAR(b.sum(), 1.0, 1e-14) << "n=" << n << " lambda=" << lambda;
            double direct = 0.0;
            for (unsigned int i = 0; i <= n; ++i)
            {
                EXPECT_GE(b[i], 0.0);
                EXPECT_NEAR(b[i], bernstein(i, n, lambda), 1e-13);
                direct += bernstein(i, n, lambda);
            }
            EXPECT_NEAR(direct, 1.0, 1e-12);
        }
}

TEST(BezierBasis, QuadraticBasisMatchesEquations5To10)
{
    const Eigen::Matrix3d m = (Eigen::Matrix3d() << 1, -2, 1, -2, 2, 0, 1, 0, 0).finished();  // Eq. 10
    const BezierCurve c(
        std::vector<Eigen::VectorXd>{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 1)});
    for (int k = 0; k <= 10; ++k)
    {
        const double l = k / 10.0;
        EXPECT_NEAR(bernstein(0, 2, l), (1 - l) * (1 - l), 1e-15);  // Eq. 5
        EXPECT_NEAR(bernstein(1, 2, l), 2 * l * (1 - l), 1e-15);    // Eq. 6
        EXPECT_NEAR(bernstein(2, 2, l), l * l, 1e-15);              // Eq. 7
        Eigen::Matrix<double, 3, 2> p;
        p << 0, 0, 1, 2, 3, 1;
        const Eigen::RowVector3d powers(l * l, l, 1.0);
        const Eigen::RowVector2d matrixForm = powers * m * p;
        expectNear(c.evaluate(l), matrixForm.transpose(), 1e-14);  // Eq. 8 = Eq. 10
    }
}

TEST(BezierCurveTest, InterpolatesEndPointsAndIsTangentToEndLegs)
{
    std::mt19937 gen(11);
    for (unsigned int n = 1; n <= 9; ++n)
    {
        const BezierCurve c = randomCurve(gen, n, 3);
        expectNear(c.evaluate(0.0), c.controlPoint(0), 1e-12);
        expectNear(c.evaluate(1.0), c.controlPoint(n), 1e-12);
        // P'(0) = n (P1 − P0) and P'(1) = n (Pn − Pn−1): along the first and last legs, same direction.
        const Eigen::VectorXd firstLeg = c.controlPoint(1) - c.controlPoint(0);
        const Eigen::VectorXd lastLeg = c.controlPoint(n) - c.controlPoint(n - 1);
        expectNear(c.derivative(0.0), n * firstLeg, 1e-10);
        expectNear(c.derivative(1.0), n * lastLeg, 1e-10);
        EXPECT_NEAR(c.derivative(0.0).normalized().dot(firstLeg.normalized()), 1.0, 1e-12);
        EXPECT_NEAR(c.derivative(1.0).normalized().dot(lastLeg.normalized()), 1.0, 1e-12);
    }
}

TEST(BezierCurveTest, DeCasteljauAgreesWithBernsteinSum)
{
    std::mt19937 gen(3);
    for (unsigned int n = 0; n <= 15; ++n)
    {
        const BezierCurve c = randomCurve(gen, n, 4);
        for (int k = 0; k <= 20; ++k)
            expectNear(c.evaluate(k / 20.0), c.evaluateBernstein(k / 20.0), 1e-10);
    }
}

TEST(BezierCurveTest, DerivativesMatchFiniteDifferences)
{
    std::mt19937 gen(5);
    for (unsigned int n = 1; n <= 7; ++n)
    {
        const BezierCurve c = randomCurve(gen, n, 3);
        for (double l : {0.1, 0.37, 0.5, 0.83})
        {
            const double h = 1e-4;
            // Central differences: O(h²) error, on values of size ~10 → tolerances below.
            const Eigen::VectorXd fd1 = (c.evaluate(l + h) - c.evaluate(l - h)) / (2 * h);
            const Eigen::VectorXd fd2 = (c.evaluate(l + h) - 2 * c.evaluate(l) + c.evaluate(l - h)) / (h * h);
            const Eigen::VectorXd fd3 =
                (c.derivative(l + h, 2) - c.derivative(l - h, 2)) / (2 * h);  // from the exact 2nd derivative
            expectNear(c.derivative(l, 1), fd1, 1e-5 * (1 + fd1.norm()));
            expectNear(c.derivative(l, 2), fd2, 1e-2 * (1 + fd2.norm()));
            expectNear(c.derivative(l, 3), fd3, 1e-5 * (1 + fd3.norm()));
        }
        expectNear(c.derivative(0.3, n + 1), Eigen::VectorXd::Zero(3), 0.0);
        EXPECT_EQ(c.hodograph(1).degree(), n - 1);
    }
}

TEST(BezierCurveTest, SplitAndSubCurveTraceTheSameCurve)
{
    std::mt19937 gen(7);
    const BezierCurve c = randomCurve(gen, 5, 2);
    const auto [left, right] = c.split(0.3);
    for (int k = 0; k <= 10; ++k)
    {
        const double t = k / 10.0;
        expectNear(left.evaluate(t), c.evaluate(0.3 * t), 1e-12);
        expectNear(right.evaluate(t), c.evaluate(0.3 + 0.7 * t), 1e-12);
        expectNear(c.subCurve(0.2, 0.6).evaluate(t), c.evaluate(0.2 + 0.4 * t), 1e-12);
    }
}

TEST(BezierCurveTest, DegreeElevationKeepsTheShape)
{
    std::mt19937 gen(9);
    const BezierCurve c = randomCurve(gen, 3, 3);
    const BezierCurve e = c.elevated(4);
    EXPECT_EQ(e.degree(), 7u);
    for (int k = 0; k <= 20; ++k)
        expectNear(e.evaluate(k / 20.0), c.evaluate(k / 20.0), 1e-12);
}

TEST(BezierCurveTest, ArcLengthCurvatureAndPartitions)
{
    // A straight cubic with uneven control points: non-uniform speed, length still |P3 − P0|.
    const BezierCurve line(std::vector<Eigen::VectorXd>{Eigen::Vector2d(0, 0), Eigen::Vector2d(0.1, 0),
                                                        Eigen::Vector2d(2.5, 0), Eigen::Vector2d(3, 0)});
    EXPECT_NEAR(line.arcLength(), 3.0, 1e-12);
    EXPECT_NEAR(line.curvature(0.4), 0.0, 1e-12);

    // The parabola y = x² as a quadratic: P0 (−1, 1), P1 (0, −1), P2 (1, 1) gives x = 2λ − 1, y = x².
    // Curvature at the vertex is 2; arc length from x = −1 to 1 is √5 + asinh(2)/2.
    const BezierCurve parabola(
        std::vector<Eigen::VectorXd>{Eigen::Vector2d(-1, 1), Eigen::Vector2d(0, -1), Eigen::Vector2d(1, 1)});
    EXPECT_NEAR(parabola.curvature(0.5), 2.0, 1e-12);
    EXPECT_NEAR(parabola.arcLength(), std::sqrt(5.0) + 0.5 * std::asinh(2.0), 1e-11);
    EXPECT_NEAR(parabola.parameterAtArcLength(0.5 * parabola.arcLength()), 0.5, 1e-10);

    const BezierCurve c = paperCase3();
    const std::vector<double> byLength = c.arcLengthParameters(11);
    ASSERT_EQ(byLength.size(), 11u);
    const double total = c.arcLength();
    for (std::size_t k = 1; k < byLength.size(); ++k)
        EXPECT_NEAR(c.arcLength(byLength[k - 1], byLength[k]), total / 10.0, 1e-8 * total);

    const std::vector<double> uniform = BezierCurve::uniformParameters(5);
    EXPECT_EQ(uniform, (std::vector<double>{0.0, 0.25, 0.5, 0.75, 1.0}));

    const double chord = 5.0;  // mm
    const std::vector<double> byChord = c.chordParameters(chord);
    EXPECT_EQ(byChord.front(), 0.0);
    EXPECT_EQ(byChord.back(), 1.0);
    for (std::size_t k = 1; k < byChord.size(); ++k)
    {
        ASSERT_GT(byChord[k], byChord[k - 1]);
        EXPECT_LE((c.evaluate(byChord[k]) - c.evaluate(byChord[k - 1])).norm(), chord + 1e-9);
    }
    EXPECT_LE(static_cast<double>(byChord.size()), 2.0 * total / chord + 10.0);  // not wastefully dense
}

// The paper's three cases at λ = 0, 0.25, 0.5, 0.75, 1, worked out by hand from Eq. 2 with the Bernstein
// weights of Eq. 3: cubic (1−λ)³, 3λ(1−λ)², 3λ²(1−λ), λ³; quartic and quintic likewise.
TEST(BezierPaperCases, Case1CubicMatchesHandComputedValues)
{
    const BezierCurve c = paperCase1();
    // λ = 0 and 1: the end control points (START, Goal).
    expectNear(c.evaluate(0.0), v3(262.5, 80, 130), 1e-12);
    expectNear(c.evaluate(1.0), v3(362.5, 280, 280), 1e-12);
    // λ = 0.25: weights (27, 27, 9, 1)/64.
    //   x = (27·262.5 + 27·302.5 + 9·162.5 + 362.5)/64 = (7087.5 + 8167.5 + 1462.5 + 362.5)/64 = 17080/64 = 266.875
    //   y = (27·80 + 27·180 + 9·230 + 280)/64 = (2160 + 4860 + 2070 + 280)/64 = 9370/64 = 146.40625
    //   z = (27·130 + 27·180 + 9·130 + 280)/64 = (3510 + 4860 + 1170 + 280)/64 = 9820/64 = 153.4375
    expectNear(c.evaluate(0.25), v3(266.875, 146.40625, 153.4375), 1e-12);
    // λ = 0.5: P = (P0 + 3P1 + 3P2 + P3)/8.
    //   x = (262.5 + 907.5 + 487.5 + 362.5)/8 = 2020/8 = 252.5
    //   y = (80 + 540 + 690 + 280)/8 = 1590/8 = 198.75
    //   z = (130 + 540 + 390 + 280)/8 = 1340/8 = 167.5
    expectNear(c.evaluate(0.5), v3(252.5, 198.75, 167.5), 1e-12);
    // λ = 0.75: weights (1, 9, 27, 27)/64.
    //   x = (262.5 + 2722.5 + 4387.5 + 9787.5)/64 = 17160/64 = 268.125
    //   y = (80 + 1620 + 6210 + 7560)/64 = 15470/64 = 241.71875
    //   z = (130 + 1620 + 3510 + 7560)/64 = 12820/64 = 200.3125
    expectNear(c.evaluate(0.75), v3(268.125, 241.71875, 200.3125), 1e-12);
    for (double l : {0.0, 0.25, 0.5, 0.75, 1.0})
        expectNear(c.evaluateBernstein(l), c.evaluate(l), 1e-12);
}

TEST(BezierPaperCases, Case2QuarticMatchesHandComputedValues)
{
    const BezierCurve c = paperCase2();
    expectNear(c.evaluate(0.0), v3(180, 80, 130), 1e-12);
    expectNear(c.evaluate(1.0), v3(180, 380, 430), 1e-12);
    // λ = 0.25: weights (81, 108, 54, 12, 1)/256.
    //   x = (81·180 + 108·180 + 54·330 + 12·330 + 180)/256 = (14580 + 19440 + 17820 + 3960 + 180)/256
    //     = 55980/256 = 218.671875
    //   y = (81·80 + 108·230 + 54·280 + 12·330 + 380)/256 = (6480 + 24840 + 15120 + 3960 + 380)/256
    //     = 50780/256 = 198.359375
    //   z = (81·130 + 108·330 + 54·230 + 12·430 + 430)/256 = (10530 + 35640 + 12420 + 5160 + 430)/256
    //     = 64180/256 = 250.703125
    expectNear(c.evaluate(0.25), v3(218.671875, 198.359375, 250.703125), 1e-12);
    // λ = 0.5: weights (1, 4, 6, 4, 1)/16.
    //   x = (180 + 720 + 1980 + 1320 + 180)/16 = 4380/16 = 273.75
    //   y = (80 + 920 + 1680 + 1320 + 380)/16 = 4380/16 = 273.75
    //   z = (130 + 1320 + 1380 + 1720 + 430)/16 = 4980/16 = 311.25
    expectNear(c.evaluate(0.5), v3(273.75, 273.75, 311.25), 1e-12);
    // λ = 0.75: weights (1, 12, 54, 108, 81)/256.
    //   x = (180 + 2160 + 17820 + 35640 + 14580)/256 = 70380/256 = 274.921875
    //   y = (80 + 2760 + 15120 + 35640 + 30780)/256 = 84380/256 = 329.609375
    //   z = (130 + 3960 + 12420 + 46440 + 34830)/256 = 97780/256 = 381.953125
    expectNear(c.evaluate(0.75), v3(274.921875, 329.609375, 381.953125), 1e-12);
    for (double l : {0.0, 0.25, 0.5, 0.75, 1.0})
        expectNear(c.evaluateBernstein(l), c.evaluate(l), 1e-12);
}

TEST(BezierPaperCases, Case3QuinticMatchesHandComputedValues)
{
    const BezierCurve c = paperCase3();
    expectNear(c.evaluate(0.0), v3(330, 80, 110), 1e-12);
    expectNear(c.evaluate(1.0), v3(230, 380, 255), 1e-12);
    // λ = 0.25: weights (243, 405, 270, 90, 15, 1)/1024.
    //   x = (80190 + 32400 + 62100 + 29700 + 1950 + 230)/1024 = 206570/1024 = 201.728515625
    //   y = (19440 + 52650 + 62100 + 25200 + 4950 + 380)/1024 = 164720/1024 = 160.859375
    //   z = (26730 + 93150 + 89100 + 34200 + 4200 + 255)/1024 = 247635/1024 = 241.8310546875
    expectNear(c.evaluate(0.25), v3(201.728515625, 160.859375, 241.8310546875), 1e-12);
    // λ = 0.5: weights (1, 5, 10, 10, 5, 1)/32.
    //   x = (330 + 400 + 2300 + 3300 + 650 + 230)/32 = 7210/32 = 225.3125
    //   y = (80 + 650 + 2300 + 2800 + 1650 + 380)/32 = 7860/32 = 245.625
    //   z = (110 + 1150 + 3300 + 3800 + 1400 + 255)/32 = 10015/32 = 312.96875
    expectNear(c.evaluate(0.5), v3(225.3125, 245.625, 312.96875), 1e-12);
    // λ = 0.75: weights (1, 15, 90, 270, 405, 243)/1024.
    //   x = (330 + 1200 + 20700 + 89100 + 52650 + 55890)/1024 = 219870/1024 = 214.716796875
    //   y = (80 + 1950 + 20700 + 75600 + 133650 + 92340)/1024 = 324320/1024 = 316.71875
    //   z = (110 + 3450 + 29700 + 102600 + 113400 + 61965)/1024 = 311225/1024 = 303.9306640625
    expectNear(c.evaluate(0.75), v3(214.716796875, 316.71875, 303.9306640625), 1e-12);
    for (double l : {0.0, 0.25, 0.5, 0.75, 1.0})
        expectNear(c.evaluateBernstein(l), c.evaluate(l), 1e-12);
}

TEST(PiecewiseBezierTest, InterpolatingCubicIsC2AndPassesThroughWaypoints)
{
    const std::vector<Eigen::VectorXd> waypoints{v3(0, 0, 0), v3(1, 2, 0), v3(3, 2, 1), v3(4, 0, 1), v3(6, 1, 3)};
    const PiecewiseBezier s = PiecewiseBezier::interpolateCubic(waypoints);
    ASSERT_EQ(s.segmentCount(), 4u);
    for (std::size_t i = 0; i < waypoints.size(); ++i)
        expectNear(s.evaluate(s.breaks()[i]), waypoints[i], 1e-12);
    for (std::size_t j = 0; j + 1 < s.segmentCount(); ++j)
        EXPECT_GE(s.continuityAt(j, 3, 1e-9), 2) << "join " << j;
    // Natural end conditions: no second derivative at either end.
    expectNear(s.derivative(s.parameterBegin(), 2), Eigen::VectorXd::Zero(3), 1e-9);
    expectNear(s.segment(3).derivative(1.0, 2), Eigen::VectorXd::Zero(3), 1e-9);
}

TEST(PiecewiseBezierTest, BSplineToBezierIsExactAndC2)
{
    std::mt19937 gen(13);
    for (unsigned int p : {3u, 4u, 5u})
    {
        Eigen::MatrixXd cp(3, 9);
        std::uniform_real_distribution<double> u(-5.0, 5.0);
        for (Eigen::Index i = 0; i < cp.size(); ++i)
            cp.data()[i] = u(gen);
        const BSpline spline = BSpline::clampedUniform(p, cp);
        const PiecewiseBezier pw = spline.toPiecewiseBezier();
        ASSERT_EQ(pw.segmentCount(), static_cast<std::size_t>(9 - p));
        for (int k = 0; k <= 200; ++k)
        {
            const double t = spline.parameterBegin() + (spline.parameterEnd() - spline.parameterBegin()) * k / 200.0;
            expectNear(pw.evaluate(t), spline.evaluate(t), 1e-10);
        }
        for (std::size_t j = 0; j + 1 < pw.segmentCount(); ++j)
            EXPECT_GE(pw.continuityAt(j, p, 1e-9), static_cast<int>(p) - 1) << "degree " << p << " join " << j;
        // Clamped: starts at the first control point, tangent to the first leg (and likewise at the end).
        expectNear(pw.evaluate(pw.parameterBegin()), cp.col(0), 1e-12);
        expectNear(pw.evaluate(pw.parameterEnd()), cp.col(8), 1e-12);
        const Eigen::VectorXd leg = (cp.col(1) - cp.col(0)).normalized();
        EXPECT_NEAR(pw.derivative(pw.parameterBegin(), 1).normalized().dot(leg), 1.0, 1e-12);
    }
}

TEST(PiecewiseBezierTest, RejectsSegmentsThatDoNotJoin)
{
    const BezierCurve a = BezierCurve::line(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
    const BezierCurve b = BezierCurve::line(Eigen::Vector2d(1, 1), Eigen::Vector2d(2, 0));
    EXPECT_THROW(PiecewiseBezier({a, b}), std::invalid_argument);
    EXPECT_NO_THROW(PiecewiseBezier({a, BezierCurve::line(Eigen::Vector2d(1, 0), Eigen::Vector2d(2, 0))}));
}
