#include "pathlab/core/RunRecord.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <sstream>
#include <set>
#include <string_view>
#include <utility>

#include <ompl/base/PlannerStatus.h>
#include <yaml-cpp/yaml.h>

#include "ComparisonFormat.h"
#include "FileChunks.h"
#include "TextHelpers.h"
#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/JsonWriter.h"

namespace pathlab::core
{

namespace ob = ompl::base;

const std::vector<MetricColumn> &metricColumns()
{
    static const std::vector<MetricColumn> columns = {
        {"joint path length", "REAL", "rad", "sum of joint-space segment lengths (point robots: m)"},
        {"tool path length", "REAL", "mm", "tool point travel along the densified path"},
        {"resampled smoothness", "REAL", "", "OMPL's smoothness on the path resampled at equal arc length"},
        {"peak curvature", "REAL", "1/m", "largest curvature of the tool path"},
        {"squared jerk", "REAL", "rad^2/s^5", "integrated squared jerk of the timed trajectory"},
        {"min clearance", "REAL", "mm", "smallest FCL distance to an obstacle along the path"},
        {"traversal time", "REAL", "s",
         "duration under the joint velocity and acceleration limits, following the path without stopping at "
         "small turns (TimingMode::Smooth)"},
        {"traversal time ptp", "REAL", "s",
         "duration as point-to-point moves that stop wherever the path turns (TimingMode::Trapezoidal)"},
        {"recheck valid", "BOOLEAN", "", "independent collision re-check at 10x the planning resolution"},
        {"collision checks", "INTEGER", "", "state validity checks during solve()"},
        {"waypoints", "INTEGER", "", "states in the returned path"},
        {"peak rss", "REAL", "MiB", "the run's process peak resident memory (VmHWM)"},
    };
    return columns;
}

double RunRecord::number(const std::string &name) const
{
    for (const char *type : {" REAL", " INTEGER", " BOOLEAN"})
    {
        auto it = properties.find(name + type);
        if (it != properties.end() && !it->second.empty())
        {
            try
            {
                return std::stod(it->second);
            }
            catch (const std::exception &)
            {
                return std::nan("");
            }
        }
    }
    return std::nan("");
}

bool RunRecord::exact() const
{
    auto it = properties.find("status ENUM");
    return it != properties.end() && it->second == std::to_string(static_cast<int>(ob::PlannerStatus::EXACT_SOLUTION));
}

bool RunRecord::solved() const
{
    return exact() && number("recheck valid") == 1.0;
}

std::string runRecordToJson(const RunRecord &r)
{
    JsonWriter json;
    json.beginObject();
    json.key("cell").value(static_cast<long long>(r.cell));
    json.key("scene").value(r.scene);
    json.key("label").value(r.label);
    json.key("planner").value(r.planner);
    json.key("run").value(static_cast<long long>(r.run));
    json.key("seed").value(static_cast<long long>(r.seed));
    json.key("properties").beginObject();
    for (const auto &[k, v] : r.properties)
        json.key(k).value(v);
    json.endObject();
    json.key("planner_params").beginObject();
    for (const auto &[k, v] : r.plannerParams)
        json.key(k).value(v);
    json.endObject();
    json.key("joint_path").beginArray();
    for (const auto &q : r.jointPath)
        json.array(q);
    json.endArray();
    if (!r.sceneHash.empty())
        json.key("scene_hash").value(r.sceneHash);
    if (!r.robotHash.empty())
        json.key("robot_hash").value(r.robotHash);
    if (!r.configHash.empty())
        json.key("config_hash").value(r.configHash);
    json.endObject();
    return json.str();
}

RunRecord runRecordFromJson(const std::string &line, const std::string &source, int lineNumber)
{
    RunRecord r;
    try
    {
        // JSON is YAML: yaml-cpp, already a dependency, reads the records.
        YAML::Node n = YAML::Load(line);
        if (!n.IsMap())
            throw Error("not a JSON object");
        r.cell = n["cell"].as<std::size_t>();
        r.scene = n["scene"].as<std::string>();
        r.label = n["label"].as<std::string>();
        r.planner = n["planner"].as<std::string>();
        r.run = n["run"].as<unsigned int>();
        r.seed = n["seed"].as<std::uint32_t>();
        for (const auto &kv : n["properties"])
            r.properties[kv.first.as<std::string>()] = kv.second.as<std::string>();
        for (const auto &kv : n["planner_params"])
            r.plannerParams[kv.first.as<std::string>()] = kv.second.as<std::string>();
        for (const auto &q : n["joint_path"])
            r.jointPath.push_back(q.as<std::vector<double>>());
        for (auto [key, field] : {std::pair{"scene_hash", &r.sceneHash}, std::pair{"robot_hash", &r.robotHash},
                                  std::pair{"config_hash", &r.configHash}})
            if (n[key])
                *field = n[key].as<std::string>();
    }
    catch (const std::exception &e)
    {
        throw Error(formatLocation(source, lineNumber, 0, "", std::string("malformed run record: ") + e.what()));
    }
    r.sourceFile = source;
    r.sourceLine = lineNumber;
    return r;
}

namespace
{

/// Opens @p file with @p flags only when it is a regular file: O_NONBLOCK keeps open() of a FIFO from waiting
/// for a writer, and what opened is checked (fstat) before it is read or written. @throws Error naming it.
int openRegularFile(const std::filesystem::path &file, int flags, const char *what)
{
    const int fd = ::open(file.c_str(), flags | O_NONBLOCK | O_CLOEXEC, 0644);
    if (fd < 0)
        throw Error(file.string() + ": cannot open for " + what + ": " + std::strerror(errno));
    struct stat info
    {
    };
    if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
    {
        ::close(fd);
        throw Error(
            file.string() + ": not a regular file (" +
            (S_ISFIFO(info.st_mode) ? "a FIFO" :
             S_ISDIR(info.st_mode)  ? "a folder" :
                                      "a device or socket") +
            "); a comparison's runs/ folder holds only the run records PathLab writes: refusing to open it for " +
            what);
    }
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
}

std::string readAll(int fd, const std::filesystem::path &file)
{
    std::string text;
    detail::readChunks(fd, file.string() + ": cannot read run records",
                       [&](std::string_view chunk) { text.append(chunk); });
    ::close(fd);
    return text;
}

}  // namespace

std::vector<RunRecord> readRunRecords(const std::filesystem::path &dir)
{
    std::vector<RunRecord> out;
    std::set<std::size_t> seen;
    const std::filesystem::path runs = dir / "runs";
    std::error_code ec;
    if (!std::filesystem::is_directory(runs, ec))
        return out;
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::directory_iterator(runs))
        if (entry.path().extension() == ".jsonl")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto &file : files)
    {
        std::istringstream in(readAll(openRegularFile(file, O_RDONLY, "reading"), file));
        std::string line;
        std::vector<std::string> lines;
        while (std::getline(in, line))
            lines.push_back(line);
        for (std::size_t i = 0; i < lines.size(); ++i)
        {
            if (detail::trim(lines[i]).empty())
                continue;
            try
            {
                RunRecord r = runRecordFromJson(lines[i], file.string(), static_cast<int>(i + 1));
                if (seen.insert(r.cell).second)
                    out.push_back(std::move(r));
            }
            catch (const Error &)
            {
                if (i + 1 == lines.size())
                    continue;  // the run being written when the comparison was killed
                throw;
            }
        }
    }
    std::sort(out.begin(), out.end(), [](const RunRecord &a, const RunRecord &b) { return a.cell < b.cell; });
    return out;
}

