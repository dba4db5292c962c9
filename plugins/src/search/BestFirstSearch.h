#pragma once
/// @file
/// The best-first search shell that AStar's lattice (LatticeGraph) and WorkspaceAStar's workspace grid
/// (WorkspaceGraph) both drive (private header).
///
/// The shell owns what every such search does the same way: the node records' common part, the node index (lattice
/// key -> id), the open list, the expansion loop with its termination-condition polling and stale-entry test, the
/// goal test, the parent chain of the path, the dense motion check with its second, densely checked search, and how
/// a search ends (exact, approximate, timeout, no path at this resolution). A graph (a final SearchGraph) supplies the
/// rest as a template policy, so the shell's calls to it are direct and inline into the loop:
///
/// | Graph member                                      | does                                                      |
/// |---------------------------------------------------|-----------------------------------------------------------|
/// | `name()`, `spaceInformation()`, `bestFirstSettings()` | from SearchGraph                                      |
/// | `void resetSearch()`                              | forgets the last search (calls clear())                   |
/// | `std::optional<SolveReport> begin(ptc)`           | sets up a search: start nodes pushed; a report ends solve |
/// | `bool verify(id)`                                 | checks a popped node's unverified edge (lazy), repairing  |
/// |                                                   | it or re-queueing the node; true: expand it now           |
/// | `bool expand(id, ptc)`                            | relaxes the neighbours; false: ptc fired meanwhile        |
/// | `bool addExactPath(id, ptc)`                      | dense-checks the path to id and adds it; false: an edge   |
/// |                                                   | it cannot replace failed                                  |
/// | `double addApproximatePath(id, ptc)`              | adds the densely valid prefix; returns its end's distance |
/// |                                                   | to the goal                                               |
/// | `std::string describeResolution() const`          | "lattice step 1 1", for messages                          |

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "SolveGuard.h"
#include "pathlab/planners/BestFirstPlanner.h"
#include "pathlab/planners/SolveOutcome.h"
#include "search/DenseMotionCheck.h"
#include "search/NodeIndex.h"
#include "search/OpenList.h"

namespace pathlab::planners::search
{

/// Poll the termination condition every this many expansions (cheap; an expansion costs at least a few validity
/// checks). Graphs whose expansions are long poll inside them too (Graph::expand()).
inline constexpr unsigned kPtcExpansionMask = 7;

/// What the shell keeps per node; a graph's node record derives from it and adds its own fields.
struct SearchNode
{
    double g{std::numeric_limits<double>::infinity()};  ///< Cost from the start along the parent chain.
    double h{0.0};                                      ///< Heuristic times the weight.
    /// Distance to the goal: the expanded node with the least ends an approximate solution.
    double goalDistance{std::numeric_limits<double>::infinity()};
    std::uint32_t parent{kNoNode};
    bool closed{false};
    /// The edge from the parent has passed the search's check; when false, Graph::verify() checks it when the
    /// node is popped (lazy edges).
    bool verified{true};
    bool goal{false};  ///< Satisfies the goal: expanding it ends the search.
};

/**
   The graph a BestFirstPlanner's search walks, as the planner sees it (virtual: one call per solve() or query), and
   what every graph BestFirstSearch drives has: the planner it serves. LatticeGraph and WorkspaceGraph derive from
   it, final, so that the shell's calls to them (a template policy) are not virtual.
*/
class SearchGraph
{
public:
    /// For @p planner's problem, with its input states and the BestFirstSettings part of its settings (all three
    /// outlive every use; the graph's destructor may run after the settings are gone).
    SearchGraph(const ompl::base::Planner &planner, ompl::base::PlannerInputStates &inputs,
                const BestFirstSettings &tunables)
      : planner_(planner), si_(planner.getSpaceInformation()), inputs_(inputs), tunables_(tunables)
    {
    }

    virtual ~SearchGraph() = default;
    SearchGraph(const SearchGraph &) = delete;
    SearchGraph &operator=(const SearchGraph &) = delete;

    /// One complete solve() (both searches when the dense check asks for a second).
    virtual SolveReport solve(const ompl::base::PlannerTerminationCondition &ptc) = 0;
    /// Forgets the last search; after an exception, drops what it left behind. Must not throw.
    virtual void resetSearch() = 0;
    /// Forgets the search and its expansion count between queries (Planner::clear()).
    virtual void clear() = 0;
    /// Nodes expanded by the last solve().
    virtual std::size_t expansions() const = 0;
    /// Every expanded node as a vertex, with the edge from its parent.
    virtual void plannerData(ompl::base::PlannerData &data) const = 0;

