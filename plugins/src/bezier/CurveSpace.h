#pragma once
// Where a Bezier planner's curves live: joint space, or the workspace of the tool kinematics.

#include <Eigen/Core>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::planners::bezier
{

/// Where control points live: the joint values of a RealVectorStateSpace, or the tool points of
/// ToolKinematics (then nodes become states through inverse kinematics seeded with the previous node).
class CurveSpace
{
public:
    using Vec = Eigen::VectorXd;

    CurveSpace(const ompl::base::SpaceInformation *si, const ToolKinematics *kinematics)
      : si_(si), kinematics_(kinematics)
    {
        if (kinematics_)
            dimension_ = kinematics_->workspaceDimension() <= 2 ? 2u : 3u;
        else
        {
            dimension_ = si_->getStateDimension();
            const auto &bounds = si_->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
            low_ = Eigen::Map<const Vec>(bounds.low.data(), dimension_);
            high_ = Eigen::Map<const Vec>(bounds.high.data(), dimension_);
        }
    }

    bool workspace() const
    {
        return kinematics_ != nullptr;
    }
    unsigned int dimension() const
    {
        return dimension_;
    }

    Vec pointOf(const ompl::base::State *state) const
    {
        if (kinematics_)
            return kinematics_->forward(state).head(dimension_);
        return Eigen::Map<const Vec>(state->as<ompl::base::RealVectorStateSpace::StateType>()->values, dimension_);
    }

    /// Joint curves: the point's values, exactly. Workspace curves: inverse kinematics nearest to @p seed.
    bool stateOf(const Eigen::Ref<const Vec> &point, const ompl::base::State *seed, ompl::base::State *out) const
    {
        if (kinematics_)
        {
            Eigen::Vector3d p = Eigen::Vector3d::Zero();
            p.head(dimension_) = point;
            return kinematics_->inverse(p, seed, out);
        }
        Eigen::Map<Vec>(out->as<ompl::base::RealVectorStateSpace::StateType>()->values, dimension_) = point;
        return true;
    }

    /// Joint curves: clamps a control point into the bounds. A curve lies in the convex hull of its control
    /// points and the bounds are a box, so a curve with clamped control points never leaves the bounds.
    void clamp(Eigen::Ref<Vec> point) const
    {
        if (!kinematics_)
            point = point.cwiseMax(low_).cwiseMin(high_);
    }

private:
    const ompl::base::SpaceInformation *si_;
    const ToolKinematics *kinematics_;
    unsigned int dimension_ = 0;
    Vec low_, high_;
};

/// Whether the curves of the Bezier planner and the smoother live in the workspace of @p kinematics: always
/// for a space that is no RealVectorStateSpace (joint curves need one), else where the tool point fixes the
/// configuration up to the branch (no more joints than tool coordinates) and the kinematics are not the
/// identity (probed at @p a, @p b and the bounds' corners and centre).
bool planInWorkspace(const ompl::base::SpaceInformation &si, const ToolKinematics &kinematics,
                     const ompl::base::State *a, const ompl::base::State *b);

}  // namespace pathlab::planners::bezier
