#pragma once
/// @file
/// Bézier geometry in R^d: the paper's Eq. 2–4 (Bernstein basis, degree-n curve), evaluated stably with de
/// Casteljau, plus what a planner needs around it: derivatives (hodographs), subdivision, degree elevation,
/// arc length, curvature, node partitions, and C2 piecewise curves (clamped B-splines and interpolating cubic
/// splines, both converted to Bézier segments). Depends on Eigen only.

#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Binomial coefficient C(n, k) = n! / (k! (n−k)!) (Eq. 4); 0 when k > n. Exact in double while the result is
/// below 2^53 (n ≤ 56 for every k), because each partial product is itself a binomial coefficient.
PATHLAB_PLANNERS_EXPORT double binomial(unsigned int n, unsigned int k);

/// Bernstein polynomial B_i^n(λ) = C(n, i) λ^i (1−λ)^(n−i) (Eq. 3), with the paper's convention 0^0 = 1.
/// Returns 0 for i > n.
PATHLAB_PLANNERS_EXPORT double bernstein(unsigned int i, unsigned int n, double lambda);

/// All n+1 Bernstein polynomials of degree n at λ, by the triangular recurrence
/// B_i^k = (1−λ) B_i^(k−1) + λ B_(i−1)^(k−1); every step is a convex combination, so no cancellation occurs
/// for λ in [0, 1] and the values sum to 1 up to rounding.
PATHLAB_PLANNERS_EXPORT Eigen::VectorXd bernsteinBasis(unsigned int n, double lambda);

/// A degree-n Bézier curve P(λ) = Σ B_i^n(λ) P_i, λ ∈ [0, 1], in R^d (the paper's Eq. 2).
///
/// Control points are stored as the columns of a d × (n+1) matrix. All queries are const and allocate nothing
/// shared, so one curve may be evaluated from several threads.
class PATHLAB_PLANNERS_EXPORT BezierCurve
{
public:
    BezierCurve() = default;

    /// @param controlPoints d × (n+1) matrix, column i is P_i. At least one column.
    explicit BezierCurve(Eigen::MatrixXd controlPoints);

    /// @param controlPoints P_0 … P_n, all of the same dimension. At least one point.
    explicit BezierCurve(const std::vector<Eigen::VectorXd> &controlPoints);

    /// Degree-1 curve from @p a to @p b.
    static BezierCurve line(const Eigen::VectorXd &a, const Eigen::VectorXd &b);

    bool empty() const
    {
        return points_.cols() == 0;
    }
    /// n (number of control points minus one, Eq. 1).
    unsigned int degree() const
    {
        return points_.cols() == 0 ? 0u : static_cast<unsigned int>(points_.cols() - 1);
    }
    /// d.
    unsigned int dimension() const
    {
        return static_cast<unsigned int>(points_.rows());
    }
    std::size_t controlPointCount() const
    {
        return static_cast<std::size_t>(points_.cols());
    }
    const Eigen::MatrixXd &controlPoints() const
    {
        return points_;
    }
    Eigen::VectorXd controlPoint(std::size_t i) const
    {
        return points_.col(static_cast<Eigen::Index>(i));
    }
    void setControlPoint(std::size_t i, const Eigen::VectorXd &p);
    std::vector<Eigen::VectorXd> controlPointList() const;

    /// P(λ) by de Casteljau's algorithm: repeated convex combinations, the numerically stable evaluation.
    Eigen::VectorXd evaluate(double lambda) const;

    /// As evaluate() but writes into @p out (size d) without heap allocation, for the planner's hot loops.
    void evaluate(double lambda, Eigen::Ref<Eigen::VectorXd> out) const;

    /// P(λ) as the literal sum of Eq. 2 with the Bernstein polynomials of Eq. 3; kept to cross-check
    /// evaluate() against the paper's formula.
    Eigen::VectorXd evaluateBernstein(double lambda) const;

    /// d^k P / dλ^k at λ (k = @p order ≥ 0), evaluated on the k-th hodograph. Zero when k > n.
    Eigen::VectorXd derivative(double lambda, unsigned int order = 1) const;

