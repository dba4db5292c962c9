#include "pathlab/planners/GridAStar.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>

#include "search/NodeIndex.h"
#include "search/OpenList.h"

namespace pathlab::planners
{

using search::kNoNode;

namespace
{

constexpr double kSqrt2 = 1.41421356237309504880;
// The eight moves: bit k of a move mask is move k (the four cardinal moves first).
constexpr int kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};

}  // namespace

struct GridAStar::Impl
{
    // g as move counts (exact octile arithmetic, see search()).
    struct Record
    {
        std::uint32_t straight;
        std::uint32_t diagonal;
        std::uint32_t parent;  // padded cell index
    };

    int width{0};
    int height{0};
    int paddedWidth{2};
    // One blocked border around the grid, so neighbour loops need no bounds checks.
    std::vector<std::uint8_t> blocked{1, 1, 1, 1};
    GridAStarSettings settings;

    search::OpenList open;
    search::StampedTable<Record> nodes;  // indexed by padded cell: open/closed set and records in one
    std::vector<std::uint32_t> sameF;    // successors with the current f, expanded before the heap's best

    // Per padded cell, bit k set when move k is allowed from it (target free, and for diagonals without corner
    // cutting both side cells free). Built lazily for the connectivity rule in use: the search then loops over
    // set bits instead of testing obstacles with unpredictable branches.
    std::vector<std::uint8_t> moveMasks;
    int maskRule{-1};

    std::uint32_t cellOf(int x, int y) const
    {
        return static_cast<std::uint32_t>((y + 1) * paddedWidth + (x + 1));
    }

    /// A move (bit k of a move mask is move k): padded-index delta, whether diagonal, dx, dy.
    struct Move
    {
        int delta;
        std::uint32_t diagonal;
        int dx;
        int dy;
    };

    void moveTable(Move (&moves)[8]) const
    {
        for (int k = 0; k < 8; ++k)
        {
            const int dx = kDirs[k][0];
            const int dy = kDirs[k][1];
            moves[k] = {moveDelta(k), (dx != 0 && dy != 0) ? 1U : 0U, dx, dy};
        }
    }

    /// The cells from the start to padded cell @p cell along the parents.
    void tracePath(std::uint32_t cell, std::vector<GridCell> &path) const
    {
        const auto pw = static_cast<std::uint32_t>(paddedWidth);
        for (std::uint32_t c = cell; c != kNoNode; c = nodes[c].parent)
            path.push_back({static_cast<int>(c % pw) - 1, static_cast<int>(c / pw) - 1});
        std::reverse(path.begin(), path.end());
    }

    /// Padded-index delta of move k.
    int moveDelta(int k) const
    {
        return kDirs[k][1] * paddedWidth + kDirs[k][0];
    }

    /// moveMasks for the rule of @p s (kept while the grid and the rule stay the same).
    void buildMoveMasks(const GridAStarSettings &s)
    {
        const bool eight = s.connectivity == GridConnectivity::Eight;
        const int rule = eight ? (s.cornerCutting ? 2 : 1) : 0;
        if (maskRule == rule)
            return;
        const int pw = paddedWidth;
        moveMasks.assign(blocked.size(), 0);
        const int ph = static_cast<int>(blocked.size()) / pw;
        for (int y = 1; y + 1 < ph; ++y)
            for (int x = 1; x + 1 < pw; ++x)
            {
                const int cell = y * pw + x;
                unsigned mask = 0;
                for (int k = 0; k < (eight ? 8 : 4); ++k)
                {
                    const int dx = kDirs[k][0];
                    const int dy = kDirs[k][1];
                    unsigned ok = blocked[cell + moveDelta(k)] == 0 ? 1U : 0U;
                    if (dx != 0 && dy != 0 && !s.cornerCutting)
                        ok &= (blocked[cell + dx] | blocked[cell + dy * pw]) == 0 ? 1U : 0U;
                    mask |= ok << k;
                }
                moveMasks[cell] = static_cast<std::uint8_t>(mask);
            }
        maskRule = rule;
    }
};

GridAStar::GridAStar() : impl_(std::make_unique<Impl>()) {}

GridAStar::GridAStar(int width, int height, std::vector<std::uint8_t> blocked) : GridAStar()
{
    setGrid(width, height, std::move(blocked));
}

GridAStar::~GridAStar() = default;
GridAStar::GridAStar(GridAStar &&) noexcept = default;
GridAStar &GridAStar::operator=(GridAStar &&) noexcept = default;

