// The Bezier planner as a third-party OMPL program uses it: OMPL + the plugin library only.
#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <limits>
#include <cstdlib>
#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using pathlab::planners::Bezier;
using pathlab::planners::BezierCurve;
using pathlab::planners::BezierFailureKind;
using pathlab::planners::BezierMethod;
using pathlab::planners::CollisionDescriber;
using pathlab::planners::ToolKinematics;

namespace
{

// Fixed seed before any OMPL random generator exists (static initialisation runs before main());
// PATHLAB_TEST_SEED overrides it to try other seeds.
const bool kSeeded = []
{
    const char *seed = std::getenv("PATHLAB_TEST_SEED");
    ompl::RNG::setSeed(seed ? static_cast<std::uint_fast32_t>(std::stoul(seed)) : 20240611u);
    return true;
}();

Eigen::VectorXd valuesOf(const ob::State *s, unsigned int dim)
{
    return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, dim);
}

void setValues(ob::State *s, const Eigen::VectorXd &v)
{
    Eigen::Map<Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, v.size()) = v;
}

struct Sphere
{
    Eigen::VectorXd center;
    double radius;
    std::string name;
};
struct Box
{
    Eigen::VectorXd low, high;
    std::string name;
};

/// Points in R^d against spheres and axis-aligned boxes; names what a state hits.
class SceneChecker : public ob::StateValidityChecker, public CollisionDescriber
{
public:
    SceneChecker(const ob::SpaceInformationPtr &si, std::vector<Sphere> spheres, std::vector<Box> boxes)
      : ob::StateValidityChecker(si)
      , spheres_(std::move(spheres))
      , boxes_(std::move(boxes))
      , dim_(si->getStateDimension())
    {
    }
    bool isValid(const ob::State *state) const override
    {
        const Eigen::VectorXd p = valuesOf(state, dim_);
        for (const auto &s : spheres_)
            if ((p - s.center).norm() < s.radius)
                return false;
        for (const auto &b : boxes_)
            if ((p.array() > b.low.array()).all() && (p.array() < b.high.array()).all())
                return false;
        return true;
    }
    const std::vector<Sphere> &spheres() const
    {
        return spheres_;
    }
    const std::vector<Box> &boxes() const
    {
        return boxes_;
    }
    std::string describeCollision(const ob::State *state) const override
    {
        const Eigen::VectorXd p = valuesOf(state, dim_);
        std::string names;
        for (const auto &s : spheres_)
            if ((p - s.center).norm() < s.radius)
                names += (names.empty() ? "" : ", ") + s.name;
        for (const auto &b : boxes_)
            if ((p.array() > b.low.array()).all() && (p.array() < b.high.array()).all())
                names += (names.empty() ? "" : ", ") + b.name;
        return names;
    }

protected:
    std::vector<Sphere> spheres_;
    std::vector<Box> boxes_;
    unsigned int dim_;
};

/// SceneChecker that certifies exactly: a state is certified when every obstacle is at least the radius away
/// (distance to a sphere's surface, to a box). With @p never it certifies nothing (radius still > 0).
class CertifyingSceneChecker : public SceneChecker, public pathlab::planners::ValidityCertifier
{
public:
    CertifyingSceneChecker(const ob::SpaceInformationPtr &si, std::vector<Sphere> spheres, std::vector<Box> boxes,
                           double radius, bool never = false, double coarseRadius = 0.0)
      : SceneChecker(si, std::move(spheres), std::move(boxes)), radius_(radius), coarse_(coarseRadius), never_(never)
    {
    }
    double certifiedRadius() const override
    {
        return radius_;
    }
    double coarseRadius() const override
    {
        return coarse_;
    }
    bool certifyCoarse(const ob::State *state) const override
    {
        ++coarseCalls;
        return !never_ && clear(state, coarse_);
    }
    /// Every obstacle at least @p r away.
    bool clear(const ob::State *state, double r) const
    {
        const Eigen::VectorXd p = valuesOf(state, dim_);
        for (const auto &s : spheres_)
            if ((p - s.center).norm() - s.radius < r)
                return false;
        for (const auto &b : boxes_)
            if ((b.low - p).cwiseMax(p - b.high).cwiseMax(0.0).norm() < r)
                return false;
        return true;
    }
    Certainty certify(const ob::State *state) const override
    {
        ++calls;
        if (!isValid(state))
            return Certainty::Invalid;
        return !never_ && clear(state, radius_) ? Certainty::Certified : Certainty::Valid;
    }
    mutable std::size_t calls = 0;
    mutable std::size_t coarseCalls = 0;

private:
    double radius_;
    double coarse_;
    bool never_;
};

struct Problem
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    Eigen::VectorXd start, goal;
};

Problem makeProblem(unsigned int dim, double lo, double hi, std::vector<Sphere> spheres, std::vector<Box> boxes,
                    const Eigen::VectorXd &start, const Eigen::VectorXd &goal, double resolution = 0.005)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
    space->setBounds(lo, hi);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<SceneChecker>(si, std::move(spheres), std::move(boxes)));
    si->setStateValidityCheckingResolution(resolution);
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(space), g(space);
    setValues(s.get(), start);
    setValues(g.get(), goal);
    pdef->setStartAndGoalStates(s, g);
    return {si, pdef, start, goal};
}

/// Independent re-check: every straight segment sampled at a tenth of the planner's resolution (the
/// space's longest valid segment), with our own interpolation; ends at the start and the goal; bounds.
::testing::AssertionResult recheck(const Problem &p, const og::PathGeometric &path, double factor = 10.0)
{
    const unsigned int dim = p.si->getStateDimension();
    if (path.getStateCount() < 2)
        return ::testing::AssertionFailure() << "path has " << path.getStateCount() << " states";
    if ((valuesOf(path.getState(0), dim) - p.start).norm() > 1e-9)
        return ::testing::AssertionFailure() << "path does not begin at the start";
    if ((valuesOf(path.getState(path.getStateCount() - 1), dim) - p.goal).norm() > 1e-9)
        return ::testing::AssertionFailure() << "path does not end at the goal";
    const double fine = p.si->getStateSpace()->getLongestValidSegmentLength() / factor;
    auto *checker = p.si->getStateValidityChecker().get();
    ob::ScopedState<> probe(p.si->getStateSpace());
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const Eigen::VectorXd a = valuesOf(path.getState(i), dim);
        const Eigen::VectorXd b = valuesOf(path.getState(i + 1), dim);
        const auto n = static_cast<int>(std::ceil((b - a).norm() / fine));
        for (int k = 0; k <= std::max(1, n); ++k)
        {
            setValues(probe.get(), a + (b - a) * (static_cast<double>(k) / std::max(1, n)));
            if (!p.si->satisfiesBounds(probe.get()) || !checker->isValid(probe.get()))
                return ::testing::AssertionFailure() << "segment " << i << " invalid at " << k << "/" << n;
        }
        if (!p.si->checkMotion(path.getState(i), path.getState(i + 1)))
            return ::testing::AssertionFailure() << "checkMotion rejects segment " << i;
    }
    return ::testing::AssertionSuccess();
}

template <typename P>
og::PathGeometric solutionOf(const P &p)
{
    return *std::static_pointer_cast<og::PathGeometric>(p.pdef->getSolutionPath());
}

