#pragma once
/// @file
/// Grid maps and queries generated deterministically for the grid tests and bench/bench_grid.cpp: 512² mazes and
/// random-obstacle maps in the manner of Moving AI's maze512 and random512 sets, and start-goal queries within one
/// connected region. Header-only and free of GoogleTest. The generator is splitmix64 with its own integer
/// arithmetic (no <random> distributions, whose output the standard leaves to each library), so every platform
/// builds the same maps.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "pathlab/planners/OccupancyGrid.h"

namespace pathlab::test
{

using Cell = planners::OccupancyGrid::Cell;

/// splitmix64 (Steele, Lea, Flood 2014): tiny, fast, and the same everywhere.
class SplitMix64
{
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}

    std::uint64_t next()
    {
        std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }

    /// Uniform in [0, n) (n > 0), by rejection: no modulo bias.
    std::uint64_t below(std::uint64_t n)
    {
        const std::uint64_t limit = ~std::uint64_t{0} - (~std::uint64_t{0} % n);
        for (;;)
        {
            const std::uint64_t x = next();
            if (x < limit)
                return x % n;
        }
    }

    /// True with probability @p numerator / @p denominator.
    bool chance(std::uint64_t numerator, std::uint64_t denominator)
    {
        return below(denominator) < numerator;
    }

private:
    std::uint64_t state_;
};

/// A perfect maze (one path between any two free cells) on a @p side² grid: corridors @p corridor cells wide between
/// walls one cell thick, carved by a depth-first walk with random turns from the top-left room (Moving AI's
/// maze512-1 maps have corridors 1 wide, maze512-4 4 wide).
inline planners::OccupancyGrid makeMaze(int side, int corridor, std::uint64_t seed)
{
    planners::OccupancyGrid grid(side, side);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            grid.setBlocked({x, y, 0}, true);
    const int pitch = corridor + 1;
    const int rooms = (side - 1) / pitch;  // rooms per side, each corridor² cells with a wall around
    auto carveRoom = [&](int rx, int ry)
    {
        for (int y = 0; y < corridor; ++y)
            for (int x = 0; x < corridor; ++x)
                grid.setBlocked({1 + rx * pitch + x, 1 + ry * pitch + y, 0}, false);
    };
    // The wall between room (rx, ry) and its neighbour in direction (dx, dy).
    auto carveDoor = [&](int rx, int ry, int dx, int dy)
    {
        for (int k = 0; k < corridor; ++k)
        {
            const int x = dx != 0 ? 1 + rx * pitch + (dx > 0 ? corridor : -1) : 1 + rx * pitch + k;
            const int y = dy != 0 ? 1 + ry * pitch + (dy > 0 ? corridor : -1) : 1 + ry * pitch + k;
            grid.setBlocked({x, y, 0}, false);
        }
    };
    SplitMix64 rng(seed);
    std::vector<std::uint8_t> seen(static_cast<std::size_t>(rooms) * static_cast<std::size_t>(rooms), 0);
    std::vector<std::pair<int, int>> stack{{0, 0}};
    seen[0] = 1;
    carveRoom(0, 0);
    const int dirs[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    while (!stack.empty())
    {
        const auto [rx, ry] = stack.back();
        int options[4];
        int count = 0;
        for (int d = 0; d < 4; ++d)
        {
            const int nx = rx + dirs[d][0];
            const int ny = ry + dirs[d][1];
            if (nx >= 0 && ny >= 0 && nx < rooms && ny < rooms &&
                seen[static_cast<std::size_t>(ny) * static_cast<std::size_t>(rooms) + static_cast<std::size_t>(nx)] ==
                    0)
                options[count++] = d;
        }
        if (count == 0)
        {
            stack.pop_back();
            continue;
        }
        const int d = options[rng.below(static_cast<std::uint64_t>(count))];
        const int nx = rx + dirs[d][0];
        const int ny = ry + dirs[d][1];
        carveDoor(rx, ry, dirs[d][0], dirs[d][1]);
        carveRoom(nx, ny);
        seen[static_cast<std::size_t>(ny) * static_cast<std::size_t>(rooms) + static_cast<std::size_t>(nx)] = 1;
        stack.emplace_back(nx, ny);
    }
    return grid;
}

/// A @p side² grid whose cells are blocked independently with probability @p percent / 100 (Moving AI's
/// random512-10 ... -40 maps).
inline planners::OccupancyGrid makeRandomMap(int side, int percent, std::uint64_t seed)
{
    planners::OccupancyGrid grid(side, side);
    SplitMix64 rng(seed);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x)
            grid.setBlocked({x, y, 0}, rng.chance(static_cast<std::uint64_t>(percent), 100));
    return grid;
}

