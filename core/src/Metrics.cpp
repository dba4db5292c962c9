#include "pathlab/core/Metrics.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "pathlab/core/Error.h"
#include "pathlab/core/JointStateSpace.h"

namespace pathlab::core
{

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{

using Vec = std::vector<double>;

/// Most samples a curvature resampling may take (a 1 km path at 1 mm); bounds memory for odd inputs.
constexpr std::size_t kMaxCurvatureSamples = 1000000;
/// Curvature input is densified so tool points are at most spacing / this apart: resampled points on chords
/// then deviate from the true curve by under 1/32² of the resampling's own sagitta (curvature error < 0.2 %).
constexpr double kCurvatureOversampling = 32.0;

double distance(const Vec &a, const Vec &b)
{
    double d = 0.0;
    for (std::size_t j = 0; j < a.size(); ++j)
        d += (b[j] - a[j]) * (b[j] - a[j]);
    return std::sqrt(d);
}

double distance(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
{
    return (b - a).norm();
}

Vec lerp(const Vec &a, const Vec &b, double f)
{
    Vec q(a.size());
    for (std::size_t j = 0; j < a.size(); ++j)
        q[j] = a[j] + f * (b[j] - a[j]);
    return q;
}

Eigen::Vector3d lerp(const Eigen::Vector3d &a, const Eigen::Vector3d &b, double f)
{
    return a + f * (b - a);
}

template <class Point>
double lengthOf(const std::vector<Point> &points)
{
    double total = 0.0;
    for (std::size_t i = 1; i < points.size(); ++i)
        total += distance(points[i - 1], points[i]);
    return total;
}

template <class Point>
std::vector<Point> resample(const std::vector<Point> &points, std::size_t count)
{
    if (count < 2)
        throw Error("resampleByArcLength: need at least 2 points, asked for " + std::to_string(count));
    if (points.empty())
        throw Error("resampleByArcLength: empty path");
    std::vector<double> s(points.size(), 0.0);
    for (std::size_t i = 1; i < points.size(); ++i)
        s[i] = s[i - 1] + distance(points[i - 1], points[i]);
    const double length = s.back();
    if (!(length > 0.0))
        return std::vector<Point>(count, points.front());
    std::vector<Point> out;
    out.reserve(count);
    std::size_t seg = 0;
    const std::size_t last = points.size() - 1;
    for (std::size_t k = 0; k < count; ++k)
    {
        if (k + 1 == count)
        {
            out.push_back(points.back());  // exactly the end, not the end up to rounding
            break;
        }
        const double target = length * static_cast<double>(k) / static_cast<double>(count - 1);
        while (seg + 1 < last && s[seg + 1] < target)
            ++seg;
        const double len = s[seg + 1] - s[seg];
        const double f = len > 0.0 ? std::clamp((target - s[seg]) / len, 0.0, 1.0) : 0.0;
        out.push_back(lerp(points[seg], points[seg + 1], f));
    }
    return out;
}

/// Tool points of @p dense, each joint step further split so tool points are at most @p maxGap apart
/// (straight joint steps are curves in the workspace).
std::vector<Eigen::Vector3d> fineToolPath(const PlanningProblem &problem, const std::vector<Vec> &dense,
                                          const std::vector<Eigen::Vector3d> &tool, double maxGap)
{
    std::vector<Eigen::Vector3d> fine;
    fine.push_back(tool.front());
    for (std::size_t i = 1; i < dense.size(); ++i)
    {
        const double gap = (tool[i] - tool[i - 1]).norm();
        const auto pieces = std::min<std::size_t>(
            kMaxCurvatureSamples, std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(gap / maxGap))));
        for (std::size_t m = 1; m < pieces; ++m)
        {
            const Vec q = lerp(dense[i - 1], dense[i], static_cast<double>(m) / static_cast<double>(pieces));
            fine.push_back(problem.toolPoint(q.data()));
        }
        fine.push_back(tool[i]);
    }
    return fine;
}

double readStatusKb(const std::string &text, const std::string &key)
{
    const auto at = text.find(key + ":");
    if (at == std::string::npos)
        return 0.0;
    std::istringstream in(text.substr(at + key.size() + 1));
    double kb = 0.0;
    in >> kb;
    return in ? kb : 0.0;
}

}  // namespace

