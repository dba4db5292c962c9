#include "pathlab/planners/Bezier.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <utility>

#include <Eigen/Cholesky>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>

namespace pathlab::planners {

CollisionDescriber::~CollisionDescriber() = default;

const char *toString(BezierFailureKind kind)
{
    switch (kind)
    {
        case BezierFailureKind::None:
            return "none";
        case BezierFailureKind::InvalidInput:
            return "invalid input";
        case BezierFailureKind::StartMismatch:
            return "start mismatch";
        case BezierFailureKind::GoalMismatch:
            return "goal mismatch";
        case BezierFailureKind::Collision:
            return "collision";
        case BezierFailureKind::OutOfBounds:
            return "out of bounds";
        case BezierFailureKind::InvalidMotion:
            return "invalid motion";
        case BezierFailureKind::Unreachable:
            return "unreachable";
        case BezierFailureKind::BranchJump:
            return "branch jump";
        case BezierFailureKind::Timeout:
            return "timeout";
        case BezierFailureKind::NoPath:
            return "no path";
    }
    return "unknown";
}

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Vec = Eigen::VectorXd;

/// Adds the lifetime of the scope to a stats counter (seconds).
class ScopedTimer
{
public:
    explicit ScopedTimer(double &total) : total_(total), start_(std::chrono::steady_clock::now())
    {
    }
    ScopedTimer(const ScopedTimer &) = delete;
    ScopedTimer &operator=(const ScopedTimer &) = delete;
    ~ScopedTimer()
    {
        total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    }

private:
    double &total_;
    std::chrono::steady_clock::time_point start_;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// States allocated from one SpaceInformation and freed with the list (allocState/freeState, no new/delete).
class StateList
{
public:
    explicit StateList(const ob::SpaceInformation *si) : si_(si)
    {
    }
    StateList(const StateList &) = delete;
    StateList &operator=(const StateList &) = delete;
    StateList(StateList &&other) noexcept : si_(other.si_), states_(std::move(other.states_))
    {
        other.states_.clear();
    }
    StateList &operator=(StateList &&other) noexcept
    {
        if (this != &other)
        {
            clear();
            si_ = other.si_;
            states_ = std::move(other.states_);
            other.states_.clear();
        }
        return *this;
    }
    ~StateList()
    {
        clear();
    }

    ob::State *push()
    {
        if (states_.size() == states_.capacity())  // grow first, so push_back cannot throw and leak the state
            states_.reserve(std::max<std::size_t>(16, 2 * states_.capacity()));
        states_.push_back(si_->allocState());
        return states_.back();
    }
    ob::State *push(const ob::State *state)
    {
        ob::State *copy = push();
        si_->copyState(copy, state);
        return copy;
    }
    void clear()
    {
        for (ob::State *s : states_)
            si_->freeState(s);
        states_.clear();
    }
    /// Moves all of @p other's states to the end of this list (no copies).
    void splice(StateList &other)
    {
        states_.reserve(states_.size() + other.states_.size());
        states_.insert(states_.end(), other.states_.begin(), other.states_.end());
        other.states_.clear();
    }
    /// Hands the states over to the caller (e.g. a PathGeometric, which frees its states).
    std::vector<ob::State *> release()
    {
        std::vector<ob::State *> out;
        out.swap(states_);
        return out;
    }
    std::size_t size() const
    {
        return states_.size();
    }
    bool empty() const
    {
        return states_.empty();
    }
    ob::State *operator[](std::size_t i) const
    {
        return states_[i];
    }
    ob::State *back() const
    {
        return states_.back();
    }

private:
    const ob::SpaceInformation *si_;
    std::vector<ob::State *> states_;
};

/// Where control points live: the joint values of a RealVectorStateSpace, or the tool points of
/// ToolKinematics (then nodes become states through inverse kinematics seeded with the previous node).
class CurveSpace
{
public:
    CurveSpace(const ob::SpaceInformation *si, const ToolKinematics *kinematics) : si_(si), kinematics_(kinematics)
    {
        if (kinematics_)
            dimension_ = kinematics_->workspaceDimension() <= 2 ? 2u : 3u;
        else
        {
            dimension_ = si_->getStateDimension();
            const auto &bounds = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
            low_ = Eigen::Map<const Vec>(bounds.low.data(), dimension_);
            high_ = Eigen::Map<const Vec>(bounds.high.data(), dimension_);
        }
    }

    bool workspace() const
    {
        return kinematics_ != nullptr;
    }
    unsigned int dimension() const
    {
        return dimension_;
    }

    Vec pointOf(const ob::State *state) const
    {
        if (kinematics_)
            return kinematics_->forward(state).head(dimension_);
        return Eigen::Map<const Vec>(state->as<ob::RealVectorStateSpace::StateType>()->values, dimension_);
    }

    /// Joint curves: the point's values, exactly. Workspace curves: inverse kinematics nearest to @p seed.
    bool stateOf(const Eigen::Ref<const Vec> &point, const ob::State *seed, ob::State *out) const
    {
        if (kinematics_)
        {
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            p.head(dimension_) = point;
            return kinematics_->inverse(p, seed, out);
        }
        Eigen::Map<Vec>(out->as<ob::RealVectorStateSpace::StateType>()->values, dimension_) = point;
        return true;
    }

    /// Joint curves: clamps a control point into the bounds. A curve lies in the convex hull of its control
    /// points and the bounds are a box, so a curve with clamped control points never leaves the bounds.
    void clamp(Eigen::Ref<Vec> point) const
    {
        if (!kinematics_)
            point = point.cwiseMax(low_).cwiseMin(high_);
    }

private:
    const ob::SpaceInformation *si_;
    const ToolKinematics *kinematics_;
    unsigned int dimension_ = 0;
    Vec low_, high_;
};

enum class NodeMap : char
{
    Ok,
    Unreachable,
    Jump
};

enum class TraceMode
{
    FirstFailure,  // stop at the first failing node (repair: only "does it fail" matters)
    FirstRun,      // stop when the first failing run ends (shaping: where and how long)
    Full           // everything (paper's mode: report every interval)
};

/// A curve walked node by node: the states after the start state, and what was found.
struct Trace
{
    explicit Trace(const ob::SpaceInformation *si) : states(si)
    {
    }
    StateList states;
    std::vector<double> lambdas;
    std::vector<NodeMap> mapping;
    std::vector<char> valid;
    std::vector<BezierCurveIssue> issues;
    std::vector<std::pair<std::size_t, std::size_t>> issueNodes;  // first and last node of each issue
    bool complete = false;
    bool timedOut = false;

