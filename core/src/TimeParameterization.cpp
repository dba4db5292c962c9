#include "pathlab/core/TimeParameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "pathlab/core/Error.h"
#include "pathlab/core/JointStateSpace.h"
#include "pathlab/core/RobotModel.h"

namespace pathlab::core
{

namespace
{

using Vec = std::vector<double>;

/// Segments shorter than this (path units) are repeated waypoints and skipped.
constexpr double kMinSegment = 1e-12;
/// Tangent components below this are treated as zero when projecting limits onto the tangent.
constexpr double kMinComponent = 1e-12;

/// The path as the profile sees it: points, cumulative arc length, unit direction of each segment and (Smooth
/// only) the discrete curvature q'' at each point.
struct Polyline
{
    std::vector<Vec> points;
    Vec s;                   ///< arc length at each point
    std::vector<Vec> dir;    ///< one unit vector per segment
    std::vector<Vec> curve;  ///< per point; empty in Trapezoidal mode
    Vec x;                   ///< Smooth: ṡ² the profile chose at each point
};

/// A stretch of constant path acceleration: s(τ) = s0 + v0 τ + a τ²/2 for τ in [0, duration].
struct Piece
{
    double t0 = 0.0;
    double duration = 0.0;
    double s0 = 0.0;
    double v0 = 0.0;
    double a = 0.0;
};

double norm(const Vec &v)
{
    double n = 0.0;
    for (double x : v)
        n += x * x;
    return std::sqrt(n);
}

void validate(const std::vector<Vec> &path, const JointLimits &limits, const TimingSettings &settings)
{
    const std::size_t dof = limits.velocity.size();
    if (limits.acceleration.size() != dof)
        throw Error("time parameterization: " + std::to_string(dof) + " velocity limits but " +
                    std::to_string(limits.acceleration.size()) + " acceleration limits");
    if (!limits.continuous.empty() && limits.continuous.size() != dof)
        throw Error("time parameterization: " + std::to_string(dof) + " velocity limits but " +
                    std::to_string(limits.continuous.size()) + " continuous-joint flags");
    for (std::size_t j = 0; j < dof; ++j)
    {
        if (!(limits.velocity[j] > 0.0) || !std::isfinite(limits.velocity[j]))
            throw Error("time parameterization: joint " + std::to_string(j) +
                        " needs a positive, finite velocity limit (URDF <limit velocity>), got " +
                        std::to_string(limits.velocity[j]));
        if (!(limits.acceleration[j] > 0.0) || !std::isfinite(limits.acceleration[j]))
            throw Error("time parameterization: joint " + std::to_string(j) +
                        " needs a positive, finite acceleration limit (pathlab:acceleration), got " +
                        std::to_string(limits.acceleration[j]));
    }
    if (path.empty())
        throw Error("time parameterization: empty path");
    for (std::size_t i = 0; i < path.size(); ++i)
    {
        if (path[i].size() != dof)
            throw Error("time parameterization: waypoint " + std::to_string(i) + " has " +
                        std::to_string(path[i].size()) + " values, the limits " + std::to_string(dof));
        for (double v : path[i])
            if (!std::isfinite(v))
                throw Error("time parameterization: waypoint " + std::to_string(i) + " is not finite");
    }
    if (!(settings.dt > 0.0) || !std::isfinite(settings.dt))
        throw Error("time parameterization: dt must be a positive number of seconds");
    if (!(settings.pathStep > 0.0) || !std::isfinite(settings.pathStep))
        throw Error("time parameterization: pathStep must be positive");
    if (!(settings.stopAngle >= 0.0))
        throw Error("time parameterization: stopAngle must be >= 0");
}

/// The waypoints without repeated ones, with arc length and directions.
Polyline basePolyline(const std::vector<Vec> &path)
{
    Polyline line;
    line.points.push_back(path.front());
    line.s.push_back(0.0);
    for (std::size_t i = 1; i < path.size(); ++i)
    {
        Vec d(path[i].size());
        for (std::size_t j = 0; j < d.size(); ++j)
            d[j] = path[i][j] - line.points.back()[j];
        const double len = norm(d);
        if (len <= kMinSegment)
            continue;
        for (double &x : d)
            x /= len;
        line.dir.push_back(std::move(d));
        line.points.push_back(path[i]);
        line.s.push_back(line.s.back() + len);
    }
    return line;
}

/// Largest path speed and acceleration for which every joint stays within its limits while moving along
/// the unit direction @p d: |d_j| ṡ ≤ v_j and |d_j| s̈ ≤ a_j.
std::pair<double, double> projectedLimits(const Vec &d, const JointLimits &limits)
{
    double v = std::numeric_limits<double>::infinity();
    double a = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < d.size(); ++j)
    {
        const double c = std::abs(d[j]);
        if (c <= kMinComponent)
            continue;
        v = std::min(v, limits.velocity[j] / c);
        a = std::min(a, limits.acceleration[j] / c);
    }
    return {v, a};
}

/// Angle (rad) between two unit vectors; 2·asin(|u − w|/2) stays accurate for tiny angles, where acos does not.
double turnAngle(const Vec &u, const Vec &w)
{
    double d2 = 0.0;
    for (std::size_t j = 0; j < u.size(); ++j)
        d2 += (u[j] - w[j]) * (u[j] - w[j]);
    return 2.0 * std::asin(std::min(1.0, std::sqrt(d2) / 2.0));
}

/// Appends pieces for a rest-to-rest synchronized trapezoid of @p length from arc length @p s0.
void appendTrapezoid(std::vector<Piece> &pieces, double &t, double s0, double length, double vMax, double aMax)
{
    double ta = vMax / aMax;
    double tc = 0.0;
    double vPeak = vMax;
    if (length >= vMax * vMax / aMax)
        tc = length / vMax - vMax / aMax;
    else
    {
        // Triangular: accelerate over half the distance, decelerate over the other half.
        ta = std::sqrt(length / aMax);
        vPeak = aMax * ta;
    }
    const double sAccel = 0.5 * aMax * ta * ta;
    pieces.push_back({t, ta, s0, 0.0, aMax});
    t += ta;
    if (tc > 0.0)
    {
        pieces.push_back({t, tc, s0 + sAccel, vPeak, 0.0});
        t += tc;
    }
    pieces.push_back({t, ta, s0 + length - sAccel, vPeak, -aMax});
    t += ta;
}

/// Trapezoidal mode: stop-to-stop moves. Returns the number of interior stops.
std::size_t trapezoidalPieces(const Polyline &line, const JointLimits &limits, const TimingSettings &settings,
                              std::vector<Piece> &pieces)
{
    const std::size_t segments = line.dir.size();
    std::size_t stops = 0;
    double t = 0.0;
    std::size_t first = 0;
    while (first < segments)
    {
        // A move runs until the next waypoint that turns by more than stopAngle.
        std::size_t last = first;
        while (last + 1 < segments && turnAngle(line.dir[last], line.dir[last + 1]) <= settings.stopAngle)
            ++last;
        // One profile for the whole move, bounded by its most limiting segment and joint, so the joints stay
        // synchronized (on the straight line) throughout.
        double vMax = std::numeric_limits<double>::infinity();
        double aMax = std::numeric_limits<double>::infinity();
        for (std::size_t k = first; k <= last; ++k)
        {
            const auto [v, a] = projectedLimits(line.dir[k], limits);
            vMax = std::min(vMax, v);
            aMax = std::min(aMax, a);
        }
        appendTrapezoid(pieces, t, line.s[first], line.s[last + 1] - line.s[first], vMax, aMax);
        first = last + 1;
        if (first < segments)
            ++stops;
    }
    return stops;
}

/// Smooth mode's path: every segment split into equal steps no longer than pathStep (waypoints kept), with
/// the discrete curvature (u_i − u_{i−1}) / ((Δs_{i−1} + Δs_i)/2) at each interior point.
Polyline resampled(const Polyline &base, double step)
{
    Polyline line;
    const std::size_t segments = base.dir.size();
    std::vector<std::size_t> counts(segments);
    std::size_t total = 0;
    for (std::size_t k = 0; k < segments; ++k)
    {
        counts[k] = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil((base.s[k + 1] - base.s[k]) / step)));
        total += counts[k];
    }
    // The profile lives on grid points; one interval from rest to rest would have no point to reach speed at.
    if (total == 1)
        counts[0] = 2;
    line.points.push_back(base.points.front());
    line.s.push_back(0.0);
    for (std::size_t k = 0; k < segments; ++k)
    {
        const double len = base.s[k + 1] - base.s[k];
        for (std::size_t m = 1; m <= counts[k]; ++m)
        {
            if (m == counts[k])
            {
                line.points.push_back(base.points[k + 1]);
                line.s.push_back(base.s[k + 1]);
            }
            else
            {
                const double f = static_cast<double>(m) / static_cast<double>(counts[k]);
                Vec q(base.points[k].size());
                for (std::size_t j = 0; j < q.size(); ++j)
                    q[j] = base.points[k][j] + f * (base.points[k + 1][j] - base.points[k][j]);
                line.points.push_back(std::move(q));
                line.s.push_back(base.s[k] + f * len);
            }
            line.dir.push_back(base.dir[k]);
        }
    }
    const std::size_t n = line.points.size();
    const std::size_t dof = line.points.front().size();
    line.curve.assign(n, Vec(dof, 0.0));
    for (std::size_t i = 1; i + 1 < n; ++i)
    {
        const double half = 0.5 * (line.s[i + 1] - line.s[i - 1]);
        for (std::size_t j = 0; j < dof; ++j)
            line.curve[i][j] = (line.dir[i][j] - line.dir[i - 1][j]) / half;
    }
    return line;
}

