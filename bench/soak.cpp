// Soak (issue 6): many plans across the paper scenes and planners in one process, reporting resident memory
// (VmRSS, VmHWM from /proc/self/status) at start, after warm-up and at the end. Memory that keeps growing
// after warm-up is a leak: caches and pools (FCL contexts, OMPL's planner-allocator tables) fill during
// warm-up and stay flat afterwards.
//
//   soak [--plans N] [--warmup W] [--time S] [--planner NAME] [--skip A,B,...] [--max-growth-mib M]
//        [--max-heap-growth-mib H]
// --skip leaves planners out: OMPL 1.5.2's SST (SST::monteCarloProp) and LazyPRM/LazyPRMstar (LazyPRM::solve)
// leak a state per rejected sample (valgrind --leak-check=full: "definitely lost", allocated by
// RealVectorStateSpace::allocState inside those functions), about 30 KiB and 8 KiB per 5 ms plan, and
// SORRTstar's OrderedInfSampler::createBatch leaks the states of its batches (about 6 KiB per 2 ms plan); with
// them in, RSS grows for a reason outside PathLab. RSS is read after malloc_trim(), beside the heap's bytes in
// use (mallinfo2), so freed pages of a plan's peak do not read as growth.
// With --max-growth-mib it exits 1 when RSS at the end exceeds RSS after warm-up by more than M MiB, and with
// --max-heap-growth-mib when the heap's bytes in use grew by more than H MiB: the finer gauge, without RSS's
// page granularity (SST left in grows it by 0.6 MiB in the CTest run). The CTest test `soak.rss_flat` runs a
// short version; the 10,000-plan soak runs by hand.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <malloc.h>

#include <CLI/CLI.hpp>

#include <ompl/util/Console.h>

#include "pathlab/core/Metrics.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"

#include "BenchCli.h"

using namespace pathlab::core;
using pathlab::bench::numberIn;
namespace fs = std::filesystem;

namespace
{

/// RSS once the allocator has handed its free pages back (malloc_trim), and the heap's bytes in use. Without the
/// trim, a time-limited plan that happens to build a larger tree than any warm-up plan (more likely on a loaded
/// machine) leaves freed pages resident, and that peak would read as growth; a leak stays resident either way.
struct Measured
{
    MemoryUsage usage;
    double heapInUseMiB = 0.0;
};

Measured measure()
{
    malloc_trim(0);
    Measured m;
    m.usage = currentMemoryUsage();
    const struct mallinfo2 info = mallinfo2();
    m.heapInUseMiB = static_cast<double>(info.uordblks + info.hblkhd) / (1024.0 * 1024.0);
    return m;
}

int soak(long plans, long warmup, double time, const std::string &only, const std::vector<std::string> &skip,
         double maxGrowth, double maxHeapGrowth);

}  // namespace

int main(int argc, char **argv)
{
    long plans = 10000, warmup = 500;
    double time = 0.01, maxGrowth = -1.0, maxHeapGrowth = -1.0;
    std::string only;  // --planner NAME: one planner only (to find which one grows)
    std::vector<std::string> skip;
    CLI::App app{"soak: many plans in one process, resident memory at start, after warm-up and at the end"};
    app.add_option("--plans", plans, "Plans to run")->capture_default_str()->check(numberIn(1, 1e8));
    app.add_option("--warmup", warmup, "Plans before the after-warm-up measurement (fewer than --plans)")
        ->capture_default_str()
        ->check(numberIn(0, 1e8));
    app.add_option("--time", time, "Time limit per plan in seconds")
        ->capture_default_str()
        ->check(numberIn(1e-6, 3600));
    app.add_option("--planner", only, "One planner only (to find which one grows)");
    app.add_option("--skip", skip, "Planners to leave out")->delimiter(',')->allow_extra_args(false);
    app.add_option("--max-growth-mib", maxGrowth, "Exit 1 when RSS grows more than this after warm-up")
        ->check(numberIn(0, 1e6));
    app.add_option("--max-heap-growth-mib", maxHeapGrowth,
                   "Exit 1 when the heap's bytes in use grow more than this after warm-up")
        ->check(numberIn(0, 1e6));
    try
    {
        app.parse(argc, argv);
        if (warmup >= plans)
            throw CLI::ValidationError("--warmup", "must be less than --plans (" + std::to_string(plans) + "), got " +
                                                       std::to_string(warmup));
        const std::vector<std::string> known = PlannerRegistry::global().names();
        std::vector<std::string> named = skip;
        if (!only.empty())
            named.push_back(only);
        for (const std::string &name : named)
            if (std::find(known.begin(), known.end(), name) == known.end())
                throw CLI::ValidationError(name == only ? "--planner" : "--skip",
                                           "no planner named '" + name + "' (see `pathlab planners`)");
    }
    catch (const CLI::ParseError &e)
    {
        return app.exit(e);
    }
    try
    {
        return soak(plans, warmup, time, only, skip, maxGrowth, maxHeapGrowth);
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "soak: %s\n", e.what());
        return 1;
    }
}

