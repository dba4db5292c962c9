#pragma once
/// @file
/// Lattice A* over an OMPL state space (AStar).

#include <string>
#include <vector>

#include "pathlab/planners/BestFirstPlanner.h"
#include "pathlab/planners/Export.h"

namespace pathlab::planners
{

/// Neighbour set of a lattice node.
enum class AStarNeighbors
{
    Full,  ///< All 3^d − 1 nodes differing by at most one step in every dimension ("full").
    Axis,  ///< The 2d nodes one step along a single axis ("axis").
    Auto,  ///< "full" up to 5 dimensions (242 neighbours), "axis" from 6 on (3^6 − 1 = 728 would be) ("auto").
};

/// The heuristic of AStar's search: a lower bound on the cost from a lattice node to the goal (times heuristic_weight).
enum class AStarHeuristic
{
    Auto,       ///< The tightest admissible one here: Euclidean with any_angle, else Octile on "full", Manhattan on
                ///< "axis"; Euclidean for a goal region or a space the lattice bounds do not know ("auto").
    Euclidean,  ///< The goal's distance, GoalRegion::distanceGoal() minus the threshold ("euclidean").
    Octile,     ///< The cheapest lattice path on the full neighbour set: octile in the plane, its d-dimensional
                ///< extension otherwise ("octile"). Admissible on both neighbour sets, not with any_angle.
    Manhattan,  ///< The cheapest lattice path on the axis neighbour set ("manhattan"). Overestimates on "full".
};

/// Tunables of AStar; each is also an OMPL parameter (name in brackets). The ones every PathLab best-first search
/// has (heuristic_weight, approximate_solutions, goal_samples, check_substeps) are in BestFirstSettings; for AStar,
/// the heuristic is the `heuristic` setting's (the goal's distance, or a lattice bound), check_substeps also checks
/// every tightening move, a Theta* shortcut that
/// fails it is replaced by the lattice edges it stood for (only a failing lattice edge makes the search run again),
/// and besides the goal_samples joined to the lattice, lattice nodes are tested for membership of the goal region.
struct AStarSettings : BestFirstSettings
{
    /// [resolution] Lattice step in every dimension, in the space's units (radians for SO2). 0 derives it:
    /// - on an OccupancyGrid (the validity checker is an OccupancyGridValidityChecker): the grid's cell size, so
    ///   that lattice nodes are the cells (anchor the start at a cell centre);
    /// - otherwise per dimension as extent × the space information's state validity checking resolution (the
    ///   longest valid segment fraction, 1% by default), but never finer than 1% (AStar::kDefaultLatticeFraction):
    ///   1 unit on a 100-unit-wide space, 5.12 cells on a 512-cell map, which is not that map's grid. When that
    ///   lattice would have more than kDefaultLatticeNodes nodes (high dimensions: 2000^5 for a 5-DOF arm checked
    ///   every 0.005 rad), every step is raised to at least one common step s chosen so that it has about that many:
    ///   0.15 rad for the Lab-Volt 5250's joint ranges, where a finer lattice only multiplies the nodes a search
    ///   must visit.
    /// The motion between lattice nodes is still checked at the space's own resolution. getLatticeResolution()
    /// and getPlannerData() (properties "lattice_steps", "lattice_nodes") say which lattice was used.
    double resolution{0.0};
    /// [resolutions] Per-dimension steps; overrides `resolution` when non-empty (one value per dimension of
    /// the flattened space, in value order: e.g. x, y, θ for SE2).
    std::vector<double> resolutions{};
    /// [neighbors] "full", "axis" or "auto": full up to 5 dimensions, axis above, where each of the 3^d − 1
    /// neighbours would cost a validity check (with any_angle the path is not bound to lattice directions anyway).
    /// On the 5-DOF paper scenes full expands 2–5 times fewer nodes than axis.
    AStarNeighbors neighbors{AStarNeighbors::Auto};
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
    /// [heuristic] "auto", "euclidean", "octile" or "manhattan" (AStarHeuristic). auto keeps the search optimal on
    /// the lattice: with any_angle off and goal states, the octile bound ("full") or Manhattan ("axis") expands
    /// fewer nodes than the straight-line distance (on Moving AI's arena map, 8-connected: see plugins/README.md).
    AStarHeuristic heuristic{AStarHeuristic::Auto};
};

/**
   @anchor pathlabAStar
   @par Short description
   A* on a lattice over the problem's own state space: any RealVectorStateSpace, and compound spaces of real
   vectors and SO2 (SE2, ...), SO2 with wrap-around. The lattice is anchored at the start state, so the start
   is a node; other start states and the goal states are joined to the corners of the lattice cell that
   contains them through checked motions. Edge cost is the space's distance; the heuristic (`heuristic`) is the
   goal's distance (GoalRegion::distanceGoal minus the threshold) or, with any_angle off, the cheapest lattice path
   to the goal states (octile, Manhattan), times a weight. With any_angle on (the default) it
   runs lazy Theta*: a node's parent may be its predecessor's parent when the straight motion between them is
   valid, checked when the node is expanded, so paths follow any direction; with any_angle off it returns the
   lattice-optimal path (for heuristic_weight 1). With tighten_path (default) the any-angle path's bends are then
   slid onto the obstacle corners they wrap, which lattice nodes cannot sit on.

   Goals may be a state (GoalState), several states (GoalStates), a sampleable region, or any region (lattice
   nodes are tested with isSatisfied).

   Outcomes (lastReport(); the PlannerStatus rule of SolveOutcome.h): ExactSolution; ApproximateSolution (path to
   the expanded node closest to the goal) only when approximate_solutions is on; otherwise Timeout (TIMEOUT) when
   the termination condition fires first, and NoPathAtResolution (ABORT, "no path at this resolution") when the
   open list empties: more time would not help there, a finer resolution might (ABORT, since OMPL 1.5.2 has no
   status for "no path on this lattice"; lastReport() has the words). A space that is not made of real vectors and
   SO2, settings that make no lattice, a lattice too large for 63-bit keys, or a lattice heuristic without goal
   states are UnsupportedProblem (ABORT), with a message naming the cause.

   Each solve() is a complete search from scratch (deterministic: the same problem gives the same path), so
   solve/clear/solve and repeated solves return the same result. The termination condition is polled every few
   expansions and every 64 neighbours, so solve() returns within about a millisecond of it.

   Every segment of the returned path has passed SpaceInformation::checkMotion() and, with check_substeps n > 1
   (default 10), isValid() at every 1/n of the space's longest valid segment along it: the independent re-check
   PathLab (and anyone re-sampling the path finer than the motion validator) applies, which a discrete validator's
   samples miss where a Theta* shortcut or a tightened bend grazes an obstacle corner. A shortcut that fails is
   replaced by the lattice edges it stood for; should a lattice edge fail, the search runs again with every edge
   checked so (rare: twice the time). No extra densification is needed for PathGeometric::check(), which
   interpolates the same way. solve() never throws (BestFirstPlanner): an exception during the search, e.g. from a
   validity checker, is InternalError (CRASH), with its message.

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
class PATHLAB_PLANNERS_EXPORT AStar : public BestFirstPlanner
{
public:
    explicit AStar(const ompl::base::SpaceInformationPtr &si);
    ~AStar() override;

    /// Reports a space or settings that make no lattice (solve() checks again).
    void setup() override;

    void setSettings(const AStarSettings &settings);
    const AStarSettings &getSettings() const;

    // Every setter returns false, leaving the setting as it was, for a value it refuses (so does setParam()).

    /// >= 0 and finite.
    bool setResolution(double resolution);
    double getResolution() const;
    /// Space-separated per-dimension steps ("1 1 0.05"), each positive; "auto" (or empty) to use `resolution`,
    /// which getResolutions() reports as "auto".
    bool setResolutions(const std::string &resolutions);
    std::string getResolutions() const;
    /// "full", "axis" or "auto".
    bool setNeighbors(const std::string &neighbors);
    std::string getNeighbors() const;
    bool setLazyEdges(bool lazy);
    bool getLazyEdges() const;
    bool setAnyAngle(bool anyAngle);
    bool getAnyAngle() const;
    bool setTightenPath(bool tighten);
    bool getTightenPath() const;
    /// "auto", "euclidean", "octile" or "manhattan".
    bool setHeuristic(const std::string &heuristic);
    std::string getHeuristic() const;

    /// Default lattice size bound (see AStarSettings::resolution).
    static constexpr double kDefaultLatticeNodes = 16777216.0;  // 2^24
    /// Finest default lattice step, as a fraction of each dimension's extent (see AStarSettings::resolution).
    static constexpr double kDefaultLatticeFraction = 0.01;

    /// Lattice step used per flattened dimension (after setup(); SO2 steps are rounded so that a whole number
    /// of steps makes a full turn).
    std::vector<double> getLatticeResolution() const;
    /// Neighbour set the last setup() or solve() used ("auto" resolved).
    AStarNeighbors getEffectiveNeighbors() const;
    /// Heuristic the last solve() used ("auto" resolved; Auto before any solve()).
    AStarHeuristic getEffectiveHeuristic() const;

    /// Name of a heuristic as the `heuristic` parameter spells it.
    static const char *toString(AStarHeuristic heuristic);

private:
    AStarSettings settings_;
};

}  // namespace pathlab::planners
