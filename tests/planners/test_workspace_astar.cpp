// Acceptance tests of WorkspaceAStar (issue 3): a point robot against AStar's lattice and the paper's cases under
// PathLab's tenfold re-check, a two-link arm around a disc, missing kinematics, no path, timeout and parameters.
//
// Links pathlab::planners only, as a third-party OMPL program would.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "PlannerTestHelpers.h"
#include "pathlab/planners/WorkspaceAStar.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace pathlab::planners;
using namespace pathlab::test;

/// A planar point robot: the configuration is the tool point.
class IdentityKinematics : public ToolKinematics
{
public:
    explicit IdentityKinematics(ob::SpaceInformation *si) : si_(si) {}

    unsigned int workspaceDimension() const override
    {
        return 2;
    }

    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const Eigen::Vector2d p = xy(state);
        return {p.x(), p.y(), 0.0};
    }

    bool inverse(const Eigen::Vector3d &point, const ob::State * /*seed*/, ob::State *result) const override
    {
        auto *v = result->as<ob::RealVectorStateSpace::StateType>();
        v->values[0] = point.x();
        v->values[1] = point.y();
        return si_->satisfiesBounds(result);
    }

private:
    ob::SpaceInformation *si_;
};

/// Planar two-link arm with unit links, joints (q1, q2) in [-π, π]; analytic IK with the elbow branch nearest
/// the seed.
class TwoLinkArm : public ToolKinematics
{
public:
    static constexpr double kL1 = 1.0;
    static constexpr double kL2 = 1.0;

    unsigned int workspaceDimension() const override
    {
        return 2;
    }

    static Eigen::Vector2d elbow(const ob::State *s)
    {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {kL1 * std::cos(q[0]), kL1 * std::sin(q[0])};
    }

    static Eigen::Vector2d tool(const ob::State *s)
    {
        const double *q = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return elbow(s) + Eigen::Vector2d(kL2 * std::cos(q[0] + q[1]), kL2 * std::sin(q[0] + q[1]));
    }

    Eigen::Vector3d forward(const ob::State *state) const override
    {
        const Eigen::Vector2d t = tool(state);
        return {t.x(), t.y(), 0.0};
    }

    bool inverse(const Eigen::Vector3d &p, const ob::State *seed, ob::State *result) const override
    {
        const double c2 = (p.x() * p.x() + p.y() * p.y() - kL1 * kL1 - kL2 * kL2) / (2.0 * kL1 * kL2);
        if (std::abs(c2) > 1.0)
            return false;
        double best = kInf;
        double *out = result->as<ob::RealVectorStateSpace::StateType>()->values;
        for (const double sign : {1.0, -1.0})
        {
            const double q2 = sign * std::acos(c2);
            const double q1 = std::remainder(
                std::atan2(p.y(), p.x()) - std::atan2(kL2 * std::sin(q2), kL1 + kL2 * std::cos(q2)), 2.0 * M_PI);
            double d = sign > 0.0 ? 0.0 : 1.0;  // without a seed: elbow branch q2 >= 0
            if (seed != nullptr)
            {
                const double *s = seed->as<ob::RealVectorStateSpace::StateType>()->values;
                d = std::hypot(q1 - s[0], q2 - s[1]);
            }
            if (d < best)
            {
                best = d;
                out[0] = q1;
                out[1] = q2;
            }
        }
        return true;
    }
};

