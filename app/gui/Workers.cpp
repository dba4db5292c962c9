#include "Workers.h"

#include <QtCore/QThread>

#include "pathlab/core/Error.h"

namespace pathlab::gui
{

void WorkerController::launch(std::function<void()> work, const QString &name)
{
    if (thread_ != nullptr)
        return;
    cancel_ = false;
    thread_ = QThread::create(std::move(work));
    thread_->setObjectName(name);
    connect(thread_, &QThread::finished, this, [this, g = generation_]() { onThreadFinished(g); });
    thread_->start();
}

bool WorkerController::wait(int ms)
{
    if (thread_ == nullptr)
        return true;
    const bool done = ms < 0 ? thread_->wait() : thread_->wait(ms);
    if (done)
        onThreadFinished(generation_);
    return done;
}

void WorkerController::onThreadFinished(unsigned generation)
{
    if (thread_ == nullptr || generation != generation_)
        return;  // wait() already handled this worker
    thread_->wait();
    delete thread_;
    thread_ = nullptr;
    ++generation_;
    workFinished();
}

PlanController::PlanController(QObject *parent) : WorkerController(parent) {}

PlanController::~PlanController()
{
    cancel();
    wait(-1);
}

void PlanController::start(std::shared_ptr<const core::PlanningProblem> problem, core::PlanRequest request)
{
    if (isRunning() || !problem)
        return;
    request.cancel = &cancelFlag();
    pending_ = {};
    launch(
        [this, problem = std::move(problem), request]()
        {
            try
            {
                pending_.result = core::plan(*problem, request);
                if (!pending_.result.jointPath.empty())
                    pending_.metrics = core::computePlanMetrics(*problem, pending_.result);
            }
            catch (const std::exception &e)
            {
                pending_.error = e.what();
            }
        },
        QStringLiteral("pathlab-plan"));
    emit planningStarted();  // after launch(): slots see isRunning(); finished() is queued, so it comes later
}

void PlanController::workFinished()
{
    last_ = std::move(pending_);
    emit planningFinished();
}

CompareController::CompareController(QObject *parent) : WorkerController(parent) {}

CompareController::~CompareController()
{
    cancel();
    wait(-1);
}

void CompareController::start(core::LoadedComparison comparison)
{
    if (isRunning())
        return;
    if (comparison.problems.empty() || comparison.spec.planners.empty() || comparison.spec.runs == 0)
        throw core::Error("compare: choose at least one planner and one run");
    core::checkPlannerConfigs(comparison);
    job_ = std::move(comparison);
    {
        std::lock_guard lock(mutex_);
        records_.clear();
        error_.clear();
    }
    cancelled_ = false;
    const int total = static_cast<int>(job_.cells.size());
    launch(
        [this, total]()
        {
            int done = 0;
            core::RunnerOptions options;
            options.cancel = &cancelFlag();
            options.onFinished = [this, total, &done](core::FinishedRun &run)
            {
                const core::RunRecord &record = *run.record;
                const QString what = QStringLiteral("%1 #%2: %3 in %4 s")
                                         .arg(QString::fromStdString(record.label))
                                         .arg(record.run)
                                         .arg(record.solved() ? QStringLiteral("solved") : QStringLiteral("not solved"))
                                         .arg(record.number("time"), 0, 'g', 3);
                {
                    std::lock_guard lock(mutex_);
                    records_.push_back(std::move(*run.record));
                }
                ++done;
                QMetaObject::invokeMethod(
                    this, [this, done, total, what]() { emit runFinished(done, total, what); }, Qt::QueuedConnection);
            };
            try
            {
                core::runComparison(job_, job_.cells, options);
            }
            catch (const std::exception &e)
            {
                std::lock_guard lock(mutex_);
                error_ = e.what();
            }
        },
        QStringLiteral("pathlab-compare"));
    emit comparisonStarted(total);
}

std::vector<core::RunRecord> CompareController::records() const
{
    std::lock_guard lock(mutex_);
    return records_;
}

void CompareController::workFinished()
{
    cancelled_ = cancelFlag();
    std::string error;
    {
        std::lock_guard lock(mutex_);
        error = error_;
    }
    if (!error.empty())
        emit comparisonFailed(QString::fromStdString(error));
    emit comparisonFinished();
}

}  // namespace pathlab::gui
