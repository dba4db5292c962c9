#include "SplineFit.h"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

namespace
{

using Vec = Eigen::VectorXd;

constexpr double kFitBudget = 8.0;  // a fit of probed waypoints: 8 polylines' worth of checks
constexpr double kAlphaMin = 1.0 / 1024.0;
constexpr unsigned int kMaxPasses = 64;

/// The control polygon of a waypoint sequence for a clamped B-spline of degree p, built so that the spline
/// stays close to the waypoint polyline: every interior waypoint W_j gets ⌈(p−1)/2⌉ extra points on each
/// adjacent edge within r_j = α_j·min(adjacent edge lengths) of it. Any p+1 consecutive control points then
/// lie on one edge except points within r_j of a single corner, so each Bézier piece (inside the convex hull
/// of its p+1 points) is straight along an edge or inside a thin sliver at one corner; halving α_j pulls the
/// curve onto the polyline, which is collision-free.
struct CornerPolygon
{
    Eigen::MatrixXd points;
    std::vector<int> owner;  // corner (waypoint index) whose rounding the point belongs to, −1 if none
    std::vector<std::pair<int, int>> edges;  // edges the point lies on (second −1 unless it is a waypoint)
};

CornerPolygon buildCornerPolygon(const std::vector<Vec> &w, const std::vector<double> &alpha, unsigned int p)
{
    const std::size_t m = w.size() - 1;  // edges
    const unsigned int a = p / 2;        // = ⌈(p−1)/2⌉
    const Eigen::Index d = w.front().size();
    std::vector<double> length(m);
    for (std::size_t e = 0; e < m; ++e)
        length[e] = (w[e + 1] - w[e]).norm();
    std::vector<double> radius(w.size(), 0.0);
    for (std::size_t j = 1; j < m; ++j)
        radius[j] = alpha[j] * std::min(length[j - 1], length[j]);

    std::vector<Vec> pts;
    CornerPolygon poly;
    auto add = [&](const Vec &q, int owner, int e1, int e2)
    {
        pts.push_back(q);
        poly.owner.push_back(owner);
        poly.edges.emplace_back(e1, e2);
    };
    add(w[0], -1, 0, -1);
    for (std::size_t e = 0; e < m; ++e)
    {
        const Vec dir = (w[e + 1] - w[e]) / length[e];
        const int ie = static_cast<int>(e);
        if (m == 1)
            for (unsigned int k = 1; k < p; ++k)
                add(w[0] + dir * length[0] * static_cast<double>(k) / static_cast<double>(p), -1, 0, -1);
        if (e >= 1)
            for (unsigned int k = 1; k <= a; ++k)
                add(w[e] + dir * radius[e] * static_cast<double>(k) / static_cast<double>(a), ie, ie, -1);
        if (e + 1 < m)
            for (unsigned int k = a; k >= 1; --k)
                add(w[e + 1] - dir * radius[e + 1] * static_cast<double>(k) / static_cast<double>(a), ie + 1, ie, -1);
        const bool interior = e + 1 < m;
        add(w[e + 1], interior ? ie + 1 : -1, ie, interior ? ie + 1 : -1);
    }
    poly.points.resize(d, static_cast<Eigen::Index>(pts.size()));
    for (std::size_t i = 0; i < pts.size(); ++i)
        poly.points.col(static_cast<Eigen::Index>(i)) = pts[i];
    return poly;
}

double distanceToSegment(const Vec &q, const Vec &a, const Vec &b)
{
    const Vec ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::min(1.0, std::max(0.0, (q - a).dot(ab) / len2)) : 0.0;
    return (a + t * ab - q).norm();
}

}  // namespace

/// One fit(): the waypoints (states and curve-space points), each corner's rounding, which waypoint edges are
/// known free, and the traced pieces of the last pass (reused while unchanged).
class SplineFitter::Run
{
public:
    Run(SplineFitter &fitter, bool probedEdges) : fitter_(fitter), checks_(fitter.checks_), probedEdges_(probedEdges) {}
    Run(const Run &) = delete;
    Run &operator=(const Run &) = delete;
    ~Run()
    {
        recyclePieces();  // the traces go back to the pool however fit() ends
    }

