#include "pathlab/planners/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <typeinfo>
#include <utility>

namespace ob = ompl::base;

namespace pathlab::planners
{

namespace
{

constexpr double kEps = OccupancyGrid::kContactTolerance;

/// The cells i of an axis with @p n cells whose closed slab [i, i + 1], grown by kEps, meets [lo, hi].
void slabRange(double lo, double hi, int n, int &first, int &last)
{
    first = std::max(0, static_cast<int>(std::ceil(lo - 1.0 - kEps)));
    last = std::min(n - 1, static_cast<int>(std::floor(hi + kEps)));
}

/// Whether grid coordinate @p u is a cell centre (up to kEps).
bool atCentre(double u)
{
    return std::abs(u - std::floor(u) - 0.5) < kEps;
}

const double *valuesOf(const ob::State *state)
{
    return state->as<ob::RealVectorStateSpace::StateType>()->values;
}

}  // namespace

ExactMotionValidator::~ExactMotionValidator() = default;

OccupancyGrid::OccupancyGrid(unsigned int dimension, std::array<int, 3> size, double cellSize)
  : dimension_(dimension), size_(size), cellSize_(cellSize), inverseCellSize_(1.0 / cellSize)
{
    if (size_[0] < 0 || size_[1] < 0 || size_[2] < 1)
        throw std::invalid_argument("OccupancyGrid: negative size");
    if (!(cellSize > 0.0) || !std::isfinite(cellSize))
        throw std::invalid_argument("OccupancyGrid: the cell size must be positive and finite");
    blocked_.assign(static_cast<std::size_t>(size_[0]) * static_cast<std::size_t>(size_[1]) *
                        static_cast<std::size_t>(size_[2]),
                    0);
}

OccupancyGrid::OccupancyGrid(int width, int height, double cellSize) : OccupancyGrid(2, {width, height, 1}, cellSize) {}

OccupancyGrid::OccupancyGrid(int width, int height, int depth, double cellSize)
  : OccupancyGrid(3, {width, height, depth}, cellSize)
{
}

void OccupancyGrid::setOrigin(const std::array<double, 3> &origin)
{
    origin_ = origin;
    if (dimension_ == 2)
        origin_[2] = 0.0;
}

void OccupancyGrid::setBlocked(const Cell &c, bool blocked)
{
    if (contains(c))
        blocked_[index(c)] = blocked ? 1 : 0;
}

std::size_t OccupancyGrid::freeCellCount() const
{
    return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), std::uint8_t{0}));
}

void OccupancyGrid::cellCentre(const Cell &c, double *out) const
{
    const int coords[3] = {c.x, c.y, c.z};
    for (unsigned int k = 0; k < dimension_; ++k)
        out[k] = origin_[k] + (static_cast<double>(coords[k]) + 0.5) * cellSize_;
}

void OccupancyGrid::cellCentre(const Cell &c, ob::State *state) const
{
    cellCentre(c, state->as<ob::RealVectorStateSpace::StateType>()->values);
}

std::optional<OccupancyGrid::Cell> OccupancyGrid::cellAt(const double *p) const
{
    if (dimension_ == 0)
        return std::nullopt;
    double u[3] = {0.0, 0.0, 0.0};
    toGrid(p, u);
    int k[3] = {0, 0, 0};
    for (unsigned int i = 0; i < dimension_; ++i)
    {
        if (!(u[i] >= 0.0 && u[i] <= static_cast<double>(size_[i])))
            return std::nullopt;
        k[i] = std::min(size_[i] - 1, static_cast<int>(std::floor(u[i])));
    }
    return Cell{k[0], k[1], k[2]};
}

std::optional<OccupancyGrid::Cell> OccupancyGrid::cellAt(const ob::State *state) const
{
    return cellAt(valuesOf(state));
}

