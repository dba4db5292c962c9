#include "pathlab/planners/WorkspaceAStar.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <exception>
#include <limits>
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

namespace pathlab::planners {

using search::kNoNode;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kIndexSlack = 1e-9;
constexpr std::uint64_t kDenseKeyLimit = std::uint64_t{1} << 20;
constexpr std::uint64_t kMaxKeySpace = std::uint64_t{1} << 62;
constexpr unsigned kPtcExpansionMask = 7;
// Default grid: this many steps along the workspace box's largest side.
constexpr double kDefaultStepsPerSide = 100.0;

}  // namespace

struct WorkspaceAStar::Impl
{
    struct Node
    {
        ob::State *config{nullptr};  // set once reached: IK of the point seeded by the parent's configuration
        std::uint64_t key{0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        double g{kInf};
        double h{0.0};
        double goalDistance{kInf};  // workspace distance to the nearest goal tool point
        std::uint32_t parent{kNoNode};
        bool closed{false};
        bool isGoalState{false};    // a goal configuration joined to the grid
        bool satisfiesGoal{false};
    };

    explicit Impl(WorkspaceAStar &owner) : planner(owner)
    {
    }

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
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> goalCorners;
    ob::State *scratch{nullptr};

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
        goalCorners.clear();
        solutionNode = kNoNode;
        expansions = 0;
    }

    void release()
    {
        resetSearch();
        nodes = {};
        open = {};
        index.release();
        if (scratch != nullptr)
        {
            si()->freeState(scratch);
            scratch = nullptr;
        }
    }

    Eigen::Vector3d pointOf(std::uint64_t key) const
    {
        Eigen::Vector3d p = anchor;
        for (unsigned a = 0; a < dim; ++a)
        {
            const auto k = static_cast<std::int64_t>((key / stride[a]) % static_cast<std::uint64_t>(count[a]));
            p[a] = anchor[a] + static_cast<double>(k - anchorIndex[a]) * step;
        }
        return p;
    }

