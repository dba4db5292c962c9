#include "search/WorkspaceGraph.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <ompl/geometric/PathGeometric.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pathlab::planners::search
{

namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();
// Default grid step: the start-goal tool distance over this many steps (a tool path of a few dozen grid moves, as
// the paper's 10 x 10 grid figures have), or, when start and goal share a tool point, the workspace box's largest
// side over kDefaultStepsPerSide.
constexpr double kDefaultStepsPerDistance = 30.0;
constexpr double kDefaultStepsPerSide = 100.0;

}  // namespace

WorkspaceGraph::WorkspaceGraph(const ob::Planner &planner, ob::PlannerInputStates &inputs,
                               const WorkspaceAStarSettings &settings, const ToolKinematicsPtr &kinematics)
  : SearchGraph(planner, inputs, settings), settings_(settings), kinematics_(kinematics)
{
}

WorkspaceGraph::~WorkspaceGraph()
{
    clear();
}

void WorkspaceGraph::resetSearch()
{
    for (Node &n : search_.nodes())
        if (n.config != nullptr)
            si_->freeState(n.config);
    search_.clear();
    goalNodes_.clear();
    goalJoins_.clear();
    goalCorners_.clear();
}

void WorkspaceGraph::clear()
{
    resetSearch();
    search_.release();
    search_.resetExpansions();
    if (scratch_ != nullptr)
    {
        si_->freeState(scratch_);
        scratch_ = nullptr;
    }
    if (seedState_ != nullptr)
    {
        si_->freeState(seedState_);
        seedState_ = nullptr;
    }
}

// ---- setting up a search ------------------------------------------------------------------------------------

std::optional<SolveReport> WorkspaceGraph::begin(const ob::PlannerTerminationCondition &)
{
    if (!kinematics_)
        return SolveReport{SolveOutcome::UnsupportedProblem,
                           "no ToolKinematics set: call setToolKinematics() before solve()"};
    const unsigned int dim = kinematics_->workspaceDimension();
    if (dim != 2 && dim != 3)
        return SolveReport{SolveOutcome::UnsupportedProblem,
                           formatMessage("ToolKinematics::workspaceDimension() must be 2 or 3, not %u", dim)};
    goal_ = planner_.getProblemDefinition()->getGoal().get();
    if (!goal_->hasType(ob::GOAL_SAMPLEABLE_REGION))
        return SolveReport{SolveOutcome::UnrecognizedGoal,
                           "the goal must give goal states (GoalState, GoalStates or a sampleable region)"};
    if (scratch_ == nullptr)
        scratch_ = si_->allocState();
    if (seedState_ == nullptr)
        seedState_ = si_->allocState();
    weight_ = settings_.heuristicWeight;

    inputs_.restart();
    const ob::State *start = inputs_.nextStart();
    if (start == nullptr)
        return SolveReport{SolveOutcome::InvalidStart, "no valid start state within the space bounds"};
    const Eigen::Vector3d startPoint = kinematics_->forward(start);
    if (std::optional<SolveReport> refused = beginGoals())
        return refused;
    if (std::optional<SolveReport> refused = layGrid(dim, startPoint))
        return refused;
    search_.resetKeys(grid_.keySpace());
    joinGoals();

    const std::uint32_t id = node(grid_.anchorKey());
    Node &n = search_[id];
    n.point = startPoint;  // exactly the start's tool point
    n.config = si_->cloneState(start);
    n.g = 0.0;
    n.goal = goal_->isSatisfied(start);
    search_.push(id);
    return std::nullopt;
}

std::optional<SolveReport> WorkspaceGraph::beginGoals()
{
    // Goal configurations and their tool points.
    bool explicitGoalStates = true;
    for (ob::State *st : validGoalStates(*goal_, explicitGoalStates))
    {
        Node n;
        n.config = st;
        n.point = kinematics_->forward(st);
        n.isGoalState = true;
        n.goal = true;
        n.goalDistance = 0.0;
        goalNodes_.push_back(search_.add(n));
    }
    if (goalNodes_.empty())
        return SolveReport{SolveOutcome::InvalidGoal,
                           explicitGoalStates ? "no valid goal state" : "no valid goal state could be sampled"};
    return std::nullopt;
}

