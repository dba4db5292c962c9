// `pathlab compare` and `pathlab merge`: run the matrix (in this process or in --jobs worker processes),
// append one JSON line per finished run under OUT/runs/, then write the reports from those records.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "Commands.h"
#include "Reports.h"
#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Comparison.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"

#include <cstring>

namespace pathlab::cli
{

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace
{

// The spec written back as a comparison file (absolute scene paths), so `merge` and `--resume` read the same
// matrix the comparison ran (shared with the desktop app's export).
std::string specToCfg(const core::ComparisonSpec &spec)
{
    return core::comparisonFileText(spec);
}

// "Planner.name=value" (or "Label.name=value") applies to the matching configurations; "name=value" to all
// that have such a parameter is ambiguous, so a planner prefix is required.
void applyParamOverrides(core::ComparisonSpec &spec, const std::vector<std::string> &params)
{
    for (const std::string &p : params)
    {
        auto eq = p.find('=');
        auto dot = p.find('.');
        if (eq == std::string::npos || dot == std::string::npos || dot > eq)
            throw core::Error("--param '" + p + "': expected PLANNER.NAME=VALUE");
        const std::string who = p.substr(0, dot), name = p.substr(dot + 1, eq - dot - 1), value = p.substr(eq + 1);
        bool matched = false;
        for (auto &config : spec.planners)
            if (config.label == who || config.planner == who)
            {
                config.params.emplace_back(name, value);
                matched = true;
            }
        if (!matched)
            throw core::Error("--param '" + p + "': no planner '" + who + "' in this comparison");
    }
}

class Progress
{
public:
    Progress(std::size_t total, std::size_t done)
      : total_(total), done_(done), start_(Clock::now()), tty_(isatty(STDOUT_FILENO) != 0)
    {
    }
    void advance(const std::string &what)
    {
        ++done_;
        ++sinceStart_;
        const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
        const double eta = sinceStart_ ? elapsed / sinceStart_ * static_cast<double>(total_ - done_) : 0.0;
        if (tty_)
        {
            const int width = 30;
            const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
            std::printf("\r[%s%s] %zu/%zu runs  %.0f s elapsed  ETA %.0f s   ", std::string(filled, '#').c_str(),
                        std::string(width - filled, '.').c_str(), done_, total_, elapsed, eta);
            if (done_ == total_)
                std::printf("\n");
        }
        else
            std::printf("run %zu/%zu %s (ETA %.0f s)\n", done_, total_, what.c_str(), eta);
        std::fflush(stdout);
    }

private:
    std::size_t total_, done_, sinceStart_ = 0;
    Clock::time_point start_;
    bool tty_;
};

std::string describe(const core::RunRecord &r)
{
    std::ostringstream out;
    out << r.scene << " " << r.label << " #" << r.run << ": " << (r.solved() ? "solved" : "not solved") << " in "
        << r.number("time") << " s";
    return out.str();
}

// Appends one record and flushes it to disk, so a killed comparison keeps every finished run.
void appendRecord(int fd, const core::RunRecord &record)
{
    std::string line = core::runRecordToJson(record) + "\n";
    std::string_view rest = line;
    while (!rest.empty())
    {
        ssize_t n = ::write(fd, rest.data(), rest.size());
        if (n < 0)
            throw core::Error(std::string("cannot write run record: ") + std::strerror(errno));
        rest.remove_prefix(static_cast<std::size_t>(n));
    }
    ::fdatasync(fd);
}

int openRecordFile(const fs::path &file)
{
    int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0)
        throw core::Error(file.string() + ": cannot open for writing: " + std::strerror(errno));
    // A comparison killed mid-write leaves a partial last line (readRunRecords() skips it and its run is
    // redone). Cut it off before appending, or the next record would be glued onto it and lost as well.
    struct stat st
    {
    };
    if (::fstat(fd, &st) == 0 && st.st_size > 0)
    {
        off_t end = st.st_size;
        char c = 0;
        while (end > 0 && ::pread(fd, &c, 1, end - 1) == 1 && c != '\n')
            --end;
        if (end != st.st_size)
        {
            std::fprintf(stderr,
                         "pathlab compare: %s: dropping an incomplete last record (%lld bytes) left by an "
                         "interrupted run; that run is redone\n",
                         file.c_str(), static_cast<long long>(st.st_size - end));
            if (::ftruncate(fd, end) != 0)
                throw core::Error(file.string() +
                                  ": cannot cut off the incomplete last record: " + std::strerror(errno));
        }
    }
    return fd;
}

struct Matrix
{
    core::ComparisonSpec spec;
    std::vector<std::shared_ptr<core::PlanningProblem>> problems;
    std::vector<std::string> sceneNames;
    std::vector<core::RunCell> cells;
};

Matrix loadMatrix(const core::ComparisonSpec &spec)
{
    Matrix m;
    m.spec = spec;
    std::set<std::string> names;
    for (const std::string &file : spec.scenes)
    {
        auto problem = std::make_shared<core::PlanningProblem>(core::PlanningProblem::load(file));
        if (!problem->usable())
            throw core::Error(!problem->startStatus().valid ? problem->startStatus().message :
                                                              problem->goalStatus().message);
        if (!names.insert(problem->scene().name).second)
            throw core::Error(file + ": another scene in this comparison is also named '" + problem->scene().name +
                              "'");
        m.sceneNames.push_back(problem->scene().name);
        m.problems.push_back(problem);
    }
    // The paper's Bezier method needs the scene's control points: it has no cells in scenes without them.
    for (const core::RunCell &c : core::runMatrix(spec, m.sceneNames))
        if (spec.planners[c.planner].planner != core::kBezierPaperName || m.problems[c.scene]->scene().bezier)
            m.cells.push_back(c);
    return m;
}

void runCells(const Matrix &m, const std::vector<core::RunCell> &cells, const fs::path &runsDir, const std::string &tag,
              unsigned int jobs, std::size_t total, std::size_t alreadyDone)
{
    Progress progress(total, alreadyDone);
    if (jobs <= 1 || cells.size() <= 1)
    {
        int fd = openRecordFile(runsDir / (tag + "-0.jsonl"));
        for (const core::RunCell &c : cells)
        {
            core::RunRecord r = core::runCell(*m.problems[c.scene], m.spec, c);
            appendRecord(fd, r);
            progress.advance(describe(r));
        }
        ::close(fd);
        return;
    }
    // Worker processes: OMPL's seed is process-wide, so separate processes keep runs independent. Each worker
    // takes every jobs-th cell; results do not depend on the split because every run reseeds from its cell.
    int pipeFds[2];
    if (::pipe(pipeFds) != 0)
        throw core::Error("cannot create a pipe for worker progress");
    std::fflush(stdout);
    std::vector<pid_t> workers;
    for (unsigned int w = 0; w < jobs; ++w)
    {
        pid_t pid = ::fork();
        if (pid < 0)
            throw core::Error("cannot start worker process");
        if (pid == 0)
        {
            ::close(pipeFds[0]);
            int code = 0;
            try
            {
                int fd = openRecordFile(runsDir / (tag + "-" + std::to_string(w) + ".jsonl"));
                for (std::size_t i = w; i < cells.size(); i += jobs)
                {
                    core::RunRecord r = core::runCell(*m.problems[cells[i].scene], m.spec, cells[i]);
                    appendRecord(fd, r);
                    std::string line = describe(r) + "\n";
                    if (::write(pipeFds[1], line.data(), line.size()) < 0)
                        break;
                }
                ::close(fd);
            }
            catch (const std::exception &e)
            {
                std::fprintf(stderr, "pathlab: worker %u: %s\n", w, e.what());
                code = 3;
            }
            ::close(pipeFds[1]);
            std::fflush(nullptr);
            std::_Exit(code);
        }
        workers.push_back(pid);
    }
    ::close(pipeFds[1]);
    FILE *in = ::fdopen(pipeFds[0], "r");
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, in))
    {
        std::string line(buffer);
        if (!line.empty() && line.back() == '\n')
            line.pop_back();
        progress.advance(line);
    }
    std::fclose(in);
    std::string failures;
    for (std::size_t w = 0; w < workers.size(); ++w)
    {
        int status = 0;
        ::waitpid(workers[w], &status, 0);
        if (WIFSIGNALED(status))
            failures += " worker " + std::to_string(w) + " was killed by signal " + std::to_string(WTERMSIG(status)) +
                        " (" + strsignal(WTERMSIG(status)) + ");";
        else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
            failures +=
                " worker " + std::to_string(w) + " exited with code " + std::to_string(WEXITSTATUS(status)) + ";";
    }
    if (!failures.empty())
        throw core::Error("comparison incomplete:" + failures + " finished runs are kept in " + runsDir.string() +
                          "; continue with --resume");
}

}  // namespace

