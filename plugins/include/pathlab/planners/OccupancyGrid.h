#pragma once
/// @file
/// Occupancy grids as OMPL problems (OccupancyGrid): 2-D and 3-D grids of blocked and free cells, cells to states
/// and back, a validity checker and an exact motion validator with Moving AI's corner rule.
///
/// Why a grid needs its own motion validator: OMPL's default DiscreteMotionValidator samples a motion at fixed
/// steps. On an 8-connected grid, a diagonal move between two blocked corner cells touches them only at the one
/// point where they meet, so it is caught only if a sample lands exactly there; most do not, and the planner returns
/// paths through corners that Moving AI's rules forbid, shorter than optimal. OccupancyGridMotionValidator tests
/// the segment against the cells it meets, exactly (plugins/README.md, "Grids").

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/planners/ExactMotionValidator.h"
#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/**
   A 2-D or 3-D grid of cells, each blocked or free, as the geometry an OMPL problem lives in.

   Cell (x, y, z) is the closed box origin + cellSize · [x, x+1] × [y, y+1] × [z, z+1] (2-D: no z). A point is valid
   when it lies inside the grid's box and in no blocked cell, boundary included; a straight motion is valid when it
   meets no blocked cell (touching one counts). Between cell centres this is Moving AI's rule: a move to one of the
   3^d − 1 neighbouring cells is valid exactly when every cell of the 2 × 2 (× 2) block its two cells span is free,
   so a diagonal move in the plane needs both orthogonal neighbours free (no corner cutting, not even between two
   blocked cells that meet only at a corner). Contacts closer than kContactTolerance cells count as touching, so
   rounding can never let a motion through a corner.

   States are points of a RealVectorStateSpace of the grid's dimension with bounds [origin, origin + size ·
   cellSize] (makeStateSpace()); cell centres are what AStar's lattice should be anchored at (start states from
   cellCentre()).
*/
class PATHLAB_PLANNERS_EXPORT OccupancyGrid
{
public:
    /// A cell: x the column, y the row (as in Moving AI maps), z the layer (0 in 2-D).
    struct Cell
    {
        int x{0};
        int y{0};
        int z{0};

        friend bool operator==(const Cell &a, const Cell &b)
        {
            return a.x == b.x && a.y == b.y && a.z == b.z;
        }
    };

    /// Contacts closer than this (in cells) count as touching, so that rounding never opens a corner.
    static constexpr double kContactTolerance = 1e-9;

    /// An empty grid (no cells).
    OccupancyGrid() = default;
    /// A 2-D grid of @p width × @p height cells, all free.
    OccupancyGrid(int width, int height, double cellSize = 1.0);
    /// A 3-D grid of @p width × @p height × @p depth cells, all free.
    OccupancyGrid(int width, int height, int depth, double cellSize = 1.0);

    /// 2 or 3 (0 for an empty grid).
    unsigned int dimension() const
    {
        return dimension_;
    }

    int width() const
    {
        return size_[0];
    }

    int height() const
    {
        return size_[1];
    }

    /// 1 in 2-D.
    int depth() const
    {
        return size_[2];
    }

    /// Cells per axis (x, y, z; z is 1 in 2-D).
    const std::array<int, 3> &size() const
    {
        return size_;
    }

    std::size_t cellCount() const
    {
        return blocked_.size();
    }

    double cellSize() const
    {
        return cellSize_;
    }

    /// World coordinates of the grid's lowest corner (default 0).
    const std::array<double, 3> &origin() const
    {
        return origin_;
    }

    void setOrigin(const std::array<double, 3> &origin);

    /// Whether @p c is a cell of the grid.
    bool contains(const Cell &c) const
    {
        return c.x >= 0 && c.y >= 0 && c.z >= 0 && c.x < size_[0] && c.y < size_[1] && c.z < size_[2];
    }

    /// True for blocked cells and for cells outside the grid.
    bool isBlocked(const Cell &c) const
    {
        return !contains(c) || blocked_[index(c)] != 0;
    }

    /// Blocks or frees a cell of the grid (ignored outside it).
    void setBlocked(const Cell &c, bool blocked);

    std::size_t freeCellCount() const;

    /// The cell's centre in world coordinates (@p out: dimension() values).
    void cellCentre(const Cell &c, double *out) const;
    /// The cell's centre as a state of a space from makeStateSpace().
    void cellCentre(const Cell &c, ompl::base::State *state) const;
    /// The cell containing world point @p p (dimension() values); a point on a face between cells belongs to the
    /// higher one, except on the grid's upper faces. nullopt outside the grid's box.
    std::optional<Cell> cellAt(const double *p) const;
    std::optional<Cell> cellAt(const ompl::base::State *state) const;