/// Random cluttered scene in the unit cube: spheres and boxes, start near the origin corner, goal near the
/// opposite one, both free.
Problem randomScene(unsigned int seed)
{
    std::mt19937 gen(1000 + seed);
    const unsigned int dim = seed % 2 == 0 ? 2 : 3;
    std::uniform_real_distribution<double> where(0.1, 0.9), radius(0.04, 0.12), half(0.03, 0.1), corner(0.0, 0.15);
    std::vector<Sphere> spheres;
    std::vector<Box> boxes;
    const int count = dim == 2 ? 12 : 18;
    for (int i = 0; i < count; ++i)
    {
        Eigen::VectorXd c(dim);
        for (unsigned int k = 0; k < dim; ++k)
            c[k] = where(gen);
        if (i % 2 == 0)
            spheres.push_back({c, radius(gen), "sphere " + std::to_string(i)});
        else
        {
            Eigen::VectorXd h(dim);
            for (unsigned int k = 0; k < dim; ++k)
                h[k] = half(gen);
            boxes.push_back({c - h, c + h, "box " + std::to_string(i)});
        }
    }
    auto freePoint = [&](bool nearOrigin)
    {
        for (;;)
        {
            Eigen::VectorXd q(dim);
            for (unsigned int k = 0; k < dim; ++k)
                q[k] = nearOrigin ? corner(gen) : 1.0 - corner(gen);
            bool free = true;
            for (const auto &s : spheres)
                free = free && (q - s.center).norm() >= s.radius + 0.01;
            for (const auto &b : boxes)
                free = free && !((q.array() > b.low.array() - 0.01).all() && (q.array() < b.high.array() + 0.01).all());
            if (free)
                return q;
        }
    };
    const Eigen::VectorXd start = freePoint(true);
    const Eigen::VectorXd goal = freePoint(false);
    return makeProblem(dim, 0.0, 1.0, std::move(spheres), std::move(boxes), start, goal);
}

ob::PlannerStatus solveFor(ob::Planner &planner, double seconds)
{
    return planner.solve(ob::timedPlannerTerminationCondition(seconds));
}

/// A failure that logs and benchmark statistics can name: ABORT where OMPL's asString() names it, else TIMEOUT
/// (OMPL 1.5 prints ABORT as "Unknown status"). The reason itself is in lastFailure().
::testing::AssertionResult isNamedFailure(const ob::PlannerStatus &status)
{
    if (status != ob::PlannerStatus::ABORT && status != ob::PlannerStatus::TIMEOUT)
        return ::testing::AssertionFailure() << "status " << status.asString();
    if (status.asString() == ob::PlannerStatus(ob::PlannerStatus::UNKNOWN).asString())
        return ::testing::AssertionFailure() << "the status prints as \"" << status.asString() << "\"";
    return ::testing::AssertionSuccess();
}

// ---- A planar two-link arm (unit links) with analytic inverse kinematics, for workspace curves ---------

class TwoLinkArm : public ToolKinematics
{
public:
    unsigned int workspaceDimension() const override
    {
        return 2;
    }
    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const auto *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
        return {std::cos(q[0]) + std::cos(q[0] + q[1]), std::sin(q[0]) + std::sin(q[0] + q[1]), 0.0};
    }
    bool inverse(const Eigen::Vector3d &p, const ob::State *seed, ob::State *result) const override
    {
        const double c2 = (p.head<2>().squaredNorm() - 2.0) / 2.0;
        if (c2 < -1.0 - 1e-12 || c2 > 1.0 + 1e-12)
            return false;
        const double t2 = std::acos(std::min(1.0, std::max(-1.0, c2)));
        double best[2] = {0, 0};
        double bestDistance = std::numeric_limits<double>::infinity();
        for (double sign : {1.0, -1.0})
        {
            const double q2 = sign * t2;
            double q1 = std::atan2(p.y(), p.x()) - std::atan2(std::sin(q2), 1.0 + std::cos(q2));
            q1 = std::remainder(q1, 2.0 * M_PI);  // into [−π, π]
            double d = sign > 0 ? 0.0 : 1.0;      // without a seed: elbow "+" branch
            if (seed)
            {
                const auto *s = seed->as<ob::RealVectorStateSpace::StateType>()->values;
                d = std::hypot(q1 - s[0], q2 - s[1]);
            }
            if (d < bestDistance)
            {
                bestDistance = d;
                best[0] = q1;
                best[1] = q2;
            }
        }
        auto *r = result->as<ob::RealVectorStateSpace::StateType>()->values;
        r[0] = best[0];
        r[1] = best[1];
        return true;
    }
};

/// Both links (segments) against circles in the plane.
class ArmChecker : public ob::StateValidityChecker, public CollisionDescriber
{
public:
    ArmChecker(const ob::SpaceInformationPtr &si, std::vector<Sphere> circles)
      : ob::StateValidityChecker(si), circles_(std::move(circles))
    {
    }
    bool isValid(const ob::State *state) const override
    {
        return describeCollision(state).empty();
    }
    std::string describeCollision(const ob::State *state) const override
    {
        const auto *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
        const Eigen::Vector2d base(0, 0);
        const Eigen::Vector2d elbow(std::cos(q[0]), std::sin(q[0]));
        const Eigen::Vector2d tool = elbow + Eigen::Vector2d(std::cos(q[0] + q[1]), std::sin(q[0] + q[1]));
        std::string names;
        for (const auto &c : circles_)
        {
            const Eigen::Vector2d center = c.center.head<2>();
            if (segmentDistance(base, elbow, center) < c.radius || segmentDistance(elbow, tool, center) < c.radius)
                names += (names.empty() ? "" : ", ") + c.name;
        }
        return names;
    }

private:
    static double segmentDistance(const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
    {
        const Eigen::Vector2d ab = b - a;
        const double t = std::min(1.0, std::max(0.0, (p - a).dot(ab) / ab.squaredNorm()));
        return (a + t * ab - p).norm();
    }
    std::vector<Sphere> circles_;
};

struct ArmProblem
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    std::shared_ptr<TwoLinkArm> arm;
    Eigen::Vector2d startTool, goalTool;
};

ArmProblem makeArmProblem(std::vector<Sphere> circles, const Eigen::Vector2d &startTool,
                          const Eigen::Vector2d &goalTool)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-M_PI, M_PI);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<ArmChecker>(si, std::move(circles)));
    si->setStateValidityCheckingResolution(0.002);
    si->setup();
    auto arm = std::make_shared<TwoLinkArm>();
    ob::ScopedState<> s(space), g(space);
    EXPECT_TRUE(arm->inverse(Eigen::Vector3d(startTool.x(), startTool.y(), 0), nullptr, s.get()));
    EXPECT_TRUE(arm->inverse(Eigen::Vector3d(goalTool.x(), goalTool.y(), 0), s.get(), g.get()));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(s, g, 1e-9);
    return {si, pdef, arm, startTool, goalTool};
}

::testing::AssertionResult recheckArm(const ArmProblem &p, const og::PathGeometric &path)
{
    const double fine = p.si->getStateSpace()->getLongestValidSegmentLength() / 10.0;
    ob::ScopedState<> probe(p.si->getStateSpace());
    if ((p.arm->forward(path.getState(0)).head<2>() - p.startTool).norm() > 1e-9)
        return ::testing::AssertionFailure() << "does not start at the start";
    if (!p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)))
        return ::testing::AssertionFailure() << "does not reach the goal";
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const Eigen::VectorXd a = valuesOf(path.getState(i), 2);
        const Eigen::VectorXd b = valuesOf(path.getState(i + 1), 2);
        const auto n = static_cast<int>(std::ceil((b - a).norm() / fine));
        for (int k = 0; k <= std::max(1, n); ++k)
        {
            setValues(probe.get(), a + (b - a) * (static_cast<double>(k) / std::max(1, n)));
            if (!p.si->isValid(probe.get()) || !p.si->satisfiesBounds(probe.get()))
                return ::testing::AssertionFailure() << "segment " << i << " invalid";
        }
        if (!p.si->checkMotion(path.getState(i), path.getState(i + 1)))
            return ::testing::AssertionFailure() << "checkMotion rejects segment " << i;
    }
    return ::testing::AssertionSuccess();
}

}  // namespace