/// Joint acceleration constraints at one grid point, as bounds on the path acceleration u = s̈ for a given
/// x = ṡ²: for every joint j and adjacent tangent d, |d_j u + c_j x| ≤ a_j, i.e.
/// −w + β x ≤ u ≤ w + β x with w = a_j/|d_j|, β = −c_j/d_j. Joints with d_j = 0 bound x alone.
struct AccelConstraints
{
    Vec w;
    Vec beta;
    double xCap = std::numeric_limits<double>::infinity();

    std::pair<double, double> bounds(double x) const
    {
        double lo = -std::numeric_limits<double>::infinity();
        double hi = std::numeric_limits<double>::infinity();
        for (std::size_t p = 0; p < w.size(); ++p)
        {
            lo = std::max(lo, -w[p] + beta[p] * x);
            hi = std::min(hi, w[p] + beta[p] * x);
        }
        return {lo, hi};
    }

    /// Largest x at this point such that the step arriving here, u = r·(x − xPrev) with r = 1/(2Δs), keeps to
    /// this point's acceleration-side bounds u ≤ w + βx (linear in x). Without it an interval would be checked at
    /// its start only, and arriving at a turn while still accelerating would overshoot the limit there. (The
    /// deceleration side is the backward pass's business.)
    double arrivingLimit(double xPrev, double r) const
    {
        double x = std::numeric_limits<double>::infinity();
        for (std::size_t p = 0; p < w.size(); ++p)
            if (const double k = r - beta[p]; k > 0.0)
                x = std::min(x, (w[p] + r * xPrev) / k);
        return x;
    }

