// DenseMotionCheck (plugins/src/search/DenseMotionCheck.h, private): the motion check AStar and WorkspaceAStar put their
// paths through. With a ValidityCertifier it certifies checkMotion()'s states instead of checking them and
// samples densely only the steps without a certificate at both ends, and without dense samples it lets coarse
// certificates vouch for the samples near them; its answers must be exactly those of the plain check
// (checkMotion() and the dense samples), which this test computes on its own, sample by sample.

#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "search/DenseMotionCheck.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace ob = ompl::base;
using pathlab::planners::ValidityCertifier;
using pathlab::planners::search::DenseMotionCheck;

namespace
{

struct Disc
{
    double x, y, r;
};

/// Discs in the plane, with exact certificates: a point is certified when every disc is at least the radius
/// away. Counts every isValid(), certify() and certifyCoarse() call.
class DiscChecker : public ob::StateValidityChecker, public ValidityCertifier
{
public:
    DiscChecker(const ob::SpaceInformationPtr &si, std::vector<Disc> discs, double radius, double coarse)
      : ob::StateValidityChecker(si), discs_(std::move(discs)), radius_(radius), coarse_(coarse)
    {
    }

    bool isValid(const ob::State *s) const override
    {
        ++calls;
        return si_->satisfiesBounds(s) && clearance(s) > 0.0;
    }
    double clearance(const ob::State *s) const override
    {
        const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        double c = std::numeric_limits<double>::infinity();
        for (const Disc &d : discs_)
            c = std::min(c, std::hypot(v[0] - d.x, v[1] - d.y) - d.r);
        return c;
    }
    double certifiedRadius() const override
    {
        return radius_;
    }
    Certainty certify(const ob::State *s) const override
    {
        ++calls;
        if (!si_->satisfiesBounds(s) || !(clearance(s) > 0.0))
            return Certainty::Invalid;
        return clearance(s) > radius_ ? Certainty::Certified : Certainty::Valid;
    }
    double coarseRadius() const override
    {
        return coarse_;
    }
    bool certifyCoarse(const ob::State *s) const override
    {
        ++calls;
        return coarse_ > 0.0 && si_->satisfiesBounds(s) && clearance(s) > coarse_;
    }
    /// One call, as PathLab's checker answers in one pass; or, with onePass off, the interface's default.
    Certainty certifyCoarseOrCheck(const ob::State *s) const override
    {
        if (!onePass)
            return ValidityCertifier::certifyCoarseOrCheck(s);
        ++calls;
        if (!si_->satisfiesBounds(s) || !(clearance(s) > 0.0))
            return Certainty::Invalid;
        return coarse_ > 0.0 && clearance(s) > coarse_ ? Certainty::Certified : Certainty::Valid;
    }

    mutable std::size_t calls = 0;
    bool onePass = true;

private:
    std::vector<Disc> discs_;
    double radius_;
    double coarse_;
};

struct Plane
{
    ob::SpaceInformationPtr si;
    std::shared_ptr<DiscChecker> checker;
};

/// The 10 x 10 plane checked every 0.04 of its diagonal (steps of 0.57), with @p discs, or without them 12
/// random discs a quarter to half a step wide: the step samples miss many a disc the dense ones hit.
Plane makePlane(double certifiedFraction, double coarseFraction, std::vector<Disc> discs = {})
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 10.0);
    Plane p;
    p.si = std::make_shared<ob::SpaceInformation>(space);
    p.si->setStateValidityCheckingResolution(0.04);
    const double step = 0.04 * space->getMaximumExtent();
    if (discs.empty())
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> at(1.0, 9.0);
        for (int i = 0; i < 12; ++i)
            discs.push_back({at(rng), at(rng), 0.07 + 0.02 * i});
    }
    p.checker = std::make_shared<DiscChecker>(p.si, discs, certifiedFraction * step, coarseFraction * step);
    p.si->setStateValidityChecker(p.checker);
    p.si->setup();
    return p;
}

/// The plain check, written out: checkMotion()'s states b and a + (b - a)·k/steps, then (substeps > 1) the
/// dense interior states a + (b - a)·j/n, n = ⌈|ab| / (step / substeps)⌉. @p onlyDense: valid at checkMotion()'s
/// states, invalid at a dense one; @p onlyInterior: valid at b, invalid at one of checkMotion()'s other states.
bool plainDense(const ob::SpaceInformation &si, const ob::State *a, const ob::State *b, unsigned int substeps,
                bool &onlyDense, bool &onlyInterior)
{
    onlyDense = onlyInterior = false;
    const unsigned int steps = std::max(1U, si.getStateSpace()->validSegmentCount(a, b));
    ob::State *probe = si.allocState();
    bool valid = si.getStateValidityChecker()->isValid(b);
    for (unsigned int k = 1; valid && k < steps; ++k)
    {
        si.getStateSpace()->interpolate(a, b, static_cast<double>(k) / static_cast<double>(steps), probe);
        valid = si.getStateValidityChecker()->isValid(probe);
        onlyInterior = !valid;
    }
    if (valid && substeps > 1)
    {
        const double spacing = si.getStateSpace()->getLongestValidSegmentLength() / substeps;
        const auto n = static_cast<unsigned int>(std::ceil(si.distance(a, b) / spacing));
        for (unsigned int j = 1; valid && j < n; ++j)
        {
            si.getStateSpace()->interpolate(a, b, static_cast<double>(j) / static_cast<double>(n), probe);
            valid = si.getStateValidityChecker()->isValid(probe);
        }
        onlyDense = !valid;
    }
    si.freeState(probe);
    return valid;
}

