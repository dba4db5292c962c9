#pragma once
// Reading an open file to its end in chunks, for the readers that must not block on or trust what they open
// (run records, content hashes). Private to pathlab_core.

#include <functional>
#include <string>
#include <string_view>

namespace pathlab::core::detail
{

/// Reads @p fd to its end, 64 KiB at a time, handing each chunk to @p consume; an interrupted read is retried.
/// On a read error @p fd is closed and Error(@p failure + ": " + the system's reason) is thrown; otherwise the
/// caller closes it.
void readChunks(int fd, const std::string &failure, const std::function<void(std::string_view)> &consume);

}  // namespace pathlab::core::detail
