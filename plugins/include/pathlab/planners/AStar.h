#pragma once
/// @file
/// Lattice A* for OMPL (AStar) and the grid search core it shares with 2D grid users (GridAStar).

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>

#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

// ---------------------------------------------------------------------------------------------------------
// GridAStar: A* on a 2D occupancy grid, without OMPL states (Moving AI style benchmarks, speed tests).
// ---------------------------------------------------------------------------------------------------------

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
   A* on a 2D occupancy grid with 4- or 8-connectivity and an optional no-corner-cutting rule. It is the
   low-level core of the AStar planner, used directly where the problem is a grid (benchmarks, tests) and
   OMPL states would only cost time. It shares its open list (binary heap with lazy deletion) and node index
   (dense array) with AStar.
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

// ---------------------------------------------------------------------------------------------------------
// AStar: lattice A* over an OMPL state space.
// ---------------------------------------------------------------------------------------------------------

/// Neighbour set of a lattice node.
enum class AStarNeighbors
{
    Full,  ///< All 3^d − 1 nodes differing by at most one step in every dimension ("full").
    Axis,  ///< The 2d nodes one step along a single axis ("axis").
    Auto,  ///< "full" up to 5 dimensions (242 neighbours), "axis" from 6 on (3^6 − 1 = 728 would be) ("auto").
};

/// Tunables of AStar; each is also an OMPL parameter (name in brackets).
struct AStarSettings
{
    /// [resolution] Lattice step in every dimension, in the space's units (radians for SO2). 0 derives it per
    /// dimension as extent × the space information's state validity checking resolution (the longest valid
    /// segment fraction, 1% by default), but never finer than 1% (AStar::kDefaultLatticeFraction): 1 unit on a
    /// 100-unit-wide space. When that lattice would have more than
    /// kDefaultLatticeNodes nodes (high dimensions: 2000^5 for a 5-DOF arm checked every 0.005 rad), every step
    /// is raised to at least one common step s chosen so that it has about that many: 0.15 rad for the
    /// Lab-Volt 5250's joint ranges, where a finer lattice only multiplies the nodes a search must visit. The
    /// motion between lattice nodes is still checked at the space's own resolution.
    double resolution{0.0};
    /// [resolutions] Per-dimension steps; overrides `resolution` when non-empty (one value per dimension of
    /// the flattened space, in value order: e.g. x, y, θ for SE2).
    std::vector<double> resolutions{};
    /// [neighbors] "full", "axis" or "auto": full up to 5 dimensions, axis above, where each of the 3^d − 1
    /// neighbours would cost a validity check (with any_angle the path is not bound to lattice directions anyway).
    /// On the 5-DOF paper scenes full expands 2–5 times fewer nodes than axis.
    AStarNeighbors neighbors{AStarNeighbors::Auto};
    /// [heuristic_weight] Heuristic (distance to the goal) times this. 1 is optimal on the lattice, more is
    /// bounded-suboptimal weighted A*, 0 is Dijkstra.
    double heuristicWeight{1.0};
    /// [lazy_edges] Check a lattice edge only when its end node is expanded (lazy A*), not when the node is
    /// reached. Saves motion checks when most edges are never used (2–5 times faster on the 5-DOF paper scenes,
    /// where an edge is 30 checks; no slower in the plane); the path costs the same on the lattice. The nodes
    /// themselves are then checked by that motion check too (a motion includes its end state): a node that is
    /// created but never expanded costs nothing.
    bool lazyEdges{true};
    /// [any_angle] Theta*-style parent shortcuts through checked motions (lazy Theta*), so paths are not bound
    /// to lattice directions. Off gives the lattice-optimal path.
    bool anyAngle{true};
    /// [tighten_path] With any_angle: after the search, slide each path vertex toward the straight line between
    /// its neighbours as far as checked motions allow. Lattice paths bend only at lattice nodes, which sit up to
    /// a step away from the obstacle corners the true shortest path wraps; this pulls the bends onto them.
    /// Its checking work is bounded by the search's own (counted in resolution steps, so the result does not
    /// depend on the machine): where checks are dear, as for an arm's long legs, it stops early with a valid,
    /// partly tightened path.
    bool tightenPath{true};
    /// [check_substeps] Every segment of the returned path (and every tightening move) is checked, besides
    /// checkMotion(), at points this many times denser than the space's longest valid segment. A discrete motion
    /// validator samples each motion at that segment length, so a shortcut or tightened bend that grazes an
    /// obstacle corner can pass it and fail a finer re-check; PathLab re-checks at 10x. A Theta* shortcut that
    /// fails is replaced by the lattice edges it stood for; if a lattice edge fails, the search is run again
    /// with every edge checked densely. 1 trusts checkMotion() alone (the fastest; right for exact validators).
    unsigned int checkSubsteps{10};
    /// [approximate_solutions] When no exact path is found (time out, or lattice exhausted), return the path to
    /// the expanded node closest to the goal as an approximate solution.
    bool approximateSolutions{false};
    /// [goal_samples] For sampleable goal regions other than GoalState/GoalStates: how many goal states to
    /// sample and join to the lattice (region membership of lattice nodes is tested besides).
    unsigned int goalSamples{16};
};