// ---- Planning (default) mode on random cluttered scenes -----------------------------------------------

TEST(BezierPlanner, RandomClutteredScenesGiveValidPaths)
{
    // N = 100 scenes (50 in 2D, 50 in 3D), fixed seeds. Bound: every scene solved within 2 s and every
    // returned path valid at a tenth of the planner's resolution.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    int single = 0;
    int piecewise = 0;
    int coarseGrazing = 0;
    for (unsigned int seed = 0; seed < 100; ++seed)
    {
        const Problem p = randomScene(seed);
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        planner.setup();
        const ob::PlannerStatus status = solveFor(planner, 2.0);
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION)
            << "scene " << seed << ": " << planner.lastFailure().message;
        const og::PathGeometric path = solutionOf(p);
        EXPECT_TRUE(recheck(p, path)) << "scene " << seed << " method " << static_cast<int>(planner.lastStats().method);
        // Densified: every segment is one validity check of checkMotion().
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            ASSERT_LE(p.si->distance(path.getState(i), path.getState(i + 1)),
                      p.si->getStateSpace()->getLongestValidSegmentLength() * (1 + 1e-9));
        // Piecewise curves are C2 at every join.
        const auto &curve = planner.lastCurve();
        for (std::size_t j = 0; j + 1 < curve.segmentCount(); ++j)
            ASSERT_GE(curve.continuityAt(j, 2, 1e-7), 2) << "scene " << seed << " join " << j;
        (planner.lastStats().method == BezierMethod::SingleCurve ? single : piecewise)++;

        // With check_substeps = 1 the planner relies on checkMotion() alone: its paths are valid at the space's
        // resolution (PathGeometric::check()), but may graze obstacles between those samples.
        p.pdef->clearSolutionPaths();
        Bezier coarse(p.si);
        coarse.setProblemDefinition(p.pdef);
        coarse.setCheckSubsteps(1);
        ASSERT_EQ(solveFor(coarse, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << seed;
        og::PathGeometric coarsePath = solutionOf(p);
        EXPECT_TRUE(coarsePath.check()) << "scene " << seed;
        coarseGrazing += recheck(p, coarsePath) ? 0 : 1;
    }
    std::cout << "single curve: " << single << ", piecewise: " << piecewise
              << "; with check_substeps = 1, paths failing the 10x re-check: " << coarseGrazing << "/100\n";
}

TEST(BezierPlanner, CertifiedNodesLeaveFineChecksToTheStepsNearContacts)
{
    // The 100 random scenes again, with a validity checker that is also a ValidityCertifier (exact balls of
    // half the space's longest valid segment). Every step of a returned path is then either certified at both
    // ends, so free along its whole length, or fine-checked: the paths pass a 10x re-check, and fine checks go
    // to the few steps near contacts. A checker that certifies nothing gets fine checks on every step.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::size_t fineCertified = 0, fineNever = 0, statesCertified = 0;
    for (unsigned int seed = 0; seed < 100; ++seed)
    {
        for (const bool never : {false, true})
        {
            Problem p = randomScene(seed);
            const auto *plain = dynamic_cast<const SceneChecker *>(p.si->getStateValidityChecker().get());
            ASSERT_NE(plain, nullptr);
            auto certifying = std::make_shared<CertifyingSceneChecker>(
                p.si, plain->spheres(), plain->boxes(), 0.5 * p.si->getStateSpace()->getLongestValidSegmentLength(),
                never);
            p.si->setStateValidityChecker(certifying);
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setup();
            ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << seed;
            const og::PathGeometric path = solutionOf(p);
            EXPECT_TRUE(recheck(p, path)) << "scene " << seed << (never ? " (nothing certified)" : "");
            EXPECT_GT(certifying->calls, 0u);
            const std::size_t fine = planner.lastStats().fineChecks;
            if (never)
            {
                // Every step of the path has had its interior points at check_substeps times the resolution
                // checked (and other curves' steps may have had theirs).
                const double spacing = p.si->getStateSpace()->getLongestValidSegmentLength() /
                                       static_cast<double>(planner.getCheckSubsteps());
                std::size_t interior = 0;
                for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
                    interior += static_cast<std::size_t>(
                                    std::ceil(p.si->distance(path.getState(i), path.getState(i + 1)) / spacing)) -
                                1;
                EXPECT_GE(fine, interior) << "scene " << seed;
                fineNever += fine;
            }
            else
            {
                fineCertified += fine;
                statesCertified += path.getStateCount();
            }
        }
    }
    std::cout << "fine checks: " << fineCertified << " with certificates (" << statesCertified << " path states), "
              << fineNever << " without\n";
    EXPECT_LT(fineCertified * 4, fineNever);

    // certify=0: the certifier is never asked.
    Problem p = randomScene(3);
    const auto *plain = dynamic_cast<const SceneChecker *>(p.si->getStateValidityChecker().get());
    auto certifying = std::make_shared<CertifyingSceneChecker>(p.si, plain->spheres(), plain->boxes(), 0.001);
    p.si->setStateValidityChecker(certifying);
    Bezier planner(p.si);
    planner.params().setParam("certify", "0");
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(certifying->calls, 0u);
}

TEST(BezierPlanner, CoarseCertificatesSkipWholeStretches)
{
    // With a coarse radius of two segments as well, stretches of four nodes between coarse-certified ends
    // need no checks; every path still passes the 10x re-check. Each pair of runs draws the same random numbers
    // (OMPL reseeded before each planner, hence no log: OMPL reports re-seeding after start as an error).
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    std::size_t checksFine = 0, checksCoarse = 0, coarseCalls = 0;
    for (unsigned int seed = 0; seed < 100; ++seed)
        for (const bool coarse : {false, true})
        {
            ompl::RNG::setSeed(5000 + seed);
            Problem p = randomScene(seed);
            const auto *plain = dynamic_cast<const SceneChecker *>(p.si->getStateValidityChecker().get());
            ASSERT_NE(plain, nullptr);
            const double segment = p.si->getStateSpace()->getLongestValidSegmentLength();
            auto certifying = std::make_shared<CertifyingSceneChecker>(
                p.si, plain->spheres(), plain->boxes(), 0.5 * segment, false, coarse ? 2.0 * segment : 0.0);
            p.si->setStateValidityChecker(certifying);
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << seed;
            EXPECT_TRUE(recheck(p, solutionOf(p))) << "scene " << seed << (coarse ? " (coarse)" : "");
            (coarse ? checksCoarse : checksFine) += planner.lastStats().checks;
            if (coarse)
                coarseCalls += certifying->coarseCalls;
            else
                EXPECT_EQ(certifying->coarseCalls, 0u);
        }
    std::cout << "cluttered scenes, checks: " << checksFine << " with fine certificates, " << checksCoarse
              << " with coarse ones too (" << coarseCalls << " coarse)\n";
    EXPECT_GT(coarseCalls, 0u);
    // In clutter, where coarse balls rarely fit, trying them costs little.
    EXPECT_LT(checksCoarse, checksFine + checksFine / 50);

    // In open space they save most checks: one obstacle in the way, a sphere in the unit square.
    std::size_t open[2] = {0, 0};
    for (const bool coarse : {false, true})
    {
        ompl::RNG::setSeed(77);
        Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.15, "ball"}}, {},
                                Eigen::Vector2d(0.05, 0.45), Eigen::Vector2d(0.95, 0.55));
        const double segment = p.si->getStateSpace()->getLongestValidSegmentLength();
        p.si->setStateValidityChecker(std::make_shared<CertifyingSceneChecker>(
            p.si, std::vector<Sphere>{{Eigen::Vector2d(0.5, 0.5), 0.15, "ball"}}, std::vector<Box>{}, 0.5 * segment,
            false, coarse ? 2.0 * segment : 0.0));
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(recheck(p, solutionOf(p)));
        open[coarse ? 1 : 0] = planner.lastStats().checks;
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::cout << "one obstacle, checks: " << open[0] << " with fine certificates, " << open[1] << " with coarse ones\n";
    EXPECT_LT(open[1] * 3, open[0] * 2);  // a third fewer at least
}

