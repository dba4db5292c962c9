#include "CurvePlannerData.h"

#include <algorithm>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "StateList.h"

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

CurvePlannerData::CurvePlannerData(const ob::SpaceInformationPtr &si) : si_(si), polygon_(si), nodes_(si) {}

void CurvePlannerData::clear()
{
    polygon_.clear();
    nodes_.clear();
    nodesBuilt_ = false;
    nodeReals_.clear();
    nodeValid_.clear();
}

void CurvePlannerData::keepNode(const ob::State *state, bool valid)
{
    const ob::StateSpace &space = *si_->getStateSpace();
    if (space.getType() == ob::STATE_SPACE_REAL_VECTOR)
    {
        const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        nodeWidth_ = space.getDimension();
        nodeReals_.insert(nodeReals_.end(), v, v + nodeWidth_);
    }
    else
    {
        space.copyToReals(scratchReals_, state);
        nodeWidth_ = scratchReals_.size();
        nodeReals_.insert(nodeReals_.end(), scratchReals_.begin(), scratchReals_.end());
    }
    nodeValid_.push_back(valid ? 1 : 0);
    nodesBuilt_ = false;
}

void CurvePlannerData::keepPolygonState(const ob::State *state)
{
    polygon_.append(state);
}

void CurvePlannerData::keepControlPolygon(const std::vector<Eigen::VectorXd> &points, const CurveSpace &jointSpace)
{
    StateList one(si_.get());
    ob::State *s = one.push();
    for (const Eigen::VectorXd &q : points)
    {
        jointSpace.stateOf(q, nullptr, s);
        polygon_.append(s);  // appends a copy
    }
}

void CurvePlannerData::fill(ob::PlannerData &data, bool solved) const
{
    if (!nodesBuilt_)
    {
        // PlannerData keeps pointers to these states: they live in nodes_ until the next solve or clear().
        nodes_.clear();
        ob::State *scratch = si_->allocState();
        std::vector<double> reals(nodeWidth_);
        for (std::size_t i = 0; i < nodeValid_.size(); ++i)
        {
            std::copy_n(nodeReals_.begin() + static_cast<std::ptrdiff_t>(i * nodeWidth_), nodeWidth_, reals.begin());
            si_->getStateSpace()->copyFromReals(scratch, reals);
            nodes_.append(scratch);  // appends a copy
        }
        si_->freeState(scratch);
        nodesBuilt_ = true;
    }
    for (std::size_t i = 0; i < polygon_.getStateCount(); ++i)
    {
        const ob::PlannerDataVertex v(polygon_.getState(static_cast<unsigned int>(i)), kControlPointTag);
        if (i == 0)
            data.addVertex(v);
        else
            data.addEdge(ob::PlannerDataVertex(polygon_.getState(static_cast<unsigned int>(i - 1)), kControlPointTag),
                         v);
    }
    const std::size_t count = nodes_.getStateCount();
    solved = solved && count > 0;
    auto vertex = [&](std::size_t i)
    {
        return ob::PlannerDataVertex(nodes_.getState(static_cast<unsigned int>(i)),
                                     nodeValid_[i] ? kCurveNodeTag : kInvalidNodeTag);
    };
    for (std::size_t i = 0; i < count; ++i)
    {
        if (i == 0)
            data.addStartVertex(vertex(i));
        else if (i + 1 == count && solved)
            data.addGoalVertex(vertex(i));
        else
            data.addVertex(vertex(i));
        if (i > 0)
            data.addEdge(vertex(i - 1), vertex(i));
    }
}

}  // namespace pathlab::planners::bezier
