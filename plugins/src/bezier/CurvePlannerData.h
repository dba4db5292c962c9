#pragma once
// The planner data of a Bezier planner's last solve: the control polygon (or waypoints) and the curve's nodes,
// valid or not.

#include <cstddef>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include "CurveSpace.h"

namespace pathlab::planners::bezier
{

/// The polygon and nodes of the last curve, for getPlannerData().
class CurvePlannerData
{
public:
    /// PlannerData vertex tags (the planners' public kControlPointTag, kCurveNodeTag, kInvalidNodeTag).
    static constexpr int kControlPointTag = 1;  ///< Control polygon (or waypoints of a workspace curve).
    static constexpr int kCurveNodeTag = 2;     ///< Valid node of the curve.
    static constexpr int kInvalidNodeTag = 3;   ///< Node of a failing λ interval (the paper's curve).

    explicit CurvePlannerData(const ompl::base::SpaceInformationPtr &si);

    void clear();
    /// A node of the curve, valid or not.
    void keepNode(const ompl::base::State *state, bool valid);
    /// A vertex of the control polygon (or a waypoint).
    void keepPolygonState(const ompl::base::State *state);
    /// Joint-space control points as the control polygon.
    void keepControlPolygon(const std::vector<Eigen::VectorXd> &points, const CurveSpace &jointSpace);
    /// The polygon as a chain of control-point vertices, then the nodes as a chain from a start vertex to, when
    /// @p solved, a goal vertex.
    void fill(ompl::base::PlannerData &data, bool solved) const;

private:
    const ompl::base::SpaceInformationPtr si_;
    ompl::geometric::PathGeometric polygon_;
    // The nodes are kept as coordinates (StateSpace::copyToReals) and made into states by the first fill()
    // after a solve: a copy of every node as an OMPL state cost two allocations per node on every solve, a
    // measurable share of a millisecond solve, for data most callers never ask for.
    std::vector<double> nodeReals_;
    std::vector<double> scratchReals_;
    std::size_t nodeWidth_ = 0;  ///< reals per node
    std::vector<char> nodeValid_;
    mutable ompl::geometric::PathGeometric nodes_;
    mutable bool nodesBuilt_ = false;
};

}  // namespace pathlab::planners::bezier
