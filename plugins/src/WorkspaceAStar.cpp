#include "pathlab/planners/WorkspaceAStar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/geometric/PathGeometric.h>

#include "LatticeSearch.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pathlab::planners
{

using search::kNoNode;

namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIndexSlack = 1e-9;
constexpr std::uint64_t kDenseKeyLimit = std::uint64_t{1} << 20;
constexpr std::uint64_t kMaxKeySpace = std::uint64_t{1} << 62;
constexpr unsigned kPtcExpansionMask = 7;
// Default grid step: the start-goal tool distance over this many steps (a tool path of a few dozen grid moves,
// as the paper's 10 x 10 grid figures have), or, when start and goal share a tool point, the workspace box's
// largest side over kDefaultStepsPerSide.
constexpr double kDefaultStepsPerDistance = 30.0;
constexpr double kDefaultStepsPerSide = 100.0;
constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kSqrt3 = 1.73205080756887729353;

/// Length of the shortest 8- or 26-connected grid path over offsets @p d (per axis, world units; exact for grid
/// nodes, a lower bound otherwise): the longest axis straight, the middle one diagonally, the shortest through
/// space diagonals.
double gridDistance(Eigen::Vector3d d)
{
    d = d.cwiseAbs();
    if (d[0] < d[1])
        std::swap(d[0], d[1]);
    if (d[1] < d[2])
        std::swap(d[1], d[2]);
    if (d[0] < d[1])
        std::swap(d[0], d[1]);
    return d[0] + (kSqrt2 - 1.0) * d[1] + (kSqrt3 - kSqrt2) * d[2];
}

}  // namespace

struct WorkspaceAStar::Impl
{
    struct Node
    {
        // Reached: IK of the point seeded by the parent's configuration; a goal state's own configuration.
        ob::State *config{nullptr};
        std::uint64_t key{0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        double g{kInf};
        double h{0.0};
        double goalDistance{kInf};  // workspace distance to the nearest goal tool point
        std::uint32_t parent{kNoNode};
        bool closed{false};
        bool verified{true};      // config valid and the transition from the parent checked (lazy: on expansion)
        bool dead{false};         // out of reach, or no seed tried gave a valid configuration: never reached
        bool isGoalState{false};  // a goal configuration joined to the grid
        bool satisfiesGoal{false};
    };

    /// A corner of a goal's grid cell: the grid node and the join's tool travel from it.
    struct GoalJoin
    {
        std::uint64_t key;
        Eigen::Vector3d point;
        double cost;
    };

    explicit Impl(WorkspaceAStar &owner) : planner(owner) {}

    ~Impl()
    {
        release();
    }

    WorkspaceAStar &planner;

    unsigned int dim{2};
    Eigen::Vector3d anchor{Eigen::Vector3d::Zero()};
    std::int64_t anchorIndex[3]{0, 0, 0};
    std::int64_t count[3]{1, 1, 1};
    std::uint64_t stride[3]{1, 1, 1};
    double step{1.0};
    std::uint64_t keySpace{1};
    std::vector<std::array<int, 3>> offsets;

    std::vector<Node> nodes;
    search::NodeIndex index;
    search::OpenList open;
    std::vector<std::uint32_t> goalNodes;
    std::vector<std::vector<GoalJoin>> goalJoins;                               // per goalNodes entry
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> goalCorners;  // corner key -> goal nodes
    ob::State *scratch{nullptr};
    ob::State *seedState{nullptr};
    const ob::Goal *goal{nullptr};
    double weight{1.0};
    // Dense checks (check_substeps): of the returned path always, of every transition in the second search.
    search::DenseMotionCheck dense;
    bool denseEdges{false};

    AStarOutcome outcome{AStarOutcome::None};
    std::size_t expansions{0};
    std::uint32_t solutionNode{kNoNode};

    const ob::SpaceInformationPtr &si() const
    {
        return planner.si_;
    }

    void resetSearch()
    {
        for (Node &n : nodes)
            if (n.config != nullptr)
                si()->freeState(n.config);
        nodes.clear();
        open.clear();
        goalNodes.clear();
        goalJoins.clear();
        goalCorners.clear();
        solutionNode = kNoNode;
    }

