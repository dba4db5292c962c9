#include "CurveTracer.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <set>
#include <string>

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

using Vec = Eigen::VectorXd;
using Step = FineChecks::Step;

/// The checking half of trace(): bounds, then checkStep() from the previous node when that one was
/// valid, else plain validity. Consecutive failing nodes of one kind form one issue. A probe pass
/// (stride > 1) checks the validity of every stride-th node and of the last one only.
class CurveTracer::NodeChecker
{
public:
    NodeChecker(const FineChecks &checks, const ob::State *start, TraceMode mode, bool fine, unsigned int stride,
                Trace &out)
      : checks_(checks), prev_(start), mode_(mode), fine_(fine), stride_(std::max(1u, stride)), out_(out)
    {
    }

    /// Checks the state just pushed onto the trace; false when the mode has seen what it needs.
    bool add(double lambda, NodeMap mapping)
    {
        out_.lambdas.push_back(lambda);
        out_.mapping.push_back(mapping);
        out_.valid.push_back(1);
        out_.fine.push_back(fine_ ? 1 : 0);
        out_.probed.push_back(0);
        out_.certified.push_back(0);
        if (stride_ > 1 && mapping == NodeMap::Ok && ++skipped_ < stride_)
        {
            pending_ = true;  // not checked in this pass
            return true;
        }
        skipped_ = 0;
        pending_ = false;
        return check(out_.states.size() - 1, mapping);
    }

    void finish(bool complete)
    {
        if (complete && pending_)
        {
            pending_ = false;
            check(out_.states.size() - 1, out_.mapping.back());
        }
        if (open_)
            close();
        out_.complete = complete;
    }

private:
    BezierFailureKind failureOf(std::size_t i, NodeMap mapping) const
    {
        const ob::State *s = out_.states[i];
        if (mapping == NodeMap::Unreachable)
            return BezierFailureKind::Unreachable;
        if (!checks_.si()->satisfiesBounds(s))
            return BezierFailureKind::OutOfBounds;
        if (stride_ > 1 || !prevValid_)
            return checks_.validNode(s, out_.certified[i]) ? BezierFailureKind::None : BezierFailureKind::Collision;
        const Step step = checks_.checkStep(prev_, s, fine_, &out_.certified[i]);
        if (step == Step::Rejected)
            return BezierFailureKind::InvalidMotion;
        if (step == Step::Invalid)
            return BezierFailureKind::Collision;
        return mapping == NodeMap::Jump ? BezierFailureKind::BranchJump : BezierFailureKind::None;
    }

    bool check(std::size_t i, NodeMap mapping)
    {
        const ob::State *s = out_.states[i];
        out_.valid[i] = 0;
        out_.probed[i] = stride_ > 1 ? 1 : 0;
        const BezierFailureKind kind = failureOf(i, mapping);
        if (kind == BezierFailureKind::None)
        {
            out_.valid[i] = 1;
            prev_ = s;
            prevValid_ = true;
            if (open_)
            {
                close();
                if (mode_ == TraceMode::FirstRun)
                    return false;
            }
            return true;
        }
        if (open_ && run_.kind != kind)
        {
            close();
            if (mode_ == TraceMode::FirstRun)
                return false;
        }
        if (!open_)
        {
            run_ = BezierCurveIssue{kind, out_.lambdas[i], out_.lambdas[i], 0, {}};
            runFirst_ = i;
            open_ = true;
        }
        run_.lambdaEnd = out_.lambdas[i];
        runLast_ = i;
        if (mode_ == TraceMode::FirstFailure)
        {
            close();
            return false;
        }
        // A valid node reached by an invalid motion (or by a jump) can start the next motion check.
        prevValid_ = kind == BezierFailureKind::InvalidMotion || kind == BezierFailureKind::BranchJump;
        if (prevValid_)
            prev_ = s;
        return true;
    }

    void close()
    {
        // A colliding run stands for an obstacle about as large as the run: its middle node, half its length.
        if (run_.kind == BezierFailureKind::Collision)
        {
            const double length = checks_.si()->distance(out_.states[runFirst_], out_.states[runLast_]);
            checks_.addWitness(out_.states[(runFirst_ + runLast_) / 2], 0.5 * length);
        }
        out_.issues.push_back(run_);
        out_.issueNodes.emplace_back(runFirst_, runLast_);
        open_ = false;
    }

    const FineChecks &checks_;
    const ob::State *prev_;
    bool prevValid_ = true;
    TraceMode mode_;
    bool fine_;
    unsigned int stride_;
    unsigned int skipped_ = 0;
    bool pending_ = false;
    Trace &out_;
    bool open_ = false;
    BezierCurveIssue run_;
    std::size_t runFirst_ = 0;
    std::size_t runLast_ = 0;
};

