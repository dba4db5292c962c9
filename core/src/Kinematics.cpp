// Over 800 lines: the 5250's closed form (labvolt5250.md's derivation, all branches) and the numerical IK share
// the chain's frames and limits here; the split into one file each is left to a later change.
#include "pathlab/core/Kinematics.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Cholesky>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

constexpr double kTwoPi = 2.0 * M_PI;
/// Shape checks on the URDF (m or rad). Loose enough for URDFs that write π/2 with six digits.
constexpr double kShapeTolerance = 1e-6;
/// A joint value this far outside its limits (rounding) is clamped instead of rejected.
constexpr double kLimitSlack = 1e-10;
/// Reach test slack on cos(elbow): targets exactly at full stretch stay reachable despite rounding.
constexpr double kReachSlack = 1e-12;
/// Position-only IK, nearest-only mode: a local answer farther than this from the seed (rad, joint-space
/// distance over joints 1-4) triggers the full search. Path steps move the joints far less.
constexpr double kLocalSearchRadius = 0.3;
/// First pitch step (rad) of that local search's pattern-search phase, and the longest Newton step.
constexpr double kLocalPitchStep = 0.01;
constexpr double kNewtonPitchStep = 0.25;
/// Below this distance from the base axis the azimuth of a point is undefined (m).
constexpr double kOnAxis = 1e-12;

double deg(double rad)
{
    return rad * 180.0 / M_PI;
}

/// To [-pi, pi]; the test first because IK angles are nearly always in range already.
double wrapPi(double a)
{
    return (a >= -M_PI && a <= M_PI) ? a : std::remainder(a, kTwoPi);
}

/// Bit of a branch in solveArm()'s mask: front/back reach, elbow up/down.
constexpr unsigned branchBit(bool back, bool elbowUp)
{
    return 1u << ((back ? 2u : 0u) + (elbowUp ? 0u : 1u));
}

std::string fmt(const char *format, double a, double b = 0.0, double c = 0.0, double d = 0.0)
{
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, format, a, b, c, d);
    return buffer;
}

}  // namespace

const char *ikFailureName(IkFailure failure)
{
    switch (failure)
    {
        case IkFailure::None:
            return "none";
        case IkFailure::OutOfReach:
            return "out of reach";
        case IkFailure::JointLimit:
            return "joint limit";
        case IkFailure::OrientationUnreachable:
            return "orientation unreachable";
    }
    return "unknown";
}

// ---------------------------------------------------------------------------------------------------------
// LabVolt5250Kinematics: shape extraction
// ---------------------------------------------------------------------------------------------------------

