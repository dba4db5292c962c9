#include "PlanningPanel.h"

#include <cmath>

#include <QtCore/QSettings>
#include <QtCore/QTimer>
#include <QtWidgets/QCheckBox>
#include <QtWidgets/QComboBox>
#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QFormLayout>
#include <QtWidgets/QGroupBox>
#include <QtWidgets/QHBoxLayout>
#include <QtWidgets/QLabel>
#include <QtWidgets/QPushButton>
#include <QtWidgets/QScrollArea>
#include <QtWidgets/QSlider>
#include <QtWidgets/QSpinBox>
#include <QtWidgets/QStyle>
#include <QtWidgets/QToolButton>
#include <QtWidgets/QVBoxLayout>

#include "ParamEditor.h"
#include "pathlab/core/Metrics.h"
#include "pathlab/core/PlannerRegistry.h"

namespace pathlab::gui
{

namespace
{

constexpr int kScrubSteps = 1000;

QString originName(core::PlannerOrigin origin)
{
    switch (origin)
    {
        case core::PlannerOrigin::Ompl:
            return QStringLiteral("OMPL");
        case core::PlannerOrigin::PathLab:
            return QStringLiteral("PathLab");
        case core::PlannerOrigin::Plugin:
            return QStringLiteral("plugin");
    }
    return {};
}

QString number(double v, int precision = 3)
{
    return std::isfinite(v) ? QString::number(v, 'g', precision) : QStringLiteral("–");
}

}  // namespace

// Over 120 lines: the panel's widgets built top to bottom in the order the user sees them, each wired as made.
PlanningPanel::PlanningPanel(SceneDocument *document, QWidget *parent)
  : QWidget(parent), document_(document), controller_(new PlanController(this))
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);

    auto *plannerBox = new QGroupBox(tr("Planner"), this);
    auto *plannerLayout = new QVBoxLayout(plannerBox);
    plannerCombo_ = new QComboBox(plannerBox);
    plannerCombo_->setObjectName(QStringLiteral("plannerCombo"));
    plannerCombo_->setMaxVisibleItems(24);
    // PathLab's own first (the paper's methods), then OMPL's, then plugins: one list of every planner.
    for (core::PlannerOrigin origin :
         {core::PlannerOrigin::PathLab, core::PlannerOrigin::Ompl, core::PlannerOrigin::Plugin})
    {
        bool first = true;
        for (const core::PlannerFactory &f : core::PlannerRegistry::global().planners())
        {
            if (f.origin != origin)
                continue;
            if (first && plannerCombo_->count() > 0)
                plannerCombo_->insertSeparator(plannerCombo_->count());
            first = false;
            plannerCombo_->addItem(QStringLiteral("%1  (%2)").arg(QString::fromStdString(f.name), originName(f.origin)),
                                   QString::fromStdString(f.name));
            plannerCombo_->setItemData(plannerCombo_->count() - 1, QString::fromStdString(f.description),
                                       Qt::ToolTipRole);
        }
    }
    plannerLayout->addWidget(plannerCombo_);
    plannerInfo_ = new QLabel(plannerBox);
    plannerInfo_->setWordWrap(true);
    plannerInfo_->setStyleSheet(QStringLiteral("color: #555;"));
    plannerLayout->addWidget(plannerInfo_);
    params_ = new ParamEditor;
    auto *scroll = new QScrollArea(plannerBox);
    scroll->setWidget(params_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setMinimumHeight(90);
    plannerLayout->addWidget(scroll, 1);
    auto *reset = new QPushButton(tr("Reset parameters"), plannerBox);
    connect(reset, &QPushButton::clicked, params_, &ParamEditor::resetToDefaults);
    plannerLayout->addWidget(reset, 0, Qt::AlignRight);
    layout->addWidget(plannerBox, 1);

    auto *runBox = new QGroupBox(tr("Run"), this);
    auto *form = new QFormLayout(runBox);
    timeLimit_ = new QDoubleSpinBox(runBox);
    timeLimit_->setObjectName(QStringLiteral("timeLimit"));
    timeLimit_->setRange(0.01, 3600.0);
    timeLimit_->setDecimals(2);
    timeLimit_->setSuffix(QStringLiteral(" s"));
    timeLimit_->setValue(1.0);
    form->addRow(tr("Time limit"), timeLimit_);
    seed_ = new QSpinBox(runBox);
    seed_->setRange(0, 1 << 30);
    seed_->setSpecialValueText(tr("random"));
    seed_->setToolTip(
        tr("OMPL's process-wide seed; it takes effect only before the first random sample of the "
           "session, so set it before the first plan for reproducible runs."));
    form->addRow(tr("Seed"), seed_);
    simplify_ = new QCheckBox(tr("Simplify the path"), runBox);
    simplify_->setToolTip(tr("Run OMPL's PathSimplifier on the solution"));
    form->addRow(simplify_);
    graph_ = new QCheckBox(tr("Show the planner's graph"), runBox);
    graph_->setObjectName(QStringLiteral("showGraph"));
    graph_->setToolTip(tr("Draw the planner's tree, roadmap or expanded lattice (OMPL PlannerData) in the view"));
    connect(graph_, &QCheckBox::toggled, this, &PlanningPanel::displayChanged);
    form->addRow(graph_);
    auto *buttons = new QHBoxLayout;
    planButton_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Plan"), runBox);
    planButton_->setObjectName(QStringLiteral("planButton"));
    planButton_->setDefault(true);
    cancelButton_ = new QPushButton(style()->standardIcon(QStyle::SP_BrowserStop), tr("Cancel"), runBox);
    cancelButton_->setObjectName(QStringLiteral("cancelButton"));
    buttons->addWidget(planButton_, 1);
    buttons->addWidget(cancelButton_);
    form->addRow(buttons);
    layout->addWidget(runBox);

    auto *resultBox = new QGroupBox(tr("Result"), this);
    auto *resultLayout = new QVBoxLayout(resultBox);
    status_ = new QLabel(tr("No plan yet: choose a planner and press Plan."), resultBox);
    status_->setObjectName(QStringLiteral("planStatus"));
    status_->setWordWrap(true);
    resultLayout->addWidget(status_);
    metrics_ = new QLabel(resultBox);
    metrics_->setObjectName(QStringLiteral("planMetrics"));
    metrics_->setTextFormat(Qt::RichText);
    resultLayout->addWidget(metrics_);
    auto *anim = new QHBoxLayout;
    play_ = new QToolButton(resultBox);
    play_->setObjectName(QStringLiteral("playButton"));
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    play_->setToolTip(tr("Play / pause the arm along the path"));
    play_->setCheckable(true);
    scrub_ = new QSlider(Qt::Horizontal, resultBox);
    scrub_->setObjectName(QStringLiteral("scrubber"));
    scrub_->setRange(0, kScrubSteps);
    scrub_->setToolTip(tr("Drag to move the arm along the path"));
    speed_ = new QComboBox(resultBox);
    for (double s : {0.25, 0.5, 1.0, 2.0, 4.0})
        speed_->addItem(QStringLiteral("%1×").arg(s), s);
    speed_->setCurrentIndex(2);
    speed_->setToolTip(tr("Animation speed (1× = the path's traversal time under the joint limits)"));
    timeLabel_ = new QLabel(resultBox);
    timeLabel_->setMinimumWidth(64);
    anim->addWidget(play_);
    anim->addWidget(scrub_, 1);
    anim->addWidget(speed_);
    anim->addWidget(timeLabel_);
    resultLayout->addLayout(anim);
    layout->addWidget(resultBox);
    layout->setStretch(0, 3);
    layout->setStretch(2, 2);

    timer_ = new QTimer(this);
    timer_->setInterval(33);
    connect(timer_, &QTimer::timeout, this, &PlanningPanel::advanceAnimation);
    connect(play_, &QToolButton::toggled, this, &PlanningPanel::setAnimationPlaying);
    connect(scrub_, &QSlider::valueChanged, this,
            [this]()
            {
                timeLabel_->setText(QStringLiteral("%1 s").arg(duration_ * scrub_->value() / kScrubSteps, 0, 'f', 2));
                emit displayChanged();
            });
    connect(plannerCombo_, &QComboBox::currentIndexChanged, this, &PlanningPanel::onPlannerChanged);
    connect(planButton_, &QPushButton::clicked, this, &PlanningPanel::plan);
    connect(cancelButton_, &QPushButton::clicked, this, &PlanningPanel::cancel);
    connect(controller_, &PlanController::planningFinished, this, &PlanningPanel::onPlanningFinished);
    connect(controller_, &PlanController::planningStarted, this, &PlanningPanel::updateButtons);
    connect(document_, &SceneDocument::planResultChanged, this, &PlanningPanel::onPlanResultChanged);
    connect(document_, &SceneDocument::sceneChanged, this,
            [this]()
            {
                // The first scene gives the space the parameter editor needs.
                if (params_->planner().empty())
                    onPlannerChanged();
                updateButtons();
            });

    QSettings settings;
    const QString saved = settings.value(QStringLiteral("planning/planner"), QStringLiteral("RRTConnect")).toString();
    timeLimit_->setValue(settings.value(QStringLiteral("planning/timeLimit"), 1.0).toDouble());
    if (!setPlanner(saved))
        setPlanner(QStringLiteral("RRTConnect"));
    onPlannerChanged();
    updateButtons();
}

