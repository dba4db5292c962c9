#include "FileChunks.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "pathlab/core/Error.h"

namespace pathlab::core::detail
{

void readChunks(int fd, const std::string &failure, const std::function<void(std::string_view)> &consume)
{
    char buffer[65536];
    while (true)
    {
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
        {
            const std::string why = std::strerror(errno);
            ::close(fd);
            throw Error(failure + ": " + why);
        }
        if (n == 0)
            return;
        consume(std::string_view(buffer, static_cast<std::size_t>(n)));
    }
}

}  // namespace pathlab::core::detail