    /// Point @p p (world coordinates) lies in the grid's box and in no blocked cell, boundary included.
    bool isPointFree(const double *p) const;
    /// The closed segment from @p a to @p b meets no blocked cell and stays in the grid's box (both ends in it).
    bool isSegmentFree(const double *a, const double *b) const;

    /// RealVectorStateSpace of dimension() with the grid's box as bounds.
    std::shared_ptr<ompl::base::RealVectorStateSpace> makeStateSpace() const;

    /// Row-major cell index ((z · height + y) · width + x) of a cell of the grid.
    std::size_t index(const Cell &c) const
    {
        return (static_cast<std::size_t>(c.z) * static_cast<std::size_t>(size_[1]) + static_cast<std::size_t>(c.y)) *
                   static_cast<std::size_t>(size_[0]) +
               static_cast<std::size_t>(c.x);
    }

    /// The cells, row-major (index()); non-zero is blocked.
    const std::vector<std::uint8_t> &cells() const
    {
        return blocked_;
    }

private:
    OccupancyGrid(unsigned int dimension, std::array<int, 3> size, double cellSize);
    bool cellBlockedUnchecked(int x, int y, int z) const
    {
        return blocked_[(static_cast<std::size_t>(z) * static_cast<std::size_t>(size_[1]) +
                         static_cast<std::size_t>(y)) *
                            static_cast<std::size_t>(size_[0]) +
                        static_cast<std::size_t>(x)] != 0;
    }
    /// Grid coordinates (cells) of world point @p p.
    void toGrid(const double *p, double *u) const
    {
        for (unsigned int k = 0; k < dimension_; ++k)
            u[k] = (p[k] - origin_[k]) * inverseCellSize_;
    }
    bool segmentMeetsBlocked(const double *ua, const double *ub) const;
    bool lastAxisMeetsBlocked(const double *ua, const double *ub, double t0, double t1, int *cell) const;

    unsigned int dimension_{0};
    std::array<int, 3> size_{0, 0, 1};
    double cellSize_{1.0};
    double inverseCellSize_{1.0};
    std::array<double, 3> origin_{0.0, 0.0, 0.0};
    std::vector<std::uint8_t> blocked_;
};

/// Validity of a state of an OccupancyGrid's space: OccupancyGrid::isPointFree().
class PATHLAB_PLANNERS_EXPORT OccupancyGridValidityChecker : public ompl::base::StateValidityChecker
{
public:
    OccupancyGridValidityChecker(ompl::base::SpaceInformation *si, std::shared_ptr<const OccupancyGrid> grid);
    ~OccupancyGridValidityChecker() override;

    bool isValid(const ompl::base::State *state) const override;

    const OccupancyGrid &grid() const
    {
        return *grid_;
    }

private:
    std::shared_ptr<const OccupancyGrid> grid_;
};

/// Exact motion check on an OccupancyGrid: a motion is valid when its end state is valid and the closed segment
/// meets no blocked cell (OccupancyGrid::isSegmentFree()), so no corner is ever cut.
class PATHLAB_PLANNERS_EXPORT OccupancyGridMotionValidator : public ompl::base::MotionValidator,
                                                             public ExactMotionValidator
{
public:
    OccupancyGridMotionValidator(ompl::base::SpaceInformation *si, std::shared_ptr<const OccupancyGrid> grid);
    ~OccupancyGridMotionValidator() override;

    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
    /// On failure, @p lastValid gets the last valid state and its fraction along the motion (to 2^-30 of it).
    bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                     std::pair<ompl::base::State *, double> &lastValid) const override;

    const OccupancyGrid &grid() const
    {
        return *grid_;
    }

private:
    std::shared_ptr<const OccupancyGrid> grid_;
};

/// Makes @p si plan on @p grid: OccupancyGridValidityChecker and OccupancyGridMotionValidator. @p si's space must be
/// a RealVectorStateSpace of the grid's dimension (makeStateSpace()); call before si->setup().
PATHLAB_PLANNERS_EXPORT void useOccupancyGrid(ompl::base::SpaceInformation &si,
                                              const std::shared_ptr<const OccupancyGrid> &grid);

/// A set-up SpaceInformation for @p grid: makeStateSpace(), useOccupancyGrid().
PATHLAB_PLANNERS_EXPORT ompl::base::SpaceInformationPtr
makeGridSpaceInformation(const std::shared_ptr<const OccupancyGrid> &grid);

}  // namespace pathlab::planners