    bool ok() const
    {
        return complete && issues.empty();
    }
    const ob::State *last(const ob::State *start) const
    {
        return states.empty() ? start : states.back();
    }
    void reset()
    {
        states.clear();
        lambdas.clear();
        mapping.clear();
        valid.clear();
        issues.clear();
        issueNodes.clear();
        complete = false;
        timedOut = false;
    }
};

struct Motion
{
    ob::State *state = nullptr;
    Motion *parent = nullptr;
    const ob::State *root = nullptr;
    std::vector<Motion *> children;
    bool checked = false;  // the motion from the parent has been checked (lazy search)
};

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
    auto add = [&](const Vec &q, int owner, int e1, int e2) {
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
                add(w[e + 1] - dir * radius[e + 1] * static_cast<double>(k) / static_cast<double>(a), ie + 1, ie,
                    -1);
        const bool interior = e + 1 < m;
        add(w[e + 1], interior ? ie + 1 : -1, ie, interior ? ie + 1 : -1);
    }
    poly.points.resize(d, static_cast<Eigen::Index>(pts.size()));
    for (std::size_t i = 0; i < pts.size(); ++i)
        poly.points.col(static_cast<Eigen::Index>(i)) = pts[i];
    return poly;
}

/// The planning machinery of one solve() or smoothPath() call.
class Engine
{
public:
    Engine(const ob::Planner &planner, const ob::SpaceInformationPtr &si, const BezierSettings &settings,
           const ToolKinematics *kinematics, ob::StateSampler &sampler,
           const ob::PlannerTerminationCondition &ptc, BezierStats &stats)
      : planner_(planner)
      , si_(si.get())
      , settings_(settings)
      , space_(si.get(), kinematics)
      , sampler_(sampler)
      , ptc_(ptc)
      , stats_(stats)
    {
        const ob::StateSpacePtr &ss = si_->getStateSpace();
        jointStep_ = std::max(1e-12, 0.999 * std::min(1.0, std::max(1e-3, settings_.resolution)) *
                                         ss->getLongestValidSegmentLength() /
                                         std::max(1u, ss->getValidSegmentCountFactor()));
        fineSpacing_ = ss->getLongestValidSegmentLength() / std::max(1u, settings_.checkSubsteps);
        probe_ = scratch_.push();
        describer_ = dynamic_cast<const CollisionDescriber *>(si_->getStateValidityChecker().get());
        range_ = settings_.range;
        if (!(range_ > 0.0))
            range_ = 0.2 * si_->getMaximumExtent();  // what ompl::tools::SelfConfig picks for RRT-Connect
    }

    const CurveSpace &space() const
    {
        return space_;
    }
    double jointStep() const
    {
        return jointStep_;
    }
    void setWorkspaceScale(double length)
    {
        workspaceStep_ = std::max(1e-9, length) / std::max(2u, settings_.nodes);
    }

    enum class Step
    {
        Ok,
        Rejected,  // the motion validator says no, though the sampled states are valid
        Invalid    // a state on the motion is invalid
    };

    /// checkMotion(a, b); then, when @p fine and check_substeps > 1, the interior points a + (b − a)·j/n with
    /// n = ⌈|ab| / (L / check_substeps)⌉ (L: the space's longest valid segment). Paths pass the same test run
    /// check_substeps times finer than the space's resolution, which matters where a curve grazes an obstacle.
    Step checkStep(const ob::State *a, const ob::State *b, bool fine) const
    {
        if (!si_->checkMotion(a, b))
            return si_->isValid(b) ? Step::Rejected : Step::Invalid;
        if (!fine || settings_.checkSubsteps <= 1)
            return Step::Ok;
        const auto n = static_cast<unsigned int>(std::ceil(si_->distance(a, b) / fineSpacing_));
        for (unsigned int j = 1; j < n; ++j)
        {
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(n), probe_);
            if (!si_->isValid(probe_))
                return Step::Invalid;
        }
        return Step::Ok;
    }
    bool fineMotion(const ob::State *a, const ob::State *b) const
    {
        return checkStep(a, b, true) == Step::Ok;
    }

    /// The paper's partition: `nodes` parameters uniform in λ (or arc length); joint curves are densified
    /// between them so that each straight step is one checkMotion() step.
    std::vector<double> paperNodes(const BezierCurve &curve) const
    {
        const std::size_t count = std::max(2u, settings_.nodes);
        std::vector<double> partition = settings_.arcLengthNodes ? curve.arcLengthParameters(count)
                                                                 : BezierCurve::uniformParameters(count);
        if (space_.workspace())
            return partition;
        std::vector<double> nodes{partition.front()};
        for (std::size_t k = 1; k < partition.size(); ++k)
        {
            const std::vector<double> piece = curve.chordParameters(jointStep_, partition[k - 1], partition[k]);
            nodes.insert(nodes.end(), piece.begin() + 1, piece.end());
        }
        return nodes;
    }

    /// Maps @p curve to states node by node and checks each as it comes, so early-stopping modes pay only
    /// for the nodes they look at. Nodes: @p base when given (its front is the parameter of @p start), else
    /// chord steps (joint curves: one checkMotion() step; workspace curves: `nodes` steps over the problem's
    /// length, refined while mapping). Joint nodes are the curve's points themselves; workspace nodes come from
    /// inverse kinematics seeded with the previous node (branch continuity), with the step halved while
    /// consecutive configurations are more than one joint step apart (a step still long at 1e-9 in λ is a
    /// branch jump).
    void trace(const BezierCurve &curve, const std::vector<double> *base, const ob::State *start, TraceMode mode,
               bool fine, Trace &out) const
    {
        out.reset();
        NodeChecker checker(*this, start, mode, fine, out);
        Vec p(curve.dimension());
        std::optional<BezierChordStepper> stepper;
        if (!base)
            stepper.emplace(curve, space_.workspace() ? workspaceStep_ : jointStep_);
        std::size_t k = 1;
        auto nextBase = [&](double &lambda) {
            if (stepper)
                return stepper->next(lambda, p);
            if (k >= base->size())
                return false;
            lambda = (*base)[k++];
            return true;
        };
        std::size_t counter = 0;
        auto timedOut = [&] {
            if ((++counter & 31) != 0 || !ptc_)
                return false;
            out.timedOut = true;
            checker.finish(false);
            return true;
        };

        if (!space_.workspace())
        {
            double lambda = 0.0;
            while (nextBase(lambda))
            {
                if (timedOut())
                    return;
                if (!stepper)
                    curve.evaluate(lambda, p);
                space_.stateOf(p, nullptr, out.states.push());
                if (!checker.add(lambda, NodeMap::Ok))
                    return;
            }
            checker.finish(true);
            return;
        }

        const ob::State *seed = start;
        bool continuous = true;
        double lambda = base ? base->front() : 0.0;
        double hint = kInf;
        double target = 0.0;
        while (nextBase(target))
        {
            while (lambda < target)
            {
                if (timedOut())
                    return;
                double next = std::min(target, lambda + hint);
                ob::State *state = out.states.push();
                bool reached = false;
                bool jump = false;
                for (;;)
                {
                    curve.evaluate(next, p);
                    reached = space_.stateOf(p, seed, state);
                    if (!reached || !continuous || si_->distance(seed, state) <= jointStep_)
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
                    si_->copyState(state, seed);  // placeholder; an unreachable node never enters a path
                    lambda = target;
                    continuous = false;
                    hint = kInf;
                    if (!checker.add(target, NodeMap::Unreachable))
                        return;
                    continue;
                }
                hint = continuous ? 2.0 * (next - lambda) : kInf;
                seed = state;
                continuous = true;
                lambda = next;
                if (!checker.add(next, jump ? NodeMap::Jump : NodeMap::Ok))
                    return;
            }
        }
        checker.finish(true);
    }