TEST(BezierPlanner, FreeSpaceIsTheStraightCurve)
{
    const Problem p = makeProblem(3, 0.0, 1.0, {}, {}, Eigen::Vector3d(0.1, 0.2, 0.3), Eigen::Vector3d(0.9, 0.8, 0.7));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner.lastStats().method, BezierMethod::SingleCurve);
    EXPECT_EQ(planner.lastCurve().segment(0).degree(), 1u);
    EXPECT_TRUE(recheck(p, solutionOf(p)));
}

TEST(BezierPlanner, OneObstacleIsAvoidedByShapingOneCurve)
{
    // A ball on the straight line: one curve bent around it should do. Randomised, so N = 50 solves; bound:
    // every path valid, and at least 45 of them (90 %) a single curve (measured: ~99 %).
    const Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.15, "ball"}}, {},
                                  Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    int single = 0;
    for (int run = 0; run < 50; ++run)
    {
        planner.clear();
        p.pdef->clearSolutionPaths();
        ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(recheck(p, solutionOf(p)));
        if (planner.lastStats().method == BezierMethod::SingleCurve)
        {
            ++single;
            EXPECT_GE(planner.lastCurve().segment(0).degree(), 2u);
        }
    }
    EXPECT_GE(single, 45);
}

TEST(BezierPlanner, PaperAStarLayoutsAreSolved)
{
    // The paper's planar A* cases: start (0, 0), bounds [0, 100]², walls 2 units thick.
    // A wall of thickness 2 as a chain of radius-1 spheres (a capsule), which also covers the diagonal ones.
    auto wall =
        [](std::vector<Sphere> &out, const Eigen::Vector2d &a, const Eigen::Vector2d &b, const std::string &name)
    {
        const int n = static_cast<int>(std::ceil((b - a).norm() / 0.5));
        for (int i = 0; i <= n; ++i)
            out.push_back({a + (b - a) * (static_cast<double>(i) / n), 1.0, name});
    };
    struct Case
    {
        std::vector<Sphere> walls;
        Eigen::Vector2d goal;
    };
    std::vector<Case> cases(3);
    wall(cases[0].walls, {20, 40}, {40, 20}, "wall 1");
    wall(cases[0].walls, {20, 50}, {60, 50}, "wall 2");
    cases[0].goal = {70, 60};
    wall(cases[1].walls, {20, 10}, {20, 50}, "wall 1");
    wall(cases[1].walls, {20, 10}, {50, 10}, "wall 2");
    cases[1].goal = {40, 30};
    wall(cases[2].walls, {30, 60}, {50, 10}, "wall 1");
    cases[2].goal = {60, 40};
    for (std::size_t c = 0; c < cases.size(); ++c)
    {
        const Problem p = makeProblem(2, 0.0, 100.0, cases[c].walls, {}, Eigen::Vector2d(0, 0), cases[c].goal);
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << "case " << c + 1;
        EXPECT_TRUE(recheck(p, solutionOf(p))) << "case " << c + 1;
    }
}

// ---- The paper's mode ----------------------------------------------------------------------------------

TEST(BezierPaperMode, CurveCrossingAnObstacleIsReportedWithItsInterval)
{
    // P(λ) = (0.1 + 0.8λ)(1, 1): a straight quadratic through the box [0.4, 0.6]², which it enters at
    // 0.1 + 0.8λ = 0.4 (λ = 0.375) and leaves at 0.1 + 0.8λ = 0.6 (λ = 0.625).
    const Problem p =
        makeProblem(2, 0.0, 1.0, {}, {{Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.6), "box 'center'"}},
                    Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.9, 0.9)});
    EXPECT_TRUE(isNamedFailure(solveFor(planner, 1.0)));
    EXPECT_FALSE(p.pdef->hasSolution());
    const auto &failure = planner.lastFailure();
    ASSERT_EQ(failure.kind, BezierFailureKind::Collision);
    ASSERT_EQ(failure.issues.size(), 1u);
    EXPECT_NEAR(failure.issues[0].lambdaBegin, 0.375, 1e-6);
    EXPECT_NEAR(failure.issues[0].lambdaEnd, 0.625, 1e-6);
    EXPECT_EQ(failure.issues[0].obstacle, "box 'center'");
    // The interval, then the describer's own words in brackets (nothing added to them).
    EXPECT_NE(failure.message.find("collision for lambda in ["), std::string::npos) << failure.message;
    EXPECT_NE(failure.message.find(" (box 'center')"), std::string::npos) << failure.message;
    EXPECT_EQ(failure.message.find("hits"), std::string::npos) << failure.message;
    // The failing curve stays visible in the planner data, its colliding nodes tagged.
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    std::size_t invalid = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        invalid += data.getVertex(i).getTag() == Bezier::kInvalidNodeTag ? 1 : 0;
    EXPECT_GT(invalid, 0u);
}

TEST(BezierPaperMode, FreeCurveIsReturnedNodeByNode)
{
    // P0 (0.1, 0.1), P1 (0.9, 0.1), P2 (0.9, 0.9): x = 0.1 + 1.6λ − 0.8λ², y = 0.1 + 0.8λ²; where
    // y ∈ [0.4, 0.6] (λ ∈ [0.61, 0.79]) x > 0.77, so the curve passes right of the box.
    const Problem p = makeProblem(2, 0.0, 1.0, {}, {{Eigen::Vector2d(0.4, 0.4), Eigen::Vector2d(0.6, 0.6), "box"}},
                                  Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    const std::vector<Eigen::VectorXd> cp{Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.1),
                                          Eigen::Vector2d(0.9, 0.9)};
    planner.setControlPoints(cp);
    planner.setNodes(50);
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(planner.lastFailure().failed());
    const og::PathGeometric path = solutionOf(p);
    EXPECT_GE(path.getStateCount(), 50u);
    EXPECT_TRUE(recheck(p, path));
    // Every state is a point of the paper's curve: x and y satisfy the parametric equations for one λ.
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        const Eigen::VectorXd q = valuesOf(path.getState(i), 2);
        const double lambda = std::sqrt(std::max(0.0, (q.y() - 0.1) / 0.8));
        EXPECT_NEAR(q.x(), 0.1 + 1.6 * lambda - 0.8 * lambda * lambda, 1e-9);
    }
    EXPECT_EQ(planner.lastStats().method, BezierMethod::PaperCurve);
}

