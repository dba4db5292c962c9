// C2 piecewise Bézier curves (declared in BezierCurve.h): interpolating cubic splines and clamped B-splines
// converted to Bézier segments.
#include "pathlab/planners/BezierCurve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace pathlab::planners
{

// ---------------------------------------------------------------------------------------------------------------
// PiecewiseBezier

PiecewiseBezier::PiecewiseBezier(std::vector<BezierCurve> segments, std::vector<double> spans)
  : segments_(std::move(segments))
{
    if (segments_.empty())
        return;
    if (spans.empty())
        spans.assign(segments_.size(), 1.0);
    if (spans.size() != segments_.size())
        throw std::invalid_argument("PiecewiseBezier: one span per segment required");
    breaks_.assign(1, 0.0);
    for (std::size_t i = 0; i < segments_.size(); ++i)
    {
        if (!(spans[i] > 0.0))
            throw std::invalid_argument("PiecewiseBezier: segment spans must be positive");
        if (segments_[i].empty() || segments_[i].dimension() != segments_.front().dimension())
            throw std::invalid_argument("PiecewiseBezier: segments must share one dimension");
        if (i > 0)
        {
            const Eigen::VectorXd end = segments_[i - 1].controlPoint(segments_[i - 1].controlPointCount() - 1);
            const Eigen::VectorXd start = segments_[i].controlPoint(0);
            if ((end - start).norm() > 1e-9 * (1.0 + end.norm()))
                throw std::invalid_argument("PiecewiseBezier: segment " + std::to_string(i) +
                                            " does not start where segment " + std::to_string(i - 1) + " ends");
        }
        breaks_.push_back(breaks_.back() + spans[i]);
    }
}

PiecewiseBezier PiecewiseBezier::interpolateCubic(const std::vector<Eigen::VectorXd> &waypoints)
{
    std::vector<Eigen::VectorXd> w;
    for (const auto &p : waypoints)
        if (w.empty() || (p - w.back()).norm() > 0.0)
            w.push_back(p);
    if (w.size() < 2)
        throw std::invalid_argument("PiecewiseBezier::interpolateCubic: needs two distinct waypoints");
    const std::size_t m = w.size() - 1;  // number of segments
    const Eigen::Index d = w.front().size();
    std::vector<double> h(m);
    for (std::size_t i = 0; i < m; ++i)
        h[i] = (w[i + 1] - w[i]).norm();

    // Natural spline: second derivatives M_0 = M_m = 0 and, for the interior knots,
    // h_(i−1) M_(i−1) + 2 (h_(i−1) + h_i) M_i + h_i M_(i+1) = 6 (slope_i − slope_(i−1)); solved by Thomas' algorithm.
    std::vector<Eigen::VectorXd> M(m + 1, Eigen::VectorXd::Zero(d));
    if (m >= 2)
    {
        const std::size_t unknowns = m - 1;
        std::vector<double> diag(unknowns), upper(unknowns), lower(unknowns);
        std::vector<Eigen::VectorXd> rhs(unknowns);
        for (std::size_t k = 0; k < unknowns; ++k)
        {
            const std::size_t i = k + 1;
            lower[k] = h[i - 1];
            diag[k] = 2.0 * (h[i - 1] + h[i]);
            upper[k] = h[i];
            rhs[k] = 6.0 * ((w[i + 1] - w[i]) / h[i] - (w[i] - w[i - 1]) / h[i - 1]);
        }
        for (std::size_t k = 1; k < unknowns; ++k)
        {
            const double factor = lower[k] / diag[k - 1];
            diag[k] -= factor * upper[k - 1];
            rhs[k] -= factor * rhs[k - 1];
        }
        M[unknowns] = rhs[unknowns - 1] / diag[unknowns - 1];
        for (std::size_t k = unknowns - 1; k-- > 0;)
            M[k + 1] = (rhs[k] - upper[k] * M[k + 2]) / diag[k];
    }

    std::vector<BezierCurve> segments;
    segments.reserve(m);
    for (std::size_t i = 0; i < m; ++i)
    {
        const Eigen::VectorXd slope = (w[i + 1] - w[i]) / h[i];
        const Eigen::VectorXd startTangent = slope - h[i] * (2.0 * M[i] + M[i + 1]) / 6.0;
        const Eigen::VectorXd endTangent = slope + h[i] * (M[i] + 2.0 * M[i + 1]) / 6.0;
        Eigen::MatrixXd cp(d, 4);
        // Hermite data (end points, end tangents over a span h) → cubic Bézier points.
        cp.col(0) = w[i];
        cp.col(1) = w[i] + h[i] * startTangent / 3.0;
        cp.col(2) = w[i + 1] - h[i] * endTangent / 3.0;
        cp.col(3) = w[i + 1];
        segments.emplace_back(std::move(cp));
    }
    return PiecewiseBezier(std::move(segments), std::move(h));
}

std::pair<std::size_t, double> PiecewiseBezier::locate(double u) const
{
    if (segments_.empty())
        return {0, 0.0};
    if (u <= breaks_.front())
        return {0, 0.0};
    if (u >= breaks_.back())
        return {segments_.size() - 1, 1.0};
    const auto it = std::upper_bound(breaks_.begin(), breaks_.end(), u);
    const auto i = static_cast<std::size_t>(std::distance(breaks_.begin(), it) - 1);
    return {i, (u - breaks_[i]) / (breaks_[i + 1] - breaks_[i])};
}

Eigen::VectorXd PiecewiseBezier::evaluate(double u) const
{
    const auto [i, lambda] = locate(u);
    return segments_.at(i).evaluate(lambda);
}

Eigen::VectorXd PiecewiseBezier::derivative(double u, unsigned int order) const
{
    const auto [i, lambda] = locate(u);
    const double span = breaks_[i + 1] - breaks_[i];
    return segments_.at(i).derivative(lambda, order) / std::pow(span, static_cast<double>(order));
}

double PiecewiseBezier::curvature(double u) const
{
    const auto [i, lambda] = locate(u);
    return segments_.at(i).curvature(lambda);
}

double PiecewiseBezier::arcLength() const
{
    double length = 0.0;
    for (const auto &s : segments_)
        length += s.arcLength();
    return length;
}

int PiecewiseBezier::continuityAt(std::size_t join, unsigned int maxOrder, double tolerance) const
{
    if (join + 1 >= segments_.size())
        return -1;
    const double hl = breaks_[join + 1] - breaks_[join];
    const double hr = breaks_[join + 2] - breaks_[join + 1];
    int order = -1;
    for (unsigned int k = 0; k <= maxOrder; ++k)
    {
        const Eigen::VectorXd left = segments_[join].derivative(1.0, k) / std::pow(hl, static_cast<double>(k));
        const Eigen::VectorXd right = segments_[join + 1].derivative(0.0, k) / std::pow(hr, static_cast<double>(k));
        const double scale = std::max(1.0, std::max(left.norm(), right.norm()));
        if ((left - right).norm() > tolerance * scale)
            break;
        order = static_cast<int>(k);
    }
    return order;
}

std::vector<Eigen::VectorXd> PiecewiseBezier::controlPointList() const
{
    std::vector<Eigen::VectorXd> list;
    for (const auto &s : segments_)
        for (std::size_t i = 0; i < s.controlPointCount(); ++i)
            list.push_back(s.controlPoint(i));
    return list;
}

// ---------------------------------------------------------------------------------------------------------------
// BSpline

BSpline::BSpline(unsigned int degree, Eigen::MatrixXd controlPoints, std::vector<double> knots)
  : degree_(degree), points_(std::move(controlPoints)), knots_(std::move(knots))
{
    const auto m = static_cast<std::size_t>(points_.cols());
    if (degree_ == 0 || m < degree_ + 1)
        throw std::invalid_argument("BSpline: needs degree >= 1 and at least degree+1 control points");
    if (knots_.size() != m + degree_ + 1)
        throw std::invalid_argument("BSpline: needs control points + degree + 1 knots");
    if (!std::is_sorted(knots_.begin(), knots_.end()))
        throw std::invalid_argument("BSpline: knots must be non-decreasing");
    for (unsigned int i = 0; i < degree_; ++i)
        if (knots_[i] != knots_[degree_] || knots_[m + 1 + i] != knots_[m])
            throw std::invalid_argument("BSpline: only clamped knot vectors (end multiplicity degree+1)");
    if (!(knots_[m] > knots_[degree_]))
        throw std::invalid_argument("BSpline: empty parameter range");
}

BSpline BSpline::clampedUniform(unsigned int degree, Eigen::MatrixXd controlPoints)
{
    const auto m = static_cast<std::size_t>(controlPoints.cols());
    if (degree == 0 || m < degree + 1)
        throw std::invalid_argument("BSpline::clampedUniform: needs at least degree+1 control points");
    std::vector<double> knots(m + degree + 1);
    const double last = static_cast<double>(m - degree);
    for (std::size_t i = 0; i < knots.size(); ++i)
    {
        const double value = static_cast<double>(i) - static_cast<double>(degree);
        knots[i] = std::min(last, std::max(0.0, value));
    }
    return BSpline(degree, std::move(controlPoints), std::move(knots));
}

Eigen::VectorXd BSpline::evaluate(double u) const
{
    const auto m = static_cast<std::size_t>(points_.cols());
    const std::size_t p = degree_;
    u = std::min(parameterEnd(), std::max(parameterBegin(), u));
    // Span k with knots[k] <= u < knots[k+1], restricted to [p, m−1] so u = end uses the last span.
    std::size_t k = p;
    while (k + 1 < m && knots_[k + 1] <= u)
        ++k;
    std::vector<Eigen::VectorXd> d(p + 1);
    for (std::size_t j = 0; j <= p; ++j)
        d[j] = points_.col(static_cast<Eigen::Index>(j + k - p));
    for (std::size_t r = 1; r <= p; ++r)
        for (std::size_t j = p; j >= r; --j)
        {
            const double denom = knots_[j + 1 + k - r] - knots_[j + k - p];
            const double alpha = denom > 0.0 ? (u - knots_[j + k - p]) / denom : 0.0;
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
        }
    return d[p];
}

PiecewiseBezier BSpline::toPiecewiseBezier() const
{
    const std::size_t p = degree_;
    std::vector<Eigen::VectorXd> cp;
    for (Eigen::Index i = 0; i < points_.cols(); ++i)
        cp.emplace_back(points_.col(i));
    std::vector<double> t = knots_;

    // Boehm: inserting u into span k replaces P_(k−p+1..k−1) by convex combinations and adds one point.
    auto insert = [&](double u)
    {
        std::size_t k = p;
        while (k + 1 < cp.size() && t[k + 1] <= u)
            ++k;
        std::vector<Eigen::VectorXd> q;
        q.reserve(cp.size() + 1);
        for (std::size_t i = 0; i <= k - p; ++i)
            q.push_back(cp[i]);
        for (std::size_t i = k - p + 1; i <= k; ++i)
        {
            const double a = (u - t[i]) / (t[i + p] - t[i]);
            q.push_back((1.0 - a) * cp[i - 1] + a * cp[i]);
        }
        for (std::size_t i = k; i < cp.size(); ++i)
            q.push_back(cp[i]);
        cp = std::move(q);
        t.insert(t.begin() + static_cast<std::ptrdiff_t>(k + 1), u);
    };

    const double begin = parameterBegin();
    const double end = parameterEnd();
    std::vector<double> interior;
    for (double u : knots_)
        if (u > begin && u < end && (interior.empty() || interior.back() != u))
            interior.push_back(u);
    for (double u : interior)
    {
        const auto multiplicity = static_cast<std::size_t>(std::count(t.begin(), t.end(), u));
        for (std::size_t r = multiplicity; r < p; ++r)
            insert(u);
    }

    // Every interior knot now has multiplicity p: span j's Bézier points are cp[j p … j p + p].
    std::vector<double> values{begin};
    values.insert(values.end(), interior.begin(), interior.end());
    values.push_back(end);
    std::vector<BezierCurve> segments;
    std::vector<double> spans;
    const Eigen::Index d = points_.rows();
    for (std::size_t j = 0; j + 1 < values.size(); ++j)
    {
        Eigen::MatrixXd bp(d, static_cast<Eigen::Index>(p + 1));
        for (std::size_t i = 0; i <= p; ++i)
            bp.col(static_cast<Eigen::Index>(i)) = cp[j * p + i];
        segments.emplace_back(std::move(bp));
        spans.push_back(values[j + 1] - values[j]);
    }
    return PiecewiseBezier(std::move(segments), std::move(spans));
}

}  // namespace pathlab::planners