std::optional<SolveReport> WorkspaceGraph::layGrid(unsigned int dim, const Eigen::Vector3d &startPoint)
{
    Eigen::Vector3d lo = settings_.workspaceMin;
    Eigen::Vector3d hi = settings_.workspaceMax;
    bool derive = false;
    for (unsigned a = 0; a < dim; ++a)
        derive = derive || !(hi[a] > lo[a]);
    double distance = kInf;  // start to the nearest goal tool point
    for (const std::uint32_t g : goalNodes_)
        distance = std::min(distance, (search_[g].point - startPoint).norm());
    if (derive)
    {
        lo = hi = startPoint;
        double pad = 0.0;
        for (const std::uint32_t g : goalNodes_)
        {
            lo = lo.cwiseMin(search_[g].point);
            hi = hi.cwiseMax(search_[g].point);
            pad = std::max(pad, (search_[g].point - startPoint).norm());
        }
        if (!(pad > 0.0))
            pad = 1.0;
        lo.array() -= pad;
        hi.array() += pad;
    }
    for (unsigned a = 0; a < dim; ++a)
        if (startPoint[a] < lo[a] || startPoint[a] > hi[a])
            return SolveReport{SolveOutcome::InvalidStart, "the start's tool point is outside the workspace bounds"};
    double side = 0.0;
    for (unsigned a = 0; a < dim; ++a)
        side = std::max(side, hi[a] - lo[a]);
    double step = side / kDefaultStepsPerSide;
    if (settings_.resolution > 0.0)
        step = settings_.resolution;
    else if (distance > 0.0 && std::isfinite(distance))
        step = std::min(distance, side) / kDefaultStepsPerDistance;
    if (!(step > 0.0) || !std::isfinite(step))
        return SolveReport{SolveOutcome::UnsupportedProblem,
                           "the workspace box is empty; set workspace bounds or a resolution"};
    if (!grid_.lay(dim, startPoint, lo, hi, step))
        return SolveReport{SolveOutcome::UnsupportedProblem,
                           "the workspace grid is too fine; use a coarser resolution"};
    return std::nullopt;
}

void WorkspaceGraph::joinGoals()
{
    // Each goal is joined from the corners of the grid cell around its tool point.
    for (const std::uint32_t g : goalNodes_)
    {
        std::vector<GoalJoin> joins;
        for (const std::uint64_t key : grid_.cornersOf(search_[g].point))
        {
            goalCorners_[key].push_back(g);
            const Eigen::Vector3d p = grid_.pointOf(key);
            joins.push_back({key, p, (search_[g].point - p).norm()});
        }
        goalJoins_.push_back(std::move(joins));
    }
}

// ---- nodes --------------------------------------------------------------------------------------------------

double WorkspaceGraph::heuristicAt(const Eigen::Vector3d &p) const
{
    // Consistent: over the goals, the grid distance to a corner of the goal's cell plus the join from it (exact
    // without obstacles; Euclidean would leave most of a 26-connected grid's detours unpriced).
    double best = kInf;
    for (const std::vector<GoalJoin> &joins : goalJoins_)
        for (const GoalJoin &j : joins)
            best = std::min(best, WorkspaceGrid::gridDistance(j.point - p) + j.cost);
    return best;
}

std::uint32_t WorkspaceGraph::nearestGoal(const Eigen::Vector3d &p) const
{
    std::uint32_t best = kNoNode;
    double d = kInf;
    for (const std::uint32_t g : goalNodes_)
        if ((p - search_[g].point).norm() < d)
        {
            d = (p - search_[g].point).norm();
            best = g;
        }
    return best;
}

double WorkspaceGraph::nearestGoalDistance(const Eigen::Vector3d &p) const
{
    double best = kInf;
    for (const std::uint32_t g : goalNodes_)
        best = std::min(best, (p - search_[g].point).norm());
    return best;
}

std::uint32_t WorkspaceGraph::node(std::uint64_t key)
{
    const std::uint32_t id = search_.find(key);
    if (id != kNoNode)
        return id;
    Node n;
    n.key = key;
    n.point = grid_.pointOf(key);
    n.goalDistance = nearestGoalDistance(n.point);
    n.h = weight_ * heuristicAt(n.point);
    return search_.add(key, n);
}