    /// Largest x at this point such that the step leaving it, u = r·(xNext − x), keeps to this point's
    /// deceleration-side bounds u ≥ −w + βx.
    double leavingLimit(double xNext, double r) const
    {
        double x = std::numeric_limits<double>::infinity();
        for (std::size_t p = 0; p < w.size(); ++p)
            if (const double k = r + beta[p]; k > 0.0)
                x = std::min(x, (r * xNext + w[p]) / k);
        return x;
    }

    /// Largest x with a feasible u: lower_p(x) ≤ upper_q(x) for all p, q (a 2-variable LP, solved exactly).
    double xMax() const
    {
        double x = xCap;
        for (std::size_t p = 0; p < w.size(); ++p)
            for (std::size_t q = 0; q < w.size(); ++q)
                if (beta[p] > beta[q])
                    x = std::min(x, (w[p] + w[q]) / (beta[p] - beta[q]));
        return x;
    }
};

/// Smooth mode: TOPP-style passes in x = ṡ² over the resampled path.
std::size_t smoothPieces(Polyline &line, const JointLimits &limits, std::vector<Piece> &pieces)
{
    const std::size_t n = line.points.size() - 1;  // intervals
    const std::size_t dof = limits.velocity.size();
    std::vector<AccelConstraints> constraints(n + 1);
    Vec mvc(n + 1, std::numeric_limits<double>::infinity());  // maximum velocity curve, in x
    for (std::size_t i = 0; i <= n; ++i)
    {
        AccelConstraints &c = constraints[i];
        for (std::size_t side = 0; side < 2; ++side)
        {
            if ((side == 0 && i == 0) || (side == 1 && i == n))
                continue;
            const Vec &d = line.dir[side == 0 ? i - 1 : i];
            for (std::size_t j = 0; j < dof; ++j)
            {
                const double dj = std::abs(d[j]);
                if (dj <= kMinComponent)
                {
                    // Still on this side, joint j takes the whole turn term: |c_j| x ≤ a_j whatever u is.
                    if (std::abs(line.curve[i][j]) > 0.0)
                        c.xCap = std::min(c.xCap, limits.acceleration[j] / std::abs(line.curve[i][j]));
                    continue;
                }
                const double vx = limits.velocity[j] / dj;
                mvc[i] = std::min(mvc[i], vx * vx);
                c.w.push_back(limits.acceleration[j] / dj);
                c.beta.push_back(-line.curve[i][j] / d[j]);
            }
        }
        mvc[i] = std::min(mvc[i], c.xMax());
    }

    Vec x = mvc;
    x[0] = 0.0;
    x[n] = 0.0;
    // Forward passes accelerate as hard as allowed, backward passes decelerate as hard as allowed; each step's
    // u is checked against the constraints at both of its ends. Each pass only lowers x, but lowering a point
    // changes the u of its other step, so the pair repeats until nothing moves (two or three rounds in practice).
    for (int round = 0; round < 50; ++round)
    {
        double change = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const double ds = line.s[i + 1] - line.s[i];
            const double hi = constraints[i].bounds(x[i]).second;
            const double arriving = constraints[i + 1].arrivingLimit(x[i], 1.0 / (2.0 * ds));
            const double next = std::max(0.0, std::min({x[i + 1], x[i] + 2.0 * ds * hi, arriving}));
            change = std::max(change, x[i + 1] - next);
            x[i + 1] = next;
        }
        for (std::size_t i = n; i-- > 0;)
        {
            const double ds = line.s[i + 1] - line.s[i];
            const double lo = constraints[i + 1].bounds(x[i + 1]).first;
            const double leaving = constraints[i].leavingLimit(x[i + 1], 1.0 / (2.0 * ds));
            const double prev = std::max(0.0, std::min({x[i], x[i + 1] - 2.0 * ds * lo, leaving}));
            change = std::max(change, x[i] - prev);
            x[i] = prev;
        }
        if (change <= 1e-12 * (1.0 + *std::max_element(x.begin(), x.end())))
            break;
    }
    line.x = x;

    double t = 0.0;
    std::size_t stops = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
        const double ds = line.s[i + 1] - line.s[i];
        const double v0 = std::sqrt(x[i]);
        const double v1 = std::sqrt(x[i + 1]);
        if (i > 0 && x[i] == 0.0)
            ++stops;
        if (v0 + v1 > 1e-12)
        {
            // Constant path acceleration from v0 to v1 over ds.
            const double duration = 2.0 * ds / (v0 + v1);
            pieces.push_back({t, duration, line.s[i], v0, (x[i + 1] - x[i]) / (2.0 * ds)});
            t += duration;
        }
        else
        {
            // At rest at both ends (only when the constraints force a stop): a triangle over this step.
            const double a = projectedLimits(line.dir[i], limits).second;
            const double half = std::sqrt(ds / a);
            pieces.push_back({t, half, line.s[i], 0.0, a});
            pieces.push_back({t + half, half, line.s[i] + 0.5 * ds, a * half, -a});
            t += 2.0 * half;
        }
    }
    return stops;
}

}  // namespace

