#pragma once
/// @file
/// The graph WorkspaceAStar's search walks (private header): grid nodes over the tool point's workspace whose arm
/// configurations come from the host's inverse kinematics, evaluated lazily when a node is expanded, and goal
/// configurations joined from the corners of their grid cells. BestFirstSearch drives it.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>

#include "pathlab/planners/WorkspaceAStar.h"
#include "search/BestFirstSearch.h"
#include "search/WorkspaceGrid.h"

namespace pathlab::planners::search
{

class WorkspaceGraph final : public SearchGraph
{
public:
    struct Node : SearchNode
    {
        // Reached: IK of the point seeded by the parent's configuration; a goal state's own configuration.
        ompl::base::State *config{nullptr};
        std::uint64_t key{0};
        Eigen::Vector3d point{Eigen::Vector3d::Zero()};
        bool dead{false};         // out of reach, or no seed tried gave a valid configuration: never reached
        bool isGoalState{false};  // a goal configuration joined to the grid
    };

    /// For @p planner's problem, with its input states, settings and kinematics (see SearchGraph).
    WorkspaceGraph(const ompl::base::Planner &planner, ompl::base::PlannerInputStates &inputs,
                   const WorkspaceAStarSettings &settings, const ToolKinematicsPtr &kinematics);
    ~WorkspaceGraph() override;

    SolveReport solve(const ompl::base::PlannerTerminationCondition &ptc) override
    {
        return search_.solve(*this, ptc);
    }

    /// Frees everything: a workspace search's nodes hold configurations of their own.
    void clear() override;

    std::size_t expansions() const override
    {
        return search_.expansions();
    }

    void plannerData(ompl::base::PlannerData &data) const override;

    /// Grid step of the last solve().
    double step() const
    {
        return grid_.step();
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
    /// A corner of a goal's grid cell: the grid node and the join's tool travel from it.
    struct GoalJoin
    {
        std::uint64_t key;
        Eigen::Vector3d point;
        double cost;
    };

    std::optional<SolveReport> beginGoals();
    std::optional<SolveReport> layGrid(unsigned int dim, const Eigen::Vector3d &startPoint);
    void joinGoals();
    double heuristicAt(const Eigen::Vector3d &p) const;
    std::uint32_t nearestGoal(const Eigen::Vector3d &p) const;
    double nearestGoalDistance(const Eigen::Vector3d &p) const;
    std::uint32_t node(std::uint64_t key);
    bool solveIk(std::uint32_t to, const ompl::base::State *parent);
    void relax(std::uint32_t from, std::uint32_t to);
    bool reparent(std::uint32_t id);
    bool densePath(std::uint32_t last, std::vector<const ompl::base::State *> &out) const;
    void addPath(const std::vector<const ompl::base::State *> &states, bool approximate, double difference);

    const WorkspaceAStarSettings &settings_;
    const ToolKinematicsPtr &kinematics_;

    WorkspaceGrid grid_;
    BestFirstSearch<Node> search_;
    std::vector<std::uint32_t> goalNodes_;
    std::vector<std::vector<GoalJoin>> goalJoins_;                               // per goalNodes_ entry
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> goalCorners_;  // corner key -> goal nodes
    ompl::base::State *scratch_{nullptr};
    ompl::base::State *seedState_{nullptr};
    const ompl::base::Goal *goal_{nullptr};
    double weight_{1.0};
};

}  // namespace pathlab::planners::search