bool PlanningPanel::setPlanner(const QString &name)
{
    const int index = plannerCombo_->findData(name);
    if (index < 0)
        return false;
    plannerCombo_->setCurrentIndex(index);
    return true;
}

QString PlanningPanel::planner() const
{
    return plannerCombo_->currentData().toString();
}

void PlanningPanel::setTimeLimit(double seconds)
{
    timeLimit_->setValue(seconds);
}

double PlanningPanel::timeLimit() const
{
    return timeLimit_->value();
}

void PlanningPanel::onPlannerChanged()
{
    const std::string name = planner().toStdString();
    const core::PlannerFactory *factory = core::PlannerRegistry::global().find(name);
    plannerInfo_->setText(factory != nullptr ? QString::fromStdString(factory->description) : QString());
    if (const auto problem = document_->problem())
    {
        try
        {
            params_->setPlanner(name, problem->spaceInformation());
            QSettings settings;
            const QStringList stored = settings.value(QStringLiteral("planning/params/") + planner()).toStringList();
            std::vector<std::pair<std::string, std::string>> values;
            for (const QString &kv : stored)
                if (const int eq = kv.indexOf('='); eq > 0)
                    values.emplace_back(kv.left(eq).toStdString(), kv.mid(eq + 1).toStdString());
            params_->setValues(values);
        }
        catch (const std::exception &e)
        {
            plannerInfo_->setText(QString::fromStdString(e.what()));
        }
    }
    QSettings().setValue(QStringLiteral("planning/planner"), planner());
}