/// How the last AStar::solve() ended, finer than PlannerStatus.
enum class AStarOutcome
{
    None,                 ///< No solve yet, or cleared.
    ExactSolution,        ///< EXACT_SOLUTION.
    ApproximateSolution,  ///< APPROXIMATE_SOLUTION (approximate_solutions on).
    NoPathAtResolution,   ///< ABORT: the open list emptied; no path exists on this lattice.
    Timeout,              ///< TIMEOUT: the termination condition fired first.
    InvalidStart,         ///< INVALID_START: no valid start state within the bounds.
    InvalidGoal,          ///< INVALID_GOAL: every goal state is invalid.
    UnsupportedSpace,     ///< ABORT: the space is not made of real vectors and SO2, or the lattice is too large.
    MissingKinematics,    ///< ABORT: WorkspaceAStar without ToolKinematics (or with an unusable one).
    UnrecognizedGoal,     ///< UNRECOGNIZED_GOAL_TYPE: WorkspaceAStar needs goal states (a sampleable goal).
};

/**
   @anchor pathlabAStar
   @par Short description
   A* on a lattice over the problem's own state space: any RealVectorStateSpace, and compound spaces of real
   vectors and SO2 (SE2, ...), SO2 with wrap-around. The lattice is anchored at the start state, so the start
   is a node; other start states and the goal states are joined to the corners of the lattice cell that
   contains them through checked motions. Edge cost is the space's distance, the heuristic is the goal's
   distance (GoalRegion::distanceGoal minus the threshold) times a weight. With any_angle on (the default) it
   runs lazy Theta*: a node's parent may be its predecessor's parent when the straight motion between them is
   valid, checked when the node is expanded, so paths follow any direction; with any_angle off it returns the
   lattice-optimal path (for heuristic_weight 1). With tighten_path (default) the any-angle path's bends are then
   slid onto the obstacle corners they wrap, which lattice nodes cannot sit on.

   Goals may be a state (GoalState), several states (GoalStates), a sampleable region, or any region (lattice
   nodes are tested with isSatisfied).

   Outcomes: EXACT_SOLUTION; APPROXIMATE_SOLUTION (path to the expanded node closest to the goal) only when
   approximate_solutions is on; otherwise TIMEOUT when the termination condition fires first, and ABORT with the
   message "no path at this resolution" when the open list empties. ABORT rather than TIMEOUT there because
   more time would not help: a finer resolution might. getLastOutcome() tells all cases apart.

   Each solve() is a complete search from scratch (deterministic: the same problem gives the same path), so
   solve/clear/solve and repeated solves return the same result. The termination condition is polled every few
   expansions and every 64 neighbours, so solve() returns within about a millisecond of it.

   Every segment of the returned path has passed SpaceInformation::checkMotion() and, with check_substeps n > 1
   (default 10), isValid() at every 1/n of the space's longest valid segment along it: the independent re-check
   PathLab (and anyone re-sampling the path finer than the motion validator) applies, which a discrete validator's
   samples miss where a Theta* shortcut or a tightened bend grazes an obstacle corner. A shortcut that fails is
   replaced by the lattice edges it stood for; should a lattice edge fail, the search runs again with every edge
   checked so (rare: twice the time). No extra densification is needed for PathGeometric::check(), which
   interpolates the same way. solve() never throws: errors come back as ABORT (bad set-up) or CRASH (an exception
   during the search, e.g. from a validity checker), with a message.

   Defaults for high-dimensional spaces (e.g. the 5 joints of the Lab-Volt 5250): the lattice step is bounded
   from below so that the lattice has at most kDefaultLatticeNodes nodes (0.15 rad instead of the 0.005 rad
   motion-checking step), edges are checked lazily, and the full neighbour set is used up to 5 dimensions
   (axis above). heuristic_weight > 1 trades path length for speed (bounded-suboptimal).
   @par External documentation
   P. E. Hart, N. J. Nilsson and B. Raphael, A Formal Basis for the Heuristic Determination of Minimum Cost
   Paths, <em>IEEE Trans. Systems Science and Cybernetics</em> 4(2):100–107, 1968.
   DOI: [10.1109/TSSC.1968.300136](https://doi.org/10.1109/TSSC.1968.300136)<br>
   A. Nash, S. Koenig and C. Tovey, Lazy Theta*: Any-Angle Path Planning and Path Length Analysis in 3D,
   <em>Proc. AAAI 2010</em>, pp. 147–154. DOI: [10.1609/aaai.v24i1.7566](https://doi.org/10.1609/aaai.v24i1.7566)
*/
class PATHLAB_PLANNERS_EXPORT AStar : public ompl::base::Planner
{
public:
    explicit AStar(const ompl::base::SpaceInformationPtr &si);
    ~AStar() override;

    ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
    void clear() override;
    void setup() override;
    /// Adds the expanded lattice: every expanded node as a vertex, with the edge from its parent.
    void getPlannerData(ompl::base::PlannerData &data) const override;

