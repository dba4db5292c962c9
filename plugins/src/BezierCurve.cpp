#include "pathlab/planners/BezierCurve.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pathlab::planners
{

namespace
{

// 5-point Gauss–Legendre rule on [-1, 1]: exact for polynomials of degree 9, and |P'| of a low-degree curve is
// smooth, so a few adaptive halvings reach 1e-12.
constexpr std::array<double, 5> kGaussNodes = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                                               0.9061798459386640};
constexpr std::array<double, 5> kGaussWeights = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                                                 0.2369268850561891, 0.2369268850561891};

double clamp01(double lambda)
{
    return std::min(1.0, std::max(0.0, lambda));
}

// de Casteljau on one coordinate row of a control-point matrix; b must hold cols entries.
// de Casteljau on a contiguous copy of the d × (n+1) control points: every level is a column-wise convex
// combination, which the compiler vectorises over the d coordinates (unrolled for the usual dimensions:
// planners trace curves node by node, so this is their innermost loop).
template <int D>
void deCasteljauFixed(const double *points, Eigen::Index count, double lambda, double *out)
{
    const double mu = 1.0 - lambda;
    std::array<double, 32 * D> b;  // count ≤ 32 (the caller checks)
    // Level 1 straight from the control points, then in place.
    for (Eigen::Index i = 0; i + 1 < count; ++i)
        for (int r = 0; r < D; ++r)
            b[i * D + r] = mu * points[i * D + r] + lambda * points[(i + 1) * D + r];
    if (count == 1)
        for (int r = 0; r < D; ++r)
            b[r] = points[r];
    for (Eigen::Index level = count - 2; level > 0; --level)
        for (Eigen::Index i = 0; i < level; ++i)
            for (int r = 0; r < D; ++r)
                b[i * D + r] = mu * b[i * D + r] + lambda * b[(i + 1) * D + r];
    for (int r = 0; r < D; ++r)
        out[r] = b[r];
}

void deCasteljauInPlace(double *b, Eigen::Index d, Eigen::Index count, double lambda)
{
    const double mu = 1.0 - lambda;
    for (Eigen::Index level = count - 1; level > 0; --level)
        for (Eigen::Index i = 0; i < level; ++i)
        {
            double *x = b + i * d;
            const double *y = x + d;
            for (Eigen::Index r = 0; r < d; ++r)
                x[r] = mu * x[r] + lambda * y[r];
        }
}

void deCasteljau(const Eigen::MatrixXd &points, double lambda, Eigen::Ref<Eigen::VectorXd> out)
{
    const Eigen::Index d = points.rows();
    const Eigen::Index count = points.cols();
    if (count <= 32 && count >= 1)
    {
        double result[8];
        bool fixed = true;
        switch (d)
        {
            case 2:
                deCasteljauFixed<2>(points.data(), count, lambda, result);
                break;
            case 3:
                deCasteljauFixed<3>(points.data(), count, lambda, result);
                break;
            case 4:
                deCasteljauFixed<4>(points.data(), count, lambda, result);
                break;
            case 5:
                deCasteljauFixed<5>(points.data(), count, lambda, result);
                break;
            case 6:
                deCasteljauFixed<6>(points.data(), count, lambda, result);
                break;
            case 7:
                deCasteljauFixed<7>(points.data(), count, lambda, result);
                break;
            default:
                fixed = false;
                break;
        }
        if (fixed)
        {
            for (Eigen::Index r = 0; r < d; ++r)
                out[r] = result[r];
            return;
        }
    }
    const auto size = static_cast<std::size_t>(d * count);
    std::array<double, 256> stack;  // written before read; no zeroing in the hot loop
    std::vector<double> heap;
    double *b = stack.data();
    if (size > stack.size())
    {
        heap.resize(size);
        b = heap.data();
    }
    std::copy(points.data(), points.data() + size, b);  // column-major: points contiguous
    deCasteljauInPlace(b, d, count, lambda);
    for (Eigen::Index r = 0; r < d; ++r)
        out[r] = b[r];
}

double gaussLegendre(const BezierCurve &hodograph, double a, double b, Eigen::VectorXd &buffer)
{
    const double half = 0.5 * (b - a);
    const double mid = 0.5 * (a + b);
    double sum = 0.0;
    for (std::size_t k = 0; k < kGaussNodes.size(); ++k)
    {
        hodograph.evaluate(mid + half * kGaussNodes[k], buffer);
        sum += kGaussWeights[k] * buffer.norm();
    }
    return sum * half;
}