    /// Bisects the ends of every issue of a full trace to ~1e-6 of the node spacing and names what the
    /// colliding nodes hit.
    void refineIssues(const BezierCurve &curve, const ob::State *start, double lambda0, Trace &t) const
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
            auto bad = [&](double lambda, const ob::State *seed) {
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
            if (issue.kind == BezierFailureKind::Collision && describer_)
            {
                std::set<std::string> seen;
                std::string names;
                const std::size_t count = last - first + 1;
                const std::size_t stride = std::max<std::size_t>(1, count / 16);
                for (std::size_t i = first; i <= last; i += stride)
                {
                    const std::string name = describer_->describeCollision(t.states[i]);
                    if (!name.empty() && seen.insert(name).second)
                        names += (names.empty() ? "" : ", ") + name;
                }
                issue.obstacle = names;
            }
        }
    }

    // ---- Stage 1: one curve, shaped ----------------------------------------------------------------------

    /// Shapes one Bézier curve from the straight start–goal curve. Each iteration takes the first failing
    /// λ interval of the best curve so far and proposes pushes: free states sampled around the failure in
    /// rings of doubling radius, each moving the interior control points (least-norm change weighted by their
    /// Bernstein values at the interval's middle) so the curve passes through it. Candidates are scored by
    /// how late and how short their first failure is; the best one replaces the curve if it is better,
    /// otherwise the degree goes up. The whole stage traces at most a few times the straight curve's nodes,
    /// so when one curve cannot do it the planner moves on to piecewise curves quickly.
    bool shape(const ob::State *start, const ob::State *goal, BezierCurve &curveOut, Trace &traceOut)
    {
        const Vec s = space_.pointOf(start);
        const Vec g = space_.pointOf(goal);
        BezierCurve best = BezierCurve::line(s, g);
        if (space_.workspace())
            setWorkspaceScale((g - s).norm());
        std::size_t traced = 0;
        // Iterations trace at the space's resolution; a curve that passes is then traced finely.
        auto traceShaped = [&](const BezierCurve &curve, Trace &t) {
            trace(curve, nullptr, start, TraceMode::FirstRun, false, t);
            traced += t.states.size();
            // The budget counts coarse nodes only: fine verification runs for promising curves alone.
            if (t.ok() && settings_.checkSubsteps > 1)
                trace(curve, nullptr, start, TraceMode::FirstRun, true, t);
        };
        traceShaped(best, traceOut);
        if (traceOut.ok())
        {
            curveOut = best;
            return true;
        }
        if (traceOut.timedOut || traceOut.issues.empty() || settings_.maxIterations == 0)
            return false;
        // Budget: a few straight curves' worth of nodes (checks), so failing here stays cheap.
        const double lineNodes = (g - s).norm() / (space_.workspace() ? workspaceStep_ : jointStep_);
        const auto budget = static_cast<std::size_t>(4.0 * std::max(32.0, lineNodes));
        traced = 0;
        double bestScore = score(traceOut);
        Trace candidateTrace(si_);
        Trace chosenTrace(si_);
        unsigned int stalls = 0;
        StateList scratch(si_);
        ob::State *sample = scratch.push();
        const double limit = 2.0 * si_->getMaximumExtent();
        for (unsigned int iteration = 0; iteration < settings_.maxIterations && traced < budget && !ptc_;
             ++iteration)
        {
            ++stats_.shapingIterations;
            // Cubic at least (two interior points to bend with); one degree more after each failed round.
            if (best.degree() < 3)
                best = best.elevated(std::min(3u, std::max(settings_.maxDegree, 2u)) - best.degree());
            else if (stalls > 0 && best.degree() < settings_.maxDegree)
                best = best.elevated();
            if (best.degree() < 2)
                return false;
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
            double radius = std::max(2.0 * jointStep_, space_.workspace() ? 0.0 : 0.5 * runLength);

            std::optional<BezierCurve> chosen;
            double chosenScore = -kInf;
            int candidates = 0;
            for (int ring = 0; ring < 10 && candidates < 6 && radius <= limit && !ptc_; ++ring, radius *= 2.0)
                for (int k = 0; k < 8 && candidates < 6 && !ptc_; ++k)
                {
                    sampler_.sampleUniformNear(sample, around, radius);
                    if (!si_->satisfiesBounds(sample) || !si_->isValid(sample))
                        continue;
                    ++candidates;
                    BezierCurve candidate = best;
                    push(candidate, {issue.lambdaBegin, lambda, issue.lambdaEnd},
                         (space_.pointOf(sample) - p) * (1.25 + 0.25 * stalls));
                    traceShaped(candidate, candidateTrace);
                    if (candidateTrace.timedOut)
                        return false;
                    if (candidateTrace.ok())
                    {
                        curveOut = candidate;
                        std::swap(traceOut, candidateTrace);
                        return true;
                    }
                    const double candidateScore = score(candidateTrace);
                    if (candidateScore > chosenScore)
                    {
                        chosenScore = candidateScore;
                        chosen = std::move(candidate);
                        std::swap(chosenTrace, candidateTrace);
                    }
                    break;  // one candidate per ring: spread the proposals over the scales
                }
            if (!chosen)
                return false;
            if (chosenScore > bestScore + 1e-9)
            {
                best = std::move(*chosen);
                bestScore = chosenScore;
                std::swap(traceOut, chosenTrace);
                stalls = 0;
            }
            else if (++stalls > 2 && best.degree() >= settings_.maxDegree)
                break;
        }
        return false;
    }

    // ---- Stage 2: waypoints, then a C2 piecewise curve ---------------------------------------------------

    /// Lazy bidirectional search for a collision-free waypoint sequence: RRT-Connect's grow and connect,
    /// but growing checks only each new state; the motions of a connected start–goal chain are checked
    /// afterwards, and a failing motion cuts its subtree off (Lazy RRT, Bohlin and Kavraki's lazy checking).
    /// Most motions of a tree are never on a candidate chain, so this costs far fewer checks than checking
    /// every extension.
    bool search(const std::vector<const ob::State *> &starts, std::vector<const ob::State *> &goalStates,
                const std::function<const ob::State *()> &nextGoal, const ob::GoalSampleableRegion *goal,
                StateList &store, std::vector<const ob::State *> &waypoints)
    {
        ++stats_.searchRounds;
        std::deque<Motion> motions;
        using Tree = std::unique_ptr<ompl::NearestNeighbors<Motion *>>;
        auto makeTree = [&] {
            Tree tree(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(&planner_));
            const ob::SpaceInformation *si = si_;
            tree->setDistanceFunction(
                [si](const Motion *a, const Motion *b) { return si->distance(a->state, b->state); });
            return tree;
        };
        Tree startTree = makeTree();
        Tree goalTree = makeTree();
        auto newMotion = [&](const ob::State *state, Motion *parent) {
            motions.emplace_back();
            Motion *m = &motions.back();
            m->state = store.push(state);
            m->parent = parent;
            m->root = parent ? parent->root : m->state;
            m->checked = parent == nullptr;
            if (parent)
                parent->children.push_back(m);
            return m;
        };
        for (const ob::State *s : starts)
            startTree->add(newMotion(s, nullptr));
        for (const ob::State *g : goalStates)
            goalTree->add(newMotion(g, nullptr));

        StateList scratch(si_);
        ob::State *random = scratch.push();
        ob::State *step = scratch.push();
        Motion target;
        target.state = random;

        enum class Grow
        {
            Trapped,
            Advanced,
            Reached
        };
        auto grow = [&](Tree &tree, bool fromStart, Motion *&added) {
            Motion *nearest = tree->nearest(&target);
            const ob::State *destination = target.state;
            bool reach = true;
            const double d = si_->distance(nearest->state, target.state);
            if (d > range_)
            {
                si_->getStateSpace()->interpolate(nearest->state, target.state, range_ / d, step);
                destination = step;
                reach = false;
            }
            const bool valid = !settings_.lazySearch
                                   ? (fromStart ? si_->checkMotion(nearest->state, destination)
                                                : si_->isValid(destination) &&
                                                      si_->checkMotion(destination, nearest->state))
                                   : si_->isValid(destination);
            if (!valid)
                return Grow::Trapped;
            added = newMotion(destination, nearest);
            added->checked = !settings_.lazySearch;
            tree->add(added);
            return reach ? Grow::Reached : Grow::Advanced;
        };
        // Cuts `m` and everything grown from it off its tree.
        auto cut = [&](Tree &tree, Motion *m) {
            if (m->parent)
            {
                auto &siblings = m->parent->children;
                siblings.erase(std::remove(siblings.begin(), siblings.end(), m), siblings.end());
            }
            std::vector<Motion *> stack{m};
            while (!stack.empty())
            {
                Motion *x = stack.back();
                stack.pop_back();
                tree->remove(x);
                stack.insert(stack.end(), x->children.begin(), x->children.end());
            }
        };
        // Checks the unchecked motions of a start–goal chain in path direction (start tree: parent → child,
        // goal tree: child → parent), alternating from both ends; cuts the first failing one.
        auto validate = [&](Motion *startSide, Motion *goalSide) {
            std::vector<Motion *> a;  // start side, from the connection towards the start root
            for (Motion *m = startSide; m && m->parent; m = m->parent)
                a.push_back(m);
            std::vector<Motion *> b;  // goal side
            for (Motion *m = goalSide; m && m->parent; m = m->parent)
                b.push_back(m);
            std::size_t ia = a.size();
            std::size_t ib = b.size();
            bool fromA = true;
            while ((ia > 0 || ib > 0) && !ptc_)
            {
                if ((fromA && ia > 0) || ib == 0)
                {
                    Motion *m = a[--ia];
                    if (!m->checked)
                    {
                        if (!si_->checkMotion(m->parent->state, m->state))
                        {
                            cut(startTree, m);
                            return false;
                        }
                        m->checked = true;
                    }
                }
                else
                {
                    Motion *m = b[--ib];
                    if (!m->checked)
                    {
                        if (!si_->checkMotion(m->state, m->parent->state))
                        {
                            cut(goalTree, m);
                            return false;
                        }
                        m->checked = true;
                    }
                }
                fromA = !fromA;
            }
            return !ptc_;
        };

        bool fromStart = true;
        unsigned int sampledGoals = static_cast<unsigned int>(goalStates.size());
        while (!ptc_)
        {
            if (goalTree->size() == 0 || sampledGoals < goalTree->size() / 2)
            {
                if (const ob::State *g = nextGoal())
                {
                    goalStates.push_back(g);
                    goalTree->add(newMotion(g, nullptr));
                    ++sampledGoals;
                }
                if (goalTree->size() == 0)
                    return false;
            }
            sampler_.sampleUniform(random);
            Tree &tree = fromStart ? startTree : goalTree;
            Tree &other = fromStart ? goalTree : startTree;
            Motion *added = nullptr;
            const Grow grown = grow(tree, fromStart, added);
            if (grown != Grow::Trapped)
            {
                if (grown != Grow::Reached)
                    si_->copyState(random, step);
                Motion *connected = nullptr;
                Grow connecting = Grow::Advanced;
                while (connecting == Grow::Advanced && !ptc_)
                    connecting = grow(other, !fromStart, connected);
                if (connecting == Grow::Reached)
                {
                    Motion *startSide = fromStart ? added : connected;
                    Motion *goalSide = fromStart ? connected : added;
                    if (goal->isStartGoalPairValid(startSide->root, goalSide->root) && validate(startSide, goalSide))
                    {
                        // Both ends hold the connection state: keep it once.
                        std::vector<const ob::State *> head;
                        for (const Motion *m = startSide; m; m = m->parent)
                            head.push_back(m->state);
                        waypoints.assign(head.rbegin(), head.rend());
                        for (const Motion *m = goalSide->parent; m; m = m->parent)
                            waypoints.push_back(m->state);
                        return true;
                    }
                }
            }
            fromStart = !fromStart;
        }
        return false;
    }

    /// Removes waypoints where a straight checked motion can replace them: first every vertex whose
    /// neighbours see each other, then greedy longest jumps (bounded work).
    void shortcut(std::vector<const ob::State *> &w) const
    {
        for (std::size_t i = 0; i + 2 < w.size() && !ptc_;)
        {
            if (si_->checkMotion(w[i], w[i + 2]))
                w.erase(w.begin() + static_cast<std::ptrdiff_t>(i + 1));
            else
                ++i;
        }
        if (w.size() <= 3)
            return;
        std::vector<const ob::State *> result{w.front()};
        std::size_t budget = 4 * w.size();
        for (std::size_t i = 0; i + 1 < w.size() && !ptc_;)
        {
            std::size_t next = i + 1;
            for (std::size_t j = w.size() - 1; j > i + 2 && budget > 0; --j, --budget)
                if (si_->checkMotion(w[i], w[j]))
                {
                    next = j;
                    break;
                }
            result.push_back(w[next]);
            i = next;
        }
        if (result.back() == w.back())
            w = std::move(result);
    }

    /// Fits a clamped B-spline of degree segment_degree around the waypoint polyline (see CornerPolygon) and
    /// repairs it until every piece traces collision-free: a colliding piece at a corner halves that corner's
    /// rounding; a colliding straight piece (or a corner that fails even when tight) gets a new waypoint: a free
    /// state near the failure that both edge halves reach (joint curves), or the joint-space midpoint of the
    /// edge (workspace curves).
    bool fit(const std::vector<const ob::State *> &input, StateList &store, PiecewiseBezier &curveOut,
             StateList &pathOut)
    {
        std::vector<const ob::State *> states;
        std::vector<Vec> w;
        for (const ob::State *s : input)
        {
            Vec p = space_.pointOf(s);
            if (!w.empty() && (p - w.back()).norm() <= 1e-12)
                continue;
            w.push_back(std::move(p));
            states.push_back(s);
        }
        if (w.size() < 2)
            return false;
        double polylineLength = 0.0;
        for (std::size_t i = 1; i < w.size(); ++i)
            polylineLength += (w[i] - w[i - 1]).norm();
        if (space_.workspace())
            setWorkspaceScale(polylineLength);

        const unsigned int p = std::min(5u, std::max(3u, settings_.segmentDegree));
        std::vector<double> alpha(w.size(), 0.5);
        const double alphaMin = 1.0 / 1024.0;
        const std::size_t maxWaypoints = 4 * w.size() + 64;

        struct Cached
        {
            Eigen::MatrixXd points;
            const ob::State *start = nullptr;
            std::unique_ptr<Trace> trace;
        };
        std::vector<Cached> cache;
        const ob::State *start = states.front();

        for (unsigned int pass = 0; pass < 64; ++pass)
        {
            if (ptc_)
                return false;
            ++stats_.repairPasses;
            const CornerPolygon poly = buildCornerPolygon(w, alpha, p);
            const PiecewiseBezier pw = BSpline::clampedUniform(p, poly.points).toPiecewiseBezier();
            std::vector<Cached> traced(pw.segmentCount());
            std::vector<std::size_t> failing;
            const ob::State *segmentStart = start;
            for (std::size_t s = 0; s < pw.segmentCount(); ++s)
            {
                const BezierCurve &segment = pw.segment(s);
                Cached &c = traced[s];
                c.points = segment.controlPoints();
                c.start = segmentStart;
                // Reuse an unchanged piece that starts from the same state.
                for (Cached &old : cache)
                    if (old.trace && old.points.cols() == c.points.cols() && old.points == c.points &&
                        (old.start == segmentStart || si_->equalStates(old.start, segmentStart)))
                    {
                        c.trace = std::move(old.trace);
                        break;
                    }
                if (!c.trace)
                {
                    c.trace = std::make_unique<Trace>(si_);
                    trace(segment, nullptr, segmentStart, TraceMode::FirstFailure, true, *c.trace);
                    if (c.trace->timedOut)
                        return false;
                }
                if (c.trace->ok())
                    segmentStart = c.trace->last(segmentStart);
                else
                {
                    failing.push_back(s);
                    // The next piece starts at this piece's end point; its state is mapped afresh.
                    ob::State *join = store.push();
                    const Vec end = segment.controlPoint(segment.controlPointCount() - 1);
                    if (!space_.stateOf(end, c.trace->last(segmentStart), join))
                        si_->copyState(join, c.trace->last(segmentStart));
                    segmentStart = join;
                }
            }
            cache = std::move(traced);
            if (failing.empty())
            {
                pathOut.push(start);
                for (Cached &c : cache)
                    pathOut.splice(c.trace->states);
                curveOut = pw;
                return true;
            }

            // Repair. Corners to tighten: owners of points off the edge most of the piece's points lie on.
            // Edges to split, with a failing state of the piece (nullptr: split in the middle).
            std::set<std::size_t> tighten;
            std::map<std::size_t, const ob::State *> split;
            std::map<std::size_t, const ob::State *> badAtCorner;
            for (std::size_t s : failing)
            {
                const Trace &t = *cache[s].trace;
                const ob::State *bad = t.issueNodes.empty() ? nullptr : t.states[t.issueNodes.front().first];
                std::map<int, int> onEdge;
                for (std::size_t i = s; i <= s + p; ++i)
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
                if (most == static_cast<int>(p + 1))
                {
                    split.emplace(static_cast<std::size_t>(edge), bad);  // straight piece on a waypoint edge
                    continue;
                }
                for (std::size_t i = s; i <= s + p; ++i)
                {
                    const bool on = poly.edges[i].first == edge || poly.edges[i].second == edge;
                    if (!on && poly.owner[i] > 0)
                    {
                        tighten.insert(static_cast<std::size_t>(poly.owner[i]));
                        badAtCorner.emplace(static_cast<std::size_t>(poly.owner[i]), bad);
                    }
                }
            }
            for (std::size_t j : tighten)
            {
                alpha[j] *= 0.5;
                if (alpha[j] >= alphaMin)
                    continue;
                // Even a tight corner fails: the polyline itself is the problem near this corner.
                alpha[j] = 0.5;
                const ob::State *bad = badAtCorner[j];
                if (space_.workspace() || !bad)
                {
                    split.emplace(j - 1, nullptr);
                    split.emplace(j, nullptr);
                    continue;
                }
                const Vec q = space_.pointOf(bad);
                split.emplace(distanceToSegment(q, w[j - 1], w[j]) <= distanceToSegment(q, w[j], w[j + 1]) ? j - 1 : j,
                              bad);
            }
            if (!split.empty())
            {
                if (w.size() + split.size() > maxWaypoints)
                    return false;
                for (auto it = split.rbegin(); it != split.rend(); ++it)
                {
                    const std::size_t e = it->first;
                    ob::State *inserted = store.push();
                    if (space_.workspace() || !it->second)
                        // Workspace curves: the tool-point polyline is not the joint path; halving the joint
                        // edge brings the two together.
                        si_->getStateSpace()->interpolate(states[e], states[e + 1], 0.5, inserted);
                    else if (!freeWaypoint(states[e], states[e + 1], it->second, inserted))
                        return false;
                    states.insert(states.begin() + static_cast<std::ptrdiff_t>(e + 1), inserted);
                    w.insert(w.begin() + static_cast<std::ptrdiff_t>(e + 1), space_.pointOf(inserted));
                    alpha.insert(alpha.begin() + static_cast<std::ptrdiff_t>(e + 1), 0.5);
                }
                cache.clear();
            }
        }
        return false;
    }

    /// Workspace curves end at the goal's tool point; when the goal wants a configuration and inverse
    /// kinematics chose another one with the same tool point, finish with a checked joint motion.
    bool closeToGoal(StateList &path, const ob::State *goalState, const ob::Goal *goal) const
    {
        const ob::State *last = path.back();
        if (goal->isSatisfied(last))
            return true;
        if (!goalState)
            return false;
        const double d = si_->distance(last, goalState);
        const auto steps = static_cast<std::size_t>(std::ceil(d / jointStep_));
        StateList tail(si_);
        const ob::State *prev = last;
        for (std::size_t i = 1; i <= steps; ++i)
        {
            ob::State *s = tail.push();
            si_->getStateSpace()->interpolate(last, goalState, static_cast<double>(i) / static_cast<double>(steps), s);
            if (!fineMotion(prev, s))
                return false;
            prev = s;
        }
        for (std::size_t i = 0; i < tail.size(); ++i)
            path.push(tail[i]);
        return goal->isSatisfied(path.back());
    }