bool OccupancyGrid::isPointFree(const double *p) const
{
    if (dimension_ == 2)
    {
        // The common case first: a point inside one cell, away from its faces (a single look-up).
        const double ux = (p[0] - origin_[0]) * inverseCellSize_;
        const double uy = (p[1] - origin_[1]) * inverseCellSize_;
        if (!(ux >= 0.0 && uy >= 0.0 && ux <= static_cast<double>(size_[0]) && uy <= static_cast<double>(size_[1])))
            return false;
        const auto ix = static_cast<int>(ux);  // floor: ux >= 0
        const auto iy = static_cast<int>(uy);
        const double fx = ux - ix;
        const double fy = uy - iy;
        if (fx > kEps && fx < 1.0 - kEps && fy > kEps && fy < 1.0 - kEps)
            return blocked_[static_cast<std::size_t>(iy) * static_cast<std::size_t>(size_[0]) +
                            static_cast<std::size_t>(ix)] == 0;
    }
    if (dimension_ == 0)
        return false;
    double u[3] = {0.0, 0.0, 0.0};
    toGrid(p, u);
    int first[3] = {0, 0, 0};
    int last[3] = {0, 0, 0};
    for (unsigned int k = 0; k < dimension_; ++k)
    {
        if (!(u[k] >= 0.0 && u[k] <= static_cast<double>(size_[k])))
            return false;  // outside the box (or not a number)
        slabRange(u[k], u[k], size_[k], first[k], last[k]);
    }
    for (int z = first[2]; z <= last[2]; ++z)
        for (int y = first[1]; y <= last[1]; ++y)
            for (int x = first[0]; x <= last[0]; ++x)
                if (cellBlockedUnchecked(x, y, z))
                    return false;
    return true;
}

bool OccupancyGrid::isSegmentFree(const double *a, const double *b) const
{
    if (dimension_ == 2)
    {
        // The common case first: a move between the centres of neighbouring cells (a lattice edge) meets exactly the
        // cells of the 2 × 2 block (or pair, or cell) its two cells span: Moving AI's rule in at most four look-ups.
        const double ax = (a[0] - origin_[0]) * inverseCellSize_;
        const double ay = (a[1] - origin_[1]) * inverseCellSize_;
        const double bx = (b[0] - origin_[0]) * inverseCellSize_;
        const double by = (b[1] - origin_[1]) * inverseCellSize_;
        const auto w = static_cast<double>(size_[0]);
        const auto h = static_cast<double>(size_[1]);
        if (!(ax >= 0.0 && ay >= 0.0 && bx >= 0.0 && by >= 0.0 && ax <= w && ay <= h && bx <= w && by <= h))
            return false;
        const auto iax = static_cast<int>(ax);  // floor: the coordinates are >= 0
        const auto iay = static_cast<int>(ay);
        const auto ibx = static_cast<int>(bx);
        const auto iby = static_cast<int>(by);
        if (std::abs(ax - iax - 0.5) < kEps && std::abs(ay - iay - 0.5) < kEps && std::abs(bx - ibx - 0.5) < kEps &&
            std::abs(by - iby - 0.5) < kEps && std::abs(ibx - iax) <= 1 && std::abs(iby - iay) <= 1)
        {
            const auto width = static_cast<std::size_t>(size_[0]);
            const std::uint8_t *row0 = &blocked_[static_cast<std::size_t>(std::min(iay, iby)) * width];
            const std::uint8_t *row1 = &blocked_[static_cast<std::size_t>(std::max(iay, iby)) * width];
            const auto x0 = static_cast<std::size_t>(std::min(iax, ibx));
            const auto x1 = static_cast<std::size_t>(std::max(iax, ibx));
            return (row0[x0] | row0[x1] | row1[x0] | row1[x1]) == 0;
        }
    }
    if (dimension_ == 0)
        return false;
    double ua[3] = {0.0, 0.0, 0.5};
    double ub[3] = {0.0, 0.0, 0.5};
    toGrid(a, ua);
    toGrid(b, ub);
    bool unitMove = true;
    for (unsigned int k = 0; k < dimension_; ++k)
    {
        const auto n = static_cast<double>(size_[k]);
        if (!(ua[k] >= 0.0 && ua[k] <= n && ub[k] >= 0.0 && ub[k] <= n))
            return false;
        unitMove = unitMove && atCentre(ua[k]) && atCentre(ub[k]) && std::abs(ub[k] - ua[k]) < 1.0 + kEps;
    }
    if (unitMove)
    {
        // A move between the centres of neighbouring cells (a lattice edge) meets exactly the cells of the block the
        // two cells span: Moving AI's rule, without the general walk below.
        int lo[3] = {0, 0, 0};
        int hi[3] = {0, 0, 0};
        for (unsigned int k = 0; k < dimension_; ++k)
        {
            const auto ca = static_cast<int>(std::floor(ua[k]));
            const auto cb = static_cast<int>(std::floor(ub[k]));
            lo[k] = std::min(ca, cb);
            hi[k] = std::max(ca, cb);
        }
        for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y)
                for (int x = lo[0]; x <= hi[0]; ++x)
                    if (cellBlockedUnchecked(x, y, z))
                        return false;
        return true;
    }
    return !segmentMeetsBlocked(ua, ub);
}

