// The scene schema: which fields a scene file has, what each may hold, and the messages for what it may not
// (docs/scene-format.md). One function per section of the file, in the file's order; the located-YAML
// machinery they use is YamlFieldReader.h.

#include <cmath>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "../TextHelpers.h"
#include "SceneQuantity.h"
#include "SceneFile.h"
#include "YamlDocument.h"
#include "YamlFieldReader.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/Units.h"

namespace pathlab::core
{

using namespace detail;

namespace
{

constexpr std::size_t kMaxObstacles = 100000;
constexpr std::size_t kMaxJoints = 64;
constexpr std::size_t kMaxControlPoints = 10000;
constexpr double kMaxTimeLimit = 1.0e6;  // s

SceneUnits readUnits(const Context &ctx, const Field &f)
{
    SceneUnits units;
    const MapView map(ctx, f, {"length", "angle"});
    if (auto length = map.get("length"))
    {
        const std::string s = readString(ctx, *length);
        if (const std::optional<LengthUnit> unit = parseLengthUnit(s))
            units.length = *unit;
        else
            ctx.fail(*length, "unknown length unit " + quote(s) + " (expected mm, cm or m)");
    }
    if (auto angle = map.get("angle"))
    {
        const std::string s = readString(ctx, *angle);
        if (const std::optional<AngleUnit> unit = parseAngleUnit(s))
            units.angle = *unit;
        else
            ctx.fail(*angle, "unknown angle unit " + quote(s) + " (expected deg or rad)");
    }
    return units;
}

std::filesystem::path resolveUrdf(const std::string &urdf, const std::filesystem::path &baseDir)
{
    std::filesystem::path p(urdf);
    if (p.is_relative())
    {
        std::filesystem::path base = baseDir;
        if (base.empty() || base.is_relative())
        {
            std::error_code ec;
            const std::filesystem::path cwd = std::filesystem::current_path(ec);
            base = ec ? base : cwd / base;
        }
        p = base / p;
    }
    return p.lexically_normal();
}

SceneRobot readRobot(Context &ctx, const Field &f, const std::filesystem::path &baseDir)
{
    SceneRobot robot;
    robot.mark = markOf(f);
    const MapView map(ctx, f, {"urdf", "tool_link", "point", "radius"});
    const Field *urdf = map.find("urdf");
    const Field *point = map.find("point");
    if (urdf != nullptr && point != nullptr)
        ctx.fail(f, "give either urdf or point, not both");
    if (urdf == nullptr && point == nullptr)
        ctx.fail(f, "expected urdf (an arm) or point (a point robot)");
    if (urdf != nullptr)
    {
        if (const Field *radius = map.find("radius"))
            ctx.fail(*radius, "only point robots have a radius");
        UrdfRobot r;
        r.urdf = readName(ctx, *urdf);
        r.urdfPath = resolveUrdf(r.urdf, baseDir);
        if (auto tool = map.get("tool_link"))
            r.toolLink = readName(ctx, *tool);
        robot.model = r;
        return robot;
    }
    if (const Field *tool = map.find("tool_link"))
        ctx.fail(*tool, "only URDF robots have a tool link");
    PointRobot r;
    r.dimension = static_cast<int>(readInteger(ctx, *point, 2, 3));
    ctx.point = true;
    ctx.pointDimension = r.dimension;
    if (auto radius = map.get("radius"))
        r.radius = readScalarNumber(ctx, *radius, Quantity::Length, Sign::NonNegative);
    robot.model = r;
    return robot;
}

WorkspaceBounds readBounds(const Context &ctx, const Field &f)
{
    WorkspaceBounds bounds;
    bounds.mark = markOf(f);
    const MapView map(ctx, f, {"min", "max"});
    const Field minField = map.require("min");
    const Field maxField = map.require("max");
    bounds.min = readPoint(ctx, minField);
    bounds.max = readPoint(ctx, maxField);
    const int dims = ctx.planar() ? 2 : 3;
    for (int i = 0; i < dims; ++i)
        if (!(bounds.min[i] < bounds.max[i]))
        {
            const std::string axis(1, "xyz"[i]);
            ctx.fail(maxField, "max " + axis + " must be greater than min " + axis + " (got min " +
                                   minField.node[i].Scalar() + ", max " + maxField.node[i].Scalar() + ")");
        }
    return bounds;
}

const std::vector<std::string> kShapeKeys = {"box", "sphere", "cylinder", "wall"};

ObstacleGeometry readGeometry(const Context &ctx, const std::string &kind, const Field &f)
{
    if (kind == "box")
    {
        const MapView map(ctx, f, {"size"});
        const std::vector<double> v = readNumbers(ctx, map.require("size"), Quantity::Length, {3}, Sign::Positive);
        return BoxShape{{v[0], v[1], v[2]}};
    }
    if (kind == "sphere")
    {
        const MapView map(ctx, f, {"radius"});
        return SphereShape{readScalarNumber(ctx, map.require("radius"), Quantity::Length, Sign::Positive)};
    }
    if (kind == "cylinder")
    {
        const MapView map(ctx, f, {"radius", "length"});
        CylinderShape c;
        c.radius = readScalarNumber(ctx, map.require("radius"), Quantity::Length, Sign::Positive);
        c.length = readScalarNumber(ctx, map.require("length"), Quantity::Length, Sign::Positive);
        return c;
    }
    const MapView map(ctx, f, {"from", "to", "thickness", "height"});
    WallShape w;
    const Field fromField = map.require("from");
    const std::vector<double> from = readNumbers(ctx, fromField, Quantity::Length, {2}, Sign::Any, "x, y");
    const std::vector<double> to = readNumbers(ctx, map.require("to"), Quantity::Length, {2}, Sign::Any, "x, y");
    w.from = {from[0], from[1]};
    w.to = {to[0], to[1]};
    if (w.from == w.to)
        ctx.fail(fromField, "from and to are the same point; a wall needs a length");
    w.thickness = readScalarNumber(ctx, map.require("thickness"), Quantity::Length, Sign::Positive);
    if (auto height = map.get("height"))
        w.height = readScalarNumber(ctx, *height, Quantity::Length, Sign::Positive);
    return w;
}

SceneObstacle readObstacle(const Context &ctx, const Field &f, std::size_t index)
{
    SceneObstacle o;
    o.mark = markOf(f);
    const MapView map(ctx, f, {"name", "box", "sphere", "cylinder", "wall", "position", "rpy", "color"}, kShapeKeys);
    if (auto name = map.get("name"))
        o.name = readName(ctx, *name);
    else
        o.name = "obstacle" + std::to_string(index + 1);

    std::optional<Field> shape;
    std::string kind;
    for (const std::string &k : kShapeKeys)
        if (auto s = map.get(k))
        {
            if (shape)
                ctx.fail(*s, "an obstacle has one shape; it already has " + kind);
            shape = s;
            kind = k;
        }
    if (!shape)
        ctx.fail(f, "expected one shape: " + joinChoices(kShapeKeys));
    o.geometry = readGeometry(ctx, kind, *shape);

    if (auto position = map.get("position"))
        o.position = readPoint(ctx, *position, true);
    else if (kind != "wall")
        ctx.fail(f, "missing required key 'position'");
    if (auto rpy = map.get("rpy"))
    {
        const std::vector<double> v = readNumbers(ctx, *rpy, Quantity::Angle, {3}, Sign::Any, "roll, pitch, yaw");
        o.rpy = {v[0], v[1], v[2]};
    }
    if (auto color = map.get("color"))
    {
        const std::vector<double> v =
            readNumbers(ctx, *color, Quantity::Plain, {3, 4}, Sign::NonNegative, "r, g, b[, a] in 0..1");
        for (std::size_t i = 0; i < v.size(); ++i)
            if (v[i] > 1.0)
                ctx.fail(color->node[i].Mark(), color->path,
                         "colour components are between 0 and 1, got " + color->node[i].Scalar());
        o.color = Eigen::Vector4d(v[0], v[1], v[2], v.size() > 3 ? v[3] : 1.0);
    }
    return o;
}

std::vector<SceneObstacle> readObstacles(const Context &ctx, const Field &f)
{
    std::vector<SceneObstacle> out;
    if (f.node.IsNull())
        return out;  // `obstacles:` with nothing after it
    if (!f.node.IsSequence())
        ctx.fail(f, "expected a list of obstacles, got " + describe(f.node));
    if (f.node.size() > kMaxObstacles)
        ctx.fail(f, "too many obstacles (" + std::to_string(f.node.size()) + ", limit " +
                        std::to_string(kMaxObstacles) + ")");
    std::map<std::string, int> firstLine;
    for (std::size_t i = 0; i < f.node.size(); ++i)
    {
        const YAML::Node n = f.node[i];
        const Field ef{n, n.IsNull() ? f.mark : n.Mark(), f.path + "[" + std::to_string(i) + "]"};
        SceneObstacle o = readObstacle(ctx, ef, i);
        const auto [it, inserted] = firstLine.emplace(o.name, o.mark.line);
        if (!inserted)
        {
            const YAML::Node nameNode = n.IsMap() ? n["name"] : YAML::Node();
            const YAML::Mark mark = nameNode.IsDefined() ? nameNode.Mark() : ef.mark;
            ctx.fail(mark, ef.path + ".name",
                     "duplicate obstacle name " + quote(o.name) + " (first at line " + std::to_string(it->second) +
                         ")");
        }
        out.push_back(std::move(o));
    }
    return out;
}

/// `orientation: {rpy: [r, p, y]}` or `{quaternion: [x, y, z, w]}`.
ToolOrientation readOrientation(const Context &ctx, const Field &f)
{
    const MapView map(ctx, f, {"rpy", "quaternion"});
    const Field *rpy = map.find("rpy");
    const Field *quaternion = map.find("quaternion");
    if ((rpy == nullptr) == (quaternion == nullptr))
        ctx.fail(f, "expected {rpy: [roll, pitch, yaw]} or {quaternion: [x, y, z, w]}, exactly one of them");
    ToolOrientation o;
    if (rpy != nullptr)
    {
        const std::vector<double> v = readNumbers(ctx, *rpy, Quantity::Angle, {3}, Sign::Any, "roll, pitch, yaw");
        o.rpy = Eigen::Vector3d(v[0], v[1], v[2]);
        return o;
    }
    const std::vector<double> v = readNumbers(ctx, *quaternion, Quantity::Plain, {4}, Sign::Any, "x, y, z, w");
    const Eigen::Vector4d q(v[0], v[1], v[2], v[3]);
    // Quaternions typed with a few digits are off unit norm by rounding; anything further is a mistake.
    if (!(std::abs(q.norm() - 1.0) <= 1e-3))
        ctx.fail(*quaternion, "expected a unit quaternion [x, y, z, w], its norm is " + std::to_string(q.norm()));
    o.quaternion = q;  // as written, so that saving writes it back; rotation() normalizes
    return o;
}

/// `tool: {position: [...], pitch, roll, orientation, position_tolerance, orientation_tolerance}`.
ToolTarget readToolTarget(const Context &ctx, const Field &f)
{
    const MapView toolMap(ctx, f,
                          {"position", "pitch", "roll", "orientation", "position_tolerance", "orientation_tolerance"});
    ToolTarget t;
    t.position = readPoint(ctx, toolMap.require("position"));
    if (auto pitch = toolMap.get("pitch"))
        t.pitch = readScalarNumber(ctx, *pitch, Quantity::Angle, Sign::Any);
    if (auto roll = toolMap.get("roll"))
        t.roll = readScalarNumber(ctx, *roll, Quantity::Angle, Sign::Any);
    if (auto orientation = toolMap.get("orientation"))
    {
        if (t.pitch || t.roll)
            ctx.fail(*orientation, "give an orientation or the 5250's pitch and roll, not both");
        t.orientation = readOrientation(ctx, *orientation);
    }
    if (auto tolerance = toolMap.get("position_tolerance"))
        t.positionTolerance = readScalarNumber(ctx, *tolerance, Quantity::Length, Sign::Positive);
    if (auto tolerance = toolMap.get("orientation_tolerance"))
        t.orientationTolerance = readScalarNumber(ctx, *tolerance, Quantity::Angle, Sign::Positive);
    return t;
}

SceneTarget readTarget(const Context &ctx, const Field &f)
{
    SceneTarget target;
    target.mark = markOf(f);
    const MapView map(ctx, f, {"joints", "tool", "position"});
    const Field *joints = map.find("joints");
    const Field *tool = map.find("tool");
    const Field *position = map.find("position");
    if (ctx.point)
    {
        if (joints != nullptr || tool != nullptr)
            ctx.fail(joints != nullptr ? *joints : *tool, "a point robot's start and goal are {position: [...]}");
        if (position == nullptr)
            ctx.fail(f, "missing required key 'position'");
        target.value = PointTarget{readPoint(ctx, *position)};
        return target;
    }
    if (position != nullptr)
        ctx.fail(*position,
                 "an arm's target is {joints: [...]} or {tool: {position: [...]}}; position alone is for point robots");
    if (joints != nullptr && tool != nullptr)
        ctx.fail(f, "give either joints or tool, not both");
    if (joints == nullptr && tool == nullptr)
        ctx.fail(f, "expected joints or tool");
    if (joints != nullptr)
    {
        if (!joints->node.IsSequence() || joints->node.size() == 0 || joints->node.size() > kMaxJoints)
            ctx.fail(*joints, "expected a list of 1 to " + std::to_string(kMaxJoints) + " joint values, got " +
                                  describe(joints->node));
        JointTarget j;
        for (std::size_t i = 0; i < joints->node.size(); ++i)
        {
            const YAML::Node n = joints->node[i];
            j.joints.push_back(
                readNumber(ctx, Field{n, n.Mark(), joints->path + "[" + std::to_string(i) + "]"}, Quantity::Angle));
        }
        target.value = j;
        return target;
    }
    target.value = readToolTarget(ctx, *tool);
    return target;
}

BezierSpec readBezier(const Context &ctx, const Field &f)
{
    BezierSpec b;
    b.mark = markOf(f);
    const MapView map(ctx, f, {"control_points"});
    const Field points = map.require("control_points");
    if (!points.node.IsSequence() || points.node.size() < 2 || points.node.size() > kMaxControlPoints)
        ctx.fail(points, "expected a list of 2 to " + std::to_string(kMaxControlPoints) + " points, got " +
                             describe(points.node));
    for (std::size_t i = 0; i < points.node.size(); ++i)
    {
        const YAML::Node n = points.node[i];
        b.controlPoints.push_back(
            readPoint(ctx, Field{n, n.IsNull() ? points.mark : n.Mark(), points.path + "[" + std::to_string(i) + "]"}));
    }
    return b;
}

ScenePlanning readPlanning(const Context &ctx, const Field &f)
{
    ScenePlanning p;
    p.mark = markOf(f);
    const MapView map(ctx, f, {"motion_resolution", "padding", "time_limit", "planner", "seed"});
    if (auto r = map.get("motion_resolution"))
    {
        const double v = readScalarNumber(ctx, *r, Quantity::Plain, Sign::Positive);
        if (v > 1.0)
            ctx.fail(*r, "is a fraction of the state space's extent, in (0, 1]; got " + r->node.Scalar());
        p.motionResolution = v;
    }
    if (auto pad = map.get("padding"))
        p.padding = readScalarNumber(ctx, *pad, Quantity::Length, Sign::NonNegative);
    if (auto t = map.get("time_limit"))
    {
        const double v = readScalarNumber(ctx, *t, Quantity::Plain, Sign::Positive);
        if (v > kMaxTimeLimit)
            ctx.fail(*t, "time limit " + t->node.Scalar() + " s is too large");
        p.timeLimit = v;
    }
    if (auto planner = map.get("planner"))
        p.planner = readName(ctx, *planner);
    if (auto seed = map.get("seed"))
        p.seed = static_cast<unsigned int>(readInteger(ctx, *seed, 0, std::numeric_limits<unsigned int>::max()));
    return p;
}

}  // namespace

Scene parseScene(const std::string &yamlText, const std::string &sourceName, const std::filesystem::path &baseDir)
{
    if (yamlText.size() > kMaxSceneFileBytes)
        throw Error(formatLocation(sourceName, 0, 0, "",
                                   "scene file is too large (over " +
                                       std::to_string(kMaxSceneFileBytes / (1024 * 1024)) + " MiB); refused"));
    const YAML::Node root = loadYamlDocument(yamlText, sourceName);
    if (root.IsNull())
        throw Error(formatLocation(sourceName, 0, 0, "", "empty scene file"));

    Context ctx;
    ctx.source = sourceName;
    const Field rootField{root, root.Mark(), ""};
    if (!root.IsMap())
        ctx.fail(rootField, "a scene file is a mapping (name:, robot:, obstacles: ...), got " + describe(root));
    const MapView map(
        ctx, rootField,
        {"name", "description", "units", "robot", "bounds", "obstacles", "start", "goal", "bezier", "planning"});

    Scene scene;
    scene.sourceName = sourceName;
    scene.baseDir = baseDir;
    try
    {
        if (auto units = map.get("units"))
            scene.units = readUnits(ctx, *units);
        ctx.units = scene.units;
        scene.name = map.has("name") ? readName(ctx, *map.find("name")) : defaultSceneName(sourceName);
        if (auto d = map.get("description"))
            scene.description = d->node.IsNull() ? std::string() : readString(ctx, *d);
        const Field robotField = map.require("robot");
        scene.robot = readRobot(ctx, robotField, baseDir);
        if (auto bounds = map.get("bounds"))
            scene.bounds = readBounds(ctx, *bounds);
        else if (ctx.point)
            ctx.fail(robotField.mark, "bounds", "required for point robots (bounds: {min: [...], max: [...]})");
        if (auto obstacles = map.get("obstacles"))
            scene.obstacles = readObstacles(ctx, *obstacles);
        if (auto start = map.get("start"))
            scene.start = readTarget(ctx, *start);
        if (auto goal = map.get("goal"))
            scene.goal = readTarget(ctx, *goal);
        if (auto bezier = map.get("bezier"))
            scene.bezier = readBezier(ctx, *bezier);
        if (auto planning = map.get("planning"))
            scene.planning = readPlanning(ctx, *planning);
    }
    catch (const YAML::Exception &e)
    {
        // Should not happen (every access is checked), but never let a yaml-cpp exception escape.
        throw Error(formatLocation(sourceName, lineOf(e.mark), columnOf(e.mark), "", e.msg));
    }
    return scene;
}

Scene loadScene(const std::filesystem::path &file)
{
    const std::string text = readTextFile(file, "scene file");
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::absolute(file, ec).parent_path();
    if (ec)
        dir = file.parent_path();
    return parseScene(text, file.string(), dir.lexically_normal());
}

}  // namespace pathlab::core
