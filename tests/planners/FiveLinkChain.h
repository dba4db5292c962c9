#pragma once
/// @file
/// A planar chain of five 0.2 links among five discs, with the tool kinematics a host would write for a
/// redundant arm: the five-DOF problem class of the Bezier tests and benchmark. Header-only and free of
/// GoogleTest, so bench/bench_bezier.cpp uses the very same problems.

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/planners/ToolKinematics.h"

namespace pathlab::test
{

/// The tip of a planar chain of five 0.2 links, with the inverse kinematics a host would write for a
/// redundant arm: damped least squares from the seed (the free joints stay near the seed's).
class FiveLinkChain : public planners::ToolKinematics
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
    Eigen::Vector3d forward(const ompl::base::State *state) const override
    {
        const Eigen::Vector2d p = tip(state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        return {p.x(), p.y(), 0.0};
    }
    bool inverse(const Eigen::Vector3d &point, const ompl::base::State *seed, ompl::base::State *result) const override
    {
        double q[5] = {0.3, 0.3, 0.3, 0.3, 0.3};
        if (seed)
            std::copy_n(seed->as<ompl::base::RealVectorStateSpace::StateType>()->values, 5, q);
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
        std::copy_n(q, 5, result->as<ompl::base::RealVectorStateSpace::StateType>()->values);
        return true;
    }
};

/// The chain among five discs: which configurations are free, and a start and a goal configuration.
struct ChainProblem
{
    std::function<bool(const double *)> free;  ///< no link within a disc
    Eigen::VectorXd start, goal;               ///< joints in [−π, π], tips at least 0.8 apart
};

/// The chain among five discs around it, random but fixed by @p seed.
inline ChainProblem chainProblem(unsigned int seed)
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
    return {free, start, goal};
}

}  // namespace pathlab::test
