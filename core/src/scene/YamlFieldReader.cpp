#include "YamlFieldReader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>

#include "../TextHelpers.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/Units.h"

namespace pathlab::core::detail
{

namespace
{

constexpr double kMaxPlain = 1.0e9;  // unitless numbers (time limit, colour, resolution)

}  // namespace

std::string childPath(const std::string &parent, const std::string &key)
{
    return parent.empty() ? key : parent + "." + key;
}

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

MapView::MapView(const Context &ctx, const Field &field, std::vector<std::string> allowed,
                 const std::vector<std::string> &shapeKeys)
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
                         "duplicate key " + quote(name) + " (first at line " + std::to_string(lineOf(e.keyMark)) + ")");
        const YAML::Node value = it->second;
        const YAML::Mark mark = value.IsNull() ? key.Mark() : value.Mark();
        entries_.push_back({name, key.Mark(), Field{value, mark, childPath(field.path, name)}});
    }
}

const Field *MapView::find(const std::string &key) const
{
    for (const Entry &e : entries_)
        if (e.key == key)
            return &e.value;
    return nullptr;
}

std::optional<Field> MapView::get(const std::string &key) const
{
    const Field *f = find(key);
    return f != nullptr ? std::optional<Field>(*f) : std::nullopt;
}

Field MapView::require(const std::string &key) const
{
    if (const Field *f = find(key))
        return *f;
    ctx_.fail(field_, "missing required key " + quote(key));
}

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
        ctx.fail(f, "length " + text + " " + lengthUnitName(ctx.units.length) + " is too large (limit " +
                        std::to_string(static_cast<int>(kMaxSceneLength / 1000.0)) + " km)");
    if (q == Quantity::Angle && std::abs(si) > kMaxSceneAngle)
        ctx.fail(f, "angle " + text + " " + angleUnitName(ctx.units.angle) + " is too large (limit " +
                        std::to_string(static_cast<int>(kMaxSceneAngle)) + " rad)");
    if (q == Quantity::Plain && std::abs(si) > kMaxPlain)
        ctx.fail(f, "number " + text + " is too large");
    return si;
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

std::vector<double> readNumbers(const Context &ctx, const Field &f, Quantity q,
                                std::initializer_list<std::size_t> sizes, Sign sign, const char *what)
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

std::string readPrintableName(const Context &ctx, const Field &f)
{
    std::string s = readString(ctx, f);
    if (const std::string problem = printableNameProblem(s); !problem.empty())
        ctx.fail(f, quote(s) + " " + problem);
    return s;
}

std::string readFileName(const Context &ctx, const Field &f)
{
    std::string s = readString(ctx, f);
    if (const std::string problem = fileNameProblem(s); !problem.empty())
        ctx.fail(f, quote(s) + " " + problem);
    return s;
}

bool readBool(const Context &ctx, const Field &f)
{
    if (f.node.IsScalar() && f.node.Tag() != "!")
    {
        const std::string text = trim(f.node.Scalar());
        if (text == "true")
            return true;
        if (text == "false")
            return false;
    }
    ctx.fail(f, "expected true or false, got " + describe(f.node));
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

Eigen::Vector3d readPoint(const Context &ctx, const Field &f, bool allowBoth)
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

}  // namespace pathlab::core::detail