    void release()
    {
        resetSearch();
        nodes = {};
        open = {};
        index.release();
        dense.release();
        if (scratch != nullptr)
        {
            si()->freeState(scratch);
            scratch = nullptr;
        }
        if (seedState != nullptr)
        {
            si()->freeState(seedState);
            seedState = nullptr;
        }
    }

    std::uint64_t keyOf(const std::int64_t k[3]) const
    {
        std::uint64_t key = 0;
        for (unsigned a = 0; a < dim; ++a)
            key += static_cast<std::uint64_t>(k[a]) * stride[a];
        return key;
    }

    void decode(std::uint64_t key, std::int64_t k[3]) const
    {
        for (unsigned a = 0; a < 3; ++a)
            k[a] = a < dim ? static_cast<std::int64_t>((key / stride[a]) % static_cast<std::uint64_t>(count[a])) : 0;
    }

    Eigen::Vector3d pointOf(std::uint64_t key) const
    {
        std::int64_t k[3];
        decode(key, k);
        Eigen::Vector3d p = anchor;
        for (unsigned a = 0; a < dim; ++a)
            p[a] = anchor[a] + static_cast<double>(k[a] - anchorIndex[a]) * step;
        return p;
    }

    /// Consistent heuristic: over the goals, the grid distance to a corner of the goal's cell plus the join from
    /// it (exact without obstacles; Euclidean would leave most of a 26-connected grid's detours unpriced).
    double heuristicAt(const Eigen::Vector3d &p) const
    {
        double best = kInf;
        for (const std::vector<GoalJoin> &joins : goalJoins)
            for (const GoalJoin &j : joins)
                best = std::min(best, gridDistance(j.point - p) + j.cost);
        return best;
    }

    std::uint32_t nearestGoal(const Eigen::Vector3d &p) const
    {
        std::uint32_t best = kNoNode;
        double d = kInf;
        for (const std::uint32_t g : goalNodes)
            if ((p - nodes[g].point).norm() < d)
            {
                d = (p - nodes[g].point).norm();
                best = g;
            }
        return best;
    }

    double nearestGoalDistance(const Eigen::Vector3d &p) const
    {
        double best = kInf;
        for (const std::uint32_t g : goalNodes)
            best = std::min(best, (p - nodes[g].point).norm());
        return best;
    }

    std::uint32_t node(std::uint64_t key)
    {
        std::uint32_t id = index.find(key);
        if (id != kNoNode)
            return id;
        Node n;
        n.key = key;
        n.point = pointOf(key);
        n.goalDistance = nearestGoalDistance(n.point);
        n.h = weight * heuristicAt(n.point);
        id = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back(n);
        index.insert(key, id);
        return id;
    }

    void push(std::uint32_t id)
    {
        open.push(nodes[id].g + nodes[id].h, nodes[id].g, id);
    }

    bool motionValid(const ob::State *a, const ob::State *b) const
    {
        return dense.motion(a, b, denseEdges);
    }

    /// IK of grid node @p to's point seeded with @p parent's configuration into scratch, the seed drawn toward
    /// the nearest goal configuration by step / (tool distance to it): barely far away, entirely within a step.
    /// A redundant arm's configuration (the 5250's pitch) drifts along a path seeded parent to parent; this brings
    /// it back to the goal's so that the final join is short, instead of arriving with a pitch that collides
    /// there. Out of reach (no configuration within the joint limits, whatever the seed) makes the node dead.
    bool solveIk(std::uint32_t to, const ob::State *parent)
    {
        const ob::State *seed = parent;
        const Node &n = nodes[to];
        if (const std::uint32_t g = nearestGoal(n.point); g != kNoNode)
        {
            const double alpha = std::min(1.0, step / std::max(step, n.goalDistance));
            si()->getStateSpace()->interpolate(parent, nodes[g].config, alpha, seedState);
            seed = seedState;
        }
        if (planner.kinematics_->inverse(nodes[to].point, seed, scratch) && si()->satisfiesBounds(scratch))
            return true;
        nodes[to].dead = true;
        return false;
    }