LabVolt5250Kinematics::LabVolt5250Kinematics(const RobotModel &model)
{
    const std::string &source = model.sourceName();
    auto shapeError = [&](const std::string &field, const std::string &what)
    {
        return Error(formatLocation(source, 0, 0, field, "not a Lab-Volt 5250-shaped arm: " + what));
    };

    const auto &links = model.links();
    std::vector<int> chainLinks;  // child link of each actuated chain joint
    for (int l : model.toolChain())
        if (links[static_cast<std::size_t>(l)].joint >= 0)
            chainLinks.push_back(l);
    if (chainLinks.size() != kJoints)
        throw shapeError("", "the chain from '" + links.front().name + "' to '" +
                                 links[static_cast<std::size_t>(model.toolLink())].name + "' has " +
                                 std::to_string(chainLinks.size()) + " actuated joints, expected 5");

    // World frames of the joints and the tool at q = 0 (a joint's frame is its child link's frame).
    const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(model.dof()));
    const std::vector<Eigen::Isometry3d> poses = model.linkPoses(zero);
    std::array<Eigen::Vector3d, kJoints> origin;
    std::array<Eigen::Vector3d, kJoints> axis;
    for (std::size_t i = 0; i < kJoints; ++i)
    {
        const Link &link = links[static_cast<std::size_t>(chainLinks[i])];
        const JointInfo &joint = model.joints()[static_cast<std::size_t>(link.joint)];
        if (link.prismatic)
            throw shapeError("joint '" + joint.name + "'", "joint " + std::to_string(i + 1) + " must be revolute");
        jointIndex_[i] = link.joint;
        names_[i] = joint.name;
        lower_[i] = joint.lower;
        upper_[i] = joint.upper;
        continuous_[i] = joint.continuous;
        const Eigen::Isometry3d &frame = poses[static_cast<std::size_t>(chainLinks[i])];
        origin[i] = frame.translation();
        axis[i] = (frame.linear() * link.axis).normalized();
    }
    const Eigen::Isometry3d &tool = poses[static_cast<std::size_t>(model.toolLink())];
    auto jointField = [&](std::size_t i)
    {
        return "joint '" + names_[i] + "'";
    };

    // Joint 1: vertical, through the root origin.
    const Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
    if (axis[0].cross(up).norm() > kShapeTolerance)
        throw shapeError(jointField(0), "the base axis must be vertical (root z) at the zero pose");
    if (std::hypot(origin[0].x(), origin[0].y()) > kShapeTolerance)
        throw shapeError(jointField(0), "the base axis must pass through the root frame's origin");
    p_.sign[0] = axis[0].z() > 0 ? 1.0 : -1.0;

    // Joints 2-4: parallel and horizontal. w = joint 2's axis; the arm's plane has normal w.
    const Eigen::Vector3d w = axis[1];
    if (std::abs(w.z()) > kShapeTolerance)
        throw shapeError(jointField(1), "the shoulder axis must be horizontal at the zero pose");
    for (std::size_t i = 2; i <= 3; ++i)
    {
        if (axis[i].cross(w).norm() > kShapeTolerance)
            throw shapeError(jointField(i), "the elbow and pitch axes must be parallel to the shoulder axis");
        p_.sign[i] = axis[i].dot(w) > 0 ? 1.0 : -1.0;
    }
    p_.sign[1] = 1.0;
    lateral_ = w;
    // Positive rotation about w lifts f = z × w towards z, so elevations grow with joint 2.
    const Eigen::Vector3d f = up.cross(w).normalized();
    p_.baseZero = std::atan2(f.y(), f.x());

    // Joint origins may sit anywhere along their (lateral) axes: project them onto the arm's plane.
    auto inPlane = [&](const Eigen::Vector3d &x)
    {
        return Eigen::Vector2d(x.dot(f), x.z());
    };
    const Eigen::Vector2d shoulder = inPlane(origin[1]);
    const Eigen::Vector2d elbow = inPlane(origin[2]);
    const Eigen::Vector2d wrist = inPlane(origin[3]);
    p_.a1 = shoulder.x();
    p_.d1 = shoulder.y();
    p_.a2 = (elbow - shoulder).norm();
    p_.a3 = (wrist - elbow).norm();
    if (p_.a2 < 1e-6 || p_.a3 < 1e-6)
        throw shapeError(jointField(p_.a2 < 1e-6 ? 2 : 3), "upper arm and forearm must have non-zero length");
    p_.shoulderZero = std::atan2(elbow.y() - shoulder.y(), elbow.x() - shoulder.x());
    p_.elbowZero = std::atan2(wrist.y() - elbow.y(), wrist.x() - elbow.x());

    // Joint 5: the tool axis, in the arm's plane, through the pitch axis and the tool point.
    const Eigen::Vector3d u = axis[4];
    if (std::abs(u.dot(w)) > kShapeTolerance)
        throw shapeError(jointField(4), "the roll axis must be perpendicular to the pitch axis");
    if (std::abs(origin[4].dot(w)) > kShapeTolerance)
        throw shapeError(jointField(4), "the roll axis must lie in the arm's vertical plane (no lateral offset)");
    const Eigen::Vector3d wristPoint = origin[3] - origin[3].dot(w) * w;
    if ((wristPoint - origin[4]).cross(u).norm() > kShapeTolerance)
        throw shapeError(jointField(4), "the roll axis must intersect the pitch axis");
    if ((tool.translation() - origin[4]).cross(u).norm() > kShapeTolerance)
        throw shapeError("link '" + links[static_cast<std::size_t>(model.toolLink())].name + "'",
                         "the tool point must lie on the roll axis");
    p_.d5 = (tool.translation() - wristPoint).dot(u);
    p_.pitchZero = std::atan2(u.z(), u.dot(f));
    p_.sign[4] = 1.0;
    toolAxis_ = u;
    toolZero_ = tool.linear();
    toolAxisInTool_ = toolZero_.transpose() * u;
    lateralInTool_ = toolZero_.transpose() * w;
}

// ---------------------------------------------------------------------------------------------------------
// Closed-form IK
// ---------------------------------------------------------------------------------------------------------

bool LabVolt5250Kinematics::fitLimits(std::size_t joint, double &value) const
{
    value = wrapPi(value);
    if (continuous_[joint])
        return true;
    const double lo = lower_[joint];
    const double hi = upper_[joint];
    if (value < lo - kLimitSlack)
    {
        if (value + kTwoPi > hi + kLimitSlack)
            return false;
        value += kTwoPi;
    }
    else if (value > hi + kLimitSlack)
    {
        if (value - kTwoPi < lo - kLimitSlack)
            return false;
        value -= kTwoPi;
    }
    value = std::clamp(value, lo, hi);
    return true;
}

