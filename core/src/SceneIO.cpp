#include "pathlab/core/SceneIO.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"

namespace pathlab::core
{
namespace
{

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kMaxObstacles = 100000;
constexpr std::size_t kMaxJoints = 64;
constexpr std::size_t kMaxControlPoints = 10000;
constexpr double kMaxPlain = 1.0e9;      // unitless numbers (time limit, colour, resolution)
constexpr double kMaxTimeLimit = 1.0e6;  // s
constexpr std::size_t kMaxMoveItShapes = 100000;

// ---------------------------------------------------------------------------------------------------------
// Units. Loading and saving use exactly these functions, so a number written back reads to the same double.

double unitsPerMetre(LengthUnit unit)
{
    switch (unit)
    {
        case LengthUnit::Millimetre:
            return 1000.0;
        case LengthUnit::Centimetre:
            return 100.0;
        case LengthUnit::Metre:
            break;
    }
    return 1.0;
}

// Division by 1000 rather than multiplication by 0.001: 0.001 is inexact, the quotient is correctly rounded.
double lengthToSi(double value, LengthUnit unit)
{
    return value / unitsPerMetre(unit);
}
double lengthFromSi(double value, LengthUnit unit)
{
    return value * unitsPerMetre(unit);
}
double angleToSi(double value, AngleUnit unit)
{
    return unit == AngleUnit::Degree ? value * (kPi / 180.0) : value;
}
double angleFromSi(double value, AngleUnit unit)
{
    return unit == AngleUnit::Degree ? value * (180.0 / kPi) : value;
}

const char *lengthName(LengthUnit unit)
{
    switch (unit)
    {
        case LengthUnit::Millimetre:
            return "mm";
        case LengthUnit::Centimetre:
            return "cm";
        case LengthUnit::Metre:
            break;
    }
    return "m";
}

const char *angleName(AngleUnit unit)
{
    return unit == AngleUnit::Degree ? "deg" : "rad";
}

enum class Quantity
{
    Length,
    Angle,
    Plain
};

// ---------------------------------------------------------------------------------------------------------
// Small text helpers.

std::string trim(std::string_view s)
{
    std::size_t b = 0;
    std::size_t e = s.size();
    while (b < e && std::isspace(static_cast<unsigned char>(s[b])))
        ++b;
    while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1])))
        --e;
    return std::string(s.substr(b, e - b));
}

std::string lower(std::string s)
{
    for (char &c : s)
        c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
}

/// Shows a user's text in a message: quoted, control characters escaped, long text cut.
std::string quote(std::string_view s)
{
    std::string out = "'";
    std::size_t n = 0;
    for (char c : s)
    {
        if (++n > 40)
        {
            out += "...";
            break;
        }
        if (c == '\n')
            out += "\\n";
        else if (static_cast<unsigned char>(c) < 0x20)
            out += '?';
        else
            out += c;
    }
    return out + "'";
}

std::size_t editDistance(const std::string &a, const std::string &b)
{
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j)
        row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
    {
        std::size_t diagonal = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j)
        {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
            diagonal = up;
        }
    }
    return row[b.size()];
}

/// " (did you mean 'x'?)" when @p word is a near miss of one of @p choices, else "".
std::string didYouMean(const std::string &word, const std::vector<std::string> &choices)
{
    const std::string w = lower(word);
    std::string best;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    for (const std::string &c : choices)
    {
        const std::size_t d = editDistance(w, lower(c));
        if (d < bestDistance)
        {
            bestDistance = d;
            best = c;
        }
    }
    const std::size_t allowed = w.size() <= 4 ? 1 : 2;
    if (!best.empty() && bestDistance <= allowed)
        return " (did you mean '" + best + "'?)";
    return {};
}

std::string joinChoices(const std::vector<std::string> &choices)
{
    std::string out;
    for (std::size_t i = 0; i < choices.size(); ++i)
    {
        if (i > 0)
            out += i + 1 == choices.size() ? " or " : ", ";
        out += choices[i];
    }
    return out;
}

/// Parses a whole string as a decimal number (from_chars: no locale). nullopt when it is not one.
std::optional<double> parseDouble(std::string_view text, bool *outOfRange = nullptr)
{
    std::string_view s = text;
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    if (s.empty())
        return std::nullopt;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), value, std::chars_format::general);
    if (ptr != s.data() + s.size())
        return std::nullopt;
    if (ec == std::errc::result_out_of_range)
    {
        if (outOfRange != nullptr)
            *outOfRange = true;
        return std::nullopt;
    }
    if (ec != std::errc())
        return std::nullopt;
    return value;
}