bool OccupancyGrid::segmentMeetsBlocked(const double *ua, const double *ub) const
{
    // Walks the cells the segment meets axis by axis: for each slab of cells along x the segment passes through
    // (the parameter interval [s0, s1] where x is in the slab, grown by kEps), the slabs along y within that
    // interval, and so on; every cell met is tested. Exact for closed cells up to kEps, which only errs towards
    // "blocked".
    int cell[3] = {0, 0, 0};
    const double d0 = ub[0] - ua[0];
    int first = 0;
    int last = 0;
    slabRange(std::min(ua[0], ub[0]), std::max(ua[0], ub[0]), size_[0], first, last);
    for (int i = first; i <= last; ++i)
    {
        double s0 = 0.0;
        double s1 = 1.0;
        if (d0 != 0.0)
        {
            s0 = (static_cast<double>(i) - kEps - ua[0]) / d0;
            s1 = (static_cast<double>(i) + 1.0 + kEps - ua[0]) / d0;
            if (s0 > s1)
                std::swap(s0, s1);
            s0 = std::max(s0, 0.0);
            s1 = std::min(s1, 1.0);
            if (s0 > s1)
                continue;
        }
        cell[0] = i;
        if (dimension_ == 2)
        {
            if (lastAxisMeetsBlocked(ua, ub, s0, s1, cell))
                return true;
            continue;
        }
        const double d1 = ub[1] - ua[1];
        const double y0 = ua[1] + s0 * d1;
        const double y1 = ua[1] + s1 * d1;
        int firstY = 0;
        int lastY = 0;
        slabRange(std::min(y0, y1), std::max(y0, y1), size_[1], firstY, lastY);
        for (int j = firstY; j <= lastY; ++j)
        {
            double r0 = s0;
            double r1 = s1;
            if (d1 != 0.0)
            {
                r0 = (static_cast<double>(j) - kEps - ua[1]) / d1;
                r1 = (static_cast<double>(j) + 1.0 + kEps - ua[1]) / d1;
                if (r0 > r1)
                    std::swap(r0, r1);
                r0 = std::max(r0, s0);
                r1 = std::min(r1, s1);
                if (r0 > r1)
                    continue;
            }
            cell[1] = j;
            if (lastAxisMeetsBlocked(ua, ub, r0, r1, cell))
                return true;
        }
    }
    return false;
}

bool OccupancyGrid::lastAxisMeetsBlocked(const double *ua, const double *ub, double t0, double t1, int *cell) const
{
    const unsigned int k = dimension_ - 1;
    const double d = ub[k] - ua[k];
    const double v0 = ua[k] + t0 * d;
    const double v1 = ua[k] + t1 * d;
    int first = 0;
    int last = 0;
    slabRange(std::min(v0, v1), std::max(v0, v1), size_[k], first, last);
    for (int i = first; i <= last; ++i)
    {
        cell[k] = i;
        if (cellBlockedUnchecked(cell[0], cell[1], cell[2]))  // cell[2] stays 0 in 2-D
            return true;
    }
    return false;
}