TEST(BezierPaperMode, PaperTablesInMillimetres)
{
    // Tables 1–3 as points of R³ (mm): free space → the curves are returned; with a sphere at P(0.5) the
    // planner reports a collision around λ = 0.5.
    const std::vector<std::vector<Eigen::VectorXd>> tables = {
        {Eigen::Vector3d(262.5, 80, 130), Eigen::Vector3d(302.5, 180, 180), Eigen::Vector3d(162.5, 230, 130),
         Eigen::Vector3d(362.5, 280, 280)},
        {Eigen::Vector3d(180, 80, 130), Eigen::Vector3d(180, 230, 330), Eigen::Vector3d(330, 280, 230),
         Eigen::Vector3d(330, 330, 430), Eigen::Vector3d(180, 380, 430)},
        {Eigen::Vector3d(330, 80, 110), Eigen::Vector3d(80, 130, 230), Eigen::Vector3d(230, 230, 330),
         Eigen::Vector3d(330, 280, 380), Eigen::Vector3d(130, 330, 280), Eigen::Vector3d(230, 380, 255)}};
    for (std::size_t c = 0; c < tables.size(); ++c)
    {
        const BezierCurve curve(tables[c]);
        {
            const Problem p = makeProblem(3, 0.0, 500.0, {}, {}, tables[c].front(), tables[c].back());
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setControlPoints(tables[c]);
            ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << "case " << c + 1;
            EXPECT_TRUE(recheck(p, solutionOf(p)));
        }
        {
            const Problem p = makeProblem(3, 0.0, 500.0, {{curve.evaluate(0.5), 20.0, "obstacle"}}, {},
                                          tables[c].front(), tables[c].back());
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setControlPoints(tables[c]);
            EXPECT_TRUE(isNamedFailure(solveFor(planner, 1.0)));
            ASSERT_EQ(planner.lastFailure().issues.size(), 1u) << "case " << c + 1;
            const auto &issue = planner.lastFailure().issues[0];
            EXPECT_EQ(issue.kind, BezierFailureKind::Collision);
            EXPECT_LT(issue.lambdaBegin, 0.5);
            EXPECT_GT(issue.lambdaEnd, 0.5);
            // The interval ends are on the sphere's surface (bisection to 1e-9 in λ).
            EXPECT_NEAR((curve.evaluate(issue.lambdaBegin) - curve.evaluate(0.5)).norm(), 20.0, 1e-3);
            EXPECT_NEAR((curve.evaluate(issue.lambdaEnd) - curve.evaluate(0.5)).norm(), 20.0, 1e-3);
        }
    }
}

TEST(BezierPaperMode, StartMismatchAndBadInputAreReported)
{
    const Problem p = makeProblem(2, 0.0, 1.0, {}, {}, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setControlPoints({Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(0.9, 0.9)});
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::INVALID_START);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::StartMismatch);
    planner.setControlPoints({Eigen::Vector3d(0.1, 0.1, 0.0), Eigen::Vector3d(0.9, 0.9, 0.0)});
    EXPECT_TRUE(isNamedFailure(solveFor(planner, 1.0)));
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::InvalidInput);
    planner.setControlPoints({Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.5, 0.9)});
    EXPECT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::GoalMismatch);
}

// ---- Workspace curves through tool kinematics ------------------------------------------------------------

TEST(BezierWorkspace, PaperCurvesThroughTheArmKinematics)
{
    const Eigen::Vector2d s(1.2, -0.8), g(1.2, 0.8);
    const ArmProblem p = makeArmProblem({{Eigen::Vector2d(1.6, 0.0), 0.15, "post"}}, s, g);
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setToolKinematics(p.arm);

    // Free: P1 (1.0, 0) keeps the tool at x ≤ 1.2 (P(0.5) = (S + 2P1 + G)/4 = (1.1, 0)), the links within
    // radius 1.2 of the base, and the post at radius 1.45 or more.
    planner.setControlPoints({s, Eigen::Vector2d(1.0, 0.0), g});
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION) << planner.lastFailure().message;
    const og::PathGeometric path = solutionOf(p);
    EXPECT_TRUE(recheckArm(p, path));
    const BezierCurve curve({s, Eigen::Vector2d(1.0, 0.0), g});
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
    {
        // The tool is on the curve: x(λ) = 1.2 − 0.4λ(1−λ), y(λ) = −0.8 + 1.6λ.
        const Eigen::Vector2d t = p.arm->forward(path.getState(i)).head<2>();
        const double lambda = (t.y() + 0.8) / 1.6;
        EXPECT_NEAR(t.x(), 1.2 - 0.4 * lambda * (1 - lambda), 1e-9);
    }
    // Branch continuity: no joint jumps between consecutive states.
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        EXPECT_LE(p.si->distance(path.getState(i), path.getState(i + 1)),
                  p.si->getStateSpace()->getLongestValidSegmentLength() * (1 + 1e-9));

    // Through the post: P1 (2.0, 0) puts P(0.5) = (1.6, 0) at the post's centre.
    planner.setControlPoints({s, Eigen::Vector2d(2.0, 0.0), g});
    EXPECT_TRUE(isNamedFailure(solveFor(planner, 1.0)));
    ASSERT_FALSE(planner.lastFailure().issues.empty());
    const auto &hit = planner.lastFailure().issues.front();
    EXPECT_EQ(hit.kind, BezierFailureKind::Collision);
    EXPECT_LT(hit.lambdaBegin, 0.5);
    EXPECT_GT(hit.lambdaEnd, 0.5);
    EXPECT_EQ(hit.obstacle, "post");
}

TEST(BezierWorkspace, UnreachableToolPointsAreReported)
{
    // P1 (3, 0) gives P(0.5) = (2.1, 0), beyond the arm's reach of 2; reach is lost where |P(λ)| = 2.
    const Eigen::Vector2d s(1.2, -0.8), g(1.2, 0.8);
    const ArmProblem p = makeArmProblem({}, s, g);
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setToolKinematics(p.arm);
    planner.setControlPoints({s, Eigen::Vector2d(3.0, 0.0), g});
    EXPECT_TRUE(isNamedFailure(solveFor(planner, 1.0)));
    ASSERT_EQ(planner.lastFailure().issues.size(), 1u) << planner.lastFailure().message;
    const auto &issue = planner.lastFailure().issues[0];
    EXPECT_EQ(issue.kind, BezierFailureKind::Unreachable);
    const BezierCurve curve({s, Eigen::Vector2d(3.0, 0.0), g});
    EXPECT_NEAR(curve.evaluate(issue.lambdaBegin).norm(), 2.0, 1e-6);
    EXPECT_NEAR(curve.evaluate(issue.lambdaEnd).norm(), 2.0, 1e-6);
    EXPECT_NEAR(issue.lambdaBegin + issue.lambdaEnd, 1.0, 1e-6);  // the curve is symmetric about λ = 0.5
}

TEST(BezierWorkspace, PlansAroundAnObstacleInTheWorkspace)
{
    const Eigen::Vector2d s(1.2, -0.8), g(1.2, 0.8);
    const ArmProblem p = makeArmProblem({{Eigen::Vector2d(1.25, 0.0), 0.2, "post"}}, s, g);
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setToolKinematics(p.arm);
    ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION) << planner.lastFailure().message;
    EXPECT_TRUE(planner.lastCurveInWorkspace());
    EXPECT_TRUE(recheckArm(p, solutionOf(p)));
}

// ---- Smoothing, termination, life cycle ----------------------------------------------------------------

