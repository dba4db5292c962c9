#pragma once
/// @file
/// AStar's any-angle post-pass (private header): slides the bends of a path onto the obstacle corners they wrap.

#include <cstddef>
#include <cstdint>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "search/DenseMotionCheck.h"

namespace pathlab::planners::search
{

/// The checking work of a motion, in the space's resolution steps (times the dense check's substeps when
/// @p denseToo): the unit of tightening's work budget.
std::size_t motionSteps(const ompl::base::SpaceInformation &si, const DenseMotionCheck &dense,
                        const ompl::base::State *a, const ompl::base::State *b, bool denseToo);

/**
   Lattice paths can only bend at lattice nodes, and a node on an obstacle's corner is itself in collision, so
   Theta* bends up to a step away from the corners it wraps around (case 2 of the paper: 1.7% too long at step 1).
   Each interior vertex slides toward the point of its neighbours' chord as far as the two checked motions allow
   (bisection), which pulls the bends onto the corners; vertices whose neighbours see each other are dropped.
   Length never increases.

   The bisection finds where checkMotion() stops passing: there the legs graze the corner, between the validator's
   samples. So a move is taken back by two margins (a margin: one dense spacing, check_substeps), and by 6, 18, ...
   margins while its legs, or the legs of the vertex one margin further along the move, fail the dense check (at
   most a few tries); a dropped vertex needs the dense check of the chord. A vertex is swept again only when it or
   a neighbour moved by more than the margin. Every segment stays densely valid, so the path can be returned
   whenever the termination condition fires (it is polled at every probe) or the work budget runs out.
*/
class PathTightener
{
public:
    /// @p searchSteps: the search's own checking work (motionSteps()), which bounds tightening's.
    PathTightener(const ompl::base::SpaceInformation &si, const DenseMotionCheck &dense, std::size_t searchSteps,
                  const ompl::base::PlannerTerminationCondition &ptc);
    ~PathTightener();
    PathTightener(const PathTightener &) = delete;
    PathTightener &operator=(const PathTightener &) = delete;

    /// Tightens @p states (allocated by the space information: dropped vertices are freed).
    void tighten(std::vector<ompl::base::State *> &states);

private:
    double length(const std::vector<ompl::base::State *> &states) const;
    /// Charges a motion check to the budget; false when it is spent.
    bool charge(const ompl::base::State *x, const ompl::base::State *y, bool denseToo);
    /// One pass over the vertices whose neighbourhood changed in the last one.
    void sweep(std::vector<ompl::base::State *> &states);
    /// Slides vertex @p b between @p a and @p c. @return whether it moved by more than the margin.
    bool moveVertex(const ompl::base::State *a, ompl::base::State *b, const ompl::base::State *c);
    /// One direction of moveVertex(): toward the chord (0) or along either leg (1: toward a, 2: toward c).
    void slide(const ompl::base::State *a, ompl::base::State *b, const ompl::base::State *c, int direction,
               double chordFraction);
    /// Takes the move found by the bisection (to fraction @p lo of the way to the target) back from the boundary
    /// until the dense check passes there and one margin further.
    void backOff(const ompl::base::State *a, ompl::base::State *b, const ompl::base::State *c, double lo, double reach);
    /// Both legs from a and to c valid with b moved to fraction @p t of the way to the target (into probe_).
    bool validAt(const ompl::base::State *a, const ompl::base::State *b, const ompl::base::State *c, double t,
                 bool denseToo);

    const ompl::base::SpaceInformation &si_;
    const DenseMotionCheck &dense_;
    const ompl::base::PlannerTerminationCondition &ptc_;
    const double margin_;
    const std::size_t budget_;
    std::size_t spent_{0};
    bool stopped_{false};
    ompl::base::State *target_;
    ompl::base::State *probe_;
    ompl::base::State *original_;
    // A vertex whose neighbourhood (itself and both neighbours) did not change in the last sweep would be processed
    // exactly as then, to the same result: it is skipped.
    std::vector<std::uint8_t> changed_;
    std::vector<std::uint8_t> process_;
};

}  // namespace pathlab::planners::search
