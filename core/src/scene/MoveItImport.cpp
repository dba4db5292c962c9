// The MoveIt `.scene` importer (PlanningScene::saveGeometryToStream's text, old and new layouts): tokens with
// their places, poses as quaternions, boxes, spheres, cylinders, cones and meshes; every obstacle placed in the world frame.

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <Eigen/Geometry>

#include "../TextHelpers.h"
#include "SceneQuantity.h"
#include "SceneFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

using namespace detail;

namespace
{

constexpr std::size_t kMaxMoveItShapes = 100000;
constexpr std::size_t kMaxMoveItMeshVertices = 1000000;

/// Whitespace-separated tokens with their line and column, plus MoveIt's "rest of the line" reads.
class MoveItReader
{
public:
    MoveItReader(const std::string &text, std::string source) : text_(text), source_(std::move(source)) {}

    [[noreturn]] void fail(int line, int column, const std::string &field, const std::string &what) const
    {
        throw Error(formatLocation(source_, line, column, field, what));
    }

    struct Token
    {
        std::string text;
        int line = 0;
        int column = 0;
    };

    std::optional<Token> next()
    {
        skipSpace();
        if (pos_ >= text_.size())
            return std::nullopt;
        Token t{{}, line_, column_};
        const std::size_t start = pos_;
        while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])))
            advance();
        t.text = text_.substr(start, pos_ - start);
        return t;
    }

    Token require(const std::string &field, const std::string &what)
    {
        auto t = next();
        if (!t)
            fail(line_, column_, field, "expected " + what + ", got end of file (truncated?)");
        return *t;
    }

    double number(const std::string &field, const std::string &what, Sign sign = Sign::Any)
    {
        const Token t = require(field, what);
        const std::optional<double> v = isNonFiniteWord(t.text) ? std::nullopt : parseDouble(t.text);
        if (!v || !std::isfinite(*v))
            fail(t.line, t.column, field, "expected " + what + " (a finite number), got " + quote(t.text));
        if (!signOk(*v, sign))
            fail(t.line, t.column, field, "expected " + what + " (a " + signWord(sign) + "number), got " + t.text);
        if (std::abs(*v) > kMaxSceneLength)
            fail(t.line, t.column, field, "number " + t.text + " is too large");
        return *v;
    }

    std::size_t count(const std::string &field, const std::string &what, std::size_t limit)
    {
        const Token t = require(field, what);
        std::size_t v = 0;
        const auto [ptr, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
        if (ec != std::errc() || ptr != t.text.data() + t.text.size() || v > limit)
            fail(t.line, t.column, field,
                 "expected " + what + " (0 to " + std::to_string(limit) + "), got " + quote(t.text));
        return v;
    }

    /// The rest of the current line, trimmed (MoveIt reads object names with getline).
    std::string restOfLine()
    {
        const std::size_t start = pos_;
        while (pos_ < text_.size() && text_[pos_] != '\n')
            advance();
        return trim(std::string_view(text_).substr(start, pos_ - start));
    }

    /// The first line (the scene name).
    std::string firstLine()
    {
        std::string name = restOfLine();
        if (pos_ < text_.size())
            advance();
        return name;
    }

    /// MoveIt's format test: the line after the first `*` line holds a position (spaces) in the newer format,
    /// a shape count in the older one.
    bool usesNewFormat() const
    {
        std::istringstream in(text_.substr(pos_));
        std::string line;
        while (std::getline(in, line))
            if (!line.empty() && line[0] == '*')
                break;
        if (!std::getline(in, line))
            return false;
        return trim(line).find(' ') != std::string::npos;
    }

    int line() const
    {
        return line_;
    }
    int column() const
    {
        return column_;
    }

private:
    void advance()
    {
        if (text_[pos_] == '\n')
        {
            ++line_;
            column_ = 1;
        }
        else
            ++column_;
        ++pos_;
    }
    void skipSpace()
    {
        while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_])))
            advance();
    }

    const std::string &text_;
    std::string source_;
    std::size_t pos_ = 0;
    int line_ = 1;
    int column_ = 1;
};

double roundTo12Digits(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.12g", v);
    return parseDouble(buf).value_or(v);
}

Eigen::Isometry3d readMoveItPose(MoveItReader &in, const std::string &field)
{
    Eigen::Vector3d t;
    t.x() = in.number(field, "position x");
    t.y() = in.number(field, "position y");
    t.z() = in.number(field, "position z");
    const int line = in.line();
    Eigen::Vector4d q;  // x y z w, MoveIt's order
    q[0] = in.number(field, "quaternion x");
    q[1] = in.number(field, "quaternion y");
    q[2] = in.number(field, "quaternion z");
    q[3] = in.number(field, "quaternion w");
    if (q.norm() < 1e-9)
        in.fail(line, 0, field, "quaternion is zero");
    const Eigen::Quaterniond rotation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = t;
    pose.linear() = rotation.toRotationMatrix();
    return pose;
}

