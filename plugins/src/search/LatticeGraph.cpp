#include "search/LatticeGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <typeinfo>
#include <utility>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>

#include "search/PathTightening.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pathlab::planners::search
{

namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();

// clear() keeps the node buffers of searches up to this size, and this many spare states, for the next solve.
constexpr std::size_t kKeptNodes = std::size_t{1} << 16;
constexpr std::size_t kSpareStates = std::size_t{1} << 14;

// Relative slack under which an any-angle shortcut counts as no longer than the lattice edge it replaces.
constexpr double kTieTolerance = 1e-12;

// Poll the termination condition every this many neighbours inside an expansion (3^d - 1 of them in high
// dimensions), besides every few expansions (kPtcExpansionMask).
constexpr unsigned kPtcNeighbourMask = 63;

}  // namespace

LatticeGraph::LatticeGraph(const ob::Planner &planner, ob::PlannerInputStates &inputs, const AStarSettings &settings)
  : SearchGraph(planner, inputs, settings), settings_(settings)
{
}

LatticeGraph::~LatticeGraph()
{
    release(false);
}

void LatticeGraph::release(bool keepSmall)
{
    resetSearch();
    const bool keep = keepSmall && search_.nodes().capacity() <= kKeptNodes;
    if (!keep)
        search_.release();
    if (!arena_.empty())
    {
        // Arena states are freed together, so all of them go when any must.
        if (!keep || spareStates_.size() > kSpareStates)
        {
            spareStates_.clear();
            arena_.release();
        }
    }
    else
        while (spareStates_.size() > (keep ? kSpareStates : 0))
        {
            si_->freeState(spareStates_.back());
            spareStates_.pop_back();
        }
    if (!keep && scratch_ != nullptr)
    {
        si_->freeState(scratch_);
        scratch_ = nullptr;
    }
    search_.resetExpansions();
}

void LatticeGraph::resetSearch()
{
    for (Node &n : search_.nodes())
        if (n.state != nullptr)
            spareStates_.push_back(n.state);
    search_.clear();
    goalCorners_.clear();
    startCorners_.clear();
    cornersOf_.clear();
    searchSteps_ = 0;
}

// ---- setting up a search ------------------------------------------------------------------------------------

std::optional<SolveReport> LatticeGraph::begin(const ob::PlannerTerminationCondition &)
{
    if (!lattice_.analyse(*si_, settings_))
        return SolveReport{SolveOutcome::UnsupportedProblem, lattice_.error()};
    weight_ = settings_.heuristicWeight;
    anyAngle_ = settings_.anyAngle;
    lazy_ = settings_.lazyEdges;
    // Tightening's budget is all the step count is for.
    countSteps_ = anyAngle_ && settings_.tightenPath;
    // Lattice mode in a plain real-vector space: a lattice edge costs its offset's length (one table look-up, not a
    // virtual distance call). Any-angle searches keep the distance calls, so their order of equal-cost nodes, and
    // so their paths, stay as they were.
    const ob::StateSpace &space = *si_->getStateSpace();
    latticeCosts_ = !anyAngle_ && typeid(space) == typeid(ob::RealVectorStateSpace);
    goal_ = planner_.getProblemDefinition()->getGoal().get();
    goalRegion_ = goal_->hasType(ob::GOAL_REGION) ? dynamic_cast<const ob::GoalRegion *>(goal_) : nullptr;
    if (scratch_ == nullptr)
        scratch_ = si_->allocState();
    idx_.assign(lattice_.size(), 0);
    nidx_.assign(lattice_.size(), 0);

    // Starts: the lattice is anchored at the first valid one, the others join it through checked motions.
    inputs_.restart();
    std::vector<const ob::State *> starts;
    while (const ob::State *st = inputs_.nextStart())
        starts.push_back(st);
    if (starts.empty())
        return SolveReport{SolveOutcome::InvalidStart, "no valid start state within the space bounds"};
    if (!lattice_.anchorAt(starts.front(), settings_.neighbors))
        return SolveReport{SolveOutcome::UnsupportedProblem, lattice_.error()};
    search_.resetKeys(lattice_.keySpace());
    if (std::optional<SolveReport> refused = beginGoals())
        return refused;
    beginStarts(starts);
    return std::nullopt;
}