private:
    static double distanceToSegment(const Vec &q, const Vec &a, const Vec &b)
    {
        const Vec ab = b - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0.0 ? std::min(1.0, std::max(0.0, (q - a).dot(ab) / len2)) : 0.0;
        return (a + t * ab - q).norm();
    }

    /// A free state near @p bad (rings of doubling radius) joined to @p a and @p b by finely checked motions:
    /// the waypoint that routes a failing edge around what it grazes.
    bool freeWaypoint(const ob::State *a, const ob::State *b, const ob::State *bad, ob::State *out) const
    {
        for (double radius = jointStep_; radius <= si_->getMaximumExtent() && !ptc_; radius *= 2.0)
            for (int k = 0; k < 12; ++k)
            {
                sampler_.sampleUniformNear(out, bad, radius);
                if (si_->satisfiesBounds(out) && si_->isValid(out) && fineMotion(a, out) && fineMotion(out, b))
                    return true;
            }
        return false;
    }

    /// The checking half of trace(): bounds, then checkStep() from the previous node when that one was
    /// valid, else plain validity. Consecutive failing nodes of one kind form one issue.
    class NodeChecker
    {
    public:
        NodeChecker(const Engine &engine, const ob::State *start, TraceMode mode, bool fine, Trace &out)
          : engine_(engine), prev_(start), mode_(mode), fine_(fine), out_(out)
        {
        }

        /// Checks the state just pushed onto the trace; false when the mode has seen what it needs.
        bool add(double lambda, NodeMap mapping)
        {
            const ob::SpaceInformation *si = engine_.si_;
            const std::size_t i = out_.states.size() - 1;
            const ob::State *s = out_.states[i];
            out_.lambdas.push_back(lambda);
            out_.mapping.push_back(mapping);
            out_.valid.push_back(0);
            BezierFailureKind kind = BezierFailureKind::None;
            if (mapping == NodeMap::Unreachable)
                kind = BezierFailureKind::Unreachable;
            else if (!si->satisfiesBounds(s))
                kind = BezierFailureKind::OutOfBounds;
            else if (prevValid_)
            {
                const Step step = engine_.checkStep(prev_, s, fine_);
                if (step == Step::Rejected)
                    kind = BezierFailureKind::InvalidMotion;
                else if (step == Step::Invalid)
                    kind = BezierFailureKind::Collision;
                else if (mapping == NodeMap::Jump)
                    kind = BezierFailureKind::BranchJump;
            }
            else if (!si->isValid(s))
                kind = BezierFailureKind::Collision;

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
                run_ = BezierCurveIssue{kind, lambda, lambda, 0, {}};
                runFirst_ = i;
                open_ = true;
            }
            run_.lambdaEnd = lambda;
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

        void finish(bool complete)
        {
            if (open_)
                close();
            out_.complete = complete;
        }

    private:
        void close()
        {
            out_.issues.push_back(run_);
            out_.issueNodes.emplace_back(runFirst_, runLast_);
            open_ = false;
        }

        const Engine &engine_;
        const ob::State *prev_;
        bool prevValid_ = true;
        TraceMode mode_;
        bool fine_;
        Trace &out_;
        bool open_ = false;
        BezierCurveIssue run_;
        std::size_t runFirst_ = 0;
        std::size_t runLast_ = 0;
    };

    /// Shaping progress: the later the first failure starts and the shorter it is, the better.
    static double score(const Trace &t)
    {
        if (t.ok())
            return kInf;
        const BezierCurveIssue &issue = t.issues.front();
        return issue.lambdaBegin - 0.5 * (issue.lambdaEnd - issue.lambdaBegin);
    }

    /// Moves the interior control points so the curve moves by exactly @p d at each of @p lambdas (the
    /// failing run's ends and middle: the whole run shifts, not just one point), with the least total change:
    /// δ_i = w_i d, w = Bᵀ (B Bᵀ)⁻¹ 1 with B_ji = B_i(λ_j) over the interior control points i = 1 … n−1.
    /// With fewer interior points than parameters only the middle one is matched.
    void push(BezierCurve &curve, std::vector<double> lambdas, const Vec &d) const
    {
        const unsigned int n = curve.degree();
        if (n < 2)
            return;
        const auto interior = static_cast<Eigen::Index>(n - 1);
        std::sort(lambdas.begin(), lambdas.end());
        lambdas.erase(std::unique(lambdas.begin(), lambdas.end(),
                                  [](double a, double b) { return std::abs(a - b) < 1e-6; }),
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
            space_.clamp(q);
            curve.setControlPoint(static_cast<std::size_t>(i + 1), q);
        }
    }

    const ob::Planner &planner_;
    const ob::SpaceInformation *si_;
    const BezierSettings &settings_;
    CurveSpace space_;
    ob::StateSampler &sampler_;
    const ob::PlannerTerminationCondition &ptc_;
    BezierStats &stats_;
    const CollisionDescriber *describer_ = nullptr;
    StateList scratch_{si_};
    ob::State *probe_ = nullptr;  // scratch for interior checks (an Engine serves one thread)
    double fineSpacing_ = 0.0;
    double jointStep_ = 0.0;
    double workspaceStep_ = 1.0;
    double range_ = 0.0;
};

