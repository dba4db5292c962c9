#pragma once
/// @file
/// The record of one finished comparison run, and run records on disk: one JSON line per run under a
/// comparison's `runs/` folder, appended and flushed as each run finishes, so an interrupted comparison keeps
/// every finished run.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace pathlab::core
{

/// The record of one finished run.
struct RunRecord
{
    std::size_t cell = 0;
    std::string scene;    ///< scene name
    std::string label;    ///< planner configuration label
    std::string planner;  ///< registry planner name
    unsigned int run = 0;
    std::uint32_t seed = 0;
    /// OMPL Benchmark's run properties ("time REAL" -> "0.012") plus PathLab's metrics (metricProperties()).
    std::map<std::string, std::string> properties;
    /// The planner's parameters as OMPL's Benchmark records them (common properties).
    std::map<std::string, std::string> plannerParams;
    std::vector<std::vector<double>> jointPath;  ///< the path, for pictures of the best runs
    /// Content hashes (ComparisonInputs.h) of the scene file, its robot files and the planner configuration the
    /// run used; empty in records written before PathLab recorded them.
    std::string sceneHash, robotHash, configHash;
    /// Where the record was read from (readRunRecords()): file and 1-based line; empty for one made in this
    /// process. Not written to JSON.
    std::string sourceFile;
    int sourceLine = 0;

    /// Value of a REAL/INTEGER/BOOLEAN property (by its name without the type), NaN when missing.
    double number(const std::string &name) const;
    bool exact() const;   ///< the planner reported an exact solution
    bool solved() const;  ///< exact solution and the independent re-check passed
};

/// The metric columns PathLab adds to every run: property name (without type), OMPL type, unit, and a
/// short description. Used for the logs, results.csv and summary.md alike.
struct MetricColumn
{
    std::string name;
    std::string type;  ///< REAL, INTEGER or BOOLEAN
    std::string unit;
    std::string description;
};
const std::vector<MetricColumn> &metricColumns();

/// One JSON line (no newline) and back. @throws Error naming @p source and @p line on a malformed line.
std::string runRecordToJson(const RunRecord &record);
RunRecord runRecordFromJson(const std::string &line, const std::string &source, int lineNumber);

/// Reads every `runs/*.jsonl` under @p dir (what a comparison or a shard wrote). A truncated last line (a
/// run killed mid-write) is skipped. Duplicate cells keep the first record. Only regular files are opened: a
/// FIFO or folder named `*.jsonl` is refused with an Error (reading a FIFO would wait forever).
std::vector<RunRecord> readRunRecords(const std::filesystem::path &dir);
/// Writes @p records into @p file, one JSON line each, replacing it atomically (`pathlab merge`, the desktop
/// app's export).
void writeRunRecords(const std::filesystem::path &file, const std::vector<RunRecord> &records);

/// A run-record file open for appending. A comparison killed mid-write leaves a partial last line (readRunRecords()
/// skips it and its run is redone); opening cuts it off, or the next record would be glued onto it and lost too.
class RunRecordFile
{
public:
    /// Opens (creating) @p file for appending. @throws Error when it cannot be opened or cut.
    explicit RunRecordFile(const std::filesystem::path &file);
    ~RunRecordFile();
    RunRecordFile(RunRecordFile &&other) noexcept;
    RunRecordFile(const RunRecordFile &) = delete;
    RunRecordFile &operator=(const RunRecordFile &) = delete;

    /// Appends one record and flushes it to disk (fdatasync). @throws Error when the write fails.
    void append(const RunRecord &record);
    /// Bytes of an incomplete last record that opening cut off (0 when the file ended with a whole line).
    std::size_t droppedBytes() const
    {
        return dropped_;
    }
    const std::filesystem::path &path() const
    {
        return file_;
    }

private:
    std::filesystem::path file_;
    int fd_ = -1;
    std::size_t dropped_ = 0;
};

}  // namespace pathlab::core
