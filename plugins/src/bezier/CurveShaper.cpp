#include "CurveShaper.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/Cholesky>

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

using Vec = Eigen::VectorXd;

CurveShaper::CurveShaper(FineChecks &checks, CurveTracer &tracer, ob::StateSampler &sampler, StateCache *cache)
  : checks_(checks), tracer_(tracer), sampler_(sampler), cache_(cache), straight_(checks.si()), scratch_(checks.si())
{
}

void CurveShaper::evaluate(const ob::State *start, const BezierCurve &curve, Trace &t) const
{
    tracer_.trace(curve, nullptr, start, TraceMode::FirstRun, false, t, checks_.probeStride());
    if (t.ok())
        tracer_.completeProbe(start, t);
    if (t.ok())
        checks_.fineVerify(start, t);
}

bool CurveShaper::shape(const ob::State *start, const ob::State *goal, BezierCurve &curveOut, Trace &traceOut)
{
    const BezierSettings &settings = checks_.settings();
    const CurveSpace &space = tracer_.space();
    const Vec s = space.pointOf(start);
    const Vec g = space.pointOf(goal, &s);  // SO2 values: the short way from the start
    BezierCurve best = BezierCurve::line(s, g);
    if (space.workspace())
        tracer_.setWorkspaceScale((g - s).norm());
    // The straight curve: probed, traced, and when free fine-checked everywhere (nothing else was checked
    // around it; still the cheapest solution there is).
    tracer_.trace(best, nullptr, start, TraceMode::FirstRun, false, traceOut, checks_.probeStride());
    if (traceOut.ok())
        tracer_.completeProbe(start, traceOut);
    if (traceOut.ok())
        checks_.fineVerify(start, traceOut, true);
    if (!traceOut.issues.empty())
        rememberStraightFailure(start, traceOut);
    if (traceOut.ok())
    {
        curveOut = best;
        return true;
    }
    if (traceOut.timedOut || traceOut.issues.empty() || settings.maxIterations == 0 || !(settings.shapingBudget > 0.0))
        return false;
    // Budget: shaping_budget times the straight curve's checks (its length in checkMotion() steps).
    // Workspace curves: the nodes mapped so far, extrapolated over the whole curve.
    const double lineChecks = std::max(16.0, space.workspace() ? static_cast<double>(traceOut.states.size()) /
                                                                     std::max(1e-3, traceOut.lambdas.back()) :
                                                                 (g - s).norm() / checks_.jointStep());
    budget_ = static_cast<std::size_t>(settings.shapingBudget * lineChecks);
    budgetStart_ = checks_.stats().checks;
    const double lineLength = std::max(1e-12, (g - s).norm());
    double bestScore = score(traceOut);
    Trace candidateTrace(checks_.si(), cache_);
    Trace chosenTrace(checks_.si(), cache_);
    unsigned int stalls = 0;
    if (!sample_)
        sample_ = scratch_.push();
    for (unsigned int iteration = 0; iteration < settings.maxIterations && withinBudget() && !checks_.ptc();
         ++iteration)
    {
        ++checks_.stats().shapingIterations;
        // Cubic at least (two interior points to bend with); one degree more after each failed round.
        if (best.degree() < 3)
            best = best.elevated(std::min(3u, std::max(settings.maxDegree, 2u)) - best.degree());
        else if (stalls > 0 && best.degree() < settings.maxDegree)
            best = best.elevated();
        if (best.degree() < 2)
            return false;
        Candidates candidates{std::nullopt, -kInf, chosenTrace, candidateTrace};
        switch (propose(start, best, stalls, lineLength, curveOut, traceOut, candidates))
        {
            case Round::Solved:
                return true;
            case Round::TimedOut:
            case Round::Empty:
                return false;
            case Round::Scored:
                break;
        }
        if (candidates.chosenScore > bestScore + 1e-9)
        {
            best = std::move(*candidates.chosen);
            bestScore = candidates.chosenScore;
            std::swap(traceOut, chosenTrace);
            stalls = 0;
        }
        else if (++stalls > 2 && best.degree() >= settings.maxDegree)
            break;
    }
    return false;
}