/// geometric_shapes' saveAsText() mesh: vertex and triangle counts, then x y z per vertex and i j k per triangle.
MeshShape readMoveItMesh(MoveItReader &in, const std::string &field)
{
    const std::size_t vertices = in.count(field, "the vertex count", kMaxMoveItMeshVertices);
    const std::size_t triangles = in.count(field, "the triangle count", kMaxMoveItMeshVertices);
    if (vertices < 3 || triangles == 0)
    {
        const auto t = in.next();
        in.fail(t ? t->line : 0, 0, field, "a mesh needs at least 3 vertices and 1 triangle");
    }
    MeshShape m;
    m.vertices.reserve(vertices);
    for (std::size_t v = 0; v < vertices; ++v)
    {
        const std::string f = field + ".vertices[" + std::to_string(v) + "]";
        const double x = in.number(f, "vertex x");
        const double y = in.number(f, "vertex y");
        m.vertices.emplace_back(x, y, in.number(f, "vertex z"));
    }
    for (std::size_t t = 0; t < triangles; ++t)
    {
        const std::string f = field + ".triangles[" + std::to_string(t) + "]";
        std::array<std::uint32_t, 3> tri{};
        for (std::size_t k = 0; k < 3; ++k)
            tri[k] = static_cast<std::uint32_t>(in.count(f, "a vertex index", vertices - 1));
        m.triangles.push_back(tri);
    }
    return m;
}

/// One shape of an object: its type and size, its pose (composed with the object's), its colour.
SceneObstacle readMoveItShape(MoveItReader &in, const MoveItReader::Token &marker, const std::string &shapeField,
                              const Eigen::Isometry3d &objectPose)
{
    const auto type = in.require(shapeField, "a shape type (box, sphere, cylinder, cone or mesh)");
    SceneObstacle o;
    o.mark = SourceMark{marker.line, marker.column};
    if (type.text == "box")
    {
        BoxShape b;
        b.size.x() = in.number(shapeField + ".box", "box size x", Sign::Positive);
        b.size.y() = in.number(shapeField + ".box", "box size y", Sign::Positive);
        b.size.z() = in.number(shapeField + ".box", "box size z", Sign::Positive);
        o.geometry = b;
    }
    else if (type.text == "sphere")
        o.geometry = SphereShape{in.number(shapeField + ".sphere", "sphere radius", Sign::Positive)};
    else if (type.text == "cylinder")
    {
        CylinderShape c;
        c.radius = in.number(shapeField + ".cylinder", "cylinder radius", Sign::Positive);
        c.length = in.number(shapeField + ".cylinder", "cylinder length", Sign::Positive);
        o.geometry = c;
    }
    else if (type.text == "cone")
    {
        ConeShape c;
        c.radius = in.number(shapeField + ".cone", "cone radius", Sign::Positive);
        c.length = in.number(shapeField + ".cone", "cone length", Sign::Positive);
        o.geometry = c;
    }
    else if (type.text == "mesh")
        o.geometry = readMoveItMesh(in, shapeField + ".mesh");
    else if (type.text == "plane" || type.text == "octree")
        in.fail(type.line, type.column, shapeField,
                "shape type " + quote(type.text) + " is not supported (only box, sphere, cylinder, cone and mesh)");
    else
        in.fail(type.line, type.column, shapeField,
                "unknown shape type " + quote(type.text) + " (expected box, sphere, cylinder, cone or mesh)");

    const Eigen::Isometry3d shapePose = readMoveItPose(in, shapeField + ".pose");
    const Eigen::Isometry3d world = objectPose * shapePose;
    // MoveIt writes 6 significant digits; 12 keep everything it wrote and drop the rounding noise of
    // composing poses (0.05000000000000002 → 0.05), so saved scenes read well.
    o.position = world.translation().unaryExpr(&roundTo12Digits);
    o.rpy = rotationToRpy(world.linear()).unaryExpr(&roundTo12Digits);
    std::array<double, 4> rgba{};
    for (std::size_t k = 0; k < 4; ++k)
        rgba[k] = std::clamp(in.number(shapeField + ".color", "colour r g b a"), 0.0, 1.0);
    if (rgba[0] > 0.0 || rgba[1] > 0.0 || rgba[2] > 0.0 || rgba[3] > 0.0)  // "0 0 0 0": no colour
        o.color = Eigen::Vector4d(rgba[0], rgba[1], rgba[2], rgba[3]);
    return o;
}

/// A MoveIt object (`* name` and what follows) with its shapes as obstacles.
struct ImportedObject
{
    std::string object;
    std::vector<SceneObstacle> obstacles;
};