double adaptiveLength(const BezierCurve &hodograph, double a, double b, double whole, double tolerance, int depth,
                      Eigen::VectorXd &buffer)
{
    const double m = 0.5 * (a + b);
    const double left = gaussLegendre(hodograph, a, m, buffer);
    const double right = gaussLegendre(hodograph, m, b, buffer);
    if (depth <= 0 || std::abs(left + right - whole) <= tolerance)
        return left + right;
    return adaptiveLength(hodograph, a, m, left, 0.5 * tolerance, depth - 1, buffer) +
           adaptiveLength(hodograph, m, b, right, 0.5 * tolerance, depth - 1, buffer);
}

double lengthOf(const BezierCurve &hodograph, double a, double b, Eigen::VectorXd &buffer)
{
    if (b <= a)
        return 0.0;
    const double whole = gaussLegendre(hodograph, a, b, buffer);
    return adaptiveLength(hodograph, a, b, whole, 1e-12 * std::max(1.0, whole), 30, buffer);
}

// λ in [lo, hi] where the arc length from lo equals target, by safeguarded Newton (the length is monotone).
double invertLength(const BezierCurve &hodograph, double lo, double hi, double target, Eigen::VectorXd &buffer)
{
    const double segment = lengthOf(hodograph, lo, hi, buffer);
    if (segment <= 0.0)
        return lo;
    double a = lo;
    double b = hi;
    double lambda = lo + (hi - lo) * std::min(1.0, std::max(0.0, target / segment));
    for (int iteration = 0; iteration < 50; ++iteration)
    {
        const double f = lengthOf(hodograph, lo, lambda, buffer) - target;
        if (std::abs(f) <= 1e-13 * std::max(1.0, segment))
            break;
        if (f > 0.0)
            b = lambda;
        else
            a = lambda;
        hodograph.evaluate(lambda, buffer);
        const double speed = buffer.norm();
        double next = speed > 0.0 ? lambda - f / speed : 0.5 * (a + b);
        if (!(next > a && next < b))
            next = 0.5 * (a + b);  // Newton left the bracket: bisect instead
        if (std::abs(next - lambda) <= 1e-16)
            break;
        lambda = next;
    }
    return lambda;
}

}  // namespace

double binomial(unsigned int n, unsigned int k)
{
    if (k > n)
        return 0.0;
    k = std::min(k, n - k);
    double result = 1.0;
    // After step j the value is C(n−k+j, j), an integer, so the division is exact.
    for (unsigned int j = 1; j <= k; ++j)
        result = result * static_cast<double>(n - k + j) / static_cast<double>(j);
    return result;
}

double bernstein(unsigned int i, unsigned int n, double lambda)
{
    if (i > n)
        return 0.0;
    // std::pow(0.0, 0) is 1, which is the paper's convention 0^0 = 1.
    return binomial(n, i) * std::pow(lambda, static_cast<double>(i)) *
           std::pow(1.0 - lambda, static_cast<double>(n - i));
}

Eigen::VectorXd bernsteinBasis(unsigned int n, double lambda)
{
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n + 1);
    b[0] = 1.0;
    const double mu = 1.0 - lambda;
    for (unsigned int k = 1; k <= n; ++k)
    {
        for (unsigned int i = k; i > 0; --i)
            b[i] = mu * b[i] + lambda * b[i - 1];
        b[0] *= mu;
    }
    return b;
}

// ---------------------------------------------------------------------------------------------------------------
// BezierCurve

BezierCurve::BezierCurve(Eigen::MatrixXd controlPoints) : points_(std::move(controlPoints))
{
    if (points_.cols() == 0 || points_.rows() == 0)
        throw std::invalid_argument("BezierCurve: needs at least one control point of dimension >= 1");
}

