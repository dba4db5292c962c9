#pragma once
/// @file
/// A plain A* on a 2-D grid, written the way one is usually written, as the yardstick for AStar's speed and node
/// expansions (bench/bench_grid.cpp, tests/planners/test_grid_semantics.cpp): std::priority_queue (a binary heap)
/// of (f, g, cell) with lazy deletion, arrays of g, parent and closed flags filled afresh for each search,
/// 8-connected moves with Moving AI's rule (a diagonal needs both orthogonal neighbours free), the octile heuristic,
/// ties broken towards the larger g. It shares no code with PathLab's planners. Header-only.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <vector>

#include "pathlab/planners/OccupancyGrid.h"

namespace pathlab::bench
{

struct ReferenceResult
{
    bool found{false};
    double cost{0.0};
    std::size_t expansions{0};  ///< Nodes taken off the heap and expanded (the goal's pop included).
    std::vector<int> path;      ///< Cell indices y * width + x, start to goal.
};

class ReferenceAStar
{
public:
    explicit ReferenceAStar(const planners::OccupancyGrid &grid)
      : width_(grid.width()), height_(grid.height()), blocked_(grid.cells())
    {
    }

    ReferenceResult search(planners::OccupancyGrid::Cell start, planners::OccupancyGrid::Cell goal)
    {
        ReferenceResult result;
        const std::size_t cells = blocked_.size();
        g_.assign(cells, std::numeric_limits<double>::infinity());
        parent_.assign(cells, -1);
        closed_.assign(cells, 0);
        if (blockedAt(start.x, start.y) || blockedAt(goal.x, goal.y))
            return result;
        const double sqrt2 = std::sqrt(2.0);
        auto heuristic = [&](int x, int y)
        {
            const int dx = std::abs(x - goal.x);
            const int dy = std::abs(y - goal.y);
            return (dx + dy) + (sqrt2 - 2.0) * std::min(dx, dy);
        };
        std::priority_queue<Entry> open;
        const int s = start.y * width_ + start.x;
        const int t = goal.y * width_ + goal.x;
        g_[s] = 0.0;
        open.push({heuristic(start.x, start.y), 0.0, s});
        while (!open.empty())
        {
            const Entry e = open.top();
            open.pop();
            if (closed_[e.cell] != 0)
                continue;
            closed_[e.cell] = 1;
            ++result.expansions;
            if (e.cell == t)
            {
                result.found = true;
                result.cost = g_[t];
                for (int c = t; c != -1; c = parent_[c])
                    result.path.push_back(c);
                std::reverse(result.path.begin(), result.path.end());
                return result;
            }
            const int x = e.cell % width_;
            const int y = e.cell / width_;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                {
                    if (dx == 0 && dy == 0)
                        continue;
                    const int nx = x + dx;
                    const int ny = y + dy;
                    if (blockedAt(nx, ny))
                        continue;
                    const bool diagonal = dx != 0 && dy != 0;
                    if (diagonal && (blockedAt(x + dx, y) || blockedAt(x, y + dy)))
                        continue;
                    const int n = ny * width_ + nx;
                    const double ng = g_[e.cell] + (diagonal ? sqrt2 : 1.0);
                    if (ng < g_[n])
                    {
                        g_[n] = ng;
                        parent_[n] = e.cell;
                        open.push({ng + heuristic(nx, ny), ng, n});
                    }
                }
        }
        return result;
    }

private:
    struct Entry
    {
        double f;
        double g;
        int cell;

        // std::priority_queue pops the largest: the smallest f, then the largest g.
        bool operator<(const Entry &o) const
        {
            return f > o.f || (f == o.f && g < o.g);
        }
    };

    bool blockedAt(int x, int y) const
    {
        return x < 0 || y < 0 || x >= width_ || y >= height_ ||
               blocked_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x)] !=
                   0;
    }

    int width_;
    int height_;
    std::vector<std::uint8_t> blocked_;
    std::vector<double> g_;
    std::vector<int> parent_;
    std::vector<std::uint8_t> closed_;
};

}  // namespace pathlab::bench