core::PlanRequest PlanningPanel::request() const
{
    core::PlanRequest r;
    r.planner = planner().toStdString();
    r.timeLimit = timeLimit_->value();
    if (seed_->value() > 0)
        r.seed = static_cast<unsigned int>(seed_->value());
    r.simplify = simplify_->isChecked();
    r.params = params_->changedValues();
    r.keepPlannerData = true;
    return r;
}

void PlanningPanel::plan()
{
    const auto problem = document_->currentProblem();
    if (controller_->isRunning())
        return;
    if (!problem || !document_->problemCurrent())
    {
        status_->setText(tr("<span style='color:#c62828'>The scene cannot be planned: %1</span>")
                             .arg(document_->problemError().toHtmlEscaped()));
        return;
    }
    if (!problem->usable())
    {
        const std::string why =
            !problem->startStatus().valid ? problem->startStatus().message : problem->goalStatus().message;
        status_->setText(tr("<span style='color:#c62828'>%1</span>").arg(QString::fromStdString(why).toHtmlEscaped()));
        return;
    }
    // Remember the user's choices for this planner.
    QSettings settings;
    QStringList stored;
    for (const auto &[k, v] : params_->changedValues())
        stored << QString::fromStdString(k + "=" + v);
    settings.setValue(QStringLiteral("planning/params/") + planner(), stored);
    settings.setValue(QStringLiteral("planning/timeLimit"), timeLimit_->value());
    setAnimationPlaying(false);
    status_->setText(tr("Planning with %1 (up to %2 s)…").arg(planner()).arg(timeLimit_->value()));
    metrics_->clear();
    planRevision_ = document_->revision();
    controller_->start(problem, request());
}

void PlanningPanel::cancel()
{
    controller_->cancel();
}

void PlanningPanel::updateButtons()
{
    const bool running = controller_->isRunning();
    planButton_->setEnabled(!running);
    cancelButton_->setEnabled(running);
    plannerCombo_->setEnabled(!running);
}

void PlanningPanel::onPlanningFinished()
{
    updateButtons();
    const auto &outcome = controller_->lastOutcome();
    if (!outcome)
        return;
    if (!outcome->error.empty())
    {
        status_->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                             .arg(QString::fromStdString(outcome->error).toHtmlEscaped()));
        return;
    }
    if (document_->revision() != planRevision_)
    {
        // The path was planned around obstacles that have moved since: showing it would mislead.
        status_->setText(tr("The scene changed while planning; the result was discarded. Plan again."));
        return;
    }
    document_->setPlanResult(outcome->result);
}