    /// Takes the waypoints (consecutive duplicates dropped); false when fewer than two remain.
    bool prepare(const std::vector<const ob::State *> &input)
    {
        const CurveSpace &space = fitter_.tracer_.space();
        for (const ob::State *s : input)
        {
            Vec p = space.pointOf(s, w_.empty() ? nullptr : &w_.back());  // SO2 values: the short way
            if (!w_.empty() && (p - w_.back()).norm() <= 1e-12)
                continue;
            w_.push_back(std::move(p));
            states_.push_back(s);
        }
        if (w_.size() < 2)
            return false;
        double polylineLength = 0.0;
        for (std::size_t i = 1; i < w_.size(); ++i)
            polylineLength += (w_[i] - w_[i - 1]).norm();
        if (space.workspace())
            fitter_.tracer_.setWorkspaceScale(polylineLength);
        degree_ = std::min(5u, std::max(3u, checks_.settings().segmentDegree));
        alpha_.assign(w_.size(), 0.5);
        edgeChecked_.assign(w_.size() - 1, probedEdges_ ? 0 : 1);
        maxWaypoints_ = 4 * w_.size() + 64;
        // A fit of probed waypoints that needs many repairs gives up, so the planner can try other waypoints.
        double jointLength = 0.0;
        for (std::size_t i = 1; i < states_.size(); ++i)
            jointLength += checks_.si()->distance(states_[i - 1], states_[i]);
        checksBefore_ = checks_.stats().checks;
        budget_ = static_cast<std::size_t>(kFitBudget * jointLength / checks_.segment()) + 512;
        return true;
    }

    bool overBudget() const
    {
        return probedEdges_ && checks_.stats().checks - checksBefore_ > budget_;
    }
    unsigned int degree() const
    {
        return degree_;
    }
    CornerPolygon polygon() const
    {
        return buildCornerPolygon(w_, alpha_, degree_);
    }

    /// Traces every piece of @p pw from the end of the last (a failing piece's successor starts at its end point,
    /// mapped afresh), reusing unchanged pieces. @p failing receives the pieces that fail, @p starts each piece's
    /// start state. False when the termination condition fired.
    bool tracePieces(const PiecewiseBezier &pw, StateList &store, std::vector<std::size_t> &failing,
                     std::vector<const ob::State *> &starts)
    {
        std::vector<Piece> traced(pw.segmentCount());
        starts.assign(pw.segmentCount(), nullptr);
        const ob::State *segmentStart = states_.front();
        for (std::size_t s = 0; s < pw.segmentCount(); ++s)
        {
            const BezierCurve &segment = pw.segment(s);
            Piece &c = traced[s];
            c.points = segment.controlPoints();
            c.start = segmentStart;
            starts[s] = segmentStart;
            c.trace = reusedTrace(c.points, segmentStart);
            if (!c.trace)
            {
                c.trace = fitter_.newTrace();
                // Probed first, as shaped curves are: a blocked piece is found in a few checks, and a free
                // one is completed in stretches where coarse certificates allow.
                fitter_.tracer_.trace(segment, nullptr, segmentStart, TraceMode::FirstFailure, false, *c.trace,
                                      checks_.probeStride());
                if (c.trace->ok())
                    fitter_.tracer_.completeProbe(segmentStart, *c.trace);
                if (c.trace->timedOut)
                    return false;
            }
            if (c.trace->ok())
                segmentStart = c.trace->last(segmentStart);
            else
            {
                failing.push_back(s);
                ob::State *join = store.push();
                const Vec end = segment.controlPoint(segment.controlPointCount() - 1);
                if (!fitter_.tracer_.space().stateOf(end, c.trace->last(segmentStart), join))
                    checks_.si()->copyState(join, c.trace->last(segmentStart));
                segmentStart = join;
            }
        }
        recyclePieces();
        pieces_ = std::move(traced);
        return true;
    }

    /// Every piece passes step by step: now the fine checks near witnesses, piece by piece. False when the
    /// termination condition fired.
    bool fineCheckPieces(const std::vector<const ob::State *> &starts, std::vector<std::size_t> &failing)
    {
        for (std::size_t s = 0; s < pieces_.size(); ++s)
        {
            checks_.fineVerify(starts[s], *pieces_[s].trace);
            if (pieces_[s].trace->timedOut)
                return false;
            if (!pieces_[s].trace->ok())
                failing.push_back(s);
        }
        return true;
    }

    /// The path: the first waypoint, then every piece's states.
    void assemble(StateList &pathOut)
    {
        pathOut.push(states_.front());
        for (Piece &c : pieces_)
            pathOut.splice(c.trace->states);
    }