std::size_t LabVolt5250Kinematics::solveArm(double azimuth, double radius, double z, double pitch, Solution *out,
                                            Diagnosis &diagnosis, unsigned branches) const
{
    const Parameters &p = p_;
    const double cosPitch = std::cos(pitch);
    const double sinPitch = std::sin(pitch);
    std::size_t count = 0;
    for (int back = 0; back < 2; ++back)
    {
        if (!(branches & (branchBit(back, true) | branchBit(back, false))))
            continue;
        // The back branch sees the target at -radius in its own plane, and the same world tool direction
        // as the elevation pi - pitch.
        const double theta = back ? azimuth + M_PI : azimuth;
        const double r = back ? -radius : radius;
        const double psi = back ? M_PI - pitch : pitch;
        const double cosPsi = back ? -cosPitch : cosPitch;
        const double rw = r - p.a1 - p.d5 * cosPsi;
        const double zw = z - p.d1 - p.d5 * sinPitch;
        const double distance2 = rw * rw + zw * zw;
        double c3 = (distance2 - p.a2 * p.a2 - p.a3 * p.a3) / (2.0 * p.a2 * p.a3);
        if (!(c3 <= 1.0 + kReachSlack && c3 >= -1.0 - kReachSlack))
        {
            if (!back)
            {
                diagnosis.wristDistance = std::sqrt(distance2);
                diagnosis.pitch = pitch;
            }
            continue;
        }
        diagnosis.reachable = true;
        c3 = std::clamp(c3, -1.0, 1.0);
        const double s3 = std::sqrt(std::max(0.0, 1.0 - c3 * c3));
        const double toWrist = std::atan2(zw, rw);
        const double q1 = p.sign[0] * (theta - p.baseZero);
        // Both bends share |elbow| = acos(c3) and the shoulder correction; only their signs differ.
        const double elbowAbs = std::atan2(s3, c3);
        const double shoulderAbs = std::atan2(p.a3 * s3, p.a2 + p.a3 * c3);
        for (int bend = 0; bend < 2; ++bend)
        {
            if (bend == 1 && s3 < 1e-12)
                break;  // straight or fully folded elbow: both bends are the same configuration
            // Relative forearm angle -acos first; elbow up = elbow above the shoulder-wrist line.
            const double elbowRel = bend == 0 ? -elbowAbs : elbowAbs;
            const bool elbowUp = (bend == 0) == (rw >= 0);
            if (!(branches & branchBit(back, elbowUp)))
                continue;
            const double upper = bend == 0 ? toWrist + shoulderAbs : toWrist - shoulderAbs;
            const double fore = upper + elbowRel;
            Solution s;
            s.q[0] = q1;
            s.q[1] = p.sign[1] * (upper - p.shoulderZero);
            s.q[2] = p.sign[2] * ((fore - upper) - (p.elbowZero - p.shoulderZero));
            s.q[3] = p.sign[3] * ((psi - fore) - (p.pitchZero - p.elbowZero));
            s.q[4] = 0.0;
            bool inLimits = true;
            for (std::size_t j = 0; j < 4 && inLimits; ++j)
            {
                const double raw = s.q[j];
                if (!fitLimits(j, s.q[j]))
                {
                    inLimits = false;
                    if (diagnosis.limit.joint < 0)
                        diagnosis.limit = {static_cast<int>(j), wrapPi(raw), pitch};
                }
            }
            if (!inLimits)
                continue;
            s.pitch = pitch;
            s.backReach = back != 0;
            s.elbowUp = elbowUp;
            out[count++] = s;
        }
    }
    return count;
}

void LabVolt5250Kinematics::fail(Result &result, const Diagnosis &d, const Eigen::Vector3d &position) const
{
    result.count = 0;
    if (d.limit.joint >= 0 || d.reachable)
    {
        result.failure = IkFailure::JointLimit;
        if (d.limit.joint >= 0)
        {
            const auto j = static_cast<std::size_t>(d.limit.joint);
            result.message = "joint '" + names_[j] + "' would be " +
                             fmt("%.1f deg, outside [%.1f, %.1f] deg (tool pitch %.1f deg)", deg(d.limit.value),
                                 deg(lower_[j]), deg(upper_[j]), deg(d.limit.pitch));
        }
        else
            result.message = "every branch is outside the joint limits";
        return;
    }
    result.failure = IkFailure::OutOfReach;
    result.message = fmt("tool point (%.4f, %.4f, %.4f) m is out of reach", position.x(), position.y(), position.z()) +
                     fmt(" at tool pitch %.1f deg: wrist centre %.4f m from the shoulder axis, the arm spans "
                         "%.4f..%.4f m",
                         deg(d.pitch), d.wristDistance, std::abs(p_.a2 - p_.a3), p_.a2 + p_.a3);
}