    double heuristicAt(const Eigen::Vector3d &p) const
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
        n.goalDistance = heuristicAt(n.point);
        n.h = planner.settings_.heuristicWeight * n.goalDistance;
        id = static_cast<std::uint32_t>(nodes.size());
        nodes.push_back(n);
        index.insert(key, id);
        return id;
    }

    void push(std::uint32_t id)
    {
        open.push(nodes[id].g + nodes[id].h, nodes[id].g, id);
    }

    /// Reaches grid node @p to from @p from: IK seeded with from's configuration, then checked transition.
    void relax(std::uint32_t from, std::uint32_t to)
    {
        if (nodes[to].closed)
            return;
        const double g = nodes[from].g + (nodes[to].point - nodes[from].point).norm();
        if (g >= nodes[to].g)
            return;
        if (!planner.kinematics_->inverse(nodes[to].point, nodes[from].config, scratch))
            return;
        if (!si()->satisfiesBounds(scratch) || !si()->isValid(scratch) ||
            !si()->checkMotion(nodes[from].config, scratch))
            return;
        Node &n = nodes[to];
        if (n.config == nullptr)
            n.config = si()->allocState();
        si()->copyState(n.config, scratch);
        n.g = g;
        n.parent = from;
        n.satisfiesGoal = planner.pdef_->getGoal()->isSatisfied(n.config);
        push(to);
    }

    /// Joins goal configuration @p goalId from grid node @p from.
    void relaxGoal(std::uint32_t from, std::uint32_t goalId)
    {
        Node &gNode = nodes[goalId];
        if (gNode.closed)
            return;
        const double g = nodes[from].g + (gNode.point - nodes[from].point).norm();
        if (g >= gNode.g || !si()->checkMotion(nodes[from].config, gNode.config))
            return;
        gNode.g = g;
        gNode.parent = from;
        push(goalId);
    }

    void expand(std::uint32_t id)
    {
        const std::uint64_t key = nodes[id].key;
        std::int64_t k[3] = {0, 0, 0};
        for (unsigned a = 0; a < dim; ++a)
            k[a] = static_cast<std::int64_t>((key / stride[a]) % static_cast<std::uint64_t>(count[a]));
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

    void addPath(std::uint32_t last, bool approximate, double difference)
    {
        std::vector<const ob::State *> states;
        for (std::uint32_t id = last; id != kNoNode; id = nodes[id].parent)
            states.push_back(nodes[id].config);
        std::reverse(states.begin(), states.end());
        auto path = std::make_shared<og::PathGeometric>(si());
        for (const ob::State *s : states)
            if (path->getStateCount() == 0 || si()->distance(path->getStates().back(), s) > 0.0)
                path->append(s);
        planner.pdef_->addSolutionPath(path, approximate, difference, planner.getName());
    }

    ob::PlannerStatus finish(AStarOutcome o, ob::PlannerStatus::StatusType status)
    {
        outcome = o;
        return {status};
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc)
    {
        const char *name = planner.getName().c_str();
        resetSearch();
        outcome = AStarOutcome::None;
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
        const ob::Goal *goal = planner.pdef_->getGoal().get();
        if (!goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
        {
            OMPL_ERROR("%s: the goal must give goal states (GoalState, GoalStates or a sampleable region)", name);
            return finish(AStarOutcome::UnrecognizedGoal, ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
        }
        if (scratch == nullptr)
            scratch = si()->allocState();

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
            for (unsigned i = 0; i < planner.settings_.goalSamples && sampleable->canSample(); ++i)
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
        const WorkspaceAStarSettings &s = planner.settings_;
        Eigen::Vector3d lo = s.workspaceMin;
        Eigen::Vector3d hi = s.workspaceMax;
        bool derive = false;
        for (unsigned a = 0; a < dim; ++a)
            derive = derive || !(hi[a] > lo[a]);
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
        step = s.resolution > 0.0 ? s.resolution : side / kDefaultStepsPerSide;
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
            for (const std::uint64_t key : keys)
                goalCorners[key].push_back(g);
        }

        {
            std::uint64_t key = 0;
            for (unsigned a = 0; a < dim; ++a)
                key += static_cast<std::uint64_t>(anchorIndex[a]) * stride[a];
            const std::uint32_t id = node(key);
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
            Node &n = nodes[e.node()];
            if (n.closed || e.f() != n.g + n.h)
                continue;  // stale entry (lazy deletion)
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
            addPath(solutionNode, false, 0.0);
            OMPL_INFORM("%s: found a path, tool travel %.6g (%zu nodes expanded)", name, nodes[solutionNode].g,
                        expansions);
            return finish(AStarOutcome::ExactSolution, ob::PlannerStatus::EXACT_SOLUTION);
        }
        const bool approximate = s.approximateSolutions && closest != kNoNode;
        if (approximate)
        {
            addPath(closest, true, nodes[closest].goalDistance);
            OMPL_INFORM("%s: %s; returning the path to the closest node (tool point %.6g from the goal's)", name,
                        interrupted ? "stopped by the termination condition" : "no path at this resolution",
                        nodes[closest].goalDistance);
            return finish(AStarOutcome::ApproximateSolution, ob::PlannerStatus::APPROXIMATE_SOLUTION);
        }
        if (interrupted)
        {
            OMPL_INFORM("%s: stopped after %zu expansions without a path", name, expansions);
            return finish(AStarOutcome::Timeout, ob::PlannerStatus::TIMEOUT);
        }
        OMPL_WARN("%s: no path at this resolution (workspace step %g; the open list emptied after %zu expansions). "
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
    declareParam<unsigned int>("goal_samples", this, &WorkspaceAStar::setGoalSamples,
                               &WorkspaceAStar::getGoalSamples, "1:1:1000");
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
