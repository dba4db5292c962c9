#pragma once
// Stage 1 of the Bezier planner: one Bézier curve, shaped from the straight start–goal curve around what it
// hits.

#include <optional>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/StateSampler.h>

#include "CurveTracer.h"
#include "FineChecks.h"
#include "StateList.h"
#include "Trace.h"
#include "pathlab/planners/BezierCurve.h"

namespace pathlab::planners::bezier
{

/// Where the straight start–goal curve failed first, for the detour (stage 2a).
struct StraightCurveFailure
{
    explicit StraightCurveFailure(const ompl::base::SpaceInformation *si) : store(si) {}
    StateList store;
    ompl::base::State *around = nullptr;  ///< the failing run's middle node (or the last mapped one before it)
    double run = 0.0;                     ///< the run's joint-space length
};

/// Shapes one Bézier curve from the straight start–goal curve. Each iteration takes the first failing
/// λ interval of the best curve so far and proposes pushes: free states sampled around the failure in
/// rings of doubling radius, each moving the interior control points (least-norm change weighted by their
/// Bernstein values at the interval's middle) so the curve passes through it. Candidates are scored by
/// how late and how short their first failure is; the best one replaces the curve if it is better,
/// otherwise the degree goes up. Every curve is first probed at every probe-stride-th node (validity
/// only); only a curve that passes is traced step by step, then fine-checked near witnesses. Shaping
/// stops once it has spent shaping_budget times the straight curve's checks, so when one curve cannot do
/// it the planner moves on to the waypoint search quickly.
class CurveShaper
{
public:
    CurveShaper(FineChecks &checks, CurveTracer &tracer, ompl::base::StateSampler &sampler, StateCache *cache);

    /// True with the shaped curve and its trace (nodes after @p start) when one curve is free.
    bool shape(const ompl::base::State *start, const ompl::base::State *goal, BezierCurve &curveOut, Trace &traceOut);

    /// Where the straight curve failed; around is null when it did not (it was free, or timed out).
    const StraightCurveFailure &straightFailure() const
    {
        return straight_;
    }

private:
    static constexpr double kMaxStretch = 2.5;  // shaped curves at most 2.5 times the straight one

    /// What one shaping round's candidates came to.
    enum class Round
    {
        Solved,    ///< a candidate is free: it is in curveOut and traceOut
        TimedOut,  ///< the termination condition fired while checking one
        Scored,    ///< the best failing candidate is in chosen (score in chosenScore)
        Empty      ///< no candidate
    };
    struct Candidates
    {
        std::optional<BezierCurve> chosen;
        double chosenScore = -kInf;
        Trace &chosenTrace;
        Trace &candidateTrace;
    };

    /// Probe, step-by-step completion and fine checks of a candidate, each only if the last passed.
    void evaluate(const ompl::base::State *start, const BezierCurve &curve, Trace &t) const;
    /// Up to 6 pushes of @p best (whose first failing interval is traceOut's) towards free states sampled around
    /// the failure, one per ring of doubling radius.
    Round propose(const ompl::base::State *start, const BezierCurve &best, unsigned int stalls, double lineLength,
                  BezierCurve &curveOut, Trace &traceOut, Candidates &candidates);
    bool withinBudget() const
    {
        return checks_.stats().checks - budgetStart_ < budget_;
    }
    void rememberStraightFailure(const ompl::base::State *start, const Trace &t);
    /// Moves the interior control points so the curve moves by exactly @p d at each of @p lambdas.
    void push(BezierCurve &curve, std::vector<double> lambdas, const Eigen::VectorXd &d) const;
    /// Shaping progress: the later the first failure starts and the shorter it is, the better.
    static double score(const Trace &t);
    /// Length of the polyline through @p count + 1 points of @p curve uniform in λ (a lower bound of the arc
    /// length, for cheap comparisons).
    double polylineLength(const BezierCurve &curve, int count) const;

    FineChecks &checks_;
    CurveTracer &tracer_;
    ompl::base::StateSampler &sampler_;
    StateCache *cache_;
    StraightCurveFailure straight_;
    StateList scratch_;
    ompl::base::State *sample_ = nullptr;
    std::size_t budgetStart_ = 0;
    std::size_t budget_ = 0;
    mutable Eigen::VectorXd a_, b_;  // scratch of polylineLength()
};

}  // namespace pathlab::planners::bezier
