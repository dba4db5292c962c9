#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/ValidityCertifier.h"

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
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighbors.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Console.h>

namespace pathlab::planners
{

CollisionDescriber::~CollisionDescriber() = default;
ValidityCertifier::~ValidityCertifier() = default;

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

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Vec = Eigen::VectorXd;

/// The status of a solve that ends without a path for a reason other than the start, the goal or the clock
/// (the paper's curve collides, bad input, nothing found). ABORT says that, but OMPL 1.5's
/// PlannerStatus::asString() has no name for ABORT and prints it as "Unknown status" (so do Benchmark logs and
/// ompl_benchmark_statistics.py, which store asString()'s names). Where OMPL does not name ABORT, TIMEOUT is
/// returned instead: OMPL documents it as "the planner failed to find a solution", the status its own planners
/// return for no solution. lastFailure() and the log say what actually happened.
ob::PlannerStatus noSolutionStatus()
{
    static const bool abortHasName = ob::PlannerStatus(ob::PlannerStatus::ABORT).asString() !=
                                     ob::PlannerStatus(ob::PlannerStatus::UNKNOWN).asString();
    return abortHasName ? ob::PlannerStatus::ABORT : ob::PlannerStatus::TIMEOUT;
}

/// Adds the lifetime of the scope to a stats counter (seconds).
class ScopedTimer
{
public:
    explicit ScopedTimer(double &total) : total_(total), start_(std::chrono::steady_clock::now()) {}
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
constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

}  // namespace

/// Spare states of one planner, kept from solve to solve so that tracing curves node by node does not
/// allocate (allocState() is two heap allocations per state). Freed by clear() and the destructor.
struct Bezier::StateCache
{
    explicit StateCache(const ob::SpaceInformation *si) : si(si) {}
    StateCache(const StateCache &) = delete;
    StateCache &operator=(const StateCache &) = delete;
    ~StateCache()
    {
        for (ob::State *s : spare)
            si->freeState(s);
    }
    ob::State *get()
    {
        if (spare.empty())
            return si->allocState();
        ob::State *s = spare.back();
        spare.pop_back();
        return s;
    }
    void put(ob::State *s)
    {
        if (spare.size() < kMaxSpare)
            spare.push_back(s);
        else
            si->freeState(s);
    }
    static constexpr std::size_t kMaxSpare = 1 << 16;
    const ob::SpaceInformation *si;
    std::vector<ob::State *> spare;
};

namespace
{

using StateCache = Bezier::StateCache;

/// States allocated from one SpaceInformation and freed with the list (allocState/freeState, no new/delete),
/// or taken from and given back to a StateCache. clear() keeps the states for the next push()es, so a list
/// that is filled again and again (a curve traced node by node, candidate after candidate) allocates only
/// while it grows.
class StateList
{
public:
    explicit StateList(const ob::SpaceInformation *si, StateCache *cache = nullptr) : si_(si), cache_(cache) {}
    StateList(const StateList &) = delete;
    StateList &operator=(const StateList &) = delete;
    StateList(StateList &&other) noexcept
      : si_(other.si_), cache_(other.cache_), states_(std::move(other.states_)), size_(other.size_)
    {
        other.states_.clear();
        other.size_ = 0;
    }
    StateList &operator=(StateList &&other) noexcept
    {
        if (this != &other)
        {
            freeAll();
            si_ = other.si_;
            cache_ = other.cache_;
            states_ = std::move(other.states_);
            size_ = other.size_;
            other.states_.clear();
            other.size_ = 0;
        }
        return *this;
    }
    ~StateList()
    {
        freeAll();
    }

    ob::State *push()
    {
        if (size_ == states_.size())
        {
            if (states_.size() == states_.capacity())  // grow first, so push_back cannot throw and leak the state
                states_.reserve(std::max<std::size_t>(16, 2 * states_.capacity()));
            states_.push_back(cache_ ? cache_->get() : si_->allocState());
        }
        return states_[size_++];
    }
    ob::State *push(const ob::State *state)
    {
        ob::State *copy = push();
        si_->copyState(copy, state);
        return copy;
    }
    /// Forgets the states but keeps them allocated for reuse.
    void clear()
    {
        size_ = 0;
    }
    /// Drops the last state (kept allocated for reuse).
    void pop()
    {
        if (size_ > 0)
            --size_;
    }
    /// Moves all of @p other's states to the end of this list (no copies).
    void splice(StateList &other)
    {
        states_.reserve(states_.size() + other.size_);
        states_.insert(states_.begin() + static_cast<std::ptrdiff_t>(size_), other.states_.begin(),
                       other.states_.begin() + static_cast<std::ptrdiff_t>(other.size_));
        size_ += other.size_;
        other.states_.erase(other.states_.begin(), other.states_.begin() + static_cast<std::ptrdiff_t>(other.size_));
        other.size_ = 0;
    }
    /// Hands the states over to the caller (e.g. a PathGeometric, which frees its states).
    std::vector<ob::State *> release()
    {
        std::vector<ob::State *> out(states_.begin(), states_.begin() + static_cast<std::ptrdiff_t>(size_));
        states_.erase(states_.begin(), states_.begin() + static_cast<std::ptrdiff_t>(size_));
        size_ = 0;
        return out;
    }
    std::size_t size() const
    {
        return size_;
    }
    bool empty() const
    {
        return size_ == 0;
    }
    ob::State *operator[](std::size_t i) const
    {
        return states_[i];
    }
    ob::State *back() const
    {
        return states_[size_ - 1];
    }

private:
    void freeAll()
    {
        for (ob::State *s : states_)
            if (cache_)
                cache_->put(s);
            else
                si_->freeState(s);
        states_.clear();
        size_ = 0;
    }

    const ob::SpaceInformation *si_;
    StateCache *cache_ = nullptr;
    std::vector<ob::State *> states_;  // [0, size_) in use, the rest allocated spares
    std::size_t size_ = 0;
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
    explicit Trace(const ob::SpaceInformation *si, StateCache *cache = nullptr) : states(si, cache) {}
    StateList states;
    std::vector<double> lambdas;
    std::vector<NodeMap> mapping;
    std::vector<char> valid;
    std::vector<char> fine;       // the step into the node has had its fine checks
    std::vector<char> probed;     // a probe pass checked the node's validity
    std::vector<char> certified;  // the validity checker vouched for the node's neighbourhood (ValidityCertifier)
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
        fine.clear();
        probed.clear();
        certified.clear();
        issues.clear();
        issueNodes.clear();
        complete = false;
        timedOut = false;
    }
    /// Turns a complete, valid trace into one failing at node @p i (a fine check found a collision there).
    void failAt(std::size_t i)
    {
        valid[i] = 0;
        issues.push_back(BezierCurveIssue{BezierFailureKind::Collision, lambdas[i], lambdas[i], 0, {}});
        issueNodes.emplace_back(i, i);
    }
};

struct Motion
{
    ob::State *state = nullptr;
    Motion *parent = nullptr;
    const ob::State *root = nullptr;
    std::vector<Motion *> children;
    bool checked = false;  // the motion from the parent has been checked (lazy search)
    bool startTree = true;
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

/// The planning machinery of one solve() or smoothPath() call.
class Engine
{
public:
    Engine(const ob::Planner &planner, const ob::SpaceInformationPtr &si, const BezierSettings &settings,
           const ToolKinematics *kinematics, ob::StateSampler &sampler, const ob::PlannerTerminationCondition &ptc,
           BezierStats &stats, StateCache *cache)
      : planner_(planner)
      , si_(si.get())
      , settings_(settings)
      , space_(si.get(), kinematics)
      , sampler_(sampler)
      , ptc_(ptc)
      , stats_(stats)
      , cache_(cache)
    {
        const ob::StateSpacePtr &ss = si_->getStateSpace();
        segment_ = ss->getLongestValidSegmentLength();
        jointStep_ = std::max(1e-12, 0.999 * std::min(1.0, std::max(1e-3, settings_.resolution)) * segment_ /
                                         std::max(1u, ss->getValidSegmentCountFactor()));
        fineSpacing_ = segment_ / std::max(1u, settings_.checkSubsteps);
        probe_ = scratch_.push();
        describer_ = dynamic_cast<const CollisionDescriber *>(si_->getStateValidityChecker().get());
        certifier_ = dynamic_cast<const ValidityCertifier *>(si_->getStateValidityChecker().get());
        if (!settings_.certify || !certifier_ || !(certifier_->certifiedRadius() > 0.0))
            certifier_ = nullptr;
        range_ = settings_.range;
        if (!(range_ > 0.0))
            range_ = 0.2 * si_->getMaximumExtent();  // what ompl::tools::SelfConfig picks for RRT-Connect
        realVector_ = ss->getType() == ob::STATE_SPACE_REAL_VECTOR;
        const ob::MotionValidator *validator = si_->getMotionValidator().get();
        // OMPL's, or a subclass of it (PathLab's adds a cancel check): a subclass of DiscreteMotionValidator is
        // taken to check a one-step motion by its end state, as OMPL's does. An exact-type test missed
        // PathLab's, and Bezier then checked every probed node twice on the arm (18 % of its checks).
        discreteValidator_ = dynamic_cast<const ob::DiscreteMotionValidator *>(validator) != nullptr;
        dimension_ = si_->getStateDimension();
        fineRadius_ = std::max(0.0, settings_.fineRadius) * segment_;
    }