void LabVolt5250Kinematics::setRoll(Solution &solution, double frontRoll) const
{
    // A back-reach branch reaches the front branch's orientation with the wrist turned half a revolution:
    // undoing its base (front + pi) and elevation (pi - pitch) maps the horizontal lateral axis w to -w
    // while keeping the tool axis, i.e. a half turn about the tool axis.
    solution.q[4] = solution.backReach ? frontRoll + M_PI : frontRoll;
}

LabVolt5250Kinematics::Result LabVolt5250Kinematics::solve(const Target &target) const
{
    const Eigen::Vector3d &x = target.position;
    if (!x.allFinite() || !std::isfinite(target.pitch) || !std::isfinite(target.roll))
    {
        Result result;
        result.failure = IkFailure::OutOfReach;
        result.message = "target is not finite";
        return result;
    }
    const double radius = std::hypot(x.x(), x.y());
    return solveAt(radius > kOnAxis ? std::atan2(x.y(), x.x()) : p_.baseZero, target);
}

LabVolt5250Kinematics::Result LabVolt5250Kinematics::solveAt(double azimuth, const Target &target) const
{
    Result result;
    const Eigen::Vector3d &x = target.position;
    const double radius = std::hypot(x.x(), x.y());
    Diagnosis diagnosis;
    std::array<Solution, kMaxSolutions> arm;
    const std::size_t n = solveArm(azimuth, radius, x.z(), target.pitch, arm.data(), diagnosis);
    for (std::size_t i = 0; i < n; ++i)
    {
        Solution s = arm[i];
        setRoll(s, target.roll);
        if (!fitLimits(4, s.q[4]))
        {
            if (diagnosis.limit.joint < 0)
                diagnosis.limit = {4, wrapPi(s.q[4]), target.pitch};
            continue;
        }
        result.solutions[result.count++] = s;
    }
    if (result.count == 0)
        fail(result, diagnosis, x);
    return result;
}

LabVolt5250Kinematics::Result LabVolt5250Kinematics::solve(const Eigen::Isometry3d &pose,
                                                           double orientationTolerance) const
{
    const Eigen::Vector3d x = pose.translation();
    const Eigen::Matrix3d rotation = pose.linear();
    const Eigen::Vector3d approach = rotation * toolAxisInTool_;
    if (!x.allFinite() || !approach.allFinite())
    {
        Result result;
        result.failure = IkFailure::OutOfReach;
        result.message = "target pose is not finite";
        return result;
    }

    // The plane the arm must work in: through the base axis and the tool point; when the point is on the
    // base axis, through the approach vector instead.
    const double radius = std::hypot(x.x(), x.y());
    const double horizontal = std::hypot(approach.x(), approach.y());
    double azimuth = p_.baseZero;
    if (radius > kOnAxis)
        azimuth = std::atan2(x.y(), x.x());
    else if (horizontal > 1e-9)
        azimuth = std::atan2(approach.y(), approach.x());
    const Eigen::Vector3d towards(std::cos(azimuth), std::sin(azimuth), 0.0);
    const Eigen::Vector3d normal(-std::sin(azimuth), std::cos(azimuth), 0.0);
    const double outOfPlane = std::asin(std::clamp(approach.dot(normal), -1.0, 1.0));
    if (std::abs(outOfPlane) > orientationTolerance)
    {
        Result result;
        result.failure = IkFailure::OrientationUnreachable;
        result.message =
            fmt("the tool axis is %.3f deg out of the vertical plane through the base axis and the "
                "tool point; a 5-axis arm cannot reach that orientation",
                deg(outOfPlane));
        return result;
    }
    const double pitch = std::atan2(approach.z(), approach.dot(towards));

    // Roll of the front branch: undo base and elevation, then read the turn about the tool axis from
    // where the lateral axis went.
    const Eigen::Matrix3d front = (Eigen::AngleAxisd(azimuth - p_.baseZero, Eigen::Vector3d::UnitZ()) *
                                   Eigen::AngleAxisd(pitch - p_.pitchZero, lateral_))
                                      .toRotationMatrix();
    const Eigen::Vector3d turned = front.transpose() * (rotation * lateralInTool_);
    const double roll = std::atan2(toolAxis_.dot(lateral_.cross(turned)), lateral_.dot(turned));
    return solveAt(azimuth, Target{x, pitch, roll});
}