MemoryUsage currentMemoryUsage()
{
    std::ifstream file("/proc/self/status");
    if (!file)
        return {};
    std::stringstream text;
    text << file.rdbuf();
    const std::string status = text.str();
    return {readStatusKb(status, "VmRSS") / 1024.0, readStatusKb(status, "VmHWM") / 1024.0};
}

double polylineLength(const std::vector<std::vector<double>> &path)
{
    return lengthOf(path);
}

double polylineLength(const std::vector<Eigen::Vector3d> &points)
{
    return lengthOf(points);
}

std::vector<std::vector<double>> densify(const std::vector<std::vector<double>> &path, double maxStep)
{
    if (!(maxStep > 0.0))
        throw Error("densify: the step must be positive");
    std::vector<Vec> out;
    if (path.empty())
        return out;
    out.push_back(path.front());
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        const auto n =
            std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(distance(path[i - 1], path[i]) / maxStep)));
        for (std::size_t k = 1; k < n; ++k)
            out.push_back(lerp(path[i - 1], path[i], static_cast<double>(k) / static_cast<double>(n)));
        out.push_back(path[i]);
    }
    return out;
}

std::vector<std::vector<double>> resampleByArcLength(const std::vector<std::vector<double>> &path, std::size_t count)
{
    return resample(path, count);
}

std::vector<Eigen::Vector3d> resampleByArcLength(const std::vector<Eigen::Vector3d> &points, std::size_t count)
{
    return resample(points, count);
}

og::PathGeometric toOmplPath(const ob::SpaceInformationPtr &si, const std::vector<std::vector<double>> &path)
{
    const unsigned int dim = si->getStateDimension();
    const JointStateLayout layout(*si->getStateSpace());
    og::PathGeometric out(si);
    ob::State *state = si->allocState();
    for (std::size_t i = 0; i < path.size(); ++i)
    {
        if (path[i].size() != dim)
        {
            si->freeState(state);
            throw Error("waypoint " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                        " values, the state space " + std::to_string(dim));
        }
        layout.write(path[i].data(), state);
        out.append(state);  // copies
    }
    si->freeState(state);
    return out;
}

double resampledSmoothness(const ob::SpaceInformationPtr &si, const std::vector<std::vector<double>> &path,
                           std::size_t samples)
{
    if (path.empty())
        return 0.0;
    if (samples == 0)
        return toOmplPath(si, path).smoothness();
    if (samples < 3)
        throw Error("smoothness needs at least 3 resampled states (0 for the path as given), got " +
                    std::to_string(samples));
    // OMPL's own definition, on states of equal spacing: its per-corner term 2·angle/(a + b) divides by the
    // segment lengths, so on the raw path it mostly measures how finely the planner happened to sample.
    return toOmplPath(si, resample(path, samples)).smoothness();
}

double circumscribedCurvature(const Eigen::Vector3d &p0, const Eigen::Vector3d &p1, const Eigen::Vector3d &p2)
{
    const Eigen::Vector3d a = p1 - p0;
    const Eigen::Vector3d b = p2 - p1;
    const double na = a.norm();
    const double nb = b.norm();
    if (na == 0.0 || nb == 0.0)
        return 0.0;  // a repeated point has no circle; its neighbours' triples measure the turn
    const double nc = (a + b).norm();
    if (nc <= 1e-12 * (na + nb))
        return 2.0 / std::max(na, nb);  // reversal: the smallest circle through the points has p0 p1 as diameter
    return 2.0 * a.cross(b).norm() / (na * nb * nc);
}

double peakCurvature(const std::vector<Eigen::Vector3d> &points, double spacing)
{
    if (!(spacing > 0.0))
        throw Error("curvature spacing must be positive");
    if (points.size() < 2)
        return 0.0;
    const double length = lengthOf(points);
    if (!(length > 0.0))
        return 0.0;
    const auto steps =
        std::clamp<std::size_t>(static_cast<std::size_t>(std::llround(length / spacing)), 2, kMaxCurvatureSamples);
    const std::vector<Eigen::Vector3d> even = resample(points, steps + 1);
    double peak = 0.0;
    for (std::size_t i = 1; i + 1 < even.size(); ++i)
        peak = std::max(peak, circumscribedCurvature(even[i - 1], even[i], even[i + 1]));
    return peak;
}