    /// Reaches grid node @p to from @p from. Lazy: its configuration (IK seeded with from's) and the transition
    /// are computed and checked when it is expanded (verify()), so a node relaxed from several parents costs one
    /// IK, not one per parent.
    void relax(std::uint32_t from, std::uint32_t to)
    {
        Node &n = nodes[to];
        if (n.closed || n.dead)
            return;
        const double g = nodes[from].g + (n.point - nodes[from].point).norm();
        if (g >= n.g)
            return;
        n.g = g;
        n.parent = from;
        n.verified = false;
        push(to);
    }

    /// Joins goal configuration @p goalId from grid node @p from (checked lazily too).
    void relaxGoal(std::uint32_t from, std::uint32_t goalId)
    {
        Node &gNode = nodes[goalId];
        if (gNode.closed)
            return;
        const double g = nodes[from].g + (gNode.point - nodes[from].point).norm();
        if (g >= gNode.g)
            return;
        gNode.g = g;
        gNode.parent = from;
        gNode.verified = false;
        push(goalId);
    }

    /// Checks a popped node's configuration and transition. On failure it tries the node's other closed
    /// neighbours as parents (IK seeded by each), best first, and re-queues it with the first that works (its g
    /// grew, so it waits its turn), or leaves it unreached. @return true when the node can be expanded now.
    bool verify(std::uint32_t id)
    {
        if (!nodes[id].isGoalState)
        {
            if (!solveIk(id, nodes[nodes[id].parent].config))
            {
                nodes[id].g = kInf;
                nodes[id].parent = kNoNode;
                return false;  // out of reach: dead
            }
            if (nodes[id].config == nullptr)
                nodes[id].config = si()->allocState();
            si()->copyState(nodes[id].config, scratch);
        }
        Node &n = nodes[id];
        // OMPL's motion validators check the end state first; its validity alone is asked only on failure, to
        // tell a configuration in collision from a transition through an obstacle.
        if (motionValid(nodes[n.parent].config, n.config) && (n.isGoalState || si()->isValid(n.config)))
        {
            n.verified = true;
            if (!n.isGoalState)
                n.satisfiesGoal = goal->isSatisfied(n.config);
            return true;
        }
        const bool configValid = n.isGoalState || si()->isValid(n.config);
        std::vector<std::pair<double, std::uint32_t>> candidates;
        auto consider = [&](std::uint64_t key)
        {
            const std::uint32_t c = index.find(key);
            if (c != kNoNode && c != nodes[id].parent && nodes[c].closed && nodes[c].config != nullptr)
                candidates.emplace_back(nodes[c].g + (nodes[id].point - nodes[c].point).norm(), c);
        };
        if (n.isGoalState)
        {
            for (const GoalJoin &j : goalJoins[static_cast<std::size_t>(
                     std::find(goalNodes.begin(), goalNodes.end(), id) - goalNodes.begin())])
                consider(j.key);
        }
        else
        {
            std::int64_t k[3];
            decode(n.key, k);
            for (const auto &o : offsets)
            {
                std::int64_t m[3] = {k[0] + o[0], k[1] + o[1], k[2] + o[2]};
                bool inside = true;
                for (unsigned a = 0; a < dim; ++a)
                    inside = inside && m[a] >= 0 && m[a] < count[a];
                if (inside)
                    consider(keyOf(m));
            }
        }
        std::sort(candidates.begin(), candidates.end());
        bool anyValidConfig = configValid;
        for (const auto &[g, c] : candidates)
        {
            Node &m = nodes[id];
            if (m.isGoalState)
            {
                if (!motionValid(nodes[c].config, m.config))
                    continue;
            }
            else
            {
                if (!solveIk(id, nodes[c].config))
                    break;  // out of reach: dead
                if (!si()->isValid(scratch))
                    continue;
                anyValidConfig = true;
                if (!motionValid(nodes[c].config, scratch))
                    continue;
                si()->copyState(m.config, scratch);
            }
            m.g = g;
            m.parent = c;
            m.verified = true;
            if (!m.isGoalState)
                m.satisfiesGoal = goal->isSatisfied(m.config);
            push(id);
            return false;
        }
        Node &m = nodes[id];
        m.g = kInf;
        m.parent = kNoNode;
        m.verified = true;
        // Every seed tried put the arm in collision there (the tool point is inside an obstacle, most likely):
        // other parents would only repeat the work.
        if (!anyValidConfig && !m.isGoalState)
            m.dead = true;
        return false;
    }

