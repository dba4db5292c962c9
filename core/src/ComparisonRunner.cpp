// Worker processes, not threads, run a comparison's cells in parallel. OMPL's seed generator is process-wide,
// and runCell() seeds it with SamplerSeeding::ProcessGenerator, as every comparison recorded so far did, so a
// run is reproducible only while nothing else in its process draws from the generator. Each worker process
// runs every jobs-th cell, one at a time, and each run gets exactly the draws it gets alone. Threads would
// interleave their draws; seeding them with SeedScope's ScopeStream would make them reproducible too, but with
// other sampler seeds, so every sampling planner's results would differ from the records that resumed and
// merged comparisons mix them with. fork() is unsafe in a process whose other threads may hold locks (the
// desktop app), so such callers run with jobs = 1 on a thread of their own.
#include "pathlab/core/ComparisonRunner.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <set>
#include <sstream>

#include "pathlab/core/BenchmarkRun.h"
#include "pathlab/core/ComparisonInputs.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"

namespace pathlab::core
{

namespace
{

std::vector<RunCell> runnableCells(const ComparisonSpec &spec,
                                   const std::vector<std::shared_ptr<PlanningProblem>> &problems,
                                   const std::vector<std::string> &sceneNames)
{
    std::vector<RunCell> cells;
    for (const RunCell &c : runMatrix(spec, sceneNames))
        if (spec.planners[c.planner].planner != kBezierPaperName || problems[c.scene]->scene().bezier)
            cells.push_back(c);
    return cells;
}

/// Opens worker @p worker's record file, passing on the note when an interrupted run's partial line was cut.
RunRecordFile openRecordFile(const RunnerOptions &options, unsigned int worker)
{
    RunRecordFile file(options.recordsDir / (options.tag + "-" + std::to_string(worker) + ".jsonl"));
    if (file.droppedBytes() > 0)
    {
        const std::string note = file.path().string() + ": dropping an incomplete last record (" +
                                 std::to_string(file.droppedBytes()) +
                                 " bytes) left by an interrupted run; that run is redone";
        if (options.onNotice)
            options.onNotice(note);
        else
            log(LogLevel::Warning, note);
    }
    return file;
}

void runHere(const LoadedComparison &comparison, const std::vector<RunCell> &cells, const RunnerOptions &options)
{
    std::optional<RunRecordFile> file;
    if (!options.recordsDir.empty())
        file.emplace(openRecordFile(options, 0));
    for (const RunCell &cell : cells)
    {
        if (options.cancel != nullptr && options.cancel->load())
            break;
        RunRecord record = runCell(*comparison.problems[cell.scene], comparison.spec, cell);
        stampInputs(record, comparison.spec, cell);
        if (file)
        {
            try
            {
                file->append(record);
            }
            catch (const Error &e)
            {
                // As the worker processes' failure says: what is kept, and how to go on.
                throw Error(std::string(e.what()) + "; the runs finished before are kept in " +
                            options.recordsDir.string() + ": continue with --resume once there is room");
            }
        }
        FinishedRun finished{describeRun(record), &record};
        if (options.onFinished)
            options.onFinished(finished);
    }
}

/// The body of worker process @p worker: every jobs-th cell from its own, its records appended to its own file
/// and a line on each written to @p progressFd. Never returns.
[[noreturn]] void runWorker(const LoadedComparison &comparison, const std::vector<RunCell> &cells,
                            const RunnerOptions &options, unsigned int worker, int progressFd)
{
    int code = 0;
    try
    {
        RunRecordFile file = openRecordFile(options, worker);
        for (std::size_t i = worker; i < cells.size(); i += options.jobs)
        {
            RunRecord record = runCell(*comparison.problems[cells[i].scene], comparison.spec, cells[i]);
            stampInputs(record, comparison.spec, cells[i]);
            file.append(record);
            const std::string line = describeRun(record) + "\n";
            if (::write(progressFd, line.data(), line.size()) < 0)
                break;
        }
    }
    catch (const std::exception &e)
    {
        // A worker has nothing but its stderr and its exit code to tell the parent with.
        std::fprintf(stderr, "pathlab: worker %u: %s\n", worker, e.what());
        code = 3;
    }
    ::close(progressFd);
    std::fflush(nullptr);
    std::_Exit(code);
}

/// Waits for every worker; the failures, or empty when all exited with 0.
std::string collectWorkers(const std::vector<pid_t> &workers)
{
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
    return failures;
}

void runInWorkers(const LoadedComparison &comparison, const std::vector<RunCell> &cells, const RunnerOptions &options)
{
    int pipeFds[2];
    if (::pipe(pipeFds) != 0)
        throw Error("cannot create a pipe for worker progress");
    std::fflush(stdout);  // or each worker would print what is buffered again
    std::vector<pid_t> workers;
    for (unsigned int w = 0; w < options.jobs; ++w)
    {
        pid_t pid = ::fork();
        if (pid < 0)
            throw Error("cannot start worker process");
        if (pid == 0)
        {
            ::close(pipeFds[0]);
            runWorker(comparison, cells, options, w, pipeFds[1]);
        }
        workers.push_back(pid);
    }
    ::close(pipeFds[1]);
    // Each line is one finished run; lines are shorter than PIPE_BUF, so workers' writes never interleave.
    FILE *in = ::fdopen(pipeFds[0], "r");
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, in))
    {
        FinishedRun finished{buffer, nullptr};
        if (!finished.description.empty() && finished.description.back() == '\n')
            finished.description.pop_back();
        if (options.onFinished)
            options.onFinished(finished);
    }
    std::fclose(in);
    const std::string failures = collectWorkers(workers);
    if (!failures.empty())
        throw Error("comparison incomplete:" + failures + " finished runs are kept in " + options.recordsDir.string() +
                    "; continue with --resume");
}

}  // namespace