/// One trace(): the nodes of a curve, one after the other, each handed to a NodeChecker as it comes.
class CurveTracer::TraceRun
{
public:
    TraceRun(const CurveTracer &tracer, const BezierCurve &curve, const std::vector<double> *base,
             const ob::State *start, TraceMode mode, bool fine, Trace &out, unsigned int stride)
      : tracer_(tracer)
      , curve_(curve)
      , base_(base)
      , start_(start)
      , out_(out)
      , checker_(tracer.checks_, start, mode, fine, stride, out)
      , p_(tracer.point_)
    {
        p_.resize(curve.dimension());
        if (!base_)
            stepper_.emplace(curve, tracer.space_.workspace() ? tracer.workspaceStep_ : tracer.checks_.jointStep());
    }

    /// Joint curves: every node is the curve's point itself.
    void joint()
    {
        double lambda = 0.0;
        while (nextBase(lambda))
        {
            if (timedOut())
                return;
            if (!stepper_)
                curve_.evaluate(lambda, p_);
            tracer_.space_.stateOf(p_, nullptr, out_.states.push());
            if (!checker_.add(lambda, NodeMap::Ok))
                return;
        }
        checker_.finish(true);
    }

    /// Workspace curves: between base nodes, steps halved until consecutive configurations are at most one
    /// joint step apart.
    void workspace()
    {
        const ob::SpaceInformation *si = tracer_.si_;
        const ob::State *seed = start_;
        bool continuous = true;
        double lambda = base_ ? base_->front() : 0.0;
        double hint = kInf;
        double target = 0.0;
        while (nextBase(target))
        {
            while (lambda < target)
            {
                if (timedOut())
                    return;
                double next = std::min(target, lambda + hint);
                ob::State *state = out_.states.push();
                bool reached = false;
                bool jump = false;
                for (;;)
                {
                    curve_.evaluate(next, p_);
                    reached = tracer_.space_.stateOf(p_, seed, state);
                    if (!reached || !continuous || si->distance(seed, state) <= tracer_.checks_.jointStep())
                        break;
                    if (next - lambda <= 1e-9)
                    {
                        jump = true;
                        break;
                    }
                    next = lambda + 0.5 * (next - lambda);
                }
                if (!reached)
                {
                    si->copyState(state, seed);  // placeholder; an unreachable node never enters a path
                    lambda = target;
                    continuous = false;
                    hint = kInf;
                    if (!checker_.add(target, NodeMap::Unreachable))
                        return;
                    continue;
                }
                hint = continuous ? 2.0 * (next - lambda) : kInf;
                seed = state;
                continuous = true;
                lambda = next;
                if (!checker_.add(next, jump ? NodeMap::Jump : NodeMap::Ok))
                    return;
            }
        }
        checker_.finish(true);
    }

private:
    bool nextBase(double &lambda)
    {
        if (stepper_)
            return stepper_->next(lambda, p_);
        if (k_ >= base_->size())
            return false;
        lambda = (*base_)[k_++];
        return true;
    }

    bool timedOut()
    {
        if ((++counter_ & 7) != 0 || !tracer_.checks_.ptc())
            return false;
        out_.timedOut = true;
        checker_.finish(false);
        return true;
    }

    const CurveTracer &tracer_;
    const BezierCurve &curve_;
    const std::vector<double> *base_;
    const ob::State *start_;
    Trace &out_;
    NodeChecker checker_;
    Vec &p_;
    std::optional<BezierChordStepper> stepper_;
    std::size_t k_ = 1;
    std::size_t counter_ = 0;
};

/// One completeProbe(): the steps a probe pass skipped, node by node or in coarse-certified stretches.
class CurveTracer::ProbeCompletion
{
public:
    ProbeCompletion(const FineChecks &checks, const ob::State *start, Trace &t) : checks_(checks), t_(t), prev_(start)
    {
    }