std::optional<SolveReport> LatticeGraph::beginGoals()
{
    // Goal states (when the goal can give them) are joined from the corners of their lattice cells.
    bool explicitGoalStates = false;
    std::vector<const ob::State *> goalStates;
    std::vector<std::vector<std::uint64_t>> goalStateCorners;
    for (ob::State *st : validGoalStates(*goal_, explicitGoalStates))
    {
        Node n;
        n.state = copyOf(st);  // node states come from copyOf(): released with the others (arena or space)
        si_->freeState(st);
        n.kind = Kind::Goal;
        n.goal = true;
        n.goalDistance = 0.0;
        const std::uint32_t id = search_.add(n);
        cornersOf_[id] = lattice_.cornersOf(search_[id].state);
        for (const std::uint64_t key : cornersOf_[id])
            goalCorners_[key].push_back(id);
        goalStates.push_back(search_[id].state);
        goalStateCorners.push_back(cornersOf_[id]);
    }
    if (explicitGoalStates && goalCorners_.empty())
        return SolveReport{SolveOutcome::InvalidGoal, "every goal state is invalid or out of bounds"};
    // Lattice bounds need the goal's states: only GoalState and GoalStates give all of them (sampled states of a
    // region are some of its states, a bound to them would overestimate).
    if (!explicitGoalStates)
        goalStates.clear();
    std::string error;
    if (!heuristic_.prepare(*si_, lattice_, settings_.heuristic,
                            Lattice::effectiveNeighbors(settings_.neighbors, lattice_.size()), anyAngle_, goalStates,
                            goalStateCorners, goalRegion_ != nullptr ? goalRegion_->getThreshold() : 0.0, error))
        return SolveReport{SolveOutcome::UnsupportedProblem, error};
    heuristicUsed_ = heuristic_.chosen();
    latticeBounds_ = heuristic_.usesLattice();
    // The goal test by the bound needs the goal to be exactly its states within the threshold (GoalState and
    // GoalStates, not a subclass that tests more), and no approximate solutions (which rank nodes by distance).
    const std::type_info &goalType = typeid(*goal_);
    boundGoalTest_ = latticeBounds_ && !settings_.approximateSolutions &&
                     (goalType == typeid(ob::GoalState) || goalType == typeid(ob::GoalStates));
    if (boundGoalTest_)
    {
        double smallest = kInf;
        for (const Lattice::Dimension &d : lattice_.dimensions())
            smallest = std::min(smallest, d.step);
        goalReach_ = 2.0 * heuristic_.distanceRatio() * goalRegion_->getThreshold() + 1e-9 * smallest;
    }
    return std::nullopt;
}

void LatticeGraph::beginStarts(const std::vector<const ob::State *> &starts)
{
    {
        lattice_.anchorIndices(idx_);
        Node n;
        n.key = lattice_.keyOf(idx_);
        n.state = copyOf(starts.front());  // exactly the start, not a rounded lattice point
        n.g = 0.0;
        evaluate(n, true);
        search_.push(search_.add(n.key, n));
    }
    for (std::size_t i = 1; i < starts.size(); ++i)
    {
        Node n;
        n.state = copyOf(starts[i]);
        n.kind = Kind::Start;
        n.g = 0.0;
        evaluate(n, false);  // off the lattice: its join to a corner may undercut a lattice bound
        const std::uint32_t id = search_.add(n);
        cornersOf_[id] = lattice_.cornersOf(n.state);
        for (const std::uint64_t key : cornersOf_[id])
            startCorners_[key].push_back(id);
        search_.push(id);
    }
}

// ---- nodes --------------------------------------------------------------------------------------------------

ob::State *LatticeGraph::copyOf(const ob::State *source)
{
    ob::State *s = nullptr;
    if (spareStates_.empty())
    {
        s = arena_.allocate(*si_->getStateSpace());
        if (s == nullptr)
            s = si_->allocState();
    }
    else
    {
        s = spareStates_.back();
        spareStates_.pop_back();
    }
    si_->copyState(s, source);
    return s;
}