std::shared_ptr<ob::RealVectorStateSpace> OccupancyGrid::makeStateSpace() const
{
    if (dimension_ == 0)
        throw std::invalid_argument("OccupancyGrid::makeStateSpace: the grid is empty");
    auto space = std::make_shared<ob::RealVectorStateSpace>(dimension_);
    ob::RealVectorBounds bounds(dimension_);
    for (unsigned int k = 0; k < dimension_; ++k)
    {
        bounds.setLow(k, origin_[k]);
        bounds.setHigh(k, origin_[k] + static_cast<double>(size_[k]) * cellSize_);
    }
    space->setBounds(bounds);
    return space;
}

// ---- OMPL classes ---------------------------------------------------------------------------------------------

OccupancyGridValidityChecker::OccupancyGridValidityChecker(ob::SpaceInformation *si,
                                                           std::shared_ptr<const OccupancyGrid> grid)
  : ob::StateValidityChecker(si), grid_(std::move(grid))
{
}

OccupancyGridValidityChecker::~OccupancyGridValidityChecker() = default;

bool OccupancyGridValidityChecker::isValid(const ob::State *state) const
{
    return grid_->isPointFree(valuesOf(state));
}

OccupancyGridMotionValidator::OccupancyGridMotionValidator(ob::SpaceInformation *si,
                                                           std::shared_ptr<const OccupancyGrid> grid)
  : ob::MotionValidator(si), grid_(std::move(grid))
{
}

OccupancyGridMotionValidator::~OccupancyGridMotionValidator() = default;

bool OccupancyGridMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
{
    if (grid_->isSegmentFree(valuesOf(s1), valuesOf(s2)))
    {
        ++valid_;
        return true;
    }
    ++invalid_;
    return false;
}

bool OccupancyGridMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                               std::pair<ob::State *, double> &lastValid) const
{
    if (checkMotion(s1, s2))
        return true;
    // Bisect for the longest valid prefix: the segment to fraction lo is free, to hi is not.
    const unsigned int n = grid_->dimension();
    const double *a = valuesOf(s1);
    const double *b = valuesOf(s2);
    std::array<double, 3> p{};
    auto prefixFree = [&](double t)
    {
        for (unsigned int k = 0; k < n; ++k)
            p[k] = a[k] + t * (b[k] - a[k]);
        return grid_->isSegmentFree(a, p.data());
    };
    double lo = 0.0;
    double hi = 1.0;
    if (!prefixFree(0.0))
        hi = 0.0;
    for (int i = 0; i < 30 && hi > 0.0; ++i)
    {
        const double mid = 0.5 * (lo + hi);
        (prefixFree(mid) ? lo : hi) = mid;
    }
    if (lastValid.first != nullptr)
        si_->getStateSpace()->interpolate(s1, s2, lo, lastValid.first);
    lastValid.second = lo;
    return false;
}

void useOccupancyGrid(ob::SpaceInformation &si, const std::shared_ptr<const OccupancyGrid> &grid)
{
    if (!grid || grid->dimension() == 0)
        throw std::invalid_argument("useOccupancyGrid: no grid, or an empty one");
    const auto *space = dynamic_cast<const ob::RealVectorStateSpace *>(si.getStateSpace().get());
    if (space == nullptr || space->getDimension() != grid->dimension())
        throw std::invalid_argument("useOccupancyGrid: the space must be a RealVectorStateSpace of dimension " +
                                    std::to_string(grid->dimension()) + " (OccupancyGrid::makeStateSpace())");
    si.setStateValidityChecker(std::make_shared<OccupancyGridValidityChecker>(&si, grid));
    si.setMotionValidator(std::make_shared<OccupancyGridMotionValidator>(&si, grid));
}

ob::SpaceInformationPtr makeGridSpaceInformation(const std::shared_ptr<const OccupancyGrid> &grid)
{
    if (!grid || grid->dimension() == 0)
        throw std::invalid_argument("makeGridSpaceInformation: no grid, or an empty one");
    auto si = std::make_shared<ob::SpaceInformation>(grid->makeStateSpace());
    useOccupancyGrid(*si, grid);
    si->setup();
    return si;
}

}  // namespace pathlab::planners
