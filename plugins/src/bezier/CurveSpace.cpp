#include "CurveSpace.h"

#include <algorithm>
#include <cmath>

#include "StateList.h"

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

namespace
{

/// True when the tool point of every probe state is its joint values (a point robot: the workspace is the state
/// space itself, and curves there are the same as joint curves without inverse kinematics at every node).
/// Probes: @p a, @p b, and the bounds' corners and centre.
bool isIdentity(const ob::SpaceInformation &si, const ToolKinematics &kinematics, const ob::State *a,
                const ob::State *b)
{
    const unsigned int n = si.getStateDimension();
    if (n != kinematics.workspaceDimension() || n > 3)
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

bool planInWorkspace(const ob::SpaceInformation &si, const ToolKinematics &kinematics, const ob::State *a,
                     const ob::State *b)
{
    if (si.getStateSpace()->getType() != ob::STATE_SPACE_REAL_VECTOR)
        return true;
    return si.getStateDimension() <= kinematics.workspaceDimension() && !isIdentity(si, kinematics, a, b);
}

}  // namespace pathlab::planners::bezier
