#include "Workers.h"

#include <QtCore/QThread>

#include "pathlab/core/Error.h"
#include "pathlab/core/PlannerRegistry.h"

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

void CompareController::start(CompareJob job)
{
    if (isRunning())
        return;
    if (job.problems.empty() || job.spec.planners.empty() || job.spec.runs == 0)
        throw core::Error("compare: choose at least one planner and one run");
    for (const auto &p : job.spec.planners)
    {
        auto planner = core::PlannerRegistry::global().allocate(p.planner, job.problems.front()->spaceInformation());
        core::applyPlannerParams(*planner, p.params);
    }
    job_ = std::move(job);
    cells_.clear();
    // As `pathlab compare`: the paper's Bezier method has no cells in scenes without control points.
    for (const core::RunCell &c : core::runMatrix(job_.spec, job_.sceneNames))
        if (job_.spec.planners[c.planner].planner != core::kBezierPaperName || job_.problems[c.scene]->scene().bezier)
            cells_.push_back(c);
    {
        std::lock_guard lock(mutex_);
        records_.clear();
        error_.clear();
    }
    cancelled_ = false;
    const int total = static_cast<int>(cells_.size());
    launch(
        [this, total]()
        {
            int done = 0;
            for (const core::RunCell &cell : cells_)
            {
                if (cancelFlag())
                    break;
                try
                {
                    core::RunRecord record = core::runCell(*job_.problems[cell.scene], job_.spec, cell);
                    const QString what =
                        QStringLiteral("%1 #%2: %3 in %4 s")
                            .arg(QString::fromStdString(record.label))
                            .arg(record.run)
                            .arg(record.solved() ? QStringLiteral("solved") : QStringLiteral("not solved"))
                            .arg(record.number("time"), 0, 'g', 3);
                    {
                        std::lock_guard lock(mutex_);
                        records_.push_back(std::move(record));
                    }
                    ++done;
                    QMetaObject::invokeMethod(
                        this, [this, done, total, what]() { emit runFinished(done, total, what); },
                        Qt::QueuedConnection);
                }
                catch (const std::exception &e)
                {
                    std::lock_guard lock(mutex_);
                    error_ = e.what();
                    break;
                }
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