/// YAML's spellings of infinity and not-a-number (and the bare words from_chars would accept).
bool isNonFiniteWord(const std::string &s)
{
    std::string w = lower(s);
    if (!w.empty() && (w[0] == '+' || w[0] == '-'))
        w.erase(0, 1);
    return w == ".inf" || w == ".nan" || w == "inf" || w == "nan" || w == "infinity";
}

// ---------------------------------------------------------------------------------------------------------
// Reading YAML with locations.

int lineOf(const YAML::Mark &m)
{
    return m.line >= 0 ? m.line + 1 : 0;
}
int columnOf(const YAML::Mark &m)
{
    return m.column >= 0 ? m.column + 1 : 0;
}

/// A node with the place it was written and its field path (`obstacles[2].box.size`).
struct Field
{
    YAML::Node node;
    YAML::Mark mark;
    std::string path;
};

std::string childPath(const std::string &parent, const std::string &key)
{
    return parent.empty() ? key : parent + "." + key;
}

/// What a node is, for "got ..." in messages.
std::string describe(const YAML::Node &node)
{
    if (!node.IsDefined() || node.IsNull())
        return "nothing";
    if (node.IsScalar())
        return quote(node.Scalar());
    if (node.IsMap())
        return "a mapping";
    // A short list of scalars is shown as written: "[40, 40]".
    if (node.size() <= 8)
    {
        std::string out = "[";
        for (std::size_t i = 0; i < node.size(); ++i)
        {
            if (!node[i].IsScalar())
                return "a list of " + std::to_string(node.size()) + " items";
            out += (i > 0 ? ", " : "") + node[i].Scalar();
        }
        return out + "]";
    }
    return "a list of " + std::to_string(node.size()) + " items";
}

/// State shared while parsing one scene file.
struct Context
{
    std::string source;
    SceneUnits units;
    bool point = false;  // point robot
    int pointDimension = 0;

    bool planar() const
    {
        return point && pointDimension == 2;
    }

    [[noreturn]] void fail(const YAML::Mark &mark, const std::string &path, const std::string &what) const
    {
        throw Error(formatLocation(source, lineOf(mark), columnOf(mark), path, what));
    }
    [[noreturn]] void fail(const Field &field, const std::string &what) const
    {
        fail(field.mark, field.path, what);
    }
};

/// A YAML mapping checked against the keys it may have: unknown keys (with a "did you mean"), duplicate keys
/// and non-scalar keys are refused when it is built, in file order.
class MapView
{
public:
    /// @p shapeKeys lists keys that name a shape; an unknown key holding a mapping is then reported as an
    /// unknown shape type rather than an unknown key.
    MapView(const Context &ctx, const Field &field, std::vector<std::string> allowed,
            const std::vector<std::string> &shapeKeys = {})
      : ctx_(ctx), field_(field)
    {
        if (!field.node.IsMap())
            ctx.fail(field, "expected a mapping, got " + describe(field.node));
        for (auto it = field.node.begin(); it != field.node.end(); ++it)
        {
            const YAML::Node key = it->first;
            if (!key.IsScalar())
                ctx.fail(key.Mark(), field.path, "keys must be plain words, got " + describe(key));
            const std::string &name = key.Scalar();
            if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
            {
                if (!shapeKeys.empty() && it->second.IsMap())
                    ctx.fail(key.Mark(), field.path,
                             "unknown obstacle type " + quote(name) + " (expected " + joinChoices(shapeKeys) + ")" +
                                 didYouMean(name, shapeKeys));
                ctx.fail(key.Mark(), field.path, "unknown key " + quote(name) + didYouMean(name, allowed));
            }
            for (const Entry &e : entries_)
                if (e.key == name)
                    ctx.fail(key.Mark(), field.path,
                             "duplicate key " + quote(name) + " (first at line " + std::to_string(lineOf(e.keyMark)) +
                                 ")");
            const YAML::Node value = it->second;
            const YAML::Mark mark = value.IsNull() ? key.Mark() : value.Mark();
            entries_.push_back({name, key.Mark(), Field{value, mark, childPath(field.path, name)}});
        }
    }

