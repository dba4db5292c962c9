#pragma once
// Every validity check one Bezier solve makes, counted, and the fine checks that make its paths pass a finer
// re-check: certificates where the validity checker is a ValidityCertifier, witnesses (invalid states found)
// elsewhere.

#include <cstddef>
#include <initializer_list>
#include <utility>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>

#include "StateList.h"
#include "Trace.h"
#include "pathlab/planners/BezierSettings.h"
#include "pathlab/planners/BezierStats.h"
#include "pathlab/planners/CollisionDescriber.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace pathlab::planners::bezier
{

/// The checks of one solve() (or smooth()): plain validity and motion checks, counted in the stats, and the
/// check_substeps fine checks where fine_checks asks for them. Serves one thread.
class FineChecks
{
public:
    /// What checkStep() finds.
    enum class Step
    {
        Ok,
        Rejected,  ///< the motion validator says no, though the sampled states are valid
        Invalid    ///< a state on the motion is invalid
    };
    using StatePair = std::pair<const ompl::base::State *, const ompl::base::State *>;

    FineChecks(const ompl::base::SpaceInformation *si, const BezierSettings &settings,
               const ompl::base::PlannerTerminationCondition &ptc, BezierStats &stats);
    FineChecks(const FineChecks &) = delete;
    FineChecks &operator=(const FineChecks &) = delete;

    const ompl::base::SpaceInformation *si() const
    {
        return si_;
    }
    const BezierSettings &settings() const
    {
        return settings_;
    }
    const ompl::base::PlannerTerminationCondition &ptc() const
    {
        return ptc_;
    }
    BezierStats &stats() const
    {
        return stats_;
    }
    /// The space's longest valid segment.
    double segment() const
    {
        return segment_;
    }
    /// Largest joint-space step between output states (resolution × the motion validator's step).
    double jointStep() const
    {
        return jointStep_;
    }
    /// Probes check every probeStride()-th state (see learnObstacleThickness()).
    unsigned int probeStride() const
    {
        return probeStride_;
    }
    /// The validity checker as a ValidityCertifier; null unless usable and the certify parameter is on.
    const ValidityCertifier *certifier() const
    {
        return certifier_;
    }
    /// The validity checker as a CollisionDescriber, or null.
    const CollisionDescriber *describer() const
    {
        return describer_;
    }
    /// The space's motion validator is OMPL's DiscreteMotionValidator or derived from it.
    bool discreteValidator() const
    {
        return discreteValidator_;
    }

    bool valid(const ompl::base::State *state) const
    {
        ++stats_.checks;
        return si_->isValid(state);
    }

    /// valid() for a node of a traced curve. With a certifier (and fine checks on, the only use of it) the
    /// certifier checks it instead, in the same one check: a certified node is valid and so is its
    /// neighbourhood (@p certified set), so the steps between certified nodes need no fine checks.
    bool validNode(const ompl::base::State *state, char &certified) const
    {
        certified = 0;
        if (!certifier_ || !fineChecksOn())
            return valid(state);
        ++stats_.checks;
        const ValidityCertifier::Certainty c = certifier_->certify(state);
        certified = c == ValidityCertifier::Certainty::Certified ? 1 : 0;
        return c != ValidityCertifier::Certainty::Invalid;
    }

    /// checkMotion(a, b); then, when @p fine and check_substeps > 1, the interior points (fineInterior()).
    /// With @p certified, b is a curve node: see validNode().
    Step checkStep(const ompl::base::State *a, const ompl::base::State *b, bool fine, char *certified = nullptr) const
    {
        const unsigned int steps = si_->getStateSpace()->validSegmentCount(a, b);
        if (discreteValidator_ && steps <= 1)
        {
            // What DiscreteMotionValidator::checkMotion() does for one step (it checks b alone), without the
            // queue it allocates on every call: curves are traced one step at a time.
            if (!(certified ? validNode(b, *certified) : valid(b)))
                return Step::Invalid;
        }
        else
        {
            stats_.checks += steps;
            if (!si_->checkMotion(a, b))
                return valid(b) ? Step::Rejected : Step::Invalid;
        }
        if (!fine || settings_.checkSubsteps <= 1)
            return Step::Ok;
        return fineInterior(a, b) ? Step::Ok : Step::Invalid;
    }
    bool fineMotion(const ompl::base::State *a, const ompl::base::State *b) const
    {
        return checkStep(a, b, true) == Step::Ok;
    }

    /// The interior points a + (b − a)·j/n, n = ⌈|ab| / (L / check_substeps)⌉ (L: the space's longest valid
    /// segment): the segment passes a test run check_substeps times finer than the space's resolution, which
    /// matters where a curve grazes an obstacle. A failing point becomes a witness.
    bool fineInterior(const ompl::base::State *a, const ompl::base::State *b) const;

    /// Straight motions a → b, each between known-valid states, at the space's resolution: the states
    /// DiscreteMotionValidator checks, in its bisection order, level by level across all the motions at once,
    /// so that a blocked one is usually found after a few checks. The invalid state found becomes a witness.
    /// With @p stride > 1 a probe: only every stride-th of those states. Used for shortcuts, detours and the
    /// search's chains: what is returned is checked again node by node as part of the curve. @p failed receives
    /// the index of a blocked motion.
    bool linesValid(const StatePair *motions, std::size_t count, unsigned int stride = 1,
                    std::size_t *failed = nullptr) const;
    bool linesValid(std::initializer_list<StatePair> motions, unsigned int stride = 1) const
    {
        return linesValid(motions.begin(), motions.size(), stride);
    }
    bool lineValid(const ompl::base::State *a, const ompl::base::State *b, unsigned int stride = 1) const
    {
        const StatePair motion{a, b};
        return linesValid(&motion, 1, stride);
    }

    bool fineChecksOn() const
    {
        return settings_.checkSubsteps > 1 && settings_.fineChecks > 0;
    }

    /// Records an invalid state, standing for an obstacle of about @p extent (joint-space radius) around it.
    void addWitness(const ompl::base::State *state, double extent = 0.0) const;

    /// Fine checks (fineInterior()) of the steps of @p t (a complete, valid trace from @p start) where
    /// fine_checks asks for them. With a certifier: every step not certified at both ends (a certified step, at
    /// most twice the certified radius long, has every state within the radius of one end), so the trace
    /// passes a re-check at any finer resolution where it is certified and at check_substeps times the
    /// space's resolution elsewhere, whatever obstacles the solve ran into. Without: every step, or the steps
    /// ending within fine_radius of a witness (@p everywhere: every step). Steps already fine-checked are
    /// skipped. Returns the first failing node (marked in the trace), or kNone.
    std::size_t fineVerify(const ompl::base::State *start, Trace &t, bool everywhere = false) const;

    /// The straight curve crossed an obstacle in a run of @p length (joint space). Probes then step a quarter
    /// of that thickness (2 to 16 states): thick obstacles are found as surely with fewer checks. And sub-step
    /// cuts happen at obstacles that are thin, or have sharp features, on the scale of the space's resolution:
    /// a crossing longer than kThinRun steps tells that this problem's obstacles are thick, and fine checks keep
    /// closer to witnesses (radius scaled by (kThinRun steps / run)², at most 1). Measured: the paper's arm
    /// scenes cross in 23 to 100 steps, its planar scenes (walls 2 units thick) in 3 to 7.
    void learnObstacleThickness(double length);

private:
    static constexpr unsigned int kProbeStride = 4;    // probes check every 4th state until obstacles are seen
    static constexpr double kThinRun = 12.0;           // obstacles crossed in fewer steps count as thin
    static constexpr std::size_t kMaxWitnesses = 512;  // beyond: fine checks everywhere

    /// Distance from @p state to the nearest witness's obstacle (its distance less its extent; kInf without
    /// witnesses).
    double witnessDistance(const ompl::base::State *state) const;

    const ompl::base::SpaceInformation *si_;
    const BezierSettings &settings_;
    const ompl::base::PlannerTerminationCondition &ptc_;
    BezierStats &stats_;
    const CollisionDescriber *describer_ = nullptr;
    const ValidityCertifier *certifier_ = nullptr;
    // Scratch (one thread): a probe state, the bisection queue of linesValid().
    StateList scratch_{si_};
    ompl::base::State *probe_ = nullptr;
    struct Interval
    {
        unsigned int motion, lo, hi, count;  // states lo…hi of motion's count steps are still to check
    };
    mutable std::vector<Interval> bisection_;
    // Witnesses: flat joint values (RealVectorStateSpace) or states.
    mutable std::vector<double> witnessValues_;
    mutable std::vector<double> witnessExtent_;
    mutable StateList witnessStates_{si_};
    mutable std::size_t witnessCount_ = 0;
    bool realVector_ = false;
    bool discreteValidator_ = false;
    unsigned int dimension_ = 0;
    unsigned int probeStride_ = kProbeStride;
    double segment_ = 0.0;
    double jointStep_ = 0.0;
    double fineSpacing_ = 0.0;
    double fineRadius_ = 0.0;
    double thinScale_ = 1.0;
    double thickest_ = 0.0;  // longest colliding run seen
};

}  // namespace pathlab::planners::bezier