    const CurveSpace &space() const
    {
        return space_;
    }
    /// Curves from now on live in joint space (nullptr) or the workspace of @p kinematics.
    void setCurveSpace(const ToolKinematics *kinematics)
    {
        space_ = CurveSpace(si_, kinematics);
    }
    double jointStep() const
    {
        return jointStep_;
    }
    void setWorkspaceScale(double length)
    {
        workspaceStep_ = std::max(1e-9, length) / std::max(2u, settings_.nodes);
    }

    // ---- Checks ------------------------------------------------------------------------------------------

    enum class Step
    {
        Ok,
        Rejected,  // the motion validator says no, though the sampled states are valid
        Invalid    // a state on the motion is invalid
    };

    bool valid(const ob::State *state) const
    {
        ++stats_.checks;
        return si_->isValid(state);
    }

    /// valid() for a node of a traced curve. With a certifier (and fine checks on, the only use of it) the
    /// certifier checks it instead, in the same one check: a certified node is valid and so is its
    /// neighbourhood (@p certified set), so the steps between certified nodes need no fine checks.
    bool validNode(const ob::State *state, char &certified) const
    {
        certified = 0;
        if (!certifier_ || !fineChecksOn())
            return valid(state);
        ++stats_.checks;
        const ValidityCertifier::Certainty c = certifier_->certify(state);
        certified = c == ValidityCertifier::Certainty::Certified ? 1 : 0;
        return c != ValidityCertifier::Certainty::Invalid;
    }

    /// checkMotion(a, b); then, when @p fine and check_substeps > 1, the interior points (fineInterior()).
    /// With @p certified, b is a curve node: see validNode().
    Step checkStep(const ob::State *a, const ob::State *b, bool fine, char *certified = nullptr) const
    {
        const unsigned int steps = si_->getStateSpace()->validSegmentCount(a, b);
        if (discreteValidator_ && steps <= 1)
        {
            // What DiscreteMotionValidator::checkMotion() does for one step (it checks b alone), without the
            // queue it allocates on every call: curves are traced one step at a time.
            if (!(certified ? validNode(b, *certified) : valid(b)))
                return Step::Invalid;
        }
        else
        {
            stats_.checks += steps;
            if (!si_->checkMotion(a, b))
                return valid(b) ? Step::Rejected : Step::Invalid;
        }
        if (!fine || settings_.checkSubsteps <= 1)
            return Step::Ok;
        return fineInterior(a, b) ? Step::Ok : Step::Invalid;
    }
    bool fineMotion(const ob::State *a, const ob::State *b) const
    {
        return checkStep(a, b, true) == Step::Ok;
    }

    /// The interior points a + (b − a)·j/n, n = ⌈|ab| / (L / check_substeps)⌉ (L: the space's longest valid
    /// segment): the segment passes a test run check_substeps times finer than the space's resolution, which
    /// matters where a curve grazes an obstacle. A failing point becomes a witness.
    bool fineInterior(const ob::State *a, const ob::State *b) const
    {
        const auto n = static_cast<unsigned int>(std::ceil(si_->distance(a, b) / fineSpacing_));
        for (unsigned int j = 1; j < n; ++j)
        {
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(n), probe_);
            ++stats_.fineChecks;
            if (!valid(probe_))
            {
                addWitness(probe_);
                return false;
            }
        }
        return true;
    }

    /// Straight motions a → b, each between known-valid states, at the space's resolution: the states
    /// DiscreteMotionValidator checks, in its bisection order, level by level across all the motions at once,
    /// so that a blocked one is usually found after a few checks. The invalid state found becomes a witness.
    /// With @p stride > 1 a probe: only every stride-th of those states. Used for shortcuts, detours and the
    /// search's chains: what is returned is checked again node by node as part of the curve. @p failed receives
    /// the index of a blocked motion.
    using StatePair = std::pair<const ob::State *, const ob::State *>;
    bool linesValid(const StatePair *motions, std::size_t count, unsigned int stride = 1,
                    std::size_t *failed = nullptr) const
    {
        bisection_.clear();
        for (std::size_t index = 0; index < count; ++index)
        {
            const auto &[a, b] = motions[index];
            const unsigned int nd = si_->getStateSpace()->validSegmentCount(a, b);
            const unsigned int last = (nd - 1) / stride;  // probed states stride·1 … stride·last
            if (last >= 1)
                bisection_.push_back({static_cast<unsigned int>(index), 1u, last, nd});
        }
        for (std::size_t head = 0; head < bisection_.size(); ++head)
        {
            const Interval x = bisection_[head];
            const auto &[a, b] = motions[x.motion];
            const unsigned int mid = (x.lo + x.hi) / 2;
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(mid * stride) / static_cast<double>(x.count),
                                              probe_);
            if (!valid(probe_))
            {
                addWitness(probe_);
                if (failed)
                    *failed = x.motion;
                return false;
            }
            if (x.lo < mid)
                bisection_.push_back({x.motion, x.lo, mid - 1, x.count});
            if (x.hi > mid)
                bisection_.push_back({x.motion, mid + 1, x.hi, x.count});
            if ((head & 15) == 15 && ptc_)
                return false;
        }
        return true;
    }
    bool linesValid(std::initializer_list<StatePair> motions, unsigned int stride = 1) const
    {
        return linesValid(motions.begin(), motions.size(), stride);
    }
    bool lineValid(const ob::State *a, const ob::State *b, unsigned int stride = 1) const
    {
        const StatePair motion{a, b};
        return linesValid(&motion, 1, stride);
    }

    // ---- Witnesses: invalid states found by this solve, around which segments get fine checks ------------

    bool fineChecksOn() const
    {
        return settings_.checkSubsteps > 1 && settings_.fineChecks > 0;
    }

