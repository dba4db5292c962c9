#pragma once
/// @file
/// The graph AStar's search walks (private header): lattice nodes with OMPL states, lazy edge checks and their
/// repair, lazy Theta* shortcuts, start and goal states joined to the corners of their lattice cells, and the
/// returned path's dense check and tightening. BestFirstSearch drives it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>

#include "pathlab/planners/AStar.h"
#include "search/BestFirstSearch.h"
#include "search/Lattice.h"
#include "search/LatticeHeuristic.h"
#include "search/StateArena.h"

namespace pathlab::planners::search
{

class LatticeGraph final : public SearchGraph
{
public:
    enum class Kind : std::uint8_t
    {
        Lattice,
        Start,  // a start state off the lattice, joined to its cell's corners
        Goal,   // a goal state, joined from its cell's corners
    };

    struct Node : SearchNode
    {
        ompl::base::State *state{nullptr};  // nullptr: invalid lattice node (kept to remember the check)
        // Lazy edges leave a new lattice node unchecked: the motion check from its parent when it is expanded
        // checks it too (a motion includes its end state), so a node that is never expanded costs no check.
        bool unchecked{false};
        Kind kind{Kind::Lattice};
        // Theta* shortcut: the node whose expansion made `parent` (its own parent) this node's parent, so the
        // shortcut parent -> node stands for parent -> via -> node (via -> node a lattice edge or a join).
        std::uint32_t via{kNoNode};
        std::uint64_t key{0};
    };

    /// For @p planner's problem, with its input states and settings (see SearchGraph).
    LatticeGraph(const ompl::base::Planner &planner, ompl::base::PlannerInputStates &inputs,
                 const AStarSettings &settings);
    ~LatticeGraph() override;

    SolveReport solve(const ompl::base::PlannerTerminationCondition &ptc) override
    {
        return search_.solve(*this, ptc);
    }

    /// Keeps buffers and some spare states for the next solve (clear() between queries is the common pattern, and
    /// re-allocating costs a quarter of a small solve).
    void clear() override
    {
        release(true);
    }

    std::size_t expansions() const override
    {
        return search_.expansions();
    }

    /// The expanded nodes, and as properties the lattice and heuristic of the last solve() (before one, the steps
    /// the settings give): lattice_steps, lattice_rule, lattice_nodes, neighbors, heuristic.
    void plannerData(ompl::base::PlannerData &data) const override;

    /// The heuristic the last solve() used (Auto before one).
    AStarHeuristic heuristicUsed() const
    {
        return heuristicUsed_;
    }

    // ---- the graph BestFirstSearch drives (see BestFirstSearch.h) ---------------------------------------

    void resetSearch() override;
    std::optional<SolveReport> begin(const ompl::base::PlannerTerminationCondition &ptc);
    bool verify(std::uint32_t id);
    bool expand(std::uint32_t id, const ompl::base::PlannerTerminationCondition &ptc);
    bool addExactPath(std::uint32_t id, const ompl::base::PlannerTerminationCondition &ptc);
    double addApproximatePath(std::uint32_t id, const ompl::base::PlannerTerminationCondition &ptc);
    std::string describeResolution() const;

private:
    /// Frees the search and forgets its expansion count; @p keepSmall: see clear().
    void release(bool keepSmall);
    std::optional<SolveReport> beginGoals();
    void beginStarts(const std::vector<const ompl::base::State *> &starts);
    ompl::base::State *copyOf(const ompl::base::State *source);
    /// Goal test and heuristic of @p n; @p latticeNode: it is a node of the lattice (lattice bounds apply).
    void evaluate(Node &n, bool latticeNode) const;
    std::uint32_t latticeNode(std::uint64_t key, const std::vector<std::int64_t> &k);
    std::uint32_t latticeNode(std::uint64_t key);
    bool motionValid(const ompl::base::State *a, const ompl::base::State *b);
    /// @p cost: of the edge from -> to, or negative to ask the space's distance.
    void relax(std::uint32_t from, std::uint32_t to, double cost = -1.0);
    void closedPredecessors(std::uint32_t id, std::vector<std::uint32_t> &out);
    bool densePath(std::uint32_t last, std::vector<std::uint32_t> &out) const;
    void addPath(const std::vector<std::uint32_t> &ids, bool approximate, double difference,
                 const ompl::base::PlannerTerminationCondition &ptc);

    const AStarSettings &settings_;

    Lattice lattice_;
    LatticeHeuristic heuristic_;
    AStarHeuristic heuristicUsed_{AStarHeuristic::Auto};
    bool latticeBounds_{false};  // heuristic_.usesLattice() for the current search
    bool boundGoalTest_{false};  // lattice nodes beyond goalReach_ of the bound skip isSatisfied() (evaluate())
    double goalReach_{0.0};
    BestFirstSearch<Node> search_;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> goalCorners_;   // corner key -> goal nodes
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> startCorners_;  // corner key -> start nodes
    std::unordered_map<std::uint32_t, std::vector<std::uint64_t>> cornersOf_;     // start/goal node -> keys
    ompl::base::State *scratch_{nullptr};
    std::vector<ompl::base::State *> spareStates_;  // node states for reuse by later searches (from arena_ if any)
    StateArena arena_;                              // node states of a plain RealVectorStateSpace
    std::size_t searchSteps_{0};                    // the search's motion-checking work, for tightening's budget
    std::vector<std::int64_t> idx_;
    std::vector<std::int64_t> nidx_;

    const ompl::base::Goal *goal_{nullptr};
    const ompl::base::GoalRegion *goalRegion_{nullptr};
    double weight_{1.0};
    bool anyAngle_{true};
    bool lazy_{false};
    bool countSteps_{true};     // searchSteps_ is counted (tightening needs it)
    bool latticeCosts_{false};  // lattice edges cost Lattice::offsetLength()
};

}  // namespace pathlab::planners::search