int runCompare(const CompareOptions &options)
{
    const auto started = Clock::now();
    core::ComparisonSpec spec;
    if (!options.config.empty())
        spec = core::readComparisonFile(options.config);
    for (const auto &s : options.scenes)
        spec.scenes.push_back(s);
    if (spec.scenes.empty())
        throw core::Error("compare: no scenes (give scene files or a --config with scenes =)");
    if (!options.planners.empty())
        spec.planners = core::parsePlannerList(options.planners);
    else if (spec.planners.empty())
        spec.planners = core::defaultComparisonPlanners();
    if (options.runs)
        spec.runs = *options.runs;
    if (options.time)
        spec.timeLimit = *options.time;
    if (options.seed)
        spec.seed = *options.seed;
    spec.simplify = spec.simplify || options.simplify;
    applyParamOverrides(spec, options.params);
    if (spec.runs == 0 || spec.runs > core::kMaxComparisonRuns)
        throw core::Error("--runs must be from 1 to " + std::to_string(core::kMaxComparisonRuns) + ", got " +
                          std::to_string(spec.runs));
    if (spec.timeLimit > core::kMaxComparisonTimeLimit)
        throw core::Error("--time must be at most " + std::to_string(static_cast<int>(core::kMaxComparisonTimeLimit)) +
                          " s per run");

    Matrix m = loadMatrix(spec);
    // Planner names and parameters are checked before any run starts.
    for (const auto &p : spec.planners)
    {
        auto planner = core::PlannerRegistry::global().allocate(p.planner, m.problems.front()->spaceInformation());
        core::applyPlannerParams(*planner, p.params);
    }
    std::vector<core::RunCell> cells = m.cells;
    std::string tag = "part";
    if (!options.shard.empty())
    {
        unsigned int k = 0, n = 0;
        if (std::sscanf(options.shard.c_str(), "%u/%u", &k, &n) != 2)
            throw core::Error("--shard '" + options.shard + "': expected K/N");
        cells = core::shardCells(cells, k, n);
        tag = "shard" + std::to_string(k) + "of" + std::to_string(n);
    }

    const fs::path out = options.out;
    const fs::path runsDir = out / "runs";
    fs::create_directories(runsDir);
    const fs::path cfg = out / "comparison.cfg";
    std::vector<core::RunRecord> existing = core::readRunRecords(out);
    if (!existing.empty() && !options.resume)
        throw core::Error(out.string() + " already holds " + std::to_string(existing.size()) +
                          " runs: use --resume to continue that comparison, or another --out");
    if (options.resume && fs::exists(cfg))
    {
        core::ComparisonSpec previous = core::readComparisonFile(cfg);
        if (specToCfg(previous) != specToCfg(spec))
            throw core::Error("--resume: " + cfg.string() + " describes a different comparison than this command");
    }
    core::writeFileAtomically(cfg, specToCfg(spec));
    std::set<std::size_t> done;
    for (const auto &r : existing)
        done.insert(r.cell);
    std::vector<core::RunCell> todo;
    for (const auto &c : cells)
        if (!done.count(c.index))
            todo.push_back(c);
    std::printf("pathlab compare: %zu scenes, %zu planners, %u runs each: %zu runs%s%s, %u job(s)\n",
                m.sceneNames.size(), spec.planners.size(), spec.runs, cells.size(),
                options.shard.empty() ? "" : (" in shard " + options.shard).c_str(),
                done.empty() ? "" : (", " + std::to_string(cells.size() - todo.size()) + " already done").c_str(),
                options.jobs);
    runCells(m, todo, runsDir, tag, options.jobs, cells.size(), cells.size() - todo.size());
    const double runSeconds = std::chrono::duration<double>(Clock::now() - started).count();

    ReportTiming timing =
        writeReports(out, m.spec, m.problems, m.sceneNames, core::readRunRecords(out), options.pictures);
    std::printf("pathlab compare: runs %.1f s, reports %.1f s (plots %.1f s, pictures %.1f s); wrote %s\n", runSeconds,
                timing.total, timing.plots, timing.pictures, (out / "summary.md").c_str());
    return 0;
}