    /// The k-th hodograph: the degree-(n−k) Bézier curve of d^k P/dλ^k, control points
    /// n!/(n−k)! Δ^k P_i. A single zero control point when k > n.
    BezierCurve hodograph(unsigned int order = 1) const;

    /// The two halves of de Casteljau subdivision at @p lambda: [0, λ] and [λ, 1], each reparametrised to
    /// [0, 1]. Together they trace exactly this curve.
    std::pair<BezierCurve, BezierCurve> split(double lambda) const;

    /// The piece over [@p from, @p to] ⊆ [0, 1], reparametrised to [0, 1].
    BezierCurve subCurve(double from, double to) const;

    /// The same curve with degree n + @p times (degree elevation adds control points without changing shape).
    BezierCurve elevated(unsigned int times = 1) const;

    /// Length of the control polygon (an upper bound of the arc length).
    double controlPolygonLength() const;

    /// Arc length over [@p from, @p to] by adaptive Gauss–Legendre quadrature of |P'(λ)|.
    double arcLength(double from = 0.0, double to = 1.0) const;

    /// Curvature κ(λ) = sqrt(|P'|²|P''|² − (P'·P'')²) / |P'|³, valid in any dimension. Where P' vanishes
    /// (e.g. coincident first control points) returns 0 if P'' vanishes too, +inf otherwise.
    double curvature(double lambda) const;

    /// λ at which the arc length from 0 equals @p s (clamped to [0, length]).
    double parameterAtArcLength(double s) const;

    /// @p count parameters uniform in λ, 0 and 1 included (@p count ≥ 2).
    static std::vector<double> uniformParameters(std::size_t count);

    /// @p count parameters uniform in arc length, 0 and 1 included (@p count ≥ 2).
    std::vector<double> arcLengthParameters(std::size_t count) const;

    /// Increasing parameters from @p from to @p to (both included), consecutive nodes at most @p maxChord apart.
    /// Nodes come in steps a → b checked through their midpoint: either b follows a and the two-leg polyline
    /// P(a) → P((a+b)/2) → P(b) is at most @p maxChord long, or the midpoint is a node between them and each
    /// leg is. So the curve cannot loop away between nodes unnoticed (BezierChordStepper).
    std::vector<double> chordParameters(double maxChord, double from = 0.0, double to = 1.0) const;

    /// P at each of @p parameters.
    std::vector<Eigen::VectorXd> points(const std::vector<double> &parameters) const;

private:
    Eigen::MatrixXd points_;  // d × (n+1)
};

/// Walks a curve from λ = from to λ = to node by node (see BezierCurve::chordParameters()), so a caller that
/// stops early pays only for the nodes it took. Each step a → b is tested with its two-leg polyline
/// P(a) → P((a+b)/2) → P(b): when both legs are at most maxChord the midpoint is a node as well (one curve
/// evaluation per node), when the whole polyline is, only b is. Keeps a reference to the curve.
class PATHLAB_PLANNERS_EXPORT BezierChordStepper
{
public:
    BezierChordStepper(const BezierCurve &curve, double maxChord, double from = 0.0, double to = 1.0);

    /// Advances; false once λ = to was returned. @p lambda and @p point receive the new node.
    bool next(double &lambda, Eigen::Ref<Eigen::VectorXd> point);

    double lambda() const
    {
        return lambda_;
    }

private:
    const BezierCurve &curve_;
    BezierCurve hodograph_;
    double maxChord_;
    double from_, to_, lambda_, maxStep_, step_;
    double lastLength_ = 0.0;     // longer leg of the last step (0: predict the next one from the speed)
    double pendingLambda_ = 0.0;  // the last step's end, when its midpoint was returned first
    Eigen::VectorXd p0_, pm_, pn_, velocity_;
    bool pending_ = false;
    bool done_ = false;
};

/// Curves joined end to end, segment i spanning the global parameter interval [breaks[i], breaks[i+1]].
///
/// Derivatives are taken with respect to the global parameter u, so C^k continuity at a join means
/// P_i^(k)(1) / h_i^k = P_(i+1)^(k)(0) / h_(i+1)^k with h the segments' parameter spans.
class PATHLAB_PLANNERS_EXPORT PiecewiseBezier
{
public:
    PiecewiseBezier() = default;

