// One run timed as plan() times it (TimedSolve.h): solve() alone under a plain timed condition, progress and
// memory sampled by a thread the timed interval never waits for, progress written in OMPL's log format.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "pathlab/core/TimedSolve.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace ot = ompl::tools;
using pathlab::core::progressLogBlock;
using pathlab::core::timedSolve;
using pathlab::core::TimedSolveRequest;
using pathlab::core::TimedSolveResult;
using Clock = std::chrono::steady_clock;

namespace
{

/// A planner that works (busy-waits, checking its termination condition) for a known time, counting iterations,
/// optionally allocating memory as it goes, with progress properties like an anytime planner's.
class BusyPlanner : public ob::Planner
{
public:
    struct Work
    {
        double seconds = 0.0003;
        std::chrono::milliseconds slowProperty{0};  ///< how long reading "iterations" takes
        std::size_t allocateMiBPerMs = 0;           ///< resident memory added per millisecond of work
        bool withProperties = true;
        bool throws = false;
    };

    BusyPlanner(const ob::SpaceInformationPtr &si, Work work) : ob::Planner(si, "Busy"), work_(work)
    {
        if (!work.withProperties)
            return;
        addPlannerProgressProperty("iterations INTEGER",
                                   [this]
                                   {
                                       std::this_thread::sleep_for(work_.slowProperty);
                                       return std::to_string(iterations_.load());
                                   });
        addPlannerProgressProperty("best cost REAL",
                                   [this] { return std::to_string(1.0 / (1.0 + iterations_.load())); });
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
    {
        if (work_.throws)
            throw ompl::Exception("the busy planner fails on purpose");
        const auto end = Clock::now() + std::chrono::duration<double>(work_.seconds);
        auto nextAllocation = Clock::now() + std::chrono::milliseconds(1);
        while (Clock::now() < end)
        {
            ++iterations_;
            if (ptc())
                return ob::PlannerStatus::TIMEOUT;
            if (work_.allocateMiBPerMs > 0 && Clock::now() >= nextAllocation)
            {
                memory_.emplace_back(work_.allocateMiBPerMs << 20, char(1));  // touched: resident
                nextAllocation += std::chrono::milliseconds(1);
            }
        }
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void clear() override
    {
        ob::Planner::clear();
        iterations_ = 0;
        memory_.clear();
    }

private:
    Work work_;
    std::atomic<long> iterations_{0};
    std::vector<std::vector<char>> memory_;
};

ob::SpaceInformationPtr plane()
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    return si;
}

std::shared_ptr<BusyPlanner> busyPlanner(const ob::SpaceInformationPtr &si, BusyPlanner::Work work)
{
    auto planner = std::make_shared<BusyPlanner>(si, work);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(si->getStateSpace()), goal(si->getStateSpace());
    start[0] = start[1] = 0.1;
    goal[0] = goal[1] = 0.9;
    pdef->setStartAndGoalStates(start, goal);
    planner->setProblemDefinition(pdef);
    return planner;
}

/// The smallest solve time of @p runs runs, each at least the planner's work.
double shortestSolveTime(BusyPlanner &planner, const TimedSolveRequest &request, int runs, double work)
{
    double shortest = 1e9;
    for (int i = 0; i < runs; ++i)
    {
        planner.clear();
        const TimedSolveResult r = timedSolve(planner, request);
        EXPECT_EQ(r.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_GE(r.solveTime, work) << "the work is timed by the same clock: never less";
        shortest = std::min(shortest, r.solveTime);
    }
    return shortest;
}

}  // namespace

// A behaviour check, not a speed test: the planners' work is fixed by the clock, and what is checked is that the
// time read is that work and nothing on top inside the timed interval (OMPL 1.5.2's Benchmark, which joins its
// watcher thread there, read 1.25-1.35 ms for 0.15-1.1 ms solves: issue 17). The shortest of 15 runs is compared:
// preemption on a loaded machine only ever adds time to a run, while an overhead inside the interval would be in
// every run. (Under load the median can be off by a millisecond: 3.85 ms for 3 ms at a load average of 10 on 2
// cores.)
TEST(TimedSolve, ReadsAKnownSolveTimeWithin50Microseconds)
{
    const auto si = plane();
    for (const double work : {0.0003, 0.003})
    {
        BusyPlanner::Work w;
        w.seconds = work;
        auto planner = busyPlanner(si, w);
        EXPECT_NEAR(shortestSolveTime(*planner, {}, 15, work), work, 0.00005)
            << "work " << work * 1e3 << " ms, sampled";
        TimedSolveRequest bare;
        bare.progressPeriod = 0.0;
        bare.memoryLimitMb = 0.0;
        EXPECT_NEAR(shortestSolveTime(*planner, bare, 15, work), work, 0.00005)
            << "work " << work * 1e3 << " ms, no sampler";
    }
}

TEST(TimedSolve, SamplesProgressEveryPeriodWithoutWaitingForTheSampler)
{
    const auto si = plane();
    BusyPlanner::Work w;
    w.seconds = 0.1;
    auto planner = busyPlanner(si, w);
    TimedSolveRequest request;
    request.progressPeriod = 0.01;
    const TimedSolveResult r = timedSolve(*planner, request);
    EXPECT_EQ(r.progressPropertyNames, (std::vector<std::string>{"best cost REAL", "iterations INTEGER", "time REAL"}));
    // 0.1 s at 0.01 s: 9 or 10 samples (the tenth is due as solve() returns); fewer when the sampler thread was
    // starved for whole periods on a loaded machine (it then skips the missed points instead of bunching samples).
    EXPECT_GE(r.progress.size(), 5u);
    EXPECT_LE(r.progress.size(), 10u);
    double previousTime = 0.0;
    long previousIterations = 0;
    for (const auto &sample : r.progress)
    {
        ASSERT_EQ(sample.size(), 3u);
        const double t = std::stod(sample.at("time REAL"));
        EXPECT_GT(t, previousTime) << "sample times strictly increase";
        EXPECT_LE(t, r.solveTime + 0.001);
        const long iterations = std::stol(sample.at("iterations INTEGER"));
        EXPECT_GE(iterations, previousIterations);
        previousTime = t;
        previousIterations = iterations;
    }
    ASSERT_FALSE(r.progress.empty());
    EXPECT_GE(std::stod(r.progress.front().at("time REAL")), 0.01) << "never before the first period has passed";
    EXPECT_LT(std::stod(r.progress.front().at("time REAL")), 0.05);

    // A property that takes 5 ms to read, sampled every 0.1 ms, while solve() takes 0.3 ms: a sample is being taken
    // when solve() returns, and the time read is still the work's.
    BusyPlanner::Work slow;
    slow.slowProperty = std::chrono::milliseconds(5);
    auto slowPlanner = busyPlanner(si, slow);
    TimedSolveRequest often;
    often.progressPeriod = 0.0001;
    EXPECT_NEAR(shortestSolveTime(*slowPlanner, often, 5, 0.0003), 0.0003, 0.00005);
}

TEST(TimedSolve, NoProgressPropertiesOrNoPeriodMeansNoSamples)
{
    const auto si = plane();
    BusyPlanner::Work w;
    w.seconds = 0.03;
    w.withProperties = false;
    auto bare = busyPlanner(si, w);
    const TimedSolveResult r = timedSolve(*bare);
    EXPECT_TRUE(r.progressPropertyNames.empty());
    EXPECT_TRUE(r.progress.empty());

    w.withProperties = true;
    auto with = busyPlanner(si, w);
    TimedSolveRequest off;
    off.progressPeriod = 0.0;
    EXPECT_TRUE(timedSolve(*with, off).progress.empty());
}

TEST(TimedSolve, TimeLimitCancelMemoryLimitAndThrowingPlanners)
{
    const auto si = plane();
    BusyPlanner::Work endless;
    endless.seconds = 60.0;
    auto planner = busyPlanner(si, endless);
    TimedSolveRequest limit;
    limit.timeLimit = 0.05;
    const TimedSolveResult timedOut = timedSolve(*planner, limit);
    EXPECT_EQ(timedOut.status, ob::PlannerStatus::TIMEOUT);
    EXPECT_GE(timedOut.solveTime, 0.049);  // the condition starts its clock just before solve()'s is read
    EXPECT_LT(timedOut.solveTime, 0.5);

    std::atomic<bool> cancel{false};
    std::thread canceller(
        [&cancel]
        {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
            cancel = true;
        });
    TimedSolveRequest cancellable;
    cancellable.timeLimit = 30.0;
    cancellable.cancel = &cancel;
    planner->clear();
    const TimedSolveResult cancelled = timedSolve(*planner, cancellable);
    canceller.join();
    EXPECT_EQ(cancelled.status, ob::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(cancelled.cancelled);
    EXPECT_LT(cancelled.solveTime, 5.0);

    // 8 MiB per ms against a 64 MiB limit: stopped by the sampler within a few periods.
    BusyPlanner::Work hungry;
    hungry.seconds = 10.0;
    hungry.allocateMiBPerMs = 8;
    auto hog = busyPlanner(si, hungry);
    TimedSolveRequest memory;
    memory.timeLimit = 10.0;
    memory.memoryLimitMb = 64.0;
    memory.progressPeriod = 0.0;  // memory watched every kDefaultProgressPeriod anyway
    const TimedSolveResult stopped = timedSolve(*hog, memory);
    EXPECT_TRUE(stopped.memoryLimitReached);
    EXPECT_EQ(stopped.status, ob::PlannerStatus::TIMEOUT);
    EXPECT_GT(stopped.memoryMb, 64.0);
    EXPECT_GE(stopped.peakRssMiB, stopped.memoryMb);
    EXPECT_LT(stopped.solveTime, 5.0);
    hog->clear();

    BusyPlanner::Work failing;
    failing.throws = true;
    auto thrower = busyPlanner(si, failing);
    const TimedSolveResult crashed = timedSolve(*thrower);
    EXPECT_EQ(crashed.status, ob::PlannerStatus::CRASH);
    EXPECT_EQ(crashed.error, "the busy planner fails on purpose");
}

namespace
{

/// Lets OMPL's own log writer write an experiment it did not record.
class RecordedBenchmark : public ot::Benchmark
{
public:
    RecordedBenchmark(ompl::geometric::SimpleSetup &setup, const CompleteExperiment &experiment)
      : ot::Benchmark(setup, experiment.name)
    {
        exp_ = experiment;
    }
};

struct Output
{
    int code = -1;
    std::string text;
};

Output shell(const std::string &command)
{
    Output out;
    FILE *pipe = popen((command + " 2>&1").c_str(), "r");
    std::array<char, 4096> buffer{};
    while (pipe && std::fgets(buffer.data(), buffer.size(), pipe))
        out.text += buffer.data();
    const int status = pipe ? pclose(pipe) : -1;
    out.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

}  // namespace

// The progress block is OMPL's to the byte, and ompl_benchmark_statistics fills Planner Arena's progress table from
// it: one row per sample.
TEST(ProgressLogBlock, IsOmplsFormatAndFillsPlannerArenasProgressTable)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const auto si = plane();
    ot::Benchmark::CompleteExperiment experiment;
    experiment.name = "progress_check";
    experiment.host = "test";
    experiment.maxTime = 1.0;
    experiment.maxMem = 1024;
    experiment.runCount = 2;
    ot::Benchmark::PlannerExperiment planner;
    planner.name = "geometric_Busy";
    BusyPlanner::Work w;
    w.seconds = 0.06;
    auto busy = busyPlanner(si, w);
    for (int run = 0; run < 2; ++run)
    {
        busy->clear();
        const TimedSolveResult r = timedSolve(*busy);
        planner.progressPropertyNames = r.progressPropertyNames;
        planner.runsProgressData.push_back(r.progress);
        planner.runs.push_back({{"time REAL", ompl::toString(r.solveTime)}, {"solved BOOLEAN", "1"}});
    }
    experiment.planners.push_back(planner);
    ompl::geometric::SimpleSetup setup(si);
    std::ostringstream written;
    ASSERT_TRUE(RecordedBenchmark(setup, experiment).saveResultsToStream(written));
    const std::string log = written.str();
    const std::string block = progressLogBlock(planner.progressPropertyNames, planner.runsProgressData);
    EXPECT_NE(log.find("\n" + block + ".\n"), std::string::npos) << "ours:\n" << block << "\nOMPL's log:\n" << log;
    EXPECT_EQ(
        block.rfind("3 progress properties for each run\nbest cost REAL\niterations INTEGER\ntime REAL\n2 runs\n", 0),
        0u)
        << block;
    EXPECT_EQ(progressLogBlock(planner.progressPropertyNames, {}), "");

    const fs::path dir = fs::temp_directory_path() / ("pathlab_timed_solve_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    std::ofstream(dir / "progress.log") << log;
    const Output stats =
        shell("ompl_benchmark_statistics " + (dir / "progress.log").string() + " -d " + (dir / "db").string());
    ASSERT_EQ(stats.code, 0) << stats.text;
    const Output rows = shell("sqlite3 " + (dir / "db").string() + " \"SELECT COUNT(*) FROM progress\"");
    ASSERT_EQ(rows.code, 0) << rows.text;
    EXPECT_EQ(std::stoul(rows.text), planner.runsProgressData[0].size() + planner.runsProgressData[1].size());
    EXPECT_GE(std::stoul(rows.text), 8u) << "two runs of 0.06 s at 0.01 s";
    fs::remove_all(dir);
}