    /// One node as a stride-1 trace checks it; false when the trace now fails there (or timed out).
    bool checkNode(std::size_t i)
    {
        if ((++checked_ & 7) == 0 && checks_.ptc())
        {
            t_.timedOut = true;
            t_.complete = false;
            return false;
        }
        const ob::SpaceInformation *si = checks_.si();
        const ob::State *s = t_.states[i];
        const bool known =
            t_.probed[i] && checks_.discreteValidator() && si->getStateSpace()->validSegmentCount(prev_, s) <= 1;
        if (!known)
        {
            const Step step =
                !si->satisfiesBounds(s) ? Step::Invalid : checks_.checkStep(prev_, s, false, &t_.certified[i]);
            if (step != Step::Ok || t_.mapping[i] == NodeMap::Jump)
            {
                const BezierFailureKind kind = t_.mapping[i] == NodeMap::Jump && step == Step::Ok ?
                                                   BezierFailureKind::BranchJump :
                                               step == Step::Rejected ? BezierFailureKind::InvalidMotion :
                                                                        BezierFailureKind::Collision;
                if (kind == BezierFailureKind::Collision)
                    checks_.addWitness(s);
                t_.failAt(i);
                t_.issues.back().kind = kind;
                return false;
            }
        }
        prev_ = s;
        return true;
    }

    void nodeByNode()
    {
        for (std::size_t i = 0; i < t_.states.size(); ++i)
            if (!checkNode(i))
                return;
    }

    /// Stretches of @p stretch nodes; a stretch whose polyline from the anchor (the last node passed) is at most
    /// 2 @p coarse long, with both ends coarse-certified, passes without further checks. In clutter, where coarse
    /// balls rarely fit, a failed attempt is followed by 1, 2, 4 or 8 stretches checked node by node without
    /// trying, so trying costs at most about one check per few stretches.
    void inStretches(double coarse, std::size_t stretch)
    {
        const std::size_t n = t_.states.size();
        bool anchorKnown = false, anchorCertified = false;  // about `prev_`, the last node passed
        unsigned int backoff = 0, pause = 0;
        for (std::size_t i = 0; i < n;)
        {
            const std::size_t j = std::min(i + stretch, n) - 1;
            bool endCertified = false, endKnown = false;
            if (pause > 0)
            {
                --pause;
                if (!checkNodes(i, j))
                    return;
                anchorKnown = false;
                i = j + 1;
                continue;
            }
            if (!anchorKnown)
            {
                anchorCertified = coarseCertified(prev_);
                anchorKnown = true;
            }
            if (anchorCertified && withinCoarseReach(i, j, coarse))
            {
                endCertified = coarseCertified(t_.states[j]);
                endKnown = true;
            }
            if (anchorCertified && endCertified)
            {
                for (std::size_t k = i; k <= j; ++k)
                {
                    t_.valid[k] = 1;
                    t_.fine[k] = 1;  // the steps are valid all along: no fine checks either
                }
                t_.certified[j] = 1;  // its coarse ball holds its fine one
                prev_ = t_.states[j];
                backoff = 0;
            }
            else
            {
                if (!checkNodes(i, j))
                    return;
                pause = backoff = std::min(8u, std::max(1u, 2 * backoff));
            }
            anchorKnown = endKnown;
            anchorCertified = endCertified;
            i = j + 1;
        }
    }

private:
    bool checkNodes(std::size_t first, std::size_t last)
    {
        for (std::size_t k = first; k <= last; ++k)
            if (!checkNode(k))
                return false;
        return true;
    }

    /// The polyline from the anchor through nodes first…last is at most 2 @p coarse long and its end is within
    /// the bounds. Workspace curves: a branch jump or an unreachable node is never skipped.
    bool withinCoarseReach(std::size_t first, std::size_t last, double coarse) const
    {
        const ob::SpaceInformation *si = checks_.si();
        double length = 0.0;
        const ob::State *a = prev_;
        for (std::size_t k = first; k <= last && length <= 2.0 * coarse; ++k)
        {
            length += t_.mapping[k] == NodeMap::Ok ? si->distance(a, t_.states[k]) : kInf;
            a = t_.states[k];
        }
        return length <= 2.0 * coarse && si->satisfiesBounds(t_.states[last]);
    }

    bool coarseCertified(const ob::State *s) const
    {
        ++checks_.stats().checks;
        return checks_.certifier()->certifyCoarse(s);
    }

    const FineChecks &checks_;
    Trace &t_;
    const ob::State *prev_;
    std::size_t checked_ = 0;
};

CurveTracer::CurveTracer(const FineChecks &checks, const ToolKinematics *kinematics)
  : checks_(checks), si_(checks.si()), space_(checks.si(), kinematics)
{
}

void CurveTracer::setCurveSpace(const ToolKinematics *kinematics)
{
    space_ = CurveSpace(si_, kinematics);
}

void CurveTracer::setWorkspaceScale(double length)
{
    workspaceStep_ = std::max(1e-9, length) / std::max(2u, checks_.settings().nodes);
}