/// Reads the object that @p marker (`* name`) opens: its name, pose (new format), shapes and subframes.
ImportedObject readMoveItObject(MoveItReader &in, const MoveItReader::Token &marker, bool newFormat)
{
    // MoveIt writes "* name"; "*name" is accepted too.
    std::string object = trim(marker.text.substr(1) + " " + in.restOfLine());
    if (object.empty())
        in.fail(marker.line, marker.column, "", "object name missing after '*'");
    if (object.find('\r') != std::string::npos)
        in.fail(marker.line, marker.column, "", "object name " + quote(object) + " holds a carriage return");
    const std::string field = object;

    Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
    if (newFormat)
        objectPose = readMoveItPose(in, field + ".pose");
    const std::size_t shapes = in.count(field, "the number of shapes", kMaxMoveItShapes);
    ImportedObject imported{object, {}};
    for (std::size_t i = 0; i < shapes; ++i)
        imported.obstacles.push_back(
            readMoveItShape(in, marker, field + ".shapes[" + std::to_string(i) + "]", objectPose));
    if (newFormat)
    {
        const std::size_t subframes = in.count(field, "the number of subframes", kMaxMoveItShapes);
        for (std::size_t i = 0; i < subframes; ++i)
        {
            in.require(field + ".subframes", "a subframe name");
            readMoveItPose(in, field + ".subframes[" + std::to_string(i) + "]");
        }
    }
    for (std::size_t i = 0; i < imported.obstacles.size(); ++i)
    {
        std::string &name = imported.obstacles[i].name;
        name = imported.obstacles.size() == 1 ? object : object + "_" + std::to_string(i + 1);
        // Checked as the scene reader checks obstacle names, so the imported scene saves and reads back.
        if (const std::string problem = printableNameProblem(name); !problem.empty())
            in.fail(marker.line, marker.column, "", "object name " + quote(name) + " " + problem);
    }
    return imported;
}

/// The objects' obstacles in order; an obstacle name that two objects produce is refused.
void appendObstacles(Scene &scene, const std::vector<ImportedObject> &objects, const std::string &source)
{
    std::map<std::string, std::string> owner;
    for (const ImportedObject &object : objects)
        for (const SceneObstacle &o : object.obstacles)
        {
            const auto [it, inserted] = owner.emplace(o.name, object.object);
            if (!inserted)
                throw Error(
                    formatLocation(source, o.mark.line, o.mark.column, object.object,
                                   "obstacle name " + quote(o.name) + " clashes with object " + quote(it->second)));
            scene.obstacles.push_back(o);
        }
}

}  // namespace

Scene importMoveItScene(const std::filesystem::path &file)
{
    const std::string source = file.string();
    const std::string text = readTextFile(file, "MoveIt scene file");
    if (trim(text).empty())
        throw Error(formatLocation(source, 1, 0, "", "empty MoveIt scene file"));

    MoveItReader in(text, source);
    Scene scene;
    scene.sourceName = source;
    std::error_code ec;
    scene.baseDir = std::filesystem::absolute(file, ec).parent_path().lexically_normal();
    scene.units = SceneUnits{LengthUnit::Metre, AngleUnit::Radian};
    scene.name = in.firstLine();
    // Names are one line in a scene file (readName); a carriage return inside a MoveIt line would make the
    // imported scene unsaveable, so it is refused here, where the file can still be named.
    if (scene.name.find('\r') != std::string::npos)
        in.fail(1, 0, "name", "the scene name (first line) holds a carriage return");
    if (scene.name.empty())
        scene.name = defaultSceneName(source);
    else if (const std::string problem = fileNameProblem(scene.name); !problem.empty())
        in.fail(1, 0, "name", "the scene name (first line) " + quote(scene.name) + " " + problem);
    const bool newFormat = in.usesNewFormat();

    std::vector<ImportedObject> objects;
    while (true)
    {
        const auto marker = in.next();
        if (!marker)
            in.fail(in.line(), in.column(), "", "file ends before the closing '.' (truncated?)");
        if (marker->text == ".")
            break;
        if (marker->text[0] != '*')
            in.fail(marker->line, marker->column, "",
                    "expected '* object_name' or the closing '.', got " + quote(marker->text));
        ImportedObject imported = readMoveItObject(in, *marker, newFormat);
        if (imported.obstacles.empty())
            continue;  // MoveIt only moves an existing object when it has no shapes
        // A later object with the same name replaces the earlier one, as in MoveIt.
        const std::string &object = imported.object;
        objects.erase(
            std::remove_if(objects.begin(), objects.end(), [&](const ImportedObject &o) { return o.object == object; }),
            objects.end());
        objects.push_back(std::move(imported));
    }
    if (const auto extra = in.next())
        in.fail(extra->line, extra->column, "", "unexpected text after the closing '.': " + quote(extra->text));

    appendObstacles(scene, objects, source);
    return scene;
}

}  // namespace pathlab::core
