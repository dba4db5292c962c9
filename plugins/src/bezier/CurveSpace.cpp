#include "CurveSpace.h"

#include <algorithm>
#include <cmath>

#include <limits>

#include <ompl/base/spaces/SO2StateSpace.h>

#include "StateList.h"

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

namespace
{

constexpr double kTwoPi = 2.0 * M_PI;

double wrapAngle(double a)
{
    a = std::fmod(a + M_PI, kTwoPi);
    if (a < 0.0)
        a += kTwoPi;
    return a - M_PI;
}

/// Appends the bounds of @p space's values (SO2: none) and whether each is an angle; false for a space that is
/// neither real vectors nor SO2 nor a compound of them.
bool flatten(const ob::StateSpace &space, std::vector<double> &low, std::vector<double> &high, std::vector<bool> &so2)
{
    constexpr double inf = std::numeric_limits<double>::infinity();
    if (const auto *compound = dynamic_cast<const ob::CompoundStateSpace *>(&space))
    {
        for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
            if (!flatten(*compound->getSubspace(i), low, high, so2))
                return false;
        return true;
    }
    if (dynamic_cast<const ob::SO2StateSpace *>(&space) != nullptr)
    {
        low.push_back(-inf);
        high.push_back(inf);
        so2.push_back(true);
        return true;
    }
    if (const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(&space))
    {
        for (unsigned int i = 0; i < rv->getDimension(); ++i)
        {
            low.push_back(rv->getBounds().low[i]);
            high.push_back(rv->getBounds().high[i]);
            so2.push_back(false);
        }
        return true;
    }
    return false;
}

/// True when the tool point of every probe state is its joint values (a point robot: the workspace is the state
/// space itself, and curves there are the same as joint curves without inverse kinematics at every node).
/// Probes: @p a, @p b, and the bounds' corners and centre.
bool isIdentity(const ob::SpaceInformation &si, const ToolKinematics &kinematics, const ob::State *a,
                const ob::State *b)
{
    const unsigned int n = si.getStateDimension();
    if (n != kinematics.workspaceDimension() || n > 3 || si.getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR)
        return false;
    const auto &bounds = si.getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
    StateList probes(&si);
    probes.push(a);
    probes.push(b);
    for (double t : {0.0, 0.5, 1.0})
    {
        auto *v = probes.push()->as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < n; ++i)
            v[i] = bounds.low[i] + t * (bounds.high[i] - bounds.low[i]);
    }
    for (std::size_t k = 0; k < probes.size(); ++k)
    {
        const Eigen::Vector3d p = kinematics.forward(probes[k]);
        const auto *v = probes[k]->as<ob::RealVectorStateSpace::StateType>()->values;
        for (unsigned int i = 0; i < n; ++i)
            if (std::abs(p[i] - v[i]) > 1e-12 * std::max(1.0, std::abs(v[i])))
                return false;
    }
    return true;
}

}  // namespace

CurveSpace::CurveSpace(const ob::SpaceInformation *si, const ToolKinematics *kinematics)
  : si_(si), kinematics_(kinematics)
{
    if (kinematics_)
    {
        dimension_ = kinematics_->workspaceDimension() <= 2 ? 2u : 3u;
        return;
    }
    dimension_ = si_->getStateDimension();
    realVector_ = si_->getStateSpace()->getType() == ob::STATE_SPACE_REAL_VECTOR;
    if (realVector_)
    {
        // Every joint bounded (no continuous joint): the bounds as they are, without flatten()'s vectors.
        const auto &bounds = si_->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
        low_ = Eigen::Map<const Vec>(bounds.low.data(), dimension_);
        high_ = Eigen::Map<const Vec>(bounds.high.data(), dimension_);
        return;
    }
    std::vector<double> low, high;
    if (!flatten(*si_->getStateSpace(), low, high, so2_) || low.size() != dimension_)
    {
        // Refused before any curve is made (jointCurvesPossible()); unbounded placeholders until then.
        low.assign(dimension_, -std::numeric_limits<double>::infinity());
        high.assign(dimension_, std::numeric_limits<double>::infinity());
        so2_.assign(dimension_, false);
    }
    low_ = Eigen::Map<const Vec>(low.data(), dimension_);
    high_ = Eigen::Map<const Vec>(high.data(), dimension_);
}

bool CurveSpace::jointCurvesPossible(const ob::StateSpace &space)
{
    std::vector<double> low, high;
    std::vector<bool> so2;
    return flatten(space, low, high, so2) && low.size() == space.getDimension() &&
           space.getValueLocations().size() == low.size();
}

CurveSpace::Vec CurveSpace::wrappedPointOf(const ob::State *state, const Vec *near) const
{
    const ob::StateSpace &space = *si_->getStateSpace();
    Vec p(dimension_);
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        p[i] = *space.getValueAddressAtIndex(state, i);
        if (near != nullptr && so2_[i])
            p[i] = (*near)[i] + wrapAngle(p[i] - (*near)[i]);
    }
    return p;
}

void CurveSpace::setWrapped(const Eigen::Ref<const Vec> &point, ob::State *out) const
{
    const ob::StateSpace &space = *si_->getStateSpace();
    for (unsigned int i = 0; i < dimension_; ++i)
        *space.getValueAddressAtIndex(out, i) = so2_[i] ? wrapAngle(point[i]) : point[i];
}

bool planInWorkspace(const ob::SpaceInformation &si, const ToolKinematics &kinematics, const ob::State *a,
                     const ob::State *b)
{
    if (!CurveSpace::jointCurvesPossible(*si.getStateSpace()))
        return true;
    return si.getStateDimension() <= kinematics.workspaceDimension() && !isIdentity(si, kinematics, a, b);
}

}  // namespace pathlab::planners::bezier