LoadedComparison loadComparison(const ComparisonSpec &spec)
{
    std::vector<std::shared_ptr<PlanningProblem>> problems;
    std::vector<std::string> sceneNames;
    std::set<std::string> names;
    for (const std::string &file : spec.scenes)
    {
        auto problem = std::make_shared<PlanningProblem>(PlanningProblem::load(file));
        if (!problem->usable())
            throw JobFailed(!problem->startStatus().valid ? problem->startStatus().message :
                                                            problem->goalStatus().message);
        if (!names.insert(problem->scene().name).second)
            throw Error(file + ": another scene in this comparison is also named '" + problem->scene().name + "'");
        sceneNames.push_back(problem->scene().name);
        problems.push_back(problem);
    }
    return prepareComparison(spec, std::move(problems), std::move(sceneNames));
}

LoadedComparison prepareComparison(ComparisonSpec spec, std::vector<std::shared_ptr<PlanningProblem>> problems,
                                   std::vector<std::string> sceneNames)
{
    LoadedComparison c;
    c.cells = runnableCells(spec, problems, sceneNames);
    spec.inputs = currentInputs(spec, problems);
    c.spec = std::move(spec);
    c.problems = std::move(problems);
    c.sceneNames = std::move(sceneNames);
    return c;
}

void checkPlannerConfigs(const LoadedComparison &comparison)
{
    for (const auto &p : comparison.spec.planners)
    {
        auto planner = PlannerRegistry::global().allocate(p.planner, comparison.problems.front()->spaceInformation());
        applyPlannerParams(*planner, p.params);
    }
}

std::vector<RunCell> cellsWithoutRecords(const std::vector<RunCell> &cells, const std::vector<RunRecord> &records)
{
    std::set<std::size_t> done;
    for (const auto &r : records)
        done.insert(r.cell);
    std::vector<RunCell> todo;
    for (const auto &c : cells)
        if (!done.count(c.index))
            todo.push_back(c);
    return todo;
}

std::string describeRun(const RunRecord &r)
{
    std::ostringstream out;
    out << r.scene << " " << r.label << " #" << r.run << ": " << (r.solved() ? "solved" : "not solved") << " in "
        << r.number("time") << " s";
    return out.str();
}

void runComparison(const LoadedComparison &comparison, const std::vector<RunCell> &cells, const RunnerOptions &options)
{
    if (options.jobs <= 1 || cells.size() <= 1)
        runHere(comparison, cells, options);
    else
        runInWorkers(comparison, cells, options);
}

}  // namespace pathlab::core
