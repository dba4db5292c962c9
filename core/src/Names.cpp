#include "pathlab/core/Names.h"

#include <cstdint>
#include <cstdio>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

/// Length of the UTF-8 sequence at @p s[i] (1-4), or 0 when it is not a well-formed one (overlong forms,
/// surrogates and code points above U+10FFFF are not). Sets @p codePoint.
std::size_t utf8Sequence(std::string_view s, std::size_t i, std::uint32_t &codePoint)
{
    const auto byte = [&](std::size_t k)
    {
        return static_cast<unsigned char>(s[k]);
    };
    const unsigned char b = byte(i);
    std::size_t n = 0;
    std::uint32_t min = 0;
    if (b < 0x80)
    {
        codePoint = b;
        return 1;
    }
    if ((b & 0xE0) == 0xC0)
    {
        n = 2;
        min = 0x80;
        codePoint = b & 0x1F;
    }
    else if ((b & 0xF0) == 0xE0)
    {
        n = 3;
        min = 0x800;
        codePoint = b & 0x0F;
    }
    else if ((b & 0xF8) == 0xF0)
    {
        n = 4;
        min = 0x10000;
        codePoint = b & 0x07;
    }
    else
        return 0;
    if (i + n > s.size())
        return 0;
    for (std::size_t k = 1; k < n; ++k)
    {
        if ((byte(i + k) & 0xC0) != 0x80)
            return 0;
        codePoint = (codePoint << 6) | (byte(i + k) & 0x3F);
    }
    if (codePoint < min || codePoint > 0x10FFFF || (codePoint >= 0xD800 && codePoint <= 0xDFFF))
        return 0;
    return n;
}

bool isControl(std::uint32_t codePoint)
{
    return codePoint < 0x20 || codePoint == 0x7F || (codePoint >= 0x80 && codePoint <= 0x9F);
}

std::string hexByte(unsigned char b)
{
    char text[8];
    std::snprintf(text, sizeof text, "\\x%02x", b);
    return text;
}

/// "a control character (\x1b) at byte 2"
std::string describeControl(std::string_view name, std::size_t at, std::size_t length)
{
    std::string bytes;
    for (std::size_t k = 0; k < length; ++k)
        bytes += hexByte(static_cast<unsigned char>(name[at + k]));
    const char *what = name[at] == '\0'                     ? "a NUL byte" :
                       name[at] == '\n' || name[at] == '\r' ? "a line break" :
                       name[at] == '\x1b'                   ? "an escape character (terminal control sequence)" :
                                                              "a control character";
    return std::string("holds ") + what + " (" + bytes + ") at byte " + std::to_string(at + 1);
}

}  // namespace

std::string printableNameProblem(std::string_view name)
{
    if (name.find_first_not_of(" \t") == std::string_view::npos)
        return "must not be empty";
    if (name.size() > kMaxNameBytes)
        return "is " + std::to_string(name.size()) + " bytes long (at most " + std::to_string(kMaxNameBytes) + ")";
    for (std::size_t i = 0; i < name.size();)
    {
        std::uint32_t codePoint = 0;
        const std::size_t n = utf8Sequence(name, i, codePoint);
        if (n == 0)
            return "is not UTF-8 text (byte " + std::to_string(i + 1) + " is " +
                   hexByte(static_cast<unsigned char>(name[i])) + ")";
        if (isControl(codePoint))
            return describeControl(name, i, n);
        i += n;
    }
    return {};
}

std::string fileNameProblem(std::string_view name)
{
    if (std::string problem = printableNameProblem(name); !problem.empty())
        return problem;
    if (const auto at = name.find_first_of("/\\"); at != std::string_view::npos)
        return std::string("holds a path separator ('") + name[at] + "'); output files are named after it";
    if (name == "." || name == "..")
        return "must not be '.' or '..'; output files are named after it";
    return {};
}

std::string plannerLabelProblem(std::string_view label)
{
    if (std::string problem = fileNameProblem(label); !problem.empty())
        return problem;
    if (const auto at = label.find_first_of("#=,;"); at != std::string_view::npos)
        return std::string("holds '") + label[at] + "', which comparison files and --planners lists use themselves";
    if (label.front() == '[')
        return "starts with '[', which starts a section in comparison files";
    return {};
}

std::filesystem::path fileInFolder(const std::filesystem::path &folder, std::string_view name, std::string_view suffix)
{
    if (std::string problem = fileNameProblem(name); !problem.empty())
        throw Error("cannot name a file in " + folder.string() + " after '" + terminalSafe(name) + "': it " + problem);
    if (suffix.find_first_of("/\\") != std::string_view::npos || suffix.find('\0') != std::string_view::npos)
        throw Error("cannot name a file in " + folder.string() + " with the suffix '" + terminalSafe(suffix) + "'");
    std::string file(name);
    file.append(suffix);
    return folder / file;
}

std::string terminalSafe(std::string_view text, bool keepLineBreaks)
{
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();)
    {
        std::uint32_t codePoint = 0;
        const std::size_t n = utf8Sequence(text, i, codePoint);
        const bool kept =
            n > 0 && (!isControl(codePoint) || codePoint == '\t' || (keepLineBreaks && codePoint == '\n'));
        if (kept)
            out.append(text.substr(i, n));
        else
            for (std::size_t k = 0; k < (n == 0 ? 1 : n); ++k)
                out += hexByte(static_cast<unsigned char>(text[i + k]));
        i += n == 0 ? 1 : n;
    }
    return out;
}

}  // namespace pathlab::core
