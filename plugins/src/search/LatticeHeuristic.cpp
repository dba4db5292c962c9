#include "search/LatticeHeuristic.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <typeinfo>
#include <utility>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

namespace ob = ompl::base;

namespace pathlab::planners::search
{

namespace
{

constexpr double kTwoPi = 2.0 * M_PI;

/// Walks @p space in Lattice::analyse()'s order of flattened dimensions, appending one component per leaf with its
/// weight in the space's distance. False when a part's distance is not the one the heuristics assume.
template <class Component>
bool collectComponents(const ob::StateSpace *space, double weight, std::size_t &next, std::vector<Component> &out)
{
    const std::type_info &type = typeid(*space);
    if (type == typeid(ob::CompoundStateSpace) || type == typeid(ob::SE2StateSpace))
    {
        const auto *compound = space->as<ob::CompoundStateSpace>();
        for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
            if (!collectComponents(compound->getSubspace(i).get(), weight * compound->getSubspaceWeight(i), next, out))
                return false;
        return true;
    }
    Component c;
    c.first = next;
    c.weight = weight;
    if (type == typeid(ob::SO2StateSpace))
    {
        c.count = 1;
        c.so2 = true;
    }
    else if (type == typeid(ob::RealVectorStateSpace))
        c.count = space->getDimension();
    else
        return false;
    next += c.count;
    out.push_back(c);
    return true;
}

}  // namespace

bool LatticeHeuristic::spaceSupported(const ob::SpaceInformation &si)
{
    std::vector<Component> components;
    std::size_t next = 0;
    return collectComponents(si.getStateSpace().get(), 1.0, next, components);
}

bool LatticeHeuristic::prepare(const ob::SpaceInformation &si, const Lattice &lattice, AStarHeuristic setting,
                               AStarNeighbors neighbors, bool anyAngle, const std::vector<const ob::State *> &goals,
                               const std::vector<std::vector<std::uint64_t>> &goalCorners, double threshold,
                               std::string &error)
{
    lattice_ = &lattice;
    full_ = neighbors != AStarNeighbors::Axis;
    components_.clear();
    goalValues_.clear();
    offsets_.clear();
    std::size_t next = 0;
    const bool spaceKnown =
        collectComponents(si.getStateSpace().get(), 1.0, next, components_) && next == lattice.size();
    if (setting == AStarHeuristic::Euclidean)
    {
        chosen_ = AStarHeuristic::Euclidean;
        reason_ = "set";
        return true;
    }
    if (setting == AStarHeuristic::Auto)
    {
        chosen_ = AStarHeuristic::Euclidean;
        if (anyAngle)
            reason_ = "any_angle is on: paths are not bound to lattice moves";
        else if (!spaceKnown)
            reason_ = "the space has components whose distance the lattice heuristics do not know";
        else if (goals.empty())
            reason_ = "the goal is a region, not goal states";
        else
        {
            chosen_ = full_ ? AStarHeuristic::Octile : AStarHeuristic::Manhattan;
            reason_ = full_ ? "lattice mode, full neighbours" : "lattice mode, axis neighbours";
        }
        if (!usesLattice())
            return true;
    }
    else
    {
        chosen_ = setting;
        reason_ = "set";
        if (!spaceKnown)
        {
            error = "heuristic '" + std::string(setting == AStarHeuristic::Octile ? "octile" : "manhattan") +
                    "' needs a space of RealVectorStateSpace and SO2StateSpace components (in CompoundStateSpace or "
                    "SE2StateSpace); use 'euclidean' or 'auto'";
            return false;
        }
        if (goals.empty())
        {
            error = "heuristic '" + std::string(setting == AStarHeuristic::Octile ? "octile" : "manhattan") +
                    "' needs goal states (GoalState or GoalStates); use 'euclidean' or 'auto'";
            return false;
        }
        // Manhattan on the full neighbour set would overestimate diagonal moves; the bound follows the neighbour
        // set the setting names.
        full_ = setting == AStarHeuristic::Octile;
    }

    const std::size_t n = lattice.size();
    steps_.resize(n);
    for (std::size_t i = 0; i < n; ++i)
        steps_[i] = lattice.dimensions()[i].step;
    delta_.resize(n);
    std::size_t largest = 1;
    for (const Component &c : components_)
        largest = std::max(largest, c.count);
    ratio_ = std::sqrt(static_cast<double>(largest));
    const double thresholdAllowance = std::max(0.0, threshold) * ratio_;
    for (Component &c : components_)
        if (c.count == 2)
            c.diagonal = std::hypot(steps_[c.first], steps_[c.first + 1]);

    ob::State *corner = si.allocState();
    std::vector<std::int64_t> indices(n);
    for (std::size_t g = 0; g < goals.size(); ++g)
    {
        for (std::size_t i = 0; i < n; ++i)
            goalValues_.push_back(lattice.value(goals[g], i));
        double gain = 0.0;
        for (const std::uint64_t key : goalCorners[g])
        {
            lattice.decode(key, indices);
            lattice.pointAt(indices, corner);
            gain = std::max(gain, boundTo(corner, &goalValues_[g * n]) - si.distance(corner, goals[g]));
        }
        offsets_.push_back(gain + thresholdAllowance);
    }
    si.freeState(corner);
    return true;
}

double LatticeHeuristic::componentBound(const Component &c, const double *delta) const
{
    if (c.count == 1)
        return delta[c.first];
    if (!full_)
    {
        double sum = 0.0;
        for (std::size_t i = c.first; i < c.first + c.count; ++i)
            sum += delta[i];
        return sum;
    }
    if (c.count == 2)
    {
        // The octile distance with steps s0, s1: diagonal moves while both dimensions need them, then straight.
        const double a0 = delta[c.first] / steps_[c.first];
        const double a1 = delta[c.first + 1] / steps_[c.first + 1];
        return a0 >= a1 ? (a0 - a1) * steps_[c.first] + a1 * c.diagonal :
                          (a1 - a0) * steps_[c.first + 1] + a0 * c.diagonal;
    }
    // The chain: sort the dimensions by steps to go, most first; advance in the top j together for a_(j) − a_(j+1).
    std::vector<std::pair<double, double>> &order = order_;  // (steps to go, step²)
    order.clear();
    for (std::size_t i = c.first; i < c.first + c.count; ++i)
        order.emplace_back(delta[i] / steps_[i], steps_[i] * steps_[i]);
    std::sort(order.begin(), order.end(), [](const auto &x, const auto &y) { return x.first > y.first; });
    double cost = 0.0;
    double squares = 0.0;
    for (std::size_t j = 0; j < order.size(); ++j)
    {
        squares += order[j].second;
        const double next = j + 1 < order.size() ? order[j + 1].first : 0.0;
        cost += (order[j].first - next) * std::sqrt(squares);
    }
    return cost;
}

double LatticeHeuristic::boundTo(const ob::State *state, const double *goal) const
{
    for (const Component &c : components_)
        for (std::size_t i = c.first; i < c.first + c.count; ++i)
        {
            double d = std::abs(lattice_->value(state, i) - goal[i]);
            if (c.so2)
                d = std::min(d, kTwoPi - d);  // the shorter arc
            delta_[i] = d;
        }
    double bound = 0.0;
    for (const Component &c : components_)
        bound += c.weight * componentBound(c, delta_.data());
    return bound;
}

double LatticeHeuristic::latticeBound(const ob::State *state, double *nearest) const
{
    const std::size_t n = lattice_->size();
    double best = std::numeric_limits<double>::infinity();
    double raw = std::numeric_limits<double>::infinity();
    for (std::size_t g = 0; g < offsets_.size(); ++g)
    {
        const double b = boundTo(state, &goalValues_[g * n]);
        best = std::min(best, b - offsets_[g]);
        raw = std::min(raw, b);
    }
    if (nearest != nullptr)
        *nearest = raw;
    return std::max(0.0, best);
}

}  // namespace pathlab::planners::search
