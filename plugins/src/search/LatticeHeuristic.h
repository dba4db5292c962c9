#pragma once
/// @file
/// AStar's lattice heuristics (private header): the cost of the cheapest obstacle-free lattice path to the goal
/// states, for the "full" (octile) and "axis" (Manhattan) neighbour sets, and which heuristic "auto" picks.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "pathlab/planners/AStar.h"
#include "search/Lattice.h"

namespace pathlab::planners::search
{

/**
   A lower bound on the cost of a lattice path from a state to the nearest goal state, tighter than the straight-line
   distance because it knows the moves the lattice allows.

   Edge costs are the space's distance, which for a compound space is the weighted sum of its components' distances
   (Euclidean for real vectors, the shorter arc for SO2). Within one component of k dimensions with steps s_i, a
   displacement of a_i steps per dimension costs at least
   - on the "full" neighbour set: the chain cost Σ_j (a_(j) − a_(j+1)) · sqrt(s_(1)² + … + s_(j)²), with a sorted in
     decreasing order (a_(k+1) = 0): the moves that advance in the j most-travelled dimensions at once, then in fewer.
     In the plane with equal steps it is the octile distance; in general it is the Lovász extension of the
     (submodular) move cost, which no other combination of moves undercuts;
   - on the "axis" set: Σ_i a_i s_i (Manhattan).
   The heuristic is the weighted sum over components, minimised over the goal states. A goal state off the lattice is
   reached by a straight join from a corner of its cell, which may be cheaper than the lattice moves the formula
   counts: each goal's value is lowered by the most any of its corners gains that way, which keeps the heuristic
   admissible and consistent. So is a goal threshold (lowered by threshold × sqrt(largest component dimension)).
   Only for plain RealVectorStateSpace and SO2StateSpace components (in CompoundStateSpace or SE2StateSpace), whose
   distances are known; other spaces get the goal distance.
*/
class LatticeHeuristic
{
public:
    /// Resolves @p setting for the space of @p lattice (analysed and anchored), the effective neighbour set and
    /// any_angle, with the problem's goal states @p goals (empty: the goal gives none) and their corner keys
    /// @p goalCorners (Lattice::cornersOf). @p threshold: the goal region's. False with @p error set when an explicit
    /// lattice heuristic cannot be used here.
    bool prepare(const ompl::base::SpaceInformation &si, const Lattice &lattice, AStarHeuristic setting,
                 AStarNeighbors neighbors, bool anyAngle, const std::vector<const ompl::base::State *> &goals,
                 const std::vector<std::vector<std::uint64_t>> &goalCorners, double threshold, std::string &error);

    /// The heuristic prepare() chose (never Auto).
    AStarHeuristic chosen() const
    {
        return chosen_;
    }

    /// Whether lattice values are computed (chosen() is Octile or Manhattan).
    bool usesLattice() const
    {
        return chosen_ == AStarHeuristic::Octile || chosen_ == AStarHeuristic::Manhattan;
    }

    /// The lattice lower bound at @p state (a lattice node), offsets applied; only when usesLattice(). @p nearest,
    /// when given: the least bound to a goal state before offsets, which is at least the distance to it and at most
    /// distanceRatio() times that.
    double latticeBound(const ompl::base::State *state, double *nearest = nullptr) const;

    /// The most a lattice bound exceeds the space's distance, as a factor: sqrt of the largest component dimension.
    double distanceRatio() const
    {
        return ratio_;
    }

    /// Why auto resolved as it did, or why no lattice heuristic is possible ("any_angle on", "goal region", ...).
    const std::string &reason() const
    {
        return reason_;
    }

    /// Whether @p si's space is made only of components whose distance the lattice heuristics know.
    static bool spaceSupported(const ompl::base::SpaceInformation &si);

private:
    struct Component
    {
        std::size_t first{0};  // first flattened dimension
        std::size_t count{0};
        double weight{1.0};
        bool so2{false};
        double diagonal{0.0};  // 2-D components: the diagonal move's length
    };

    /// The bound from @p state to goal values @p goal, without offset.
    double boundTo(const ompl::base::State *state, const double *goal) const;
    double componentBound(const Component &c, const double *delta) const;

    const Lattice *lattice_{nullptr};
    std::vector<Component> components_;
    std::vector<double> steps_;
    std::vector<double> goalValues_;  // goal-major, lattice_->size() per goal
    std::vector<double> offsets_;     // per goal: the join gain plus the threshold allowance
    bool full_{true};
    double ratio_{1.0};
    AStarHeuristic chosen_{AStarHeuristic::Euclidean};
    std::string reason_;
    mutable std::vector<double> delta_;
    mutable std::vector<std::pair<double, double>> order_;  // componentBound()'s chain, in 3 or more dimensions
};

}  // namespace pathlab::planners::search
