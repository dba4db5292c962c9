#pragma once
/// @file
/// WorkspaceAStar's grid over the tool point's workspace (private header): 8-connected in the plane, 26-connected
/// in space, anchored at the start's tool point; keys, points, neighbours and the corners of a cell.

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace pathlab::planners::search
{

class WorkspaceGrid
{
public:
    /// Lays the grid over the box [@p lo, @p hi] (its first @p dimension axes, 2 or 3) with step @p step, so that
    /// @p anchor (inside the box) is a node. False when the grid would have more than 2^62 nodes.
    bool lay(unsigned int dimension, const Eigen::Vector3d &anchor, const Eigen::Vector3d &lo,
             const Eigen::Vector3d &hi, double step);

    unsigned int dimension() const
    {
        return dim_;
    }

    double step() const
    {
        return step_;
    }

    /// Keys are in [0, keySpace()).
    std::uint64_t keySpace() const
    {
        return keySpace_;
    }

    /// The anchor node's key.
    std::uint64_t anchorKey() const
    {
        return keyOf(anchorIndex_);
    }

    /// The grid's moves: (dx, dy, dz) with dz = 0 in the plane.
    const std::vector<std::array<int, 3>> &offsets() const
    {
        return offsets_;
    }

    std::uint64_t keyOf(const std::int64_t k[3]) const
    {
        std::uint64_t key = 0;
        for (unsigned a = 0; a < dim_; ++a)
            key += static_cast<std::uint64_t>(k[a]) * stride_[a];
        return key;
    }

    void decode(std::uint64_t key, std::int64_t k[3]) const
    {
        for (unsigned a = 0; a < 3; ++a)
            k[a] = a < dim_ ? static_cast<std::int64_t>((key / stride_[a]) % static_cast<std::uint64_t>(count_[a])) : 0;
    }

    /// The key of node @p k moved by @p o. False when that is off the grid.
    bool neighbour(const std::int64_t k[3], const std::array<int, 3> &o, std::uint64_t &key) const
    {
        key = 0;
        for (unsigned a = 0; a < dim_; ++a)
        {
            const std::int64_t v = k[a] + o[a];
            if (v < 0 || v >= count_[a])
                return false;
            key += static_cast<std::uint64_t>(v) * stride_[a];
        }
        return true;
    }

    /// The workspace point of node @p key.
    Eigen::Vector3d pointOf(std::uint64_t key) const;

    /// Keys of the corners of the grid cell around @p p (clamped to the grid, without repeats).
    std::vector<std::uint64_t> cornersOf(const Eigen::Vector3d &p) const;

    /// Length of the shortest 8- or 26-connected grid path over offsets @p d (per axis, world units; exact for grid
    /// nodes, a lower bound otherwise): the longest axis straight, the middle one diagonally, the shortest through
    /// space diagonals.
    static double gridDistance(Eigen::Vector3d d);

private:
    unsigned int dim_{2};
    Eigen::Vector3d anchor_{Eigen::Vector3d::Zero()};
    std::int64_t anchorIndex_[3]{0, 0, 0};
    std::int64_t count_[3]{1, 1, 1};
    std::uint64_t stride_[3]{1, 1, 1};
    double step_{1.0};
    std::uint64_t keySpace_{1};
    std::vector<std::array<int, 3>> offsets_;
};

}  // namespace pathlab::planners::search