TEST(BezierSmoothing, JaggedPathBecomesAValidC2Curve)
{
    const Problem p = makeProblem(2, 0.0, 1.0, {{Eigen::Vector2d(0.5, 0.5), 0.2, "ball"}},
                                  {{Eigen::Vector2d(0.15, 0.55), Eigen::Vector2d(0.3, 0.95), "box"}},
                                  Eigen::Vector2d(0.05, 0.05), Eigen::Vector2d(0.95, 0.95));
    // A jagged path: RRT-Connect with a short range, no simplification.
    auto rrt = std::make_shared<og::RRTConnect>(p.si);
    rrt->setRange(0.05);
    rrt->setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(*rrt, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric jagged = solutionOf(p);
    ASSERT_GT(jagged.getStateCount(), 10u);

    for (bool shortcut : {true, false})
    {
        Bezier planner(p.si);
        planner.setShortcut(shortcut);
        og::PathGeometric smooth(p.si);
        ASSERT_EQ(planner.smoothPath(jagged, smooth, 1.0), ob::PlannerStatus::EXACT_SOLUTION)
            << planner.lastFailure().message;
        EXPECT_TRUE(recheck(p, smooth)) << "shortcut " << shortcut;
        EXPECT_EQ(planner.lastStats().method, BezierMethod::Smoothing);
        const auto &curve = planner.lastCurve();
        ASSERT_GT(curve.segmentCount(), 0u);
        for (std::size_t j = 0; j + 1 < curve.segmentCount(); ++j)
            EXPECT_GE(curve.continuityAt(j, 2, 1e-7), 2);
    }
}

TEST(BezierPlanner, TerminationConditionIsHonoured)
{
    // Only the start and the goal are valid: nothing can be found, and a 0.1 s solve must end by 0.2 s.
    class OnlyEnds : public ob::StateValidityChecker
    {
    public:
        OnlyEnds(const ob::SpaceInformationPtr &si, Eigen::VectorXd a, Eigen::VectorXd b)
          : ob::StateValidityChecker(si), a_(std::move(a)), b_(std::move(b))
        {
        }
        bool isValid(const ob::State *s) const override
        {
            const Eigen::VectorXd q = valuesOf(s, 2);
            return (q - a_).norm() < 1e-12 || (q - b_).norm() < 1e-12;
        }

    private:
        Eigen::VectorXd a_, b_;
    };
    Problem p = makeProblem(2, 0.0, 1.0, {}, {}, Eigen::Vector2d(0.1, 0.1), Eigen::Vector2d(0.9, 0.9));
    p.si->setStateValidityChecker(std::make_shared<OnlyEnds>(p.si, p.start, p.goal));
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    const auto t0 = std::chrono::steady_clock::now();
    const ob::PlannerStatus status = planner.solve(ob::timedPlannerTerminationCondition(0.1));
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(elapsed, 0.2 * PATHLAB_TEST_TIME_SCALE);
    EXPECT_EQ(planner.lastFailure().kind, BezierFailureKind::Timeout);
}

TEST(BezierPlanner, SolveClearSolveAndPlannerData)
{
    const Problem p = randomScene(4);
    Bezier planner(p.si);
    planner.setProblemDefinition(p.pdef);
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(p.si);
    planner.getPlannerData(data);
    EXPECT_GT(data.numVertices(), 2u);
    EXPECT_GT(data.numEdges(), 1u);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    {
        // The curve's nodes are the returned path's states, in order, from its start to its goal (asked twice:
        // the planner builds them once and keeps them for PlannerData's pointers).
        const og::PathGeometric path = solutionOf(p);
        ob::PlannerData again(p.si);
        planner.getPlannerData(again);
        for (const ob::PlannerData *d : {&data, &again})
        {
            std::vector<const ob::State *> nodes;
            for (unsigned int v = 0; v < d->numVertices(); ++v)
                if (d->getVertex(v).getTag() != Bezier::kControlPointTag)
                    nodes.push_back(d->getVertex(v).getState());
            ASSERT_EQ(nodes.size(), path.getStateCount());
            for (std::size_t i = 0; i < nodes.size(); ++i)
                EXPECT_EQ(p.si->distance(nodes[i], path.getState(static_cast<unsigned int>(i))), 0.0) << "node " << i;
            EXPECT_EQ(d->getStartVertex(0).getState(), nodes.front());
            EXPECT_EQ(d->getGoalVertex(0).getState(), nodes.back());
        }
    }
    planner.clear();
    ob::PlannerData empty(p.si);
    planner.getPlannerData(empty);
    EXPECT_EQ(empty.numVertices(), 0u);
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(recheck(p, solutionOf(p)));
    // And solve again without clear().
    p.pdef->clearSolutionPaths();
    ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST(BezierPlanner, ParametersRoundTrip)
{
    const Problem p = randomScene(0);
    Bezier planner(p.si);
    const auto &params = planner.params().getParams();
    for (const char *name :
         {"nodes", "arc_length_nodes", "resolution", "max_degree", "max_iterations", "segment_degree", "use_workspace",
          "range", "shortcut", "endpoint_tolerance", "check_substeps"})
        EXPECT_TRUE(params.count(name)) << name;
    for (const auto &[name, param] : params)
    {
        EXPECT_FALSE(param->getRangeSuggestion().empty()) << name;
        const std::string value = param->getValue();
        EXPECT_TRUE(planner.params().setParam(name, value)) << name;
        EXPECT_EQ(param->getValue(), value) << name;
    }
    EXPECT_TRUE(planner.params().setParam("segment_degree", "5"));
    EXPECT_EQ(planner.getSegmentDegree(), 5u);
}

TEST(BezierPlanner, DeterministicForASeed)
{
    // Scenes that need the waypoint search (the random part) in 2D and 3D; same seed, same path.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // re-seeding after start is deliberate here
    int searched = 0;
    for (unsigned int scene : {2u, 7u, 10u, 13u})
    {
        std::vector<std::vector<double>> runs[2];
        BezierMethod method = BezierMethod::None;
        for (auto &run : runs)
        {
            ompl::RNG::setSeed(42);
            const Problem p = randomScene(scene);
            Bezier planner(p.si);
            planner.setProblemDefinition(p.pdef);
            planner.setMaxIterations(0);  // straight to the waypoint search
            ASSERT_EQ(solveFor(planner, 2.0), ob::PlannerStatus::EXACT_SOLUTION);
            method = planner.lastStats().method;
            const og::PathGeometric path = solutionOf(p);
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
            {
                const Eigen::VectorXd q = valuesOf(path.getState(i), p.si->getStateDimension());
                run.emplace_back(q.data(), q.data() + q.size());
            }
        }
        EXPECT_EQ(runs[0], runs[1]) << "scene " << scene;
        searched += method == BezierMethod::PiecewiseCurve ? 1 : 0;
    }
    EXPECT_GT(searched, 0) << "no scene exercised the random waypoint search";
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}

// ---- Five degrees of freedom: the class of problem that used to time out ---------------------------------
//
// The 5-joint Lab-Volt arm made the planner slow or time out: workspace curves needed inverse kinematics at
// every node and drifted around the arm's free joints, and its piecewise fits never converged. These problems
// have the same shape without PathLab's core: a planar 5-link chain with tool kinematics (more joints than
// tool coordinates) among discs, and a 5-D box with a wall that leaves one narrow window.

namespace
{

/// Counts validity checks, to compare the planners' work independently of the machine's load.
class CountingChecker : public ob::StateValidityChecker
{
public:
    CountingChecker(const ob::SpaceInformationPtr &si, std::function<bool(const double *)> free)
      : ob::StateValidityChecker(si), free_(std::move(free))
    {
    }
    bool isValid(const ob::State *state) const override
    {
        ++count_;
        return free_(state->as<ob::RealVectorStateSpace::StateType>()->values);
    }
    bool isFree(const double *q) const
    {
        return free_(q);
    }
    mutable std::size_t count_ = 0;

private:
    std::function<bool(const double *)> free_;
};

struct FiveDofProblem
{
    std::string name;
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    std::shared_ptr<CountingChecker> checker;
    std::shared_ptr<ToolKinematics> kinematics;  // set for the chain
    Eigen::VectorXd start, goal;
};

FiveDofProblem makeFiveDof(std::string name, const Eigen::VectorXd &lo, const Eigen::VectorXd &hi,
                           std::function<bool(const double *)> free, const Eigen::VectorXd &start,
                           const Eigen::VectorXd &goal, double resolution)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(5);
    ob::RealVectorBounds bounds(5);
    for (int i = 0; i < 5; ++i)
    {
        bounds.setLow(i, lo[i]);
        bounds.setHigh(i, hi[i]);
    }
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    auto checker = std::make_shared<CountingChecker>(si, std::move(free));
    si->setStateValidityChecker(checker);
    si->setStateValidityCheckingResolution(resolution);
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(space), g(space);
    setValues(s.get(), start);
    setValues(g.get(), goal);
    pdef->setStartAndGoalStates(s, g);
    return {std::move(name), si, pdef, checker, nullptr, start, goal};
}

/// The tip of a planar chain of five 0.2 links, with the inverse kinematics a host would write for a
/// redundant arm: damped least squares from the seed (the free joints stay near the seed's).
class FiveLinkChain : public ToolKinematics
{
public:
    static Eigen::Vector2d tip(const double *q, std::vector<Eigen::Vector2d> *joints = nullptr)
    {
        Eigen::Vector2d p(0, 0);
        double a = 0.0;
        if (joints)
            joints->assign(1, p);
        for (int i = 0; i < 5; ++i)
        {
            a += q[i];
            p += 0.2 * Eigen::Vector2d(std::cos(a), std::sin(a));
            if (joints)
                joints->push_back(p);
        }
        return p;
    }
    unsigned int workspaceDimension() const override
    {
        return 2;
    }
    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const Eigen::Vector2d p = tip(state->as<ob::RealVectorStateSpace::StateType>()->values);
        return {p.x(), p.y(), 0.0};
    }
    bool inverse(const Eigen::Vector3d &point, const ob::State *seed, ob::State *result) const override
    {
        double q[5] = {0.3, 0.3, 0.3, 0.3, 0.3};
        if (seed)
            std::copy_n(seed->as<ob::RealVectorStateSpace::StateType>()->values, 5, q);
        for (int iteration = 0; iteration < 100; ++iteration)
        {
            const Eigen::Vector2d e = point.head<2>() - tip(q);
            if (e.norm() < 1e-10)
                break;
            Eigen::Matrix<double, 2, 5> J;
            std::vector<Eigen::Vector2d> joints;
            tip(q, &joints);
            for (int i = 0; i < 5; ++i)
            {
                const Eigen::Vector2d r = joints.back() - joints[static_cast<std::size_t>(i)];
                J.col(i) = Eigen::Vector2d(-r.y(), r.x());
            }
            const Eigen::Matrix<double, 5, 1> dq =
                J.transpose() * (J * J.transpose() + 1e-4 * Eigen::Matrix2d::Identity()).ldlt().solve(e);
            for (int i = 0; i < 5; ++i)
                q[i] += dq[i];
        }
        if ((point.head<2>() - tip(q)).norm() > 1e-8)
            return false;
        for (int i = 0; i < 5; ++i)
            if (q[i] < -M_PI || q[i] > M_PI)
                return false;
        std::copy_n(q, 5, result->as<ob::RealVectorStateSpace::StateType>()->values);
        return true;
    }
};

/// The chain among five discs around it; start and goal configurations far apart (tips ≥ 0.8 apart),
/// random but fixed by @p seed (the benchmark's arm scenes).
FiveDofProblem chainAmongDiscs(unsigned int seed)
{
    std::mt19937 gen(500 + seed);
    struct Disc
    {
        Eigen::Vector2d c;
        double r;
    };
    std::vector<Disc> discs;
    std::uniform_real_distribution<double> angle(-M_PI, M_PI), dist(0.35, 0.9), rad(0.06, 0.12);
    for (int i = 0; i < 5; ++i)
    {
        const double a = angle(gen);
        const double d = dist(gen);
        discs.push_back({Eigen::Vector2d(d * std::cos(a), d * std::sin(a)), rad(gen)});
    }
    auto segmentDistance = [](const Eigen::Vector2d &a, const Eigen::Vector2d &b, const Eigen::Vector2d &p)
    {
        const Eigen::Vector2d ab = b - a;
        const double t = std::min(1.0, std::max(0.0, (p - a).dot(ab) / ab.squaredNorm()));
        return (a + t * ab - p).norm();
    };
    auto free = [discs, segmentDistance](const double *q)
    {
        std::vector<Eigen::Vector2d> j;
        FiveLinkChain::tip(q, &j);
        for (std::size_t i = 0; i + 1 < j.size(); ++i)
            for (const auto &d : discs)
                if (segmentDistance(j[i], j[i + 1], d.c) < d.r)
                    return false;
        return true;
    };
    auto sample = [&]
    {
        for (;;)
        {
            Eigen::VectorXd q(5);
            for (int i = 0; i < 5; ++i)
                q[i] = angle(gen) * (i == 0 ? 1.0 : 0.5);
            if (free(q.data()))
                return q;
        }
    };
    const Eigen::VectorXd start = sample();
    Eigen::VectorXd goal = sample();
    while ((FiveLinkChain::tip(start.data()) - FiveLinkChain::tip(goal.data())).norm() < 0.8)
        goal = sample();
    FiveDofProblem p = makeFiveDof("chain" + std::to_string(seed), Eigen::VectorXd::Constant(5, -M_PI),
                                   Eigen::VectorXd::Constant(5, M_PI), free, start, goal, 0.005);
    p.kinematics = std::make_shared<FiveLinkChain>();
    return p;
}

/// [0, 1]^5 split by a wall 0.1 thick across x0 = 0.5 with one window, 0.3 wide in each of x1…x4 and off the
/// straight start–goal line: every path threads the window.
FiveDofProblem wallWithWindow()
{
    auto free = [](const double *q)
    {
        if (q[0] < 0.45 || q[0] > 0.55)
            return true;
        for (int i = 1; i < 5; ++i)
            if (q[i] < 0.6 || q[i] > 0.9)
                return false;
        return true;
    };
    Eigen::VectorXd start = Eigen::VectorXd::Constant(5, 0.5), goal = Eigen::VectorXd::Constant(5, 0.5);
    start[0] = 0.1;
    goal[0] = 0.9;
    return makeFiveDof("window", Eigen::VectorXd::Zero(5), Eigen::VectorXd::Ones(5), free, start, goal, 0.005);
}

/// Every segment re-checked at a tenth of the resolution with the validity function itself.
::testing::AssertionResult recheckFiveDof(const FiveDofProblem &p, const og::PathGeometric &path)
{
    if ((valuesOf(path.getState(0), 5) - p.start).norm() > 1e-9 ||
        !p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)))
        return ::testing::AssertionFailure() << "path does not join start and goal";
    const double fine = p.si->getStateSpace()->getLongestValidSegmentLength() / 10.0;
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        const Eigen::VectorXd a = valuesOf(path.getState(i), 5);
        const Eigen::VectorXd b = valuesOf(path.getState(i + 1), 5);
        const auto n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / fine)));
        for (int k = 0; k <= n; ++k)
        {
            const Eigen::VectorXd q = a + (b - a) * (static_cast<double>(k) / n);
            if (!p.checker->isFree(q.data()))
                return ::testing::AssertionFailure() << "segment " << i << " invalid at " << k << "/" << n;
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace

/// A host's own DiscreteMotionValidator, as PathLab's (which adds a cancel check) is.
class DerivedMotionValidator : public ob::DiscreteMotionValidator
{
public:
    using ob::DiscreteMotionValidator::DiscreteMotionValidator;
};

TEST(BezierFiveDof, ADerivedDiscreteValidatorCostsNoExtraChecks)
{
    // The straight curve in free space: every node is checked once, whether the motion validator is OMPL's
    // DiscreteMotionValidator or derived from it. Bezier once tested the exact type, and on PathLab's arm
    // checked the nodes its probe had checked a second time.
    const Eigen::VectorXd lo = Eigen::VectorXd::Constant(5, -1.0), hi = Eigen::VectorXd::Constant(5, 1.0);
    Eigen::VectorXd start(5), goal(5);
    start << -0.8, -0.6, -0.4, -0.2, 0.0;
    goal << 0.8, 0.6, 0.4, 0.2, 0.1;
    std::size_t checks[2] = {0, 0};
    for (const bool derived : {false, true})
    {
        FiveDofProblem p = makeFiveDof(
            "free", lo, hi, [](const double *) { return true; }, start, goal, 0.005);
        if (derived)
        {
            p.si->setMotionValidator(std::make_shared<DerivedMotionValidator>(p.si.get()));
            p.si->setup();
        }
        Bezier planner(p.si);
        planner.setProblemDefinition(p.pdef);
        p.checker->count_ = 0;
        ASSERT_EQ(solveFor(planner, 1.0), ob::PlannerStatus::EXACT_SOLUTION);
        checks[derived ? 1 : 0] = p.checker->count_;
        const og::PathGeometric path = solutionOf(p);
        // + 1: OMPL's PlannerInputStates checks the goal once more when it hands it over.
        EXPECT_LE(p.checker->count_, path.getStateCount() + planner.lastStats().fineChecks + 1)
            << (derived ? "derived" : "OMPL's") << " validator";
    }
    EXPECT_EQ(checks[0], checks[1]);
}

TEST(BezierFiveDof, SolvedWithinAFewTimesRrtConnectsChecks)
{
    // N = 20 solves per problem with each planner (solve, clear, solve: the RNG moves on). Bounds: every
    // Bezier solve exact within 1 s and valid at 10x the resolution; the chain's curves are in joint space;
    // Bezier's median number of validity checks at most 6 times RRT-Connect's on the same problem (measured
    // over 6 seeds: 1.2 to 4.8 times, most of it the fine checks that make its paths valid at 10x the
    // resolution, which RRT-Connect's are not asked to be; the code this guards against timed out on the first
    // chain) and its median solve under 50 ms (measured: 0.2 to 1.6 ms).
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::vector<FiveDofProblem> problems;
    for (unsigned int seed : {0u, 1u, 2u, 3u})
        problems.push_back(chainAmongDiscs(seed));
    problems.push_back(wallWithWindow());
    for (const FiveDofProblem &p : problems)
    {
        std::vector<double> checks[2];
        std::vector<double> millis;
        for (int planner = 0; planner < 2; ++planner)
        {
            ob::PlannerPtr solver;
            Bezier *bezier = nullptr;
            if (planner == 0)
            {
                auto b = std::make_shared<Bezier>(p.si);
                b->setToolKinematics(p.kinematics);  // nullptr for the box: joint space anyway
                bezier = b.get();
                solver = b;
            }
            else
                solver = std::make_shared<og::RRTConnect>(p.si);
            solver->setProblemDefinition(p.pdef);
            solver->setup();
            for (int run = 0; run < 20; ++run)
            {
                solver->clear();
                p.pdef->clearSolutionPaths();
                const std::size_t before = p.checker->count_;
                const auto t0 = std::chrono::steady_clock::now();
                const ob::PlannerStatus status = solver->solve(ob::timedPlannerTerminationCondition(1.0));
                const double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
                checks[planner].push_back(static_cast<double>(p.checker->count_ - before));
                if (planner == 1)
                    continue;
                millis.push_back(ms);
                ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION)
                    << p.name << " run " << run << ": " << bezier->lastFailure().message;
                EXPECT_TRUE(recheckFiveDof(p, solutionOf(p))) << p.name << " run " << run;
                EXPECT_FALSE(bezier->lastCurveInWorkspace()) << p.name;
            }
        }
        auto median = [](std::vector<double> v)
        {
            std::sort(v.begin(), v.end());
            return v[v.size() / 2];
        };
        std::cout << p.name << ": median checks Bezier " << median(checks[0]) << ", RRTConnect " << median(checks[1])
                  << "; Bezier median " << median(millis) << " ms\n";
        EXPECT_LE(median(checks[0]), 6.0 * median(checks[1])) << p.name;
        EXPECT_LT(median(millis), 50.0 * PATHLAB_TEST_TIME_SCALE) << p.name;
    }
}

