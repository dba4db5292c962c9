#include "pathlab/planners/AStar.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <exception>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "LatticeSearch.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pathlab::planners
{

using search::kNoNode;

namespace
{

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTwoPi = 2.0 * M_PI;

// Slack when turning coordinates into lattice indices, so a value that is a whole number of steps away from the
// anchor up to rounding (e.g. a bound 100 with step 1) is treated as exactly on the lattice.
constexpr double kIndexSlack = 1e-9;

// Path tightening: at most this many sweeps over the path, this many bisection steps per vertex move (2^-14 of
// the move), and stop when a sweep shortens the path by less than kTightenStop of its length (1e-5: 0.001 on
// the paper's 100-unit cases; with a discrete validator later sweeps gain ~1e-6 each, at 700 checks apiece).
constexpr unsigned kTightenRounds = 32;
constexpr unsigned kTightenBisections = 14;
// Tightening may spend at most this many times the search's own checking work (counted in the space's
// resolution steps), and at least kTightenFloorSteps. On the 5250 one pass of it cost five times the search
// (50 k checks, 130 ms, for a path 1.7 % shorter); on the planar cases it stays well within the budget. A
// count, not a clock, so the result stays the same for a given problem.
constexpr double kTightenBudget = 1.0;
constexpr std::size_t kTightenFloorSteps = 4096;
constexpr double kTightenStop = 1e-5;
// A tightening move backs off checkMotion()'s boundary by kTightenBackoff, then 3, 9, ... times that many margins
// (dense check spacings) until the dense check passes there and one margin further, at most kTightenBackoffs times
// (the last: 162 margins, 16 of the validator's steps).
constexpr double kTightenBackoff = 2.0;
constexpr unsigned kTightenBackoffs = 5;

// clear() keeps the node buffers of searches up to this size, and this many spare states, for the next solve.
constexpr std::size_t kKeptNodes = std::size_t{1} << 16;
constexpr std::size_t kSpareStates = std::size_t{1} << 14;

// neighbors "auto": the full set (3^d - 1) up to this many dimensions, the axis set (2d) above. On the Lab-Volt
// 5250's paper scenes (5 joints, lazy edges) the full set expanded 2-5 times fewer nodes than the axis set and
// solved faster on 5 of 6; beyond 5 dimensions it grows to 728, 2186, ... validity checks per expansion.
constexpr std::size_t kFullNeighborsUpTo = 5;

// Relative slack under which an any-angle shortcut counts as no longer than the lattice edge it replaces.
constexpr double kTieTolerance = 1e-12;

// Key spaces up to this size use a dense key -> id table (8 MB: id and stamp per key); larger ones a hash map.
constexpr std::uint64_t kDenseKeyLimit = std::uint64_t{1} << 20;

// Keys must fit 63 bits; beyond that the lattice is too fine for this planner.
constexpr std::uint64_t kMaxKeySpace = std::uint64_t{1} << 62;

// Poll the termination condition every this many expansions (cheap; an expansion costs at least 2d validity
// checks), and every this many neighbours inside an expansion (3^d - 1 of them in high dimensions).
constexpr unsigned kPtcExpansionMask = 7;
constexpr unsigned kPtcNeighbourMask = 63;

double wrapAngle(double a)
{
    // SO2 values live in [-pi, pi).
    a = std::fmod(a + M_PI, kTwoPi);
    if (a < 0.0)
        a += kTwoPi;
    return a - M_PI;
}

std::string formatDouble(double v)
{
    // OMPL deduces parameter types from range strings: doubles need a decimal point.
    std::ostringstream out;
    out << std::showpoint << std::setprecision(6) << v;
    return out.str();
}

}  // namespace

// =========================================================================================================
// GridAStar
// =========================================================================================================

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
    constexpr double kSqrt2 = 1.41421356237309504880;

    // Move table (bit k of a move mask is moves[k]): padded-index delta, whether diagonal, dx, dy.
    struct Move
    {
        int delta;
        std::uint32_t diagonal;
        int dx;
        int dy;
    };
    static constexpr int kDirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    Move moves[8];
    for (int k = 0; k < 8; ++k)
    {
        const int dx = kDirs[k][0];
        const int dy = kDirs[k][1];
        moves[k] = {dy * pw + dx, (dx != 0 && dy != 0) ? 1U : 0U, dx, dy};
    }
    const int rule = eight ? (s.cornerCutting ? 2 : 1) : 0;
    if (m.maskRule != rule)
    {
        m.moveMasks.assign(m.blocked.size(), 0);
        const int ph = static_cast<int>(m.blocked.size()) / pw;
        for (int y = 1; y + 1 < ph; ++y)
            for (int x = 1; x + 1 < pw; ++x)
            {
                const int cell = y * pw + x;
                unsigned mask = 0;
                for (int k = 0; k < (eight ? 8 : 4); ++k)
                {
                    const int dx = kDirs[k][0];
                    const int dy = kDirs[k][1];
                    unsigned ok = m.blocked[cell + moves[k].delta] == 0 ? 1U : 0U;
                    if (dx != 0 && dy != 0 && !s.cornerCutting)
                        ok &= (m.blocked[cell + dx] | m.blocked[cell + dy * pw]) == 0 ? 1U : 0U;
                    mask |= ok << k;
                }
                m.moveMasks[cell] = static_cast<std::uint8_t>(mask);
            }
        m.maskRule = rule;
    }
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
            for (std::uint32_t c = cell; c != kNoNode; c = m.nodes[c].parent)
                result.path.push_back({static_cast<int>(c % pw) - 1, static_cast<int>(c / pw) - 1});
            std::reverse(result.path.begin(), result.path.end());
            break;
        }
        const int x = static_cast<int>(cell % pw);
        const int y = static_cast<int>(cell / pw);
        const double f = fOf(r.straight, r.diagonal, x, y);
        for (unsigned mask = masks[cell]; mask != 0; mask &= mask - 1)
        {
            const Move &mv = moves[std::countr_zero(mask)];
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

// =========================================================================================================
// AStar
// =========================================================================================================

struct AStar::Impl
{
    enum class Kind : std::uint8_t
    {
        Lattice,
        Start,  // a start state off the lattice, joined to its cell's corners
        Goal,   // a goal state, joined from its cell's corners
    };

    struct Node
    {
        ob::State *state{nullptr};  // nullptr: invalid lattice node (kept to remember the check)
        // Lazy edges leave a new lattice node unchecked: the motion check from its parent when it is expanded
        // checks it too (a motion includes its end state), so a node that is never expanded costs no check.
        bool unchecked{false};
        std::uint64_t key{0};
        double g{kInf};
        double h{0.0};
        double goalDistance{kInf};
        std::uint32_t parent{kNoNode};
        // Theta* shortcut: the node whose expansion made `parent` (its own parent) this node's parent, so the
        // shortcut parent -> node stands for parent -> via -> node (via -> node a lattice edge or a join).
        std::uint32_t via{kNoNode};
        Kind kind{Kind::Lattice};
        bool closed{false};
        bool verified{true};  // the motion from the parent has passed the search's motion check
        bool goal{false};     // satisfies the goal
    };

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

    explicit Impl(AStar &owner) : planner(owner) {}

    AStar &planner;

    // Lattice.
    std::vector<Dimension> dims;
    bool realVectorOnly{false};
    std::string spaceError;
    std::uint64_t keySpace{0};
    std::vector<std::int8_t> offsets;  // neighbour offsets, dims.size() per neighbour
    std::size_t offsetCount{0};

    // Search.
    std::vector<Node> nodes;
    search::NodeIndex index;
    search::OpenList open;
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> goalCorners;   // corner key -> goal nodes
    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> startCorners;  // corner key -> start nodes
    std::unordered_map<std::uint32_t, std::vector<std::uint64_t>> cornersOf;     // start/goal node -> keys
    ob::State *scratch{nullptr};
    std::vector<ob::State *> spareStates;  // node states for reuse by later searches (from `arena` if it has any)
    search::StateArena arena;              // node states of a plain RealVectorStateSpace
    mutable std::size_t searchSteps = 0;   // the search's motion-checking work, for tighten()'s budget
    std::vector<std::int64_t> idx;
    std::vector<std::int64_t> nidx;

    // Goal.
    const ob::Goal *goal{nullptr};
    const ob::GoalRegion *goalRegion{nullptr};
    double weight{1.0};
    bool anyAngle{true};
    bool lazy{false};
    // Dense checks (check_substeps): of the returned path always; of every search edge once a lattice edge of a
    // found path has failed it (the second search).
    search::DenseMotionCheck dense;
    bool denseEdges{false};

    AStarOutcome outcome{AStarOutcome::None};
    std::size_t expansions{0};
    std::uint32_t solutionNode{kNoNode};

    ~Impl()
    {
        release(false);
    }

    const ob::SpaceInformationPtr &si() const
    {
        return planner.si_;
    }

    // ---- state space --------------------------------------------------------------------------------

    static bool collect(const ob::StateSpace *space, std::vector<Dimension> &out, std::string &error)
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
            Dimension d;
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
                Dimension d;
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

    /// Flattens the space into dimensions and sets their steps from the settings. False with @p error set
    /// when the space or the settings cannot make a lattice. Const (and so safe from const getters): it only
    /// writes its arguments.
    bool analyseSpace(std::vector<Dimension> &out, bool &rvOnly, std::string &error) const
    {
        out.clear();
        error.clear();
        const ob::StateSpacePtr &space = si()->getStateSpace();
        if (!collect(space.get(), out, error))
            return false;
        rvOnly = dynamic_cast<const ob::RealVectorStateSpace *>(space.get()) != nullptr;
        if (out.empty())
        {
            error = "the state space has no dimensions";
            return false;
        }
        if (!rvOnly && space->getValueLocations().size() != out.size())
        {
            error = "the state space's values do not match its RealVector and SO2 components";
            return false;
        }
        const AStarSettings &s = planner.settings_;
        if (!s.resolutions.empty() && s.resolutions.size() != out.size())
        {
            error = "resolutions has " + std::to_string(s.resolutions.size()) + " values for a space of " +
                    std::to_string(out.size()) + " dimensions";
            return false;
        }
        // A host that checks motions more finely than OMPL's default (PathLab: 0.25 % for point robots) wants
        // finer motion checks, not a lattice with 16 times the nodes.
        const double fraction = std::max(si()->getStateValidityCheckingResolution(), AStar::kDefaultLatticeFraction);
        std::vector<double> steps(out.size());
        for (std::size_t i = 0; i < out.size(); ++i)
        {
            const Dimension &d = out[i];
            const double extent = d.so2 ? kTwoPi : d.high - d.low;
            double step = !s.resolutions.empty() ? s.resolutions[i] : s.resolution;
            if (step <= 0.0)
                step = extent > 0.0 ? extent * fraction : 1.0;
            if (!std::isfinite(step) || step <= 0.0)
            {
                error = "lattice resolution must be positive and finite";
                return false;
            }
            steps[i] = step;
        }
        if (s.resolutions.empty() && s.resolution <= 0.0)
            boundLatticeSize(out, steps);
        for (std::size_t i = 0; i < out.size(); ++i)
        {
            Dimension &d = out[i];
            const double step = steps[i];
            if (d.so2)
            {
                // A whole number of steps per turn, so the lattice wraps onto itself at ±π.
                d.count = std::max<std::int64_t>(1, std::llround(kTwoPi / step));
                d.step = kTwoPi / static_cast<double>(d.count);
            }
            else
                d.step = step;
        }
        return true;
    }

    bool analyseSpace()
    {
        return analyseSpace(dims, realVectorOnly, spaceError);
    }

    /// Lattice nodes with these steps (before SO2 rounding): ⌊extent / step⌋ + 1 per real dimension, 2π / step
    /// per SO2.
    static double latticeNodes(const std::vector<Dimension> &dims, const std::vector<double> &steps, double floor)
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
    static void boundLatticeSize(const std::vector<Dimension> &dims, std::vector<double> &steps)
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

    AStarNeighbors effectiveNeighbors(std::size_t dimensions) const
    {
        const AStarNeighbors n = planner.settings_.neighbors;
        if (n != AStarNeighbors::Auto)
            return n;
        return dimensions <= kFullNeighborsUpTo ? AStarNeighbors::Full : AStarNeighbors::Axis;
    }

    /// Places the lattice so that @p anchor is a node; computes counts, strides, the key space and offsets.
    bool anchorLattice(const ob::State *anchor)
    {
        long double space = 1.0L;
        std::uint64_t stride = 1;
        for (std::size_t i = 0; i < dims.size(); ++i)
        {
            Dimension &d = dims[i];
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
                spaceError = "the lattice has more than 2^62 nodes; use a coarser resolution";
                return false;
            }
            stride *= static_cast<std::uint64_t>(d.count);
        }
        keySpace = stride;
        buildOffsets();
        return true;
    }

    void buildOffsets()
    {
        const std::size_t n = dims.size();
        offsets.clear();
        offsetCount = 0;
        if (effectiveNeighbors(n) == AStarNeighbors::Axis)
        {
            for (std::size_t i = 0; i < n; ++i)
                for (const int sign : {1, -1})
                {
                    for (std::size_t j = 0; j < n; ++j)
                        offsets.push_back(static_cast<std::int8_t>(j == i ? sign : 0));
                    ++offsetCount;
                }
            return;
        }
        std::vector<std::int8_t> o(n, -1);
        for (;;)
        {
            if (std::any_of(o.begin(), o.end(), [](std::int8_t v) { return v != 0; }))
            {
                offsets.insert(offsets.end(), o.begin(), o.end());
                ++offsetCount;
            }
            std::size_t i = 0;
            while (i < n && o[i] == 1)
                o[i++] = -1;
            if (i == n)
                break;
            ++o[i];
        }
    }

    double value(const ob::State *s, std::size_t i) const
    {
        if (realVectorOnly)
            return s->as<ob::RealVectorStateSpace::StateType>()->values[i];
        return *si()->getStateSpace()->getValueAddressAtIndex(s, static_cast<unsigned>(i));
    }

    void setValue(ob::State *s, std::size_t i, double v) const
    {
        if (realVectorOnly)
            s->as<ob::RealVectorStateSpace::StateType>()->values[i] = v;
        else
            *si()->getStateSpace()->getValueAddressAtIndex(s, static_cast<unsigned>(i)) = v;
    }

    double coordinate(std::size_t i, std::int64_t k) const
    {
        const Dimension &d = dims[i];
        if (d.so2)
            return wrapAngle(d.anchor + static_cast<double>(k) * d.step);
        // Computed from the anchor, so the anchor node is exactly the start state.
        return std::clamp(d.anchor + static_cast<double>(k - d.anchorIndex) * d.step, d.low, d.high);
    }

    std::uint64_t keyOf(const std::vector<std::int64_t> &k) const
    {
        std::uint64_t key = 0;
        for (std::size_t i = 0; i < dims.size(); ++i)
            key += static_cast<std::uint64_t>(k[i]) * dims[i].stride;
        return key;
    }

    void decode(std::uint64_t key, std::vector<std::int64_t> &k) const
    {
        for (std::size_t i = 0; i < dims.size(); ++i)
            k[i] = static_cast<std::int64_t>((key / dims[i].stride) % static_cast<std::uint64_t>(dims[i].count));
    }

    /// Keys of the corners of the lattice cell containing @p s (up to 2^d, without repeats).
    std::vector<std::uint64_t> cornersOfState(const ob::State *s) const
    {
        std::vector<std::vector<std::int64_t>> choices(dims.size());
        for (std::size_t i = 0; i < dims.size(); ++i)
        {
            const Dimension &d = dims[i];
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
        for (std::size_t i = 0; i < dims.size(); ++i)
        {
            std::vector<std::uint64_t> next;
            for (const std::uint64_t base : keys)
                for (const std::int64_t k : choices[i])
                    next.push_back(base + static_cast<std::uint64_t>(k) * dims[i].stride);
            keys.swap(next);
        }
        return keys;
    }

    // ---- nodes --------------------------------------------------------------------------------------

    /// Frees the search. @p keepSmall keeps buffers and up to kSpareStates states for the next solve (clear()
    /// between queries is the common pattern, and re-allocating costs a quarter of a small solve); the
    /// destructor passes false.
    void release(bool keepSmall)
    {
        resetSearch();
        const bool keep = keepSmall && nodes.capacity() <= kKeptNodes;
        if (!keep)
        {
            nodes = {};
            open = {};
            index.release();
        }
        if (!arena.empty())
        {
            // Arena states are freed together, so all of them go when any must.
            if (!keep || spareStates.size() > kSpareStates)
            {
                spareStates.clear();
                arena.release();
            }
        }
        else
            while (spareStates.size() > (keep ? kSpareStates : 0))
            {
                si()->freeState(spareStates.back());
                spareStates.pop_back();
            }
        if (!keep && scratch != nullptr)
        {
            si()->freeState(scratch);
            scratch = nullptr;
        }
        if (!keep)
            dense.release();
    }

    void resetSearch()
    {
        for (Node &n : nodes)
            if (n.state != nullptr)
                spareStates.push_back(n.state);
        nodes.clear();
        open.clear();
        goalCorners.clear();
        startCorners.clear();
        cornersOf.clear();
        solutionNode = kNoNode;
        searchSteps = 0;
    }

    /// A state for a node: recycled from earlier searches when possible.
    ob::State *copyOf(const ob::State *source)
    {
        ob::State *s = nullptr;
        if (spareStates.empty())
        {
            s = arena.allocate(*si()->getStateSpace());
            if (s == nullptr)
                s = si()->allocState();
        }
        else
        {
            s = spareStates.back();
            spareStates.pop_back();
        }
        si()->copyState(s, source);
        return s;
    }

    /// Goal test and heuristic for a new valid node.
    void evaluate(Node &n) const
    {
        double d = kInf;
        n.goal = goal->isSatisfied(n.state, &d);
        n.goalDistance = d;
        n.h = goalRegion != nullptr ? weight * std::max(0.0, d - goalRegion->getThreshold()) : 0.0;
        if (!std::isfinite(n.h))
            n.h = 0.0;
    }

    std::uint32_t addNode(Node n)
    {
        nodes.push_back(n);
        return static_cast<std::uint32_t>(nodes.size() - 1);
    }

    /// Id of the lattice node with @p key (indices @p k), created and validity-checked on first use.
    std::uint32_t latticeNode(std::uint64_t key, const std::vector<std::int64_t> &k)
    {
        std::uint32_t id = index.find(key);
        if (id != kNoNode)
            return id;
        for (std::size_t i = 0; i < dims.size(); ++i)
            setValue(scratch, i, coordinate(i, k[i]));
        Node n;
        n.key = key;
        if (lazy)
        {
            n.state = copyOf(scratch);
            n.unchecked = true;
            evaluate(n);
        }
        else if (si()->isValid(scratch))
        {
            n.state = copyOf(scratch);
            evaluate(n);
        }
        id = addNode(n);
        index.insert(key, id);
        return id;
    }

    std::uint32_t latticeNode(std::uint64_t key)
    {
        decode(key, nidx);
        return latticeNode(key, nidx);
    }

    // ---- search -------------------------------------------------------------------------------------

    void push(std::uint32_t id)
    {
        const Node &n = nodes[id];
        open.push(n.g + n.h, n.g, id);
    }

    /// The search's motion check: checkMotion(), and in the dense search the check_substeps samples too.
    bool motionValid(const ob::State *a, const ob::State *b) const
    {
        searchSteps += motionSteps(a, b, denseEdges);
        return dense.motion(a, b, denseEdges);
    }

    /// The checking work of a motion, in the space's resolution steps (times check_substeps when dense).
    std::size_t motionSteps(const ob::State *a, const ob::State *b, bool denseToo) const
    {
        const std::size_t steps = std::max(1U, si()->getStateSpace()->validSegmentCount(a, b));
        return denseToo ? steps * std::max(1U, dense.substeps()) : steps;
    }

    /// Tries to improve @p to through @p from (and, any-angle, through from's parent).
    void relax(std::uint32_t from, std::uint32_t to)
    {
        const Node &s = nodes[from];
        const Node &n = nodes[to];
        if (n.closed || n.state == nullptr)
            return;
        double best = s.g + si()->distance(s.state, n.state);
        std::uint32_t parent = from;
        bool shortcut = false;
        if (anyAngle && s.parent != kNoNode)
        {
            const Node &p = nodes[s.parent];
            const double g2 = p.g + si()->distance(p.state, n.state);
            // Prefer the straighter path on ties, as Theta* does; collinear nodes tie only up to rounding, so
            // allow a few ulps or the path keeps needless vertices along straight lines.
            if (g2 <= best * (1.0 + kTieTolerance))
            {
                best = g2;
                parent = s.parent;
                shortcut = true;
            }
        }
        if (best >= n.g)
            return;
        // Eager mode: `to` must be reachable from `from` itself before any parent is assigned (lazy Theta*'s
        // "visible neighbour"), which also guarantees that a failed shortcut can be repaired through `from`.
        if (!lazy && !motionValid(s.state, n.state))
            return;
        Node &m = nodes[to];
        m.g = best;
        m.parent = parent;
        m.via = shortcut ? from : kNoNode;
        m.verified = !lazy && !shortcut;
        push(to);
    }

    /// Closed predecessors of @p id: the nodes whose expansion may have relaxed it.
    void closedPredecessors(std::uint32_t id, std::vector<std::uint32_t> &out)
    {
        out.clear();
        const Node &n = nodes[id];
        if (n.kind == Kind::Goal)
        {
            for (const std::uint64_t key : cornersOf[id])
            {
                const std::uint32_t c = index.find(key);
                if (c != kNoNode && nodes[c].closed && nodes[c].state != nullptr)
                    out.push_back(c);
            }
            return;
        }
        if (n.kind != Kind::Lattice)
            return;
        decode(n.key, idx);
        for (std::size_t o = 0; o < offsetCount; ++o)
        {
            std::uint64_t key = 0;
            if (!neighbourKey(o, idx, key))
                continue;
            const std::uint32_t c = index.find(key);
            if (c != kNoNode && nodes[c].closed && nodes[c].state != nullptr)
                out.push_back(c);
        }
        if (auto it = startCorners.find(n.key); it != startCorners.end())
            for (const std::uint32_t sId : it->second)
                if (nodes[sId].closed)
                    out.push_back(sId);
    }

    /// Checks the motion from a node's assumed parent when it is expanded (lazy edges, Theta* shortcuts).
    /// On failure, re-parents it to its best closed predecessor with a valid motion and re-queues it (its g
    /// grew, so it must wait its turn), or leaves it unreached. @return true when the node can be expanded now.
    bool verifyOrRepair(std::uint32_t id)
    {
        {
            Node &n = nodes[id];
            if (motionValid(nodes[n.parent].state, n.state))
            {
                n.verified = true;
                n.unchecked = false;
                return true;
            }
            if (n.unchecked)
            {
                n.unchecked = false;
                if (!si()->isValid(n.state))
                {
                    // An invalid node: no predecessor can reach it. Its state goes back to the pool.
                    spareStates.push_back(n.state);
                    n.state = nullptr;
                    n.g = kInf;
                    n.parent = kNoNode;
                    n.via = kNoNode;
                    n.verified = true;
                    return false;
                }
            }
        }
        std::vector<std::uint32_t> preds;
        closedPredecessors(id, preds);
        std::vector<std::pair<double, std::uint32_t>> candidates;
        for (const std::uint32_t c : preds)
            if (c != nodes[id].parent)
                candidates.emplace_back(nodes[c].g + si()->distance(nodes[c].state, nodes[id].state), c);
        std::sort(candidates.begin(), candidates.end());
        Node &n = nodes[id];
        for (const auto &[g, c] : candidates)
            if (motionValid(nodes[c].state, n.state))
            {
                n.g = g;
                n.parent = c;
                n.via = kNoNode;
                n.verified = true;
                push(id);
                return false;
            }
        n.g = kInf;
        n.parent = kNoNode;
        n.via = kNoNode;
        n.verified = true;
        return false;
    }

    bool neighbourKey(std::size_t o, const std::vector<std::int64_t> &k, std::uint64_t &key)
    {
        const std::int8_t *off = &offsets[o * dims.size()];
        for (std::size_t i = 0; i < dims.size(); ++i)
        {
            const Dimension &d = dims[i];
            std::int64_t v = k[i] + off[i];
            if (d.so2)
                v = (v + d.count) % d.count;
            else if (v < 0 || v >= d.count)
                return false;
            nidx[i] = v;
        }
        key = keyOf(nidx);
        return true;
    }

    /// Expands a closed node. @return false when the termination condition fired meanwhile.
    bool expand(std::uint32_t id, const ob::PlannerTerminationCondition &ptc)
    {
        const Kind kind = nodes[id].kind;
        if (kind == Kind::Start)
        {
            const std::vector<std::uint64_t> corners = cornersOf[id];
            for (const std::uint64_t key : corners)
                relax(id, latticeNode(key));
            return true;
        }
        if (kind != Kind::Lattice)
            return true;
        const std::uint64_t key = nodes[id].key;
        decode(key, idx);
        for (std::size_t o = 0; o < offsetCount; ++o)
        {
            if ((o & kPtcNeighbourMask) == kPtcNeighbourMask && ptc)
                return false;
            std::uint64_t nkey = 0;
            if (!neighbourKey(o, idx, nkey) || nkey == key)
                continue;
            relax(id, latticeNode(nkey, nidx));
        }
        if (!goalCorners.empty())
            if (auto it = goalCorners.find(key); it != goalCorners.end())
                for (const std::uint32_t gId : it->second)
                    relax(id, gId);
        return true;
    }

    /// Any-angle post-pass. Lattice paths can only bend at lattice nodes, and a node on an obstacle's corner is
    /// itself in collision, so Theta* bends up to a step away from the corners it wraps around (case 2 of the
    /// paper: 1.7% too long at step 1). Each interior vertex slides toward the point of its neighbours' chord
    /// as far as the two checked motions allow (bisection), which pulls the bends onto the corners; vertices
    /// whose neighbours see each other are dropped. Length never increases.
    ///
    /// The bisection finds where checkMotion() stops passing: there the legs graze the corner, between the
    /// validator's samples. So a move is taken back by two margins (a margin: one dense spacing, check_substeps),
    /// and by 6, 18, ... margins while its legs, or the legs of the vertex one margin further along the move, fail
    /// the dense check (at most kTightenBackoffs tries); a dropped vertex needs the dense check of the chord. A vertex is swept again only when it or a neighbour moved by more
    /// than the margin. Every segment stays densely valid, so the path can be returned
    /// whenever the termination condition fires (it is polled at every probe).
    void tighten(std::vector<ob::State *> &states, const ob::PlannerTerminationCondition &ptc) const
    {
        ob::State *target = si()->allocState();
        ob::State *probe = si()->allocState();
        ob::State *original = si()->allocState();
        auto length = [&]
        {
            double l = 0.0;
            for (std::size_t i = 0; i + 1 < states.size(); ++i)
                l += si()->distance(states[i], states[i + 1]);
            return l;
        };
        const double margin = dense.spacing();
        double before = length();
        bool stopped = false;
        // The work budget (kTightenBudget); running out stops tightening as the termination condition does.
        const auto budget =
            std::max(kTightenFloorSteps, static_cast<std::size_t>(kTightenBudget * static_cast<double>(searchSteps)));
        std::size_t spent = 0;
        auto charge = [&](const ob::State *x, const ob::State *y, bool denseToo)
        {
            spent += motionSteps(x, y, denseToo);
            return spent <= budget;
        };
        // A vertex whose neighbourhood (itself and both neighbours) did not change in the last sweep would be
        // processed exactly as then, to the same result: it is skipped.
        std::vector<std::uint8_t> changed(states.size(), 1);
        std::vector<std::uint8_t> process;
        for (unsigned round = 0; round < kTightenRounds && states.size() > 2 && !stopped; ++round)
        {
            process.assign(states.size(), 0);
            for (std::size_t i = 1; i + 1 < states.size(); ++i)
                process[i] = changed[i - 1] | changed[i] | changed[i + 1];
            std::fill(changed.begin(), changed.end(), 0);
            for (std::size_t i = 1; i + 1 < states.size(); ++i)
            {
                if (process[i] == 0)
                    continue;
                if (ptc)
                {
                    stopped = true;
                    break;
                }
                const ob::State *a = states[i - 1];
                ob::State *b = states[i];
                const ob::State *c = states[i + 1];
                if (!charge(a, c, true))
                {
                    stopped = true;
                    break;
                }
                if (dense.valid(a, c))
                {
                    si()->freeState(b);
                    states.erase(states.begin() + static_cast<std::ptrdiff_t>(i));
                    changed.erase(changed.begin() + static_cast<std::ptrdiff_t>(i));
                    process.erase(process.begin() + static_cast<std::ptrdiff_t>(i));
                    changed[i - 1] = 1;
                    changed[i] = 1;
                    process[i] = 1;  // its neighbourhood just changed
                    --i;
                    continue;
                }
                const double ab = si()->distance(a, b);
                const double bc = si()->distance(b, c);
                if (ab + bc <= 0.0)
                    continue;
                si()->copyState(original, b);
                // Three directions, each shortening a–b–c: toward the chord a–c (the main pull), and along
                // either leg (which slides the vertex along an obstacle edge once the chord pull is blocked).
                for (int direction = 0; direction < 3; ++direction)
                {
                    if (direction == 0)
                        si()->getStateSpace()->interpolate(a, c, ab / (ab + bc), target);
                    else
                        si()->copyState(target, direction == 1 ? a : c);
                    double lo = 0.0;
                    double hi = direction == 0 ? 1.0 : 0.5;  // stay off the neighbours themselves
                    // Both legs are checked even when sliding along one: a sub-segment of a valid motion need not
                    // pass a discrete validator, whose samples fall elsewhere on it.
                    auto validAt = [&](double t, bool denseToo)
                    {
                        si()->getStateSpace()->interpolate(b, target, t, probe);
                        if (!charge(a, probe, denseToo) || !charge(probe, c, denseToo))
                        {
                            stopped = true;
                            return false;
                        }
                        // checkMotion() checks its end state, so probe needs no isValid() of its own.
                        return dense.motion(a, probe, denseToo) && dense.motion(probe, c, denseToo);
                    };
                    // The termination condition is polled at every probe (an arm's probe checks two long legs):
                    // b changes only when a move has passed, so stopping anywhere leaves a valid path.
                    for (unsigned k = 0; k < kTightenBisections && !stopped; ++k)
                    {
                        const double mid = 0.5 * (lo + hi);
                        (validAt(mid, false) ? lo : hi) = mid;
                        stopped = stopped || ptc;
                    }
                    const double reach = si()->distance(b, target);
                    if (stopped)
                        break;
                    if (lo <= 0.0 || !(reach > 0.0))
                        continue;
                    // Along a straight move the path length is convex, so any fraction of a shortening move
                    // shortens too. Back off from checkMotion()'s boundary by two margins, and while the dense check
                    // fails (the legs cut a corner between the validator's samples), by 6, 18, ... margins. A move
                    // is kept when the vertex one margin further along it passes the dense check too (a witness):
                    // the obstacle is then more than a margin away along the move, not just between samples.
                    double back = kTightenBackoff * margin;
                    for (unsigned k = 0; k < kTightenBackoffs && !stopped; ++k, back *= 3.0)
                    {
                        const double t = lo - back / reach;
                        if (!(t > 0.0) || (stopped = stopped || ptc))
                            break;
                        if (validAt(t + margin / reach, true) && validAt(t, true))
                        {
                            si()->copyState(b, probe);
                            break;
                        }
                    }
                }
                // Moves below the margin do not make the neighbourhood worth another sweep: the vertex sits at
                // the dense check's boundary, and a sweep would find it there again.
                if (si()->distance(original, b) > margin)
                    changed[i] = 1;
                if (stopped)
                    break;
            }
            const double after = length();
            if (before - after < kTightenStop * after)
                break;
            before = after;
        }
        si()->freeState(original);
        si()->freeState(probe);
        si()->freeState(target);
    }

    /// The path to @p last as node ids, every segment through the dense check. A Theta* shortcut u -> v that
    /// fails it is replaced by the two edges it stood for, u -> via -> v (u is via's own parent), recursively.
    /// @return false, with @p out the densely valid prefix, when a segment that stands for nothing shorter (a
    /// lattice edge or a start or goal join) fails.
    bool densePath(std::uint32_t last, std::vector<std::uint32_t> &out) const
    {
        std::vector<std::uint32_t> chain;
        for (std::uint32_t id = last; id != kNoNode; id = nodes[id].parent)
            chain.push_back(id);
        std::reverse(chain.begin(), chain.end());
        out.assign(1, chain.front());
        std::vector<std::uint32_t> pending;
        for (std::size_t i = 1; i < chain.size(); ++i)
        {
            pending.assign(1, chain[i]);
            while (!pending.empty())
            {
                const std::uint32_t u = out.back();
                const std::uint32_t v = pending.back();
                // A goal state on a lattice node would repeat it: zero-length segments are dropped.
                if (si()->distance(nodes[u].state, nodes[v].state) <= 0.0 ||
                    dense.valid(nodes[u].state, nodes[v].state))
                {
                    if (si()->distance(nodes[u].state, nodes[v].state) > 0.0)
                        out.push_back(v);
                    pending.pop_back();
                    continue;
                }
                const std::uint32_t via = nodes[v].via;
                if (via == kNoNode || nodes[via].parent != u)
                    return false;
                pending.push_back(via);
            }
        }
        return true;
    }

    /// The approximate path to @p closest: its densely valid prefix when a segment fails. @return its end's
    /// distance to the goal.
    double addApproximatePath(std::uint32_t closest, const ob::PlannerTerminationCondition &ptc)
    {
        std::vector<std::uint32_t> ids;
        densePath(closest, ids);
        const double gap = nodes[ids.back()].goalDistance;
        addPath(ids, true, gap, ptc);
        return gap;
    }

    void addPath(const std::vector<std::uint32_t> &ids, bool approximate, double difference,
                 const ob::PlannerTerminationCondition &ptc)
    {
        std::vector<ob::State *> states;
        states.reserve(ids.size());
        for (const std::uint32_t id : ids)
            states.push_back(si()->cloneState(nodes[id].state));
        if (anyAngle && planner.settings_.tightenPath)
            tighten(states, ptc);
        auto path = std::make_shared<og::PathGeometric>(si());
        for (ob::State *s : states)
        {
            path->append(s);
            si()->freeState(s);
        }
        planner.pdef_->addSolutionPath(path, approximate, difference, planner.getName());
    }

    ob::PlannerStatus finish(AStarOutcome o, ob::PlannerStatus::StatusType status)
    {
        outcome = o;
        return {status};
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc)
    {
        outcome = AStarOutcome::None;
        expansions = 0;
        dense.reset(si().get(), planner.settings_.checkSubsteps);
        // A second search, with every edge checked densely, only when a lattice edge of the first one's path
        // failed the dense check.
        for (const bool denseSearch : {false, true})
        {
            denseEdges = denseSearch;
            if (const std::optional<ob::PlannerStatus> status = searchOnce(ptc))
                return *status;
        }
        return finish(AStarOutcome::None, ob::PlannerStatus::CRASH);  // unreachable: a dense search always ends
    }

    /// One complete search. @return nullopt when the path found has a lattice edge that fails the dense check
    /// and this was not the dense search yet (the caller searches again with denseEdges set).
    std::optional<ob::PlannerStatus> searchOnce(const ob::PlannerTerminationCondition &ptc)
    {
        const std::string &name = planner.getName();
        resetSearch();
        if (!analyseSpace())
        {
            OMPL_ERROR("%s: %s", name.c_str(), spaceError.c_str());
            return finish(AStarOutcome::UnsupportedSpace, ob::PlannerStatus::ABORT);
        }
        const AStarSettings &settings = planner.settings_;
        weight = settings.heuristicWeight;
        anyAngle = settings.anyAngle;
        lazy = settings.lazyEdges;
        goal = planner.pdef_->getGoal().get();
        goalRegion = goal->hasType(ob::GOAL_REGION) ? dynamic_cast<const ob::GoalRegion *>(goal) : nullptr;
        if (scratch == nullptr)
            scratch = si()->allocState();
        idx.assign(dims.size(), 0);
        nidx.assign(dims.size(), 0);

        // Starts: the lattice is anchored at the first valid one, the others join it through checked motions.
        planner.pis_.restart();
        std::vector<const ob::State *> starts;
        while (const ob::State *st = planner.pis_.nextStart())
            starts.push_back(st);
        if (starts.empty())
        {
            OMPL_ERROR("%s: no valid start state within the space bounds", name.c_str());
            return finish(AStarOutcome::InvalidStart, ob::PlannerStatus::INVALID_START);
        }
        if (!anchorLattice(starts.front()))
        {
            OMPL_ERROR("%s: %s", name.c_str(), spaceError.c_str());
            return finish(AStarOutcome::UnsupportedSpace, ob::PlannerStatus::ABORT);
        }
        index.reset(keySpace, kDenseKeyLimit);

        // Goal states (when the goal can give them) are joined from the corners of their lattice cells.
        std::vector<ob::State *> goalStates;
        bool explicitGoalStates = false;
        if (const auto *gs = dynamic_cast<const ob::GoalState *>(goal))
        {
            explicitGoalStates = true;
            goalStates.push_back(si()->cloneState(gs->getState()));
        }
        else if (const auto *gss = dynamic_cast<const ob::GoalStates *>(goal))
        {
            explicitGoalStates = true;
            for (std::size_t i = 0; i < gss->getStateCount(); ++i)
                goalStates.push_back(si()->cloneState(gss->getState(static_cast<unsigned>(i))));
        }
        else if (goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
        {
            const auto *sampleable = static_cast<const ob::GoalSampleableRegion *>(goal);
            for (unsigned i = 0; i < settings.goalSamples && sampleable->canSample(); ++i)
            {
                ob::State *st = si()->allocState();
                sampleable->sampleGoal(st);
                goalStates.push_back(st);
            }
        }
        for (ob::State *st : goalStates)
        {
            if (!si()->satisfiesBounds(st) || !si()->isValid(st))
            {
                si()->freeState(st);
                continue;
            }
            Node n;
            n.state = copyOf(st);  // node states come from copyOf(): released with the others (arena or space)
            si()->freeState(st);
            n.kind = Kind::Goal;
            n.goal = true;
            n.goalDistance = 0.0;
            const std::uint32_t id = addNode(n);
            cornersOf[id] = cornersOfState(nodes[id].state);
            for (const std::uint64_t key : cornersOf[id])
                goalCorners[key].push_back(id);
        }
        if (explicitGoalStates && goalCorners.empty())
        {
            OMPL_ERROR("%s: every goal state is invalid or out of bounds", name.c_str());
            return finish(AStarOutcome::InvalidGoal, ob::PlannerStatus::INVALID_GOAL);
        }

        {
            idx.assign(dims.size(), 0);
            for (std::size_t i = 0; i < dims.size(); ++i)
                idx[i] = dims[i].anchorIndex;
            const std::uint64_t key = keyOf(idx);
            Node n;
            n.key = key;
            n.state = copyOf(starts.front());  // exactly the start, not a rounded lattice point
            n.g = 0.0;
            evaluate(n);
            const std::uint32_t id = addNode(n);
            index.insert(key, id);
            push(id);
        }
        for (std::size_t i = 1; i < starts.size(); ++i)
        {
            Node n;
            n.state = copyOf(starts[i]);
            n.kind = Kind::Start;
            n.g = 0.0;
            evaluate(n);
            const std::uint32_t id = addNode(n);
            cornersOf[id] = cornersOfState(n.state);
            for (const std::uint64_t key : cornersOf[id])
                startCorners[key].push_back(id);
            push(id);
        }

        std::uint32_t closest = kNoNode;
        bool interrupted = false;
        unsigned iteration = 0;
        while (!open.empty())
        {
            if ((++iteration & kPtcExpansionMask) == 0 && ptc)
            {
                interrupted = true;
                break;
            }
            const search::OpenEntry e = open.pop();
            // Stale entry (lazy deletion): its node is closed, or its g changed since (f is recomputed exactly as
            // it was pushed, so equality is exact). A repaired node's g can grow, hence no "closed only" test.
            if (nodes[e.node()].closed || e.f() != nodes[e.node()].g + nodes[e.node()].h)
                continue;
            if (!nodes[e.node()].verified && !verifyOrRepair(e.node()))
                continue;
            Node &n = nodes[e.node()];
            n.closed = true;
            ++expansions;
            if (n.goal)
            {
                solutionNode = e.node();
                break;
            }
            if (closest == kNoNode || n.goalDistance < nodes[closest].goalDistance)
                closest = e.node();
            if (!expand(e.node(), ptc))
            {
                interrupted = true;
                break;
            }
        }

        if (solutionNode != kNoNode)
        {
            std::vector<std::uint32_t> ids;
            if (!densePath(solutionNode, ids))
            {
                if (!denseEdges && dense.substeps() > 1)
                {
                    OMPL_INFORM(
                        "%s: a lattice edge of the path failed the check at %u substeps; searching again "
                        "with every edge checked so",
                        name.c_str(), dense.substeps());
                    return std::nullopt;
                }
                // Every edge of this search passed the very same check: only a validity checker that changes its
                // answers gets here.
                OMPL_ERROR("%s: the path failed a motion check it had passed during the search", name.c_str());
                return finish(AStarOutcome::None, ob::PlannerStatus::CRASH);
            }
            addPath(ids, false, 0.0, ptc);
            OMPL_INFORM("%s: found a path of cost %.6g (%zu nodes expanded, %zu created%s)", name.c_str(),
                        nodes[solutionNode].g, expansions, nodes.size(), denseEdges ? ", dense edge checks" : "");
            return finish(AStarOutcome::ExactSolution, ob::PlannerStatus::EXACT_SOLUTION);
        }
        const bool approximate = settings.approximateSolutions && closest != kNoNode;
        if (interrupted)
        {
            if (approximate)
            {
                const double gap = addApproximatePath(closest, ptc);
                OMPL_INFORM(
                    "%s: stopped after %zu expansions; returning the path to the closest node (distance "
                    "%.6g to the goal)",
                    name.c_str(), expansions, gap);
                return finish(AStarOutcome::ApproximateSolution, ob::PlannerStatus::APPROXIMATE_SOLUTION);
            }
            OMPL_INFORM("%s: stopped after %zu expansions without a path", name.c_str(), expansions);
            return finish(AStarOutcome::Timeout, ob::PlannerStatus::TIMEOUT);
        }
        std::ostringstream steps;
        for (std::size_t i = 0; i < dims.size(); ++i)
            steps << (i == 0 ? "" : " ") << dims[i].step;
        if (approximate)
        {
            const double gap = addApproximatePath(closest, ptc);
            OMPL_INFORM(
                "%s: no path at this resolution (%s; %zu nodes expanded); returning the path to the closest "
                "node (distance %.6g to the goal)",
                name.c_str(), steps.str().c_str(), expansions, gap);
            return finish(AStarOutcome::ApproximateSolution, ob::PlannerStatus::APPROXIMATE_SOLUTION);
        }
        OMPL_WARN(
            "%s: no path at this resolution (%s; the open list emptied after %zu expansions). A finer "
            "resolution may find one.",
            name.c_str(), steps.str().c_str(), expansions);
        return finish(AStarOutcome::NoPathAtResolution, ob::PlannerStatus::ABORT);
    }

    void plannerData(ob::PlannerData &data) const
    {
        for (const Node &n : nodes)
        {
            if (!n.closed || n.state == nullptr)
                continue;
            if (n.parent == kNoNode)
                data.addStartVertex(ob::PlannerDataVertex(n.state));
            else
            {
                const Node &p = nodes[n.parent];
                data.addEdge(ob::PlannerDataVertex(p.state), ob::PlannerDataVertex(n.state), ob::PlannerDataEdge(),
                             ob::Cost(si()->distance(p.state, n.state)));
            }
        }
        if (solutionNode != kNoNode)
            data.addGoalVertex(ob::PlannerDataVertex(nodes[solutionNode].state));
    }
};

AStar::AStar(const ob::SpaceInformationPtr &si) : ob::Planner(si, "AStar"), impl_(std::make_unique<Impl>(*this))
{
    specs_.recognizedGoal = ob::GOAL_ANY;
    specs_.approximateSolutions = true;  // only when approximate_solutions is on
    specs_.optimizingPaths = false;      // minimises path length on the lattice, not the problem's objective
    specs_.multithreaded = false;
    specs_.directed = false;
    specs_.provingSolutionNonExistence = false;  // "no path at this resolution" is not a proof
    specs_.canReportIntermediateSolutions = false;

    // Range hints scale with the space so a generic GUI offers sensible steps.
    double extent = 0.0;
    try
    {
        extent = si->getMaximumExtent();
    }
    catch (const std::exception &)
    {
        // Not every space can say before setup(); the hint then falls back to 0..100.
    }
    const double top = std::isfinite(extent) && extent > 0.0 ? extent / 2.0 : 100.0;
    declareParam<double>("resolution", this, &AStar::setResolution, &AStar::getResolution,
                         "0.:" + formatDouble(top / 1000.0) + ":" + formatDouble(top));
    // A free-form list has no numeric range: the hint offers "auto" (use `resolution`), and a list is typed in.
    declareParam<std::string>("resolutions", this, &AStar::setResolutions, &AStar::getResolutions, "auto");
    declareParam<std::string>("neighbors", this, &AStar::setNeighbors, &AStar::getNeighbors, "auto,full,axis");
    declareParam<double>("heuristic_weight", this, &AStar::setHeuristicWeight, &AStar::getHeuristicWeight,
                         "0.:0.1:10.");
    declareParam<bool>("lazy_edges", this, &AStar::setLazyEdges, &AStar::getLazyEdges, "0,1");
    declareParam<bool>("any_angle", this, &AStar::setAnyAngle, &AStar::getAnyAngle, "0,1");
    declareParam<bool>("tighten_path", this, &AStar::setTightenPath, &AStar::getTightenPath, "0,1");
    declareParam<bool>("approximate_solutions", this, &AStar::setApproximateSolutions, &AStar::getApproximateSolutions,
                       "0,1");
    declareParam<unsigned int>("goal_samples", this, &AStar::setGoalSamples, &AStar::getGoalSamples, "1:1:1000");
    declareParam<unsigned int>("check_substeps", this, &AStar::setCheckSubsteps, &AStar::getCheckSubsteps, "1:1:32");
}

AStar::~AStar() = default;

void AStar::setup()
{
    ob::Planner::setup();
    // Report an unusable space or settings now; solve() checks again (settings may change after setup()).
    std::vector<Impl::Dimension> dims;
    bool realVectorOnly = false;
    std::string error;
    if (!impl_->analyseSpace(dims, realVectorOnly, error))
        OMPL_ERROR("%s: %s", getName().c_str(), error.c_str());
}

void AStar::clear()
{
    ob::Planner::clear();
    impl_->release(true);
    impl_->outcome = AStarOutcome::None;
    impl_->expansions = 0;
}

ob::PlannerStatus AStar::solve(const ob::PlannerTerminationCondition &ptc)
{
    // Planners report through PlannerStatus: nothing is thrown out of a plugin's planner.
    try
    {
        checkValidity();
    }
    catch (const std::exception &e)
    {
        OMPL_ERROR("%s: %s", getName().c_str(), e.what());
        return ob::PlannerStatus::ABORT;
    }
    try
    {
        return impl_->solve(ptc);
    }
    catch (const std::exception &e)
    {
        // E.g. out of memory on a huge lattice, or an exception from a validity checker.
        OMPL_ERROR("%s: planning failed: %s", getName().c_str(), e.what());
        impl_->resetSearch();
        return ob::PlannerStatus::CRASH;
    }
}

void AStar::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    impl_->plannerData(data);
}

void AStar::setSettings(const AStarSettings &settings)
{
    settings_ = settings;
}

const AStarSettings &AStar::getSettings() const
{
    return settings_;
}

void AStar::setResolution(double resolution)
{
    if (!(resolution >= 0.0) || !std::isfinite(resolution))
    {
        OMPL_ERROR("%s: resolution must be >= 0 (0 derives it from the space)", getName().c_str());
        return;
    }
    settings_.resolution = resolution;
}

double AStar::getResolution() const
{
    return settings_.resolution;
}

void AStar::setResolutions(const std::string &resolutions)
{
    if (resolutions == "auto")
    {
        settings_.resolutions.clear();
        return;
    }
    std::string text = resolutions;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream in(text);
    std::vector<double> values;
    std::string token;
    while (in >> token)
    {
        std::size_t used = 0;
        double v = 0.0;
        try
        {
            v = std::stod(token, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used != token.size() || !(v > 0.0) || !std::isfinite(v))
        {
            OMPL_ERROR("%s: resolutions must be positive numbers separated by spaces, got '%s'", getName().c_str(),
                       resolutions.c_str());
            return;
        }
        values.push_back(v);
    }
    settings_.resolutions = std::move(values);
}

std::string AStar::getResolutions() const
{
    if (settings_.resolutions.empty())
        return "auto";
    std::ostringstream out;
    out << std::setprecision(17);
    for (std::size_t i = 0; i < settings_.resolutions.size(); ++i)
        out << (i == 0 ? "" : " ") << settings_.resolutions[i];
    return out.str();
}

void AStar::setNeighbors(const std::string &neighbors)
{
    if (neighbors == "full")
        settings_.neighbors = AStarNeighbors::Full;
    else if (neighbors == "axis")
        settings_.neighbors = AStarNeighbors::Axis;
    else if (neighbors == "auto")
        settings_.neighbors = AStarNeighbors::Auto;
    else
        OMPL_ERROR("%s: neighbors must be 'auto', 'full' or 'axis', got '%s'", getName().c_str(), neighbors.c_str());
}

std::string AStar::getNeighbors() const
{
    switch (settings_.neighbors)
    {
        case AStarNeighbors::Full:
            return "full";
        case AStarNeighbors::Axis:
            return "axis";
        case AStarNeighbors::Auto:
            break;
    }
    return "auto";
}

void AStar::setHeuristicWeight(double weight)
{
    if (!(weight >= 0.0) || !std::isfinite(weight))
    {
        OMPL_ERROR("%s: heuristic_weight must be >= 0", getName().c_str());
        return;
    }
    settings_.heuristicWeight = weight;
}

double AStar::getHeuristicWeight() const
{
    return settings_.heuristicWeight;
}

void AStar::setLazyEdges(bool lazy)
{
    settings_.lazyEdges = lazy;
}

bool AStar::getLazyEdges() const
{
    return settings_.lazyEdges;
}

void AStar::setAnyAngle(bool anyAngle)
{
    settings_.anyAngle = anyAngle;
}

bool AStar::getAnyAngle() const
{
    return settings_.anyAngle;
}

void AStar::setTightenPath(bool tighten)
{
    settings_.tightenPath = tighten;
}

bool AStar::getTightenPath() const
{
    return settings_.tightenPath;
}

void AStar::setApproximateSolutions(bool approximate)
{
    settings_.approximateSolutions = approximate;
}

bool AStar::getApproximateSolutions() const
{
    return settings_.approximateSolutions;
}

void AStar::setGoalSamples(unsigned int samples)
{
    settings_.goalSamples = std::max(1U, samples);
}

unsigned int AStar::getGoalSamples() const
{
    return settings_.goalSamples;
}

void AStar::setCheckSubsteps(unsigned int substeps)
{
    settings_.checkSubsteps = std::clamp(substeps, 1U, 32U);
}

unsigned int AStar::getCheckSubsteps() const
{
    return settings_.checkSubsteps;
}

AStarNeighbors AStar::getEffectiveNeighbors() const
{
    std::vector<Impl::Dimension> dims;
    bool realVectorOnly = false;
    std::string error;
    impl_->analyseSpace(dims, realVectorOnly, error);
    return impl_->effectiveNeighbors(dims.size());
}

std::vector<double> AStar::getLatticeResolution() const
{
    std::vector<Impl::Dimension> dims;
    bool realVectorOnly = false;
    std::string error;
    std::vector<double> steps;
    if (impl_->analyseSpace(dims, realVectorOnly, error))
        for (const Impl::Dimension &d : dims)
            steps.push_back(d.step);
    return steps;
}

AStarOutcome AStar::getLastOutcome() const
{
    return impl_->outcome;
}

std::size_t AStar::getExpansionCount() const
{
    return impl_->expansions;
}

}  // namespace pathlab::planners
