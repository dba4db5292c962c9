#pragma once
// Where a Bezier planner's curves live: joint space, or the workspace of the tool kinematics.

#include <vector>

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::planners::bezier
{

/// Where control points live: the joint values of a joint space (a RealVectorStateSpace, or a compound of
/// RealVector and SO2 subspaces), or the tool points of ToolKinematics (then nodes become states through inverse
/// kinematics seeded with the previous node).
///
/// SO2 values wrap around: a joint curve lives in their unwrapped coordinates, so pointOf() takes the point a
/// value should stay near (the curve's previous point) and returns the SO2 values within π of it; stateOf()
/// wraps them back into [-π, π). A joint curve between two states therefore turns the short way round.
class CurveSpace
{
public:
    using Vec = Eigen::VectorXd;

    CurveSpace(const ompl::base::SpaceInformation *si, const ToolKinematics *kinematics);

    /// True when joint curves can live in @p space: a RealVectorStateSpace, or a compound of RealVector and SO2
    /// subspaces (nested compounds too).
    static bool jointCurvesPossible(const ompl::base::StateSpace &space);

    bool workspace() const
    {
        return kinematics_ != nullptr;
    }
    unsigned int dimension() const
    {
        return dimension_;
    }

    /// The curve coordinates of @p state. Joint curves in a space with SO2 values: with @p near, each SO2 value
    /// is unwrapped to within π of near's.
    Vec pointOf(const ompl::base::State *state, const Vec *near = nullptr) const
    {
        if (kinematics_)
            return kinematics_->forward(state).head(dimension_);
        if (realVector_)
            return Eigen::Map<const Vec>(state->as<ompl::base::RealVectorStateSpace::StateType>()->values, dimension_);
        return wrappedPointOf(state, near);
    }

    /// Joint curves: the point's values, exactly (SO2 values wrapped). Workspace curves: inverse kinematics
    /// nearest to @p seed.
    bool stateOf(const Eigen::Ref<const Vec> &point, const ompl::base::State *seed, ompl::base::State *out) const
    {
        if (kinematics_)
        {
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            p.head(dimension_) = point;
            return kinematics_->inverse(p, seed, out);
        }
        if (realVector_)
            Eigen::Map<Vec>(out->as<ompl::base::RealVectorStateSpace::StateType>()->values, dimension_) = point;
        else
            setWrapped(point, out);
        return true;
    }

    /// Joint curves: clamps a control point into the bounds (SO2 values have none). A curve lies in the convex
    /// hull of its control points and the bounds are a box, so a curve with clamped control points never leaves
    /// the bounds.
    void clamp(Eigen::Ref<Vec> point) const
    {
        if (!kinematics_)
            point = point.cwiseMax(low_).cwiseMin(high_);
    }

private:
    Vec wrappedPointOf(const ompl::base::State *state, const Vec *near) const;
    void setWrapped(const Eigen::Ref<const Vec> &point, ompl::base::State *out) const;

    const ompl::base::SpaceInformation *si_;
    const ToolKinematics *kinematics_;
    unsigned int dimension_ = 0;
    bool realVector_ = false;
    std::vector<bool> so2_;  ///< joint curves in a compound space: per value, an SO2 angle
    Vec low_, high_;
};

/// Whether the curves of the Bezier planner and the smoother live in the workspace of @p kinematics: always
/// for a space joint curves cannot live in (CurveSpace::jointCurvesPossible()), else where the tool point fixes the
/// configuration up to the branch (no more joints than tool coordinates) and the kinematics are not the
/// identity (probed at @p a, @p b and the bounds' corners and centre).
bool planInWorkspace(const ompl::base::SpaceInformation &si, const ToolKinematics &kinematics,
                     const ompl::base::State *a, const ompl::base::State *b);

}  // namespace pathlab::planners::bezier