    /// @param segments consecutive segments, all of one dimension; each must start where the previous ends.
    /// @param spans parameter length of each segment (all > 0); empty means 1 each.
    explicit PiecewiseBezier(std::vector<BezierCurve> segments, std::vector<double> spans = {});

    /// C2 interpolating cubic spline through @p waypoints, chord-length parametrised, natural end conditions
    /// (zero second derivative at both ends), as cubic Bézier segments. Consecutive duplicates are dropped.
    static PiecewiseBezier interpolateCubic(const std::vector<Eigen::VectorXd> &waypoints);

    bool empty() const
    {
        return segments_.empty();
    }
    std::size_t segmentCount() const
    {
        return segments_.size();
    }
    const BezierCurve &segment(std::size_t i) const
    {
        return segments_[i];
    }
    const std::vector<BezierCurve> &segments() const
    {
        return segments_;
    }
    /// segmentCount()+1 increasing values; segment i covers [breaks()[i], breaks()[i+1]].
    const std::vector<double> &breaks() const
    {
        return breaks_;
    }
    double parameterBegin() const
    {
        return breaks_.empty() ? 0.0 : breaks_.front();
    }
    double parameterEnd() const
    {
        return breaks_.empty() ? 0.0 : breaks_.back();
    }
    unsigned int dimension() const
    {
        return segments_.empty() ? 0u : segments_.front().dimension();
    }

    /// Segment index and local λ of global parameter @p u (clamped to the curve's range).
    std::pair<std::size_t, double> locate(double u) const;

    Eigen::VectorXd evaluate(double u) const;

    /// d^k P / du^k at @p u; at a join, the right-hand segment's value.
    Eigen::VectorXd derivative(double u, unsigned int order = 1) const;

    /// Curvature at @p u (independent of parametrisation).
    double curvature(double u) const;

    double arcLength() const;

    /// Largest k ≤ @p maxOrder such that the derivatives of orders 0…k agree at join @p join (between segments
    /// join and join+1) within @p tolerance (relative to the derivative's magnitude, absolute below 1); −1 if
    /// not even the positions agree.
    int continuityAt(std::size_t join, unsigned int maxOrder = 3, double tolerance = 1e-9) const;

    /// All control points of all segments (shared join points repeated), for drawing the control polygons.
    std::vector<Eigen::VectorXd> controlPointList() const;

private:
    std::vector<BezierCurve> segments_;
    std::vector<double> breaks_;
};

/// A B-spline of degree p with a non-decreasing knot vector; converts to C^(p−1) piecewise Bézier.
class PATHLAB_PLANNERS_EXPORT BSpline
{
public:
    /// @param controlPoints d × m matrix (m ≥ p+1); @param knots m+p+1 non-decreasing values.
    BSpline(unsigned int degree, Eigen::MatrixXd controlPoints, std::vector<double> knots);

    /// Clamped (open) uniform knot vector 0,…,0, 1, 2, …, m−p, …, m−p (end knots of multiplicity p+1),
    /// so the curve starts at the first control point, ends at the last, and is tangent to the first and last
    /// legs of the control polygon.
    static BSpline clampedUniform(unsigned int degree, Eigen::MatrixXd controlPoints);

    unsigned int degree() const
    {
        return degree_;
    }
    const Eigen::MatrixXd &controlPoints() const
    {
        return points_;
    }
    const std::vector<double> &knots() const
    {
        return knots_;
    }
    double parameterBegin() const
    {
        return knots_[degree_];
    }
    double parameterEnd() const
    {
        return knots_[static_cast<std::size_t>(points_.cols())];
    }

    /// P(u) by de Boor's algorithm.
    Eigen::VectorXd evaluate(double u) const;

    /// Bézier segments of this spline (Boehm knot insertion up to multiplicity p at every interior knot), one
    /// per non-empty knot span, with the knot spans as the segments' parameter spans.
    PiecewiseBezier toPiecewiseBezier() const;

private:
    unsigned int degree_;
    Eigen::MatrixXd points_;
    std::vector<double> knots_;
};

}  // namespace pathlab::planners
