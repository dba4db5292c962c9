#pragma once
/// @file
/// AStar's lattice over an OMPL state space (private header): the flattened space's dimensions (each real-vector
/// value and each SO2 angle) with their steps, the anchor that makes the start a node, lattice keys, neighbour
/// offsets and the corners of the cell around a state off the lattice.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/planners/AStar.h"

namespace pathlab::planners::search
{

class Lattice
{
public:
    /// One dimension of the flattened space.
    struct Dimension
    {
        bool so2{false};
        double low{0.0};
        double high{0.0};
        double step{1.0};
        double anchor{0.0};
        std::int64_t anchorIndex{0};
        std::int64_t count{1};
        std::uint64_t stride{1};
    };

    /// Flattens @p si's space into @p out and sets the steps from @p settings (anchor, counts and strides are left
    /// for anchor()). False with @p error set when the space or the settings cannot make a lattice. Static, so const
    /// getters can ask without touching a planner's lattice.
    /// @p rule, when given: how the steps were chosen ("resolution 0: the occupancy grid's cell size", ...).
    static bool analyse(const ompl::base::SpaceInformation &si, const AStarSettings &settings,
                        std::vector<Dimension> &out, bool &realVectorOnly, std::string &error,
                        std::string *rule = nullptr);

    /// "auto" resolved for a space of @p dimensions.
    static AStarNeighbors effectiveNeighbors(AStarNeighbors neighbors, std::size_t dimensions);

    /// analyse() into this lattice (for @p si, which must outlive it). False: see error().
    bool analyse(const ompl::base::SpaceInformation &si, const AStarSettings &settings);

    /// Places the lattice so that @p anchor is a node; computes counts, strides, the key space and the neighbour
    /// offsets for @p neighbors. False (see error()) when the lattice has too many nodes for 63-bit keys.
    bool anchorAt(const ompl::base::State *anchor, AStarNeighbors neighbors);

    const std::string &error() const
    {
        return error_;
    }

    /// How the last analyse() chose the steps (see the static analyse()).
    const std::string &stepRule() const
    {
        return rule_;
    }

    /// The nodes per dimension, "101x101", after anchorAt().
    std::string describeCounts() const;

    const std::vector<Dimension> &dimensions() const
    {
        return dims_;
    }

    std::size_t size() const
    {
        return dims_.size();
    }

    /// Keys are in [0, keySpace()).
    std::uint64_t keySpace() const
    {
        return keySpace_;
    }

    std::size_t neighbourCount() const
    {
        return offsetCount_;
    }

    /// The steps, space-separated ("1 1 0.05"), for messages.
    std::string describeSteps() const;

    // ---- states and indices (inline: the search calls these for every neighbour) -------------------------

    /// Value @p i of state @p s in the flattened space.
    double value(const ompl::base::State *s, std::size_t i) const
    {
        if (realVectorOnly_)
            return s->as<ompl::base::RealVectorStateSpace::StateType>()->values[i];
        return *space_->getValueAddressAtIndex(s, static_cast<unsigned>(i));
    }

    void setValue(ompl::base::State *s, std::size_t i, double v) const
    {
        if (realVectorOnly_)
            s->as<ompl::base::RealVectorStateSpace::StateType>()->values[i] = v;
        else
            *space_->getValueAddressAtIndex(s, static_cast<unsigned>(i)) = v;
    }

    /// The coordinate of lattice index @p k in dimension @p i.
    double coordinate(std::size_t i, std::int64_t k) const
    {
        const Dimension &d = dims_[i];
        if (d.so2)
            return wrapAngle(d.anchor + static_cast<double>(k) * d.step);
        // Computed from the anchor, so the anchor node is exactly the start state.
        return std::clamp(d.anchor + static_cast<double>(k - d.anchorIndex) * d.step, d.low, d.high);
    }

    /// Sets @p s to the lattice point with indices @p k.
    void pointAt(const std::vector<std::int64_t> &k, ompl::base::State *s) const
    {
        for (std::size_t i = 0; i < dims_.size(); ++i)
            setValue(s, i, coordinate(i, k[i]));
    }