PathMetrics computeMetrics(const PlanningProblem &problem, const std::vector<std::vector<double>> &wrappedPath,
                           const MetricsSettings &settings)
{
    // Every metric below takes straight lines between waypoints: continuous joints go the short way round.
    const std::vector<Vec> jointPath = unwrapJointPath(wrappedPath, continuousJoints(problem.robot()));
    PathMetrics m;
    m.waypoints = jointPath.size();
    if (jointPath.empty())
    {
        m.recheckMessage = "no path";
        m.memory = currentMemoryUsage();
        return m;
    }
    const std::size_t dof = problem.robot().dof();
    for (std::size_t i = 0; i < jointPath.size(); ++i)
        if (jointPath[i].size() != dof)
            throw Error("metrics: waypoint " + std::to_string(i) + " has " + std::to_string(jointPath[i].size()) +
                        " values, robot '" + problem.robot().name() + "' has " + std::to_string(dof) + " joints");
    if (settings.smoothnessSamples < 0 || settings.smoothnessSamples == 1 || settings.smoothnessSamples == 2)
        throw Error("metrics: smoothnessSamples must be 0 (the path as given) or at least 3");
    if (!(settings.curvatureSpacing > 0.0) || !std::isfinite(settings.curvatureSpacing))
        throw Error("metrics: curvatureSpacing must be a positive length (m)");

    m.jointPathLength = polylineLength(jointPath);

    // Densified at the motion step: the states the planner's motion checks vouched for, and where the tool path
    // of an arm (curved even on straight joint segments) is measured.
    const std::vector<Vec> dense = densify(jointPath, problem.motionStep());
    std::vector<Eigen::Vector3d> tool;
    tool.reserve(dense.size());
    for (const Vec &q : dense)
        tool.push_back(problem.toolPoint(q.data()));
    m.toolPathLengthMm = polylineLength(tool) * 1000.0;

    m.smoothness = resampledSmoothness(problem.spaceInformation(), jointPath,
                                       static_cast<std::size_t>(settings.smoothnessSamples));

    m.peakCurvature =
        peakCurvature(fineToolPath(problem, dense, tool, settings.curvatureSpacing / kCurvatureOversampling),
                      settings.curvatureSpacing);

    if (settings.clearance)
    {
        double least = std::numeric_limits<double>::infinity();
        std::size_t at = 0;
        for (std::size_t i = 0; i < dense.size(); ++i)
        {
            const double c = problem.collision().clearance(dense[i].data());
            if (c < least)
            {
                least = c;
                at = i;
            }
        }
        m.minClearanceMm = least * 1000.0;
        if (std::isfinite(least))
        {
            const DistanceReport closest = problem.collision().distance(dense[at].data());
            m.clearanceLink = closest.link;
            m.clearanceObstacle = closest.obstacle;
        }
    }

    const JointLimits limits = jointLimits(problem.robot());
    for (TimingMode mode : {TimingMode::Trapezoidal, TimingMode::Smooth})
    {
        TimingSettings timing = settings.timing;
        timing.mode = mode;
        const Trajectory trajectory = timeParameterize(jointPath, limits, timing);
        const double jerk = integratedSquaredJerk(trajectory);
        (mode == TimingMode::Trapezoidal ? m.traversalTimeTrapezoidal : m.traversalTimeSmooth) = trajectory.duration;
        (mode == TimingMode::Trapezoidal ? m.integratedSquaredJerkTrapezoidal : m.integratedSquaredJerkSmooth) = jerk;
        if (mode == settings.timing.mode)
        {
            m.traversalTime = trajectory.duration;
            m.integratedSquaredJerk = jerk;
            m.stops = trajectory.stops;
        }
    }

    if (settings.recheck)
    {
        m.recheckMessage = recheckPath(problem, jointPath, settings.recheckSubdivisions);
        m.recheckValid = m.recheckMessage.empty();
    }
    m.memory = currentMemoryUsage();
    return m;
}

PathMetrics computePlanMetrics(const PlanningProblem &problem, const PlanResult &result,
                               const MetricsSettings &settings)
{
    PathMetrics m = computeMetrics(problem, result.jointPath, settings);
    m.planningTime = result.planningTime;
    m.collisionChecks = result.collisionChecks;
    return m;
}

}  // namespace pathlab::core