BezierCurve::BezierCurve(const std::vector<Eigen::VectorXd> &controlPoints)
{
    if (controlPoints.empty() || controlPoints.front().size() == 0)
        throw std::invalid_argument("BezierCurve: needs at least one control point of dimension >= 1");
    const Eigen::Index d = controlPoints.front().size();
    points_.resize(d, static_cast<Eigen::Index>(controlPoints.size()));
    for (std::size_t i = 0; i < controlPoints.size(); ++i)
    {
        if (controlPoints[i].size() != d)
            throw std::invalid_argument("BezierCurve: control point " + std::to_string(i) + " has dimension " +
                                        std::to_string(controlPoints[i].size()) + ", expected " + std::to_string(d));
        points_.col(static_cast<Eigen::Index>(i)) = controlPoints[i];
    }
}

BezierCurve BezierCurve::line(const Eigen::VectorXd &a, const Eigen::VectorXd &b)
{
    Eigen::MatrixXd points(a.size(), 2);
    points.col(0) = a;
    points.col(1) = b;
    return BezierCurve(std::move(points));
}

void BezierCurve::setControlPoint(std::size_t i, const Eigen::VectorXd &p)
{
    if (i >= controlPointCount() || p.size() != points_.rows())
        throw std::invalid_argument("BezierCurve::setControlPoint: index or dimension out of range");
    points_.col(static_cast<Eigen::Index>(i)) = p;
}

std::vector<Eigen::VectorXd> BezierCurve::controlPointList() const
{
    std::vector<Eigen::VectorXd> list;
    list.reserve(controlPointCount());
    for (Eigen::Index i = 0; i < points_.cols(); ++i)
        list.emplace_back(points_.col(i));
    return list;
}

Eigen::VectorXd BezierCurve::evaluate(double lambda) const
{
    Eigen::VectorXd out(points_.rows());
    evaluate(lambda, out);
    return out;
}

void BezierCurve::evaluate(double lambda, Eigen::Ref<Eigen::VectorXd> out) const
{
    deCasteljau(points_, lambda, out);
}

Eigen::VectorXd BezierCurve::evaluateBernstein(double lambda) const
{
    const unsigned int n = degree();
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(points_.rows());
    for (unsigned int i = 0; i <= n; ++i)
        sum += bernstein(i, n, lambda) * points_.col(i);
    return sum;
}

BezierCurve BezierCurve::hodograph(unsigned int order) const
{
    const unsigned int n = degree();
    if (order == 0)
        return *this;
    if (order > n)
        return BezierCurve(Eigen::MatrixXd(Eigen::MatrixXd::Zero(points_.rows(), 1)));
    Eigen::MatrixXd diff = points_;
    double factor = 1.0;
    for (unsigned int k = 0; k < order; ++k)
    {
        const Eigen::Index count = diff.cols() - 1;
        // Δ P_i = P_(i+1) − P_i; each level also brings the factor (n − k) of d/dλ.
        diff = (diff.rightCols(count) - diff.leftCols(count)).eval();
        factor *= static_cast<double>(n - k);
    }
    return BezierCurve(Eigen::MatrixXd(diff * factor));
}

Eigen::VectorXd BezierCurve::derivative(double lambda, unsigned int order) const
{
    if (order == 0)
        return evaluate(lambda);
    return hodograph(order).evaluate(lambda);
}

std::pair<BezierCurve, BezierCurve> BezierCurve::split(double lambda) const
{
    const Eigen::Index count = points_.cols();
    Eigen::MatrixXd work = points_;
    Eigen::MatrixXd left(points_.rows(), count);
    Eigen::MatrixXd right(points_.rows(), count);
    left.col(0) = work.col(0);
    right.col(count - 1) = work.col(count - 1);
    const double mu = 1.0 - lambda;
    for (Eigen::Index level = 1; level < count; ++level)
    {
        for (Eigen::Index i = 0; i < count - level; ++i)
            work.col(i) = mu * work.col(i) + lambda * work.col(i + 1);
        // The first and last points of each de Casteljau level are the halves' control points.
        left.col(level) = work.col(0);
        right.col(count - 1 - level) = work.col(count - 1 - level);
    }
    return {BezierCurve(std::move(left)), BezierCurve(std::move(right))};
}

BezierCurve BezierCurve::subCurve(double from, double to) const
{
    from = clamp01(from);
    to = clamp01(to);
    if (to < from)
        std::swap(from, to);
    if (to <= 0.0)
        return BezierCurve(Eigen::MatrixXd(points_.col(0).replicate(1, points_.cols())));
    BezierCurve head = split(to).first;  // [0, to]
    if (from <= 0.0)
        return head;
    return head.split(from / to).second;  // [from, to]
}