namespace
{

int soak(long plans, long warmup, double time, const std::string &only, const std::vector<std::string> &skip,
         double maxGrowth, double maxHeapGrowth)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const Measured start = measure();
    std::vector<PlanningProblem> problems;
    for (const auto &e : fs::directory_iterator(fs::path(PATHLAB_SOURCE_DIR) / "scenes/paper"))
        if (e.path().extension() == ".yaml")
            problems.push_back(PlanningProblem::load(e.path()));
    // Every planner PathLab ships, each on every paper scene in turn.
    std::vector<std::string> planners;
    for (const std::string &name : only.empty() ? PlannerRegistry::global().names() : std::vector<std::string>{only})
        if (std::find(skip.begin(), skip.end(), name) == skip.end())
            planners.push_back(name);
    std::printf("soak: %zu scenes, %zu planners, %ld plans (%ld warm-up), %.3f s limit each\n", problems.size(),
                planners.size(), plans, warmup, time);
    std::printf("soak: start          VmRSS %8.1f MiB  VmHWM %8.1f MiB  heap in use %8.1f MiB\n", start.usage.rssMiB,
                start.usage.peakRssMiB, start.heapInUseMiB);
    Measured afterWarmup{};
    long solved = 0, done = 0;
    for (long i = 0; done < plans; ++i)
    {
        const PlanningProblem &p = problems[static_cast<std::size_t>(i) % problems.size()];
        const std::string &planner = planners[static_cast<std::size_t>(i / problems.size()) % planners.size()];
        if (planner == kBezierPaperName && !p.scene().bezier)
            continue;
        PlanRequest request;
        request.planner = planner;
        request.timeLimit = time;
        request.seed = static_cast<unsigned int>(i + 1);
        solved += plan(p, request).solved;
        ++done;
        if (done == warmup)
        {
            afterWarmup = measure();
            std::printf("soak: after warm-up  VmRSS %8.1f MiB  VmHWM %8.1f MiB  heap in use %8.1f MiB  (%ld plans)\n",
                        afterWarmup.usage.rssMiB, afterWarmup.usage.peakRssMiB, afterWarmup.heapInUseMiB, done);
        }
        if (done % 1000 == 0)
        {
            const Measured m = measure();
            std::printf("soak: %6ld plans    VmRSS %8.1f MiB  VmHWM %8.1f MiB  heap in use %8.1f MiB\n", done,
                        m.usage.rssMiB, m.usage.peakRssMiB, m.heapInUseMiB);
            std::fflush(stdout);
        }
    }
    const Measured end = measure();
    std::printf(
        "soak: end            VmRSS %8.1f MiB  VmHWM %8.1f MiB  heap in use %8.1f MiB  (%ld plans, %ld solved)\n",
        end.usage.rssMiB, end.usage.peakRssMiB, end.heapInUseMiB, done, solved);
    const double growth = end.usage.rssMiB - afterWarmup.usage.rssMiB;
    std::printf("soak: growth after warm-up %.1f MiB (heap in use %+.2f MiB)\n", growth,
                end.heapInUseMiB - afterWarmup.heapInUseMiB);
    int status = 0;
    if (maxGrowth >= 0.0 && growth > maxGrowth)
    {
        std::printf("soak: FAILED: RSS grew %.1f MiB after warm-up (bound %.1f MiB)\n", growth, maxGrowth);
        status = 1;
    }
    const double heapGrowth = end.heapInUseMiB - afterWarmup.heapInUseMiB;
    if (maxHeapGrowth >= 0.0 && heapGrowth > maxHeapGrowth)
    {
        std::printf("soak: FAILED: the heap's bytes in use grew %.2f MiB after warm-up (bound %.2f MiB)\n", heapGrowth,
                    maxHeapGrowth);
        status = 1;
    }
    return status;
}

}  // namespace