TEST(PaperCases, WorkspaceAStarPassesTenfoldRecheckWithTheDiscreteChecker)
{
    // The same for the workspace grid (a point robot: identity kinematics): its diagonal moves can cut wall
    // corners between the validator's samples (case 2 at step 0.7 did).
    class Identity : public ToolKinematics
    {
    public:
        unsigned int workspaceDimension() const override
        {
            return 2;
        }
        Eigen::Vector3d forward(const ob::State *s) const override
        {
            return {xy(s).x(), xy(s).y(), 0.0};
        }
        bool inverse(const Eigen::Vector3d &point, const ob::State *, ob::State *result) const override
        {
            double *v = result->as<ob::RealVectorStateSpace::StateType>()->values;
            v[0] = point.x();
            v[1] = point.y();
            return point.x() >= kPlanarLow && point.x() <= kPlanarHigh && point.y() >= kPlanarLow &&
                   point.y() <= kPlanarHigh;
        }
    };
    for (const PlanarCase &c : paperCases())
        for (const double resolution : {0.0, 0.5, 0.7, 1.0, 1.4, 2.0})
        {
            SCOPED_TRACE(c.name + " resolution " + std::to_string(resolution));
            PlanarProblem p = makePathLabPlanarProblem(c);
            auto planner = std::make_shared<WorkspaceAStar>(p.si, std::make_shared<Identity>());
            planner->setResolution(resolution);
            planner->setProblemDefinition(p.pdef);
            planner->setup();
            ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
            const og::PathGeometric &path = solutionPath(p.pdef);
            expectPassesTenfoldRecheck(p, path);
            // The default step: 1/30 of the start-goal distance.
            const double defaultStep = (c.goal - c.start).norm() / 30.0;
            EXPECT_DOUBLE_EQ(planner->getLastResolution(), resolution > 0.0 ? resolution : defaultStep);
        }
}

TEST(WorkspaceAStar, PointRobotMatchesTheLattice)
{
    for (const PlanarCase &c : paperCases())
    {
        PlanarProblem p = makePlanarProblem(c);
        auto planner = std::make_shared<WorkspaceAStar>(p.si, std::make_shared<IdentityKinematics>(p.si.get()));
        planner->setResolution(1.0);
        planner->setWorkspaceBounds({0.0, 0.0, 0.0}, {100.0, 100.0, 0.0});
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION) << c.name;
        const og::PathGeometric path = solutionPath(p.pdef);
        expectPathValid(p.si, path, 0.05);
        expectPathClearOfWalls(path, p.rects);
        EXPECT_LT(goalGap(p, path), 1e-12);

        // Same 8-connected grid as AStar's lattice mode (both anchored at the start, step 1): same optimum.
        PlanarProblem q = makePlanarProblem(c);
        auto lattice = latticePlanner(q.si, q.pdef, 1.0, false);
        ASSERT_EQ(lattice->solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(path.length(), solutionPath(q.pdef).length(), 1e-9) << c.name;

        ob::PlannerData data(p.si);
        planner->getPlannerData(data);
        EXPECT_GT(data.numEdges(), 10U);
    }
}

TEST(WorkspaceAStar, TwoLinkArmAroundADisc)
{
    const Eigen::Vector2d centre(1.35, 0.0);
    const double radius = 0.2;
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(-M_PI, M_PI);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    // Links against the disc grown by a margin; motions checked every 0.009 rad, over which a link point moves at
    // most 0.018, so it can clip the grown disc by well under the 0.01 margin between samples. Paths are
    // re-checked against the true disc 20 times finer.
    auto clear = [centre, radius](const ob::State *s, double margin)
    {
        const Eigen::Vector2d e = TwoLinkArm::elbow(s);
        const Eigen::Vector2d t = TwoLinkArm::tool(s);
        return segmentPointDistance({0.0, 0.0}, e, centre) > radius + margin &&
               segmentPointDistance(e, t, centre) > radius + margin;
    };
    si->setStateValidityChecker([clear](const ob::State *s) { return clear(s, 0.01); });
    si->setStateValidityCheckingResolution(0.001);
    si->setup();
    auto truth = std::make_shared<ob::SpaceInformation>(space);
    truth->setStateValidityChecker([clear](const ob::State *s) { return clear(s, 0.0); });
    truth->setup();
    auto arm = std::make_shared<TwoLinkArm>();
    ob::ScopedState<> start(space);
    ob::ScopedState<> goal(space);
    ASSERT_TRUE(arm->inverse({1.3, -0.9, 0.0}, nullptr, start.get()));
    ASSERT_TRUE(arm->inverse({1.3, 0.9, 0.0}, nullptr, goal.get()));
    ASSERT_TRUE(si->isValid(start.get()));
    ASSERT_TRUE(si->isValid(goal.get()));
    // The straight tool line x = 1.3 crosses the disc.
    ASSERT_LT(std::abs(centre.x() - 1.3), radius);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(start, goal);

    WorkspaceAStar planner(si);
    planner.setToolKinematics(arm);
    planner.setResolution(0.05);
    planner.setWorkspaceBounds({-2.0, -2.0, 0.0}, {2.0, 2.0, 0.0});
    planner.setProblemDefinition(pdef);
    planner.setup();
    ASSERT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::EXACT_SOLUTION);
    const og::PathGeometric &path = solutionPath(pdef);
    EXPECT_TRUE(path.check());
    og::PathGeometric copy(truth);
    for (std::size_t i = 0; i < path.getStateCount(); ++i)
        copy.append(path.getState(i));
    expectPathValid(truth, copy, 0.0005);
    EXPECT_TRUE(si->equalStates(path.getState(path.getStateCount() - 1), goal.get()));
    for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
    {
        // Branch continuity: consecutive configurations stay close (no elbow flips).
        EXPECT_LT(si->distance(path.getState(i), path.getState(i + 1)), 0.5) << i;
        // The tool moves one grid step (or the final join) at a time.
        EXPECT_LT((arm->forward(path.getState(i + 1)) - arm->forward(path.getState(i))).norm(),
                  0.05 * std::sqrt(2.0) + 1e-9);
    }
}

