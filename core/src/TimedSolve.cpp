#include "pathlab/core/TimedSolve.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <ompl/util/String.h>

#include "pathlab/core/Metrics.h"
#include "pathlab/core/StopChecksScope.h"

namespace pathlab::core
{

namespace ob = ompl::base;
using Clock = std::chrono::steady_clock;

namespace
{

/// The thread that samples progress properties and watches memory while solve() runs. Started before the timed
/// interval, it waits for begin(); finish() is called after the interval.
class RunSampler
{
public:
    RunSampler(const ob::Planner::PlannerProgressProperties *properties, double period, double memoryLimitMb,
               double startRssMiB)
      : properties_(properties)
      , period_(std::max(Clock::duration(1),
                         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(period))))
      , memoryLimitMb_(memoryLimitMb)
      , startRssMiB_(startRssMiB)
      , thread_([this] { loop(); })
    {
    }
    ~RunSampler()
    {
        finish();
    }
    RunSampler(const RunSampler &) = delete;
    RunSampler &operator=(const RunSampler &) = delete;

    /// The run starts now: samples are timed from here.
    void begin()
    {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            origin_ = Clock::now();
            started_ = true;
        }
        wake_.notify_one();
    }
    /// Stops the thread (waiting for a sample being taken) and hands over the samples.
    ompl::tools::Benchmark::RunProgressData finish()
    {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
        }
        wake_.notify_one();
        if (thread_.joinable())
            thread_.join();
        return std::move(samples_);
    }
    /// Read by the termination condition in the planner's loop: one relaxed load.
    const std::atomic<bool> &memoryExceeded() const
    {
        return memoryExceeded_;
    }

private:
    void loop()
    {
        std::unique_lock<std::mutex> lock(mutex_);
        wake_.wait(lock, [this] { return started_ || done_; });
        Clock::time_point next = origin_ + period_;
        while (!wake_.wait_until(lock, next, [this] { return done_; }))
        {
            lock.unlock();
            sample();
            // The next point of the period grid after now: a slow sample skips points rather than bunching the
            // following ones (ompl_benchmark_statistics refuses two samples of one run at the same time).
            const Clock::time_point now = Clock::now();
            while (next <= now)
                next += period_;
            lock.lock();
        }
    }

    void sample()
    {
        if (properties_ != nullptr)
        {
            std::map<std::string, std::string> data;
            data["time REAL"] = ompl::toString(std::chrono::duration<double>(Clock::now() - origin_).count());
            for (const auto &[name, read] : *properties_)
                data[name] = read();
            samples_.push_back(std::move(data));
        }
        if (memoryLimitMb_ > 0.0 && currentMemoryUsage().rssMiB - startRssMiB_ > memoryLimitMb_)
            memoryExceeded_.store(true, std::memory_order_relaxed);
    }

    const ob::Planner::PlannerProgressProperties *properties_;  // null: memory only
    const Clock::duration period_;
    const double memoryLimitMb_;
    const double startRssMiB_;
    std::mutex mutex_;
    std::condition_variable wake_;
    bool started_ = false;
    bool done_ = false;
    Clock::time_point origin_;
    std::atomic<bool> memoryExceeded_{false};
    ompl::tools::Benchmark::RunProgressData samples_;  // the sampler's until finish() has joined it
    std::thread thread_;                               // last: starts once every member above exists
};

}  // namespace

TimedSolveResult timedSolve(ob::Planner &planner, const TimedSolveRequest &request)
{
    if (!planner.isSetup())
        planner.setup();
    TimedSolveResult result;
    const bool sampleProgress = request.progressPeriod > 0.0 && !planner.getPlannerProgressProperties().empty();
    if (sampleProgress)
    {
        result.progressPropertyNames.emplace_back("time REAL");
        for (const auto &property : planner.getPlannerProgressProperties())
            result.progressPropertyNames.push_back(property.first);
        std::sort(result.progressPropertyNames.begin(), result.progressPropertyNames.end());
    }
    const double startRss = currentMemoryUsage().rssMiB;
    std::optional<RunSampler> sampler;
    if (sampleProgress || request.memoryLimitMb > 0.0)
        sampler.emplace(sampleProgress ? &planner.getPlannerProgressProperties() : nullptr,
                        sampleProgress ? request.progressPeriod : kDefaultProgressPeriod, request.memoryLimitMb,
                        startRss);

    // The timed condition starts here, as plan()'s; the sampler's memory stop and the caller's cancel join it only
    // when there are any.
    const std::atomic<bool> *memory = sampler ? &sampler->memoryExceeded() : nullptr;
    const std::atomic<bool> *cancel = request.cancel;
    const auto stopped = [memory, cancel]
    {
        return (memory != nullptr && memory->load(std::memory_order_relaxed)) ||
               (cancel != nullptr && cancel->load(std::memory_order_relaxed));
    };
    ob::PlannerTerminationCondition timed = ob::timedPlannerTerminationCondition(request.timeLimit);
    const ob::PlannerTerminationCondition condition =
        memory == nullptr && cancel == nullptr ?
            timed :
            ob::plannerOrTerminationCondition(timed, ob::PlannerTerminationCondition(stopped));
    {
        const StopChecksScope stopChecks(condition);
        if (sampler)
            sampler->begin();
        const Clock::time_point start = Clock::now();
        try
        {
            result.status = planner.solve(condition);
        }
        catch (const std::exception &e)
        {
            result.status = ob::PlannerStatus::CRASH;
            result.error = e.what();
        }
        result.solveTime = std::chrono::duration<double>(Clock::now() - start).count();
    }
    if (sampler)
    {
        result.progress = sampler->finish();
        result.memoryLimitReached = sampler->memoryExceeded().load();
    }
    result.cancelled = cancel != nullptr && cancel->load();
    const MemoryUsage after = currentMemoryUsage();
    result.memoryMb = std::max(0.0, after.rssMiB - startRss);
    result.peakRssMiB = after.peakRssMiB;
    return result;
}

std::string progressLogBlock(const std::vector<std::string> &names,
                             const std::vector<ompl::tools::Benchmark::RunProgressData> &runs)
{
    if (runs.empty())
        return {};
    std::ostringstream out;
    out << names.size() << " progress properties for each run\n";
    for (const std::string &name : names)
        out << name << '\n';
    out << runs.size() << " runs\n";
    for (const auto &run : runs)
    {
        for (const auto &sample : run)
        {
            for (const std::string &name : names)
            {
                if (const auto it = sample.find(name); it != sample.end())
                    out << it->second;
                out << ',';
            }
            out << ';';
        }
        out << '\n';
    }
    return out.str();
}

}  // namespace pathlab::core
