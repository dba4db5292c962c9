#include "pathlab/core/AtomicFile.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

/// The process's file mode creation mask, read without changing it (umask(2) can only be read by setting it,
/// which races with other threads creating files).
mode_t currentUmask()
{
    if (FILE *status = std::fopen("/proc/self/status", "r"))
    {
        char line[256];
        unsigned mask = 0;
        bool found = false;
        while (!found && std::fgets(line, sizeof line, status))
            found = std::sscanf(line, "Umask: %o", &mask) == 1;
        std::fclose(status);
        if (found)
            return static_cast<mode_t>(mask);
    }
    return 022;
}

const char *kindOf(mode_t mode)
{
    if (S_ISDIR(mode))
        return "a folder";
    if (S_ISFIFO(mode))
        return "a FIFO";
    if (S_ISCHR(mode))
        return "a character device";
    if (S_ISBLK(mode))
        return "a block device";
    if (S_ISSOCK(mode))
        return "a socket";
    return "not a regular file";
}

/// The file a save replaces: @p file itself, or, when it is a symbolic link, the file the link points to (the
/// link stays a link, as editors do). What is there must be absent or a regular file: a device, a FIFO or a
/// folder is never replaced by a regular file. Returns the path to write and the permission bits the result
/// gets: those of the replaced file (without set-id and sticky bits), or 0666 minus the umask for a new one.
std::pair<std::filesystem::path, mode_t> resolveTarget(const std::filesystem::path &file)
{
    std::filesystem::path target = file;
    struct stat info
    {
    };
    if (::lstat(file.c_str(), &info) == 0 && S_ISLNK(info.st_mode))
    {
        std::error_code ec;
        target = std::filesystem::weakly_canonical(file, ec);
        if (ec)
            throw Error(file.string() + ": cannot write: cannot resolve the symbolic link: " + ec.message());
    }
    if (::stat(target.c_str(), &info) != 0)
    {
        if (errno != ENOENT)
            throw Error(file.string() + ": cannot write: " + std::strerror(errno));
        return {target, static_cast<mode_t>(0666 & ~currentUmask())};
    }
    if (!S_ISREG(info.st_mode))
        throw Error(file.string() + ": cannot write: " + (target == file ? "it" : target.string()) + " is " +
                    kindOf(info.st_mode) + ", not a regular file; refusing to replace it");
    return {target, static_cast<mode_t>(info.st_mode & 0777)};
}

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
    const auto [target, mode] = resolveTarget(file);
    const std::filesystem::path folder = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
    std::string hidden = ".";  // built with append: GCC 12 warns falsely (-Wrestrict) on "." + string
    hidden.append(target.filename().string()).append(".tmp-XXXXXX");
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
    // mkstemp() creates the temporary file exclusively (O_CREAT | O_EXCL) with mode 0600, in the target's folder.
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
        if (::fchmod(fd, mode) != 0)
            throw Error(std::strerror(errno));
        step(AtomicStep::Close);
        if (::close(fd) != 0)
        {
            fd = -1;
            throw Error(std::strerror(errno));
        }
        fd = -1;
        step(AtomicStep::Rename);
        if (::rename(temp.c_str(), target.c_str()) != 0)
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
