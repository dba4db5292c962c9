// `pathlab compare` and `pathlab merge`: the command lines over core's comparison runner (ComparisonRunner.h,
// which runs the matrix in this process or in --jobs worker processes and appends one JSON line per finished
// run under OUT/runs/), then the reports from those records.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "Commands.h"
#include "Reports.h"
#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/ComparisonFolder.h"
#include "pathlab/core/ComparisonRunner.h"
#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/ComparisonInputs.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"

namespace pathlab::cli
{

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace
{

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

// The comparison the command line describes: --config, then scene files and options over it.
core::ComparisonSpec specFromOptions(const CompareOptions &options)
{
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
    return spec;
}

}  // namespace

namespace
{

/// `--shard K/N`: two whole numbers, nothing else (no signs, spaces or a third part). @throws Error.
std::pair<unsigned int, unsigned int> parseShard(const std::string &text)
{
    const auto slash = text.find('/');
    auto whole = [](const std::string &part) -> unsigned int
    {
        if (part.empty() || part.size() > 6 || part.find_first_not_of("0123456789") != std::string::npos)
            return 0;
        return static_cast<unsigned int>(std::stoul(part));
    };
    const unsigned int k = slash == std::string::npos ? 0 : whole(text.substr(0, slash));
    const unsigned int n = slash == std::string::npos ? 0 : whole(text.substr(slash + 1));
    if (k == 0 || n == 0)
        throw core::Error("--shard '" + text + "': expected K/N, two whole numbers with 1 <= K <= N (e.g. 2/4)");
    if (k > n)
        throw core::Error("--shard K/N needs 1 <= K <= N, got " + text);
    return {k, n};
}

/// `--resume`: the folder's comparison must be this one, made from the same inputs, and its records its own.
void checkResumable(const fs::path &out, const core::ComparisonSpec &spec, const core::LoadedComparison &comparison,
                    const std::vector<core::RunRecord> &existing)
{
    const fs::path cfg = out / "comparison.cfg";
    core::LoadedComparison expected = comparison;
    if (fs::exists(cfg))
    {
        const core::ComparisonSpec recorded = core::readComparisonFile(cfg);
        if (!core::sameComparison(recorded, spec))
            throw core::Error("--resume: " + cfg.string() + " describes a different comparison than this command");
        if (recorded.inputs.empty())
        {
            std::fprintf(stderr,
                         "pathlab compare: %s has no input hashes (an older PathLab wrote it): edits to its scenes "
                         "since then cannot be detected\n",
                         core::terminalSafe(cfg.string()).c_str());
            expected.spec.inputs = {};
        }
        else
            core::checkInputsUnchanged(recorded.inputs, comparison.spec.inputs, comparison.spec, cfg.string(),
                                       "--resume");
    }
    core::verifyRunRecords(expected, existing);
}

/// The exit code once the reports are written: 1, with a line per missing part, when some could not be made.
int reportIncomplete(const char *command, const ReportTiming &timing)
{
    for (const std::string &problem : timing.incomplete)
        std::fprintf(stderr, "pathlab %s: reports incomplete: %s\n", command, core::terminalSafe(problem).c_str());
    return timing.incomplete.empty() ? 0 : 1;
}

}  // namespace

int runCompare(const CompareOptions &options)
{
    const auto started = Clock::now();
    const core::ComparisonSpec spec = specFromOptions(options);
    const core::LoadedComparison comparison = core::loadComparison(spec);
    core::checkPlannerConfigs(comparison);  // planner names and parameters, before any run starts
    std::vector<core::RunCell> cells = comparison.cells;
    std::string tag = "part";
    if (!options.shard.empty())
    {
        const auto [k, n] = parseShard(options.shard);
        cells = core::shardCells(cells, k, n);
        tag = "shard" + std::to_string(k) + "of" + std::to_string(n);
    }

    const fs::path out = options.out;
    core::makeComparisonFolder(out);
    // Held until this command ends: a second comparison into the same folder stops here and says who runs.
    const core::ComparisonFolderLock lock(out);
    const fs::path runsDir = out / "runs";
    const fs::path cfg = out / "comparison.cfg";
    std::vector<core::RunRecord> existing = core::readRunRecords(out);
    if (!existing.empty() && !options.resume)
        throw core::Error(out.string() + " already holds " + std::to_string(existing.size()) +
                          " runs: use --resume to continue that comparison, or another --out");
    if (options.resume)
        checkResumable(out, spec, comparison, existing);
    // The spec written back with absolute scene paths and input hashes, so `merge` and `--resume` read the matrix
    // that ran and can tell when a scene changed.
    core::writeFileAtomically(cfg, core::comparisonFileText(comparison.spec));
    const std::vector<core::RunCell> todo = core::cellsWithoutRecords(cells, existing);
    std::printf("pathlab compare: %zu scenes, %zu planners, %u runs each: %zu runs%s%s, %u job(s)\n",
                comparison.sceneNames.size(), spec.planners.size(), spec.runs, cells.size(),
                options.shard.empty() ? "" : (" in shard " + options.shard).c_str(),
                existing.empty() ? "" : (", " + std::to_string(cells.size() - todo.size()) + " already done").c_str(),
                options.jobs);

    Progress progress(cells.size(), cells.size() - todo.size());
    core::RunnerOptions runner;
    runner.jobs = options.jobs;
    runner.recordsDir = runsDir;
    runner.tag = tag;
    runner.onFinished = [&progress](core::FinishedRun &run)
    {
        progress.advance(core::terminalSafe(run.description));
    };
    runner.onNotice = [](const std::string &note)
    {
        std::fprintf(stderr, "pathlab compare: %s\n", core::terminalSafe(note).c_str());
    };
    core::runComparison(comparison, todo, runner);
    const double runSeconds = std::chrono::duration<double>(Clock::now() - started).count();

    ReportTiming timing = writeReports(out, comparison.spec, comparison.problems, comparison.sceneNames,
                                       core::readRunRecords(out), options.pictures);
    std::printf("pathlab compare: runs %.1f s, reports %.1f s (plots %.1f s, pictures %.1f s); wrote %s\n", runSeconds,
                timing.total, timing.plots, timing.pictures, core::terminalSafe((out / "summary.md").string()).c_str());
    return reportIncomplete("compare", timing);
}

int runMerge(const MergeOptions &options)
{
    const core::MergedComparison merged =
        core::mergeComparisonFolders(std::vector<fs::path>(options.inputs.begin(), options.inputs.end()));
    const core::LoadedComparison comparison = core::loadComparison(merged.spec);
    const std::string firstCfg = (fs::path(options.inputs.front()) / "comparison.cfg").string();
    core::LoadedComparison expected = comparison;
    if (merged.spec.inputs.empty())
    {
        std::fprintf(stderr,
                     "pathlab merge: %s has no input hashes (an older PathLab wrote it): edits to its scenes since "
                     "the shards ran cannot be detected\n",
                     core::terminalSafe(firstCfg).c_str());
        expected.spec.inputs = {};
    }
    else
        core::checkInputsUnchanged(merged.spec.inputs, comparison.spec.inputs, comparison.spec, firstCfg, "merge");
    core::verifyRunRecords(expected, merged.records);
    const fs::path out = options.out;
    core::makeComparisonFolder(out);
    const core::ComparisonFolderLock lock(out);
    core::writeRunRecords(out / "runs" / "merged.jsonl", merged.records);
    core::writeFileAtomically(out / "comparison.cfg", core::comparisonFileText(expected.spec));
    if (merged.records.size() != comparison.cells.size())
        std::fprintf(stderr, "pathlab merge: %zu of %zu runs present (missing shards?)\n", merged.records.size(),
                     comparison.cells.size());
    ReportTiming timing = writeReports(out, merged.spec, comparison.problems, comparison.sceneNames,
                                       core::readRunRecords(out), options.pictures);
    std::printf("pathlab merge: %zu runs from %zu folders; reports %.1f s; wrote %s\n", merged.records.size(),
                options.inputs.size(), timing.total, core::terminalSafe((out / "summary.md").string()).c_str());
    return reportIncomplete("merge", timing);
}

}  // namespace pathlab::cli