bool GridAStar::setGrid(int width, int height, std::vector<std::uint8_t> blocked)
{
    if (width < 0 || height < 0 || blocked.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
        return false;
    Impl &m = *impl_;
    m.width = width;
    m.height = height;
    m.paddedWidth = width + 2;
    m.blocked.assign(static_cast<std::size_t>(width + 2) * static_cast<std::size_t>(height + 2), 1);
    m.maskRule = -1;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            m.blocked[m.cellOf(x, y)] = blocked[static_cast<std::size_t>(y) * width + x] != 0 ? 1 : 0;
    return true;
}

void GridAStar::setSettings(const GridAStarSettings &settings)
{
    impl_->settings = settings;
}

const GridAStarSettings &GridAStar::getSettings() const
{
    return impl_->settings;
}

int GridAStar::getWidth() const
{
    return impl_->width;
}

int GridAStar::getHeight() const
{
    return impl_->height;
}

bool GridAStar::isBlocked(int x, int y) const
{
    if (x < 0 || y < 0 || x >= impl_->width || y >= impl_->height)
        return true;
    return impl_->blocked[impl_->cellOf(x, y)] != 0;
}

GridSearchResult GridAStar::search(GridCell start, GridCell goal)
{
    Impl &m = *impl_;
    GridSearchResult result;
    if (isBlocked(start.x, start.y) || isBlocked(goal.x, goal.y))
        return result;

    const GridAStarSettings &s = m.settings;
    const bool eight = s.connectivity == GridConnectivity::Eight;
    const int pw = m.paddedWidth;
    const double w = s.heuristicWeight;

    Impl::Move moves[8];
    m.moveTable(moves);
    m.buildMoveMasks(s);
    const std::uint8_t *masks = m.moveMasks.data();

    // Exact octile arithmetic: g is a count of straight and diagonal moves, the heuristic likewise (octile:
    // |dx − dy| straight + min(dx, dy) diagonal; Manhattan: dx + dy straight), and f = a + b·√2 is computed
    // from the integer totals a, b. Equal f values are then bit-identical doubles (√2 is irrational, so equal
    // values mean equal totals), and distinct ones are at least ~1e-4 apart at these sizes, so rounding can
    // never reorder them. Costs are scaled by cellSize only in the result.
    const int gx = goal.x + 1;
    const int gy = goal.y + 1;
    auto fOf = [&](std::uint32_t gs, std::uint32_t gd, int x, int y)
    {
        const int dx = std::abs(x - gx);
        const int dy = std::abs(y - gy);
        const double hs = eight ? std::abs(dx - dy) : dx + dy;
        const double hd = eight ? std::min(dx, dy) : 0;
        return (static_cast<double>(gs) + w * hs) + (static_cast<double>(gd) + w * hd) * kSqrt2;
    };
    auto gOf = [&](const Impl::Record &r)
    {
        return static_cast<double>(r.straight) + static_cast<double>(r.diagonal) * kSqrt2;
    };

    m.nodes.reset(m.blocked.size());
    m.open.clear();
    m.sameF.clear();

    const std::uint32_t startCell = m.cellOf(start.x, start.y);
    const std::uint32_t goalCell = m.cellOf(goal.x, goal.y);
    m.nodes.insert(startCell) = {0, 0, kNoNode};
    m.open.push(fOf(0, 0, start.x + 1, start.y + 1), 0.0, startCell);

    std::size_t expansions = 0;
    std::size_t generated = 1;
    for (;;)
    {
        // Successors whose f equals the node being expanded wait on a stack, not in the heap: they are as good
        // as the heap's best (f only grows along a search with a consistent heuristic), so expanding them
        // first is still A*, the most recent first (deepest, like the heap's tie-break). Most successors in
        // open areas qualify, and they skip the heap entirely.
        std::uint32_t cell = 0;
        if (!m.sameF.empty())
        {
            cell = m.sameF.back();
            m.sameF.pop_back();
        }
        else if (!m.open.empty())
            cell = m.open.pop().node();
        else
            break;
        if (m.nodes.isClosed(cell))
            continue;  // stale entry (lazy deletion): g only decreases, so the node's best entry came first
        m.nodes.close(cell);
        ++expansions;
        const Impl::Record r = m.nodes[cell];
        if (cell == goalCell)
        {
            result.found = true;
            result.cost = s.cellSize * gOf(r);
            m.tracePath(cell, result.path);
            break;
        }
        const int x = static_cast<int>(cell % pw);
        const int y = static_cast<int>(cell / pw);
        const double f = fOf(r.straight, r.diagonal, x, y);
        for (unsigned mask = masks[cell]; mask != 0; mask &= mask - 1)
        {
            const Impl::Move &mv = moves[std::countr_zero(mask)];
            const std::uint32_t next = cell + mv.delta;
            const Impl::Record candidate{r.straight + 1 - mv.diagonal, r.diagonal + mv.diagonal, cell};
            const double ng = gOf(candidate);
            if (!m.nodes.contains(next))
            {
                m.nodes.insert(next) = candidate;
                ++generated;
            }
            else
            {
                Impl::Record &n = m.nodes[next];
                if (m.nodes.isClosed(next) || ng >= gOf(n))
                    continue;
                n = candidate;
            }
            const double nf = fOf(candidate.straight, candidate.diagonal, x + mv.dx, y + mv.dy);
            if (nf == f)
                m.sameF.push_back(next);
            else
                m.open.push(nf, ng, next);
        }
    }
    result.expansions = expansions;
    result.generated = generated;
    return result;
}

}  // namespace pathlab::planners