    void setSettings(const AStarSettings &settings);
    const AStarSettings &getSettings() const;

    void setResolution(double resolution);
    double getResolution() const;
    /// Space-separated per-dimension steps ("1 1 0.05"); "auto" (or empty) to use `resolution`, which
    /// getResolutions() reports as "auto".
    void setResolutions(const std::string &resolutions);
    std::string getResolutions() const;
    /// "full", "axis" or "auto".
    void setNeighbors(const std::string &neighbors);
    std::string getNeighbors() const;
    void setHeuristicWeight(double weight);
    double getHeuristicWeight() const;
    void setLazyEdges(bool lazy);
    bool getLazyEdges() const;
    void setAnyAngle(bool anyAngle);
    bool getAnyAngle() const;
    void setTightenPath(bool tighten);
    bool getTightenPath() const;
    void setApproximateSolutions(bool approximate);
    bool getApproximateSolutions() const;
    void setGoalSamples(unsigned int samples);
    unsigned int getGoalSamples() const;
    /// 1..32; 1 turns the dense check off.
    void setCheckSubsteps(unsigned int substeps);
    unsigned int getCheckSubsteps() const;

    /// Default lattice size bound (see AStarSettings::resolution).
    static constexpr double kDefaultLatticeNodes = 16777216.0;  // 2^24
    /// Finest default lattice step, as a fraction of each dimension's extent (see AStarSettings::resolution).
    static constexpr double kDefaultLatticeFraction = 0.01;

    /// Lattice step used per flattened dimension (after setup(); SO2 steps are rounded so that a whole number
    /// of steps makes a full turn).
    std::vector<double> getLatticeResolution() const;
    /// How the last solve() ended.
    AStarOutcome getLastOutcome() const;
    /// Nodes expanded by the last solve() (both searches, when a failed dense check made it search again).
    std::size_t getExpansionCount() const;
    /// Neighbour set the last setup() or solve() used ("auto" resolved).
    AStarNeighbors getEffectiveNeighbors() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    AStarSettings settings_;
};

}  // namespace pathlab::planners