struct Tally
{
    int motions = 0, valid = 0, onlyDense = 0, onlyInterior = 0, disagreements = 0;
    std::size_t certifiedCalls = 0, plainCalls = 0;
};

/// Random motions checked by DenseMotionCheck::motion(a, b, denseSamples) and by the plain check, which asks
/// for the dense samples only with denseSamples.
Tally compare(const Plane &p, unsigned int substeps, int motions, double maxLength, bool denseSamples = true)
{
    DenseMotionCheck dense;
    dense.reset(p.si.get(), substeps);
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> at(0.0, 10.0);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    ob::State *a = p.si->allocState();
    ob::State *b = p.si->allocState();
    Tally t;
    while (t.motions < motions)
    {
        auto *va = a->as<ob::RealVectorStateSpace::StateType>()->values;
        auto *vb = b->as<ob::RealVectorStateSpace::StateType>()->values;
        va[0] = at(rng);
        va[1] = at(rng);
        const double length = maxLength * std::abs(unit(rng));
        const double angle = M_PI * unit(rng);
        vb[0] = va[0] + length * std::cos(angle);
        vb[1] = va[1] + length * std::sin(angle);
        if (!p.checker->isValid(a) || !p.si->satisfiesBounds(b))
            continue;
        ++t.motions;
        p.checker->calls = 0;
        bool onlyDense = false;
        bool onlyInterior = false;
        const bool expected = plainDense(*p.si, a, b, denseSamples ? substeps : 1U, onlyDense, onlyInterior);
        t.plainCalls += p.checker->calls;
        p.checker->calls = 0;
        const bool got = dense.motion(a, b, denseSamples);
        t.certifiedCalls += p.checker->calls;
        t.valid += expected ? 1 : 0;
        t.onlyDense += onlyDense ? 1 : 0;
        t.onlyInterior += onlyInterior ? 1 : 0;
        if (got != expected)
        {
            ++t.disagreements;
            ADD_FAILURE() << "motion (" << va[0] << ", " << va[1] << ") -> (" << vb[0] << ", " << vb[1]
                          << "): dense check says " << got << ", the samples say " << expected;
        }
    }
    dense.release();
    p.si->freeState(a);
    p.si->freeState(b);
    return t;
}

}  // namespace

TEST(DenseMotionCheck, CertificatesGiveThePlainChecksAnswersForFewerChecks)
{
    // 4,000 random motions up to 3 units long (up to 6 steps) among 12 discs: the check with certificates at
    // half a step (and coarse ones at two steps) answers exactly as checkMotion() plus the samples at a tenth
    // of a step, including the motions only the dense samples find in collision.
    const Plane plane = makePlane(0.5, 2.0);
    const Tally t = compare(plane, 10, 4000, 3.0);
    std::cout << t.motions << " motions, " << t.valid << " valid, " << t.onlyDense
              << " invalid only at the dense samples; checks: " << t.certifiedCalls << " with certificates, "
              << t.plainCalls << " plain\n";
    EXPECT_EQ(t.disagreements, 0);
    EXPECT_GT(t.valid, 1000);
    EXPECT_GT(t.onlyDense, 20) << "too few grazing motions for the test to tell a wrong dense check";
    EXPECT_LT(t.certifiedCalls * 3, t.plainCalls);
}

TEST(DenseMotionCheck, WithoutCoarseCertificatesTheFineOnesStillDecide)
{
    // certify() alone (no coarse radius): every step is certified or sampled; the same answers.
    const Plane plane = makePlane(0.5, 0.0);
    const Tally t = compare(plane, 10, 2000, 3.0);
    EXPECT_EQ(t.disagreements, 0);
    EXPECT_GT(t.onlyDense, 10);
    EXPECT_LT(t.certifiedCalls * 2, t.plainCalls);
}

TEST(DenseMotionCheck, BallsTooSmallForAStepFallBackToThePlainCheck)
{
    // Certificates at a quarter of a step cannot vouch for a step between two of them: the check samples
    // everything, as without certificates, and still agrees.
    const Plane plane = makePlane(0.25, 0.0);
    const Tally t = compare(plane, 10, 1000, 3.0);
    EXPECT_EQ(t.disagreements, 0);
    EXPECT_GE(t.certifiedCalls, t.plainCalls * 9 / 10);
}

