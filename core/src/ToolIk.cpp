#include "pathlab/core/ToolIk.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>

#include "pathlab/core/Error.h"
#include "pathlab/core/JointStateSpace.h"

namespace pathlab::core
{

namespace
{

std::string number(double x, int precision = 4)
{
    std::ostringstream out;
    out.precision(precision);
    out << x;
    return out.str();
}

}  // namespace

ToolPoseTarget ToolPoseTarget::fromScene(const ToolTarget &target)
{
    ToolPoseTarget t;
    t.position = target.position;
    if (target.orientation)
        t.orientation = target.orientation->rotation();
    t.positionTolerance = target.positionTolerance.value_or(kDefaultGoalPositionTolerance);
    t.orientationTolerance = target.orientationTolerance.value_or(kDefaultGoalOrientationTolerance);
    return t;
}

double ToolPoseTarget::positionError(const Eigen::Isometry3d &pose) const
{
    return (pose.translation() - position).norm();
}

double ToolPoseTarget::orientationError(const Eigen::Isometry3d &pose) const
{
    if (!orientation)
        return 0.0;
    return std::abs(Eigen::AngleAxisd(*orientation * pose.linear().transpose()).angle());
}

bool ToolPoseTarget::reachedBy(const Eigen::Isometry3d &pose) const
{
    return positionError(pose) <= positionTolerance && orientationError(pose) <= orientationTolerance;
}

std::string ToolIkSolution::seedName() const
{
    return attempt == 0 ? std::string("the seed") : "random start " + std::to_string(attempt);
}

const char *toolIkFailureName(ToolIkFailure failure)
{
    switch (failure)
    {
        case ToolIkFailure::None:
            return "none";
        case ToolIkFailure::OutOfReach:
            return "out of reach";
        case ToolIkFailure::NotReached:
            return "not reached";
        case ToolIkFailure::InCollision:
            return "in collision";
    }
    return "unknown";
}

ToolIk::ToolIk(std::shared_ptr<const RobotModel> robot, std::shared_ptr<const CollisionChecker> collision,
               ToolIkSettings settings)
  : robot_(std::move(robot)), collision_(std::move(collision)), settings_(settings)
{
    if (!robot_)
        throw Error("ToolIk: no robot model");
    settings_.solutions = std::max<std::size_t>(1, settings_.solutions);
    settings_.attempts = std::max(1, settings_.attempts);
}

double ToolIk::jointDistance(const std::vector<double> &a, const std::vector<double> &b) const
{
    const auto &joints = robot_->joints();
    double sum = 0.0;
    for (std::size_t i = 0; i < joints.size() && i < a.size() && i < b.size(); ++i)
    {
        const double d = joints[i].continuous ? angleDifference(a[i], b[i]) : b[i] - a[i];
        sum += d * d;
    }
    return std::sqrt(sum);
}

std::vector<double> ToolIk::randomStart(int attempt) const
{
    std::seed_seq seeds{settings_.randomSeed, static_cast<unsigned int>(attempt)};
    std::mt19937 rng(seeds);
    std::vector<double> q;
    for (const JointInfo &j : robot_->joints())
    {
        std::uniform_real_distribution<double> u(j.continuous ? -M_PI : j.lower, j.continuous ? M_PI : j.upper);
        q.push_back(u(rng));
    }
    return q;
}

ToolIk::RunResult ToolIk::runIk(const ToolPoseTarget &target, const std::vector<double> &seed, int attempt) const
{
    NumericalIkSettings s = settings_.ik;
    s.restarts = 0;
    s.positionTolerance = std::min(s.positionTolerance, 0.01 * target.positionTolerance);
    s.orientationTolerance = std::min(s.orientationTolerance, 0.01 * target.orientationTolerance);
    const NumericalIk ik(robot_, s);
    const std::vector<double> startValues = attempt == 0 ? seed : randomStart(attempt);
    const Eigen::VectorXd start =
        Eigen::Map<const Eigen::VectorXd>(startValues.data(), static_cast<Eigen::Index>(startValues.size()));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = target.position;
    if (target.orientation)
        pose.linear() = *target.orientation;
    const NumericalIkResult r =
        target.orientation ? ik.solvePose(pose, start) : ik.solvePosition(target.position, start);
    RunResult out;
    out.q.assign(r.q.data(), r.q.data() + r.q.size());
    // Judged by the target's own measure, so the caller and the goal region agree on what "reached" means.
    const Eigen::Isometry3d reached = robot_->toolPose(out.q.data());
    out.positionError = target.positionError(reached);
    out.orientationError = target.orientationError(reached);
    out.converged = target.reachedBy(reached) && robot_->withinLimits(out.q.data());
    return out;
}

std::optional<ToolIkSolution> ToolIk::run(const ToolPoseTarget &target, const std::vector<double> &seed, int attempt,
                                          CollisionReport *collision) const
{
    if (seed.size() != robot_->dof())
        throw Error("ToolIk: expected " + std::to_string(robot_->dof()) + " seed values, got " +
                    std::to_string(seed.size()));
    RunResult r = runIk(target, seed, attempt);
    if (!r.converged)
        return std::nullopt;
    if (collision_)
    {
        CollisionReport report = collision_->check(r.q.data(), CollisionQuery{false, true});
        if (report.collision)
        {
            if (collision)
                *collision = std::move(report);
            return std::nullopt;
        }
    }
    return ToolIkSolution{std::move(r.q), attempt, r.positionError, r.orientationError};
}

ToolIkResult ToolIk::solve(const ToolPoseTarget &target, const std::vector<double> &seed) const
{
    if (seed.size() != robot_->dof())
        throw Error("ToolIk: expected " + std::to_string(robot_->dof()) + " seed values, got " +
                    std::to_string(seed.size()));
    ToolIkResult result;
    double closest = std::numeric_limits<double>::infinity();
    for (int attempt = 0; attempt < settings_.attempts && result.solutions.size() < settings_.solutions; ++attempt)
    {
        ++result.attempts;
        RunResult r = runIk(target, seed, attempt);
        const double miss =
            r.positionError / target.positionTolerance + r.orientationError / target.orientationTolerance;
        if (miss < closest)
        {
            closest = miss;
            result.closestPositionError = r.positionError;
            result.closestOrientationError = r.orientationError;
        }
        if (!r.converged)
            continue;
        ++result.converged;
        if (collision_)
        {
            CollisionReport report = collision_->check(r.q.data(), CollisionQuery{false, true});
            if (report.collision)
            {
                if (result.colliding++ == 0)
                {
                    result.collidingSolution = r.q;
                    result.collision = std::move(report);
                }
                continue;
            }
        }
        const bool seen =
            std::any_of(result.solutions.begin(), result.solutions.end(),
                        [&](const ToolIkSolution &s) { return jointDistance(s.q, r.q) < settings_.distinctDistance; });
        if (!seen)
            result.solutions.push_back({std::move(r.q), attempt, r.positionError, r.orientationError});
    }
    std::stable_sort(result.solutions.begin(), result.solutions.end(),
                     [&](const ToolIkSolution &a, const ToolIkSolution &b)
                     { return jointDistance(a.q, seed) < jointDistance(b.q, seed); });
    if (result.solutions.empty())
        explainFailure(target, result);
    return result;
}

double ToolIk::reach() const
{
    const RobotModel &m = *robot_;
    double total = 0.0;
    bool pastFirstJoint = false;
    for (int l : m.toolChain())
    {
        const Link &link = m.links()[static_cast<std::size_t>(l)];
        if (pastFirstJoint)
            total += link.jointOrigin.translation().norm();
        if (link.joint >= 0)
        {
            pastFirstJoint = true;
            if (link.prismatic)
            {
                const JointInfo &j = m.joints()[static_cast<std::size_t>(link.joint)];
                total += std::max(std::abs(j.lower), std::abs(j.upper));
            }
        }
    }
    return total;
}

void ToolIk::explainFailure(const ToolPoseTarget &target, ToolIkResult &result) const
{
    const std::string runs = std::to_string(result.attempts) + " IK run" + (result.attempts == 1 ? "" : "s");
    if (result.converged > 0)
    {
        result.failure = ToolIkFailure::InCollision;
        result.message = "only reachable in collision: all " + std::to_string(result.colliding) + " solutions of " +
                         runs + " collide (the first: " + result.collision.describe() + ")";
        return;
    }
    // The first actuated joint of the tool chain pivots in place (a prismatic one's travel is in reach()).
    const RobotModel &m = *robot_;
    const std::vector<Eigen::Isometry3d> poses = m.linkPoses(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.dof())));
    for (int l : m.toolChain())
    {
        const Link &link = m.links()[static_cast<std::size_t>(l)];
        if (link.joint < 0)
            continue;
        const double distance = (target.position - poses[static_cast<std::size_t>(l)].translation()).norm();
        const double reachable = reach();
        if (distance > reachable + target.positionTolerance)
        {
            result.failure = ToolIkFailure::OutOfReach;
            result.message = "out of reach: the target is " + number(distance) + " m from joint '" + link.jointName +
                             "', the arm reaches at most " + number(reachable) + " m";
            return;
        }
        break;
    }
    result.failure = ToolIkFailure::NotReached;
    std::string miss = number(result.closestPositionError * 1000.0) + " mm";
    if (target.orientation)
        miss += " and " + number(result.closestOrientationError * 180.0 / M_PI) + " deg";
    result.message = "not reached within the joint limits: the closest of " + runs + " stopped " + miss +
                     " from the target (tolerance " + number(target.positionTolerance * 1000.0) + " mm" +
                     (target.orientation ? ", " + number(target.orientationTolerance * 180.0 / M_PI) + " deg" : "") +
                     ")";
}

}  // namespace pathlab::core
