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
constexpr double kMinMotionResolution = 1.0e-6;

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

/// A file the scene names (`package://`, `file://`, absolute, or relative to the scene file), resolved.
std::filesystem::path resolveFile(const Context &ctx, const Field &f, const std::string &written)
{
    std::filesystem::path base = ctx.baseDir;
    if (base.empty() || base.is_relative())
    {
        std::error_code ec;
        const std::filesystem::path cwd = std::filesystem::current_path(ec);
        base = ec ? base : cwd / base;
    }
    try
    {
        return ctx.packages.resolve(written, base / "scene", f.path);
    }
    catch (const Error &e)
    {
        // PackagePath names the folder as its referrer; the scene names the file, line and field instead.
        std::string why = e.what();
        const std::string prefix = (base / "scene").string() + ": " + f.path + ": ";
        if (why.compare(0, prefix.size(), prefix) == 0)
            why = why.substr(prefix.size());
        ctx.fail(f, why);
    }
}

std::vector<JointValue> readJointValues(const Context &ctx, const Field &f)
{
    if (!f.node.IsMap())
        ctx.fail(f, "expected a mapping of joint names to values ({name: value}), got " + describe(f.node));
    if (f.node.size() > kMaxJoints)
        ctx.fail(f, "too many joints (limit " + std::to_string(kMaxJoints) + ")");
    std::vector<JointValue> out;
    for (auto it = f.node.begin(); it != f.node.end(); ++it)
    {
        const Field key{it->first, it->first.Mark(), f.path};
        const std::string name = readName(ctx, key);
        for (const JointValue &j : out)
            if (j.name == name)
                ctx.fail(key, "joint " + quote(name) + " is given twice");
        out.push_back(
            {name, readNumber(ctx, Field{it->second, it->second.Mark(), childPath(f.path, name)}, Quantity::Angle)});
    }
    return out;
}

UrdfRobot readUrdfRobot(Context &ctx, const MapView &map, const Field &urdf)
{
    UrdfRobot r;
    r.urdf = readName(ctx, urdf);
    r.urdfPath = resolveFile(ctx, urdf, r.urdf);
    if (auto tool = map.get("tool_link"))
        r.toolLink = readName(ctx, *tool);
    if (auto srdf = map.get("srdf"))
    {
        r.srdf = readName(ctx, *srdf);
        r.srdfPath = resolveFile(ctx, *srdf, r.srdf);
    }
    if (auto group = map.get("group"))
    {
        if (r.srdf.empty())
            ctx.fail(*group, "a planning group needs an SRDF (robot: {srdf: ...})");
        r.group = readName(ctx, *group);
    }
    if (auto hull = map.get("convex_hull"))
        r.convexHull = readBool(ctx, *hull);
    if (auto joints = map.get("joints"))
        r.joints = readJointValues(ctx, *joints);
    return r;
}

SceneRobot readRobot(Context &ctx, const Field &f)
{
    SceneRobot robot;
    robot.mark = markOf(f);
    const MapView map(ctx, f, {"urdf", "srdf", "group", "tool_link", "convex_hull", "joints", "point", "radius"});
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
        robot.model = readUrdfRobot(ctx, map, *urdf);
        return robot;
    }
    for (const char *key : {"tool_link", "srdf", "group", "convex_hull", "joints"})
        if (const Field *field = map.find(key))
            ctx.fail(*field, std::string("only URDF robots have ") + (std::string(key) == "joints" ? "joints" : key));
    PointRobot r;
    r.dimension = static_cast<int>(readInteger(ctx, *point, 2, 3));
    ctx.point = true;
    ctx.pointDimension = r.dimension;
    if (auto radius = map.get("radius"))
        r.radius = readScalarNumber(ctx, *radius, Quantity::Length, Sign::NonNegative);
    robot.model = r;
    return robot;
}