    const Field *find(const std::string &key) const
    {
        for (const Entry &e : entries_)
            if (e.key == key)
                return &e.value;
        return nullptr;
    }
    bool has(const std::string &key) const
    {
        return find(key) != nullptr;
    }
    std::optional<Field> get(const std::string &key) const
    {
        const Field *f = find(key);
        return f != nullptr ? std::optional<Field>(*f) : std::nullopt;
    }
    Field require(const std::string &key) const
    {
        if (const Field *f = find(key))
            return *f;
        ctx_.fail(field_, "missing required key " + quote(key));
    }
    const Field &self() const
    {
        return field_;
    }

private:
    struct Entry
    {
        std::string key;
        YAML::Mark keyMark;
        Field value;
    };
    const Context &ctx_;
    Field field_;
    std::vector<Entry> entries_;
};

double toSi(double value, Quantity q, const SceneUnits &units)
{
    switch (q)
    {
        case Quantity::Length:
            return lengthToSi(value, units.length);
        case Quantity::Angle:
            return angleToSi(value, units.angle);
        case Quantity::Plain:
            break;
    }
    return value;
}

double fromSi(double value, Quantity q, const SceneUnits &units)
{
    switch (q)
    {
        case Quantity::Length:
            return lengthFromSi(value, units.length);
        case Quantity::Angle:
            return angleFromSi(value, units.angle);
        case Quantity::Plain:
            break;
    }
    return value;
}

/// Reads one finite number and converts it to SI. Quoted scalars are strings, not numbers.
double readNumber(const Context &ctx, const Field &f, Quantity q)
{
    if (!f.node.IsScalar())
        ctx.fail(f, "expected a number, got " + describe(f.node));
    const std::string &text = f.node.Scalar();
    if (f.node.Tag() == "!")
        ctx.fail(f, "expected a number, got the quoted string " + quote(text));
    if (isNonFiniteWord(text))
        ctx.fail(f, "expected a finite number, got " + text);
    bool outOfRange = false;
    const std::optional<double> value = parseDouble(trim(text), &outOfRange);
    if (outOfRange)
        ctx.fail(f, "number " + quote(text) + " is out of range");
    if (!value)
        ctx.fail(f, "expected a number, got " + quote(text));
    const double si = toSi(*value, q, ctx.units);
    if (!std::isfinite(si))
        ctx.fail(f, "number " + quote(text) + " is out of range");
    if (q == Quantity::Length && std::abs(si) > kMaxSceneLength)
        ctx.fail(f, "length " + text + " " + lengthName(ctx.units.length) + " is too large (limit " +
                        std::to_string(static_cast<int>(kMaxSceneLength / 1000.0)) + " km)");
    if (q == Quantity::Angle && std::abs(si) > kMaxSceneAngle)
        ctx.fail(f, "angle " + text + " " + angleName(ctx.units.angle) + " is too large (limit " +
                        std::to_string(static_cast<int>(kMaxSceneAngle)) + " rad)");
    if (q == Quantity::Plain && std::abs(si) > kMaxPlain)
        ctx.fail(f, "number " + text + " is too large");
    return si;
}

enum class Sign
{
    Any,
    Positive,
    NonNegative
};

const char *signWord(Sign sign)
{
    switch (sign)
    {
        case Sign::Positive:
            return "positive ";
        case Sign::NonNegative:
            return "non-negative ";
        case Sign::Any:
            break;
    }
    return "";
}

bool signOk(double v, Sign sign)
{
    switch (sign)
    {
        case Sign::Positive:
            return v > 0.0;
        case Sign::NonNegative:
            return v >= 0.0;
        case Sign::Any:
            break;
    }
    return true;
}

double readScalarNumber(const Context &ctx, const Field &f, Quantity q, Sign sign)
{
    if (f.node.IsSequence() || f.node.IsMap() || f.node.IsNull())
        ctx.fail(f, std::string("expected a ") + signWord(sign) + "number, got " + describe(f.node));
    const double v = readNumber(ctx, f, q);
    if (!signOk(v, sign))
        ctx.fail(f, std::string("expected a ") + signWord(sign) + "number, got " + f.node.Scalar());
    return v;
}