    void expand(std::uint32_t id)
    {
        const std::uint64_t key = nodes[id].key;
        std::int64_t k[3];
        decode(key, k);
        for (const auto &o : offsets)
        {
            std::uint64_t nkey = 0;
            bool inside = true;
            for (unsigned a = 0; a < dim && inside; ++a)
            {
                const std::int64_t v = k[a] + o[a];
                inside = v >= 0 && v < count[a];
                nkey += static_cast<std::uint64_t>(v) * stride[a];
            }
            if (inside)
                relax(id, node(nkey));
        }
        if (auto it = goalCorners.find(key); it != goalCorners.end())
            for (const std::uint32_t g : it->second)
                relaxGoal(id, g);
    }

    /// The path to @p last, every transition through the dense check. @return false, with @p out the densely
    /// valid prefix, when one fails.
    bool densePath(std::uint32_t last, std::vector<const ob::State *> &out) const
    {
        std::vector<const ob::State *> chain;
        for (std::uint32_t id = last; id != kNoNode; id = nodes[id].parent)
            chain.push_back(nodes[id].config);
        std::reverse(chain.begin(), chain.end());
        out.assign(1, chain.front());
        for (std::size_t i = 1; i < chain.size(); ++i)
        {
            if (!(si()->distance(out.back(), chain[i]) > 0.0))
                continue;
            if (!dense.valid(out.back(), chain[i]))
                return false;
            out.push_back(chain[i]);
        }
        return true;
    }

    void addPath(const std::vector<const ob::State *> &states, bool approximate, double difference)
    {
        auto path = std::make_shared<og::PathGeometric>(si());
        for (const ob::State *s : states)
            path->append(s);
        planner.pdef_->addSolutionPath(path, approximate, difference, planner.getName());
    }

    /// The approximate path to @p closest (its densely valid prefix). @return its end's tool distance to the goal.
    double addApproximatePath(std::uint32_t closest)
    {
        std::vector<const ob::State *> states;
        densePath(closest, states);
        const double gap = nearestGoalDistance(planner.kinematics_->forward(states.back()));
        addPath(states, true, gap);
        return gap;
    }

    ob::PlannerStatus finish(AStarOutcome o, ob::PlannerStatus::StatusType status)
    {
        outcome = o;
        return {status};
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc)
    {
        outcome = AStarOutcome::None;
        expansions = 0;
        dense.reset(si().get(), planner.settings_.checkSubsteps);
        // A second search, with every transition checked densely, only when the first one's path fails the dense
        // check.
        for (const bool denseSearch : {false, true})
        {
            denseEdges = denseSearch;
            if (const std::optional<ob::PlannerStatus> status = searchOnce(ptc))
                return *status;
        }
        return finish(AStarOutcome::None, ob::PlannerStatus::CRASH);  // unreachable: a dense search always ends
    }