int runMerge(const MergeOptions &options)
{
    if (options.inputs.empty())
        throw core::Error("merge: no input folders");
    const fs::path cfg = fs::path(options.inputs.front()) / "comparison.cfg";
    core::ComparisonSpec spec = core::readComparisonFile(cfg);
    std::vector<core::RunRecord> all;
    std::set<std::size_t> seen;
    for (const auto &dir : options.inputs)
    {
        core::ComparisonSpec other = core::readComparisonFile(fs::path(dir) / "comparison.cfg");
        if (specToCfg(other) != specToCfg(spec))
            throw core::Error("merge: " + dir + " ran a different comparison than " + options.inputs.front());
        for (auto &r : core::readRunRecords(dir))
            if (seen.insert(r.cell).second)
                all.push_back(std::move(r));
    }
    std::sort(all.begin(), all.end(), [](const auto &a, const auto &b) { return a.cell < b.cell; });
    Matrix m = loadMatrix(spec);
    const fs::path out = options.out;
    fs::create_directories(out / "runs");
    std::string lines;
    for (const auto &r : all)
        lines += core::runRecordToJson(r) + "\n";
    core::writeFileAtomically(out / "runs" / "merged.jsonl", lines);
    core::writeFileAtomically(out / "comparison.cfg", specToCfg(spec));
    if (all.size() != m.cells.size())
        std::fprintf(stderr, "pathlab merge: %zu of %zu runs present (missing shards?)\n", all.size(), m.cells.size());
    ReportTiming timing =
        writeReports(out, spec, m.problems, m.sceneNames, core::readRunRecords(out), options.pictures);
    std::printf("pathlab merge: %zu runs from %zu folders; reports %.1f s; wrote %s\n", all.size(),
                options.inputs.size(), timing.total, (out / "summary.md").c_str());
    return 0;
}

}  // namespace pathlab::cli
