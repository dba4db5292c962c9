#include "WaypointSearch.h"

#include <algorithm>

#include <ompl/tools/config/SelfConfig.h>

#include "ScopedTimer.h"

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

WaypointSearch::WaypointSearch(const ob::Planner &planner, const FineChecks &checks, ob::StateSampler &sampler,
                               StateList &store)
  : planner_(planner)
  , checks_(checks)
  , si_(checks.si())
  , sampler_(sampler)
  , store_(store)
  , startTree_(makeTree())
  , goalTree_(makeTree())
  , scratch_(checks.si())
{
    range_ = checks_.settings().range;
    if (!(range_ > 0.0))
        range_ = 0.2 * si_->getMaximumExtent();  // what ompl::tools::SelfConfig picks for RRT-Connect
    random_ = scratch_.push();
    step_ = scratch_.push();
    target_.state = random_;
}

WaypointSearch::~WaypointSearch() = default;

WaypointSearch::Tree WaypointSearch::makeTree() const
{
    Tree tree(ompl::tools::SelfConfig::getDefaultNearestNeighbors<Motion *>(&planner_));
    const ob::SpaceInformation *si = si_;
    tree->setDistanceFunction([si](const Motion *a, const Motion *b) { return si->distance(a->state, b->state); });
    return tree;
}

Motion *WaypointSearch::newMotion(const ob::State *state, Motion *parent, bool inStartTree)
{
    motions_.emplace_back();
    Motion *m = &motions_.back();
    m->state = store_.push(state);
    m->parent = parent;
    m->root = parent ? parent->root : m->state;
    m->checked = parent == nullptr;
    m->startTree = inStartTree;
    if (parent)
        parent->children.push_back(m);
    return m;
}

WaypointSearch::Grow WaypointSearch::grow(Tree &tree, bool fromStart, Motion *&added)
{
    Motion *nearest = tree->nearest(&target_);
    const ob::State *destination = target_.state;
    bool reach = true;
    const double d = si_->distance(nearest->state, target_.state);
    if (d > range_)
    {
        si_->getStateSpace()->interpolate(nearest->state, target_.state, range_ / d, step_);
        destination = step_;
        reach = false;
    }
    const bool lazy = checks_.settings().lazySearch;
    bool ok = false;
    if (lazy)
        ok = checks_.valid(destination);
    else
    {
        // Directed: motions are checked in path direction, towards the goal.
        checks_.stats().checks += si_->getStateSpace()->validSegmentCount(nearest->state, destination);
        ok = fromStart ? si_->checkMotion(nearest->state, destination) :
                         checks_.valid(destination) && si_->checkMotion(destination, nearest->state);
    }
    if (!ok)
        return Grow::Trapped;
    added = newMotion(destination, nearest, fromStart);
    added->checked = !lazy;
    tree->add(added);
    return reach ? Grow::Reached : Grow::Advanced;
}

void WaypointSearch::cut(Motion *m)
{
    Tree &tree = m->startTree ? startTree_ : goalTree_;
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
}

bool WaypointSearch::acceptChain(Motion *startSide, Motion *goalSide, std::vector<const ob::State *> &waypoints)
{
    // The chain in path order; edge[k] is the motion joining points k and k+1. Both trees hold the connection
    // state: keep it once.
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
    // Lazy: the chain's unchecked motions first, all bisected together (a blocked one is usually found in a
    // few checks), then the shortcuts.
    std::vector<FineChecks::StatePair> unchecked;
    std::vector<Motion *> owners;
    for (std::size_t k = 0; k < edges.size(); ++k)
        if (!edges[k]->checked)
        {
            unchecked.emplace_back(points[k], points[k + 1]);
            owners.push_back(edges[k]);
        }
    std::size_t failed = kNone;
    if (!checks_.linesValid(unchecked.data(), unchecked.size(), 1, &failed))
    {
        if (failed != kNone)
            cut(owners[failed]);
        return false;
    }
    for (Motion *m : owners)
        m->checked = true;
    Motion *broken = nullptr;
    return shortcutChain(checks_, points, edges, waypoints, broken, 1);
}

bool WaypointSearch::run(const std::vector<const ob::State *> &starts, std::vector<const ob::State *> &goalStates,
                         const std::function<const ob::State *()> &nextGoal, const ob::GoalSampleableRegion *goal,
                         std::vector<const ob::State *> &waypoints)
{
    ++checks_.stats().searchRounds;
    for (const ob::State *s : starts)
        startTree_->add(newMotion(s, nullptr, true));
    for (const ob::State *g : goalStates)
        goalTree_->add(newMotion(g, nullptr, false));

    const ob::PlannerTerminationCondition &ptc = checks_.ptc();
    bool fromStart = true;
    auto sampledGoals = static_cast<unsigned int>(goalStates.size());
    while (!ptc)
    {
        if (goalTree_->size() == 0 || sampledGoals < goalTree_->size() / 2)
        {
            if (const ob::State *g = nextGoal())
            {
                goalStates.push_back(g);
                goalTree_->add(newMotion(g, nullptr, false));
                ++sampledGoals;
            }
            if (goalTree_->size() == 0)
                return false;
        }
        sampler_.sampleUniform(random_);
        Tree &tree = fromStart ? startTree_ : goalTree_;
        Tree &other = fromStart ? goalTree_ : startTree_;
        Motion *added = nullptr;
        const Grow grown = grow(tree, fromStart, added);
        if (grown != Grow::Trapped)
        {
            if (grown != Grow::Reached)
                si_->copyState(random_, step_);
            Motion *connected = nullptr;
            Grow connecting = Grow::Advanced;
            while (connecting == Grow::Advanced && !ptc)
                connecting = grow(other, !fromStart, connected);
            if (connecting == Grow::Reached)
            {
                Motion *startSide = fromStart ? added : connected;
                Motion *goalSide = fromStart ? connected : added;
                if (goal->isStartGoalPairValid(startSide->root, goalSide->root) &&
                    acceptChain(startSide, goalSide, waypoints))
                    return true;
            }
        }
        fromStart = !fromStart;
    }
    return false;
}

bool shortcutChain(const FineChecks &checks, const std::vector<const ob::State *> &points,
                   const std::vector<Motion *> &edges, std::vector<const ob::State *> &out, Motion *&broken,
                   unsigned int stride)
{
    const ob::SpaceInformation *si = checks.si();
    BezierStats &stats = checks.stats();
    ScopedTimer timer(stats.shortcutSeconds);
    broken = nullptr;
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        length += si->distance(points[i], points[i + 1]);
    const std::size_t budgetStart = stats.checks;
    const auto budget = static_cast<std::size_t>(2.0 * length / checks.segment()) + 16;
    std::vector<const ob::State *> result{points.front()};
    const std::size_t last = points.size() - 1;
    for (std::size_t i = 0; i < last;)
    {
        if (checks.ptc())
            return false;
        std::size_t next = kNone;
        if (checks.settings().shortcut)
            for (std::size_t j = last; j > i + 1 && stats.checks - budgetStart < budget; --j)
                if (checks.lineValid(points[i], points[j], stride))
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
                stats.checks += si->getStateSpace()->validSegmentCount(points[i], points[i + 1]);
                if (!si->checkMotion(points[i], points[i + 1]))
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

void shortcutWaypoints(const FineChecks &checks, std::vector<const ob::State *> &w)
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
    if (shortcutChain(checks, w, edges, out, broken, 1))
        w = std::move(out);
}

}  // namespace pathlab::planners::bezier