CurveShaper::Round CurveShaper::propose(const ob::State *start, const BezierCurve &best, unsigned int stalls,
                                        double lineLength, BezierCurve &curveOut, Trace &traceOut,
                                        Candidates &candidates)
{
    const ob::SpaceInformation *si = checks_.si();
    const ob::PlannerTerminationCondition &ptc = checks_.ptc();
    const CurveSpace &space = tracer_.space();
    const BezierCurveIssue &issue = traceOut.issues.front();
    const auto [first, last] = traceOut.issueNodes.front();
    const double lambda = 0.5 * (issue.lambdaBegin + issue.lambdaEnd);
    const Vec p = best.evaluate(lambda);
    // The state to sample around: the run's middle node, or the last mapped one before it.
    const std::size_t mid = (first + last) / 2;
    const ob::State *around = traceOut.states[mid];
    if (traceOut.mapping[mid] != NodeMap::Ok)
        around = first == 0 ? start : traceOut.states[first - 1];
    const double runLength = (best.evaluate(issue.lambdaEnd) - best.evaluate(issue.lambdaBegin)).norm();
    double radius = std::max(2.0 * checks_.jointStep(), space.workspace() ? 0.0 : 0.5 * runLength);
    const double limit = 2.0 * si->getMaximumExtent();
    int count = 0;
    for (int ring = 0; ring < 10 && count < 6 && radius <= limit && withinBudget() && !ptc; ++ring, radius *= 2.0)
        for (int k = 0; k < 8 && count < 6 && !ptc; ++k)
        {
            sampler_.sampleUniformNear(sample_, around, radius);
            if (!si->satisfiesBounds(sample_) || !checks_.valid(sample_))
                continue;
            ++count;
            BezierCurve candidate = best;
            push(candidate, {issue.lambdaBegin, lambda, issue.lambdaEnd},
                 (space.pointOf(sample_, &p) - p) * (1.25 + 0.25 * stalls));
            // A curve much longer than the straight one costs more to check than a detour; rings only grow
            // from here.
            if (polylineLength(candidate, 8) > kMaxStretch * lineLength)
                return candidates.chosen ? Round::Scored : Round::Empty;
            evaluate(start, candidate, candidates.candidateTrace);
            if (candidates.candidateTrace.timedOut)
                return Round::TimedOut;
            if (candidates.candidateTrace.ok())
            {
                curveOut = candidate;
                std::swap(traceOut, candidates.candidateTrace);
                return Round::Solved;
            }
            const double candidateScore = score(candidates.candidateTrace);
            if (candidateScore > candidates.chosenScore)
            {
                candidates.chosenScore = candidateScore;
                candidates.chosen = std::move(candidate);
                std::swap(candidates.chosenTrace, candidates.candidateTrace);
            }
            break;  // one candidate per ring: spread the proposals over the scales
        }
    return candidates.chosen ? Round::Scored : Round::Empty;
}

void CurveShaper::rememberStraightFailure(const ob::State *start, const Trace &t)
{
    const ob::SpaceInformation *si = checks_.si();
    const auto [first, last] = t.issueNodes.front();
    const std::size_t mid = (first + last) / 2;
    const ob::State *before = first == 0 ? start : t.states[first - 1];
    const ob::State *after = t.states[std::min(last + 1, t.states.size() - 1)];
    if (!straight_.around)
        straight_.around = straight_.store.push();
    si->copyState(straight_.around, t.mapping[mid] == NodeMap::Ok ? t.states[mid] : before);
    straight_.run = si->distance(before, after);
    checks_.learnObstacleThickness(straight_.run);
}

double CurveShaper::polylineLength(const BezierCurve &curve, int count) const
{
    a_.resize(curve.dimension());
    b_.resize(curve.dimension());
    curve.evaluate(0.0, a_);
    double length = 0.0;
    for (int k = 1; k <= count; ++k)
    {
        curve.evaluate(static_cast<double>(k) / count, b_);
        length += (b_ - a_).norm();
        a_.swap(b_);
    }
    return length;
}

double CurveShaper::score(const Trace &t)
{
    if (t.ok())
        return kInf;
    const BezierCurveIssue &issue = t.issues.front();
    return issue.lambdaBegin - 0.5 * (issue.lambdaEnd - issue.lambdaBegin);
}

/// δ_i = w_i d, w = Bᵀ (B Bᵀ)⁻¹ 1 with B_ji = B_i(λ_j) over the interior control points i = 1 … n−1: the failing
/// run's ends and middle all shift by d (the whole run moves, not just one point), with the least total change.
/// With fewer interior points than parameters only the middle one is matched.
void CurveShaper::push(BezierCurve &curve, std::vector<double> lambdas, const Vec &d) const
{
    const unsigned int n = curve.degree();
    if (n < 2)
        return;
    const auto interior = static_cast<Eigen::Index>(n - 1);
    std::sort(lambdas.begin(), lambdas.end());
    lambdas.erase(
        std::unique(lambdas.begin(), lambdas.end(), [](double a, double b) { return std::abs(a - b) < 1e-6; }),
        lambdas.end());
    if (static_cast<Eigen::Index>(lambdas.size()) > interior)
        lambdas = {lambdas[lambdas.size() / 2]};
    const auto m = static_cast<Eigen::Index>(lambdas.size());
    Eigen::MatrixXd B(m, interior);
    for (Eigen::Index j = 0; j < m; ++j)
        B.row(j) = bernsteinBasis(n, lambdas[static_cast<std::size_t>(j)]).segment(1, interior).transpose();
    const Eigen::MatrixXd gram = B * B.transpose() + 1e-12 * Eigen::MatrixXd::Identity(m, m);
    const Eigen::VectorXd w = B.transpose() * gram.ldlt().solve(Eigen::VectorXd::Ones(m));
    for (Eigen::Index i = 0; i < interior; ++i)
    {
        Vec q = curve.controlPoint(static_cast<std::size_t>(i + 1)) + w[i] * d;
        tracer_.space().clamp(q);
        curve.setControlPoint(static_cast<std::size_t>(i + 1), q);
    }
}

}  // namespace pathlab::planners::bezier
