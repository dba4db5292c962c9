#pragma once
// Stage 2b of the Bezier planner: a collision-free waypoint sequence from a small bidirectional search
// (RRT-Connect's grow and connect), shortcut.

#include <deque>
#include <functional>
#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include "FineChecks.h"
#include "StateList.h"

namespace pathlab::planners::bezier
{

/// A node of the search's trees.
struct Motion
{
    ompl::base::State *state = nullptr;
    Motion *parent = nullptr;
    const ompl::base::State *root = nullptr;
    std::vector<Motion *> children;
    bool checked = false;  // the motion from the parent has been checked (lazy search)
    bool startTree = true;
};

/// One round of the bidirectional search for a collision-free waypoint sequence: RRT-Connect's grow and
/// connect (same range, nearest-neighbour structure and alternation). With lazy_search, growing checks only each
/// new state; once the trees connect, the start–goal chain is shortcut (shortcutChain()), which checks the
/// motions it keeps and nothing else, and a chain motion found invalid cuts its subtree off (Lazy RRT, Bohlin
/// and Kavraki's lazy checking). Most motions of a tree are never on the chain, and most chain motions are
/// skipped by shortcuts, so this costs far fewer checks than checking every extension.
class WaypointSearch
{
public:
    /// @p planner picks the nearest-neighbour structure (SelfConfig); states of the trees go to @p store.
    WaypointSearch(const ompl::base::Planner &planner, const FineChecks &checks, ompl::base::StateSampler &sampler,
                   StateList &store);
    WaypointSearch(const WaypointSearch &) = delete;
    WaypointSearch &operator=(const WaypointSearch &) = delete;
    ~WaypointSearch();

    /// Grows trees from @p starts and @p goalStates (more goals from @p nextGoal while the goal tree is small)
    /// until a start–goal chain passes its checks: true with the chain's waypoints, shortcut already (when the
    /// shortcut parameter is on). False when the termination condition fires or there is no goal to grow from.
    bool run(const std::vector<const ompl::base::State *> &starts, std::vector<const ompl::base::State *> &goalStates,
             const std::function<const ompl::base::State *()> &nextGoal, const ompl::base::GoalSampleableRegion *goal,
             std::vector<const ompl::base::State *> &waypoints);

private:
    using Tree = std::unique_ptr<ompl::NearestNeighbors<Motion *>>;
    enum class Grow
    {
        Trapped,
        Advanced,
        Reached
    };

    Tree makeTree() const;
    Motion *newMotion(const ompl::base::State *state, Motion *parent, bool inStartTree);
    /// Extends @p tree towards target_ by at most range (checking the new motion, or only its state when lazy).
    Grow grow(Tree &tree, bool fromStart, Motion *&added);
    /// Cuts @p m and everything grown from it off its tree.
    void cut(Motion *m);
    /// The trees met at @p startSide and @p goalSide: the chain between their roots, its unchecked motions
    /// bisected together, then shortcut. False when a motion of it is blocked (its subtree is cut off).
    bool acceptChain(Motion *startSide, Motion *goalSide, std::vector<const ompl::base::State *> &waypoints);

    const ompl::base::Planner &planner_;
    const FineChecks &checks_;
    const ompl::base::SpaceInformation *si_;
    ompl::base::StateSampler &sampler_;
    StateList &store_;
    double range_ = 0.0;
    std::deque<Motion> motions_;
    Tree startTree_;
    Tree goalTree_;
    StateList scratch_;
    ompl::base::State *random_ = nullptr;
    ompl::base::State *step_ = nullptr;
    Motion target_;
};

/// Greedy shortcut of a chain whose motions may be unchecked: from each kept waypoint, the farthest later
/// one it sees (lineValid(), probing every @p stride-th state) is next; where none is seen, the chain's own
/// motion to the next point is checked (checkMotion(), once: it is marked checked). Work is bounded by twice
/// the chain's length in checks. False when a chain motion is invalid (@p broken) or the termination condition
/// fired.
bool shortcutChain(const FineChecks &checks, const std::vector<const ompl::base::State *> &points,
                   const std::vector<Motion *> &edges, std::vector<const ompl::base::State *> &out, Motion *&broken,
                   unsigned int stride);

/// Greedy shortcut of a waypoint sequence whose motions are valid (the smoother's input).
void shortcutWaypoints(const FineChecks &checks, std::vector<const ompl::base::State *> &w);

}  // namespace pathlab::planners::bezier