BezierCurve BezierCurve::elevated(unsigned int times) const
{
    Eigen::MatrixXd p = points_;
    for (unsigned int t = 0; t < times; ++t)
    {
        const Eigen::Index n = p.cols() - 1;
        Eigen::MatrixXd q(p.rows(), n + 2);
        q.col(0) = p.col(0);
        q.col(n + 1) = p.col(n);
        for (Eigen::Index i = 1; i <= n; ++i)
        {
            const double a = static_cast<double>(i) / static_cast<double>(n + 1);
            q.col(i) = a * p.col(i - 1) + (1.0 - a) * p.col(i);
        }
        p = std::move(q);
    }
    return BezierCurve(std::move(p));
}

double BezierCurve::controlPolygonLength() const
{
    double length = 0.0;
    for (Eigen::Index i = 1; i < points_.cols(); ++i)
        length += (points_.col(i) - points_.col(i - 1)).norm();
    return length;
}

double BezierCurve::arcLength(double from, double to) const
{
    if (degree() == 0)
        return 0.0;
    const BezierCurve h = hodograph(1);
    Eigen::VectorXd buffer(points_.rows());
    return lengthOf(h, clamp01(from), clamp01(to), buffer);
}

double BezierCurve::curvature(double lambda) const
{
    const Eigen::VectorXd d1 = derivative(lambda, 1);
    const Eigen::VectorXd d2 = derivative(lambda, 2);
    const double s2 = d1.squaredNorm();
    const double cross2 = std::max(0.0, s2 * d2.squaredNorm() - std::pow(d1.dot(d2), 2));
    if (s2 <= std::numeric_limits<double>::min())
        return d2.squaredNorm() <= std::numeric_limits<double>::min() ? 0.0 : std::numeric_limits<double>::infinity();
    return std::sqrt(cross2) / (s2 * std::sqrt(s2));
}

double BezierCurve::parameterAtArcLength(double s) const
{
    if (degree() == 0 || s <= 0.0)
        return 0.0;
    const BezierCurve h = hodograph(1);
    Eigen::VectorXd buffer(points_.rows());
    const double total = lengthOf(h, 0.0, 1.0, buffer);
    if (s >= total)
        return 1.0;
    return invertLength(h, 0.0, 1.0, s, buffer);
}

std::vector<double> BezierCurve::uniformParameters(std::size_t count)
{
    count = std::max<std::size_t>(count, 2);
    std::vector<double> parameters(count);
    for (std::size_t k = 0; k < count; ++k)
        parameters[k] = static_cast<double>(k) / static_cast<double>(count - 1);
    parameters.back() = 1.0;
    return parameters;
}

std::vector<double> BezierCurve::arcLengthParameters(std::size_t count) const
{
    count = std::max<std::size_t>(count, 2);
    if (degree() == 0)
        return uniformParameters(count);
    const BezierCurve h = hodograph(1);
    Eigen::VectorXd buffer(points_.rows());
    // A cumulative table over a uniform λ grid brackets each target; Newton then only works on one cell.
    const std::size_t cells = std::max<std::size_t>(32, 4 * count);
    std::vector<double> cumulative(cells + 1, 0.0);
    for (std::size_t i = 0; i < cells; ++i)
        cumulative[i + 1] = cumulative[i] + lengthOf(h, static_cast<double>(i) / static_cast<double>(cells),
                                                     static_cast<double>(i + 1) / static_cast<double>(cells), buffer);
    const double total = cumulative.back();
    std::vector<double> parameters(count);
    parameters.front() = 0.0;
    parameters.back() = 1.0;
    if (total <= 0.0)
        return uniformParameters(count);
    std::size_t cell = 0;
    for (std::size_t k = 1; k + 1 < count; ++k)
    {
        const double target = total * static_cast<double>(k) / static_cast<double>(count - 1);
        while (cell + 1 < cells && cumulative[cell + 1] < target)
            ++cell;
        const double lo = static_cast<double>(cell) / static_cast<double>(cells);
        const double hi = static_cast<double>(cell + 1) / static_cast<double>(cells);
        parameters[k] = invertLength(h, lo, hi, target - cumulative[cell], buffer);
    }
    return parameters;
}

