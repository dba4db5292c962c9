#pragma once
/// @file
/// What AStar and WorkspaceAStar share as OMPL planners (BestFirstPlanner): the tunables of their best-first
/// search, a solve() that never throws, and the report of how it ended.

#include <cstddef>
#include <memory>
#include <string>

#include <ompl/base/Planner.h>

#include "pathlab/planners/Export.h"
#include "pathlab/planners/SolveOutcome.h"

namespace pathlab::planners
{

namespace search
{
class SearchGraph;  // private: the graph a BestFirstPlanner's search walks (plugins/src/search/)
}  // namespace search

/// Tunables every PathLab best-first search has; each is also an OMPL parameter (name in brackets).
struct BestFirstSettings
{
    /// [heuristic_weight] The heuristic (the planner's distance to the goal) times this. 1 gives the shortest path
    /// on the lattice or grid, more is bounded-suboptimal weighted A*, 0 is Dijkstra.
    double heuristicWeight{1.0};
    /// [approximate_solutions] When no exact path is found (time out, or lattice exhausted), return the path to the
    /// expanded node closest to the goal as an approximate solution.
    bool approximateSolutions{false};
    /// [goal_samples] For sampleable goal regions other than GoalState/GoalStates: how many goal states to sample
    /// and join to the lattice or grid.
    unsigned int goalSamples{16};
    /// [check_substeps] Every segment of the returned path is checked, besides checkMotion(), at points this many
    /// times denser than the space's longest valid segment. A discrete motion validator samples each motion at
    /// that segment length, so a segment that grazes an obstacle corner can pass it and fail a finer re-check;
    /// PathLab re-checks at 10x. When a segment the search cannot replace fails, the search is run again with every
    /// edge checked so. 1 trusts checkMotion() alone (the fastest; right for exact validators).
    unsigned int checkSubsteps{10};
};

/**
   @par Short description
   The common part of PathLab's best-first search planners (AStar, WorkspaceAStar): the tunables of
   BestFirstSettings as typed setters and OMPL parameters, the planner specs they share, the search over the
   derived planner's graph (its lattice or grid), and solve(), which runs that search inside one guard. solve() never throws: an exception from the search (a validity checker's,
   the host's kinematics', out of memory) ends as CRASH with its message, a problem that Planner::checkValidity()
   rejects as ABORT, and every ending's PlannerStatus comes from statusOf() of its SolveOutcome (the "PlannerStatus
   rule" in plugins/README.md). lastReport() says which outcome and why.
   @par External documentation
   P. E. Hart, N. J. Nilsson and B. Raphael, A Formal Basis for the Heuristic Determination of Minimum Cost
   Paths, <em>IEEE Trans. Systems Science and Cybernetics</em> 4(2):100–107, 1968.
   DOI: [10.1109/TSSC.1968.300136](https://doi.org/10.1109/TSSC.1968.300136)
*/
class PATHLAB_PLANNERS_EXPORT BestFirstPlanner : public ompl::base::Planner, public OutcomeReporter
{
public:
    ~BestFirstPlanner() override;

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    /// Also forgets the search (small buffers are kept for the next query) and the last report (outcome None).
    void clear() override;
    /// Adds the expanded nodes: each expanded node's state as a vertex, with the edge from its parent.
    void getPlannerData(ompl::base::PlannerData &data) const override;
    const SolveReport &lastReport() const override;
    /// Nodes expanded by the last solve() (both searches, when a failed dense check made it search again).
    std::size_t getExpansionCount() const;

    // Every setter returns false, leaving the setting as it was, for a value it refuses (so does setParam()).

    /// >= 0 and finite.
    bool setHeuristicWeight(double weight);
    double getHeuristicWeight() const;
    bool setApproximateSolutions(bool approximate);
    bool getApproximateSolutions() const;
    /// At least 1.
    bool setGoalSamples(unsigned int samples);
    unsigned int getGoalSamples() const;
    /// 1..32; 1 turns the dense check off.
    bool setCheckSubsteps(unsigned int substeps);
    unsigned int getCheckSubsteps() const;

protected:
    /// @p tunables: the BestFirstSettings part of the derived planner's settings member, which the shared setters
    /// read and write (only after construction).
    BestFirstPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, BestFirstSettings &tunables);

    /// The graph the search walks; the derived planner's constructor sets it once.
    void setGraph(std::unique_ptr<search::SearchGraph> graph);
    const search::SearchGraph &graph() const;

private:
    BestFirstSettings &tunables_;
    std::unique_ptr<search::SearchGraph> graph_;
    SolveReport report_;
};

}  // namespace pathlab::planners
