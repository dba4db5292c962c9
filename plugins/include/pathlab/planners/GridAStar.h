#pragma once
/// @file
/// A* on a 2D occupancy grid without OMPL states (GridAStar): Moving AI style benchmarks and speed tests.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Moves allowed on a grid.
enum class GridConnectivity
{
    Four,   ///< Cardinal moves, cost 1 per cell.
    Eight,  ///< Cardinal and diagonal moves, diagonal cost √2 per cell.
};

/// A grid cell: x is the column, y the row (as in Moving AI maps).
struct GridCell
{
    int x{0};
    int y{0};

    friend bool operator==(const GridCell &a, const GridCell &b)
    {
        return a.x == b.x && a.y == b.y;
    }
};

/// Options of GridAStar::search().
struct GridAStarSettings
{
    GridConnectivity connectivity{GridConnectivity::Eight};
    /// When false, a diagonal move needs both cells it passes between to be free (the Moving AI rule);
    /// when true, it needs only its target cell free.
    bool cornerCutting{false};
    /// Heuristic (Manhattan for Four, octile for Eight) times this; 1 is optimal, 0 is Dijkstra, more is
    /// bounded-suboptimal weighted A*.
    double heuristicWeight{1.0};
    /// Side of one cell, so costs come out in world units.
    double cellSize{1.0};
};

/// Result of one GridAStar::search().
struct GridSearchResult
{
    bool found{false};
    double cost{0.0};            ///< Path cost in world units (cellSize per cardinal move), when found.
    std::vector<GridCell> path;  ///< Start to goal inclusive, when found.
    std::size_t expansions{0};   ///< Nodes taken off the open list and expanded.
    std::size_t generated{0};    ///< Distinct nodes created (reached at least once).
};

/**
   @par Short description
   A* on a 2D occupancy grid with 4- or 8-connectivity and an optional no-corner-cutting rule, for problems that
   are grids (benchmarks, tests), where OMPL states would only cost time. It shares its open list (4-ary heap with
   lazy deletion) and stamped node table with AStar's search.
   @par External documentation
   P. E. Hart, N. J. Nilsson and B. Raphael, A Formal Basis for the Heuristic Determination of Minimum Cost
   Paths, <em>IEEE Trans. Systems Science and Cybernetics</em> 4(2):100–107, 1968.
   DOI: [10.1109/TSSC.1968.300136](https://doi.org/10.1109/TSSC.1968.300136)<br>
   N. Sturtevant, Benchmarks for Grid-Based Pathfinding, <em>IEEE Trans. Computational Intelligence and AI in
   Games</em> 4(2):144–148, 2012. DOI: [10.1109/TCIAIG.2012.2197681](https://doi.org/10.1109/TCIAIG.2012.2197681)
*/
class PATHLAB_PLANNERS_EXPORT GridAStar
{
public:
    GridAStar();
    /// @p blocked is row-major (index y * width + x); non-zero means blocked. A size other than width * height
    /// leaves the grid empty (every search fails).
    GridAStar(int width, int height, std::vector<std::uint8_t> blocked);
    ~GridAStar();
    GridAStar(GridAStar &&) noexcept;
    GridAStar &operator=(GridAStar &&) noexcept;
    GridAStar(const GridAStar &) = delete;
    GridAStar &operator=(const GridAStar &) = delete;

    /// Replaces the grid. @p blocked is row-major, non-zero means blocked. @return false (grid unchanged) unless
    /// its size is width * height.
    bool setGrid(int width, int height, std::vector<std::uint8_t> blocked);

    void setSettings(const GridAStarSettings &settings);
    const GridAStarSettings &getSettings() const;

    int getWidth() const;
    int getHeight() const;
    /// True for blocked cells and for cells outside the grid.
    bool isBlocked(int x, int y) const;

    /// Shortest path from @p start to @p goal. Not const: it reuses its buffers between calls, so the
    /// cost of a search is proportional to the nodes it touches, not to the grid size.
    GridSearchResult search(GridCell start, GridCell goal);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pathlab::planners
