#pragma once
/// @file
/// Problems for the Bezier planners' tests, as a third-party OMPL program would set them up (OMPL and the plugin
/// library only): points in R^d among spheres and boxes with a CollisionDescriber (and a ValidityCertifier
/// variant), random cluttered scenes, a planar two-link arm with analytic inverse kinematics, and independent
/// re-checks of returned paths at a tenth of the planner's resolution.

#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>

#include "pathlab/planners/CollisionDescriber.h"
#include "pathlab/planners/ToolKinematics.h"
#include "pathlab/planners/ValidityCertifier.h"

namespace pathlab::test
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using pathlab::planners::CollisionDescriber;
using pathlab::planners::ToolKinematics;

/// Seeds OMPL's generator once, before any OMPL random generator exists; PATHLAB_TEST_SEED overrides the seed
/// to try others.
inline bool seedOmplOnce()
{
    static const bool seeded = []
    {
        const char *seed = std::getenv("PATHLAB_TEST_SEED");
        ompl::RNG::setSeed(seed ? static_cast<std::uint_fast32_t>(std::stoul(seed)) : 20240611u);
        return true;
    }();
    return seeded;
}

namespace
{
// Static initialisation runs before main(), so before any test creates a generator (one test program includes
// this header once).
[[maybe_unused]] const bool kSeeded = seedOmplOnce();
}  // namespace

inline Eigen::VectorXd valuesOf(const ob::State *s, unsigned int dim)
{
    return Eigen::Map<const Eigen::VectorXd>(s->as<ob::RealVectorStateSpace::StateType>()->values, dim);
}

inline void setValues(ob::State *s, const Eigen::VectorXd &v)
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

/// The problem from @p start to @p goal (real vectors) in @p si.
inline ob::ProblemDefinitionPtr startAndGoal(const ob::SpaceInformationPtr &si, const Eigen::VectorXd &start,
                                             const Eigen::VectorXd &goal)
{
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> s(si->getStateSpace()), g(si->getStateSpace());
    setValues(s.get(), start);
    setValues(g.get(), goal);
    pdef->setStartAndGoalStates(s, g);
    return pdef;
}

struct Problem
{
    ob::SpaceInformationPtr si;
    ob::ProblemDefinitionPtr pdef;
    Eigen::VectorXd start, goal;
};

inline Problem makeProblem(unsigned int dim, double lo, double hi, std::vector<Sphere> spheres, std::vector<Box> boxes,
                           const Eigen::VectorXd &start, const Eigen::VectorXd &goal, double resolution = 0.005)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
    space->setBounds(lo, hi);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<SceneChecker>(si, std::move(spheres), std::move(boxes)));
    si->setStateValidityCheckingResolution(resolution);
    si->setup();
    return {si, startAndGoal(si, start, goal), start, goal};
}

/// A problem in SO(3): joint-space curves cannot live there (quaternions are neither real vectors nor SO(2) angles).
inline Problem rotationProblem()
{
    auto space = std::make_shared<ob::SO3StateSpace>();
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::SO3StateSpace> start(space), goal(space);
    start->setIdentity();
    goal->setAxisAngle(0.0, 0.0, 1.0, 1.0);
    pdef->setStartAndGoalStates(start, goal);
    return {si, pdef, Eigen::VectorXd::Constant(3, 0.0), Eigen::VectorXd::Constant(3, 1.0)};
}

/// Independent re-check: every straight segment sampled at a tenth of the planner's resolution (the
/// space's longest valid segment), with our own interpolation; ends at the start and the goal; bounds.
inline ::testing::AssertionResult recheck(const Problem &p, const og::PathGeometric &path, double factor = 10.0)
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

/// Planner data of a returned curve: more than two vertices, more than one edge, one start and one goal vertex.
inline ::testing::AssertionResult isSolvedCurveData(const ob::PlannerData &data)
{
    if (data.numVertices() <= 2 || data.numEdges() <= 1)
        return ::testing::AssertionFailure() << data.numVertices() << " vertices, " << data.numEdges() << " edges";
    if (data.numStartVertices() != 1 || data.numGoalVertices() != 1)
        return ::testing::AssertionFailure()
               << data.numStartVertices() << " start and " << data.numGoalVertices() << " goal vertices";
    return ::testing::AssertionSuccess();
}

template <typename P>
og::PathGeometric solutionOf(const P &p)
{
    return *std::static_pointer_cast<og::PathGeometric>(p.pdef->getSolutionPath());
}

/// Random cluttered scene in the unit cube: spheres and boxes, start near the origin corner, goal near the
/// opposite one, both free.
inline Problem randomScene(unsigned int seed)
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

inline ob::PlannerStatus solveFor(ob::Planner &planner, double seconds)
{
    return planner.solve(ob::timedPlannerTerminationCondition(seconds));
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

inline ArmProblem makeArmProblem(std::vector<Sphere> circles, const Eigen::Vector2d &startTool,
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

/// A planner of type P (Bezier, BezierPaper) on @p p's problem, with the arm's kinematics.
template <class P>
std::unique_ptr<P> armPlanner(const ArmProblem &p)
{
    auto planner = std::make_unique<P>(p.si);
    planner->setProblemDefinition(p.pdef);
    planner->setToolKinematics(p.arm);
    return planner;
}

inline ::testing::AssertionResult recheckArm(const ArmProblem &p, const og::PathGeometric &path)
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

}  // namespace pathlab::test