void LatticeGraph::evaluate(Node &n, bool latticeNode) const
{
    if (latticeNode && boundGoalTest_)
    {
        // The lattice bound is at most kappa times the distance to the nearest goal state: beyond the reach no goal
        // state is within the threshold, and isSatisfied() (a virtual distance call per goal state) can be skipped.
        double nearest = kInf;
        const double bound = heuristic_.latticeBound(n.state, &nearest);
        if (nearest > goalReach_)
        {
            n.goal = false;
            n.goalDistance = nearest;  // only approximate solutions read it, and they turn this test off
            n.h = weight_ * bound;
            return;
        }
    }
    double d = kInf;
    n.goal = goal_->isSatisfied(n.state, &d);
    n.goalDistance = d;
    double h = goalRegion_ != nullptr ? std::max(0.0, d - goalRegion_->getThreshold()) : 0.0;
    if (latticeNode && latticeBounds_)
        h = std::max(h, heuristic_.latticeBound(n.state));  // both are admissible and consistent, so is their max
    n.h = weight_ * h;
    if (!std::isfinite(n.h))
        n.h = 0.0;
}

std::uint32_t LatticeGraph::latticeNode(std::uint64_t key, const std::vector<std::int64_t> &k)
{
    std::uint32_t id = search_.find(key);
    if (id != kNoNode)
        return id;
    lattice_.pointAt(k, scratch_);
    Node n;
    n.key = key;
    if (lazy_)
    {
        n.state = copyOf(scratch_);
        n.unchecked = true;
        evaluate(n, true);
    }
    else if (si_->isValid(scratch_))
    {
        n.state = copyOf(scratch_);
        evaluate(n, true);
    }
    return search_.add(key, n);
}

std::uint32_t LatticeGraph::latticeNode(std::uint64_t key)
{
    lattice_.decode(key, nidx_);
    return latticeNode(key, nidx_);
}

// ---- edges --------------------------------------------------------------------------------------------------

bool LatticeGraph::motionValid(const ob::State *a, const ob::State *b)
{
    if (countSteps_)
        searchSteps_ += motionSteps(*si_, search_.dense(), a, b, search_.denseEdges());
    return search_.motionValid(a, b);
}

void LatticeGraph::relax(std::uint32_t from, std::uint32_t to, double cost)
{
    const Node &s = search_[from];
    const Node &n = search_[to];
    if (n.closed || n.state == nullptr)
        return;
    double best = s.g + (cost >= 0.0 ? cost : si_->distance(s.state, n.state));
    std::uint32_t parent = from;
    bool shortcut = false;
    if (anyAngle_ && s.parent != kNoNode)
    {
        const Node &p = search_[s.parent];
        const double g2 = p.g + si_->distance(p.state, n.state);
        // Prefer the straighter path on ties, as Theta* does; collinear nodes tie only up to rounding, so allow a
        // few ulps or the path keeps needless vertices along straight lines.
        if (g2 <= best * (1.0 + kTieTolerance))
        {
            best = g2;
            parent = s.parent;
            shortcut = true;
        }
    }
    if (best >= n.g)
        return;
    // Eager mode: `to` must be reachable from `from` itself before any parent is assigned (lazy Theta*'s "visible
    // neighbour"), which also guarantees that a failed shortcut can be repaired through `from`.
    if (!lazy_ && !motionValid(s.state, n.state))
        return;
    Node &m = search_[to];
    m.g = best;
    m.parent = parent;
    m.via = shortcut ? from : kNoNode;
    m.verified = !lazy_ && !shortcut;
    search_.push(to);
}

void LatticeGraph::closedPredecessors(std::uint32_t id, std::vector<std::uint32_t> &out)
{
    out.clear();
    const Node &n = search_[id];
    auto expandedAt = [&](std::uint64_t key)
    {
        const std::uint32_t c = search_.find(key);
        if (c != kNoNode && search_[c].closed && search_[c].state != nullptr)
            out.push_back(c);
    };
    if (n.kind == Kind::Goal)
    {
        for (const std::uint64_t key : cornersOf_[id])
            expandedAt(key);
        return;
    }
    if (n.kind != Kind::Lattice)
        return;
    lattice_.decode(n.key, idx_);
    for (std::size_t o = 0; o < lattice_.neighbourCount(); ++o)
    {
        std::uint64_t key = 0;
        if (lattice_.neighbour(o, idx_, nidx_, key))
            expandedAt(key);
    }
    if (auto it = startCorners_.find(n.key); it != startCorners_.end())
        for (const std::uint32_t sId : it->second)
            if (search_[sId].closed)
                out.push_back(sId);
}

