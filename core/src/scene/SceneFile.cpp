#include "SceneFile.h"

#include <array>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

std::string readTextFile(const std::filesystem::path &file, const char *what)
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

std::string sceneLocation(const Scene &scene, const SourceMark &mark, const std::string &field, const std::string &what)
{
    return formatLocation(scene.sourceName, mark.line, mark.column, field, what);
}

namespace detail
{

std::string defaultSceneName(const std::string &sourceName)
{
    // The file's stem, made a valid scene name (Names.h): control characters and backslashes become '_', and a
    // stem that is still not one (not UTF-8, '..') gives "scene".
    std::string stem = std::filesystem::path(sourceName).stem().string().substr(0, kMaxNameBytes);
    for (char &c : stem)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f || c == '\\')
            c = '_';
    return fileNameProblem(stem).empty() ? stem : std::string("scene");
}

}  // namespace detail

}  // namespace pathlab::core