    /// Corners to tighten (owners of points off the edge most of a failing piece's points lie on) and edges to
    /// split, with a failing state of the piece (nullptr: split in the middle). False when the fit gives up.
    bool repair(const CornerPolygon &poly, const std::vector<std::size_t> &failing, StateList &store)
    {
        std::set<std::size_t> tighten;
        std::map<std::size_t, const ob::State *> split;
        std::map<std::size_t, const ob::State *> badAtCorner;
        for (std::size_t s : failing)
            if (!plan(poly, s, tighten, split, badAtCorner))
                return false;
        tightenCorners(tighten, badAtCorner, split);
        return split.empty() || splitEdges(split, store);
    }

private:
    struct Piece
    {
        Eigen::MatrixXd points;
        const ob::State *start = nullptr;
        std::unique_ptr<Trace> trace;
    };

    /// The trace of an unchanged piece of the last pass that starts from the same state, or null.
    std::unique_ptr<Trace> reusedTrace(const Eigen::MatrixXd &points, const ob::State *start)
    {
        for (Piece &old : pieces_)
            if (old.trace && old.points.cols() == points.cols() && old.points == points &&
                (old.start == start || checks_.si()->equalStates(old.start, start)))
                return std::move(old.trace);
        return nullptr;
    }

    void recyclePieces()
    {
        for (Piece &c : pieces_)
            if (c.trace)
                fitter_.pool_.push_back(std::move(c.trace));
    }

    /// What failing piece @p s asks for: a straight piece on a waypoint edge splits the edge (once the edge
    /// itself is known free), a piece at a corner tightens the corners of its off-edge points.
    bool plan(const CornerPolygon &poly, std::size_t s, std::set<std::size_t> &tighten,
              std::map<std::size_t, const ob::State *> &split, std::map<std::size_t, const ob::State *> &badAtCorner)
    {
        const Trace &t = *pieces_[s].trace;
        const ob::State *bad = t.issueNodes.empty() ? nullptr : t.states[t.issueNodes.front().first];
        std::map<int, int> onEdge;
        for (std::size_t i = s; i <= s + degree_; ++i)
        {
            ++onEdge[poly.edges[i].first];
            if (poly.edges[i].second >= 0)
                ++onEdge[poly.edges[i].second];
        }
        int edge = -1;
        int most = 0;
        for (const auto &[e, count] : onEdge)
            if (count > most)
            {
                most = count;
                edge = e;
            }
        if (most == static_cast<int>(degree_ + 1))
        {
            // A straight piece on a waypoint edge: is the edge itself free?
            const auto e = static_cast<std::size_t>(edge);
            if (!edgeChecked_[e] && !fitter_.tracer_.space().workspace())  // workspace pieces do not follow joint edges
            {
                if (!checks_.lineValid(states_[e], states_[e + 1]))
                    return false;
                edgeChecked_[e] = 1;
            }
            split.emplace(e, bad);
            return true;
        }
        for (std::size_t i = s; i <= s + degree_; ++i)
        {
            const bool on = poly.edges[i].first == edge || poly.edges[i].second == edge;
            if (!on && poly.owner[i] > 0)
            {
                tighten.insert(static_cast<std::size_t>(poly.owner[i]));
                badAtCorner.emplace(static_cast<std::size_t>(poly.owner[i]), bad);
            }
        }
        return true;
    }

    /// Quarters each corner's rounding; a corner that fails even when tight has the polyline itself near it as
    /// the problem: its edges get split instead (at the failing state's side, or both in the middle).
    void tightenCorners(const std::set<std::size_t> &tighten, std::map<std::size_t, const ob::State *> &badAtCorner,
                        std::map<std::size_t, const ob::State *> &split)
    {
        const CurveSpace &space = fitter_.tracer_.space();
        for (std::size_t j : tighten)
        {
            alpha_[j] *= 0.25;
            if (alpha_[j] >= kAlphaMin)
                continue;
            alpha_[j] = 0.5;
            const ob::State *bad = badAtCorner[j];
            if (space.workspace() || !bad)
            {
                split.emplace(j - 1, nullptr);
                split.emplace(j, nullptr);
                continue;
            }
            const Vec q = space.pointOf(bad, &w_[j]);
            split.emplace(distanceToSegment(q, w_[j - 1], w_[j]) <= distanceToSegment(q, w_[j], w_[j + 1]) ? j - 1 : j,
                          bad);
        }
    }