void CurveTracer::trace(const BezierCurve &curve, const std::vector<double> *base, const ob::State *start,
                        TraceMode mode, bool fine, Trace &out, unsigned int stride) const
{
    out.reset();
    TraceRun run(*this, curve, base, start, mode, fine, out, stride);
    if (space_.workspace())
        run.workspace();
    else
        run.joint();
}

void CurveTracer::completeProbe(const ob::State *start, Trace &t) const
{
    t.fine.resize(t.states.size(), 0);
    t.certified.resize(t.states.size(), 0);
    ProbeCompletion completion(checks_, start, t);
    const ValidityCertifier *certifier = checks_.certifier();
    const double coarse =
        certifier && checks_.fineChecksOn() && checks_.discreteValidator() ? certifier->coarseRadius() : 0.0;
    const auto stretch = static_cast<std::size_t>(coarse > 0.0 ? 2.0 * coarse / checks_.jointStep() : 0.0);
    if (stretch < 2)
        completion.nodeByNode();
    else
        completion.inStretches(coarse, stretch);
}

void CurveTracer::refineIssues(const BezierCurve &curve, const ob::State *start, double lambda0, Trace &t) const
{
    StateList scratch(si_);
    ob::State *probe = scratch.push();
    for (std::size_t k = 0; k < t.issues.size(); ++k)
    {
        BezierCurveIssue &issue = t.issues[k];
        const auto [first, last] = t.issueNodes[k];
        if (issue.kind == BezierFailureKind::InvalidMotion || issue.kind == BezierFailureKind::BranchJump)
        {
            issue.lambdaBegin = first == 0 ? lambda0 : t.lambdas[first - 1];
            continue;
        }
        auto bad = [&](double lambda, const ob::State *seed)
        {
            Vec p = curve.evaluate(lambda);
            if (!space_.stateOf(p, seed, probe))
                return issue.kind == BezierFailureKind::Unreachable;
            if (issue.kind == BezierFailureKind::Unreachable)
                return false;
            if (issue.kind == BezierFailureKind::OutOfBounds)
                return !si_->satisfiesBounds(probe);
            return !si_->isValid(probe);
        };
        // Entry: between the last good node before the run (or the start) and the first bad node.
        if (first == 0 || t.valid[first - 1])
        {
            const ob::State *seed = first == 0 ? start : t.states[first - 1];
            double good = first == 0 ? lambda0 : t.lambdas[first - 1];
            double badLambda = t.lambdas[first];
            for (int i = 0; i < 40 && badLambda - good > 1e-9; ++i)
            {
                const double mid = 0.5 * (good + badLambda);
                (bad(mid, seed) ? badLambda : good) = mid;
            }
            issue.lambdaBegin = badLambda;
        }
        // Exit: between the last bad node and the next good one.
        if (last + 1 < t.states.size() && t.valid[last + 1])
        {
            const ob::State *seed = t.states[last + 1];
            double badLambda = t.lambdas[last];
            double good = t.lambdas[last + 1];
            for (int i = 0; i < 40 && good - badLambda > 1e-9; ++i)
            {
                const double mid = 0.5 * (good + badLambda);
                (bad(mid, seed) ? badLambda : good) = mid;
            }
            issue.lambdaEnd = badLambda;
        }
        const CollisionDescriber *describer = checks_.describer();
        if (issue.kind == BezierFailureKind::Collision && describer)
        {
            std::set<std::string> seen;
            std::string names;
            const std::size_t count = last - first + 1;
            const std::size_t stride = std::max<std::size_t>(1, count / 16);
            for (std::size_t i = first; i <= last; i += stride)
            {
                const std::string name = describer->describeCollision(t.states[i]);
                if (!name.empty() && seen.insert(name).second)
                    names += (names.empty() ? "" : ", ") + name;
            }
            issue.obstacle = names;
        }
    }
}

bool CurveTracer::closeToGoal(StateList &path, const ob::State *goalState, const ob::Goal *goal) const
{
    const ob::State *last = path.back();
    if (goal->isSatisfied(last))
        return true;
    if (!goalState)
        return false;
    const double d = si_->distance(last, goalState);
    const auto steps = static_cast<std::size_t>(std::ceil(d / checks_.jointStep()));
    StateList tail(si_);
    const ob::State *prev = last;
    for (std::size_t i = 1; i <= steps; ++i)
    {
        ob::State *s = tail.push();
        si_->getStateSpace()->interpolate(last, goalState, static_cast<double>(i) / static_cast<double>(steps), s);
        if (!checks_.fineMotion(prev, s))
            return false;
        prev = s;
    }
    for (std::size_t i = 0; i < tail.size(); ++i)
        path.push(tail[i]);
    return goal->isSatisfied(path.back());
}

}  // namespace pathlab::planners::bezier