/// The connected regions of a 2-D grid under Moving AI moves (8-connected, a diagonal needs both orthogonal cells
/// free): a region number per cell (-1 for blocked cells) and each region's cells in breadth-first order.
struct Regions
{
    std::vector<int> label;
    std::vector<std::vector<Cell>> cells;
};

inline Regions regionsOf(const planners::OccupancyGrid &grid)
{
    Regions r;
    r.label.assign(grid.cellCount(), -1);
    std::vector<Cell> queue;
    for (int y = 0; y < grid.height(); ++y)
        for (int x = 0; x < grid.width(); ++x)
        {
            const Cell seed{x, y, 0};
            if (grid.isBlocked(seed) || r.label[grid.index(seed)] != -1)
                continue;
            const int region = static_cast<int>(r.cells.size());
            r.cells.emplace_back();
            queue.assign(1, seed);
            r.label[grid.index(seed)] = region;
            for (std::size_t head = 0; head < queue.size(); ++head)
            {
                const Cell c = queue[head];
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                    {
                        const Cell n{c.x + dx, c.y + dy, 0};
                        if ((dx == 0 && dy == 0) || grid.isBlocked(n) || r.label[grid.index(n)] != -1)
                            continue;
                        if (dx != 0 && dy != 0 &&
                            (grid.isBlocked({c.x + dx, c.y, 0}) || grid.isBlocked({c.x, c.y + dy, 0})))
                            continue;
                        r.label[grid.index(n)] = region;
                        queue.push_back(n);
                    }
            }
            r.cells.back() = queue;
        }
    return r;
}

struct GridQuery
{
    Cell start;
    Cell goal;
};

/// @p count queries with a path each: a random free start whose region holds at least a tenth of the free cells
/// (so queries are long), and a random goal in that region other than the start.
inline std::vector<GridQuery> makeQueries(const planners::OccupancyGrid &grid, int count, std::uint64_t seed)
{
    SplitMix64 rng(seed);
    const Regions regions = regionsOf(grid);
    std::vector<GridQuery> out;
    const std::size_t minimumRegion = grid.freeCellCount() / 10 + 2;
    while (static_cast<int>(out.size()) < count)
    {
        const Cell start{static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.width()))),
                         static_cast<int>(rng.below(static_cast<std::uint64_t>(grid.height()))), 0};
        if (grid.isBlocked(start))
            continue;
        const std::vector<Cell> &region = regions.cells[static_cast<std::size_t>(regions.label[grid.index(start)])];
        if (region.size() < minimumRegion)
            continue;
        Cell goal = start;
        while (goal == start)
            goal = region[rng.below(region.size())];
        out.push_back({start, goal});
    }
    return out;
}

/// A named map with its queries.
struct GeneratedMap
{
    std::string name;
    planners::OccupancyGrid grid;
    std::vector<GridQuery> queries;
};

/// The generated maps of the grid tests and benchmark: maze512-1 and maze512-4 (corridors 1 and 4 wide) and
/// random512-25, @p queries queries each.
inline std::vector<GeneratedMap> generatedMaps(int queries)
{
    std::vector<GeneratedMap> maps;
    maps.push_back({"maze512-1", makeMaze(512, 1, 1), {}});
    maps.push_back({"maze512-4", makeMaze(512, 4, 4), {}});
    maps.push_back({"random512-25", makeRandomMap(512, 25, 25), {}});
    for (std::size_t i = 0; i < maps.size(); ++i)
        maps[i].queries = makeQueries(maps[i].grid, queries, 100 + i);
    return maps;
}

}  // namespace pathlab::test