namespace
{

/// Runs @p solve with a termination condition that turns true @p after seconds and returns how long solve()
/// took to return after that moment: the time to notice (the planner polls the condition between checks) and
/// to unwind. The best of @p attempts: a loaded machine can deschedule the process at any moment.
template <class Solve>
double reactionTime(double after, Solve &&solve, int attempts = 3, double *worst = nullptr)
{
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < attempts; ++i)
    {
        using Clock = std::chrono::steady_clock;
        const Clock::time_point deadline =
            Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(after));
        const ob::PlannerTerminationCondition ptc([deadline] { return Clock::now() >= deadline; });
        solve(ptc);
        const double reaction = std::chrono::duration<double>(Clock::now() - deadline).count();
        best = std::min(best, reaction);
        if (worst)
            *worst = std::max(*worst, reaction);
    }
    return best;
}

}  // namespace

TEST(BezierPlanner, ReturnsWithinMillisecondsOfTheTermination)
{
    // Checks made slow (20 µs each, ten times an FCL arm check) so that every stage is still running when the
    // condition turns true at 2, 5 or 20 ms: the planner must notice within a few checks wherever it is.
    // Bound: the best of 3 reactions, from the moment the condition turned true to solve()'s return, under 10 ms.
    // Measured (loaded 2-core machine): best 0.02 to 3.9 ms, worst of 3 up to 7 ms. The slowest stage is the
    // joint-space connect search, whose single motion checks (up to range / resolution ≈ 200 states, 4 ms at
    // 20 µs) cannot be interrupted, as in OMPL's RRTConnect; with real 2 µs checks that is 0.4 ms.
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    for (double after : {0.002, 0.005, 0.02})
        for (bool chain : {true, false})
        {
            FiveDofProblem p = chain ? chainAmongDiscs(2) : wallWithWindow();
            auto slow = std::make_shared<CountingChecker>(p.si,
                                                          [checker = p.checker](const double *q)
                                                          {
                                                              const auto until = std::chrono::steady_clock::now() +
                                                                                 std::chrono::microseconds(20);
                                                              while (std::chrono::steady_clock::now() < until)
                                                              {
                                                              }
                                                              return checker->isFree(q);
                                                          });
            p.si->setStateValidityChecker(slow);
            Bezier planner(p.si);
            planner.setToolKinematics(p.kinematics);
            planner.setProblemDefinition(p.pdef);
            planner.setup();
            double worst = 0.0;
            const double reaction = reactionTime(
                after,
                [&](const ob::PlannerTerminationCondition &ptc)
                {
                    planner.clear();
                    p.pdef->clearSolutionPaths();
                    planner.solve(ptc);
                },
                3, &worst);
            std::cout << p.name << ", condition at " << 1000.0 * after << " ms: returned " << 1000.0 * reaction
                      << " ms after it fired (worst of 3: " << 1000.0 * worst << " ms)\n";
            EXPECT_LT(reaction, 0.010 * PATHLAB_TEST_TIME_SCALE)
                << p.name << ": returned " << 1000.0 * reaction << " ms after the condition fired at " << 1000.0 * after
                << " ms";
        }
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
}