    std::optional<ob::PlannerStatus> searchOnce(const ob::PlannerTerminationCondition &ptc)
    {
        const char *name = planner.getName().c_str();
        resetSearch();
        const ToolKinematicsPtr &kin = planner.kinematics_;
        if (!kin)
        {
            OMPL_ERROR("%s: no ToolKinematics set: call setToolKinematics() before solve()", name);
            return finish(AStarOutcome::MissingKinematics, ob::PlannerStatus::ABORT);
        }
        dim = kin->workspaceDimension();
        if (dim != 2 && dim != 3)
        {
            OMPL_ERROR("%s: ToolKinematics::workspaceDimension() must be 2 or 3, not %u", name, dim);
            return finish(AStarOutcome::MissingKinematics, ob::PlannerStatus::ABORT);
        }
        goal = planner.pdef_->getGoal().get();
        if (!goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
        {
            OMPL_ERROR("%s: the goal must give goal states (GoalState, GoalStates or a sampleable region)", name);
            return finish(AStarOutcome::UnrecognizedGoal, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
        }
        if (scratch == nullptr)
            scratch = si()->allocState();
        if (seedState == nullptr)
            seedState = si()->allocState();
        const WorkspaceAStarSettings &s = planner.settings_;
        weight = s.heuristicWeight;

        planner.pis_.restart();
        const ob::State *start = planner.pis_.nextStart();
        if (start == nullptr)
        {
            OMPL_ERROR("%s: no valid start state within the space bounds", name);
            return finish(AStarOutcome::InvalidStart, ob::PlannerStatus::INVALID_START);
        }
        const Eigen::Vector3d startPoint = kin->forward(start);

        // Goal configurations and their tool points.
        std::vector<ob::State *> goalStates;
        bool explicitGoalStates = true;
        if (const auto *gs = dynamic_cast<const ob::GoalState *>(goal))
            goalStates.push_back(si()->cloneState(gs->getState()));
        else if (const auto *gss = dynamic_cast<const ob::GoalStates *>(goal))
            for (std::size_t i = 0; i < gss->getStateCount(); ++i)
                goalStates.push_back(si()->cloneState(gss->getState(static_cast<unsigned>(i))));
        else
        {
            explicitGoalStates = false;
            const auto *sampleable = static_cast<const ob::GoalSampleableRegion *>(goal);
            for (unsigned i = 0; i < s.goalSamples && sampleable->canSample(); ++i)
            {
                ob::State *st = si()->allocState();
                sampleable->sampleGoal(st);
                goalStates.push_back(st);
            }
        }
        for (ob::State *st : goalStates)
        {
            if (!si()->satisfiesBounds(st) || !si()->isValid(st))
            {
                si()->freeState(st);
                continue;
            }
            Node n;
            n.config = st;
            n.point = kin->forward(st);
            n.isGoalState = true;
            n.satisfiesGoal = true;
            n.goalDistance = 0.0;
            goalNodes.push_back(static_cast<std::uint32_t>(nodes.size()));
            nodes.push_back(n);
        }
        if (goalNodes.empty())
        {
            OMPL_ERROR("%s: no valid goal state%s", name, explicitGoalStates ? "" : " could be sampled");
            return finish(AStarOutcome::InvalidGoal, ob::PlannerStatus::INVALID_GOAL);
        }

        // Workspace box and grid.
        Eigen::Vector3d lo = s.workspaceMin;
        Eigen::Vector3d hi = s.workspaceMax;
        bool derive = false;
        for (unsigned a = 0; a < dim; ++a)
            derive = derive || !(hi[a] > lo[a]);
        double distance = kInf;  // start to the nearest goal tool point
        for (const std::uint32_t g : goalNodes)
            distance = std::min(distance, (nodes[g].point - startPoint).norm());
        if (derive)
        {
            lo = hi = startPoint;
            double pad = 0.0;
            for (const std::uint32_t g : goalNodes)
            {
                lo = lo.cwiseMin(nodes[g].point);
                hi = hi.cwiseMax(nodes[g].point);
                pad = std::max(pad, (nodes[g].point - startPoint).norm());
            }
            if (!(pad > 0.0))
                pad = 1.0;
            lo.array() -= pad;
            hi.array() += pad;
        }
        for (unsigned a = 0; a < dim; ++a)
            if (startPoint[a] < lo[a] || startPoint[a] > hi[a])
            {
                OMPL_ERROR("%s: the start's tool point is outside the workspace bounds", name);
                return finish(AStarOutcome::InvalidStart, ob::PlannerStatus::INVALID_START);
            }
        double side = 0.0;
        for (unsigned a = 0; a < dim; ++a)
            side = std::max(side, hi[a] - lo[a]);
        if (s.resolution > 0.0)
            step = s.resolution;
        else if (distance > 0.0 && std::isfinite(distance))
            step = std::min(distance, side) / kDefaultStepsPerDistance;
        else
            step = side / kDefaultStepsPerSide;
        if (!(step > 0.0) || !std::isfinite(step))
        {
            OMPL_ERROR("%s: the workspace box is empty; set workspace bounds or a resolution", name);
            return finish(AStarOutcome::UnsupportedSpace, ob::PlannerStatus::ABORT);
        }
        anchor = startPoint;
        long double total = 1.0L;
        std::uint64_t str = 1;
        for (unsigned a = 0; a < 3; ++a)
        {
            if (a >= dim)
            {
                anchorIndex[a] = 0;
                count[a] = 1;
                stride[a] = str;
                continue;
            }
            anchorIndex[a] = static_cast<std::int64_t>(std::floor((startPoint[a] - lo[a]) / step + kIndexSlack));
            count[a] = anchorIndex[a] +
                       static_cast<std::int64_t>(std::floor((hi[a] - startPoint[a]) / step + kIndexSlack)) + 1;
            stride[a] = str;
            total *= static_cast<long double>(count[a]);
            if (total > static_cast<long double>(kMaxKeySpace))
            {
                OMPL_ERROR("%s: the workspace grid is too fine; use a coarser resolution", name);
                return finish(AStarOutcome::UnsupportedSpace, ob::PlannerStatus::ABORT);
            }
            str *= static_cast<std::uint64_t>(count[a]);
        }
        keySpace = str;
        offsets.clear();
        for (int dz = (dim == 3 ? -1 : 0); dz <= (dim == 3 ? 1 : 0); ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    if (dx != 0 || dy != 0 || dz != 0)
                        offsets.push_back({dx, dy, dz});
        index.reset(keySpace, kDenseKeyLimit);

        // Each goal is joined from the corners of the grid cell around its tool point.
        for (const std::uint32_t g : goalNodes)
        {
            std::vector<std::uint64_t> keys{0};
            for (unsigned a = 0; a < dim; ++a)
            {
                const double t = (nodes[g].point[a] - anchor[a]) / step + static_cast<double>(anchorIndex[a]);
                const auto k0 = static_cast<std::int64_t>(std::floor(t));
                std::vector<std::uint64_t> next;
                for (const std::uint64_t base : keys)
                    for (const std::int64_t k : {k0, k0 + 1})
                    {
                        const std::uint64_t key =
                            base + static_cast<std::uint64_t>(std::clamp<std::int64_t>(k, 0, count[a] - 1)) * stride[a];
                        if (std::find(next.begin(), next.end(), key) == next.end())
                            next.push_back(key);
                    }
                keys.swap(next);
            }
            std::vector<GoalJoin> joins;
            for (const std::uint64_t key : keys)
            {
                goalCorners[key].push_back(g);
                const Eigen::Vector3d p = pointOf(key);
                joins.push_back({key, p, (nodes[g].point - p).norm()});
            }
            goalJoins.push_back(std::move(joins));
        }

        {
            std::int64_t k[3] = {anchorIndex[0], anchorIndex[1], anchorIndex[2]};
            const std::uint32_t id = node(keyOf(k));
            Node &n = nodes[id];
            n.point = startPoint;  // exactly the start's tool point
            n.config = si()->cloneState(start);
            n.g = 0.0;
            n.satisfiesGoal = goal->isSatisfied(start);
            push(id);
        }

        std::uint32_t closest = kNoNode;
        bool interrupted = false;
        unsigned iteration = 0;
        while (!open.empty())
        {
            if ((++iteration & kPtcExpansionMask) == 0 && ptc)
            {
                interrupted = true;
                break;
            }
            const search::OpenEntry e = open.pop();
            {
                const Node &n = nodes[e.node()];
                if (n.closed || e.f() != n.g + n.h)
                    continue;  // stale entry (lazy deletion)
                if (!n.verified && !verify(e.node()))
                    continue;
            }
            Node &n = nodes[e.node()];
            n.closed = true;
            ++expansions;
            if (n.isGoalState || n.satisfiesGoal)
            {
                solutionNode = e.node();
                break;
            }
            if (closest == kNoNode || n.goalDistance < nodes[closest].goalDistance)
                closest = e.node();
            expand(e.node());
        }

        if (solutionNode != kNoNode)
        {
            std::vector<const ob::State *> states;
            if (!densePath(solutionNode, states))
            {
                if (!denseEdges && dense.substeps() > 1)
                {
                    OMPL_INFORM(
                        "%s: a transition of the path failed the check at %u substeps; searching again with "
                        "every transition checked so",
                        name, dense.substeps());
                    return std::nullopt;
                }
                OMPL_ERROR("%s: the path failed a motion check it had passed during the search", name);
                return finish(AStarOutcome::None, ob::PlannerStatus::CRASH);
            }
            addPath(states, false, 0.0);
            OMPL_INFORM("%s: found a path, tool travel %.6g (%zu nodes expanded, grid step %g%s)", name,
                        nodes[solutionNode].g, expansions, step, denseEdges ? ", dense transition checks" : "");
            return finish(AStarOutcome::ExactSolution, ob::PlannerStatus::EXACT_SOLUTION);
        }
        const bool approximate = s.approximateSolutions && closest != kNoNode;
        if (approximate)
        {
            const double gap = addApproximatePath(closest);
            OMPL_INFORM("%s: %s; returning the path to the closest node (tool point %.6g from the goal's)", name,
                        interrupted ? "stopped by the termination condition" : "no path at this resolution", gap);
            return finish(AStarOutcome::ApproximateSolution, ob::PlannerStatus::APPROXIMATE_SOLUTION);
        }
        if (interrupted)
        {
            OMPL_INFORM("%s: stopped after %zu expansions without a path", name, expansions);
            return finish(AStarOutcome::Timeout, ob::PlannerStatus::TIMEOUT);
        }
        OMPL_WARN(
            "%s: no path at this resolution (workspace step %g; the open list emptied after %zu expansions). "
            "A finer resolution may find one.",
            name, step, expansions);
        return finish(AStarOutcome::NoPathAtResolution, ob::PlannerStatus::ABORT);
    }

    void plannerData(ob::PlannerData &data) const
    {
        for (const Node &n : nodes)
        {
            if (!n.closed || n.config == nullptr)
                continue;
            if (n.parent == kNoNode)
                data.addStartVertex(ob::PlannerDataVertex(n.config));
            else
                data.addEdge(ob::PlannerDataVertex(nodes[n.parent].config), ob::PlannerDataVertex(n.config),
                             ob::PlannerDataEdge(), ob::Cost((n.point - nodes[n.parent].point).norm()));
        }
        if (solutionNode != kNoNode)
            data.addGoalVertex(ob::PlannerDataVertex(nodes[solutionNode].config));
    }
};

WorkspaceAStar::WorkspaceAStar(const ob::SpaceInformationPtr &si, ToolKinematicsPtr kinematics)
  : ob::Planner(si, "WorkspaceAStar"), impl_(std::make_unique<Impl>(*this)), kinematics_(std::move(kinematics))
{
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    specs_.approximateSolutions = true;  // only when approximate_solutions is on
    specs_.optimizingPaths = false;
    specs_.multithreaded = false;
    specs_.directed = false;
    specs_.provingSolutionNonExistence = false;
    specs_.canReportIntermediateSolutions = false;

    declareParam<double>("resolution", this, &WorkspaceAStar::setResolution, &WorkspaceAStar::getResolution,
                         "0.:0.001:100.");
    // The six box bounds have no setter of their own in the API (setWorkspaceBounds() sets both corners).
    const char *axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
    {
        const std::string minName = std::string("workspace_min_") + axes[a];
        const std::string maxName = std::string("workspace_max_") + axes[a];
        params_.declareParam<double>(
            minName, [this, a](double v) { settings_.workspaceMin[a] = v; },
            [this, a] { return settings_.workspaceMin[a]; });
        params_.declareParam<double>(
            maxName, [this, a](double v) { settings_.workspaceMax[a] = v; },
            [this, a] { return settings_.workspaceMax[a]; });
        params_[minName].setRangeSuggestion("-1000.:0.01:1000.");
        params_[maxName].setRangeSuggestion("-1000.:0.01:1000.");
    }
    declareParam<double>("heuristic_weight", this, &WorkspaceAStar::setHeuristicWeight,
                         &WorkspaceAStar::getHeuristicWeight, "0.:0.1:10.");
    declareParam<bool>("approximate_solutions", this, &WorkspaceAStar::setApproximateSolutions,
                       &WorkspaceAStar::getApproximateSolutions, "0,1");
    declareParam<unsigned int>("goal_samples", this, &WorkspaceAStar::setGoalSamples, &WorkspaceAStar::getGoalSamples,
                               "1:1:1000");
    declareParam<unsigned int>("check_substeps", this, &WorkspaceAStar::setCheckSubsteps,
                               &WorkspaceAStar::getCheckSubsteps, "1:1:32");
}

WorkspaceAStar::~WorkspaceAStar() = default;

void WorkspaceAStar::setup()
{
    ob::Planner::setup();
    if (!kinematics_)
        OMPL_ERROR("%s: no ToolKinematics set: call setToolKinematics() before planning; solve() will return ABORT",
                   getName().c_str());
}

void WorkspaceAStar::clear()
{
    ob::Planner::clear();
    impl_->release();
    impl_->outcome = AStarOutcome::None;
    impl_->expansions = 0;
}

ob::PlannerStatus WorkspaceAStar::solve(const ob::PlannerTerminationCondition &ptc)
{
    // Planners report through PlannerStatus: nothing is thrown out of a plugin's planner.
    try
    {
        checkValidity();
    }
    catch (const std::exception &e)
    {
        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
        return ob::PlannerStatus::ABORT;
    }
    try
    {
        return impl_->solve(ptc);
    }
    catch (const std::exception &e)
    {
        // E.g. out of memory, or an exception from the host's kinematics or validity checker.
        OMPL_ERROR("%s: planning failed: %s", getName().c_str(), e.what());
        impl_->resetSearch();
        return ob::PlannerStatus::CRASH;
    }
}

void WorkspaceAStar::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    impl_->plannerData(data);
}

void WorkspaceAStar::setToolKinematics(ToolKinematicsPtr kinematics)
{
    kinematics_ = std::move(kinematics);
}

const ToolKinematicsPtr &WorkspaceAStar::getToolKinematics() const
{
    return kinematics_;
}

void WorkspaceAStar::setSettings(const WorkspaceAStarSettings &settings)
{
    settings_ = settings;
}

const WorkspaceAStarSettings &WorkspaceAStar::getSettings() const
{
    return settings_;
}

void WorkspaceAStar::setResolution(double resolution)
{
    if (!(resolution >= 0.0) || !std::isfinite(resolution))
    {
        OMPL_ERROR("%s: resolution must be >= 0 (0 derives it from the workspace box)", getName().c_str());
        return;
    }
    settings_.resolution = resolution;
}

double WorkspaceAStar::getResolution() const
{
    return settings_.resolution;
}

void WorkspaceAStar::setWorkspaceBounds(const Eigen::Vector3d &min, const Eigen::Vector3d &max)
{
    settings_.workspaceMin = min;
    settings_.workspaceMax = max;
}

void WorkspaceAStar::setHeuristicWeight(double weight)
{
    if (!(weight >= 0.0) || !std::isfinite(weight))
    {
        OMPL_ERROR("%s: heuristic_weight must be >= 0", getName().c_str());
        return;
    }
    settings_.heuristicWeight = weight;
}

double WorkspaceAStar::getHeuristicWeight() const
{
    return settings_.heuristicWeight;
}

void WorkspaceAStar::setApproximateSolutions(bool approximate)
{
    settings_.approximateSolutions = approximate;
}

bool WorkspaceAStar::getApproximateSolutions() const
{
    return settings_.approximateSolutions;
}

void WorkspaceAStar::setGoalSamples(unsigned int samples)
{
    settings_.goalSamples = std::max(1U, samples);
}

unsigned int WorkspaceAStar::getGoalSamples() const
{
    return settings_.goalSamples;
}

void WorkspaceAStar::setCheckSubsteps(unsigned int substeps)
{
    settings_.checkSubsteps = std::clamp(substeps, 1U, 32U);
}

unsigned int WorkspaceAStar::getCheckSubsteps() const
{
    return settings_.checkSubsteps;
}

AStarOutcome WorkspaceAStar::getLastOutcome() const
{
    return impl_->outcome;
}

std::size_t WorkspaceAStar::getExpansionCount() const
{
    return impl_->expansions;
}

double WorkspaceAStar::getLastResolution() const
{
    return impl_->step;
}

}  // namespace pathlab::planners
