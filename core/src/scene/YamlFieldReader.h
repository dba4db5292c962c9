#pragma once
// The located-YAML field reader the scene schema is built on: a node with its place and field path
// (`obstacles[2].box.size`), a mapping checked against its allowed keys ("did you mean"), and readers of
// numbers (converted to SI, range-checked), lists, strings, names, integers and points that fail with
// "file:line:column: field: what". Schema-free: SceneReader.cpp says which fields a scene has.

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "SceneQuantity.h"
#include "YamlDocument.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/PackagePath.h"
#include "pathlab/core/Scene.h"

namespace pathlab::core::detail
{

/// A node with the place it was written and its field path (`obstacles[2].box.size`).
struct Field
{
    YAML::Node node;
    YAML::Mark mark;
    std::string path;
};

/// `parent.key` (or `key` at the top level).
std::string childPath(const std::string &parent, const std::string &key);

/// What a node is, for "got ..." in messages.
std::string describe(const YAML::Node &node);

/// State shared while parsing one scene file.
struct Context
{
    std::string source;
    SceneUnits units;
    bool point = false;  // point robot
    int pointDimension = 0;
    /// Where `package://` and relative file names in the scene are found (the scene's `packages:` first).
    PackagePath packages;
    std::filesystem::path baseDir;  // the scene file's folder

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
            const std::vector<std::string> &shapeKeys = {});

    const Field *find(const std::string &key) const;
    bool has(const std::string &key) const
    {
        return find(key) != nullptr;
    }
    std::optional<Field> get(const std::string &key) const;
    Field require(const std::string &key) const;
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

/// Reads one finite number and converts it to SI. Quoted scalars are strings, not numbers.
double readNumber(const Context &ctx, const Field &f, Quantity q);

/// Reads one number (not a list, mapping or nothing) with the sign @p sign demands.
double readScalarNumber(const Context &ctx, const Field &f, Quantity q, Sign sign);

/// Reads a list of numbers whose length is one of @p sizes ("expected 3 positive numbers, got [40, 0]").
std::vector<double> readNumbers(const Context &ctx, const Field &f, Quantity q,
                                std::initializer_list<std::size_t> sizes, Sign sign = Sign::Any,
                                const char *what = nullptr);

/// Reads a scalar as text.
std::string readString(const Context &ctx, const Field &f);

/// Reads a one-line, non-blank name.
std::string readName(const Context &ctx, const Field &f);

/// Reads a name PathLab prints (obstacles, planners): readName() and printableNameProblem() (Names.h), so no
/// control character, escape sequence or NUL reaches a terminal.
std::string readPrintableName(const Context &ctx, const Field &f);

/// Reads a name output files are named after (the scene's name): readName() and fileNameProblem() (Names.h).
std::string readFileName(const Context &ctx, const Field &f);

/// Reads `true` or `false`.
bool readBool(const Context &ctx, const Field &f);

/// Reads an integer in [lo, hi].
long long readInteger(const Context &ctx, const Field &f, long long lo, long long hi);

/// A point in the scene's space: 3 numbers, or 2 in a planar scene (z = 0). @p allowBoth also accepts 3 in
/// a planar scene (obstacle positions).
Eigen::Vector3d readPoint(const Context &ctx, const Field &f, bool allowBoth = false);

/// Where @p f was written.
SourceMark markOf(const Field &f);

}  // namespace pathlab::core::detail