    const char *name() const
    {
        return planner_.getName().c_str();
    }

    const ompl::base::SpaceInformation *spaceInformation() const
    {
        return si_.get();
    }

    const BestFirstSettings &bestFirstSettings() const
    {
        return tunables_;
    }

protected:
    /// The goal's states, each within the bounds and valid (allocated by the space information; the caller frees
    /// them): GoalState's or GoalStates' (@p explicitStates true), else up to goal_samples sampled from a sampleable
    /// region, else none.
    std::vector<ompl::base::State *> validGoalStates(const ompl::base::Goal &goal, bool &explicitStates) const;

    const ompl::base::Planner &planner_;
    const ompl::base::SpaceInformationPtr &si_;  // the planner's own (read through a reference: no call per use)
    ompl::base::PlannerInputStates &inputs_;

private:
    const BestFirstSettings &tunables_;
};

/// Best-first search over nodes of type @p Node (derived from SearchNode), driven by a graph (see the file comment).
template <class Node>
class BestFirstSearch
{
    static_assert(std::is_base_of_v<SearchNode, Node>, "a search node derives from SearchNode");

public:
    BestFirstSearch() = default;
    BestFirstSearch(const BestFirstSearch &) = delete;
    BestFirstSearch &operator=(const BestFirstSearch &) = delete;

    // ---- nodes ----------------------------------------------------------------------------------------

    Node &operator[](std::uint32_t id)
    {
        return nodes_[id];
    }

    const Node &operator[](std::uint32_t id) const
    {
        return nodes_[id];
    }

    /// Every node of the current search, in creation order (ids are positions).
    std::vector<Node> &nodes()
    {
        return nodes_;
    }

    const std::vector<Node> &nodes() const
    {
        return nodes_;
    }

    /// A node without a key (a start or goal state off the lattice). @return its id.
    std::uint32_t add(const Node &node)
    {
        nodes_.push_back(node);
        return static_cast<std::uint32_t>(nodes_.size() - 1);
    }

    /// A node with a lattice key, which must not be present yet. @return its id.
    std::uint32_t add(std::uint64_t key, const Node &node)
    {
        const std::uint32_t id = add(node);
        index_.insert(key, id);
        return id;
    }

    /// The id of the node with @p key, or kNoNode.
    std::uint32_t find(std::uint64_t key) const
    {
        return index_.find(key);
    }

    /// Prepares the node index for keys in [0, keySpace) (see NodeIndex::reset()).
    void resetKeys(std::uint64_t keySpace)
    {
        index_.reset(keySpace, kDenseKeyLimit);
    }

    /// Queues @p id at its current f = g + h.
    void push(std::uint32_t id)
    {
        const Node &n = nodes_[id];
        open_.push(n.g + n.h, n.g, id);
    }

    /// The ids from the root to @p id along the parents.
    void chainTo(std::uint32_t id, std::vector<std::uint32_t> &out) const
    {
        out.clear();
        for (; id != kNoNode; id = nodes_[id].parent)
            out.push_back(id);
        std::reverse(out.begin(), out.end());
    }

    /// The goal node the last search expanded, or kNoNode.
    std::uint32_t solution() const
    {
        return solution_;
    }

    /// Nodes expanded by the last solve() (both searches, when a failed dense check made it search again).
    std::size_t expansions() const
    {
        return expansions_;
    }

    // ---- motion checks --------------------------------------------------------------------------------

    /// The dense check (check_substeps) of the returned path, and of every edge in the second search.
    const DenseMotionCheck &dense() const
    {
        return dense_;
    }

    /// True in the second search of a solve(), where every edge gets the dense check.
    bool denseEdges() const
    {
        return denseEdges_;
    }

    /// The search's check of an edge: checkMotion(), and in the second search the dense samples too.
    bool motionValid(const ompl::base::State *a, const ompl::base::State *b) const
    {
        return dense_.motion(a, b, denseEdges_);
    }

    // ---- life cycle -----------------------------------------------------------------------------------

    /// Forgets the current search; keeps the buffers.
    void clear()
    {
        nodes_.clear();
        open_.clear();
        solution_ = kNoNode;
    }

    /// Forgets the current search and frees the buffers and the dense check's state.
    void release()
    {
        clear();
        nodes_ = {};
        open_ = {};
        index_.release();
        dense_.release();
    }

    /// Forgets the expansion count (clear() keeps it: it spans both searches of a solve()).
    void resetExpansions()
    {
        expansions_ = 0;
    }

