#include "search/WorkspaceGrid.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "search/NodeIndex.h"

namespace pathlab::planners::search
{

namespace
{

// Slack when turning coordinates into grid indices, so a bound a whole number of steps from the anchor up to
// rounding is on the grid.
constexpr double kIndexSlack = 1e-9;
constexpr double kSqrt2 = 1.41421356237309504880;
constexpr double kSqrt3 = 1.73205080756887729353;

}  // namespace

bool WorkspaceGrid::lay(unsigned int dimension, const Eigen::Vector3d &anchor, const Eigen::Vector3d &lo,
                        const Eigen::Vector3d &hi, double step)
{
    dim_ = dimension;
    step_ = step;
    anchor_ = anchor;
    long double total = 1.0L;
    std::uint64_t stride = 1;
    for (unsigned a = 0; a < 3; ++a)
    {
        if (a >= dim_)
        {
            anchorIndex_[a] = 0;
            count_[a] = 1;
            stride_[a] = stride;
            continue;
        }
        anchorIndex_[a] = static_cast<std::int64_t>(std::floor((anchor[a] - lo[a]) / step + kIndexSlack));
        count_[a] =
            anchorIndex_[a] + static_cast<std::int64_t>(std::floor((hi[a] - anchor[a]) / step + kIndexSlack)) + 1;
        stride_[a] = stride;
        total *= static_cast<long double>(count_[a]);
        if (total > static_cast<long double>(kMaxKeySpace))
            return false;
        stride *= static_cast<std::uint64_t>(count_[a]);
    }
    keySpace_ = stride;
    offsets_.clear();
    for (int dz = (dim_ == 3 ? -1 : 0); dz <= (dim_ == 3 ? 1 : 0); ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (dx != 0 || dy != 0 || dz != 0)
                    offsets_.push_back({dx, dy, dz});
    return true;
}

Eigen::Vector3d WorkspaceGrid::pointOf(std::uint64_t key) const
{
    std::int64_t k[3];
    decode(key, k);
    Eigen::Vector3d p = anchor_;
    for (unsigned a = 0; a < dim_; ++a)
        p[a] = anchor_[a] + static_cast<double>(k[a] - anchorIndex_[a]) * step_;
    return p;
}

std::vector<std::uint64_t> WorkspaceGrid::cornersOf(const Eigen::Vector3d &p) const
{
    std::vector<std::uint64_t> keys{0};
    for (unsigned a = 0; a < dim_; ++a)
    {
        const double t = (p[a] - anchor_[a]) / step_ + static_cast<double>(anchorIndex_[a]);
        const auto k0 = static_cast<std::int64_t>(std::floor(t));
        std::vector<std::uint64_t> next;
        for (const std::uint64_t base : keys)
            for (const std::int64_t k : {k0, k0 + 1})
            {
                const std::uint64_t key =
                    base + static_cast<std::uint64_t>(std::clamp<std::int64_t>(k, 0, count_[a] - 1)) * stride_[a];
                if (std::find(next.begin(), next.end(), key) == next.end())
                    next.push_back(key);
            }
        keys.swap(next);
    }
    return keys;
}

double WorkspaceGrid::gridDistance(Eigen::Vector3d d)
{
    d = d.cwiseAbs();
    if (d[0] < d[1])
        std::swap(d[0], d[1]);
    if (d[1] < d[2])
        std::swap(d[1], d[2]);
    if (d[0] < d[1])
        std::swap(d[0], d[1]);
    return d[0] + (kSqrt2 - 1.0) * d[1] + (kSqrt3 - kSqrt2) * d[2];
}

}  // namespace pathlab::planners::search
