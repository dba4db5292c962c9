#include "pathlab/core/ComparisonFolder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>
#include <set>

#include "pathlab/core/ComparisonInputs.h"
#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

constexpr const char *kLockFile = ".pathlab.lock";

std::string kindOf(const std::filesystem::file_status &status)
{
    switch (status.type())
    {
        case std::filesystem::file_type::regular:
            return "a file";
        case std::filesystem::file_type::character:
            return "a character device";
        case std::filesystem::file_type::block:
            return "a block device";
        case std::filesystem::file_type::fifo:
            return "a FIFO";
        case std::filesystem::file_type::socket:
            return "a socket";
        default:
            return "not a folder";
    }
}

/// This process's command line, for the lock file ("pathlab compare ... --out X").
std::string ownCommandLine()
{
    std::string text;
    const int fd = ::open("/proc/self/cmdline", O_RDONLY | O_CLOEXEC);
    if (fd >= 0)
    {
        char buffer[512];
        const ssize_t n = ::read(fd, buffer, sizeof buffer);
        ::close(fd);
        if (n > 0)
            text.assign(buffer, static_cast<std::size_t>(n));
    }
    std::replace(text.begin(), text.end(), '\0', ' ');
    while (!text.empty() && text.back() == ' ')
        text.pop_back();
    return text;
}

std::string where(const RunRecord &r)
{
    return formatLocation(r.sourceFile.empty() ? std::string("run record") : r.sourceFile, r.sourceLine, 0, "", "");
}

}  // namespace

MergedComparison mergeComparisonFolders(const std::vector<std::filesystem::path> &dirs)
{
    if (dirs.empty())
        throw Error("merge: no input folders");
    MergedComparison merged;
    const std::filesystem::path firstCfg = dirs.front() / "comparison.cfg";
    merged.spec = readComparisonFile(firstCfg);
    std::set<std::size_t> seen;
    for (const auto &dir : dirs)
    {
        const std::filesystem::path cfg = dir / "comparison.cfg";
        const ComparisonSpec other = readComparisonFile(cfg);
        if (!sameComparison(other, merged.spec))
            throw Error("merge: " + dir.string() + " ran a different comparison than " + dirs.front().string());
        if (other.inputs != merged.spec.inputs)
            checkInputsUnchanged(merged.spec.inputs, other.inputs, other, firstCfg.string(),
                                 "merge: " + cfg.string() + " says");
        for (auto &r : readRunRecords(dir))
            if (seen.insert(r.cell).second)
                merged.records.push_back(std::move(r));
    }
    std::sort(merged.records.begin(), merged.records.end(),
              [](const RunRecord &a, const RunRecord &b) { return a.cell < b.cell; });
    return merged;
}

void verifyRunRecords(const LoadedComparison &comparison, const std::vector<RunRecord> &records)
{
    const ComparisonSpec &spec = comparison.spec;
    std::map<std::size_t, const RunCell *> cells;
    for (const RunCell &c : comparison.cells)
        cells.emplace(c.index, &c);
    const std::size_t matrix = comparison.sceneNames.size() * spec.planners.size() * spec.runs;
    for (const RunRecord &r : records)
    {
        const auto found = cells.find(r.cell);
        if (found == cells.end())
            throw Error(where(r) + "run record of cell " + std::to_string(r.cell) +
                        (r.cell < matrix ?
                             ", a run this comparison does not make (" + r.label + " has no runs on " + r.scene + ")" :
                             ", but this comparison's cells are 0 to " + std::to_string(matrix - 1)) +
                        "; it belongs to another comparison");
        const RunCell &c = *found->second;
        const PlannerConfig &config = spec.planners[c.planner];
        const std::string &scene = comparison.sceneNames[c.scene];
        if (r.scene != scene || r.label != config.label || r.planner != config.planner || r.run != c.run ||
            r.seed != c.seed)
            throw Error(where(r) + "run record of cell " + std::to_string(r.cell) + " is scene '" + r.scene +
                        "', planner '" + r.label + "' (" + r.planner + "), run " + std::to_string(r.run) + ", seed " +
                        std::to_string(r.seed) + "; this comparison's cell " + std::to_string(r.cell) + " is scene '" +
                        scene + "', planner '" + config.label + "' (" + config.planner + "), run " +
                        std::to_string(c.run) + ", seed " + std::to_string(c.seed) +
                        "; it belongs to another comparison");
        if (spec.inputs.empty())
            continue;
        RunRecord expected;
        stampInputs(expected, spec, c);
        const std::string file = c.scene < spec.scenes.size() ? spec.scenes[c.scene] : scene;
        if (r.sceneHash != expected.sceneHash)
            throw Error(where(r) + "run record of cell " + std::to_string(r.cell) + " was made from " +
                        (r.sceneHash.empty() ?
                             "a scene of unknown content (no scene_hash)" :
                             "another version of " + file + " (" + r.sceneHash + ", not " + expected.sceneHash + ")"));
        if (r.robotHash != expected.robotHash)
            throw Error(where(r) + "run record of cell " + std::to_string(r.cell) +
                        " was made with other robot files than " + file + " names now (robot_hash " +
                        (r.robotHash.empty() ? "missing" : r.robotHash) + ", not " + expected.robotHash + ")");
        if (r.configHash != expected.configHash)
            throw Error(where(r) + "run record of cell " + std::to_string(r.cell) +
                        " was made with another configuration of planner '" + config.label + "' (config_hash " +
                        (r.configHash.empty() ? "missing" : r.configHash) + ", not " + expected.configHash + ")");
    }
}