    /// One solve(): a search, and when a segment of its path fails the dense check, a second one with every edge
    /// checked densely. @return how it ended.
    template <class Graph>
    SolveReport solve(Graph &graph, const ompl::base::PlannerTerminationCondition &ptc)
    {
        expansions_ = 0;
        dense_.reset(graph.spaceInformation(), graph.bestFirstSettings().checkSubsteps);
        for (const bool denseSearch : {false, true})
        {
            denseEdges_ = denseSearch;
            graph.resetSearch();
            if (std::optional<SolveReport> refused = graph.begin(ptc))
                return std::move(*refused);
            if (std::optional<SolveReport> report = conclude(graph, run(graph, ptc), ptc))
                return std::move(*report);
        }
        // Unreachable: after the dense search conclude() always reports.
        return {SolveOutcome::InternalError, "the dense search ended without a result"};
    }

private:
    struct End
    {
        std::uint32_t solution{kNoNode};  // the goal node expanded
        std::uint32_t closest{kNoNode};   // the expanded node closest to the goal
        bool interrupted{false};          // the termination condition fired
    };

    /// The expansion loop.
    template <class Graph>
    End run(Graph &graph, const ompl::base::PlannerTerminationCondition &ptc)
    {
        End end;
        unsigned iteration = 0;
        while (!open_.empty())
        {
            if ((++iteration & kPtcExpansionMask) == 0 && ptc)
            {
                end.interrupted = true;
                break;
            }
            const OpenEntry e = open_.pop();
            const std::uint32_t id = e.node();
            // Stale entry (lazy deletion): its node is closed, or its g changed since (f is recomputed exactly as
            // it was pushed, so equality is exact). A repaired node's g can grow, hence no "closed only" test.
            if (nodes_[id].closed || e.f() != nodes_[id].g + nodes_[id].h)
                continue;
            if (!nodes_[id].verified && !graph.verify(id))
                continue;
            Node &n = nodes_[id];
            n.closed = true;
            ++expansions_;
            if (n.goal)
            {
                end.solution = id;
                break;
            }
            if (end.closest == kNoNode || n.goalDistance < nodes_[end.closest].goalDistance)
                end.closest = id;
            if (!graph.expand(id, ptc))
            {
                end.interrupted = true;
                break;
            }
        }
        solution_ = end.solution;
        return end;
    }

    /// How a search ended. nullopt: search again with dense edge checks.
    template <class Graph>
    std::optional<SolveReport> conclude(Graph &graph, const End &end,
                                        const ompl::base::PlannerTerminationCondition &ptc)
    {
        if (end.solution != kNoNode)
        {
            if (!graph.addExactPath(end.solution, ptc))
            {
                if (!denseEdges_ && dense_.substeps() > 1)
                {
                    OMPL_INFORM(
                        "%s: an edge of the path failed the check at %u substeps; searching again with every "
                        "edge checked so",
                        graph.name(), dense_.substeps());
                    return std::nullopt;
                }
                // Every edge of this search passed the very same check: only a validity checker that changes its
                // answers gets here.
                return SolveReport{SolveOutcome::InternalError,
                                   "the path failed a motion check it had passed during the search"};
            }
            return SolveReport{SolveOutcome::ExactSolution,
                               formatMessage("found a path of cost %.6g (%zu nodes expanded, %zu created; %s%s)",
                                             nodes_[end.solution].g, expansions_, nodes_.size(),
                                             graph.describeResolution().c_str(),
                                             denseEdges_ ? ", dense edge checks" : "")};
        }
        if (graph.bestFirstSettings().approximateSolutions && end.closest != kNoNode)
        {
            const double gap = graph.addApproximatePath(end.closest, ptc);
            return SolveReport{
                SolveOutcome::ApproximateSolution,
                formatMessage("%s (%s; %zu nodes expanded); returning the path to the closest node "
                              "(distance %.6g to the goal)",
                              end.interrupted ? "stopped by the termination condition" : "no path at this resolution",
                              graph.describeResolution().c_str(), expansions_, gap)};
        }
        if (end.interrupted)
            return SolveReport{SolveOutcome::Timeout,
                               formatMessage("stopped after %zu expansions without a path", expansions_)};
        return SolveReport{SolveOutcome::NoPathAtResolution,
                           formatMessage("no path at this resolution (%s; the open list emptied after %zu expansions). "
                                         "A finer resolution may find one.",
                                         graph.describeResolution().c_str(), expansions_)};
    }

    std::vector<Node> nodes_;
    NodeIndex index_;
    OpenList open_;
    DenseMotionCheck dense_;
    bool denseEdges_{false};
    std::size_t expansions_{0};
    std::uint32_t solution_{kNoNode};
};

}  // namespace pathlab::planners::search