/// IK of grid node @p to's point seeded with @p parent's configuration into scratch, the seed drawn toward the
/// nearest goal configuration by step / (tool distance to it): barely far away, entirely within a step. A redundant
/// arm's configuration (the 5250's pitch) drifts along a path seeded parent to parent; this brings it back to the
/// goal's so that the final join is short, instead of arriving with a pitch that collides there. Out of reach (no
/// configuration within the joint limits, whatever the seed) makes the node dead.
bool WorkspaceGraph::solveIk(std::uint32_t to, const ob::State *parent)
{
    const ob::State *seed = parent;
    const Node &n = search_[to];
    if (const std::uint32_t g = nearestGoal(n.point); g != kNoNode)
    {
        const double step = grid_.step();
        const double alpha = std::min(1.0, step / std::max(step, n.goalDistance));
        si_->getStateSpace()->interpolate(parent, search_[g].config, alpha, seedState_);
        seed = seedState_;
    }
    if (kinematics_->inverse(search_[to].point, seed, scratch_) && si_->satisfiesBounds(scratch_))
        return true;
    search_[to].dead = true;
    return false;
}

// ---- edges --------------------------------------------------------------------------------------------------

/// Reaches node @p to (a grid node or a goal configuration) from grid node @p from. Lazy: a grid node's
/// configuration (IK seeded with from's) and the transition are computed and checked when it is expanded
/// (verify()), so a node relaxed from several parents costs one IK, not one per parent.
void WorkspaceGraph::relax(std::uint32_t from, std::uint32_t to)
{
    Node &n = search_[to];
    if (n.closed || n.dead)
        return;
    const double g = search_[from].g + (n.point - search_[from].point).norm();
    if (g >= n.g)
        return;
    n.g = g;
    n.parent = from;
    n.verified = false;
    search_.push(to);
}

bool WorkspaceGraph::verify(std::uint32_t id)
{
    if (!search_[id].isGoalState)
    {
        if (!solveIk(id, search_[search_[id].parent].config))
        {
            search_[id].g = kInf;
            search_[id].parent = kNoNode;
            return false;  // out of reach: dead
        }
        if (search_[id].config == nullptr)
            search_[id].config = si_->allocState();
        si_->copyState(search_[id].config, scratch_);
    }
    Node &n = search_[id];
    // OMPL's motion validators check the end state first; its validity alone is asked only on failure, to tell a
    // configuration in collision from a transition through an obstacle.
    if (search_.motionValid(search_[n.parent].config, n.config) && (n.isGoalState || si_->isValid(n.config)))
    {
        n.verified = true;
        if (!n.isGoalState)
            n.goal = goal_->isSatisfied(n.config);
        return true;
    }
    return reparent(id);
}

/// verify()'s repair: the popped node's transition (or configuration) failed, so its other closed neighbours are
/// tried as parents (IK seeded by each), best first; the node is re-queued with the first that works (its g grew,
/// so it waits its turn), or left unreached. @return false (the node is not expanded now).
bool WorkspaceGraph::reparent(std::uint32_t id)
{
    const bool configValid = search_[id].isGoalState || si_->isValid(search_[id].config);
    std::vector<std::pair<double, std::uint32_t>> candidates;
    auto consider = [&](std::uint64_t key)
    {
        const std::uint32_t c = search_.find(key);
        if (c != kNoNode && c != search_[id].parent && search_[c].closed && search_[c].config != nullptr)
            candidates.emplace_back(search_[c].g + (search_[id].point - search_[c].point).norm(), c);
    };
    if (search_[id].isGoalState)
    {
        const auto goalIndex =
            static_cast<std::size_t>(std::find(goalNodes_.begin(), goalNodes_.end(), id) - goalNodes_.begin());
        for (const GoalJoin &j : goalJoins_[goalIndex])
            consider(j.key);
    }
    else
    {
        std::int64_t k[3];
        grid_.decode(search_[id].key, k);
        for (const auto &o : grid_.offsets())
            if (std::uint64_t key = 0; grid_.neighbour(k, o, key))
                consider(key);
    }
    std::sort(candidates.begin(), candidates.end());
    bool anyValidConfig = configValid;
    for (const auto &[g, c] : candidates)
    {
        Node &m = search_[id];
        if (m.isGoalState)
        {
            if (!search_.motionValid(search_[c].config, m.config))
                continue;
        }
        else
        {
            if (!solveIk(id, search_[c].config))
                break;  // out of reach: dead
            if (!si_->isValid(scratch_))
                continue;
            anyValidConfig = true;
            if (!search_.motionValid(search_[c].config, scratch_))
                continue;
            si_->copyState(m.config, scratch_);
        }
        m.g = g;
        m.parent = c;
        m.verified = true;
        if (!m.isGoalState)
            m.goal = goal_->isSatisfied(m.config);
        search_.push(id);
        return false;
    }
    Node &m = search_[id];
    m.g = kInf;
    m.parent = kNoNode;
    m.verified = true;
    // Every seed tried put the arm in collision there (the tool point is inside an obstacle, most likely): other
    // parents would only repeat the work.
    if (!anyValidConfig && !m.isGoalState)
        m.dead = true;
    return false;
}