// Over 120 lines: labvolt5250.md's closed-form steps in order (azimuth, wrist centre, elbow, pitch) with each
// branch's refusal reason beside the step that refuses it.
LabVolt5250Kinematics::Result LabVolt5250Kinematics::solvePosition(const Eigen::Vector3d &x,
                                                                   const PositionOptions &options) const
{
    Result result;
    if (!x.allFinite())
    {
        result.failure = IkFailure::OutOfReach;
        result.message = "target is not finite";
        return result;
    }
    const double radius = std::hypot(x.x(), x.y());
    const double azimuth = radius > kOnAxis ? std::atan2(x.y(), x.x()) : p_.baseZero;
    const double *seed = options.seed;
    const double roll = seed ? seed[4] : options.roll;
    double reference = options.preferredPitch;
    if (seed)
    {
        Joints s;
        std::copy(seed, seed + kJoints, s.begin());
        reference = target(s).pitch;
    }

    auto cost = [&](const Solution &s)
    {
        if (!seed)
        {
            const double d = wrapPi(s.pitch - options.preferredPitch);
            return d * d;
        }
        double sum = 0.0;
        for (std::size_t j = 0; j < 4; ++j)
            sum += (s.q[j] - seed[j]) * (s.q[j] - seed[j]);
        return sum;
    };
    // Branch index; also the tie-break order: front before back, elbow up before elbow down.
    auto branchOf = [](const Solution &s) -> std::size_t
    {
        return (s.backReach ? 2u : 0u) + (s.elbowUp ? 0u : 1u);
    };

    struct Best
    {
        bool found = false;
        double cost = std::numeric_limits<double>::infinity();
        Solution solution;
    };
    std::array<Best, kMaxSolutions> best;
    Diagnosis diagnosis;
    std::array<Solution, kMaxSolutions> arm;
    // Solves every branch at one pitch and keeps, per branch, the cheapest solution.
    auto evaluate = [&](double pitch)
    {
        const std::size_t n = solveArm(azimuth, radius, x.z(), pitch, arm.data(), diagnosis);
        for (std::size_t i = 0; i < n; ++i)
        {
            const std::size_t b = branchOf(arm[i]);
            const double c = cost(arm[i]);
            if (c < best[b].cost)
                best[b] = {true, c, arm[i]};
        }
    };
    // Cost of branch b at one pitch (infinite when infeasible), keeping the branch's best.
    auto costAt = [&](double pitch, std::size_t b)
    {
        const std::size_t n = solveArm(azimuth, radius, x.z(), pitch, arm.data(), diagnosis, 1u << b);
        for (std::size_t i = 0; i < n; ++i)
        {
            if (branchOf(arm[i]) != b)
                continue;
            const double c = cost(arm[i]);
            if (c < best[b].cost)
                best[b] = {true, c, arm[i]};
            return c;
        }
        return std::numeric_limits<double>::infinity();
    };
    const int samples = std::max(options.samples, 8);
    // Per branch, from its best pitch so far: first Newton steps on a parabola through three samples (the
    // cost is smooth within a branch, so a few solves reach the minimum), then a pattern search, which also
    // walks up to the edge of a feasible pitch range when the minimum lies beyond it.
    auto refine = [&](std::size_t b, double step)
    {
        if (!best[b].found || best[b].cost == 0.0)
            return;
        double h = std::min(step, 1e-3);
        for (int k = 0; k < 6; ++k)
        {
            const double p0 = best[b].solution.pitch;
            const double c0 = best[b].cost;
            const double cp = costAt(p0 + h, b);
            const double cm = costAt(p0 - h, b);
            const double curvature = cp - 2.0 * c0 + cm;
            if (!std::isfinite(curvature) || curvature <= 0.0)
                break;
            const double delta = std::clamp(0.5 * h * (cm - cp) / curvature, -kNewtonPitchStep, kNewtonPitchStep);
            if (!std::isfinite(costAt(p0 + delta, b)))
                break;
            if (std::abs(delta) < options.pitchTolerance)
                return;
            h = std::clamp(0.1 * std::abs(delta), options.pitchTolerance, 1e-3);
        }
        for (int iteration = 0; iteration < 200 && step > options.pitchTolerance; ++iteration)
        {
            const double from = best[b].solution.pitch;
            const double before = best[b].cost;
            costAt(from + step, b);
            if (best[b].cost < before)
                continue;
            costAt(from - step, b);
            if (best[b].cost < before)
                continue;
            step *= 0.5;
        }
    };
    auto cheapest = [&]()
    {
        std::size_t pick = kMaxSolutions;
        for (std::size_t b = 0; b < kMaxSolutions; ++b)
            if (best[b].found && (pick == kMaxSolutions || best[b].cost < best[pick].cost))
                pick = b;
        return pick;
    };

    evaluate(reference);
    std::size_t first = cheapest();
    if (!options.allBranches && seed && first == kMaxSolutions)
    {
        // The seed's pitch just misses (a limit or the reach edge moved with the target): probe nearby
        // pitches before the full sweep.
        for (double offset : {0.02, -0.02, 0.05, -0.05, 0.1, -0.1, 0.2, -0.2})
        {
            evaluate(reference + offset);
            if ((first = cheapest()) != kMaxSolutions)
                break;
        }
    }
    bool local = !options.allBranches && first != kMaxSolutions;
    if (local && seed)
    {
        // Keep the local answer only when it stays close to the seed; otherwise the seed's own branch is
        // closed at this pitch (a limit) and another pitch may still reach it: search everything. Along a
        // path the optimum is near the seed's pitch, so the search starts with small steps.
        refine(first, kLocalPitchStep);
        local = best[first].cost <= kLocalSearchRadius * kLocalSearchRadius;
    }
    if (!local)
    {
        // Coarse sweep over every pitch, then each branch refined.
        for (int k = 0; k < samples; ++k)
            evaluate(-M_PI + kTwoPi * k / samples);
        if (options.allBranches)
            for (std::size_t b = 0; b < kMaxSolutions; ++b)
                refine(b, kTwoPi / samples);
        else if ((first = cheapest()) != kMaxSolutions)
            refine(first, kTwoPi / samples);
    }

    std::array<std::size_t, kMaxSolutions> order{0, 1, 2, 3};
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return best[a].cost < best[b].cost; });
    for (std::size_t b : order)
    {
        if (!best[b].found || (!options.allBranches && result.count == 1))
            continue;
        Solution s = best[b].solution;
        s.q[4] = roll;
        if (!fitLimits(4, s.q[4]))
            s.q[4] = std::clamp(wrapPi(roll), lower_[4], upper_[4]);
        s.pitch = wrapPi(s.pitch);
        result.solutions[result.count++] = s;
    }
    if (result.count == 0)
    {
        fail(result, diagnosis, x);
        if (result.failure == IkFailure::OutOfReach)
            result.message =
                fmt("tool point (%.4f, %.4f, %.4f) m is out of reach at every tool pitch", x.x(), x.y(), x.z());
        else
            result.message = "no tool pitch puts every joint within its limits; e.g. " + result.message;
    }
    return result;
}