JointLimits jointLimits(const RobotModel &robot)
{
    JointLimits limits;
    for (const JointInfo &j : robot.joints())
    {
        limits.velocity.push_back(j.velocity);
        limits.acceleration.push_back(j.acceleration);
        limits.continuous.push_back(j.continuous);
    }
    return limits;
}

double trapezoidDuration(double distance, double velocity, double acceleration)
{
    if (distance <= 0.0)
        return 0.0;
    if (distance >= velocity * velocity / acceleration)
        return distance / velocity + velocity / acceleration;
    return 2.0 * std::sqrt(distance / acceleration);
}

Trajectory timeParameterize(const std::vector<std::vector<double>> &wrappedPath, const JointLimits &limits,
                            const TimingSettings &settings)
{
    validate(wrappedPath, limits, settings);
    // Continuous joints move the short way round between waypoints, as the planners interpolated them.
    const std::vector<Vec> path = unwrapJointPath(wrappedPath, limits.continuous);
    const std::size_t dof = limits.velocity.size();
    Trajectory trajectory;

    Polyline line = basePolyline(path);
    if (line.dir.empty())
    {
        trajectory.t.push_back(0.0);
        trajectory.q.push_back(path.front());
        trajectory.qd.emplace_back(dof, 0.0);
        trajectory.qdd.emplace_back(dof, 0.0);
        return trajectory;
    }

    std::vector<Piece> pieces;
    if (settings.mode == TimingMode::Trapezoidal)
        trajectory.stops = trapezoidalPieces(line, limits, settings, pieces);
    else
    {
        line = resampled(line, settings.pathStep);
        trajectory.stops = smoothPieces(line, limits, pieces);
    }
    trajectory.duration = pieces.back().t0 + pieces.back().duration;

    // Uniform samples ending exactly at the goal; the tolerance keeps 1.5 s / 0.01 s at 150 periods.
    const auto periods = static_cast<std::size_t>(std::max(1.0, std::ceil(trajectory.duration / settings.dt - 1e-9)));
    trajectory.dt = trajectory.duration / static_cast<double>(periods);
    const double length = line.s.back();
    Vec t0s;
    t0s.reserve(pieces.size());
    for (const Piece &p : pieces)
        t0s.push_back(p.t0);

    for (std::size_t k = 0; k <= periods; ++k)
    {
        const double t = k == periods ? trajectory.duration : static_cast<double>(k) * trajectory.dt;
        const auto pi = static_cast<std::size_t>(
            std::max<std::ptrdiff_t>(0, std::upper_bound(t0s.begin(), t0s.end(), t) - t0s.begin() - 1));
        const Piece &p = pieces[pi];
        const double tau = std::clamp(t - p.t0, 0.0, p.duration);
        const double s = std::clamp(p.s0 + p.v0 * tau + 0.5 * p.a * tau * tau, 0.0, length);
        const double sd = std::max(0.0, p.v0 + p.a * tau);
        const double sdd = p.a;

        const auto seg = static_cast<std::size_t>(
            std::clamp<std::ptrdiff_t>(std::upper_bound(line.s.begin(), line.s.end(), s) - line.s.begin() - 1, 0,
                                       static_cast<std::ptrdiff_t>(line.dir.size()) - 1));
        const Vec &d = line.dir[seg];
        const double along = s - line.s[seg];
        Vec q(dof), qd(dof), qdd(dof);
        for (std::size_t j = 0; j < dof; ++j)
        {
            q[j] = line.points[seg][j] + along * d[j];
            qd[j] = d[j] * sd;
            qdd[j] = d[j] * sdd;
        }
        if (!line.curve.empty())
        {
            // The turn at the nearer grid point, c_k·ṡ_k², spread over the half-steps beside it: the term the
            // profile's constraints were written for (with ṡ_k, not the speed here).
            const std::size_t near = along < 0.5 * (line.s[seg + 1] - line.s[seg]) ? seg : seg + 1;
            for (std::size_t j = 0; j < dof; ++j)
                qdd[j] += line.curve[near][j] * line.x[near];
        }
        if (k == periods)
            q = line.points.back();  // exactly the goal, not the goal up to rounding
        trajectory.t.push_back(t);
        trajectory.q.push_back(std::move(q));
        trajectory.qd.push_back(std::move(qd));
        trajectory.qdd.push_back(std::move(qdd));
    }
    return trajectory;
}

double integratedSquaredJerk(const Trajectory &trajectory, bool atRestOutside)
{
    const std::size_t n = trajectory.qdd.size();
    if (n == 0)
        return 0.0;
    const std::size_t dof = trajectory.qdd.front().size();
    double total = 0.0;
    auto add = [&](const std::vector<double> *a, const std::vector<double> *b, double h)
    {
        if (!(h > 0.0))
            return;
        for (std::size_t j = 0; j < dof; ++j)
        {
            const double da = (b != nullptr ? (*b)[j] : 0.0) - (a != nullptr ? (*a)[j] : 0.0);
            total += da * da / h;  // (Δa/h)² · h
        }
    };
    for (std::size_t k = 0; k + 1 < n; ++k)
        add(&trajectory.qdd[k], &trajectory.qdd[k + 1], trajectory.t[k + 1] - trajectory.t[k]);
    if (atRestOutside && trajectory.dt > 0.0)
    {
        add(nullptr, &trajectory.qdd.front(), trajectory.dt);
        add(&trajectory.qdd.back(), nullptr, trajectory.dt);
    }
    return total;
}

}  // namespace pathlab::core
