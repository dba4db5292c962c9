#pragma once
/// @file
/// Atomic file replacement: nothing a user saved is lost if a write fails half-way.

#include <filesystem>
#include <functional>
#include <string_view>

namespace pathlab::core {

/// Writes @p bytes to the open file descriptor @p fd; throws on failure. Replaceable for tests.
using FileWriter = std::function<void(int fd, std::string_view bytes)>;

/// Writes @p bytes to a temporary file beside @p file, fsyncs it, renames it over @p file and fsyncs the
/// folder. On any failure the previous @p file is intact, the temporary file is removed, and Error is thrown
/// naming @p file and the reason. @p writer (default: a loop over write(2)) lets tests inject failures.
void writeFileAtomically(const std::filesystem::path &file, std::string_view bytes, const FileWriter &writer = {});

}  // namespace pathlab::core