LabVolt5250Kinematics::Result LabVolt5250Kinematics::solvePosition(const Eigen::Vector3d &x) const
{
    return solvePosition(x, PositionOptions{});
}

int LabVolt5250Kinematics::nearest(const Result &result, const double *seed)
{
    int best = -1;
    double bestDistance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < result.count; ++i)
    {
        double d = 0.0;
        for (std::size_t j = 0; j < kJoints; ++j)
            d += (result.solutions[i].q[j] - seed[j]) * (result.solutions[i].q[j] - seed[j]);
        if (d < bestDistance)
        {
            bestDistance = d;
            best = static_cast<int>(i);
        }
    }
    return best;
}

int LabVolt5250Kinematics::nearest(const Result &result, const Joints &seed)
{
    return nearest(result, seed.data());
}

// ---------------------------------------------------------------------------------------------------------
// Closed-form FK (the same model as the URDF's, in this class's terms)
// ---------------------------------------------------------------------------------------------------------

LabVolt5250Kinematics::Target LabVolt5250Kinematics::target(const Joints &q) const
{
    const Parameters &p = p_;
    const double theta = p.baseZero + p.sign[0] * q[0];
    const double upper = p.shoulderZero + p.sign[1] * q[1];
    const double fore = upper + (p.elbowZero - p.shoulderZero) + p.sign[2] * q[2];
    const double psi = fore + (p.pitchZero - p.elbowZero) + p.sign[3] * q[3];
    const double r = p.a1 + p.a2 * std::cos(upper) + p.a3 * std::cos(fore) + p.d5 * std::cos(psi);
    const double z = p.d1 + p.a2 * std::sin(upper) + p.a3 * std::sin(fore) + p.d5 * std::sin(psi);
    Target t;
    t.position = Eigen::Vector3d(r * std::cos(theta), r * std::sin(theta), z);
    // Seen from the target's side of the base axis: a tool point behind the base is a back reach.
    if (r >= 0.0)
    {
        t.pitch = wrapPi(psi);
        t.roll = wrapPi(q[4]);
    }
    else
    {
        t.pitch = wrapPi(M_PI - psi);
        t.roll = wrapPi(q[4] - M_PI);
    }
    return t;
}

Eigen::Isometry3d LabVolt5250Kinematics::toolPose(const Joints &q) const
{
    const Parameters &p = p_;
    const double elevation = p.sign[1] * q[1] + p.sign[2] * q[2] + p.sign[3] * q[3];
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = (Eigen::AngleAxisd(p.sign[0] * q[0], Eigen::Vector3d::UnitZ()) *
                     Eigen::AngleAxisd(elevation, lateral_) * Eigen::AngleAxisd(q[4], toolAxis_))
                        .toRotationMatrix() *
                    toolZero_;
    const Target t = target(q);
    pose.translation() = t.position;
    return pose;
}