TEST(WorkspaceAStar, WithoutKinematicsReportsAndNeverCrashes)
{
    PlanarProblem p = makePlanarProblem(paperCases()[0]);
    WorkspaceAStar planner(p.si);
    planner.setProblemDefinition(p.pdef);
    MessageCapture capture;
    EXPECT_NO_THROW(planner.setup());
    EXPECT_TRUE(capture.contains("ToolKinematics"));
    EXPECT_EQ(planner.solve(seconds(1.0)), ob::PlannerStatus::ABORT);
    EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::UnsupportedProblem);
    EXPECT_NE(planner.lastReport().message.find("ToolKinematics"), std::string::npos) << planner.lastReport().message;
    EXPECT_FALSE(p.pdef->hasSolution());
    planner.clear();
    EXPECT_EQ(planner.solve(seconds(1.0)), ob::PlannerStatus::ABORT);
}

TEST(WorkspaceAStar, NoPathTimeoutAndParameters)
{
    PlanarProblem p = enclosedGoalProblem();
    WorkspaceAStar planner(p.si, std::make_shared<IdentityKinematics>(p.si.get()));
    expectParamsRoundTrip(planner, {});
    planner.setResolution(1.0);
    planner.setWorkspaceBounds({0.0, 0.0, 0.0}, {100.0, 100.0, 0.0});
    planner.setProblemDefinition(p.pdef);
    planner.setup();
    {
        MessageCapture capture;
        EXPECT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::ABORT);
        EXPECT_EQ(planner.lastReport().outcome, SolveOutcome::NoPathAtResolution);
        EXPECT_TRUE(capture.contains("no path at this resolution"));
    }
    planner.setApproximateSolutions(true);
    EXPECT_EQ(planner.solve(seconds(10.0)), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    expectPathValid(p.si, solutionPath(p.pdef), 0.05);

    SealedCube c = sealedCube();
    // A 3D point robot: 26-connected grid.
    class Point3 : public ToolKinematics
    {
    public:
        unsigned int workspaceDimension() const override
        {
            return 3;
        }
        Eigen::Vector3d forward(const ob::State *s) const override
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            return {v[0], v[1], v[2]};
        }
        bool inverse(const Eigen::Vector3d &point, const ob::State *, ob::State *result) const override
        {
            double *v = result->as<ob::RealVectorStateSpace::StateType>()->values;
            for (int i = 0; i < 3; ++i)
                v[i] = point[i];
            return point.minCoeff() >= 0.0 && point.maxCoeff() <= 1000.0;
        }
    };
    WorkspaceAStar cube(c.si, std::make_shared<Point3>());
    cube.setResolution(1.0);
    cube.setWorkspaceBounds({0.0, 0.0, 0.0}, {1000.0, 1000.0, 1000.0});
    cube.setProblemDefinition(c.pdef);
    cube.setup();
    ob::PlannerStatus status;
    const double reaction =
        reactionTime(0.05, [&](const ob::PlannerTerminationCondition &ptc) { status = cube.solve(ptc); });
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_LT(reaction, 0.01 * PATHLAB_TEST_TIME_SCALE)
        << "returned " << 1000.0 * reaction << " ms after the condition fired";
}

}  // namespace