void writeRunRecords(const std::filesystem::path &file, const std::vector<RunRecord> &records)
{
    std::string lines;
    for (const auto &r : records)
        lines += runRecordToJson(r) + "\n";
    writeFileAtomically(file, lines);
}

RunRecordFile::RunRecordFile(const std::filesystem::path &file) : file_(file)
{
    fd_ = openRegularFile(file, O_RDWR | O_CREAT | O_APPEND, "writing");
    struct stat st
    {
    };
    if (::fstat(fd_, &st) == 0 && st.st_size > 0)
    {
        off_t end = st.st_size;
        char c = 0;
        while (end > 0 && ::pread(fd_, &c, 1, end - 1) == 1 && c != '\n')
            --end;
        if (end != st.st_size)
        {
            dropped_ = static_cast<std::size_t>(st.st_size - end);
            if (::ftruncate(fd_, end) != 0)
            {
                const std::string why = std::strerror(errno);
                ::close(fd_);
                throw Error(file.string() + ": cannot cut off the incomplete last record: " + why);
            }
        }
    }
}

RunRecordFile::RunRecordFile(RunRecordFile &&other) noexcept
  : file_(std::move(other.file_)), fd_(std::exchange(other.fd_, -1)), dropped_(other.dropped_)
{
}

RunRecordFile::~RunRecordFile()
{
    if (fd_ >= 0)
        ::close(fd_);
}

void RunRecordFile::append(const RunRecord &record)
{
    std::string line = runRecordToJson(record) + "\n";
    std::string_view rest = line;
    while (!rest.empty())
    {
        ssize_t n = ::write(fd_, rest.data(), rest.size());
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0)
            throw Error(file_.string() + ": cannot write run record: " + std::strerror(errno));
        rest.remove_prefix(static_cast<std::size_t>(n));
    }
    if (::fdatasync(fd_) != 0 && errno != EINVAL)
        throw Error(file_.string() + ": cannot write run record: " + std::strerror(errno));
}

}  // namespace pathlab::core