LabVolt5250Kinematics::Joints LabVolt5250Kinematics::fromModel(const double *q) const
{
    Joints out;
    for (std::size_t j = 0; j < kJoints; ++j)
        out[j] = q[jointIndex_[j]];
    return out;
}

void LabVolt5250Kinematics::toModel(const Joints &joints, double *q) const
{
    for (std::size_t j = 0; j < kJoints; ++j)
        q[jointIndex_[j]] = joints[j];
}

// ---------------------------------------------------------------------------------------------------------
// NumericalIk
// ---------------------------------------------------------------------------------------------------------

NumericalIk::NumericalIk(std::shared_ptr<const RobotModel> model, NumericalIkSettings settings)
  : model_(std::move(model)), settings_(settings)
{
    if (!model_)
        throw Error("NumericalIk: no robot model");
}

namespace
{

/// Geometric Jacobian of the tool point into @p j (6 x dof), using @p poses as scratch (links().size()).
void toolJacobian(const RobotModel &m, const double *q, Eigen::Isometry3d *poses, Eigen::Ref<Eigen::MatrixXd> j)
{
    m.linkPoses(q, poses);
    j.setZero();
    const Eigen::Vector3d tool = poses[m.toolLink()].translation();
    for (int l : m.toolChain())
    {
        const Link &link = m.links()[static_cast<std::size_t>(l)];
        if (link.joint < 0)
            continue;
        // The joint's frame is its child link's frame; the joint's motion leaves the axis fixed in it.
        const Eigen::Isometry3d &frame = poses[l];
        const Eigen::Vector3d axis = frame.linear() * link.axis;
        if (link.prismatic)
            j.block<3, 1>(0, link.joint) = axis;
        else
        {
            j.block<3, 1>(0, link.joint) = axis.cross(tool - frame.translation());
            j.block<3, 1>(3, link.joint) = axis;
        }
    }
}

}  // namespace

Eigen::Matrix<double, 6, Eigen::Dynamic> NumericalIk::jacobian(const Eigen::VectorXd &q) const
{
    const RobotModel &m = *model_;
    if (static_cast<std::size_t>(q.size()) != m.dof())
        throw Error("NumericalIk::jacobian: expected " + std::to_string(m.dof()) + " joint values, got " +
                    std::to_string(q.size()));
    std::vector<Eigen::Isometry3d> poses(m.links().size());
    Eigen::MatrixXd j(6, q.size());
    toolJacobian(m, q.data(), poses.data(), j);
    return j;
}

NumericalIkResult NumericalIk::solvePosition(const Eigen::Vector3d &target, const Eigen::VectorXd &start) const
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = target;
    return solve(pose, false, start);
}

NumericalIkResult NumericalIk::solvePose(const Eigen::Isometry3d &target, const Eigen::VectorXd &start) const
{
    return solve(target, true, start);
}

