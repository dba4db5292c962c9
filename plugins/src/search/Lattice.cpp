#include "search/Lattice.h"

#include <charconv>
#include <sstream>

#include <ompl/base/spaces/SO2StateSpace.h>

#include "pathlab/planners/OccupancyGrid.h"
#include "search/NodeIndex.h"

namespace ob = ompl::base;

namespace pathlab::planners::search
{

namespace
{

constexpr double kTwoPi = 2.0 * M_PI;

// Slack when turning coordinates into lattice indices, so a value that is a whole number of steps away from the
// anchor up to rounding (e.g. a bound 100 with step 1) is treated as exactly on the lattice.
constexpr double kIndexSlack = 1e-9;

// neighbors "auto": the full set (3^d - 1) up to this many dimensions, the axis set (2d) above. On the Lab-Volt
// 5250's paper scenes (5 joints, lazy edges) the full set expanded 2-5 times fewer nodes than the axis set and
// solved faster on 5 of 6; beyond 5 dimensions it grows to 728, 2186, ... validity checks per expansion.
constexpr std::size_t kFullNeighborsUpTo = 5;

bool collect(const ob::StateSpace *space, std::vector<Lattice::Dimension> &out, std::string &error)
{
    if (space->isCompound())
    {
        const auto *compound = space->as<ob::CompoundStateSpace>();
        for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
            if (!collect(compound->getSubspace(i).get(), out, error))
                return false;
        return true;
    }
    if (dynamic_cast<const ob::SO2StateSpace *>(space) != nullptr)
    {
        Lattice::Dimension d;
        d.so2 = true;
        d.low = -M_PI;
        d.high = M_PI;
        out.push_back(d);
        return true;
    }
    if (const auto *rv = dynamic_cast<const ob::RealVectorStateSpace *>(space))
    {
        const ob::RealVectorBounds &b = rv->getBounds();
        for (unsigned i = 0; i < rv->getDimension(); ++i)
        {
            Lattice::Dimension d;
            d.low = b.low[i];
            d.high = b.high[i];
            out.push_back(d);
        }
        return true;
    }
    error = "unsupported subspace '" + space->getName() +
            "': AStar builds lattices over RealVectorStateSpace and SO2StateSpace components only";
    return false;
}

/// Lattice nodes with these steps (before SO2 rounding): ⌊extent / step⌋ + 1 per real dimension, 2π / step per SO2.
double latticeNodes(const std::vector<Lattice::Dimension> &dims, const std::vector<double> &steps, double floor)
{
    double nodes = 1.0;
    for (std::size_t i = 0; i < dims.size(); ++i)
    {
        const double step = std::max(steps[i], floor);
        if (dims[i].so2)
            nodes *= std::max(1.0, std::round(kTwoPi / step));
        else if (dims[i].high > dims[i].low)
            nodes *= std::floor((dims[i].high - dims[i].low) / step + kIndexSlack) + 1.0;
    }
    return nodes;
}

/// Default resolution in high dimensions: raises every step to at least a common s, the smallest (to 1e-9
/// relative) that keeps the lattice within AStar::kDefaultLatticeNodes. Leaves small lattices alone.
void boundLatticeSize(const std::vector<Lattice::Dimension> &dims, std::vector<double> &steps)
{
    if (latticeNodes(dims, steps, 0.0) <= AStar::kDefaultLatticeNodes)
        return;
    double lo = *std::min_element(steps.begin(), steps.end());  // too many nodes
    double hi = lo;
    while (latticeNodes(dims, steps, hi) > AStar::kDefaultLatticeNodes && hi < 1e300)
        hi *= 2.0;
    while (hi - lo > 1e-9 * hi)
    {
        const double mid = 0.5 * (lo + hi);
        (latticeNodes(dims, steps, mid) > AStar::kDefaultLatticeNodes ? lo : hi) = mid;
    }
    for (double &step : steps)
        step = std::max(step, hi);
}

/// The cell size of the occupancy grid @p si plans on (its validity checker is an OccupancyGridValidityChecker and its
/// space a RealVectorStateSpace of the grid's dimension), or 0.
double gridCellSize(const ob::SpaceInformation &si)
{
    const auto *checker = dynamic_cast<const OccupancyGridValidityChecker *>(si.getStateValidityChecker().get());
    const auto *space = dynamic_cast<const ob::RealVectorStateSpace *>(si.getStateSpace().get());
    if (checker == nullptr || space == nullptr || space->getDimension() != checker->grid().dimension())
        return 0.0;
    return checker->grid().cellSize();
}

/// The steps from the settings, or derived (on a grid its cells, else from the extents); false with @p error when
/// one is not positive. @p rule says which.
bool chooseSteps(const ob::SpaceInformation &si, const AStarSettings &s, const std::vector<Lattice::Dimension> &dims,
                 std::vector<double> &steps, std::string &error, std::string &rule)
{
    const bool derived = s.resolutions.empty() && s.resolution <= 0.0;
    rule = !s.resolutions.empty() ? "resolutions" : derived ? "" : "resolution";
    const double cell = derived ? gridCellSize(si) : 0.0;
    // A host that checks motions more finely than OMPL's default (PathLab: 0.25 % for point robots) wants finer
    // motion checks, not a lattice with 16 times the nodes.
    const double fraction = std::max(si.getStateValidityCheckingResolution(), AStar::kDefaultLatticeFraction);
    steps.resize(dims.size());
    for (std::size_t i = 0; i < dims.size(); ++i)
    {
        const Lattice::Dimension &d = dims[i];
        const double extent = d.so2 ? kTwoPi : d.high - d.low;
        double step = !s.resolutions.empty() ? s.resolutions[i] : s.resolution;
        if (step <= 0.0)
            step = cell > 0.0 ? cell : extent > 0.0 ? extent * fraction : 1.0;
        if (!std::isfinite(step) || step <= 0.0)
        {
            error = "lattice resolution must be positive and finite";
            return false;
        }
        steps[i] = step;
    }
    if (derived && cell > 0.0)
        rule = "resolution 0: the occupancy grid's cell size";
    else if (derived)
    {
        std::ostringstream text;
        text << "resolution 0: " << 100.0 * fraction << "% of each dimension's extent";
        const std::vector<double> unbounded = steps;
        boundLatticeSize(dims, steps);
        if (steps != unbounded)
            text << ", raised to bound the lattice to 2^24 nodes";
        rule = text.str();
    }
    return true;
}

}  // namespace

bool Lattice::analyse(const ob::SpaceInformation &si, const AStarSettings &settings, std::vector<Dimension> &out,
                      bool &realVectorOnly, std::string &error, std::string *rule)
{
    out.clear();
    error.clear();
    const ob::StateSpacePtr &space = si.getStateSpace();
    if (!collect(space.get(), out, error))
        return false;
    realVectorOnly = dynamic_cast<const ob::RealVectorStateSpace *>(space.get()) != nullptr;
    if (out.empty())
    {
        error = "the state space has no dimensions";
        return false;
    }
    if (!realVectorOnly && space->getValueLocations().size() != out.size())
    {
        error = "the state space's values do not match its RealVector and SO2 components";
        return false;
    }
    if (!settings.resolutions.empty() && settings.resolutions.size() != out.size())
    {
        error = "resolutions has " + std::to_string(settings.resolutions.size()) + " values for a space of " +
                std::to_string(out.size()) + " dimensions";
        return false;
    }
    std::vector<double> steps;
    std::string stepRule;
    if (!chooseSteps(si, settings, out, steps, error, stepRule))
        return false;
    if (rule != nullptr)
        *rule = stepRule;
    for (std::size_t i = 0; i < out.size(); ++i)
    {
        Dimension &d = out[i];
        if (d.so2)
        {
            // A whole number of steps per turn, so the lattice wraps onto itself at ±π.
            d.count = std::max<std::int64_t>(1, std::llround(kTwoPi / steps[i]));
            d.step = kTwoPi / static_cast<double>(d.count);
        }
        else
            d.step = steps[i];
    }
    return true;
}

bool Lattice::analyse(const ob::SpaceInformation &si, const AStarSettings &settings)
{
    space_ = si.getStateSpace().get();
    return analyse(si, settings, dims_, realVectorOnly_, error_, &rule_);
}

AStarNeighbors Lattice::effectiveNeighbors(AStarNeighbors neighbors, std::size_t dimensions)
{
    if (neighbors != AStarNeighbors::Auto)
        return neighbors;
    return dimensions <= kFullNeighborsUpTo ? AStarNeighbors::Full : AStarNeighbors::Axis;
}

bool Lattice::anchorAt(const ob::State *anchor, AStarNeighbors neighbors)
{
    long double space = 1.0L;
    std::uint64_t stride = 1;
    for (std::size_t i = 0; i < dims_.size(); ++i)
    {
        Dimension &d = dims_[i];
        const double v = value(anchor, i);
        d.anchor = v;
        if (d.so2)
            d.anchorIndex = 0;
        else if (d.high > d.low)
        {
            const auto below = static_cast<std::int64_t>(std::floor((v - d.low) / d.step + kIndexSlack));
            const auto above = static_cast<std::int64_t>(std::floor((d.high - v) / d.step + kIndexSlack));
            d.anchorIndex = std::max<std::int64_t>(0, below);
            d.count = d.anchorIndex + std::max<std::int64_t>(0, above) + 1;
        }
        else
        {
            d.anchorIndex = 0;
            d.count = 1;
        }
        d.stride = stride;
        space *= static_cast<long double>(d.count);
        if (space > static_cast<long double>(kMaxKeySpace))
        {
            error_ = "the lattice has more than 2^62 nodes; use a coarser resolution";
            return false;
        }
        stride *= static_cast<std::uint64_t>(d.count);
    }
    keySpace_ = stride;
    buildOffsets(effectiveNeighbors(neighbors, dims_.size()));
    keyDeltas_.assign(offsetCount_, 0);
    offsetLengths_.assign(offsetCount_, 0.0);
    for (std::size_t o = 0; o < offsetCount_; ++o)
    {
        double squares = 0.0;
        for (std::size_t i = 0; i < dims_.size(); ++i)
        {
            const std::int8_t off = offsets_[o * dims_.size() + i];
            keyDeltas_[o] += off * static_cast<std::int64_t>(dims_[i].stride);
            squares += off != 0 ? dims_[i].step * dims_[i].step : 0.0;
        }
        offsetLengths_[o] = std::sqrt(squares);
    }
    return true;
}

void Lattice::buildOffsets(AStarNeighbors neighbors)
{
    const std::size_t n = dims_.size();
    offsets_.clear();
    offsetCount_ = 0;
    if (neighbors == AStarNeighbors::Axis)
    {
        for (std::size_t i = 0; i < n; ++i)
            for (const int sign : {1, -1})
            {
                for (std::size_t j = 0; j < n; ++j)
                    offsets_.push_back(static_cast<std::int8_t>(j == i ? sign : 0));
                ++offsetCount_;
            }
        return;
    }
    std::vector<std::int8_t> o(n, -1);
    for (;;)
    {
        if (std::any_of(o.begin(), o.end(), [](std::int8_t v) { return v != 0; }))
        {
            offsets_.insert(offsets_.end(), o.begin(), o.end());
            ++offsetCount_;
        }
        std::size_t i = 0;
        while (i < n && o[i] == 1)
            o[i++] = -1;
        if (i == n)
            break;
        ++o[i];
    }
}

std::string Lattice::describeSteps() const
{
    // Every solve() reports its steps: to_chars, not a stream (a stream costs microseconds on a short search).
    std::string steps;
    char number[32];
    for (std::size_t i = 0; i < dims_.size(); ++i)
    {
        const auto end = std::to_chars(number, number + sizeof(number), dims_[i].step, std::chars_format::general, 6);
        steps.append(i == 0 ? "" : " ").append(number, end.ptr);
    }
    return steps;
}

std::string Lattice::describeCounts() const
{
    std::ostringstream counts;
    for (std::size_t i = 0; i < dims_.size(); ++i)
        counts << (i == 0 ? "" : "x") << dims_[i].count;
    return counts.str();
}

std::vector<std::uint64_t> Lattice::cornersOf(const ob::State *s) const
{
    std::vector<std::vector<std::int64_t>> choices(dims_.size());
    for (std::size_t i = 0; i < dims_.size(); ++i)
    {
        const Dimension &d = dims_[i];
        const double v = value(s, i);
        if (d.so2)
        {
            double t = std::fmod(v - d.anchor, kTwoPi);
            if (t < 0.0)
                t += kTwoPi;
            t /= d.step;
            const double r = std::round(t);
            if (std::abs(t - r) <= kIndexSlack)
                choices[i] = {static_cast<std::int64_t>(r) % d.count};
            else
            {
                const auto k0 = static_cast<std::int64_t>(std::floor(t)) % d.count;
                choices[i] = {k0, (k0 + 1) % d.count};
            }
        }
        else
        {
            const double t = (v - d.anchor) / d.step + static_cast<double>(d.anchorIndex);
            const double r = std::round(t);
            if (std::abs(t - r) <= kIndexSlack)
                // On a lattice plane: only that plane, or an "axis" lattice would gain diagonal joins.
                choices[i].push_back(std::clamp<std::int64_t>(static_cast<std::int64_t>(r), 0, d.count - 1));
            else
            {
                const auto k0 = static_cast<std::int64_t>(std::floor(t));
                for (const std::int64_t k : {k0, k0 + 1})
                    choices[i].push_back(std::clamp<std::int64_t>(k, 0, d.count - 1));
            }
        }
        std::sort(choices[i].begin(), choices[i].end());
        choices[i].erase(std::unique(choices[i].begin(), choices[i].end()), choices[i].end());
    }
    std::vector<std::uint64_t> keys{0};
    for (std::size_t i = 0; i < dims_.size(); ++i)
    {
        std::vector<std::uint64_t> next;
        for (const std::uint64_t base : keys)
            for (const std::int64_t k : choices[i])
                next.push_back(base + static_cast<std::uint64_t>(k) * dims_[i].stride);
        keys.swap(next);
    }
    return keys;
}

}  // namespace pathlab::planners::search