std::string describeIssues(const char *what, const std::vector<BezierCurveIssue> &issues)
{
    std::ostringstream out;
    out << what;
    for (std::size_t i = 0; i < issues.size(); ++i)
    {
        const BezierCurveIssue &issue = issues[i];
        out << (i == 0 ? ": " : "; ") << toString(issue.kind) << " for lambda in [" << issue.lambdaBegin << ", "
            << issue.lambdaEnd << "]";
        if (issue.segment > 0)
            out << " of segment " << issue.segment;
        if (!issue.obstacle.empty())
            out << " (hits " << issue.obstacle << ")";
    }
    return out.str();
}

}  // namespace

// -------------------------------------------------------------------------------------------------------------
// Bezier

Bezier::Bezier(const ob::SpaceInformationPtr &si) : ob::Planner(si, "Bezier"), dataPolygon_(si), dataNodes_(si)
{
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.multithreaded = false;
    specs_.directed = true;  // every motion is checked in path direction, also from the goal tree
    specs_.provingSolutionNonExistence = false;
    specs_.canReportIntermediateSolutions = false;

    declareParam<unsigned int>("nodes", this, &Bezier::setNodes, &Bezier::getNodes, "2:1:10000");
    declareParam<bool>("arc_length_nodes", this, &Bezier::setArcLengthNodes, &Bezier::getArcLengthNodes, "0,1");
    declareParam<double>("resolution", this, &Bezier::setResolution, &Bezier::getResolution, "0.05:0.05:1.");
    declareParam<unsigned int>("max_degree", this, &Bezier::setMaxDegree, &Bezier::getMaxDegree, "1:1:24");
    declareParam<unsigned int>("max_iterations", this, &Bezier::setMaxIterations, &Bezier::getMaxIterations,
                               "0:1:1000");
    declareParam<unsigned int>("segment_degree", this, &Bezier::setSegmentDegree, &Bezier::getSegmentDegree,
                               "3:1:5");
    declareParam<bool>("use_workspace", this, &Bezier::setUseWorkspace, &Bezier::getUseWorkspace, "0,1");
    declareParam<double>("range", this, &Bezier::setRange, &Bezier::getRange, "0.:1.:10000.");
    declareParam<bool>("shortcut", this, &Bezier::setShortcut, &Bezier::getShortcut, "0,1");
    declareParam<unsigned int>("check_substeps", this, &Bezier::setCheckSubsteps, &Bezier::getCheckSubsteps,
                               "1:1:32");
    declareParam<bool>("lazy_search", this, &Bezier::setLazySearch, &Bezier::getLazySearch, "0,1");
    declareParam<double>("endpoint_tolerance", this, &Bezier::setEndpointTolerance, &Bezier::getEndpointTolerance,
                         "0.:0.000001:1.");
}

