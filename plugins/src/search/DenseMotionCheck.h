#pragma once
/// @file
/// The dense motion check AStar and WorkspaceAStar put their returned paths (and, in a second search, every edge)
/// through: checkMotion() plus isValid() at a spacing check_substeps times finer than the space's longest valid
/// segment, the way PathLab (and any careful user) re-checks a returned path (private header).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "pathlab/planners/ExactMotionValidator.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace pathlab::planners::search
{

/// A motion check at `substeps` times the space's resolution: SpaceInformation::checkMotion(a, b), then
/// isValid() at the interior points a + (b − a)·j/n, n = ⌈|ab| / (L / substeps)⌉, L the space's longest valid
/// segment. OMPL's DiscreteMotionValidator samples a motion every L, so a segment that grazes an obstacle corner
/// (a Theta* shortcut, a tightened bend, a lattice diagonal) can pass it and still be found in collision by a
/// re-check at a finer step; PathLab re-checks every path at L / 10 exactly this way (same n, same fractions,
/// same interpolation), so with substeps 10 a path that passes here passes there. substeps 1 is checkMotion()
/// alone, and so is any substeps with an ExactMotionValidator. When the validity checker is a ValidityCertifier and
/// the motion validator a DiscreteMotionValidator (whose samples certificates subsume):
/// - with a coarseRadius(), a motion without dense samples probes checkMotion()'s samples, and a probe certified
///   coarse vouches for the samples within that radius (motionByCoarseProbes());
/// - with a certifiedRadius() of at least half a step, the dense check certifies checkMotion()'s states instead
///   of checking them, and samples densely only the steps without a certificate at both ends;
/// - with both, stretches between coarse-certified states at most twice the coarse radius apart need nothing
///   more, and only the other stretches are certified step by step (denseByCoarseAndFine());
/// - with a coarseRadius() alone, a dense motion is first tried with coarse certificates at points at most twice
///   that radius apart: if every one is certified, every state on the motion is valid.
/// Either way the answer is what checkMotion() and the dense samples would give, for a fraction of the checks.
/// Not thread-safe (one probe state); the owner calls release() before the space information goes.
class DenseMotionCheck
{
public:
    DenseMotionCheck() = default;
    DenseMotionCheck(const DenseMotionCheck &) = delete;
    DenseMotionCheck &operator=(const DenseMotionCheck &) = delete;

    ~DenseMotionCheck()
    {
        release();
    }

    /// Prepares for @p si (kept as a raw pointer: the owner outlives the check) at @p substeps.
    void reset(const ompl::base::SpaceInformation *si, unsigned int substeps)
    {
        if (si != si_)
            release();
        si_ = si;
        substeps_ = std::max(1U, substeps);
        // An exact motion validator leaves nothing between its answers for denser samples to find.
        if (dynamic_cast<const ExactMotionValidator *>(si->getMotionValidator().get()) != nullptr)
            substeps_ = 1;
        spacing_ = si->getStateSpace()->getLongestValidSegmentLength() / static_cast<double>(substeps_);
        if (probe_ == nullptr)
            probe_ = si->allocState();
        certifier_ = dynamic_cast<const ValidityCertifier *>(si->getStateValidityChecker().get());
        if (dynamic_cast<const ompl::base::DiscreteMotionValidator *>(si->getMotionValidator().get()) == nullptr)
            certifier_ = nullptr;
        fine_ = certifier_ != nullptr ? certifier_->certifiedRadius() : 0.0;
        coarse_ = certifier_ != nullptr ? certifier_->coarseRadius() : 0.0;
        if (!(fine_ > 0.0) || !std::isfinite(fine_))
            fine_ = 0.0;
        if (!(coarse_ > 0.0) || !std::isfinite(coarse_))
            coarse_ = 0.0;
        if (fine_ == 0.0 && coarse_ == 0.0)
            certifier_ = nullptr;
        backoff_ = pause_ = 0;
    }

    void release()
    {
        if (probe_ != nullptr && si_ != nullptr)
            si_->freeState(probe_);
        probe_ = nullptr;
    }

    unsigned int substeps() const
    {
        return substeps_;
    }

    /// Distance between the dense samples (L / substeps).
    double spacing() const
    {
        return spacing_;
    }

    /// The dense interior samples only (checkMotion() not called).
    bool interiorValid(const ompl::base::State *a, const ompl::base::State *b) const
    {
        if (substeps_ <= 1)
            return true;
        const double n = std::ceil(si_->distance(a, b) / spacing_);
        if (!(n < 4.0e9))
            return false;  // not finite, or more samples than a counter holds: treat as invalid
        const auto count = static_cast<unsigned int>(n);
        for (unsigned int j = 1; j < count; ++j)
        {
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(count), probe_);
            if (!si_->isValid(probe_))
                return false;
        }
        return true;
    }

    /// checkMotion(a, b), then the dense interior samples.
    bool valid(const ompl::base::State *a, const ompl::base::State *b) const
    {
        return motion(a, b, true);
    }

    /// checkMotion(a, b), and when @p dense the dense interior samples. Without them, through coarse probes
    /// where the validity checker gives coarse certificates; with them, unless coarse certificates show the
    /// whole motion valid first, by certificates where the validity checker gives them.
    bool motion(const ompl::base::State *a, const ompl::base::State *b, bool dense) const
    {
        if (!dense || substeps_ <= 1)
            return coarse_ > 0.0 ? motionByCoarseProbes(a, b) : si_->checkMotion(a, b);
        if (coarse_ >= fine_ && fine_ > 0.0)
            return denseByCoarseAndFine(a, b);
        if (certified(a, b))
            return true;
        if (fine_ > 0.0)
            return denseByCertificates(a, b);
        return si_->checkMotion(a, b) && interiorValid(a, b);
    }

private:
    /// checkMotion(a, b)'s answer through coarse probes. Its samples k/n (k = 1..n, n the valid segment count)
    /// are probed b first and then in bisection order, as DiscreteMotionValidator does, so a collision mid-way
    /// is found early. A probe certified coarse covers every sample within coarseRadius() of it; a valid one
    /// covers itself. Every sample is checked or covered, so the answer is checkMotion()'s. A probe is a plain
    /// isValid(), which costs less (the 5250's grown check costs ~1.4 plain ones), where a certificate would
    /// cover nothing more (a single sample left) or rarely holds: between two probes that were valid but not
    /// certified, where the robot is near something.
    bool motionByCoarseProbes(const ompl::base::State *a, const ompl::base::State *b) const
    {
        const unsigned int n = std::max(1U, si_->getStateSpace()->validSegmentCount(a, b));
        const double spacing = si_->distance(a, b) / static_cast<double>(n);
        // Samples within the radius on either side; the margin keeps one exactly on the ball's rim out of it
        // whatever the interpolation's rounding.
        const double reachSamples =
            spacing > 0.0 ? std::floor(coarse_ / spacing * (1.0 - 1e-9)) : static_cast<double>(n);
        if (!(reachSamples >= 1.0))
            return si_->checkMotion(a, b);  // a coarse ball would cover no other sample
        const auto reach = static_cast<unsigned int>(std::min(reachSamples, static_cast<double>(n)));
        intervals_.clear();
        intervals_.push_back({1U, n, true, true});
        for (std::size_t head = 0; head < intervals_.size(); ++head)
        {
            const ProbeInterval iv = intervals_[head];
            const unsigned int k = head == 0 ? iv.hi : iv.lo + (iv.hi - iv.lo) / 2;
            const ompl::base::State *p = b;
            if (k != n)
            {
                si_->getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(n), probe_);
                p = probe_;
            }
            ValidityCertifier::Certainty c = ValidityCertifier::Certainty::Valid;
            if (iv.hi > iv.lo && (iv.leftCertified || iv.rightCertified))
                c = certifier_->certifyCoarseOrCheck(p);
            else if (!si_->isValid(p))
                c = ValidityCertifier::Certainty::Invalid;
            if (c == ValidityCertifier::Certainty::Invalid)
                return false;
            const bool certifiedProbe = c == ValidityCertifier::Certainty::Certified;
            const unsigned int cover = certifiedProbe ? reach : 0U;
            if (k > iv.lo + cover)
                intervals_.push_back({iv.lo, k - cover - 1, iv.leftCertified, certifiedProbe});
            if (k + cover < iv.hi)
                intervals_.push_back({k + cover + 1, iv.hi, certifiedProbe, iv.rightCertified});
        }
        return true;
    }

    /// checkMotion(a, b) and the dense interior samples, with the same answer, through certify(): each of
    /// checkMotion()'s states (a too) is certified instead of checked, and a step whose two ends are certified
    /// is valid all along (it is at most twice the radius long), so only the dense samples of the other steps
    /// are checked. Every sample of the plain check is then either checked or inside a certified ball: the
    /// answer is the same, for about one check per step instead of substeps in the open.
    bool denseByCertificates(const ompl::base::State *a, const ompl::base::State *b) const
    {
        const double d = si_->distance(a, b);
        const unsigned int steps = std::max(1U, si_->getStateSpace()->validSegmentCount(a, b));
        const double n = std::ceil(d / spacing_);
        if (!(d <= 2.0 * fine_ * static_cast<double>(steps)) || !(n < 4.0e9))
            return si_->checkMotion(a, b) && interiorValid(a, b);  // steps too long for the balls (or not finite)
        const auto count = static_cast<std::uint64_t>(n);
        bool previous = certifier_->certify(a) == ValidityCertifier::Certainty::Certified;
        for (unsigned int k = 1; k <= steps; ++k)
        {
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(steps), probe_);
            const ValidityCertifier::Certainty end = certifier_->certify(probe_);
            if (end == ValidityCertifier::Certainty::Invalid)
                return false;
            const bool certifiedEnd = end == ValidityCertifier::Certainty::Certified;
            if (!(previous && certifiedEnd))
            {
                // The dense samples j/count in this step: (k-1)/steps < j/count <= k/steps, b excluded.
                const std::uint64_t first = (k - 1) * count / steps + 1;
                const std::uint64_t last = std::min(count - 1, k * count / steps);
                for (std::uint64_t j = first; j <= last; ++j)
                {
                    si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(count),
                                                      probe_);
                    if (!si_->isValid(probe_))
                        return false;
                }
            }
            previous = certifiedEnd;
        }
        return true;
    }

    /// checkMotion(a, b) and the dense samples, with the same answer, through both kinds of certificate. Coarse
    /// ones are tried at every q-th of checkMotion()'s states (q steps: at most twice the coarse radius), so a
    /// stretch between two coarse-certified states is valid all along. Each other stretch is checked as
    /// denseByCertificates() checks a whole motion: its states certified (fine), and the dense samples of its
    /// steps without a certificate at both ends. A motion that grazes an obstacle over a few steps is then
    /// sampled densely there only, not along its whole length. Where a coarse certificate fails, the next 1, 2,
    /// 4 or 8 are not tried (as in certified()): in clutter they rarely hold.
    bool denseByCoarseAndFine(const ompl::base::State *a, const ompl::base::State *b) const
    {
        using C = ValidityCertifier::Certainty;
        const double d = si_->distance(a, b);
        const unsigned int steps = std::max(1U, si_->getStateSpace()->validSegmentCount(a, b));
        const double n = std::ceil(d / spacing_);
        if (!(d <= 2.0 * fine_ * static_cast<double>(steps)) || !(n < 4.0e9))
            return si_->checkMotion(a, b) && interiorValid(a, b);  // steps too long for the balls (or not finite)
        const double stepLength = d / static_cast<double>(steps);
        // Steps per stretch; the margin keeps the midpoint of a stretch inside both balls whatever the rounding.
        const double perStretch =
            stepLength > 0.0 ? std::floor(2.0 * coarse_ / stepLength * (1.0 - 1e-9)) : static_cast<double>(steps);
        if (!(perStretch >= 2.0))
            return denseByCertificates(a, b);  // a coarse ball would vouch for no more than fine ones do
        // A coarse-certified state is certified (fine) too: coarseRadius() >= certifiedRadius() (motion()).
        const auto q = static_cast<unsigned int>(std::min(perStretch, static_cast<double>(steps)));
        const auto count = static_cast<std::uint64_t>(n);
        auto at = [&](unsigned int k) -> const ompl::base::State *
        {
            if (k == 0)
                return a;
            if (k == steps)
                return b;
            si_->getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(steps), probe_);
            return probe_;
        };
        // Positions along the motion in steps (state k at k) and the balls' radii in steps, less a margin that
        // keeps a sample on a ball's rim out of it whatever the rounding.
        const double coarseReach = coarse_ / stepLength * (1.0 - 1e-9);
        const double fineReach = fine_ / stepLength * (1.0 - 1e-9);
        // The dense samples j/count of step k, (k-1)/steps < j/count < k/steps, outside the balls: those up to
        // `left` and from `right` on are covered.
        auto denseStepValid = [&](unsigned int k, double left, double right)
        {
            const std::uint64_t first = (k - 1) * count / steps + 1;
            const std::uint64_t last = std::min(count - 1, static_cast<std::uint64_t>(k) * count / steps);
            for (std::uint64_t j = first; j <= last; ++j)
            {
                const double x = static_cast<double>(j) * static_cast<double>(steps) / static_cast<double>(count);
                if (x <= left || x >= right)
                    continue;
                si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(count), probe_);
                if (!si_->isValid(probe_))
                    return false;
            }
            return true;
        };
        // A coarse certificate at state k, unless paused. a's validity is not part of the answer.
        auto coarseAt = [&](unsigned int k, C &answer)
        {
            if (pause_ > 0)
            {
                --pause_;
                return false;
            }
            answer = certifier_->certifyCoarseOrCheck(at(k));
            if (answer == C::Certified)
            {
                backoff_ = 0;
                return true;
            }
            pause_ = backoff_ = std::min(8U, std::max(1U, 2 * backoff_));
            return false;
        };
        // Every position up to `left` is covered by the balls of the certified states before it.
        C answer = C::Valid;
        bool startCoarse = coarseAt(0, answer);  // the current stretch starts at a coarse-certified state
        double left = startCoarse ? coarseReach : 0.0;
        for (unsigned int s = 0; s < steps;)
        {
            const unsigned int e = std::min(steps, s + q);
            answer = C::Valid;
            const bool endCoarse = coarseAt(e, answer);
            if (answer == C::Invalid)
                return false;
            if (!(startCoarse && endCoarse))
            {
                if (s == 0 && !startCoarse && certifier_->certify(a) == C::Certified)
                    left = fineReach;
                // From `fromRight` on, the stretch is covered by the coarse ball at e.
                const double fromRight =
                    endCoarse ? static_cast<double>(e) - coarseReach : std::numeric_limits<double>::infinity();
                for (unsigned int k = s + 1; k <= e; ++k)
                {
                    const auto position = static_cast<double>(k);
                    bool certifiedHere = false;
                    if (position > left && position < fromRight)
                    {
                        const C c = certifier_->certify(at(k));
                        if (c == C::Invalid)
                            return false;
                        certifiedHere = c == C::Certified;
                    }
                    if (!denseStepValid(k, left, certifiedHere ? std::min(fromRight, position - fineReach) : fromRight))
                        return false;
                    if (certifiedHere)
                        left = std::max(left, position + fineReach);
                }
            }
            if (endCoarse)
                left = std::max(left, static_cast<double>(e) + coarseReach);
            startCoarse = endCoarse;
            s = e;
        }
        return true;
    }

    /// Every state from a to b valid by coarse certificates. Where they fail (clutter) the next 1, 2, 4 or 8
    /// motions skip the attempt, so it costs little where it rarely succeeds.
    bool certified(const ompl::base::State *a, const ompl::base::State *b) const
    {
        if (coarse_ == 0.0)
            return false;
        if (pause_ > 0)
        {
            --pause_;
            return false;
        }
        const double n = std::max(1.0, std::ceil(si_->distance(a, b) / (2.0 * coarse_)));
        if (!(n < 1.0e6))
            return false;
        const auto count = static_cast<unsigned int>(n);
        for (unsigned int k = 0; k <= count; ++k)
        {
            const ompl::base::State *p = k == 0 ? a : k == count ? b : probe_;
            if (p == probe_)
                si_->getStateSpace()->interpolate(a, b, static_cast<double>(k) / n, probe_);
            if (!certifier_->certifyCoarse(p))
            {
                pause_ = backoff_ = std::min(8U, std::max(1U, 2 * backoff_));
                return false;
            }
        }
        backoff_ = 0;
        return true;
    }

    const ompl::base::SpaceInformation *si_{nullptr};
    ompl::base::State *probe_{nullptr};
    unsigned int substeps_{1};
    double spacing_{1.0};
    const ValidityCertifier *certifier_{nullptr};
    double fine_{0.0};  // the certifier's certifiedRadius(), 0 when it has none
    double coarse_{0.0};
    mutable unsigned int backoff_{0};
    mutable unsigned int pause_{0};
    struct ProbeInterval
    {
        unsigned int lo, hi;
        bool leftCertified, rightCertified;  // the probes just outside it were certified (a counts as certified)
    };
    mutable std::vector<ProbeInterval> intervals_;  // motionByCoarseProbes()' queue
};

}  // namespace pathlab::planners::search