void PlanningPanel::onPlanResultChanged()
{
    const auto &result = document_->planResult();
    const auto &outcome = controller_->lastOutcome();
    densePath_.clear();
    arcLength_.clear();
    scrub_->setValue(0);
    if (!result)
    {
        metrics_->clear();
        if (!controller_->isRunning())
            status_->setText(tr("No plan for the current scene."));
        emit displayChanged();
        return;
    }
    const QString colour = result->solved ? QStringLiteral("#2e7d32") : QStringLiteral("#c62828");
    QString text = QStringLiteral("<span style='color:%1'><b>%2</b></span> — %3 in %4 s")
                       .arg(colour, QString::fromStdString(result->status).toHtmlEscaped(),
                            QString::fromStdString(result->planner))
                       .arg(result->planningTime, 0, 'g', 3);
    if (result->cancelled)
        text += tr(" (cancelled)");
    if (!result->jointPath.empty() && !result->recheckValid)
        text += tr("<br><span style='color:#c62828'>Re-check failed: %1</span>")
                    .arg(QString::fromStdString(result->recheckMessage).toHtmlEscaped());
    status_->setText(text);
    if (outcome && outcome->metrics && !result->jointPath.empty())
    {
        const core::PathMetrics &m = *outcome->metrics;
        const auto problem = document_->problem();
        const QString jointUnit = problem && problem->pointRobot() ? QStringLiteral("m") : QStringLiteral("rad");
        metrics_->setText(tr("<table cellspacing='2'>"
                             "<tr><td>Waypoints</td><td align='right'>%1</td></tr>"
                             "<tr><td>Path length</td><td align='right'>%2 %3</td></tr>"
                             "<tr><td>Tool path length</td><td align='right'>%4 mm</td></tr>"
                             "<tr><td>Smoothness</td><td align='right'>%5</td></tr>"
                             "<tr><td>Min clearance</td><td align='right'>%6 mm</td></tr>"
                             "<tr><td>Traversal time</td><td align='right'>%7 s</td></tr>"
                             "<tr><td>Collision checks</td><td align='right'>%8</td></tr></table>")
                              .arg(m.waypoints)
                              .arg(number(m.jointPathLength), jointUnit, number(m.toolPathLengthMm, 4),
                                   number(m.smoothness), number(m.minClearanceMm), number(m.traversalTime))
                              .arg(static_cast<qulonglong>(m.collisionChecks)));
        duration_ = std::isfinite(m.traversalTime) && m.traversalTime > 0.0 ? m.traversalTime : 2.0;
    }
    else
        metrics_->clear();
    if (const auto problem = document_->problem(); problem && result->jointPath.size() >= 2)
    {
        densePath_ = core::densify(result->jointPath, problem->motionStep() * 2.0);
        arcLength_.assign(densePath_.size(), 0.0);
        for (std::size_t i = 1; i < densePath_.size(); ++i)
        {
            double d = 0.0;
            for (std::size_t j = 0; j < densePath_[i].size(); ++j)
                d += std::pow(densePath_[i][j] - densePath_[i - 1][j], 2);
            arcLength_[i] = arcLength_[i - 1] + std::sqrt(d);
        }
    }
    emit displayChanged();
}

std::optional<std::vector<double>> PlanningPanel::animatedConfiguration() const
{
    if (densePath_.empty() || arcLength_.back() <= 0.0)
        return std::nullopt;
    const double s = arcLength_.back() * scrub_->value() / kScrubSteps;
    const auto it = std::lower_bound(arcLength_.begin(), arcLength_.end(), s);
    const std::size_t i =
        std::clamp<std::size_t>(static_cast<std::size_t>(it - arcLength_.begin()), 1, densePath_.size() - 1);
    const double span = arcLength_[i] - arcLength_[i - 1];
    const double t = span > 0.0 ? std::clamp((s - arcLength_[i - 1]) / span, 0.0, 1.0) : 1.0;
    std::vector<double> q(densePath_[i].size());
    for (std::size_t j = 0; j < q.size(); ++j)
        q[j] = densePath_[i - 1][j] + t * (densePath_[i][j] - densePath_[i - 1][j]);
    return q;
}

bool PlanningPanel::showPlannerGraph() const
{
    return graph_->isChecked();
}

QString PlanningPanel::statusText() const
{
    return status_->text();
}

void PlanningPanel::setAnimationPlaying(bool playing)
{
    if (playing && densePath_.empty())
        playing = false;
    if (play_->isChecked() != playing)
        play_->setChecked(playing);
    play_->setIcon(style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
    if (playing)
    {
        if (scrub_->value() >= kScrubSteps)
            scrub_->setValue(0);
        timer_->start();
    }
    else
        timer_->stop();
}

bool PlanningPanel::animationPlaying() const
{
    return timer_->isActive();
}

void PlanningPanel::advanceAnimation()
{
    const double speed = speed_->currentData().toDouble();
    const double step = kScrubSteps * speed * timer_->interval() / 1000.0 / std::max(duration_, 1e-3);
    const int next = scrub_->value() + std::max(1, static_cast<int>(std::lround(step)));
    if (next >= kScrubSteps)
    {
        scrub_->setValue(kScrubSteps);
        setAnimationPlaying(false);
    }
    else
        scrub_->setValue(next);
}

}  // namespace pathlab::gui