    std::uint64_t keyOf(const std::vector<std::int64_t> &k) const
    {
        std::uint64_t key = 0;
        for (std::size_t i = 0; i < dims_.size(); ++i)
            key += static_cast<std::uint64_t>(k[i]) * dims_[i].stride;
        return key;
    }

    void decode(std::uint64_t key, std::vector<std::int64_t> &k) const
    {
        for (std::size_t i = 0; i < dims_.size(); ++i)
            k[i] = static_cast<std::int64_t>((key / dims_[i].stride) % static_cast<std::uint64_t>(dims_[i].count));
    }

    /// The anchor node's indices.
    void anchorIndices(std::vector<std::int64_t> &k) const
    {
        k.resize(dims_.size());
        for (std::size_t i = 0; i < dims_.size(); ++i)
            k[i] = dims_[i].anchorIndex;
    }

    /// Neighbour @p o of the node with indices @p k: its indices into @p out and its key. False when it is off the
    /// lattice (SO2 dimensions wrap around).
    bool neighbour(std::size_t o, const std::vector<std::int64_t> &k, std::vector<std::int64_t> &out,
                   std::uint64_t &key) const
    {
        const std::int8_t *off = &offsets_[o * dims_.size()];
        for (std::size_t i = 0; i < dims_.size(); ++i)
        {
            const Dimension &d = dims_[i];
            std::int64_t v = k[i] + off[i];
            if (d.so2)
                v = (v + d.count) % d.count;
            else if (v < 0 || v >= d.count)
                return false;
            out[i] = v;
        }
        key = keyOf(out);
        return true;
    }

    /// Whether every neighbour of the node with indices @p k is on the lattice without wrapping around, so that
    /// neighbour @p o's key is the node's key plus keyDelta(o) (the search's fast path).
    bool interior(const std::vector<std::int64_t> &k) const
    {
        for (std::size_t i = 0; i < dims_.size(); ++i)
            if (k[i] < 1 || k[i] + 1 >= dims_[i].count)
                return false;
        return true;
    }

    /// Key of neighbour @p o minus the node's key, for interior() nodes.
    std::int64_t keyDelta(std::size_t o) const
    {
        return keyDeltas_[o];
    }

    /// Indices of neighbour @p o of the interior() node with indices @p k.
    void offsetIndices(std::size_t o, const std::vector<std::int64_t> &k, std::vector<std::int64_t> &out) const
    {
        const std::int8_t *off = &offsets_[o * dims_.size()];
        for (std::size_t i = 0; i < dims_.size(); ++i)
            out[i] = k[i] + off[i];
    }

    /// Euclidean length of neighbour offset @p o (its steps per dimension), which is the lattice edge's cost in a
    /// plain RealVectorStateSpace.
    double offsetLength(std::size_t o) const
    {
        return offsetLengths_[o];
    }

    /// Keys of the corners of the lattice cell containing @p s (up to 2^d, without repeats).
    std::vector<std::uint64_t> cornersOf(const ompl::base::State *s) const;

    /// An angle in SO2's [-π, π).
    static double wrapAngle(double a)
    {
        a = std::fmod(a + M_PI, 2.0 * M_PI);
        if (a < 0.0)
            a += 2.0 * M_PI;
        return a - M_PI;
    }

private:
    void buildOffsets(AStarNeighbors neighbors);

    const ompl::base::StateSpace *space_{nullptr};
    std::vector<Dimension> dims_;
    bool realVectorOnly_{false};
    std::string error_;
    std::string rule_;
    std::uint64_t keySpace_{0};
    std::vector<std::int8_t> offsets_;  // neighbour offsets, dims_.size() per neighbour
    std::vector<std::int64_t> keyDeltas_;
    std::vector<double> offsetLengths_;
    std::size_t offsetCount_{0};
};

}  // namespace pathlab::planners::search