TEST(DenseMotionCheck, CoarseProbesGiveCheckMotionsAnswerForFewerChecks)
{
    // Without dense samples the check is checkMotion()'s, probed through coarse certificates (two steps): 4,000
    // random motions up to 8 units long (up to 15 steps) get exactly checkMotion()'s answers, including the
    // motions that fail only at an interior sample a coarse ball next to it must not cover.
    const Plane plane = makePlane(0.5, 2.0);
    const Tally t = compare(plane, 10, 4000, 8.0, false);
    std::cout << t.motions << " motions, " << t.valid << " valid, " << t.onlyInterior
              << " invalid only inside; checks: " << t.certifiedCalls << " by coarse probes, " << t.plainCalls
              << " plain\n";
    EXPECT_EQ(t.disagreements, 0);
    EXPECT_GT(t.valid, 1000);
    EXPECT_GT(t.onlyInterior, 100) << "too few motions failing inside for the test to tell a wrong cover";
    EXPECT_LT(t.certifiedCalls * 10, t.plainCalls * 7);
}

TEST(DenseMotionCheck, CoarseProbesThroughTheInterfacesDefaultAgreeToo)
{
    // A certifier that implements certifyCoarse() but not certifyCoarseOrCheck() gets the interface's default
    // (certifyCoarse(), then certify()): the same answers, at up to two checks per probe.
    const Plane plane = makePlane(0.5, 2.0);
    plane.checker->onePass = false;
    const Tally t = compare(plane, 10, 2000, 8.0, false);
    EXPECT_EQ(t.disagreements, 0);
    EXPECT_GT(t.onlyInterior, 50);
    EXPECT_LT(t.certifiedCalls, t.plainCalls);
}

TEST(DenseMotionCheck, LongMotionsAreSampledDenselyOnlyWhereTheyGraze)
{
    // Motions up to 20 units (35 steps) among the discs: most pass some disc closely over a few steps only.
    // With coarse certificates beside the fine ones, stretches between coarse-certified states need nothing
    // more and only the rest is certified step by step, and a certified state's ball vouches for the dense
    // samples near it even when the other end of its step has none. The answers are still exactly the plain
    // check's, for fewer checks than the fine certificates alone take on the same motions.
    const Plane both = makePlane(0.5, 2.0);
    const Tally t = compare(both, 10, 3000, 20.0);
    const Plane fineOnly = makePlane(0.5, 0.0);
    const Tally f = compare(fineOnly, 10, 3000, 20.0);
    std::cout << t.motions << " motions, " << t.valid << " valid, " << t.onlyDense
              << " invalid only at the dense samples; checks: " << t.certifiedCalls << " with both certificates, "
              << f.certifiedCalls << " with fine ones alone, " << t.plainCalls << " plain\n";
    EXPECT_EQ(t.disagreements, 0);
    EXPECT_EQ(f.disagreements, 0);
    EXPECT_GT(t.valid, 500);
    EXPECT_GT(t.onlyDense, 20) << "too few grazing motions for the test to tell a wrong cover";
    EXPECT_LT(t.certifiedCalls * 10, f.certifiedCalls * 9);  // 29,608 against 37,345 when written
}

TEST(DenseMotionCheck, ACoarseBallVouchesForNoMoreThanItsRadius)
{
    // A motion of 8 steps along y = 5; a disc 0.07 steps wide centred 6.15 steps along, so that state 4 is
    // coarse-certified (2.08 steps clear, the radius is 2.002) and state 8 is not. Dense samples lie every 0.1
    // step: the ones at 6.1 and 6.2 are in the disc, just past the coarse ball of state 4 (which ends at 6.002).
    // The check must sample them; a ball taken even 0.3 steps too wide skips both and calls the motion valid.
    const double step = 0.04 * std::hypot(10.0, 10.0);
    const double stepLength = 0.999 * step;
    const Plane p = makePlane(0.5, 2.0, {{1.0 + 6.15 * stepLength, 5.0, 0.07 * stepLength}});
    ob::State *a = p.si->allocState();
    ob::State *b = p.si->allocState();
    a->as<ob::RealVectorStateSpace::StateType>()->values[0] = 1.0;
    a->as<ob::RealVectorStateSpace::StateType>()->values[1] = 5.0;
    b->as<ob::RealVectorStateSpace::StateType>()->values[0] = 1.0 + 8.0 * stepLength;
    b->as<ob::RealVectorStateSpace::StateType>()->values[1] = 5.0;
    ASSERT_EQ(p.si->getStateSpace()->validSegmentCount(a, b), 8U);
    bool onlyDense = false;
    bool onlyInterior = false;
    EXPECT_FALSE(plainDense(*p.si, a, b, 10, onlyDense, onlyInterior));
    EXPECT_TRUE(onlyDense);
    EXPECT_TRUE(p.si->checkMotion(a, b));
    DenseMotionCheck dense;
    dense.reset(p.si.get(), 10);
    EXPECT_FALSE(dense.motion(a, b, true));
    EXPECT_FALSE(dense.motion(b, a, true));
    dense.release();
    p.si->freeState(a);
    p.si->freeState(b);
}