/// Reads a list of numbers whose length is one of @p sizes ("expected 3 positive numbers, got [40, 0]").
std::vector<double> readNumbers(const Context &ctx, const Field &f, Quantity q,
                                std::initializer_list<std::size_t> sizes, Sign sign = Sign::Any,
                                const char *what = nullptr)
{
    std::string expected = "expected ";
    {
        std::size_t i = 0;
        for (std::size_t n : sizes)
        {
            if (i > 0)
                expected += i + 1 == sizes.size() ? " or " : ", ";
            expected += std::to_string(n);
            ++i;
        }
    }
    expected += std::string(" ") + signWord(sign) + "numbers";
    if (what != nullptr)
        expected += std::string(" (") + what + ")";
    if (!f.node.IsSequence())
        ctx.fail(f, expected + ", got " + describe(f.node));
    if (std::find(sizes.begin(), sizes.end(), f.node.size()) == sizes.end())
        ctx.fail(f, expected + ", got " + describe(f.node));
    std::vector<double> out;
    out.reserve(f.node.size());
    for (std::size_t i = 0; i < f.node.size(); ++i)
    {
        const YAML::Node element = f.node[i];
        const Field ef{element, element.IsNull() ? f.mark : element.Mark(), f.path + "[" + std::to_string(i) + "]"};
        if (!element.IsScalar())
            ctx.fail(ef, "expected a number, got " + describe(element));
        const double v = readNumber(ctx, ef, q);
        if (!signOk(v, sign))
            ctx.fail(element.Mark(), f.path, expected + ", got " + describe(f.node));
        out.push_back(v);
    }
    return out;
}

std::string readString(const Context &ctx, const Field &f)
{
    if (!f.node.IsScalar())
        ctx.fail(f, "expected a string, got " + describe(f.node));
    return f.node.Scalar();
}

std::string readName(const Context &ctx, const Field &f)
{
    std::string s = readString(ctx, f);
    if (trim(s).empty())
        ctx.fail(f, "must not be empty");
    if (s.find_first_of("\r\n") != std::string::npos)
        ctx.fail(f, "must be one line");
    return s;
}

long long readInteger(const Context &ctx, const Field &f, long long lo, long long hi)
{
    const std::string range = std::to_string(lo) + " to " + std::to_string(hi);
    if (!f.node.IsScalar() || f.node.Tag() == "!")
        ctx.fail(f, "expected an integer from " + range + ", got " + describe(f.node));
    const std::string text = trim(f.node.Scalar());
    long long v = 0;
    std::string_view s = text;
    if (!s.empty() && s.front() == '+')
        s.remove_prefix(1);
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || ptr != s.data() + s.size() || v < lo || v > hi)
        ctx.fail(f, "expected an integer from " + range + ", got " + quote(f.node.Scalar()));
    return v;
}

/// A point in the scene's space: 3 numbers, or 2 in a planar scene (z = 0). @p allowBoth also accepts 3 in
/// a planar scene (obstacle positions).
Eigen::Vector3d readPoint(const Context &ctx, const Field &f, bool allowBoth = false)
{
    std::vector<double> v;
    if (ctx.planar())
        v = allowBoth ? readNumbers(ctx, f, Quantity::Length, {2, 3}, Sign::Any, "x, y[, z]") :
                        readNumbers(ctx, f, Quantity::Length, {2}, Sign::Any, "x, y");
    else
        v = readNumbers(ctx, f, Quantity::Length, {3}, Sign::Any, "x, y, z");
    return {v[0], v[1], v.size() > 2 ? v[2] : 0.0};
}

SourceMark markOf(const Field &f)
{
    return SourceMark{lineOf(f.mark), columnOf(f.mark)};
}

// ---------------------------------------------------------------------------------------------------------
// Scene sections.

