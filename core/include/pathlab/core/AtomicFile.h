#pragma once
/// @file
/// Atomic file replacement: nothing a user saved is lost if a write fails half-way.

#include <filesystem>
#include <functional>
#include <string_view>

namespace pathlab::core
{

/// Writes @p bytes to the open file descriptor @p fd; throws on failure. Replaceable for tests.
using FileWriter = std::function<void(int fd, std::string_view bytes)>;

/// Writes @p bytes to a temporary file beside @p file (created exclusively, mode 0600), fsyncs it, renames it
/// over @p file and fsyncs the folder. On any failure the previous @p file is intact, the temporary file is
/// removed, and Error is thrown naming @p file and the reason. @p writer (default: a loop over write(2)) lets
/// tests inject failures.
///
/// What is replaced: @p file must be absent or a regular file; a folder, FIFO, device or socket there is
/// refused with an Error, never replaced. A symbolic link is followed: the file it points to is replaced (in
/// that file's folder) and the link stays, as editors do; a link to anything but a regular file, or to nothing
/// in a missing folder, is refused the same way. The result keeps a replaced file's permission bits (not its
/// set-id or sticky bits); a new file gets 0666 minus the process's umask.
void writeFileAtomically(const std::filesystem::path &file, std::string_view bytes, const FileWriter &writer = {});

/// The steps of writeFileAtomically(), in order.
enum class AtomicStep
{
    Create,  ///< mkstemp() of the temporary file
    Write,
    Sync,  ///< fsync() of the temporary file
    Close,
    Rename  ///< rename() over the target
};
/// Called before each step; throwing from it fails the save at that step as a failing system call would
/// (tests prove the previous file survives a failure at every point).
using AtomicFaultHook = std::function<void(AtomicStep)>;
void writeFileAtomically(const std::filesystem::path &file, std::string_view bytes, const FileWriter &writer,
                         const AtomicFaultHook &fault);

}  // namespace pathlab::core