Bezier::~Bezier() = default;

void Bezier::setControlPoints(std::vector<Eigen::VectorXd> points)
{
    controlPoints_ = std::move(points);
}

void Bezier::setToolKinematics(ToolKinematicsPtr kinematics)
{
    kinematics_ = std::move(kinematics);
}

void Bezier::setSettings(const BezierSettings &settings)
{
    setNodes(settings.nodes);
    setArcLengthNodes(settings.arcLengthNodes);
    setResolution(settings.resolution);
    setMaxDegree(settings.maxDegree);
    setMaxIterations(settings.maxIterations);
    setSegmentDegree(settings.segmentDegree);
    setUseWorkspace(settings.useWorkspace);
    setRange(settings.range);
    setShortcut(settings.shortcut);
    setEndpointTolerance(settings.endpointTolerance);
    setCheckSubsteps(settings.checkSubsteps);
    setLazySearch(settings.lazySearch);
}

void Bezier::setNodes(unsigned int nodes)
{
    settings_.nodes = std::max(2u, nodes);
}

void Bezier::setResolution(double resolution)
{
    settings_.resolution = std::min(1.0, std::max(1e-3, resolution));
}

void Bezier::setMaxDegree(unsigned int degree)
{
    settings_.maxDegree = std::max(1u, degree);
}

void Bezier::setSegmentDegree(unsigned int degree)
{
    settings_.segmentDegree = std::min(5u, std::max(3u, degree));
}

void Bezier::setRange(double range)
{
    settings_.range = std::max(0.0, range);
}

void Bezier::setCheckSubsteps(unsigned int substeps)
{
    settings_.checkSubsteps = std::min(32u, std::max(1u, substeps));
}

void Bezier::setEndpointTolerance(double tolerance)
{
    settings_.endpointTolerance = std::max(0.0, tolerance);
}

void Bezier::setup()
{
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    double range = settings_.range;
    sc.configurePlannerRange(range);  // logs the automatic choice once, as OMPL's planners do
}

void Bezier::resetResults()
{
    failure_ = BezierFailure{};
    lastCurve_ = PiecewiseBezier{};
    lastCurveInWorkspace_ = false;
    stats_ = BezierStats{};
    dataPolygon_.clear();
    dataNodes_.clear();
    dataNodeValid_.clear();
}

void Bezier::clear()
{
    Planner::clear();
    sampler_.reset();
    resetResults();
}