bool LatticeGraph::verify(std::uint32_t id)
{
    // Checks the motion from a node's assumed parent when it is expanded (lazy edges, Theta* shortcuts). On
    // failure, re-parents it to its best closed predecessor with a valid motion and re-queues it (its g grew, so it
    // must wait its turn), or leaves it unreached.
    {
        Node &n = search_[id];
        if (motionValid(search_[n.parent].state, n.state))
        {
            n.verified = true;
            n.unchecked = false;
            return true;
        }
        if (n.unchecked)
        {
            n.unchecked = false;
            if (!si_->isValid(n.state))
            {
                // An invalid node: no predecessor can reach it. Its state goes back to the pool.
                spareStates_.push_back(n.state);
                n.state = nullptr;
                n.g = kInf;
                n.parent = kNoNode;
                n.via = kNoNode;
                n.verified = true;
                return false;
            }
        }
    }
    std::vector<std::uint32_t> preds;
    closedPredecessors(id, preds);
    std::vector<std::pair<double, std::uint32_t>> candidates;
    for (const std::uint32_t c : preds)
        if (c != search_[id].parent)
            candidates.emplace_back(search_[c].g + si_->distance(search_[c].state, search_[id].state), c);
    std::sort(candidates.begin(), candidates.end());
    Node &n = search_[id];
    for (const auto &[g, c] : candidates)
        if (motionValid(search_[c].state, n.state))
        {
            n.g = g;
            n.parent = c;
            n.via = kNoNode;
            n.verified = true;
            search_.push(id);
            return false;
        }
    n.g = kInf;
    n.parent = kNoNode;
    n.via = kNoNode;
    n.verified = true;
    return false;
}

bool LatticeGraph::expand(std::uint32_t id, const ob::PlannerTerminationCondition &ptc)
{
    const Kind kind = search_[id].kind;
    if (kind == Kind::Start)
    {
        const std::vector<std::uint64_t> corners = cornersOf_[id];
        for (const std::uint64_t key : corners)
            relax(id, latticeNode(key));
        return true;
    }
    if (kind != Kind::Lattice)
        return true;
    const std::uint64_t key = search_[id].key;
    lattice_.decode(key, idx_);
    // Away from the lattice's faces a neighbour's key is the node's plus a fixed delta, and its indices are needed
    // only when it is new.
    const bool interior = lattice_.interior(idx_);
    for (std::size_t o = 0; o < lattice_.neighbourCount(); ++o)
    {
        if ((o & kPtcNeighbourMask) == kPtcNeighbourMask && ptc)
            return false;
        std::uint64_t nkey = 0;
        std::uint32_t nid = kNoNode;
        if (interior)
        {
            nkey = key + static_cast<std::uint64_t>(lattice_.keyDelta(o));
            nid = search_.find(nkey);
            if (nid == kNoNode)
            {
                lattice_.offsetIndices(o, idx_, nidx_);
                nid = latticeNode(nkey, nidx_);
            }
        }
        else
        {
            if (!lattice_.neighbour(o, idx_, nidx_, nkey) || nkey == key)
                continue;
            nid = latticeNode(nkey, nidx_);
        }
        relax(id, nid, latticeCosts_ ? lattice_.offsetLength(o) : -1.0);
    }
    if (!goalCorners_.empty())
        if (auto it = goalCorners_.find(key); it != goalCorners_.end())
            for (const std::uint32_t gId : it->second)
                relax(id, gId);
    return true;
}

// ---- the path -----------------------------------------------------------------------------------------------

/// The path to @p last as node ids, every segment through the dense check. A Theta* shortcut u -> v that fails it
/// is replaced by the two edges it stood for, u -> via -> v (u is via's own parent), recursively. @return false,
/// with @p out the densely valid prefix, when a segment that stands for nothing shorter (a lattice edge or a start
/// or goal join) fails.
bool LatticeGraph::densePath(std::uint32_t last, std::vector<std::uint32_t> &out) const
{
    // Every edge of the chain passed the search's own check (checkMotion()) before its end was expanded; without
    // dense samples (check_substeps 1, or an ExactMotionValidator) the re-check would repeat it.
    const bool recheck = search_.dense().substeps() > 1;
    std::vector<std::uint32_t> chain;
    search_.chainTo(last, chain);
    out.assign(1, chain.front());
    std::vector<std::uint32_t> pending;
    for (std::size_t i = 1; i < chain.size(); ++i)
    {
        pending.assign(1, chain[i]);
        while (!pending.empty())
        {
            const std::uint32_t u = out.back();
            const std::uint32_t v = pending.back();
            // A goal state on a lattice node would repeat it: zero-length segments are dropped.
            if (si_->distance(search_[u].state, search_[v].state) <= 0.0 || !recheck ||
                search_.dense().valid(search_[u].state, search_[v].state))
            {
                if (si_->distance(search_[u].state, search_[v].state) > 0.0)
                    out.push_back(v);
                pending.pop_back();
                continue;
            }
            const std::uint32_t via = search_[v].via;
            if (via == kNoNode || search_[via].parent != u)
                return false;
            pending.push_back(via);
        }
    }
    return true;
}