    /// Records an invalid state, standing for an obstacle of about @p extent (joint-space radius) around it.
    void addWitness(const ob::State *state, double extent = 0.0) const
    {
        if (!fineChecksOn() || settings_.fineChecks != 1 || witnessCount_ >= kMaxWitnesses)
            return;
        ++witnessCount_;
        witnessExtent_.push_back(extent);
        if (realVector_)
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            witnessValues_.insert(witnessValues_.end(), v, v + dimension_);
        }
        else
            witnessStates_.push(state);
    }

    /// Distance from @p state to the nearest witness's obstacle (its distance less its extent; kInf without
    /// witnesses).
    double witnessDistance(const ob::State *state) const
    {
        double best = kInf;
        if (realVector_)
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            for (std::size_t k = 0, w = 0; k < witnessValues_.size(); k += dimension_, ++w)
            {
                const double reach = best + witnessExtent_[w];  // a farther witness cannot improve
                const double reach2 = reach * reach;
                double d2 = 0.0;
                for (unsigned int j = 0; j < dimension_ && d2 < reach2; ++j)
                {
                    const double x = v[j] - witnessValues_[k + j];
                    d2 += x * x;
                }
                if (d2 < reach2)
                    best = std::sqrt(d2) - witnessExtent_[w];
            }
            return best;
        }
        for (std::size_t w = 0; w < witnessStates_.size(); ++w)
            best = std::min(best, si_->distance(state, witnessStates_[w]) - witnessExtent_[w]);
        return best;
    }

    /// Fine checks (fineInterior()) of the steps of @p t (a complete, valid trace from @p start) where
    /// fine_checks asks for them. With a certifier: every step not certified at both ends (a certified step, at
    /// most twice the certified radius long, has every state within the radius of one end), so the trace
    /// passes a re-check at any finer resolution where it is certified and at check_substeps times the
    /// space's resolution elsewhere, whatever obstacles the solve ran into. Without: every step, or the steps
    /// ending within fine_radius of a witness. Steps already fine-checked are skipped. Returns the first failing
    /// node (marked in the trace), or kNone.
    std::size_t fineVerify(const ob::State *start, Trace &t, bool everywhere = false) const
    {
        if (!fineChecksOn())
            return kNone;
        everywhere = everywhere || settings_.fineChecks >= 2 || witnessCount_ >= kMaxWitnesses;
        t.fine.resize(t.states.size(), 0);
        t.certified.resize(t.states.size(), 0);
        const bool byCertificate = certifier_ && settings_.fineChecks < 2;
        bool prevCertified = false;
        if (byCertificate)
        {
            ++stats_.checks;
            prevCertified = certifier_->certify(start) == ValidityCertifier::Certainty::Certified;
        }
        const double reach = byCertificate ? 2.0 * certifier_->certifiedRadius() : 0.0;
        const ob::State *prev = start;
        const ob::State *anchor = nullptr;  // states within `slack` of it are farther than fine_radius from
        double slack = -1.0;                // every witness (triangle inequality)
        for (std::size_t i = 0; i < t.states.size(); ++i)
        {
            const ob::State *s = t.states[i];
            if (!t.fine[i])
            {
                bool need = everywhere;
                if (byCertificate)
                    need = !(prevCertified && t.certified[i] && si_->distance(prev, s) <= reach);
                else if (!need && witnessCount_ > 0 && !(anchor && si_->distance(anchor, s) < slack))
                {
                    const double d = witnessDistance(s);
                    need = d <= fineRadius_ * thinScale_;
                    anchor = s;
                    slack = d - fineRadius_ * thinScale_;
                }
                if (need)
                {
                    if (ptc_)  // a step's fine checks cost check_substeps − 1 checks: ask every time
                    {
                        t.timedOut = true;
                        t.complete = false;
                        return i;
                    }
                    if (!fineInterior(prev, s))
                    {
                        t.failAt(i);
                        return i;
                    }
                    t.fine[i] = 1;
                }
            }
            prevCertified = t.certified[i] != 0;
            prev = s;
        }
        return kNone;
    }

    // ---- Curves node by node ------------------------------------------------------------------------------

    /// The paper's partition: `nodes` parameters uniform in λ (or arc length); joint curves are densified
    /// between them so that each straight step is one checkMotion() step.
    std::vector<double> paperNodes(const BezierCurve &curve) const
    {
        const std::size_t count = std::max(2u, settings_.nodes);
        std::vector<double> partition =
            settings_.arcLengthNodes ? curve.arcLengthParameters(count) : BezierCurve::uniformParameters(count);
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
    /// branch jump). With @p stride > 1 a probe pass: only every stride-th node (and the last) is checked,
    /// for validity alone, which finds a blocked curve at a fraction of the cost of checking it.
    void trace(const BezierCurve &curve, const std::vector<double> *base, const ob::State *start, TraceMode mode,
               bool fine, Trace &out, unsigned int stride = 1) const
    {
        out.reset();
        NodeChecker checker(*this, start, mode, fine, stride, out);
        Vec &p = point_;
        p.resize(curve.dimension());
        std::optional<BezierChordStepper> stepper;
        if (!base)
            stepper.emplace(curve, space_.workspace() ? workspaceStep_ : jointStep_);
        std::size_t k = 1;
        auto nextBase = [&](double &lambda)
        {
            if (stepper)
                return stepper->next(lambda, p);
            if (k >= base->size())
                return false;
            lambda = (*base)[k++];
            return true;
        };
        std::size_t counter = 0;
        auto timedOut = [&]
        {
            if ((++counter & 7) != 0 || !ptc_)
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

    /// Finishes a probe pass that found nothing (trace() with stride > 1): checks the steps between the nodes
    /// it checked, in order, as a stride-1 trace would (same nodes, checkStep() from each node to the next).
    /// With DiscreteMotionValidator, a one-step motion to a node the probe checked is not checked again.
    /// A failing step turns the trace into one failing there. With coarse certificates (a ValidityCertifier
    /// with a coarseRadius(), and a DiscreteMotionValidator, whose checks they subsume) the nodes go in
    /// stretches: when the polyline from the last anchor through a stretch is at most twice the coarse radius
    /// long and both of its ends are coarse-certified, every state on it lies in one of their balls, so the
    /// stretch is valid, fine checks included, without a check of its own.
    void completeProbe(const ob::State *start, Trace &t) const
    {
        const std::size_t n = t.states.size();
        t.fine.resize(n, 0);
        t.certified.resize(n, 0);
        const ob::State *prev = start;
        std::size_t checked = 0;
        // One node as a stride-1 trace checks it; false when the trace now fails there (or timed out).
        auto checkNode = [&](std::size_t i)
        {
            if ((++checked & 7) == 0 && ptc_)
            {
                t.timedOut = true;
                t.complete = false;
                return false;
            }
            const ob::State *s = t.states[i];
            const bool known =
                t.probed[i] && discreteValidator_ && si_->getStateSpace()->validSegmentCount(prev, s) <= 1;
            if (!known)
            {
                const Step step = !si_->satisfiesBounds(s) ? Step::Invalid : checkStep(prev, s, false, &t.certified[i]);
                if (step != Step::Ok || t.mapping[i] == NodeMap::Jump)
                {
                    const BezierFailureKind kind = t.mapping[i] == NodeMap::Jump && step == Step::Ok ?
                                                       BezierFailureKind::BranchJump :
                                                   step == Step::Rejected ? BezierFailureKind::InvalidMotion :
                                                                            BezierFailureKind::Collision;
                    if (kind == BezierFailureKind::Collision)
                        addWitness(s);
                    t.failAt(i);
                    t.issues.back().kind = kind;
                    return false;
                }
            }
            prev = s;
            return true;
        };
        const double coarse = certifier_ && fineChecksOn() && discreteValidator_ ? certifier_->coarseRadius() : 0.0;
        const auto stretch = static_cast<std::size_t>(coarse > 0.0 ? 2.0 * coarse / jointStep_ : 0.0);
        if (stretch < 2)
        {
            for (std::size_t i = 0; i < n; ++i)
                if (!checkNode(i))
                    return;
            return;
        }
        auto coarseCertified = [&](const ob::State *s)
        {
            ++stats_.checks;
            return certifier_->certifyCoarse(s);
        };
        // In clutter, where coarse balls rarely fit, a failed attempt is followed by 1, 2, 4 or 8 stretches
        // checked node by node without trying, so trying costs at most about one check per few stretches.
        bool anchorKnown = false, anchorCertified = false;  // about `prev`, the last node passed
        unsigned int backoff = 0, pause = 0;
        for (std::size_t i = 0; i < n;)
        {
            const std::size_t j = std::min(i + stretch, n) - 1;
            bool endCertified = false, endKnown = false;
            if (pause > 0)
            {
                --pause;
                for (std::size_t k = i; k <= j; ++k)
                    if (!checkNode(k))
                        return;
                anchorKnown = false;
                i = j + 1;
                continue;
            }
            if (!anchorKnown)
            {
                anchorCertified = coarseCertified(prev);
                anchorKnown = true;
            }
            if (anchorCertified)
            {
                // Workspace curves: a branch jump or an unreachable node is never skipped.
                double length = 0.0;
                const ob::State *a = prev;
                for (std::size_t k = i; k <= j && length <= 2.0 * coarse; ++k)
                {
                    length += t.mapping[k] == NodeMap::Ok ? si_->distance(a, t.states[k]) : kInf;
                    a = t.states[k];
                }
                if (length <= 2.0 * coarse && si_->satisfiesBounds(t.states[j]))
                {
                    endCertified = coarseCertified(t.states[j]);
                    endKnown = true;
                }
            }
            if (anchorCertified && endCertified)
            {
                for (std::size_t k = i; k <= j; ++k)
                {
                    t.valid[k] = 1;
                    t.fine[k] = 1;  // the steps are valid all along: no fine checks either
                }
                t.certified[j] = 1;  // its coarse ball holds its fine one
                prev = t.states[j];
                backoff = 0;
            }
            else
            {
                for (std::size_t k = i; k <= j; ++k)
                    if (!checkNode(k))
                        return;
                pause = backoff = std::min(8u, std::max(1u, 2 * backoff));
            }
            anchorKnown = endKnown;
            anchorCertified = endCertified;
            i = j + 1;
        }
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
    /// otherwise the degree goes up. Every curve is first probed at every probe-stride-th node (validity
    /// only); only a curve that passes is traced step by step, then fine-checked near witnesses. Shaping
    /// stops once it has spent shaping_budget times the straight curve's checks, so when one curve cannot do
    /// it the planner moves on to the waypoint search quickly.
    bool shape(const ob::State *start, const ob::State *goal, BezierCurve &curveOut, Trace &traceOut)
    {
        const Vec s = space_.pointOf(start);
        const Vec g = space_.pointOf(goal);
        BezierCurve best = BezierCurve::line(s, g);
        if (space_.workspace())
            setWorkspaceScale((g - s).norm());
        auto evaluate = [&](const BezierCurve &curve, Trace &t)
        {
            trace(curve, nullptr, start, TraceMode::FirstRun, false, t, probeStride_);
            if (t.ok())
                completeProbe(start, t);
            if (t.ok())
                fineVerify(start, t);
        };
        // The straight curve: probed, traced, and when free fine-checked everywhere (nothing else was checked
        // around it; still the cheapest solution there is).
        trace(best, nullptr, start, TraceMode::FirstRun, false, traceOut, probeStride_);
        if (traceOut.ok())
            completeProbe(start, traceOut);
        if (traceOut.ok())
            fineVerify(start, traceOut, true);
        if (!traceOut.issues.empty())
            rememberLineFailure(start, traceOut);
        if (traceOut.ok())
        {
            curveOut = best;
            return true;
        }
        if (traceOut.timedOut || traceOut.issues.empty() || settings_.maxIterations == 0 ||
            !(settings_.shapingBudget > 0.0))
            return false;
        // Budget: shaping_budget times the straight curve's checks (its length in checkMotion() steps).
        // Workspace curves: the nodes mapped so far, extrapolated over the whole curve.
        const double lineChecks = std::max(16.0, space_.workspace() ? static_cast<double>(traceOut.states.size()) /
                                                                          std::max(1e-3, traceOut.lambdas.back()) :
                                                                      (g - s).norm() / jointStep_);
        const auto budget = static_cast<std::size_t>(settings_.shapingBudget * lineChecks);
        const std::size_t budgetStart = stats_.checks;
        auto withinBudget = [&]
        {
            return stats_.checks - budgetStart < budget;
        };
        const double lineLength = std::max(1e-12, (g - s).norm());
        double bestScore = score(traceOut);
        Trace candidateTrace(si_, cache_);
        Trace chosenTrace(si_, cache_);
        unsigned int stalls = 0;
        StateList scratch(si_);
        ob::State *sample = scratch.push();
        const double limit = 2.0 * si_->getMaximumExtent();
        for (unsigned int iteration = 0; iteration < settings_.maxIterations && withinBudget() && !ptc_; ++iteration)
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
            for (int ring = 0; ring < 10 && candidates < 6 && radius <= limit && withinBudget() && !ptc_;
                 ++ring, radius *= 2.0)
                for (int k = 0; k < 8 && candidates < 6 && !ptc_; ++k)
                {
                    sampler_.sampleUniformNear(sample, around, radius);
                    if (!si_->satisfiesBounds(sample) || !valid(sample))
                        continue;
                    ++candidates;
                    BezierCurve candidate = best;
                    push(candidate, {issue.lambdaBegin, lambda, issue.lambdaEnd},
                         (space_.pointOf(sample) - p) * (1.25 + 0.25 * stalls));
                    // A curve much longer than the straight one costs more to check than a detour; rings only
                    // grow from here.
                    if (polylineLength(candidate, 8) > kMaxStretch * lineLength)
                    {
                        ring = 10;
                        break;
                    }
                    evaluate(candidate, candidateTrace);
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

    /// Stage 2a, after the straight curve failed: a free waypoint W sampled around the middle of its first
    /// failing run (rings of doubling radius, from half the run's length) such that both legs start → W → goal
    /// pass a probe (linesValid() at the probe stride, both legs bisected together, so most blocked candidates cost
    /// a few checks); @p fitAround then fits and checks the curve around start, W, goal (the legs only
    /// probed). One obstacle across the straight curve is usually passed this way, with a path much shorter
    /// than a tree search's. Spends at most kDetourBudget times the straight curve's checks.
    bool detour(const ob::State *start, const ob::State *goal, StateList &store,
                const std::function<bool(const std::vector<const ob::State *> &)> &fitAround) const
    {
        if (!hasLineFailure_)
            return false;
        const double lineChecks = std::max(16.0, si_->distance(start, goal) / segment_);
        const auto budget = static_cast<std::size_t>(kDetourBudget * lineChecks);
        const std::size_t checksBefore = stats_.checks;
        StateList scratch(si_);
        double radius = std::max(2.0 * jointStep_, 0.5 * lineRun_);
        const double limit = 2.0 * si_->getMaximumExtent();
        for (int ring = 0; ring < 16 && radius <= limit; ++ring, radius *= 2.0)
            for (int k = 0; k < 3; ++k)
            {
                if (ptc_ || stats_.checks - checksBefore >= budget)
                    return false;
                ob::State *w = store.push();
                sampler_.sampleUniformNear(w, lineAround_, radius);
                if (!si_->satisfiesBounds(w) || !valid(w) || !linesValid({{start, w}, {w, goal}}, probeStride_))
                {
                    store.pop();
                    continue;
                }
                // Pull W towards the straight curve while both legs still pass (bisection): a shorter path.
                ob::State *pulled = scratch.empty() ? scratch.push() : scratch[0];
                ob::State *from = scratch.size() < 2 ? scratch.push() : scratch[1];
                si_->copyState(from, w);
                double lo = 0.0;
                double hi = 1.0;
                for (int pull = 0; pull < kDetourPulls && !ptc_; ++pull)
                {
                    const double t = 0.5 * (lo + hi);
                    si_->getStateSpace()->interpolate(from, lineAround_, t, pulled);
                    if (valid(pulled) && linesValid({{start, pulled}, {pulled, goal}}, probeStride_))
                    {
                        lo = t;
                        si_->copyState(w, pulled);
                    }
                    else
                        hi = t;
                }
                if (fitAround({start, w, goal}))
                    return true;
            }
        return false;
    }

    /// Bidirectional search for a collision-free waypoint sequence: RRT-Connect's grow and connect (same
    /// range, nearest-neighbour structure and alternation). With lazy_search, growing checks only each new
    /// state; once the trees connect, the start–goal chain is shortcut (shortcutChain()), which checks the
    /// motions it keeps and nothing else, and a chain motion found invalid cuts its subtree off (Lazy RRT,
    /// Bohlin and Kavraki's lazy checking). Most motions of a tree are never on the chain, and most chain
    /// motions are skipped by shortcuts, so this costs far fewer checks than checking every extension.
    /// The waypoints returned are shortcut already (when the shortcut parameter is on).
    bool search(const std::vector<const ob::State *> &starts, std::vector<const ob::State *> &goalStates,
                const std::function<const ob::State *()> &nextGoal, const ob::GoalSampleableRegion *goal,
                StateList &store, std::vector<const ob::State *> &waypoints)
    {
        ++stats_.searchRounds;
        std::deque<Motion> motions;
        using Tree = std::unique_ptr<ompl::NearestNeighbors<Motion *>>;
        auto makeTree = [&]
        {
            Tree tree(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(&planner_));
            const ob::SpaceInformation *si = si_;
            tree->setDistanceFunction([si](const Motion *a, const Motion *b)
                                      { return si->distance(a->state, b->state); });
            return tree;
        };
        Tree startTree = makeTree();
        Tree goalTree = makeTree();
        auto newMotion = [&](const ob::State *state, Motion *parent, bool inStartTree)
        {
            motions.emplace_back();
            Motion *m = &motions.back();
            m->state = store.push(state);
            m->parent = parent;
            m->root = parent ? parent->root : m->state;
            m->checked = parent == nullptr;
            m->startTree = inStartTree;
            if (parent)
                parent->children.push_back(m);
            return m;
        };
        for (const ob::State *s : starts)
            startTree->add(newMotion(s, nullptr, true));
        for (const ob::State *g : goalStates)
            goalTree->add(newMotion(g, nullptr, false));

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
        auto grow = [&](Tree &tree, bool fromStart, Motion *&added)
        {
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
            bool ok = false;
            if (settings_.lazySearch)
                ok = valid(destination);
            else
            {
                // Directed: motions are checked in path direction, towards the goal.
                stats_.checks += si_->getStateSpace()->validSegmentCount(nearest->state, destination);
                ok = fromStart ? si_->checkMotion(nearest->state, destination) :
                                 valid(destination) && si_->checkMotion(destination, nearest->state);
            }
            if (!ok)
                return Grow::Trapped;
            added = newMotion(destination, nearest, fromStart);
            added->checked = !settings_.lazySearch;
            tree->add(added);
            return reach ? Grow::Reached : Grow::Advanced;
        };
        // Cuts `m` and everything grown from it off its tree.
        auto cut = [&](Motion *m)
        {
            Tree &tree = m->startTree ? startTree : goalTree;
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

        bool fromStart = true;
        unsigned int sampledGoals = static_cast<unsigned int>(goalStates.size());
        while (!ptc_)
        {
            if (goalTree->size() == 0 || sampledGoals < goalTree->size() / 2)
            {
                if (const ob::State *g = nextGoal())
                {
                    goalStates.push_back(g);
                    goalTree->add(newMotion(g, nullptr, false));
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
                    if (goal->isStartGoalPairValid(startSide->root, goalSide->root))
                    {
                        // The chain in path order; edge[k] is the motion joining points k and k+1. Both trees
                        // hold the connection state: keep it once.
                        std::vector<const ob::State *> points;
                        std::vector<Motion *> edges;
                        std::vector<Motion *> head;
                        for (Motion *m = startSide; m; m = m->parent)
                            head.push_back(m);
                        for (std::size_t i = head.size(); i-- > 0;)
                        {
                            points.push_back(head[i]->state);
                            if (i > 0)
                                edges.push_back(head[i - 1]);
                        }
                        for (Motion *m = goalSide; m->parent; m = m->parent)
                        {
                            edges.push_back(m);
                            points.push_back(m->parent->state);
                        }
                        // Lazy: the chain's unchecked motions first, all bisected together (a blocked one is
                        // usually found in a few checks), then the shortcuts.
                        std::vector<StatePair> unchecked;
                        std::vector<Motion *> owners;
                        for (std::size_t k = 0; k < edges.size(); ++k)
                            if (!edges[k]->checked)
                            {
                                unchecked.emplace_back(points[k], points[k + 1]);
                                owners.push_back(edges[k]);
                            }
                        std::size_t failed = kNone;
                        if (!linesValid(unchecked.data(), unchecked.size(), 1, &failed))
                        {
                            if (failed != kNone)
                                cut(owners[failed]);
                        }
                        else
                        {
                            for (Motion *m : owners)
                                m->checked = true;
                            Motion *broken = nullptr;
                            if (shortcutChain(points, edges, waypoints, broken, 1))
                                return true;
                        }
                    }
                }
            }
            fromStart = !fromStart;
        }
        return false;
    }

    /// Greedy shortcut of a chain whose motions may be unchecked: from each kept waypoint, the farthest later
    /// one it sees (lineValid(), probing every @p stride-th state) is next; where none is seen, the chain's own motion to the next point is
    /// checked (checkMotion(), once: it is marked checked). Work is bounded by twice the chain's length in
    /// checks. False when a chain motion is invalid (@p broken) or the termination condition fired.
    bool shortcutChain(const std::vector<const ob::State *> &points, const std::vector<Motion *> &edges,
                       std::vector<const ob::State *> &out, Motion *&broken, unsigned int stride) const
    {
        ScopedTimer timer(stats_.shortcutSeconds);
        broken = nullptr;
        double length = 0.0;
        for (std::size_t i = 0; i + 1 < points.size(); ++i)
            length += si_->distance(points[i], points[i + 1]);
        const std::size_t budgetStart = stats_.checks;
        const auto budget = static_cast<std::size_t>(2.0 * length / segment_) + 16;
        std::vector<const ob::State *> result{points.front()};
        const std::size_t last = points.size() - 1;
        for (std::size_t i = 0; i < last;)
        {
            if (ptc_)
                return false;
            std::size_t next = kNone;
            if (settings_.shortcut)
                for (std::size_t j = last; j > i + 1 && stats_.checks - budgetStart < budget; --j)
                    if (lineValid(points[i], points[j], stride))
                    {
                        next = j;
                        break;
                    }
            if (next == kNone)
            {
                Motion *m = edges[i];
                if (!m->checked)
                {
                    // Path direction: parent → child in the start tree, child → parent in the goal tree.
                    stats_.checks += si_->getStateSpace()->validSegmentCount(points[i], points[i + 1]);
                    if (!si_->checkMotion(points[i], points[i + 1]))
                    {
                        broken = m;
                        return false;
                    }
                    m->checked = true;
                }
                next = i + 1;
            }
            result.push_back(points[next]);
            i = next;
        }
        out = std::move(result);
        return true;
    }

    /// Greedy shortcut of a waypoint sequence whose motions are valid (smoothPath()'s input).
    void shortcut(std::vector<const ob::State *> &w) const
    {
        if (w.size() <= 2)
            return;
        std::deque<Motion> checkedEdges(w.size() - 1);
        std::vector<Motion *> edges;
        for (Motion &m : checkedEdges)
        {
            m.checked = true;
            edges.push_back(&m);
        }
        std::vector<const ob::State *> out;
        Motion *broken = nullptr;
        if (shortcutChain(w, edges, out, broken, 1))
            w = std::move(out);
    }

    /// Fits a clamped B-spline of degree segment_degree around the waypoint polyline (see CornerPolygon) and
    /// repairs it until every piece traces collision-free: a colliding piece at a corner quarters that corner's
    /// rounding; a colliding straight piece (or a corner that fails even when tight) gets a new waypoint: a free
    /// state near the failure that both edge halves reach (joint curves), or the joint-space midpoint of the
    /// edge (workspace curves). Pieces are traced step by step; once all pass, the steps near witnesses get
    /// their fine checks, and a piece failing those is repaired the same way. With @p probedEdges the input's
    /// motions were only probed: a straight piece that fails has its edge checked in full first, and the fit
    /// gives up (false) when the edge itself is blocked, or after kFitBudget polylines' worth of checks.
    bool fit(const std::vector<const ob::State *> &input, StateList &store, PiecewiseBezier &curveOut,
             StateList &pathOut, bool probedEdges = false)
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
        std::vector<char> edgeChecked(w.size() - 1, probedEdges ? 0 : 1);
        const double alphaMin = 1.0 / 1024.0;
        const std::size_t maxWaypoints = 4 * w.size() + 64;

        struct Cached
        {
            Eigen::MatrixXd points;
            const ob::State *start = nullptr;
            std::unique_ptr<Trace> trace;
        };
        std::vector<Cached> cache;
        std::vector<std::unique_ptr<Trace>> &spare = tracePool_;  // traces (and their states) for reuse
        struct Recycle  // gives the cached traces back to the pool however fit() ends
        {
            std::vector<Cached> &cache;
            std::vector<std::unique_ptr<Trace>> &pool;
            ~Recycle()
            {
                for (Cached &c : cache)
                    if (c.trace)
                        pool.push_back(std::move(c.trace));
            }
        } recycle{cache, spare};
        auto newTrace = [&]
        {
            if (spare.empty())
                return std::make_unique<Trace>(si_, cache_);
            std::unique_ptr<Trace> t = std::move(spare.back());
            spare.pop_back();
            return t;
        };
        const ob::State *start = states.front();
        // Planning mode: a fit that needs many repairs gives up, so the planner can try other waypoints.
        double jointLength = 0.0;
        for (std::size_t i = 1; i < states.size(); ++i)
            jointLength += si_->distance(states[i - 1], states[i]);
        const std::size_t checksBefore = stats_.checks;
        const auto budget = static_cast<std::size_t>(kFitBudget * jointLength / segment_) + 512;

        for (unsigned int pass = 0; pass < 64; ++pass)
        {
            if (ptc_ || (probedEdges && stats_.checks - checksBefore > budget))
                return false;
            ++stats_.repairPasses;
            const CornerPolygon poly = buildCornerPolygon(w, alpha, p);
            const PiecewiseBezier pw = BSpline::clampedUniform(p, poly.points).toPiecewiseBezier();
            std::vector<Cached> traced(pw.segmentCount());
            std::vector<std::size_t> failing;
            std::vector<const ob::State *> starts(pw.segmentCount());
            const ob::State *segmentStart = start;
            for (std::size_t s = 0; s < pw.segmentCount(); ++s)
            {
                const BezierCurve &segment = pw.segment(s);
                Cached &c = traced[s];
                c.points = segment.controlPoints();
                c.start = segmentStart;
                starts[s] = segmentStart;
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
                    c.trace = newTrace();
                    // Probed first, as shaped curves are: a blocked piece is found in a few checks, and a free
                    // one is completed in stretches where coarse certificates allow.
                    trace(segment, nullptr, segmentStart, TraceMode::FirstFailure, false, *c.trace, probeStride_);
                    if (c.trace->ok())
                        completeProbe(segmentStart, *c.trace);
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
            for (Cached &old : cache)
                if (old.trace)
                    spare.push_back(std::move(old.trace));
            cache = std::move(traced);
            if (failing.empty())
            {
                // Every piece passes step by step: now the fine checks near witnesses, piece by piece.
                for (std::size_t s = 0; s < cache.size(); ++s)
                {
                    fineVerify(starts[s], *cache[s].trace);
                    if (cache[s].trace->timedOut)
                        return false;
                    if (!cache[s].trace->ok())
                        failing.push_back(s);
                }
            }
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
                    // A straight piece on a waypoint edge: is the edge itself free?
                    const auto e = static_cast<std::size_t>(edge);
                    if (!edgeChecked[e] && !space_.workspace())  // workspace pieces do not follow joint edges
                    {
                        if (!lineValid(states[e], states[e + 1]))
                            return false;
                        edgeChecked[e] = 1;
                    }
                    split.emplace(e, bad);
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
                alpha[j] *= 0.25;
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
                    char checked = edgeChecked[e];
                    if (space_.workspace() || !it->second)
                        // Workspace curves: the tool-point polyline is not the joint path; halving the joint
                        // edge brings the two together.
                        si_->getStateSpace()->interpolate(states[e], states[e + 1], 0.5, inserted);
                    else if (!freeWaypoint(states[e], states[e + 1], it->second, inserted))
                        return false;
                    else
                        checked = 1;  // both new edges were checked in full
                    edgeChecked[e] = checked;
                    edgeChecked.insert(edgeChecked.begin() + static_cast<std::ptrdiff_t>(e + 1), checked);
                    states.insert(states.begin() + static_cast<std::ptrdiff_t>(e + 1), inserted);
                    w.insert(w.begin() + static_cast<std::ptrdiff_t>(e + 1), space_.pointOf(inserted));
                    alpha.insert(alpha.begin() + static_cast<std::ptrdiff_t>(e + 1), 0.5);
                }
                for (Cached &c : cache)
                    if (c.trace)
                        spare.push_back(std::move(c.trace));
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
    static constexpr unsigned int kProbeStride = 4;    // probes check every 4th state until obstacles are seen
    static constexpr double kDetourBudget = 3.0;       // detour(): at most 3 straight curves' worth of checks
    static constexpr double kFitBudget = 8.0;          // fit() of probed waypoints: 8 polylines' worth
    static constexpr double kThinRun = 12.0;           // obstacles crossed in fewer steps count as thin
    static constexpr double kMaxStretch = 2.5;         // shaped curves at most 2.5 times the straight one
    static constexpr int kDetourPulls = 1;             // bisection steps pulling a detour waypoint in
    static constexpr std::size_t kMaxWitnesses = 512;  // beyond: fine checks everywhere

    /// Where the straight curve failed first, for detour(): a state in the middle of the failing run (or the
    /// last mapped one before it) and the run's joint-space length.
    void rememberLineFailure(const ob::State *start, const Trace &t)
    {
        const auto [first, last] = t.issueNodes.front();
        const std::size_t mid = (first + last) / 2;
        const ob::State *before = first == 0 ? start : t.states[first - 1];
        const ob::State *after = t.states[std::min(last + 1, t.states.size() - 1)];
        if (!lineAround_)
            lineAround_ = scratch_.push();
        si_->copyState(lineAround_, t.mapping[mid] == NodeMap::Ok ? t.states[mid] : before);
        lineRun_ = si_->distance(before, after);
        // Probes step a quarter of the obstacle's thickness along the straight curve (2 to 16 states): thick
        // obstacles are found as surely with fewer checks.
        observeRun(lineRun_);
        probeStride_ = static_cast<unsigned int>(std::clamp(std::lround(0.25 * lineRun_ / segment_), 2L, 16L));
        hasLineFailure_ = true;
    }

    /// The straight curve crossed an obstacle in a run of @p length (joint space). Sub-step cuts happen at
    /// obstacles that are thin, or have sharp features, on the scale of the space's resolution; a crossing longer
    /// than kThinRun steps tells that this problem's obstacles are thick, and fine checks keep closer to
    /// witnesses (radius scaled by (kThinRun steps / run)², at most 1). Measured: the paper's arm scenes cross
    /// in 23 to 100 steps, its planar scenes (walls 2 units thick) in 3 to 7.
    void observeRun(double length) const
    {
        if (length <= thickest_)
            return;
        thickest_ = length;
        thinScale_ = std::pow(std::min(1.0, kThinRun * segment_ / thickest_), 2.0);
    }

    static double distanceToSegment(const Vec &q, const Vec &a, const Vec &b)
    {
        const Vec ab = b - a;
        const double len2 = ab.squaredNorm();
        const double t = len2 > 0.0 ? std::min(1.0, std::max(0.0, (q - a).dot(ab) / len2)) : 0.0;
        return (a + t * ab - q).norm();
    }

    /// A free state near @p bad (rings of doubling radius) joined to @p a and @p b by free motions (checked at
    /// the space's resolution): the waypoint that routes a failing edge around what it grazes.
    bool freeWaypoint(const ob::State *a, const ob::State *b, const ob::State *bad, ob::State *out) const
    {
        for (double radius = jointStep_; radius <= si_->getMaximumExtent() && !ptc_; radius *= 2.0)
            for (int k = 0; k < 12; ++k)
            {
                sampler_.sampleUniformNear(out, bad, radius);
                if (si_->satisfiesBounds(out) && valid(out) && linesValid({{a, out}, {out, b}}))
                    return true;
            }
        return false;
    }

    /// The checking half of trace(): bounds, then checkStep() from the previous node when that one was
    /// valid, else plain validity. Consecutive failing nodes of one kind form one issue. A probe pass
    /// (stride > 1) checks the validity of every stride-th node and of the last one only.
    class NodeChecker
    {
    public:
        NodeChecker(const Engine &engine, const ob::State *start, TraceMode mode, bool fine, unsigned int stride,
                    Trace &out)
          : engine_(engine), prev_(start), mode_(mode), fine_(fine), stride_(std::max(1u, stride)), out_(out)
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
        bool check(std::size_t i, NodeMap mapping)
        {
            const ob::SpaceInformation *si = engine_.si_;
            const ob::State *s = out_.states[i];
            out_.valid[i] = 0;
            out_.probed[i] = stride_ > 1 ? 1 : 0;
            BezierFailureKind kind = BezierFailureKind::None;
            if (mapping == NodeMap::Unreachable)
                kind = BezierFailureKind::Unreachable;
            else if (!si->satisfiesBounds(s))
                kind = BezierFailureKind::OutOfBounds;
            else if (stride_ > 1)
            {
                if (!engine_.validNode(s, out_.certified[i]))
                    kind = BezierFailureKind::Collision;
            }
            else if (prevValid_)
            {
                const Step step = engine_.checkStep(prev_, s, fine_, &out_.certified[i]);
                if (step == Step::Rejected)
                    kind = BezierFailureKind::InvalidMotion;
                else if (step == Step::Invalid)
                    kind = BezierFailureKind::Collision;
                else if (mapping == NodeMap::Jump)
                    kind = BezierFailureKind::BranchJump;
            }
            else if (!engine_.validNode(s, out_.certified[i]))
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
                const double length = engine_.si_->distance(out_.states[runFirst_], out_.states[runLast_]);
                engine_.addWitness(out_.states[(runFirst_ + runLast_) / 2], 0.5 * length);
            }
            out_.issues.push_back(run_);
            out_.issueNodes.emplace_back(runFirst_, runLast_);
            open_ = false;
        }

        const Engine &engine_;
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

    /// Length of the polyline through @p count + 1 points of @p curve uniform in λ (a lower bound of the arc
    /// length, for cheap comparisons).
    double polylineLength(const BezierCurve &curve, int count) const
    {
        Vec &a = point_;
        Vec b(curve.dimension());
        a.resize(curve.dimension());
        curve.evaluate(0.0, a);
        double length = 0.0;
        for (int k = 1; k <= count; ++k)
        {
            curve.evaluate(static_cast<double>(k) / count, b);
            length += (b - a).norm();
            a.swap(b);
        }
        return length;
    }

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
    const ValidityCertifier *certifier_ = nullptr;  // null unless usable and the certify parameter is on
    StateCache *cache_ = nullptr;
    // Scratch (an Engine serves one thread): a probe state, a point, the bisection queue of lineValid().
    StateList scratch_{si_};
    ob::State *probe_ = nullptr;
    mutable Vec point_;
    std::vector<std::unique_ptr<Trace>> tracePool_;  // fit()'s traces, kept with their states between fits
    ob::State *lineAround_ = nullptr;
    unsigned int probeStride_ = kProbeStride;
    double lineRun_ = 0.0;
    bool hasLineFailure_ = false;
    struct Interval
    {
        unsigned int motion, lo, hi, count;  // states lo…hi of motion's count steps are still to check
    };
    mutable std::vector<Interval> bisection_;
    // Witnesses: flat joint values (RealVectorStateSpace) or states.
    mutable std::vector<double> witnessValues_;
    mutable std::vector<double> witnessExtent_;
    mutable StateList witnessStates_{si_};
    mutable std::size_t witnessCount_ = 0;
    bool realVector_ = false;
    bool discreteValidator_ = false;  // the space's motion validator is OMPL's DiscreteMotionValidator or derived
    unsigned int dimension_ = 0;
    double segment_ = 0.0;
    double fineSpacing_ = 0.0;
    double fineRadius_ = 0.0;
    mutable double thinScale_ = 1.0;
    mutable double thickest_ = 0.0;  // longest colliding run seen
    double jointStep_ = 0.0;
    double workspaceStep_ = 1.0;
    double range_ = 0.0;
};

/// True when the tool point of every probe state is its joint values (a point robot: the workspace is the state
/// space itself, and curves there are the same as joint curves without inverse kinematics at every node).
/// Probes: @p a, @p b, and the bounds' corners and centre.
bool isIdentity(const ob::SpaceInformation &si, const ToolKinematics &kinematics, const ob::State *a,
                const ob::State *b)
{
    const unsigned int n = si.getStateDimension();
    if (n != kinematics.workspaceDimension() || n > 3)
        return false;
    const auto &bounds = si.getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    StateList probes(&si);
    probes.push(a);
    probes.push(b);
    for (double t : {0.0, 0.5, 1.0})
    {
        auto *v = probes.push()->as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < n; ++i)
            v[i] = bounds.low[i] + t * (bounds.high[i] - bounds.low[i]);
    }
    for (std::size_t k = 0; k < probes.size(); ++k)
    {
        const Eigen::Vector3d p = kinematics.forward(probes[k]);
        const auto *v = probes[k]->as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < n; ++i)
            if (std::abs(p[i] - v[i]) > 1e-12 * std::max(1.0, std::abs(v[i])))
                return false;
    }
    return true;
}

/// Whether the planning mode's curves live in the workspace of @p kinematics: always for a space that is no
/// RealVectorStateSpace (joint curves need one), else where the tool point fixes the configuration up to the
/// branch (no more joints than tool coordinates) and the kinematics are not the identity.
bool planInWorkspace(const ob::SpaceInformation &si, const ToolKinematics &kinematics, const ob::State *a,
                     const ob::State *b)
{
    if (si.getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR)
        return true;
    return si.getStateDimension() <= kinematics.workspaceDimension() && !isIdentity(si, kinematics, a, b);
}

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
            out << " (" << issue.obstacle << ")";  // the describer's words, e.g. "link 'a' hits obstacle 'b'"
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
    declareParam<double>("shaping_budget", this, &Bezier::setShapingBudget, &Bezier::getShapingBudget, "0.:0.25:16.");
    declareParam<unsigned int>("segment_degree", this, &Bezier::setSegmentDegree, &Bezier::getSegmentDegree, "3:1:5");
    declareParam<bool>("use_workspace", this, &Bezier::setUseWorkspace, &Bezier::getUseWorkspace, "0,1");
    declareParam<double>("range", this, &Bezier::setRange, &Bezier::getRange, "0.:1.:10000.");
    declareParam<bool>("shortcut", this, &Bezier::setShortcut, &Bezier::getShortcut, "0,1");
    declareParam<unsigned int>("check_substeps", this, &Bezier::setCheckSubsteps, &Bezier::getCheckSubsteps, "1:1:32");
    declareParam<unsigned int>("fine_checks", this, &Bezier::setFineChecks, &Bezier::getFineChecks, "0:1:2");
    declareParam<double>("fine_radius", this, &Bezier::setFineRadius, &Bezier::getFineRadius, "0.:1.:1000.");
    declareParam<bool>("certify", this, &Bezier::setCertify, &Bezier::getCertify, "0,1");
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
    setShapingBudget(settings.shapingBudget);
    setSegmentDegree(settings.segmentDegree);
    setUseWorkspace(settings.useWorkspace);
    setRange(settings.range);
    setShortcut(settings.shortcut);
    setEndpointTolerance(settings.endpointTolerance);
    setCheckSubsteps(settings.checkSubsteps);
    setLazySearch(settings.lazySearch);
    setFineChecks(settings.fineChecks);
    setFineRadius(settings.fineRadius);
    setCertify(settings.certify);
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

void Bezier::setShapingBudget(double budget)
{
    settings_.shapingBudget = std::min(16.0, std::max(0.0, budget));
}

void Bezier::setFineChecks(unsigned int where)
{
    settings_.fineChecks = std::min(2u, where);
}

void Bezier::setFineRadius(double radius)
{
    settings_.fineRadius = std::min(1000.0, std::max(0.0, radius));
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
    dataNodesBuilt_ = false;
    dataNodeReals_.clear();
    dataNodeValid_.clear();
}

void Bezier::clear()
{
    Planner::clear();
    sampler_.reset();
    resetResults();
    stateCache_.reset();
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
            return noSolutionStatus();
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
        if (!stateCache_)
            stateCache_ = std::make_unique<StateCache>(si_.get());
        Engine engine(*this, si_, settings_, useWorkspace() ? kinematics_.get() : nullptr, *sampler_, ptc, stats_,
                      stateCache_.get());
        lastCurveInWorkspace_ = useWorkspace();
        const ob::State *start = starts.front();

        auto finish = [&](StateList &states, PiecewiseBezier curve, BezierMethod method)
        {
            const std::size_t count = states.size();
            auto path = std::make_shared<og::PathGeometric>(si_);
            path->getStates() = states.release();  // the path owns and frees them
            for (const ob::State *s : path->getStates())
                keepNode(s, true);
            if (!lastCurveInWorkspace_)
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
                    return noSolutionStatus();
                }
                points.push_back(std::move(q));
            }
            if (points.size() < 2)
            {
                fail({BezierFailureKind::InvalidInput, "the paper's curve needs at least two control points", {}});
                return noSolutionStatus();
            }
            const BezierCurve curve(points);
            lastCurve_ = PiecewiseBezier({curve});
            stats_.method = BezierMethod::PaperCurve;
            const double startGap = (engine.space().pointOf(start) - points.front()).norm();
            if (startGap > settings_.endpointTolerance)
            {
                std::ostringstream msg;
                msg << "P0 is " << startGap << " away from the start" << (useWorkspace() ? "'s tool point" : " state");
                fail({BezierFailureKind::StartMismatch, msg.str(), {}});
                return ob::PlannerStatus::INVALID_START;
            }
            const std::vector<double> base = engine.paperNodes(curve);
            Trace t(si_.get(), stateCache_.get());
            engine.trace(curve, &base, start, TraceMode::Full, true, t);
            // A failing curve stays in the planner data, failing nodes tagged, so a GUI can show where it fails.
            auto keepFailingCurve = [&]
            {
                keepNode(start, true);
                for (std::size_t i = 0; i < t.states.size(); ++i)
                    if (t.mapping[i] != NodeMap::Unreachable)
                        keepNode(t.states[i], t.valid[i] != 0);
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
                fail({BezierFailureKind::Timeout, "stopped by the termination condition while checking the curve", {}});
                return ob::PlannerStatus::TIMEOUT;
            }
            if (!t.issues.empty())
            {
                keepFailingCurve();
                engine.refineIssues(curve, start, base.front(), t);
                BezierFailure failure{t.issues.front().kind, {}, t.issues};
                failure.message = describeIssues("the paper's curve is not a valid path", failure.issues);
                fail(std::move(failure));
                return noSolutionStatus();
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

        // Curve spaces: the workspace where the tool point fixes the configuration up to the branch (and the
        // kinematics are not the identity, where both are the same), else joint space, which any
        // RealVectorStateSpace allows.
        const bool workspaceCurves = useWorkspace() && planInWorkspace(*si_, *kinematics_, start, goals.front());
        const bool workspaceShaping = workspaceCurves;
        const bool workspaceFit = workspaceCurves;

        // Stage 1: one curve from the straight start–goal curve.
        {
            engine.setCurveSpace(workspaceShaping ? kinematics_.get() : nullptr);
            lastCurveInWorkspace_ = workspaceShaping;
            BezierCurve curve;
            Trace t(si_.get(), stateCache_.get());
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

        // Stage 2: waypoints (a detour around the straight curve's obstacle, else a bidirectional search,
        // shortcut), then a C2 piecewise curve around them. The waypoints' motions are only probed; the
        // curve's own checks are the ones that count.
        engine.setCurveSpace(workspaceFit ? kinematics_.get() : nullptr);
        lastCurveInWorkspace_ = workspaceFit;
        StateList fitStore(si_.get());
        std::optional<ob::PlannerStatus> solved;
        auto fitAround = [&](const std::vector<const ob::State *> &waypoints)
        {
            PiecewiseBezier curve;
            StateList states(si_.get());
            bool fitted = false;
            {
                ScopedTimer timer(stats_.fitSeconds);
                fitted = engine.fit(waypoints, fitStore, curve, states, true);
                fitted = fitted && engine.closeToGoal(states, waypoints.back(), goal);
            }
            if (!fitted)
                return false;
            if (workspaceFit)
                for (const ob::State *s : waypoints)
                    dataPolygon_.append(s);
            solved = finish(states, std::move(curve), BezierMethod::PiecewiseCurve);
            return true;
        };
        {
            StateList detourStore(si_.get());
            const double fitBefore = stats_.fitSeconds;
            double detourSeconds = 0.0;
            bool found = false;
            {
                ScopedTimer timer(detourSeconds);
                found = engine.detour(start, goals.front(), detourStore, fitAround);
            }
            stats_.searchSeconds += detourSeconds - (stats_.fitSeconds - fitBefore);  // its fits count as fitting
            if (found)
                return *solved;
        }
        auto nextGoal = [&]() -> const ob::State *
        {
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
            if (fitAround(waypoints))
                return *solved;
        }
        if (ptc)
        {
            fail({BezierFailureKind::Timeout, "no collision-free curve before the termination condition", {}});
            return ob::PlannerStatus::TIMEOUT;
        }
        fail({BezierFailureKind::NoPath, "no goal state to connect to", {}});
        return noSolutionStatus();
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
            return noSolutionStatus();
        }
        if (input.getStateCount() < 2)
        {
            fail({BezierFailureKind::InvalidInput, "the path to smooth needs at least two states", {}});
            return noSolutionStatus();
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
            return noSolutionStatus();
        }
        for (std::size_t i = 1; i < waypoints.size(); ++i)
            if (!si_->checkMotion(waypoints[i - 1], waypoints[i]))
            {
                fail({BezierFailureKind::InvalidInput,
                      "edge " + std::to_string(i - 1) + "-" + std::to_string(i) + " of the path to smooth is invalid",
                      {}});
                return noSolutionStatus();
            }
        // The planning mode's curve space.
        const bool workspaceFit =
            useWorkspace() && planInWorkspace(*si_, *kinematics_, waypoints.front(), waypoints.back());
        if (!stateCache_)
            stateCache_ = std::make_unique<StateCache>(si_.get());
        Engine engine(*this, si_, settings_, workspaceFit ? kinematics_.get() : nullptr, *sampler_, ptc, stats_,
                      stateCache_.get());
        lastCurveInWorkspace_ = workspaceFit;
        if (settings_.shortcut)
        {
            ScopedTimer timer(stats_.shortcutSeconds);
            engine.shortcut(waypoints);
        }
        PiecewiseBezier curve;
        StateList states(si_.get());
        const ob::State *goalState = waypoints.back();
        // The smoothed path must end where the input ends.
        struct EndGoal : ob::Goal
        {
            EndGoal(const ob::SpaceInformationPtr &si, const ob::State *end) : ob::Goal(si), end_(end) {}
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
            return noSolutionStatus();
        }
        output = og::PathGeometric(si_);
        for (std::size_t i = 0; i < states.size(); ++i)
            output.append(states[i]);
        for (const ob::State *s : output.getStates())
            keepNode(s, true);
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

void Bezier::keepNode(const ob::State *state, bool valid)
{
    const ob::StateSpace &space = *si_->getStateSpace();
    if (space.getType() == ob::STATE_SPACE_REAL_VECTOR)
    {
        const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        dataNodeWidth_ = space.getDimension();
        dataNodeReals_.insert(dataNodeReals_.end(), v, v + dataNodeWidth_);
    }
    else
    {
        space.copyToReals(scratchReals_, state);
        dataNodeWidth_ = scratchReals_.size();
        dataNodeReals_.insert(dataNodeReals_.end(), scratchReals_.begin(), scratchReals_.end());
    }
    dataNodeValid_.push_back(valid ? 1 : 0);
    dataNodesBuilt_ = false;
}

void Bezier::getPlannerData(ob::PlannerData &data) const
{
    Planner::getPlannerData(data);
    if (!dataNodesBuilt_)
    {
        // PlannerData keeps pointers to these states: they live in dataNodes_ until the next solve or clear().
        dataNodes_.clear();
        ob::State *scratch = si_->allocState();
        std::vector<double> reals(dataNodeWidth_);
        for (std::size_t i = 0; i < dataNodeValid_.size(); ++i)
        {
            std::copy_n(dataNodeReals_.begin() + static_cast<std::ptrdiff_t>(i * dataNodeWidth_), dataNodeWidth_,
                        reals.begin());
            si_->getStateSpace()->copyFromReals(scratch, reals);
            dataNodes_.append(scratch);  // appends a copy
        }
        si_->freeState(scratch);
        dataNodesBuilt_ = true;
    }
    for (std::size_t i = 0; i < dataPolygon_.getStateCount(); ++i)
    {
        const ob::PlannerDataVertex v(dataPolygon_.getState(static_cast<unsigned int>(i)), kControlPointTag);
        if (i == 0)
            data.addVertex(v);
        else
            data.addEdge(
                ob::PlannerDataVertex(dataPolygon_.getState(static_cast<unsigned int>(i - 1)), kControlPointTag), v);
    }
    const std::size_t count = dataNodes_.getStateCount();
    const bool solved = !failure_.failed() && count > 0;
    auto vertex = [&](std::size_t i)
    {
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