void Bezier::fail(BezierFailure failure)
{
    failure_ = std::move(failure);
    if (failure_.message.empty())
        failure_.message = describeIssues(toString(failure_.kind), failure_.issues);
    if (failure_.kind == BezierFailureKind::Timeout)
        OMPL_INFORM("%s: %s", getName().c_str(), failure_.message.c_str());
    else
        OMPL_ERROR("%s: %s", getName().c_str(), failure_.message.c_str());
}

ob::PlannerStatus Bezier::solve(const ob::PlannerTerminationCondition &ptc)
{
    // Nothing may throw across the plugin boundary: any exception becomes a status and a message.
    try
    {
        resetResults();
        if (!isSetup())
            setup();
        if (!pdef_ || !pdef_->getGoal())
        {
            fail({BezierFailureKind::InvalidInput, "no problem definition or goal", {}});
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        if (!useWorkspace() && si_->getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR)
        {
            fail({BezierFailureKind::InvalidInput,
                  "joint-space curves need a RealVectorStateSpace (set tool kinematics for other spaces)",
                  {}});
            return ob::PlannerStatus::ABORT;
        }
        if (!sampler_)
            sampler_ = si_->allocStateSampler();

        pis_.restart();  // every solve() sees all start states again
        StateList store(si_.get());
        std::vector<const ob::State *> starts;
        while (const ob::State *s = pis_.nextStart())
            starts.push_back(store.push(s));
        if (starts.empty())
        {
            fail({BezierFailureKind::InvalidInput, "no valid start state", {}});
            return ob::PlannerStatus::INVALID_START;
        }
        const ob::Goal *goal = pdef_->getGoal().get();
        const auto *sampleable = dynamic_cast<const ob::GoalSampleableRegion *>(goal);
        Engine engine(*this, si_, settings_, useWorkspace() ? kinematics_.get() : nullptr, *sampler_, ptc,
                      stats_);
        lastCurveInWorkspace_ = useWorkspace();
        const ob::State *start = starts.front();

        auto finish = [&](StateList &states, PiecewiseBezier curve, BezierMethod method) {
            const std::size_t count = states.size();
            auto path = std::make_shared<og::PathGeometric>(si_);
            path->getStates() = states.release();  // the path owns and frees them
            dataNodes_ = *path;
            dataNodeValid_.assign(count, 1);
            if (!useWorkspace())
                for (const Eigen::VectorXd &q : curve.controlPointList())
                {
                    StateList one(si_.get());
                    ob::State *s = one.push();
                    engine.space().stateOf(q, nullptr, s);
                    dataPolygon_.append(s);
                }
            stats_.method = method;
            stats_.states = count;
            stats_.segments = curve.segmentCount();
            stats_.degree = curve.empty() ? 0 : curve.segment(0).degree();
            lastCurve_ = std::move(curve);
            pdef_->addSolutionPath(path, false, 0.0, getName());
            OMPL_INFORM("%s: %zu states on %zu Bezier segment(s) of degree %u", getName().c_str(), stats_.states,
                        stats_.segments, stats_.degree);
            return ob::PlannerStatus::EXACT_SOLUTION;
        };

        // ---- The paper's mode ---------------------------------------------------------------------------
        if (!controlPoints_.empty())
        {
            const unsigned int d = engine.space().dimension();
            std::vector<Eigen::VectorXd> points;
            for (std::size_t i = 0; i < controlPoints_.size(); ++i)
            {
                Eigen::VectorXd q = controlPoints_[i];
                if (useWorkspace() && d == 2 && q.size() == 3 && std::abs(q[2]) <= settings_.endpointTolerance)
                    q = Eigen::VectorXd(q.head(2));
                if (q.size() != static_cast<Eigen::Index>(d))
                {
                    std::ostringstream msg;
                    msg << "control point P" << i << " has " << q.size() << " coordinates, the "
                        << (useWorkspace() ? "workspace" : "state space") << " has " << d;
                    fail({BezierFailureKind::InvalidInput, msg.str(), {}});
                    return ob::PlannerStatus::ABORT;
                }
                points.push_back(std::move(q));
            }
            if (points.size() < 2)
            {
                fail({BezierFailureKind::InvalidInput, "the paper's curve needs at least two control points", {}});
                return ob::PlannerStatus::ABORT;
            }
            const BezierCurve curve(points);
            lastCurve_ = PiecewiseBezier({curve});
            stats_.method = BezierMethod::PaperCurve;
            const double startGap = (engine.space().pointOf(start) - points.front()).norm();
            if (startGap > settings_.endpointTolerance)
            {
                std::ostringstream msg;
                msg << "P0 is " << startGap << " away from the start"
                    << (useWorkspace() ? "'s tool point" : " state");
                fail({BezierFailureKind::StartMismatch, msg.str(), {}});
                return ob::PlannerStatus::INVALID_START;
            }
            const std::vector<double> base = engine.paperNodes(curve);
            Trace t(si_.get());
            engine.trace(curve, &base, start, TraceMode::Full, true, t);
            // A failing curve stays in the planner data, failing nodes tagged, so a GUI can show where it fails.
            auto keepFailingCurve = [&] {
                dataNodes_.append(start);
                dataNodeValid_.push_back(1);
                for (std::size_t i = 0; i < t.states.size(); ++i)
                    if (t.mapping[i] != NodeMap::Unreachable)
                    {
                        dataNodes_.append(t.states[i]);
                        dataNodeValid_.push_back(t.valid[i]);
                    }
                if (!useWorkspace())
                    for (const auto &q : points)
                    {
                        StateList one(si_.get());
                        ob::State *s = one.push();
                        engine.space().stateOf(q, nullptr, s);
                        dataPolygon_.append(s);
                    }
            };
            if (t.timedOut)
            {
                keepFailingCurve();
                fail({BezierFailureKind::Timeout, "stopped by the termination condition while checking the curve",
                      {}});
                return ob::PlannerStatus::TIMEOUT;
            }
            if (!t.issues.empty())
            {
                keepFailingCurve();
                engine.refineIssues(curve, start, base.front(), t);
                BezierFailure failure{t.issues.front().kind, {}, t.issues};
                failure.message = describeIssues("the paper's curve is not a valid path", failure.issues);
                fail(std::move(failure));
                return ob::PlannerStatus::ABORT;
            }
            StateList states(si_.get());
            states.push(start);
            states.splice(t.states);
            if (!goal->isSatisfied(states.back()))
            {
                // Same tool point as a goal configuration, other inverse-kinematics branch: join them.
                const ob::State *goalState = nullptr;
                StateList goalStore(si_.get());
                if (useWorkspace() && sampleable && sampleable->canSample())
                {
                    ob::State *g = goalStore.push();
                    sampleable->sampleGoal(g);
                    if ((engine.space().pointOf(g) - points.back()).norm() <= settings_.endpointTolerance)
                        goalState = g;
                }
                if (!goalState || !engine.closeToGoal(states, goalState, goal))
                {
                    fail({BezierFailureKind::GoalMismatch, "the curve's last node does not satisfy the goal", {}});
                    return ob::PlannerStatus::INVALID_GOAL;
                }
            }
            PiecewiseBezier single({curve});
            return finish(states, std::move(single), BezierMethod::PaperCurve);
        }

        // ---- Planning (default) mode --------------------------------------------------------------------
        if (!sampleable)
        {
            fail({BezierFailureKind::InvalidInput, "the planning mode needs a sampleable goal region", {}});
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        std::vector<const ob::State *> goals;
        if (const ob::State *g = pis_.nextGoal(ptc))
            goals.push_back(store.push(g));
        if (goals.empty())
        {
            fail({ptc ? BezierFailureKind::Timeout : BezierFailureKind::InvalidInput, "no valid goal state", {}});
            return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;
        }

        // Stage 1: one curve from the straight start–goal curve.
        {
            BezierCurve curve;
            Trace t(si_.get());
            bool shaped = false;
            {
                ScopedTimer timer(stats_.shapingSeconds);
                shaped = engine.shape(start, goals.front(), curve, t);
            }
            if (shaped)
            {
                StateList states(si_.get());
                states.push(start);
                states.splice(t.states);
                if (engine.closeToGoal(states, goals.front(), goal))
                    return finish(states, PiecewiseBezier({curve}), BezierMethod::SingleCurve);
            }
        }

        // Stage 2: waypoints from a bidirectional search, then a C2 piecewise curve around them.
        auto nextGoal = [&]() -> const ob::State * {
            const ob::State *g = pis_.nextGoal();
            return g ? store.push(g) : nullptr;
        };
        while (!ptc)
        {
            StateList searchStore(si_.get());
            std::vector<const ob::State *> waypoints;
            bool found = false;
            {
                ScopedTimer timer(stats_.searchSeconds);
                found = engine.search(starts, goals, nextGoal, sampleable, searchStore, waypoints);
            }
            if (!found)
                break;
            if (settings_.shortcut)
            {
                ScopedTimer timer(stats_.shortcutSeconds);
                engine.shortcut(waypoints);
            }
            PiecewiseBezier curve;
            StateList states(si_.get());
            bool fitted = false;
            {
                ScopedTimer timer(stats_.fitSeconds);
                fitted = engine.fit(waypoints, searchStore, curve, states) &&
                         engine.closeToGoal(states, waypoints.back(), goal);
            }
            if (fitted)
            {
                if (useWorkspace())
                    for (const ob::State *s : waypoints)
                        dataPolygon_.append(s);
                return finish(states, std::move(curve), BezierMethod::PiecewiseCurve);
            }
        }
        if (ptc)
        {
            fail({BezierFailureKind::Timeout, "no collision-free curve before the termination condition", {}});
            return ob::PlannerStatus::TIMEOUT;
        }
        fail({BezierFailureKind::NoPath, "no goal state to connect to", {}});
        return ob::PlannerStatus::ABORT;
    }
    catch (const std::exception &e)
    {
        fail({BezierFailureKind::InvalidInput, std::string("exception: ") + e.what(), {}});
        return ob::PlannerStatus::CRASH;
    }
}

ob::PlannerStatus Bezier::smoothPath(const og::PathGeometric &input, og::PathGeometric &output, double seconds)
{
    return smoothPath(input, output, ob::timedPlannerTerminationCondition(seconds));
}

ob::PlannerStatus Bezier::smoothPath(const og::PathGeometric &input, og::PathGeometric &output,
                                     const ob::PlannerTerminationCondition &ptc)
{
    try
    {
        resetResults();
        if (!isSetup())
            setup();
        if (!useWorkspace() && si_->getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR)
        {
            fail({BezierFailureKind::InvalidInput,
                  "joint-space curves need a RealVectorStateSpace (set tool kinematics for other spaces)",
                  {}});
            return ob::PlannerStatus::ABORT;
        }
        if (input.getStateCount() < 2)
        {
            fail({BezierFailureKind::InvalidInput, "the path to smooth needs at least two states", {}});
            return ob::PlannerStatus::ABORT;
        }
        if (!sampler_)
            sampler_ = si_->allocStateSampler();
        StateList store(si_.get());
        std::vector<const ob::State *> waypoints;
        for (std::size_t i = 0; i < input.getStateCount(); ++i)
            waypoints.push_back(store.push(input.getState(i)));
        if (!si_->isValid(waypoints.front()))
        {
            fail({BezierFailureKind::InvalidInput, "the path to smooth starts in an invalid state", {}});
            return ob::PlannerStatus::ABORT;
        }
        for (std::size_t i = 1; i < waypoints.size(); ++i)
            if (!si_->checkMotion(waypoints[i - 1], waypoints[i]))
            {
                fail({BezierFailureKind::InvalidInput,
                      "edge " + std::to_string(i - 1) + "-" + std::to_string(i) + " of the path to smooth is invalid",
                      {}});
                return ob::PlannerStatus::ABORT;
            }
        Engine engine(*this, si_, settings_, useWorkspace() ? kinematics_.get() : nullptr, *sampler_, ptc,
                      stats_);
        lastCurveInWorkspace_ = useWorkspace();
        if (settings_.shortcut)
            engine.shortcut(waypoints);
        PiecewiseBezier curve;
        StateList states(si_.get());
        const ob::State *goalState = waypoints.back();
        // The smoothed path must end where the input ends.
        struct EndGoal : ob::Goal
        {
            EndGoal(const ob::SpaceInformationPtr &si, const ob::State *end) : ob::Goal(si), end_(end)
            {
            }
            bool isSatisfied(const ob::State *st) const override
            {
                return si_->distance(st, end_) <= 1e-9;
            }
            const ob::State *end_;
        } endGoal(si_, goalState);
        if (!engine.fit(waypoints, store, curve, states) || !engine.closeToGoal(states, goalState, &endGoal))
        {
            if (ptc)
            {
                fail({BezierFailureKind::Timeout, "smoothing stopped by the termination condition", {}});
                return ob::PlannerStatus::TIMEOUT;
            }
            fail({BezierFailureKind::NoPath, "no collision-free curve around the given path", {}});
            return ob::PlannerStatus::ABORT;
        }
        output = og::PathGeometric(si_);
        for (std::size_t i = 0; i < states.size(); ++i)
            output.append(states[i]);
        dataNodes_ = output;
        dataNodeValid_.assign(states.size(), 1);
        for (const ob::State *s : waypoints)
            dataPolygon_.append(s);
        stats_.method = BezierMethod::Smoothing;
        stats_.states = states.size();
        stats_.segments = curve.segmentCount();
        stats_.degree = curve.empty() ? 0 : curve.segment(0).degree();
        lastCurve_ = std::move(curve);
        return ob::PlannerStatus::EXACT_SOLUTION;
    }
    catch (const std::exception &e)
    {
        fail({BezierFailureKind::InvalidInput, std::string("exception: ") + e.what(), {}});
        return ob::PlannerStatus::CRASH;
    }
}

void Bezier::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    for (std::size_t i = 0; i < dataPolygon_.getStateCount(); ++i)
    {
        const ob::PlannerDataVertex v(dataPolygon_.getState(static_cast<unsigned int>(i)), kControlPointTag);
        if (i == 0)
            data.addVertex(v);
        else
            data.addEdge(ob::PlannerDataVertex(dataPolygon_.getState(static_cast<unsigned int>(i - 1)),
                                               kControlPointTag),
                         v);
    }
    const std::size_t count = dataNodes_.getStateCount();
    const bool solved = !failure_.failed() && count > 0;
    auto vertex = [&](std::size_t i) {
        return ob::PlannerDataVertex(dataNodes_.getState(static_cast<unsigned int>(i)),
                                     dataNodeValid_[i] ? kCurveNodeTag : kInvalidNodeTag);
    };
    for (std::size_t i = 0; i < count; ++i)
    {
        if (i == 0)
            data.addStartVertex(vertex(i));
        else if (i + 1 == count && solved)
            data.addGoalVertex(vertex(i));
        else
            data.addVertex(vertex(i));
        if (i > 0)
            data.addEdge(vertex(i - 1), vertex(i));
    }
}

}  // namespace pathlab::planners
