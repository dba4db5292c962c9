#pragma once
/// @file
/// Planning and comparisons off the GUI thread. Each controller owns one QThread at a time; results come back
/// as signals on the GUI thread (the QThread object lives there, so its finished() is delivered there).
/// Cancel sets the std::atomic<bool> that core's termination condition polls.

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <QtCore/QObject>
#include <QtCore/QString>

#include "pathlab/core/ComparisonRunner.h"
#include "pathlab/core/Metrics.h"
#include "pathlab/core/Planning.h"

QT_FORWARD_DECLARE_CLASS(QThread)

namespace pathlab::gui
{

/// One plan and the metrics of its path.
struct PlanOutcome
{
    core::PlanResult result;
    std::optional<core::PathMetrics> metrics;  ///< set when there is a path
    std::string error;                         ///< core's message when plan() threw (bad parameter, ...)
};

/// What both controllers share: one worker QThread at a time, a cancel flag its work polls, wait(), and the
/// hand-over of the finished thread on the GUI thread (exactly once, whether wait() or the queued finished()
/// signal gets there first).
class WorkerController : public QObject
{
    Q_OBJECT

public:
    bool isRunning() const
    {
        return thread_ != nullptr;
    }
    /// Asks the running work to stop (through the termination condition, or between runs).
    void cancel()
    {
        cancel_ = true;
    }
    /// Blocks until the worker is done (tests, shutdown); true when it finished within @p ms (< 0: no limit).
    bool wait(int ms);

protected:
    explicit WorkerController(QObject *parent) : QObject(parent) {}
    /// Clears the cancel flag and runs @p work in a new thread named @p name. Ignored while one runs.
    void launch(std::function<void()> work, const QString &name);
    /// The flag the work polls; core's PlanRequest::cancel may point at it.
    std::atomic<bool> &cancelFlag()
    {
        return cancel_;
    }
    /// On the GUI thread, once the worker thread has ended and is gone.
    virtual void workFinished() = 0;

private:
    void onThreadFinished(unsigned generation);
    QThread *thread_ = nullptr;
    unsigned generation_ = 0;  ///< the worker a queued finished() belongs to (wait() may have handled it)
    std::atomic<bool> cancel_{false};
};

/// Runs core::plan() in a worker thread.
class PlanController : public WorkerController
{
    Q_OBJECT
public:
    explicit PlanController(QObject *parent = nullptr);
    ~PlanController() override;

    /// Starts planning; ignored while a plan runs. The problem is shared, so the document may change meanwhile.
    void start(std::shared_ptr<const core::PlanningProblem> problem, core::PlanRequest request);
    // cancel(): planningFinished() follows with PlanResult::cancelled.
    const std::optional<PlanOutcome> &lastOutcome() const
    {
        return last_;
    }

signals:
    void planningStarted();
    /// On the GUI thread; lastOutcome() holds the same outcome.
    void planningFinished();

private:
    void workFinished() override;

    PlanOutcome pending_;  ///< written by the worker, read after it finished
    std::optional<PlanOutcome> last_;
};

/// Runs a comparison's cells one after another through core's comparison runner (core::runComparison, in this
/// process: fork() is no option in a process with Qt's threads) in a worker thread, checking Cancel between
/// runs; each run is bounded by its time limit.
class CompareController : public WorkerController
{
    Q_OBJECT
public:
    explicit CompareController(QObject *parent = nullptr);
    ~CompareController() override;

    /// @throws core::Error for an unknown planner or parameter (checked before any run, as `pathlab compare` does).
    void start(core::LoadedComparison comparison);
    bool wasCancelled() const
    {
        return cancelled_;
    }
    const core::LoadedComparison &job() const
    {
        return job_;
    }
    /// Finished runs so far (a copy; safe while running).
    std::vector<core::RunRecord> records() const;
    std::size_t totalRuns() const
    {
        return job_.cells.size();
    }

signals:
    void comparisonStarted(int totalRuns);
    /// After each run, on the GUI thread.
    void runFinished(int done, int total, const QString &what);
    void comparisonFinished();
    void comparisonFailed(const QString &message);

private:
    void workFinished() override;

    bool cancelled_ = false;
    core::LoadedComparison job_;
    mutable std::mutex mutex_;
    std::vector<core::RunRecord> records_;
    std::string error_;
};

}  // namespace pathlab::gui
