// Issue 6, "Faults and load": planning stops within 50 ms of a cancel or a deadline, for every planner PathLab
// ships (the whole global registry: OMPL's geometric planners and PathLab's own) on every paper scene.
//
// Latency is measured from the moment the stop takes effect to the planner's solve() returning, through
// PlanRequest::onSolveStart/onSolveEnd, so loading the scene, allocating the planner and the re-check after
// solve() are not counted. Three ways to stop, each tried on every (scene, planner):
//   - cancel at start: PlanRequest::cancel is set the instant solve() starts, so whatever a planner does
//     before it first looks at the termination condition (FMT*'s batch of samples, PRM's roadmap threads) counts;
//   - cancel part-way: set from another thread 15 ms into solve(), as the GUI's Cancel button does;
//   - deadline: a 40 ms time limit.
// When a planner finishes before the stop, there is nothing to measure for that try. On a loaded 2-core CI
// machine one try can be descheduled; an over-bound try is repeated (up to five tries in all) and fails only if every
// measured try exceeds the bound, so a planner that ignores the condition (it would exceed it every time) still fails.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include <ompl/util/Console.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"

#include "../support/PaperScenes.h"

using namespace pathlab::core;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace
{

constexpr double kBoundSeconds = 0.050 * PATHLAB_TEST_TIME_SCALE;  // the bound (x10 in sanitizer trees)
constexpr int kTries = 5;                                          // first try plus repeats for a descheduled outlier
constexpr auto kCancelDelay = std::chrono::milliseconds(15);
constexpr double kDeadlineSeconds = 0.040;

enum class Stop
{
    CancelAtStart,
    CancelPartWay,
    Deadline
};

const char *stopName(Stop s)
{
    switch (s)
    {
        case Stop::CancelAtStart:
            return "cancel at start";
        case Stop::CancelPartWay:
            return "cancel part-way";
        case Stop::Deadline:
            return "deadline";
    }
    return "?";
}

/// One try: the latency in seconds, or nothing when solve() returned before the stop took effect.
std::optional<double> tryStop(const PlanningProblem &problem, const std::string &planner, Stop stop)
{
    std::atomic<bool> cancel{false};
    std::mutex mutex;
    std::condition_variable started;
    bool running = false, finished = false;
    Clock::time_point solveStart, solveEnd, stopAt;
    bool stopped = false;

    PlanRequest request;
    request.planner = planner;
    request.timeLimit = stop == Stop::Deadline ? kDeadlineSeconds : 10.0;
    request.cancel = &cancel;
    request.onSolveStart = [&]
    {
        std::lock_guard<std::mutex> lock(mutex);
        solveStart = Clock::now();
        if (stop == Stop::CancelAtStart)
        {
            stopAt = solveStart;
            stopped = true;
            cancel = true;
        }
        running = true;
        started.notify_all();
    };
    request.onSolveEnd = [&]
    {
        std::lock_guard<std::mutex> lock(mutex);
        solveEnd = Clock::now();
        finished = true;
        started.notify_all();
    };

    std::thread canceller;
    if (stop == Stop::CancelPartWay)
        canceller = std::thread(
            [&]
            {
                std::unique_lock<std::mutex> lock(mutex);
                started.wait(lock, [&] { return running; });
                // Wakes early when solve() ends first: then there is nothing to cancel.
                if (started.wait_until(lock, solveStart + kCancelDelay, [&] { return finished; }))
                    return;
                stopAt = Clock::now();
                stopped = true;
                cancel = true;
            });
    PlanResult result = plan(problem, request);
    if (canceller.joinable())
        canceller.join();
    std::lock_guard<std::mutex> lock(mutex);
    EXPECT_TRUE(running && finished) << planner << ": the solve hooks were not called";
    if (stop == Stop::Deadline)
    {
        stopAt =
            solveStart + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kDeadlineSeconds));
        stopped = solveEnd > stopAt;
    }
    else if (stopped)
    {
        EXPECT_TRUE(result.cancelled) << planner << ": PlanResult::cancelled not set";
    }
    if (!stopped || solveEnd < stopAt)
        return std::nullopt;
    return std::chrono::duration<double>(solveEnd - stopAt).count();
}

using pathlab::test::paperScenes;

/// Worst accepted latency per planner over every scene and stop, printed at the end of the program.
std::map<std::string, double> &worst()
{
    static std::map<std::string, double> table;
    return table;
}

class LatencyReport : public ::testing::Environment
{
public:
    void SetUp() override
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    }
    void TearDown() override
    {
        if (worst().empty())
            return;
        std::printf("\nworst stop-to-return latency per planner (ms):\n");
        for (const auto &[planner, seconds] : worst())
            std::printf("  %-24s %7.2f\n", planner.c_str(), seconds * 1000.0);
    }
};
[[maybe_unused]] ::testing::Environment *const kReport = ::testing::AddGlobalTestEnvironment(new LatencyReport);

class CancelLatency : public ::testing::TestWithParam<std::string>
{
};

TEST_P(CancelLatency, EveryPlannerStopsWithin50ms)
{
    const fs::path file = pathlab::test::paperScene(GetParam());
    const PlanningProblem problem = PlanningProblem::load(file);
    ASSERT_TRUE(problem.usable());
    const std::vector<std::string> planners = PlannerRegistry::global().names();
    ASSERT_GE(planners.size(), 39u)
        << "OMPL's 35 geometric planners (not LazyLBTRRT, see PlannerRegistry.cpp) and PathLab's own";
    int measured = 0;
    for (const std::string &planner : planners)
    {
        if (planner == kBezierPaperName && !problem.scene().bezier)
            continue;  // needs the scene's control points; no such cells in a comparison either
        for (Stop stop : {Stop::CancelAtStart, Stop::CancelPartWay, Stop::Deadline})
        {
            std::optional<double> best;
            std::vector<double> tries;
            for (int t = 0; t < kTries; ++t)
            {
                std::optional<double> latency = tryStop(problem, planner, stop);
                if (!latency)
                {
                    if (tries.empty())
                        break;  // finished before the stop: nothing to measure
                    continue;   // a repeat that finished first measures nothing either: try again
                }
                tries.push_back(*latency);
                best = std::min(best.value_or(*latency), *latency);
                if (*best <= kBoundSeconds)
                    break;
            }
            if (!best)
                continue;
            ++measured;
            double &w = worst()[planner];
            w = std::max(w, *best);
            std::string all;
            for (double x : tries)
                all += " " + std::to_string(x * 1000.0).substr(0, 6);
            EXPECT_LE(*best, kBoundSeconds) << planner << " on " << GetParam() << ", " << stopName(stop)
                                            << ": every try took longer than 50 ms to return (ms:" << all << ")";
        }
    }
    // Cancel at start always has something to measure, so every planner was measured at least once.
    EXPECT_GE(measured, static_cast<int>(planners.size()) - 1);
}

std::vector<std::string> sceneNames()
{
    std::vector<std::string> names;
    for (const auto &f : paperScenes())
        names.push_back(f.stem().string());
    return names;
}

INSTANTIATE_TEST_SUITE_P(PaperScenes, CancelLatency, ::testing::ValuesIn(sceneNames()),
                         [](const ::testing::TestParamInfo<std::string> &info) { return info.param; });

}  // namespace