std::vector<std::string> readPackages(const Context &ctx, const Field &f)
{
    if (!f.node.IsSequence())
        ctx.fail(f, "expected a list of folders, got " + describe(f.node));
    std::vector<std::string> out;
    for (std::size_t i = 0; i < f.node.size(); ++i)
        out.push_back(readName(ctx, Field{f.node[i], f.node[i].Mark(), f.path + "[" + std::to_string(i) + "]"}));
    return out;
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

const std::vector<std::string> kShapeKeys = {"box", "sphere", "cylinder", "wall", "mesh", "cone"};

constexpr std::size_t kMaxInlineVertices = 1000000;

MeshShape readMesh(const Context &ctx, const Field &f)
{
    const MapView map(ctx, f, {"file", "scale", "convex_hull", "vertices", "triangles"});
    MeshShape m;
    const Field *file = map.find("file");
    const Field *vertices = map.find("vertices");
    if ((file != nullptr) == (vertices != nullptr))
        ctx.fail(f, "a mesh is a file ({file: ...}) or inline triangles ({vertices: [...], triangles: [...]})");
    if (auto scale = map.get("scale"))
    {
        if (scale->node.IsSequence())
        {
            const std::vector<double> v = readNumbers(ctx, *scale, Quantity::Plain, {3}, Sign::Positive);
            m.scale = {v[0], v[1], v[2]};
        }
        else
            m.scale = Eigen::Vector3d::Constant(readScalarNumber(ctx, *scale, Quantity::Plain, Sign::Positive));
    }
    if (auto hull = map.get("convex_hull"))
        m.convexHull = readBool(ctx, *hull);
    if (file != nullptr)
    {
        if (const Field *t = map.find("triangles"))
            ctx.fail(*t, "a mesh file has its own triangles");
        m.file = readName(ctx, *file);
        m.path = resolveFile(ctx, *file, m.file);
        return m;
    }
    if (!vertices->node.IsSequence() || vertices->node.size() < 3 || vertices->node.size() > kMaxInlineVertices)
        ctx.fail(*vertices, "expected a list of 3 to " + std::to_string(kMaxInlineVertices) + " points, got " +
                                describe(vertices->node));
    for (std::size_t i = 0; i < vertices->node.size(); ++i)
    {
        const YAML::Node n = vertices->node[i];
        const std::vector<double> v =
            readNumbers(ctx, Field{n, n.Mark(), vertices->path + "[" + std::to_string(i) + "]"}, Quantity::Length, {3});
        m.vertices.emplace_back(v[0], v[1], v[2]);
    }
    const Field triangles = map.require("triangles");
    if (!triangles.node.IsSequence() || triangles.node.size() == 0 || triangles.node.size() > kMaxInlineVertices)
        ctx.fail(triangles, "expected a list of 1 to " + std::to_string(kMaxInlineVertices) +
                                " triangles (three vertex indices each), got " + describe(triangles.node));
    for (std::size_t i = 0; i < triangles.node.size(); ++i)
    {
        const YAML::Node n = triangles.node[i];
        const Field tf{n, n.Mark(), triangles.path + "[" + std::to_string(i) + "]"};
        if (!n.IsSequence() || n.size() != 3)
            ctx.fail(tf, "expected three vertex indices, got " + describe(n));
        std::array<std::uint32_t, 3> t{};
        for (std::size_t k = 0; k < 3; ++k)
            t[k] = static_cast<std::uint32_t>(
                readInteger(ctx, Field{n[k], n[k].Mark(), tf.path + "[" + std::to_string(k) + "]"}, 0,
                            static_cast<long long>(m.vertices.size()) - 1));
        m.triangles.push_back(t);
    }
    return m;
}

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
    if (kind == "mesh")
        return readMesh(ctx, f);
    if (kind == "cone")
    {
        const MapView map(ctx, f, {"radius", "length"});
        ConeShape c;
        c.radius = readScalarNumber(ctx, map.require("radius"), Quantity::Length, Sign::Positive);
        c.length = readScalarNumber(ctx, map.require("length"), Quantity::Length, Sign::Positive);
        return c;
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
    const MapView map(ctx, f, {"name", "box", "sphere", "cylinder", "wall", "mesh", "cone", "position", "rpy", "color"},
                      kShapeKeys);
    if (auto name = map.get("name"))
        o.name = readPrintableName(ctx, *name);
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
    const MapView map(ctx, f, {"joints", "tool", "position", "state"});
    if (const Field *state = map.find("state"))
    {
        if (ctx.point)
            ctx.fail(*state, "a point robot has no named states");
        if (map.has("joints") || map.has("tool") || map.has("position"))
            ctx.fail(f, "give a named state alone ({state: NAME})");
        target.value = NamedStateTarget{readName(ctx, *state)};
        return target;
    }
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
        // OMPL refuses fractions of 1 and above, and below its epsilon; under 1e-6 a motion needs over a million
        // checks anyway.
        if (v < kMinMotionResolution || v >= 1.0)
            ctx.fail(*r, "is a fraction of the state space's extent, in [1e-06, 1); got " + r->node.Scalar());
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
        p.planner = readPrintableName(ctx, *planner);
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
    const MapView map(ctx, rootField,
                      {"name", "description", "units", "packages", "robot", "bounds", "obstacles", "start", "goal",
                       "bezier", "planning"});

    Scene scene;
    scene.sourceName = sourceName;
    scene.baseDir = baseDir;
    try
    {
        if (auto units = map.get("units"))
            scene.units = readUnits(ctx, *units);
        ctx.units = scene.units;
        scene.name = map.has("name") ? readFileName(ctx, *map.find("name")) : defaultSceneName(sourceName);
        if (auto d = map.get("description"))
            scene.description = d->node.IsNull() ? std::string() : readString(ctx, *d);
        ctx.baseDir = baseDir;
        if (auto packages = map.get("packages"))
            scene.packages = readPackages(ctx, *packages);
        ctx.packages = PackagePath::fromEnvironment(scene.packageFolders());
        const Field robotField = map.require("robot");
        scene.robot = readRobot(ctx, robotField);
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
