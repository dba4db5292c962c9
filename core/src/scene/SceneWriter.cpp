// The scene writer: a Scene as YAML in its own units, keys in the documented order, vectors in flow style,
// numbers in the shortest form that reads back to the same SI value (or, with a tolerance, to within it); and
// saving it atomically, keeping what the replaced file's author wrote for the parts that did not change
// (SceneTextMerge.cpp).

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../TextHelpers.h"
#include "SceneQuantity.h"
#include "SceneTextMerge.h"
#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/Units.h"

namespace pathlab::core
{

using namespace detail;

namespace
{

/// Shortest decimal (fixed notation for ordinary magnitudes) of a file-unit value that converts back to
/// exactly @p si. Tries 1 to 17 significant digits, so `302.5` stays `302.5` although 0.3025 m * 1000 is
/// 302.49999999999994. fromSi() and toSi() each round, so the file value d that gave @p si may be a few
/// doubles away from fromSi(si): the neighbours are tried too. A value computed in SI (a GUI edit) may have
/// no file value that converts back exactly (x mm reads as x / 1000 m, and not every double is such a
/// quotient): it is written as the nearest 17-digit value, which reads back within one ulp and is exact from
/// then on. With @p tolerance > 0 (SI) the shortest decimal within it of @p si is written instead: the float
/// noise of computed values goes (205.00000000000006 mm is written 205).
std::string formatNumber(double si, Quantity q, const SceneUnits &units, double tolerance = 0.0)
{
    if (si == 0.0)
        return "0";
    const double fileValue = fromSi(si, q, units);
    std::array<double, 17> candidates{};
    candidates[0] = fileValue;
    double below = fileValue, above = fileValue;
    for (std::size_t k = 1; k + 1 < candidates.size(); k += 2)
    {
        below = std::nextafter(below, -std::numeric_limits<double>::infinity());
        above = std::nextafter(above, std::numeric_limits<double>::infinity());
        candidates[k] = below;
        candidates[k + 1] = above;
    }
    std::string fallback;
    for (int digits = 1; digits <= 17; ++digits)
        for (const double candidate : candidates)
        {
            char buf[64];
            std::snprintf(buf, sizeof buf, "%.*e", digits - 1, candidate);
            const std::optional<double> rounded = parseDouble(buf);
            if (!rounded)
                continue;
            const double a = std::abs(*rounded);
            std::array<char, 64> out{};
            const auto format = (a >= 1e-5 && a < 1e15) ? std::chars_format::fixed : std::chars_format::general;
            const auto result = std::to_chars(out.data(), out.data() + out.size(), *rounded, format);
            std::string text(out.data(), result.ptr);
            const double back = toSi(*rounded, q, units);
            if (back == si || (tolerance > 0.0 && std::abs(back - si) <= tolerance))
                return text;
            if (digits == 17 && fallback.empty())
                fallback = text;
        }
    return fallback;
}

bool plainSafe(const std::string &s)
{
    if (s.empty())
        return false;
    const unsigned char first = static_cast<unsigned char>(s[0]);
    if (!(std::isalnum(first) || first == '_' || first == '.' || first == '/'))
        return false;
    for (char c : s)
    {
        const unsigned char u = static_cast<unsigned char>(c);
        if (!(std::isalnum(u) || c == '_' || c == '.' || c == '/' || c == '-' || c == '+'))
            return false;
    }
    // Words YAML would read as something other than a string.
    static const std::vector<std::string> reserved = {"null", "true", "false", "yes", "no", "on", "off", "y", "n"};
    if (std::find(reserved.begin(), reserved.end(), lower(s)) != reserved.end())
        return false;
    if (parseDouble(s) || isNonFiniteWord(s))
        return false;
    return true;
}

std::string yamlString(const std::string &s)
{
    if (plainSafe(s))
        return s;
    std::string out = "\"";
    for (char c : s)
    {
        const unsigned char u = static_cast<unsigned char>(c);
        switch (c)
        {
            case '"':
                out += "\\\"";
                break;
            case '\\':
                out += "\\\\";
                break;
            case '\n':
                out += "\\n";
                break;
            case '\t':
                out += "\\t";
                break;
            case '\r':
                out += "\\r";
                break;
            default:
                if (u < 0x20 || u == 0x7f)
                {
                    char buf[8];
                    std::snprintf(buf, sizeof buf, "\\x%02x", u);
                    out += buf;
                }
                else
                    out += c;
        }
    }
    return out + "\"";
}

/// A multi-line description as a literal block when that reads back exactly, else a quoted string.
std::string yamlDescription(const std::string &s)
{
    bool literal = s.find('\n') != std::string::npos && !s.empty() && s[0] != ' ' && s[0] != '\n';
    std::size_t lineStart = 0;
    for (std::size_t i = 0; literal && i <= s.size(); ++i)
    {
        if (i == s.size() || s[i] == '\n')
        {
            const std::string_view l(s.data() + lineStart, i - lineStart);
            // Whitespace-only lines and trailing blanks are where block scalars get subtle; quote instead.
            if (!l.empty() && (trim(l).empty() || std::isspace(static_cast<unsigned char>(l.back()))))
                literal = false;
            lineStart = i + 1;
            continue;
        }
        const unsigned char u = static_cast<unsigned char>(s[i]);
        if ((u < 0x20 && s[i] != '\t') || u == 0x7f)
            literal = false;
    }
    if (!literal)
        return yamlString(s);
    std::size_t trailing = 0;
    while (trailing < s.size() && s[s.size() - 1 - trailing] == '\n')
        ++trailing;
    std::string out = trailing == 0 ? "|-" : trailing == 1 ? "|" : "|+";
    out += '\n';
    std::string body = s.substr(0, s.size() - trailing);
    std::size_t start = 0;
    while (true)
    {
        const std::size_t end = body.find('\n', start);
        const std::string l = body.substr(start, end == std::string::npos ? std::string::npos : end - start);
        out += l.empty() ? "\n" : "  " + l + "\n";
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    for (std::size_t i = 1; i < trailing; ++i)
        out += '\n';
    return out;
}

class Emitter
{
public:
    Emitter(const Scene &scene, const SceneWriteOptions &options)
      : scene_(scene), units_(scene.units), planar_(scene.planar()), options_(options)
    {
    }

    std::string length(double v) const
    {
        return formatNumber(v, Quantity::Length, units_, options_.lengthTolerance);
    }
    std::string angle(double v) const
    {
        return formatNumber(v, Quantity::Angle, units_, options_.angleTolerance);
    }
    static std::string plain(double v)
    {
        return formatNumber(v, Quantity::Plain, SceneUnits{});
    }

    /// Position in the scene's space; planar scenes write x, y (and z only when it is not 0 and allowed).
    std::string point(const Eigen::Vector3d &p, bool keepNonZeroZ = false) const
    {
        if (planar_ && !(keepNonZeroZ && p.z() != 0.0))
            return "[" + length(p.x()) + ", " + length(p.y()) + "]";
        return "[" + length(p.x()) + ", " + length(p.y()) + ", " + length(p.z()) + "]";
    }

    /// Each top-level key with its text ("key: value\n", the value's own lines included), in the documented
    /// order; the obstacles also entry by entry ("  - {...}\n").
    detail::EmittedScene blocks() const
    {
        detail::EmittedScene out;
        auto add = [&](const char *key, const std::string &text)
        {
            out.blocks.push_back({key, text});
        };
        add("name", "name: " + yamlString(scene_.name) + "\n");
        if (!scene_.description.empty())
        {
            const std::string d = yamlDescription(scene_.description);
            add("description", "description: " + d + (d.back() == '\n' ? "" : "\n"));  // a block ends its line
        }
        add("units", std::string("units: {length: ") + lengthUnitName(units_.length) +
                         ", angle: " + angleUnitName(units_.angle) + "}\n");
        if (!scene_.packages.empty())
        {
            std::string line = "packages: [";
            for (std::size_t i = 0; i < scene_.packages.size(); ++i)
                line += (i > 0 ? ", " : "") + yamlString(scene_.packages[i]);
            add("packages", line + "]\n");
        }
        add("robot", "robot: " + robot() + "\n");
        if (scene_.bounds)
            add("bounds", "bounds: {min: " + point(scene_.bounds->min) + ", max: " + point(scene_.bounds->max) + "}\n");
        std::string obstacles = scene_.obstacles.empty() ? "obstacles: []\n" : "obstacles:\n";
        for (const SceneObstacle &o : scene_.obstacles)
        {
            out.obstacleEntries.push_back("  - " + obstacle(o) + "\n");
            out.obstacleNames.push_back(o.name);
            obstacles += out.obstacleEntries.back();
        }
        add("obstacles", obstacles);
        if (scene_.start)
            add("start", "start: " + target(*scene_.start) + "\n");
        if (scene_.goal)
            add("goal", "goal: " + target(*scene_.goal) + "\n");
        if (scene_.bezier)
        {
            std::string b = "bezier: {control_points: [";
            for (std::size_t i = 0; i < scene_.bezier->controlPoints.size(); ++i)
                b += (i > 0 ? ", " : "") + point(scene_.bezier->controlPoints[i]);
            add("bezier", b + "]}\n");
        }
        const std::string planning = planningSettings();
        if (!planning.empty())
            add("planning", "planning: {" + planning + "}\n");
        return out;
    }

private:
    std::string robot() const
    {
        if (const UrdfRobot *r = scene_.urdfRobot())
        {
            if (r->urdf.empty())
                throw Error(formatLocation(scene_.sourceName, 0, 0, "robot.urdf",
                                           "no URDF path set; set the scene's robot before saving"));
            std::string s = "{urdf: " + yamlString(r->urdf);
            if (!r->srdf.empty())
                s += ", srdf: " + yamlString(r->srdf);
            if (!r->group.empty())
                s += ", group: " + yamlString(r->group);
            s += ", tool_link: " + yamlString(r->toolLink);
            if (r->convexHull)
                s += ", convex_hull: true";
            if (!r->joints.empty())
            {
                s += ", joints: {";
                for (std::size_t i = 0; i < r->joints.size(); ++i)
                    s += (i > 0 ? ", " : "") + yamlString(r->joints[i].name) + ": " + angle(r->joints[i].value);
                s += "}";
            }
            return s + "}";
        }
        const PointRobot &p = *scene_.pointRobot();
        std::string s = "{point: " + std::to_string(p.dimension);
        if (p.radius != 0.0)
            s += ", radius: " + length(p.radius);
        return s + "}";
    }

    std::string obstacle(const SceneObstacle &o) const
    {
        std::string s = "{name: " + yamlString(o.name) + ", ";
        bool wall = false;
        if (const auto *b = std::get_if<BoxShape>(&o.geometry))
            s += "box: {size: [" + length(b->size.x()) + ", " + length(b->size.y()) + ", " + length(b->size.z()) + "]}";
        else if (const auto *sp = std::get_if<SphereShape>(&o.geometry))
            s += "sphere: {radius: " + length(sp->radius) + "}";
        else if (const auto *c = std::get_if<CylinderShape>(&o.geometry))
            s += "cylinder: {radius: " + length(c->radius) + ", length: " + length(c->length) + "}";
        else if (const auto *cone = std::get_if<ConeShape>(&o.geometry))
            s += "cone: {radius: " + length(cone->radius) + ", length: " + length(cone->length) + "}";
        else if (const auto *m = std::get_if<MeshShape>(&o.geometry))
            s += mesh(*m);
        else
        {
            const auto &w = std::get<WallShape>(o.geometry);
            wall = true;
            s += "wall: {from: [" + length(w.from.x()) + ", " + length(w.from.y()) + "], to: [" + length(w.to.x()) +
                 ", " + length(w.to.y()) + "], thickness: " + length(w.thickness);
            if (w.height != 0.0)
                s += ", height: " + length(w.height);
            s += "}";
        }
        if (!wall || !o.position.isZero(0.0))
            s += ", position: " + point(o.position, true);
        if (!o.rpy.isZero(0.0))
            s += ", rpy: [" + angle(o.rpy.x()) + ", " + angle(o.rpy.y()) + ", " + angle(o.rpy.z()) + "]";
        if (o.color)
        {
            const Eigen::Vector4d &c = *o.color;
            s += ", color: [" + plain(c[0]) + ", " + plain(c[1]) + ", " + plain(c[2]);
            if (c[3] != 1.0)
                s += ", " + plain(c[3]);
            s += "]";
        }
        return s + "}";
    }

    std::string mesh(const MeshShape &m) const
    {
        std::string s = "mesh: {";
        if (!m.file.empty())
            s += "file: " + yamlString(m.file);
        else
        {
            s += "vertices: [";
            for (std::size_t i = 0; i < m.vertices.size(); ++i)
                s += std::string(i > 0 ? ", " : "") + "[" + length(m.vertices[i].x()) + ", " +
                     length(m.vertices[i].y()) + ", " + length(m.vertices[i].z()) + "]";
            s += "], triangles: [";
            for (std::size_t i = 0; i < m.triangles.size(); ++i)
                s += std::string(i > 0 ? ", " : "") + "[" + std::to_string(m.triangles[i][0]) + ", " +
                     std::to_string(m.triangles[i][1]) + ", " + std::to_string(m.triangles[i][2]) + "]";
            s += "]";
        }
        if (m.scale != Eigen::Vector3d::Ones())
            s += m.scale.x() == m.scale.y() && m.scale.y() == m.scale.z() ?
                     ", scale: " + plain(m.scale.x()) :
                     ", scale: [" + plain(m.scale.x()) + ", " + plain(m.scale.y()) + ", " + plain(m.scale.z()) + "]";
        if (m.convexHull)
            s += ", convex_hull: true";
        return s + "}";
    }

    std::string target(const SceneTarget &t) const
    {
        if (const auto *state = std::get_if<NamedStateTarget>(&t.value))
            return "{state: " + yamlString(state->name) + "}";
        if (const auto *j = std::get_if<JointTarget>(&t.value))
        {
            std::string s = "{joints: [";
            for (std::size_t i = 0; i < j->joints.size(); ++i)
                s += (i > 0 ? ", " : "") + angle(j->joints[i]);
            return s + "]}";
        }
        if (const auto *tool = std::get_if<ToolTarget>(&t.value))
        {
            std::string s = "{tool: {position: " + point(tool->position);
            if (tool->pitch)
                s += ", pitch: " + angle(*tool->pitch);
            if (tool->roll)
                s += ", roll: " + angle(*tool->roll);
            if (tool->orientation && tool->orientation->rpy)
                s += ", orientation: {rpy: [" + angle(tool->orientation->rpy->x()) + ", " +
                     angle(tool->orientation->rpy->y()) + ", " + angle(tool->orientation->rpy->z()) + "]}";
            else if (tool->orientation && tool->orientation->quaternion)
            {
                const Eigen::Vector4d &q = *tool->orientation->quaternion;
                s += ", orientation: {quaternion: [" + plain(q[0]) + ", " + plain(q[1]) + ", " + plain(q[2]) + ", " +
                     plain(q[3]) + "]}";
            }
            if (tool->positionTolerance)
                s += ", position_tolerance: " + length(*tool->positionTolerance);
            if (tool->orientationTolerance)
                s += ", orientation_tolerance: " + angle(*tool->orientationTolerance);
            return s + "}}";
        }
        return "{position: " + point(std::get<PointTarget>(t.value).position) + "}";
    }

    std::string planningSettings() const
    {
        const ScenePlanning &p = scene_.planning;
        std::vector<std::string> items;
        if (p.motionResolution)
            items.push_back("motion_resolution: " + plain(*p.motionResolution));
        if (p.padding)
            items.push_back("padding: " + length(*p.padding));
        if (p.timeLimit)
            items.push_back("time_limit: " + plain(*p.timeLimit));
        if (p.planner)
            items.push_back("planner: " + yamlString(*p.planner));
        if (p.seed)
            items.push_back("seed: " + std::to_string(*p.seed));
        std::string s;
        for (std::size_t i = 0; i < items.size(); ++i)
            s += (i > 0 ? ", " : "") + items[i];
        return s;
    }

    const Scene &scene_;
    SceneUnits units_;
    bool planar_;
    const SceneWriteOptions &options_;
};

std::string concatenated(const detail::EmittedScene &scene)
{
    std::string out;
    for (const auto &block : scene.blocks)
        out += block.text;
    return out;
}

}  // namespace

std::string emitScene(const Scene &scene)
{
    return emitScene(scene, SceneWriteOptions{});
}

std::string emitScene(const Scene &scene, const SceneWriteOptions &options)
{
    const detail::EmittedScene next = Emitter(scene, options).blocks();
    if (options.previousText)
    {
        // The replaced file's text, read as the scene it held (relative paths as seen from its own folder).
        std::optional<detail::EmittedScene> previous;
        try
        {
            const Scene before = parseScene(*options.previousText, scene.sourceName, scene.baseDir);
            previous = Emitter(before, options).blocks();
        }
        catch (const std::exception &)
        {
            // Not a scene any more (edited outside): only its header comment can be kept.
        }
        const std::string merged = detail::mergeSceneText(*options.previousText, previous ? &*previous : nullptr, next);
        // The merge works on text; it must never change what the file says. Read back, it must write exactly
        // what the scene writes, or the fresh text is saved (under the old header comment when there is one).
        try
        {
            if (concatenated(Emitter(parseScene(merged, scene.sourceName, scene.baseDir), options).blocks()) ==
                concatenated(next))
                return merged;
        }
        catch (const std::exception &)
        {
        }
        return detail::mergeSceneText(*options.previousText, nullptr, next);
    }
    return concatenated(next);
}

void saveScene(const Scene &scene, const std::filesystem::path &file)
{
    saveScene(scene, file, SceneWriteOptions{}, {});
}

void saveScene(const Scene &scene, const std::filesystem::path &file, const SceneFileWriter &writer)
{
    saveScene(scene, file, SceneWriteOptions{}, writer);
}

void saveScene(const Scene &scene, const std::filesystem::path &file, const SceneWriteOptions &options,
               const SceneFileWriter &writer)
{
    std::error_code ec;
    std::filesystem::path dir = file.parent_path();
    if (dir.empty())
        dir = ".";
    std::filesystem::path absDir = std::filesystem::absolute(dir, ec).lexically_normal();
    if (ec)
        absDir = dir;

    // Relative file names (URDF, SRDF, meshes, package folders) stay valid when the scene is saved elsewhere.
    Scene copy = scene;
    const std::filesystem::path oldBase = scene.baseDir.lexically_normal();
    auto rebase = [&](std::string &written, const std::filesystem::path &resolved)
    {
        const std::filesystem::path path(written);
        if (!written.empty() && path.is_relative() && written.find("://") == std::string::npos && !resolved.empty() &&
            resolved.is_absolute() && oldBase != absDir)
        {
            const std::filesystem::path rel = resolved.lexically_relative(absDir);
            if (!rel.empty())
                written = rel.generic_string();
        }
    };
    if (auto *r = std::get_if<UrdfRobot>(&copy.robot.model))
    {
        rebase(r->urdf, r->urdfPath);
        rebase(r->srdf, r->srdfPath);
    }
    for (SceneObstacle &o : copy.obstacles)
        if (auto *m = std::get_if<MeshShape>(&o.geometry))
            rebase(m->file, m->path);
    const std::vector<std::filesystem::path> folders = scene.packageFolders();
    for (std::size_t i = 0; i < copy.packages.size(); ++i)
        rebase(copy.packages[i], folders[i]);
    writeFileAtomically(file, emitScene(copy, options), writer);
}

}  // namespace pathlab::core