std::vector<double> BezierCurve::chordParameters(double maxChord, double from, double to) const
{
    BezierChordStepper stepper(*this, maxChord, from, to);
    std::vector<double> parameters{stepper.lambda()};
    Eigen::VectorXd p(points_.rows());
    double lambda = 0.0;
    while (stepper.next(lambda, p))
        parameters.push_back(lambda);
    return parameters;
}

BezierChordStepper::BezierChordStepper(const BezierCurve &curve, double maxChord, double from, double to)
  : curve_(curve)
  , hodograph_(curve.hodograph(1))
  , maxChord_(maxChord)
  , from_(clamp01(from))
  , to_(clamp01(to))
  , lambda_(from_)
  , p0_(curve.dimension())
  , pm_(curve.dimension())
  , pn_(curve.dimension())
  , velocity_(curve.dimension())
{
    // A cap on the step keeps the three-point length test meaningful on curves that turn sharply.
    maxStep_ = (to_ - from_) / std::max(2.0, static_cast<double>(curve.degree()));
    step_ = maxStep_;
    curve_.evaluate(from_, p0_);
    done_ = !(to_ > from_);
}

bool BezierChordStepper::next(double &lambda, Eigen::Ref<Eigen::VectorXd> point)
{
    if (done_)
        return false;
    if (curve_.degree() == 0 || !(maxChord_ > 0.0))
    {
        lambda_ = to_;
        curve_.evaluate(to_, point);
        lambda = to_;
        done_ = true;
        return true;
    }
    if (!pending_)
    {
        // One step spans two legs P(a) → P((a+b)/2) → P(b). When both legs are at most maxChord, the midpoint is
        // a node too, so each node costs one curve evaluation and the three-point test still sees every step;
        // when the whole step is, only b is. Each leg aims just under the chord: every node costs the caller a
        // check, so steps close to maxChord matter more than the evaluations a rejected step costs. The first
        // step is predicted from the speed, the next ones from the last step's longer leg (a secant, no
        // derivative needed).
        constexpr double kAim = 0.97;
        if (!(lastLength_ > 0.0))
        {
            hodograph_.evaluate(lambda_, velocity_);
            const double speed = velocity_.norm();
            step_ = speed > 0.0 ? 2.0 * kAim * maxChord_ / speed : std::max(step_, 1e-6);
        }
        else
            step_ *= std::min(2.0, std::max(0.5, kAim * maxChord_ / lastLength_));
        step_ = std::min(std::min(maxStep_, step_), to_ - lambda_);
        double next = lambda_ + step_;
        double first = 0.0, second = 0.0;
        for (int attempt = 0; attempt < 60; ++attempt)
        {
            next = lambda_ + step_;
            if (to_ - next < 1e-12 * (to_ - from_))
                next = to_;
            curve_.evaluate(0.5 * (lambda_ + next), pm_);
            curve_.evaluate(next, pn_);
            first = (pm_ - p0_).norm();
            second = (pn_ - pm_).norm();
            if (std::max(first, second) <= maxChord_)
                break;
            step_ *= std::max(0.25, kAim * maxChord_ / std::max(first, second));
        }
        // A step cut short by the end says nothing about the speed.
        lastLength_ = next >= to_ ? 0.0 : std::max(first, second);
        pendingLambda_ = next;
        if (first + second > maxChord_)
        {
            // The midpoint is the node now; the step's end comes with the next call.
            pending_ = true;
            p0_.swap(pm_);
            lambda_ = 0.5 * (lambda_ + next);
            lambda = lambda_;
            point = p0_;
            return true;
        }
    }
    pending_ = false;
    p0_.swap(pn_);  // the step's end becomes the next step's start; pn_ is overwritten before it is read
    lambda_ = pendingLambda_;
    if (lambda_ >= to_)
    {
        lambda_ = to_;
        done_ = true;
    }
    lambda = lambda_;
    point = p0_;
    return true;
}

std::vector<Eigen::VectorXd> BezierCurve::points(const std::vector<double> &parameters) const
{
    std::vector<Eigen::VectorXd> result;
    result.reserve(parameters.size());
    for (double lambda : parameters)
        result.push_back(evaluate(lambda));
    return result;
}

}  // namespace pathlab::planners