    /// A new waypoint in each edge of @p split, last edge first; false when there would be too many or no free
    /// one is found.
    bool splitEdges(const std::map<std::size_t, const ob::State *> &split, StateList &store)
    {
        if (w_.size() + split.size() > maxWaypoints_)
            return false;
        const ob::SpaceInformation *si = checks_.si();
        for (auto it = split.rbegin(); it != split.rend(); ++it)
        {
            const std::size_t e = it->first;
            ob::State *inserted = store.push();
            char checked = edgeChecked_[e];
            if (fitter_.tracer_.space().workspace() || !it->second)
                // Workspace curves: the tool-point polyline is not the joint path; halving the joint
                // edge brings the two together.
                si->getStateSpace()->interpolate(states_[e], states_[e + 1], 0.5, inserted);
            else if (!fitter_.freeWaypoint(states_[e], states_[e + 1], it->second, inserted))
                return false;
            else
                checked = 1;  // both new edges were checked in full
            edgeChecked_[e] = checked;
            edgeChecked_.insert(edgeChecked_.begin() + static_cast<std::ptrdiff_t>(e + 1), checked);
            states_.insert(states_.begin() + static_cast<std::ptrdiff_t>(e + 1), inserted);
            w_.insert(w_.begin() + static_cast<std::ptrdiff_t>(e + 1),
                      fitter_.tracer_.space().pointOf(inserted, &w_[e]));
            alpha_.insert(alpha_.begin() + static_cast<std::ptrdiff_t>(e + 1), 0.5);
        }
        recyclePieces();
        pieces_.clear();
        return true;
    }

    SplineFitter &fitter_;
    const FineChecks &checks_;
    bool probedEdges_;
    std::vector<const ob::State *> states_;
    std::vector<Vec> w_;
    std::vector<double> alpha_;
    std::vector<char> edgeChecked_;
    std::vector<Piece> pieces_;
    unsigned int degree_ = 3;
    std::size_t maxWaypoints_ = 0;
    std::size_t checksBefore_ = 0;
    std::size_t budget_ = 0;
};

SplineFitter::SplineFitter(const FineChecks &checks, CurveTracer &tracer, ob::StateSampler &sampler, StateCache *cache)
  : checks_(checks), tracer_(tracer), sampler_(sampler), cache_(cache)
{
}

SplineFitter::~SplineFitter() = default;

std::unique_ptr<Trace> SplineFitter::newTrace()
{
    if (pool_.empty())
        return std::make_unique<Trace>(checks_.si(), cache_);
    std::unique_ptr<Trace> t = std::move(pool_.back());
    pool_.pop_back();
    return t;
}

bool SplineFitter::fit(const std::vector<const ob::State *> &input, StateList &store, PiecewiseBezier &curveOut,
                       StateList &pathOut, bool probedEdges)
{
    Run run(*this, probedEdges);
    if (!run.prepare(input))
        return false;
    for (unsigned int pass = 0; pass < kMaxPasses; ++pass)
    {
        if (checks_.ptc() || run.overBudget())
            return false;
        ++checks_.stats().repairPasses;
        const CornerPolygon poly = run.polygon();
        const PiecewiseBezier pw = BSpline::clampedUniform(run.degree(), poly.points).toPiecewiseBezier();
        std::vector<std::size_t> failing;
        std::vector<const ob::State *> starts;
        if (!run.tracePieces(pw, store, failing, starts))
            return false;
        if (failing.empty() && !run.fineCheckPieces(starts, failing))
            return false;
        if (failing.empty())
        {
            run.assemble(pathOut);
            curveOut = pw;
            return true;
        }
        if (!run.repair(poly, failing, store))
            return false;
    }
    return false;
}

bool SplineFitter::freeWaypoint(const ob::State *a, const ob::State *b, const ob::State *bad, ob::State *out) const
{
    const ob::SpaceInformation *si = checks_.si();
    for (double radius = checks_.jointStep(); radius <= si->getMaximumExtent() && !checks_.ptc(); radius *= 2.0)
        for (int k = 0; k < 12; ++k)
        {
            sampler_.sampleUniformNear(out, bad, radius);
            if (si->satisfiesBounds(out) && checks_.valid(out) && checks_.linesValid({{a, out}, {out, b}}))
                return true;
        }
    return false;
}

}  // namespace pathlab::planners::bezier
