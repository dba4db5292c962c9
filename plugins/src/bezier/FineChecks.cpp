#include "FineChecks.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ob = ompl::base;

namespace pathlab::planners::bezier
{

FineChecks::FineChecks(const ob::SpaceInformation *si, const BezierSettings &settings,
                       const ob::PlannerTerminationCondition &ptc, BezierStats &stats)
  : si_(si), settings_(settings), ptc_(ptc), stats_(stats)
{
    const ob::StateSpacePtr &ss = si_->getStateSpace();
    segment_ = ss->getLongestValidSegmentLength();
    jointStep_ = std::max(1e-12, 0.999 * std::min(1.0, std::max(1e-3, settings_.resolution)) * segment_ /
                                     std::max(1u, ss->getValidSegmentCountFactor()));
    fineSpacing_ = segment_ / std::max(1u, settings_.checkSubsteps);
    probe_ = scratch_.push();
    describer_ = dynamic_cast<const CollisionDescriber *>(si_->getStateValidityChecker().get());
    certifier_ = dynamic_cast<const ValidityCertifier *>(si_->getStateValidityChecker().get());
    if (!settings_.certify || !certifier_ || !(certifier_->certifiedRadius() > 0.0))
        certifier_ = nullptr;
    realVector_ = ss->getType() == ob::STATE_SPACE_REAL_VECTOR;
    // OMPL's, or a subclass of it (PathLab's adds a cancel check): a subclass of DiscreteMotionValidator is
    // taken to check a one-step motion by its end state, as OMPL's does. An exact-type test missed
    // PathLab's, and Bezier then checked every probed node twice on the arm (18 % of its checks).
    discreteValidator_ = dynamic_cast<const ob::DiscreteMotionValidator *>(si_->getMotionValidator().get()) != nullptr;
    dimension_ = si_->getStateDimension();
    fineRadius_ = std::max(0.0, settings_.fineRadius) * segment_;
}

bool FineChecks::fineInterior(const ob::State *a, const ob::State *b) const
{
    const auto n = static_cast<unsigned int>(std::ceil(si_->distance(a, b) / fineSpacing_));
    for (unsigned int j = 1; j < n; ++j)
    {
        si_->getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(n), probe_);
        ++stats_.fineChecks;
        if (!valid(probe_))
        {
            addWitness(probe_);
            return false;
        }
    }
    return true;
}

bool FineChecks::linesValid(const StatePair *motions, std::size_t count, unsigned int stride, std::size_t *failed) const
{
    bisection_.clear();
    for (std::size_t index = 0; index < count; ++index)
    {
        const auto &[a, b] = motions[index];
        const unsigned int nd = si_->getStateSpace()->validSegmentCount(a, b);
        const unsigned int last = (nd - 1) / stride;  // probed states stride·1 … stride·last
        if (last >= 1)
            bisection_.push_back({static_cast<unsigned int>(index), 1u, last, nd});
    }
    for (std::size_t head = 0; head < bisection_.size(); ++head)
    {
        const Interval x = bisection_[head];
        const auto &[a, b] = motions[x.motion];
        const unsigned int mid = (x.lo + x.hi) / 2;
        si_->getStateSpace()->interpolate(a, b, static_cast<double>(mid * stride) / static_cast<double>(x.count),
                                          probe_);
        if (!valid(probe_))
        {
            addWitness(probe_);
            if (failed)
                *failed = x.motion;
            return false;
        }
        if (x.lo < mid)
            bisection_.push_back({x.motion, x.lo, mid - 1, x.count});
        if (x.hi > mid)
            bisection_.push_back({x.motion, mid + 1, x.hi, x.count});
        if ((head & 15) == 15 && ptc_)
            return false;
    }
    return true;
}

void FineChecks::addWitness(const ob::State *state, double extent) const
{
    if (!fineChecksOn() || settings_.fineChecks != 1 || witnessCount_ >= kMaxWitnesses)
        return;
    ++witnessCount_;
    witnessExtent_.push_back(extent);
    if (realVector_)
    {
        const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        witnessValues_.insert(witnessValues_.end(), v, v + dimension_);
    }
    else
        witnessStates_.push(state);
}

double FineChecks::witnessDistance(const ob::State *state) const
{
    double best = kInf;
    if (realVector_)
    {
        const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        for (std::size_t k = 0, w = 0; k < witnessValues_.size(); k += dimension_, ++w)
        {
            const double reach = best + witnessExtent_[w];  // a farther witness cannot improve
            const double reach2 = reach * reach;
            double d2 = 0.0;
            for (unsigned int j = 0; j < dimension_ && d2 < reach2; ++j)
            {
                const double x = v[j] - witnessValues_[k + j];
                d2 += x * x;
            }
            if (d2 < reach2)
                best = std::sqrt(d2) - witnessExtent_[w];
        }
        return best;
    }
    for (std::size_t w = 0; w < witnessStates_.size(); ++w)
        best = std::min(best, si_->distance(state, witnessStates_[w]) - witnessExtent_[w]);
    return best;
}

std::size_t FineChecks::fineVerify(const ob::State *start, Trace &t, bool everywhere) const
{
    if (!fineChecksOn())
        return kNone;
    everywhere = everywhere || settings_.fineChecks >= 2 || witnessCount_ >= kMaxWitnesses;
    t.fine.resize(t.states.size(), 0);
    t.certified.resize(t.states.size(), 0);
    const bool byCertificate = certifier_ && settings_.fineChecks < 2;
    bool prevCertified = false;
    if (byCertificate)
    {
        ++stats_.checks;
        prevCertified = certifier_->certify(start) == ValidityCertifier::Certainty::Certified;
    }
    const double reach = byCertificate ? 2.0 * certifier_->certifiedRadius() : 0.0;
    const ob::State *prev = start;
    const ob::State *anchor = nullptr;  // states within `slack` of it are farther than fine_radius from
    double slack = -1.0;                // every witness (triangle inequality)
    for (std::size_t i = 0; i < t.states.size(); ++i)
    {
        const ob::State *s = t.states[i];
        if (!t.fine[i])
        {
            bool need = everywhere;
            if (byCertificate)
                need = !(prevCertified && t.certified[i] && si_->distance(prev, s) <= reach);
            else if (!need && witnessCount_ > 0 && !(anchor && si_->distance(anchor, s) < slack))
            {
                const double d = witnessDistance(s);
                need = d <= fineRadius_ * thinScale_;
                anchor = s;
                slack = d - fineRadius_ * thinScale_;
            }
            if (need)
            {
                if (ptc_)  // a step's fine checks cost check_substeps − 1 checks: ask every time
                {
                    t.timedOut = true;
                    t.complete = false;
                    return i;
                }
                if (!fineInterior(prev, s))
                {
                    t.failAt(i);
                    return i;
                }
                t.fine[i] = 1;
            }
        }
        prevCertified = t.certified[i] != 0;
        prev = s;
    }
    return kNone;
}

void FineChecks::learnObstacleThickness(double length)
{
    probeStride_ = static_cast<unsigned int>(std::clamp(std::lround(0.25 * length / segment_), 2L, 16L));
    if (length <= thickest_)
        return;
    thickest_ = length;
    thinScale_ = std::pow(std::min(1.0, kThinRun * segment_ / thickest_), 2.0);
}

}  // namespace pathlab::planners::bezier
