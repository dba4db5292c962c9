#include "search/PathTightening.h"

#include <algorithm>

namespace ob = ompl::base;

namespace pathlab::planners::search
{

namespace
{

// At most this many sweeps over the path, this many bisection steps per vertex move (2^-14 of the move), and stop
// when a sweep shortens the path by less than kTightenStop of its length (1e-5: 0.001 on the paper's 100-unit
// cases; with a discrete validator later sweeps gain ~1e-6 each, at 700 checks apiece).
constexpr unsigned kTightenRounds = 32;
constexpr unsigned kTightenBisections = 14;
// Tightening may spend at most this many times the search's own checking work (counted in the space's resolution
// steps), and at least kTightenFloorSteps. On the 5250 one pass of it cost five times the search (50 k checks,
// 130 ms, for a path 1.7 % shorter); on the planar cases it stays well within the budget. A count, not a clock, so
// the result stays the same for a given problem.
constexpr double kTightenBudget = 1.0;
constexpr std::size_t kTightenFloorSteps = 4096;
constexpr double kTightenStop = 1e-5;
// A move backs off checkMotion()'s boundary by kTightenBackoff, then 3, 9, ... times that many margins (dense check
// spacings) until the dense check passes there and one margin further, at most kTightenBackoffs times (the last:
// 162 margins, 16 of the validator's steps).
constexpr double kTightenBackoff = 2.0;
constexpr unsigned kTightenBackoffs = 5;

}  // namespace

std::size_t motionSteps(const ob::SpaceInformation &si, const DenseMotionCheck &dense, const ob::State *a,
                        const ob::State *b, bool denseToo)
{
    const std::size_t steps = std::max(1U, si.getStateSpace()->validSegmentCount(a, b));
    return denseToo ? steps * std::max(1U, dense.substeps()) : steps;
}

PathTightener::PathTightener(const ob::SpaceInformation &si, const DenseMotionCheck &dense, std::size_t searchSteps,
                             const ob::PlannerTerminationCondition &ptc)
  : si_(si)
  , dense_(dense)
  , ptc_(ptc)
  , margin_(dense.spacing())
  , budget_(std::max(kTightenFloorSteps, static_cast<std::size_t>(kTightenBudget * static_cast<double>(searchSteps))))
  , target_(si.allocState())
  , probe_(si.allocState())
  , original_(si.allocState())
{
}

PathTightener::~PathTightener()
{
    si_.freeState(original_);
    si_.freeState(probe_);
    si_.freeState(target_);
}

void PathTightener::tighten(std::vector<ob::State *> &states)
{
    double before = length(states);
    changed_.assign(states.size(), 1);
    for (unsigned round = 0; round < kTightenRounds && states.size() > 2 && !stopped_; ++round)
    {
        sweep(states);
        const double after = length(states);
        if (before - after < kTightenStop * after)
            break;
        before = after;
    }
}

double PathTightener::length(const std::vector<ob::State *> &states) const
{
    double l = 0.0;
    for (std::size_t i = 0; i + 1 < states.size(); ++i)
        l += si_.distance(states[i], states[i + 1]);
    return l;
}

bool PathTightener::charge(const ob::State *x, const ob::State *y, bool denseToo)
{
    spent_ += motionSteps(si_, dense_, x, y, denseToo);
    return spent_ <= budget_;
}

void PathTightener::sweep(std::vector<ob::State *> &states)
{
    process_.assign(states.size(), 0);
    for (std::size_t i = 1; i + 1 < states.size(); ++i)
        process_[i] = changed_[i - 1] | changed_[i] | changed_[i + 1];
    std::fill(changed_.begin(), changed_.end(), 0);
    for (std::size_t i = 1; i + 1 < states.size(); ++i)
    {
        if (process_[i] == 0)
            continue;
        if (ptc_ || !charge(states[i - 1], states[i + 1], true))
        {
            stopped_ = true;
            break;
        }
        if (dense_.valid(states[i - 1], states[i + 1]))
        {
            // The neighbours see each other: the vertex goes, and its neighbourhood has changed.
            si_.freeState(states[i]);
            const auto at = static_cast<std::ptrdiff_t>(i);
            states.erase(states.begin() + at);
            changed_.erase(changed_.begin() + at);
            process_.erase(process_.begin() + at);
            changed_[i - 1] = 1;
            changed_[i] = 1;
            process_[i] = 1;
            --i;
            continue;
        }
        // Moves below the margin do not make the neighbourhood worth another sweep: the vertex sits at the dense
        // check's boundary, and a sweep would find it there again.
        if (moveVertex(states[i - 1], states[i], states[i + 1]))
            changed_[i] = 1;
        if (stopped_)
            break;
    }
}

bool PathTightener::moveVertex(const ob::State *a, ob::State *b, const ob::State *c)
{
    const double ab = si_.distance(a, b);
    const double bc = si_.distance(b, c);
    if (ab + bc <= 0.0)
        return false;
    si_.copyState(original_, b);
    // Three directions, each shortening a–b–c: toward the chord a–c (the main pull), and along either leg (which
    // slides the vertex along an obstacle edge once the chord pull is blocked).
    for (int direction = 0; direction < 3 && !stopped_; ++direction)
        slide(a, b, c, direction, ab / (ab + bc));
    return si_.distance(original_, b) > margin_;
}

void PathTightener::slide(const ob::State *a, ob::State *b, const ob::State *c, int direction, double chordFraction)
{
    if (direction == 0)
        si_.getStateSpace()->interpolate(a, c, chordFraction, target_);
    else
        si_.copyState(target_, direction == 1 ? a : c);
    double lo = 0.0;
    double hi = direction == 0 ? 1.0 : 0.5;  // stay off the neighbours themselves
    // The termination condition is polled at every probe (an arm's probe checks two long legs): b changes only when
    // a move has passed, so stopping anywhere leaves a valid path.
    for (unsigned k = 0; k < kTightenBisections && !stopped_; ++k)
    {
        const double mid = 0.5 * (lo + hi);
        (validAt(a, b, c, mid, false) ? lo : hi) = mid;
        stopped_ = stopped_ || ptc_;
    }
    const double reach = si_.distance(b, target_);
    if (stopped_ || lo <= 0.0 || !(reach > 0.0))
        return;
    backOff(a, b, c, lo, reach);
}

void PathTightener::backOff(const ob::State *a, ob::State *b, const ob::State *c, double lo, double reach)
{
    // Along a straight move the path length is convex, so any fraction of a shortening move shortens too. Back off
    // from checkMotion()'s boundary by two margins, and while the dense check fails (the legs cut a corner between
    // the validator's samples), by 6, 18, ... margins. A move is kept when the vertex one margin further along it
    // passes the dense check too (a witness): the obstacle is then more than a margin away along the move, not just
    // between samples.
    double back = kTightenBackoff * margin_;
    for (unsigned k = 0; k < kTightenBackoffs && !stopped_; ++k, back *= 3.0)
    {
        const double t = lo - back / reach;
        if (!(t > 0.0) || (stopped_ = stopped_ || ptc_))
            break;
        if (validAt(a, b, c, t + margin_ / reach, true) && validAt(a, b, c, t, true))
        {
            si_.copyState(b, probe_);
            break;
        }
    }
}

bool PathTightener::validAt(const ob::State *a, const ob::State *b, const ob::State *c, double t, bool denseToo)
{
    si_.getStateSpace()->interpolate(b, target_, t, probe_);
    // Both legs are checked even when sliding along one: a sub-segment of a valid motion need not pass a discrete
    // validator, whose samples fall elsewhere on it.
    if (!charge(a, probe_, denseToo) || !charge(probe_, c, denseToo))
    {
        stopped_ = true;
        return false;
    }
    // checkMotion() checks its end state, so the probe needs no isValid() of its own.
    return dense_.motion(a, probe_, denseToo) && dense_.motion(probe_, c, denseToo);
}

}  // namespace pathlab::planners::search