SceneUnits readUnits(const Context &ctx, const Field &f)
{
    SceneUnits units;
    const MapView map(ctx, f, {"length", "angle"});
    if (auto length = map.get("length"))
    {
        const std::string s = readString(ctx, *length);
        if (s == "mm")
            units.length = LengthUnit::Millimetre;
        else if (s == "cm")
            units.length = LengthUnit::Centimetre;
        else if (s == "m")
            units.length = LengthUnit::Metre;
        else
            ctx.fail(*length, "unknown length unit " + quote(s) + " (expected mm, cm or m)");
    }
    if (auto angle = map.get("angle"))
    {
        const std::string s = readString(ctx, *angle);
        if (s == "deg")
            units.angle = AngleUnit::Degree;
        else if (s == "rad")
            units.angle = AngleUnit::Radian;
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
    const MapView toolMap(ctx, *tool, {"position", "pitch", "roll"});
    ToolTarget t;
    t.position = readPoint(ctx, toolMap.require("position"));
    if (auto pitch = toolMap.get("pitch"))
        t.pitch = readScalarNumber(ctx, *pitch, Quantity::Angle, Sign::Any);
    if (auto roll = toolMap.get("roll"))
        t.roll = readScalarNumber(ctx, *roll, Quantity::Angle, Sign::Any);
    target.value = t;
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

/// Refuses deeply nested flow collections before yaml-cpp recurses into them; cheap and exact enough
/// (quotes and comments are skipped).
void checkNesting(const std::string &text, const std::string &source)
{
    int depth = 0;
    int line = 1;
    int column = 0;
    char quote = 0;
    bool comment = false;
    char previous = '\n';
    for (std::size_t i = 0; i < text.size(); ++i)
    {
        const char c = text[i];
        ++column;
        if (c == '\n')
        {
            ++line;
            column = 0;
            comment = false;
            previous = c;
            continue;
        }
        if (comment)
            continue;
        if (quote != 0)
        {
            if (quote == '"' && c == '\\')
            {
                ++i;
                ++column;
            }
            else if (c == quote)
                quote = 0;
            previous = c;
            continue;
        }
        if (c == '#' && std::isspace(static_cast<unsigned char>(previous)))
            comment = true;
        else if (c == '"' || c == '\'')
        {
            // A quote opens a quoted scalar only where a scalar can start.
            if (std::isspace(static_cast<unsigned char>(previous)) || previous == '[' || previous == '{' ||
                previous == ',' || previous == ':')
                quote = c;
        }
        else if (c == '[' || c == '{')
        {
            if (++depth > kMaxSceneNesting)
                throw Error(
                    formatLocation(source, line, column, "",
                                   "nesting deeper than " + std::to_string(kMaxSceneNesting) + " levels; refused"));
        }
        else if ((c == ']' || c == '}') && depth > 0)
            --depth;
        previous = c;
    }
}

/// Counts documents without building nodes (and marks where each starts).
class DocumentCounter : public YAML::EventHandler
{
public:
    std::vector<YAML::Mark> starts;
    void OnDocumentStart(const YAML::Mark &mark) override
    {
        starts.push_back(mark);
    }
    void OnDocumentEnd() override {}
    void OnNull(const YAML::Mark &, YAML::anchor_t) override {}
    void OnAlias(const YAML::Mark &, YAML::anchor_t) override {}
    void OnScalar(const YAML::Mark &, const std::string &, YAML::anchor_t, const std::string &) override {}
    void OnSequenceStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnSequenceEnd() override {}
    void OnMapStart(const YAML::Mark &, const std::string &, YAML::anchor_t, YAML::EmitterStyle::value) override {}
    void OnMapEnd() override {}
};

/// The one YAML document of a scene file. Not YAML::LoadAll: in yaml-cpp 0.7 a stray token such as a
/// top-level ',' makes every further document call "succeed" without consuming input, so LoadAll loops
/// until memory runs out (jbeder/yaml-cpp#1040, fixed upstream after 0.8 by #1319). Here at most three
/// documents are looked at, and a document that starts where the previous one did is that bug's signature.
YAML::Node loadSingleDocument(const std::string &text, const std::string &source)
{
    std::istringstream in(text);
    YAML::Parser parser(in);
    DocumentCounter counter;
    for (int i = 0; i < 3 && parser.HandleNextDocument(counter); ++i)
    {
    }
    const std::vector<YAML::Mark> &starts = counter.starts;
    for (std::size_t i = 1; i < starts.size(); ++i)
        if (starts[i].pos == starts[i - 1].pos)
        {
            const auto pos = static_cast<std::size_t>(std::max(0, starts[i].pos));
            const std::string what =
                pos < text.size() ? " " + quote(std::string_view(text).substr(pos, 1)) : std::string();
            throw Error(
                formatLocation(source, lineOf(starts[i]), columnOf(starts[i]), "", "invalid YAML: unexpected" + what));
        }
    if (starts.size() > 1)
        throw Error(
            formatLocation(source, lineOf(starts[1]), columnOf(starts[1]), "",
                           "expected one YAML document, found " + std::string(starts.size() > 2 ? "more" : "2")));
    return YAML::Load(text);
}

std::string stemOf(const std::string &sourceName)
{
    const std::string stem = std::filesystem::path(sourceName).stem().string();
    return stem.empty() ? std::string("scene") : stem;
}

// ---------------------------------------------------------------------------------------------------------
// Emitting.

/// Shortest decimal (fixed notation for ordinary magnitudes) of a file-unit value that converts back to
/// exactly @p si. Tries 1 to 17 significant digits, so `302.5` stays `302.5` although 0.3025 m * 1000 is
/// 302.49999999999994. fromSi() and toSi() each round, so the file value d that gave @p si may be a few
/// doubles away from fromSi(si): the neighbours are tried too. A value computed in SI (a GUI edit) may have
/// no file value that converts back exactly (x mm reads as x / 1000 m, and not every double is such a
/// quotient): it is written as the nearest 17-digit value, which reads back within one ulp and is exact from
/// then on.
std::string formatNumber(double si, Quantity q, const SceneUnits &units)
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
            if (toSi(*rounded, q, units) == si)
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
    explicit Emitter(const Scene &scene) : scene_(scene), units_(scene.units), planar_(scene.planar()) {}

    std::string length(double v) const
    {
        return formatNumber(v, Quantity::Length, units_);
    }
    std::string angle(double v) const
    {
        return formatNumber(v, Quantity::Angle, units_);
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

    std::string run() const
    {
        std::string out;
        out += "name: " + yamlString(scene_.name) + "\n";
        if (!scene_.description.empty())
        {
            const std::string d = yamlDescription(scene_.description);
            out += "description: " + d + (d.back() == '\n' ? "" : "\n");  // a literal block ends its own line
        }
        out +=
            std::string("units: {length: ") + lengthName(units_.length) + ", angle: " + angleName(units_.angle) + "}\n";
        out += "robot: " + robot() + "\n";
        if (scene_.bounds)
            out += "bounds: {min: " + point(scene_.bounds->min) + ", max: " + point(scene_.bounds->max) + "}\n";
        if (scene_.obstacles.empty())
            out += "obstacles: []\n";
        else
        {
            out += "obstacles:\n";
            for (const SceneObstacle &o : scene_.obstacles)
                out += "  - " + obstacle(o) + "\n";
        }
        if (scene_.start)
            out += "start: " + target(*scene_.start) + "\n";
        if (scene_.goal)
            out += "goal: " + target(*scene_.goal) + "\n";
        if (scene_.bezier)
        {
            out += "bezier: {control_points: [";
            for (std::size_t i = 0; i < scene_.bezier->controlPoints.size(); ++i)
                out += (i > 0 ? ", " : "") + point(scene_.bezier->controlPoints[i]);
            out += "]}\n";
        }
        const std::string planning = planningSettings();
        if (!planning.empty())
            out += "planning: {" + planning + "}\n";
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
            return "{urdf: " + yamlString(r->urdf) + ", tool_link: " + yamlString(r->toolLink) + "}";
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

    std::string target(const SceneTarget &t) const
    {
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
};

// ---------------------------------------------------------------------------------------------------------
// Files.

/// Reads a whole text file with the size limit; errors name @p file.
std::string readInputText(const std::filesystem::path &file, const char *what)
{
    const std::string name = file.string();
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status))
        throw Error(formatLocation(name, 0, 0, "", std::string("cannot open ") + what + ": no such file"));
    if (std::filesystem::is_directory(status))
        throw Error(formatLocation(name, 0, 0, "", std::string("cannot open ") + what + ": is a directory"));
    // A FIFO or device would block the open or never end: only regular files (or links to them) are read.
    if (!std::filesystem::is_regular_file(status))
        throw Error(formatLocation(name, 0, 0, "", std::string("cannot open ") + what + ": not a regular file"));
    std::ifstream in(file, std::ios::binary);
    if (!in)
        throw Error(formatLocation(name, 0, 0, "", std::string("cannot open ") + what + ": " + std::strerror(errno)));
    std::string text;
    std::array<char, 65536> buf{};
    while (in)
    {
        in.read(buf.data(), buf.size());
        text.append(buf.data(), static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxSceneFileBytes)
            throw Error(formatLocation(name, 0, 0, "",
                                       std::string(what) + " is too large (over " +
                                           std::to_string(kMaxSceneFileBytes / (1024 * 1024)) + " MiB); refused"));
    }
    if (in.bad())
        throw Error(formatLocation(name, 0, 0, "", std::string("cannot read ") + what + ": " + std::strerror(errno)));
    // Text formats only: a NUL byte means binary data, which would otherwise be echoed into error messages.
    if (const auto nul = text.find('\0'); nul != std::string::npos)
        throw Error(formatLocation(name, 0, 0, "",
                                   std::string("not a text file (NUL byte at offset ") + std::to_string(nul) +
                                       "); expected a " + what));
    return text;
}

// ---------------------------------------------------------------------------------------------------------
// MoveIt `.scene` text.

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

}  // namespace

std::string readTextFile(const std::filesystem::path &file, const char *what)
{
    return readInputText(file, what);
}

// -------------------------------------------------------------------------------------------------------------
// Public functions.

Scene parseScene(const std::string &yamlText, const std::string &sourceName, const std::filesystem::path &baseDir)
{
    if (yamlText.size() > kMaxSceneFileBytes)
        throw Error(formatLocation(sourceName, 0, 0, "",
                                   "scene file is too large (over " +
                                       std::to_string(kMaxSceneFileBytes / (1024 * 1024)) + " MiB); refused"));
    checkNesting(yamlText, sourceName);

    YAML::Node root;
    try
    {
        root = loadSingleDocument(yamlText, sourceName);
    }
    catch (const YAML::DeepRecursion &e)
    {
        throw Error(formatLocation(sourceName, lineOf(e.mark), columnOf(e.mark), "",
                                   "nesting deeper than " + std::to_string(e.depth()) + " levels; refused"));
    }
    catch (const YAML::ParserException &e)
    {
        throw Error(formatLocation(sourceName, lineOf(e.mark), columnOf(e.mark), "", "invalid YAML: " + e.msg));
    }
    catch (const YAML::Exception &e)
    {
        throw Error(formatLocation(sourceName, lineOf(e.mark), columnOf(e.mark), "", "invalid YAML: " + e.msg));
    }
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
        scene.name = map.has("name") ? readName(ctx, *map.find("name")) : stemOf(sourceName);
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
    const std::string text = readInputText(file, "scene file");
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::absolute(file, ec).parent_path();
    if (ec)
        dir = file.parent_path();
    return parseScene(text, file.string(), dir.lexically_normal());
}

std::string emitScene(const Scene &scene)
{
    return Emitter(scene).run();
}

void saveScene(const Scene &scene, const std::filesystem::path &file)
{
    saveScene(scene, file, {});
}

void saveScene(const Scene &scene, const std::filesystem::path &file, const SceneFileWriter &writer)
{
    const std::string name = file.string();
    std::error_code ec;
    std::filesystem::path dir = file.parent_path();
    if (dir.empty())
        dir = ".";
    std::filesystem::path absDir = std::filesystem::absolute(dir, ec).lexically_normal();
    if (ec)
        absDir = dir;

    // A relative URDF path stays valid when the scene is saved somewhere else.
    Scene copy = scene;
    if (auto *r = std::get_if<UrdfRobot>(&copy.robot.model))
    {
        const std::filesystem::path written(r->urdf);
        const std::filesystem::path oldBase = scene.baseDir.lexically_normal();
        if (!r->urdf.empty() && written.is_relative() && !r->urdfPath.empty() && r->urdfPath.is_absolute() &&
            oldBase != absDir)
        {
            const std::filesystem::path rel = r->urdfPath.lexically_relative(absDir);
            if (!rel.empty())
                r->urdf = rel.generic_string();
        }
    }
    writeFileAtomically(file, emitScene(copy), writer);
}

Scene importMoveItScene(const std::filesystem::path &file)
{
    const std::string source = file.string();
    const std::string text = readInputText(file, "MoveIt scene file");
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
        scene.name = stemOf(source);
    const bool newFormat = in.usesNewFormat();

    struct Imported
    {
        std::string object;
        std::vector<SceneObstacle> obstacles;
    };
    std::vector<Imported> objects;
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
        // MoveIt writes "* name"; "*name" is accepted too.
        std::string object = trim(marker->text.substr(1) + " " + in.restOfLine());
        if (object.empty())
            in.fail(marker->line, marker->column, "", "object name missing after '*'");
        if (object.find('\r') != std::string::npos)
            in.fail(marker->line, marker->column, "", "object name " + quote(object) + " holds a carriage return");
        const std::string field = object;

        Eigen::Isometry3d objectPose = Eigen::Isometry3d::Identity();
        if (newFormat)
            objectPose = readMoveItPose(in, field + ".pose");
        const std::size_t shapes = in.count(field, "the number of shapes", kMaxMoveItShapes);
        Imported imported{object, {}};
        for (std::size_t i = 0; i < shapes; ++i)
        {
            const std::string shapeField = field + ".shapes[" + std::to_string(i) + "]";
            const auto type = in.require(shapeField, "a shape type (box, sphere or cylinder)");
            SceneObstacle o;
            o.mark = SourceMark{marker->line, marker->column};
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
            else if (type.text == "cone" || type.text == "mesh" || type.text == "plane" || type.text == "octree")
                in.fail(type.line, type.column, shapeField,
                        "shape type " + quote(type.text) + " is not supported (only box, sphere and cylinder)");
            else
                in.fail(type.line, type.column, shapeField,
                        "unknown shape type " + quote(type.text) + " (expected box, sphere or cylinder)");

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
            imported.obstacles.push_back(std::move(o));
        }
        if (newFormat)
        {
            const std::size_t subframes = in.count(field, "the number of subframes", kMaxMoveItShapes);
            for (std::size_t i = 0; i < subframes; ++i)
            {
                in.require(field + ".subframes", "a subframe name");
                readMoveItPose(in, field + ".subframes[" + std::to_string(i) + "]");
            }
        }
        if (imported.obstacles.empty())
            continue;  // MoveIt only moves an existing object when it has no shapes
        for (std::size_t i = 0; i < imported.obstacles.size(); ++i)
            imported.obstacles[i].name = imported.obstacles.size() == 1 ? object : object + "_" + std::to_string(i + 1);
        // A later object with the same name replaces the earlier one, as in MoveIt.
        objects.erase(
            std::remove_if(objects.begin(), objects.end(), [&](const Imported &o) { return o.object == object; }),
            objects.end());
        objects.push_back(std::move(imported));
    }
    if (const auto extra = in.next())
        in.fail(extra->line, extra->column, "", "unexpected text after the closing '.': " + quote(extra->text));

    std::map<std::string, std::string> owner;
    for (const Imported &object : objects)
        for (const SceneObstacle &o : object.obstacles)
        {
            const auto [it, inserted] = owner.emplace(o.name, object.object);
            if (!inserted)
                throw Error(
                    formatLocation(source, o.mark.line, o.mark.column, object.object,
                                   "obstacle name " + quote(o.name) + " clashes with object " + quote(it->second)));
            scene.obstacles.push_back(o);
        }
    return scene;
}