// Over 120 lines: one restart loop whose damped-least-squares iterations, limit clamps and collision rejection
// share the iterate and the best-so-far report.
NumericalIkResult NumericalIk::solve(const Eigen::Isometry3d &target, bool withOrientation,
                                     const Eigen::VectorXd &start) const
{
    const RobotModel &m = *model_;
    const auto n = static_cast<Eigen::Index>(m.dof());
    if (start.size() != n)
        throw Error("NumericalIk: expected " + std::to_string(n) + " start values, got " +
                    std::to_string(start.size()));
    if (!target.matrix().allFinite())
    {
        NumericalIkResult r;
        r.q = start;
        r.positionError = std::numeric_limits<double>::infinity();
        return r;
    }
    const auto &joints = m.joints();
    auto clampToLimits = [&](Eigen::VectorXd &q)
    {
        for (Eigen::Index i = 0; i < n; ++i)
        {
            const JointInfo &j = joints[static_cast<std::size_t>(i)];
            q[i] = j.continuous ? std::remainder(q[i], kTwoPi) : std::clamp(q[i], j.lower, j.upper);
        }
    };

    // Task error: position, and rotation as a world-frame rotation vector scaled to metres.
    const Eigen::Index rows = withOrientation ? 6 : 3;
    std::vector<Eigen::Isometry3d> poses(m.links().size());
    Eigen::MatrixXd full(6, n);
    const double weight = settings_.orientationWeight;
    auto taskError = [&](const Eigen::VectorXd &q, Eigen::VectorXd &e, double &posErr, double &rotErr)
    {
        const Eigen::Isometry3d tool = m.toolPose(q.data());
        e.head<3>() = target.translation() - tool.translation();
        posErr = e.head<3>().norm();
        rotErr = 0.0;
        if (withOrientation)
        {
            const Eigen::AngleAxisd aa(target.linear() * tool.linear().transpose());
            e.tail<3>() = weight * aa.angle() * aa.axis();
            rotErr = std::abs(aa.angle());
        }
        return e.squaredNorm();
    };
    auto converged = [&](double posErr, double rotErr)
    {
        return posErr <= settings_.positionTolerance && (!withOrientation || rotErr <= settings_.orientationTolerance);
    };

    NumericalIkResult best;
    best.q = start;
    clampToLimits(best.q);
    double bestCost = std::numeric_limits<double>::infinity();
    std::mt19937 rng(settings_.randomSeed);

    Eigen::VectorXd q(n), trial(n), e(rows), eTrial(rows), dq(n);
    Eigen::MatrixXd jac(rows, n);
    const bool jointSpace = n <= rows;  // solve the smaller normal equations
    Eigen::MatrixXd normal(jointSpace ? n : rows, jointSpace ? n : rows);
    Eigen::LDLT<Eigen::MatrixXd> ldlt(jointSpace ? n : rows);

    for (int attempt = 0; attempt <= std::max(0, settings_.restarts); ++attempt)
    {
        ++best.attempts;
        if (attempt == 0)
            q = start;
        else
            for (Eigen::Index i = 0; i < n; ++i)
            {
                const JointInfo &j = joints[static_cast<std::size_t>(i)];
                std::uniform_real_distribution<double> u(j.continuous ? -M_PI : j.lower, j.continuous ? M_PI : j.upper);
                q[i] = u(rng);
            }
        clampToLimits(q);
        double posErr = 0.0, rotErr = 0.0;
        double cost = taskError(q, e, posErr, rotErr);
        double lambda = settings_.initialDamping;
        double checkpointCost = cost;
        for (int it = 0; it < settings_.maxIterations && !converged(posErr, rotErr); ++it)
        {
            // A local minimum (often a branch the limits close off) shows as a stall: restart instead.
            if (it > 0 && it % 25 == 0)
            {
                if (cost > 0.5 * checkpointCost)
                    break;
                checkpointCost = cost;
            }
            ++best.iterations;
            toolJacobian(m, q.data(), poses.data(), full);
            jac = full.topRows(rows);
            if (withOrientation)
                jac.bottomRows(3) *= weight;
            // Damped least squares: dq = Jᵀ(JJᵀ + λ²I)⁻¹e = (JᵀJ + λ²I)⁻¹Jᵀe. A joint resting on a limit
            // and pushed further out is taken out of the step (its column zeroed) and the step recomputed,
            // so the others slide along the limit instead of the clamp stalling the whole step.
            for (int pass = 0; pass <= n; ++pass)
            {
                if (jointSpace)
                {
                    normal.noalias() = jac.transpose() * jac;
                    normal.diagonal().array() += lambda * lambda;
                    ldlt.compute(normal);
                    dq = ldlt.solve(jac.transpose() * e);
                }
                else
                {
                    normal.noalias() = jac * jac.transpose();
                    normal.diagonal().array() += lambda * lambda;
                    ldlt.compute(normal);
                    dq.noalias() = jac.transpose() * ldlt.solve(e);
                }
                bool blocked = false;
                for (Eigen::Index i = 0; i < n; ++i)
                {
                    const JointInfo &j = joints[static_cast<std::size_t>(i)];
                    if (j.continuous || jac.col(i).isZero(0.0))
                        continue;
                    if ((q[i] <= j.lower + 1e-12 && dq[i] < 0.0) || (q[i] >= j.upper - 1e-12 && dq[i] > 0.0))
                    {
                        jac.col(i).setZero();
                        blocked = true;
                    }
                }
                if (!blocked)
                    break;
            }
            const double largest = dq.cwiseAbs().maxCoeff();
            if (largest > settings_.maxStep)
                dq *= settings_.maxStep / largest;
            trial = q + dq;
            clampToLimits(trial);
            double trialPos = 0.0, trialRot = 0.0;
            const double trialCost = taskError(trial, eTrial, trialPos, trialRot);
            if (trialCost < cost)
            {
                q = trial;
                e = eTrial;
                cost = trialCost;
                posErr = trialPos;
                rotErr = trialRot;
                lambda = std::max(lambda * 0.5, 1e-6);
            }
            else
            {
                lambda *= 4.0;
                if (lambda > 1e3)
                    break;  // stuck (a limit or a local minimum): restart
            }
        }
        if (cost < bestCost)
        {
            bestCost = cost;
            best.q = q;
            best.positionError = posErr;
            best.orientationError = rotErr;
        }
        if (converged(posErr, rotErr))
        {
            best.converged = true;
            best.q = q;
            best.positionError = posErr;
            best.orientationError = rotErr;
            return best;
        }
    }
    return best;
}

}  // namespace pathlab::core
