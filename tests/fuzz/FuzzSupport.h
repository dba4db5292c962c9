#pragma once
// Shared by the libFuzzer harnesses: the contract every reader must keep for any input.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

#include "pathlab/core/Error.h"

namespace pathlab::fuzz
{

/// Runs @p read on the input. pathlab::core::Error is the readers' documented way to refuse bad input; any
/// other exception escaping is a finding (abort, so libFuzzer saves the input), as are crashes, hangs
/// (-timeout) and memory blow-ups (-rss_limit_mb), which libFuzzer and the sanitizers catch themselves.
template <typename Read>
void expectOnlyErrors(Read &&read)
{
    try
    {
        read();
    }
    catch (const pathlab::core::Error &e)
    {
        // An error message must say something: an empty one is a finding too.
        if (std::string(e.what()).empty())
        {
            std::fprintf(stderr, "pathlab fuzz: pathlab::core::Error with an empty message\n");
            std::abort();
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "pathlab fuzz: escaped exception that is not pathlab::core::Error: %s\n", e.what());
        std::abort();
    }
}

/// The readers under test take a path: the input goes to a file of this process's own, rewritten per run.
inline std::filesystem::path inputFile(const char *extension)
{
    static const std::filesystem::path dir = []
    {
        std::filesystem::path d =
            std::filesystem::temp_directory_path() / ("pathlab-fuzz-" + std::to_string(static_cast<long>(::getpid())));
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir / (std::string("input") + extension);
}

inline std::filesystem::path writeInput(const std::uint8_t *data, std::size_t size, const char *extension)
{
    const std::filesystem::path file = inputFile(extension);
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out)
    {
        std::fprintf(stderr, "pathlab fuzz: cannot write %s\n", file.c_str());
        std::abort();
    }
    return file;
}

}  // namespace pathlab::fuzz