std::string sceneLocation(const Scene &scene, const SourceMark &mark, const std::string &field, const std::string &what)
{
    return formatLocation(scene.sourceName, mark.line, mark.column, field, what);
}

Eigen::Matrix3d rpyToRotation(const Eigen::Vector3d &rpy)
{
    return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d &r)
{
    // atan2 forms rather than asin: accurate near pitch = ±90°.
    const double pitch = std::atan2(-r(2, 0), std::hypot(r(0, 0), r(1, 0)));
    if (std::hypot(r(2, 1), r(2, 2)) < 1e-12)
        return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};  // gimbal lock: put all of the turn in yaw
    return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Eigen::Isometry3d obstaclePose(const SceneObstacle &obstacle)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = obstacle.position;
    pose.linear() = rpyToRotation(obstacle.rpy);
    return pose;
}

WallBox wallBox(const WallShape &wall, double planarHeight)
{
    const Eigen::Vector2d d = wall.to - wall.from;
    const Eigen::Vector2d centre = 0.5 * (wall.from + wall.to);
    WallBox box;
    const bool planar = wall.height == 0.0;
    box.size = {d.norm() + wall.thickness, wall.thickness, planar ? planarHeight : wall.height};
    box.pose.translation() = Eigen::Vector3d(centre.x(), centre.y(), planar ? 0.0 : 0.5 * wall.height);
    box.pose.linear() = Eigen::AngleAxisd(std::atan2(d.y(), d.x()), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return box;
}

std::vector<Obstacle> collisionObstacles(const Scene &scene)
{
    std::vector<Obstacle> out;
    out.reserve(scene.obstacles.size());
    for (const SceneObstacle &o : scene.obstacles)
    {
        Obstacle c;
        c.name = o.name;
        c.pose = obstaclePose(o);
        if (const auto *b = std::get_if<BoxShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Box;
            c.shape.size = b->size;
        }
        else if (const auto *s = std::get_if<SphereShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Sphere;
            c.shape.radius = s->radius;
        }
        else if (const auto *cy = std::get_if<CylinderShape>(&o.geometry))
        {
            c.shape.type = ShapeType::Cylinder;
            c.shape.radius = cy->radius;
            c.shape.length = cy->length;
        }
        else
        {
            const WallBox w = wallBox(std::get<WallShape>(o.geometry));
            c.shape.type = ShapeType::Box;
            c.shape.size = w.size;
            c.pose = c.pose * w.pose;
        }
        out.push_back(std::move(c));
    }
    return out;
}

}  // namespace pathlab::core