void makeComparisonFolder(const std::filesystem::path &out)
{
    if (out.empty())
        throw Error("--out: empty folder name (it would write the comparison into the current folder)");
    std::error_code ec;
    const auto status = std::filesystem::status(out, ec);
    if (std::filesystem::exists(status) && !std::filesystem::is_directory(status))
        throw Error(out.string() + ": cannot hold a comparison: it is " + kindOf(status) + ", not a folder");
    for (const std::filesystem::path &folder : {out, out / "runs"})
    {
        std::filesystem::create_directories(folder, ec);
        if (ec)
            throw Error(folder.string() + ": cannot create the comparison folder: " + ec.message());
    }
    if (::access((out / "runs").c_str(), W_OK) != 0)
        throw Error(out.string() + ": cannot write into the comparison folder: " + std::strerror(errno));
}

ComparisonFolderLock::ComparisonFolderLock(const std::filesystem::path &folder)
{
    const std::filesystem::path file = folder / kLockFile;
    // O_NOFOLLOW and O_NONBLOCK: a symlink or FIFO planted under the lock's name is refused, never followed or
    // waited on.
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK, 0644);
    struct stat info
    {
    };
    if (fd_ < 0 || ::fstat(fd_, &info) != 0 || !S_ISREG(info.st_mode))
    {
        const std::string why = fd_ < 0 ? std::strerror(errno) : "not a regular file";
        if (fd_ >= 0)
            ::close(fd_);
        throw Error(file.string() + ": cannot make the comparison folder's lock file: " + why);
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0)
    {
        const int error = errno;
        char buffer[600] = {};
        const ssize_t n = ::pread(fd_, buffer, sizeof buffer - 1, 0);
        ::close(fd_);
        if (error != EWOULDBLOCK)
            throw Error(file.string() + ": cannot lock the comparison folder: " + std::strerror(error));
        std::string holder = n > 0 ? std::string(buffer, static_cast<std::size_t>(n)) : std::string();
        while (!holder.empty() && (holder.back() == '\n' || holder.back() == ' '))
            holder.pop_back();
        throw JobFailed(folder.string() + " is in use by another comparison (" +
                        (holder.empty() ? std::string("a process that has not said who it is yet") : holder) +
                        "); wait for it to finish, or use another --out");
    }
    const std::string holder = "pid " + std::to_string(::getpid()) + ": " + ownCommandLine() + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, holder.data(), holder.size(), 0) < 0)
    {
        // The lock holds without the note; a second process then says only that the folder is in use.
    }
}

ComparisonFolderLock::~ComparisonFolderLock()
{
    if (fd_ < 0)
        return;
    // Emptied before it is released, so the next holder's note is never mistaken for this one's.
    if (::ftruncate(fd_, 0) != 0)
    {
    }
    ::close(fd_);
}

}  // namespace pathlab::core