bool WorkspaceGraph::expand(std::uint32_t id, const ob::PlannerTerminationCondition &)
{
    const std::uint64_t key = search_[id].key;
    std::int64_t k[3];
    grid_.decode(key, k);
    for (const auto &o : grid_.offsets())
        if (std::uint64_t nkey = 0; grid_.neighbour(k, o, nkey))
            relax(id, node(nkey));
    if (auto it = goalCorners_.find(key); it != goalCorners_.end())
        for (const std::uint32_t g : it->second)
            relax(id, g);
    return true;
}

// ---- the path -----------------------------------------------------------------------------------------------

/// The path to @p last, every transition through the dense check. @return false, with @p out the densely valid
/// prefix, when one fails.
bool WorkspaceGraph::densePath(std::uint32_t last, std::vector<const ob::State *> &out) const
{
    std::vector<std::uint32_t> chain;
    search_.chainTo(last, chain);
    out.assign(1, search_[chain.front()].config);
    for (std::size_t i = 1; i < chain.size(); ++i)
    {
        const ob::State *next = search_[chain[i]].config;
        if (!(si_->distance(out.back(), next) > 0.0))
            continue;
        if (!search_.dense().valid(out.back(), next))
            return false;
        out.push_back(next);
    }
    return true;
}

bool WorkspaceGraph::addExactPath(std::uint32_t id, const ob::PlannerTerminationCondition &)
{
    std::vector<const ob::State *> states;
    if (!densePath(id, states))
        return false;
    addPath(states, false, 0.0);
    return true;
}

double WorkspaceGraph::addApproximatePath(std::uint32_t id, const ob::PlannerTerminationCondition &)
{
    std::vector<const ob::State *> states;
    densePath(id, states);  // its densely valid prefix when a transition fails
    const double gap = nearestGoalDistance(kinematics_->forward(states.back()));
    addPath(states, true, gap);
    return gap;
}

void WorkspaceGraph::addPath(const std::vector<const ob::State *> &states, bool approximate, double difference)
{
    auto path = std::make_shared<og::PathGeometric>(si_);
    for (const ob::State *s : states)
        path->append(s);
    planner_.getProblemDefinition()->addSolutionPath(path, approximate, difference, planner_.getName());
}

std::string WorkspaceGraph::describeResolution() const
{
    return formatMessage("workspace step %g", grid_.step());
}

void WorkspaceGraph::plannerData(ob::PlannerData &data) const
{
    for (const Node &n : search_.nodes())
    {
        if (!n.closed || n.config == nullptr)
            continue;
        if (n.parent == kNoNode)
            data.addStartVertex(ob::PlannerDataVertex(n.config));
        else
            data.addEdge(ob::PlannerDataVertex(search_[n.parent].config), ob::PlannerDataVertex(n.config),
                         ob::PlannerDataEdge(), ob::Cost((n.point - search_[n.parent].point).norm()));
    }
    if (search_.solution() != kNoNode)
        data.addGoalVertex(ob::PlannerDataVertex(search_[search_.solution()].config));
}

}  // namespace pathlab::planners::search