bool LatticeGraph::addExactPath(std::uint32_t id, const ob::PlannerTerminationCondition &ptc)
{
    std::vector<std::uint32_t> ids;
    if (!densePath(id, ids))
        return false;
    addPath(ids, false, 0.0, ptc);
    return true;
}

double LatticeGraph::addApproximatePath(std::uint32_t id, const ob::PlannerTerminationCondition &ptc)
{
    std::vector<std::uint32_t> ids;
    densePath(id, ids);  // its densely valid prefix when a segment fails
    const double gap = search_[ids.back()].goalDistance;
    addPath(ids, true, gap, ptc);
    return gap;
}

void LatticeGraph::addPath(const std::vector<std::uint32_t> &ids, bool approximate, double difference,
                           const ob::PlannerTerminationCondition &ptc)
{
    auto path = std::make_shared<og::PathGeometric>(si_);
    if (anyAngle_ && settings_.tightenPath)
    {
        std::vector<ob::State *> states;
        states.reserve(ids.size());
        for (const std::uint32_t id : ids)
            states.push_back(si_->cloneState(search_[id].state));
        PathTightener(*si_, search_.dense(), searchSteps_, ptc).tighten(states);
        for (ob::State *s : states)
        {
            path->append(s);
            si_->freeState(s);
        }
    }
    else
        for (const std::uint32_t id : ids)
            path->append(search_[id].state);  // append() copies
    planner_.getProblemDefinition()->addSolutionPath(path, approximate, difference, planner_.getName());
}

std::string LatticeGraph::describeResolution() const
{
    return "lattice step " + lattice_.describeSteps();
}

void LatticeGraph::plannerData(ob::PlannerData &data) const
{
    if (lattice_.keySpace() > 0)
    {
        data.properties["lattice_steps"] = lattice_.describeSteps();
        data.properties["lattice_rule"] = lattice_.stepRule();
        data.properties["lattice_nodes"] = lattice_.describeCounts();
        data.properties["neighbors"] =
            Lattice::effectiveNeighbors(settings_.neighbors, lattice_.size()) == AStarNeighbors::Axis ? "axis" : "full";
        data.properties["heuristic"] = AStar::toString(heuristicUsed_);
    }
    else
    {
        // No solve yet: the steps the settings give (the node counts depend on the start, which anchors the lattice).
        std::vector<Lattice::Dimension> dims;
        bool realVectorOnly = false;
        std::string error;
        std::string rule;
        if (Lattice::analyse(*si_, settings_, dims, realVectorOnly, error, &rule))
        {
            std::ostringstream steps;
            for (std::size_t i = 0; i < dims.size(); ++i)
                steps << (i == 0 ? "" : " ") << dims[i].step;
            data.properties["lattice_steps"] = steps.str();
            data.properties["lattice_rule"] = rule;
            data.properties["neighbors"] =
                Lattice::effectiveNeighbors(settings_.neighbors, dims.size()) == AStarNeighbors::Axis ? "axis" : "full";
        }
    }
    for (const Node &n : search_.nodes())
    {
        if (!n.closed || n.state == nullptr)
            continue;
        if (n.parent == kNoNode)
            data.addStartVertex(ob::PlannerDataVertex(n.state));
        else
        {
            const Node &p = search_[n.parent];
            data.addEdge(ob::PlannerDataVertex(p.state), ob::PlannerDataVertex(n.state), ob::PlannerDataEdge(),
                         ob::Cost(si_->distance(p.state, n.state)));
        }
    }
    if (search_.solution() != kNoNode)
        data.addGoalVertex(ob::PlannerDataVertex(search_[search_.solution()].state));
}

}  // namespace pathlab::planners::search
