#include "pathlab/core/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>
#include <vector>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

void writeAll(int fd, std::string_view bytes)
{
    while (!bytes.empty())
    {
        ssize_t n = ::write(fd, bytes.data(), bytes.size());
        if (n < 0)
        {
            if (errno == EINTR)
                continue;
            throw Error(std::strerror(errno));
        }
        bytes.remove_prefix(static_cast<std::size_t>(n));
    }
}

}  // namespace

void writeFileAtomically(const std::filesystem::path &file, std::string_view bytes, const FileWriter &writer)
{
    writeFileAtomically(file, bytes, writer, {});
}

void writeFileAtomically(const std::filesystem::path &file, std::string_view bytes, const FileWriter &writer,
                         const AtomicFaultHook &fault)
{
    auto step = [&fault](AtomicStep s)
    {
        if (fault)
            fault(s);
    };
    const std::filesystem::path folder = file.has_parent_path() ? file.parent_path() : std::filesystem::path(".");
    std::string hidden = ".";  // built with append: GCC 12 warns falsely (-Wrestrict) on "." + string
    hidden.append(file.filename().string()).append(".tmp-XXXXXX");
    std::string pattern = (folder / hidden).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    try
    {
        step(AtomicStep::Create);
    }
    catch (const std::exception &e)
    {
        throw Error(file.string() + ": cannot write: " + e.what());
    }
    int fd = ::mkstemp(name.data());
    if (fd < 0)
        throw Error(file.string() + ": cannot write: " + std::strerror(errno));
    const std::string temp(name.data());
    try
    {
        step(AtomicStep::Write);
        if (writer)
            writer(fd, bytes);
        else
            writeAll(fd, bytes);
        step(AtomicStep::Sync);
        if (::fsync(fd) != 0)
            throw Error(std::strerror(errno));
        // mkstemp creates 0600: keep the replaced file's permissions, or use the usual 0644 for a new one.
        struct stat previous
        {
        };
        ::fchmod(fd, ::stat(file.c_str(), &previous) == 0 ? (previous.st_mode & 07777) : 0644);
        step(AtomicStep::Close);
        if (::close(fd) != 0)
        {
            fd = -1;
            throw Error(std::strerror(errno));
        }
        fd = -1;
        step(AtomicStep::Rename);
        if (::rename(temp.c_str(), file.c_str()) != 0)
            throw Error(std::strerror(errno));
    }
    catch (const std::exception &e)
    {
        if (fd >= 0)
            ::close(fd);
        ::unlink(temp.c_str());
        throw Error(file.string() + ": save failed, previous file left intact: " + e.what());
    }
    int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
    if (dir >= 0)
    {
        ::fsync(dir);  // make the rename itself durable
        ::close(dir);
    }
}

}  // namespace pathlab::core
