#include "ComparePanel.h"

#include <cmath>
#include <sstream>

#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCore/QCoreApplication>
#include <QtCore/QDir>
#include <QtCore/QFileInfo>
#include <QtCore/QProcess>
#include <QtCore/QSettings>
#include <QtWidgets/QCheckBox>
#include <QtWidgets/QComboBox>
#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QGridLayout>
#include <QtWidgets/QStyle>
#include <QtWidgets/QGroupBox>
#include <QtWidgets/QHBoxLayout>
#include <QtWidgets/QHeaderView>
#include <QtWidgets/QLabel>
#include <QtWidgets/QProgressBar>
#include <QtWidgets/QPushButton>
#include <QtWidgets/QSpinBox>
#include <QtWidgets/QSplitter>
#include <QtWidgets/QTableWidget>
#include <QtWidgets/QVBoxLayout>

#include "pathlab/charts/ChartMetrics.h"
#include "pathlab/charts/Charts.h"
#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/ComparisonTables.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/RunStatistics.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::gui
{

namespace fs = std::filesystem;

namespace
{

enum ConfigColumn
{
    kCfgLabel,
    kCfgPlanner,
    kCfgParams,
    kCfgTime
};

// Large numbers in full ("1881", not "1.88e+03"), small ones to @p digits significant digits.
QString niceNumber(double v, int digits)
{
    if (std::abs(v) >= std::pow(10.0, digits - 1))
        return QString::number(v, 'f', 0);
    return QString::number(v, 'g', digits);
}

QString quartileText(std::vector<double> values, int precision = 3)
{
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    if (values.empty())
        return QStringLiteral("–");
    const core::Quartiles q = core::quartiles(values);
    // The median to the table's precision, the quartiles one digit shorter: they only say how wide the spread is.
    return QStringLiteral("%1 [%2–%3]")
        .arg(niceNumber(q.median, precision), niceNumber(q.q1, std::max(2, precision - 1)),
             niceNumber(q.q3, std::max(2, precision - 1)));
}

}  // namespace

ComparePanel::ComparePanel(SceneDocument *document, QWidget *parent)
  : QWidget(parent), document_(document), controller_(new CompareController(this))
{
    auto *layout = new QHBoxLayout(this);
    auto *splitter = new QSplitter(Qt::Horizontal, this);
    layout->addWidget(splitter);

    splitter->addWidget(buildSetup(splitter));
    splitter->addWidget(buildResults(splitter));
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 5);
    addRegistryRows();
    QSettings settings;
    runs_->setValue(settings.value(QStringLiteral("compare/runs"), 10).toInt());
    time_->setValue(settings.value(QStringLiteral("compare/timeLimit"), 1.0).toDouble());

    connect(runButton_, &QPushButton::clicked, this, &ComparePanel::run);
    connect(cancelButton_, &QPushButton::clicked, this, &ComparePanel::cancel);
    connect(exportButton_, &QPushButton::clicked, this, &ComparePanel::exportRequested);
    connect(metric_, &QComboBox::currentIndexChanged, this, &ComparePanel::updateChart);
    connect(showBest_, &QCheckBox::toggled, this, &ComparePanel::bestPathsChanged);
    connect(controller_, &CompareController::runFinished, this, &ComparePanel::onRunFinished);
    connect(controller_, &CompareController::comparisonFinished, this, &ComparePanel::onComparisonFinished);
    connect(controller_, &CompareController::comparisonFailed, this,
            [this](const QString &message) {
                status_->setText(QStringLiteral("<span style='color:#c62828'>%1</span>").arg(message.toHtmlEscaped()));
            });
    // Results belong to the scene they were computed on: a new file clears them, an edit marks them stale.
    connect(document_, &SceneDocument::documentReplaced, this, &ComparePanel::clearResults);
    connect(document_, &SceneDocument::sceneChanged, this, &ComparePanel::updateStaleness);
    updateButtons();
    updateChart();
}

QWidget *ComparePanel::buildSetup(QWidget *parent)
{
    // Left: what to compare.
    auto *setup = new QWidget(parent);
    auto *setupLayout = new QVBoxLayout(setup);
    setupLayout->setContentsMargins(0, 0, 0, 0);
    auto *configBox = new QGroupBox(tr("Planner configurations"), setup);
    auto *configLayout = new QVBoxLayout(configBox);
    configs_ = new QTableWidget(0, 4, configBox);
    configs_->setObjectName(QStringLiteral("configTable"));
    configs_->setHorizontalHeaderLabels({tr("Label"), tr("Planner"), tr("Parameters"), tr("Time (s)")});
    configs_->horizontalHeader()->setSectionResizeMode(kCfgParams, QHeaderView::Stretch);
    configs_->verticalHeader()->hide();
    configs_->setSelectionBehavior(QAbstractItemView::SelectRows);
    configs_->setMinimumHeight(120);
    configs_->verticalHeader()->setDefaultSectionSize(configs_->fontMetrics().height() + 8);
    configs_->setToolTip(
        tr("Tick the configurations to compare. Parameters as name=value separated by spaces "
           "(range=0.2); an empty time uses the comparison's time limit."));
    configLayout->addWidget(configs_);
    auto *rowButtons = new QHBoxLayout;
    auto *duplicate = new QPushButton(tr("Duplicate row"), configBox);
    duplicate->setToolTip(tr("Another configuration of the selected planner (edit its label and parameters)"));
    connect(duplicate, &QPushButton::clicked, this, &ComparePanel::duplicateSelectedRow);
    auto *none = new QPushButton(tr("Untick all"), configBox);
    connect(none, &QPushButton::clicked, this, [this]() { setCheckedPlanners({}); });
    rowButtons->addWidget(duplicate);
    rowButtons->addWidget(none);
    rowButtons->addStretch(1);
    configLayout->addLayout(rowButtons);
    setupLayout->addWidget(configBox, 1);

    auto *runBox = new QGroupBox(tr("Runs"), setup);
    auto *grid = new QGridLayout(runBox);
    runs_ = new QSpinBox(runBox);
    runs_->setObjectName(QStringLiteral("runs"));
    runs_->setRange(1, 10000);
    runs_->setValue(10);
    grid->addWidget(new QLabel(tr("Runs"), runBox), 0, 0);
    runs_->setToolTip(tr("Runs per planner configuration"));
    grid->addWidget(runs_, 0, 1);
    time_ = new QDoubleSpinBox(runBox);
    time_->setObjectName(QStringLiteral("compareTime"));
    time_->setRange(0.01, 3600.0);
    time_->setSuffix(QStringLiteral(" s"));
    time_->setValue(1.0);
    time_->setToolTip(tr("Time limit per run (a configuration's Time column overrides it)"));
    grid->addWidget(new QLabel(tr("Time limit"), runBox), 0, 2);
    grid->addWidget(time_, 0, 3);
    seed_ = new QSpinBox(runBox);
    seed_->setRange(0, 1 << 30);
    seed_->setValue(1);
    seed_->setToolTip(tr("Base seed; every run's seed derives from it, scene, label and run number"));
    grid->addWidget(new QLabel(tr("Base seed"), runBox), 1, 0);
    grid->addWidget(seed_, 1, 1);
    runButton_ = new QPushButton(style()->standardIcon(QStyle::SP_MediaPlay), tr("Run"), runBox);
    runButton_->setObjectName(QStringLiteral("runCompare"));
    cancelButton_ = new QPushButton(style()->standardIcon(QStyle::SP_BrowserStop), tr("Cancel"), runBox);
    cancelButton_->setObjectName(QStringLiteral("cancelCompare"));
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(runButton_, 1);
    buttons->addWidget(cancelButton_);
    grid->addLayout(buttons, 1, 2, 1, 2);
    progress_ = new QProgressBar(runBox);
    progress_->setObjectName(QStringLiteral("compareProgress"));
    progress_->setRange(0, 1);
    progress_->setValue(0);
    progress_->setFormat(tr("idle"));
    grid->addWidget(progress_, 2, 0, 1, 4);
    status_ = new QLabel(tr("Tick planners, then Run."), runBox);
    status_->setWordWrap(true);
    grid->addWidget(status_, 3, 0, 1, 4);
    setupLayout->addWidget(runBox);
    setup->setMinimumWidth(360);
    return setup;
}

QWidget *ComparePanel::buildResults(QWidget *parent)
{
    // Right: results.
    auto *results = new QSplitter(Qt::Vertical, parent);
    stats_ = new QTableWidget(0, kColumnCount, results);
    stats_->setObjectName(QStringLiteral("statsTable"));
    stats_->setHorizontalHeaderLabels({tr("Planner"), tr("Runs"), tr("Success"), tr("Time (s)\nmedian [Q1–Q3]"),
                                       tr("Path length\n(joint space)"), tr("Tool path\n(mm)"), tr("Smoothness"),
                                       tr("Clearance\n(mm)"), tr("Traversal\ntime (s)")});
    stats_->verticalHeader()->hide();
    stats_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    stats_->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    stats_->horizontalHeader()->setStretchLastSection(true);
    stats_->verticalHeader()->setDefaultSectionSize(stats_->fontMetrics().height() + 6);
    // Room for four planners (the usual comparison) without scrolling; the chart takes the rest.
    const int tableHeight = 2 * stats_->fontMetrics().height() + 12 +
                            4 * stats_->verticalHeader()->defaultSectionSize() + 2 * stats_->frameWidth() + 4;
    stats_->setMinimumHeight(tableHeight);
    results->addWidget(stats_);
    auto *chartPane = new QWidget(results);
    auto *chartLayout = new QVBoxLayout(chartPane);
    chartLayout->setContentsMargins(0, 0, 0, 0);
    auto *chartBar = new QHBoxLayout;
    metric_ = new QComboBox(chartPane);
    metric_->setObjectName(QStringLiteral("chartMetric"));
    metric_->addItem(tr("Success rate"));
    for (const charts::ChartMetric &m : charts::kChartMetrics)
        metric_->addItem(tr(m.menu));
    metric_->setCurrentIndex(1);
    showBest_ = new QCheckBox(tr("Best paths in the view"), chartPane);
    showBest_->setToolTip(tr("Overlay each planner's best (shortest solved) path in the 3D view, in its colour"));
    showBest_->setChecked(true);
    exportButton_ = new QPushButton(tr("Export…"), chartPane);
    exportButton_->setToolTip(tr("Write the OMPL log, results.csv, summary.md and plots, as `pathlab compare` does"));
    chartBar->addWidget(new QLabel(tr("Chart:"), chartPane));
    chartBar->addWidget(metric_);
    chartBar->addWidget(showBest_);
    chartBar->addStretch(1);
    chartBar->addWidget(exportButton_);
    chartLayout->addLayout(chartBar);
    chart_ = new QChartView(chartPane);
    chart_->setObjectName(QStringLiteral("chartView"));
    chart_->setRenderHint(QPainter::Antialiasing);
    chart_->setMinimumHeight(140);
    chartLayout->addWidget(chart_, 1);
    results->addWidget(chartPane);
    results->setStretchFactor(0, 0);
    results->setStretchFactor(1, 1);
    return results;
}

void ComparePanel::addRegistryRows()
{
    // Every planner of the registry, PathLab's first; the default comparison's planners ticked.
    const QSettings settings;
    QStringList checked = settings.value(QStringLiteral("compare/planners")).toStringList();
    if (checked.isEmpty())
        checked = {QStringLiteral("AStar"), QStringLiteral("RRTConnect")};
    for (core::PlannerOrigin origin :
         {core::PlannerOrigin::PathLab, core::PlannerOrigin::Ompl, core::PlannerOrigin::Plugin})
        for (const core::PlannerFactory &f : core::PlannerRegistry::global().planners())
            if (f.origin == origin)
            {
                const QString name = QString::fromStdString(f.name);
                addConfigurationRow(name, name, QString(), checked.contains(name));
            }
    configs_->setColumnWidth(kCfgLabel, 115);
    configs_->setColumnWidth(kCfgPlanner, 105);
    configs_->setColumnWidth(kCfgTime, 58);
}

void ComparePanel::addConfigurationRow(const QString &label, const QString &planner, const QString &params,
                                       bool checked)
{
    const int row = configs_->rowCount();
    configs_->insertRow(row);
    auto *labelItem = new QTableWidgetItem(label);
    labelItem->setFlags(labelItem->flags() | Qt::ItemIsUserCheckable);
    labelItem->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    configs_->setItem(row, kCfgLabel, labelItem);
    auto *plannerItem = new QTableWidgetItem(planner);
    plannerItem->setFlags(plannerItem->flags() & ~Qt::ItemIsEditable);
    if (const auto *f = core::PlannerRegistry::global().find(planner.toStdString()))
        plannerItem->setToolTip(QString::fromStdString(f->description));
    configs_->setItem(row, kCfgPlanner, plannerItem);
    configs_->setItem(row, kCfgParams, new QTableWidgetItem(params));
    configs_->setItem(row, kCfgTime, new QTableWidgetItem(QString()));
}

void ComparePanel::duplicateSelectedRow()
{
    const int row = configs_->currentRow();
    if (row < 0)
        return;
    const QString planner = configs_->item(row, kCfgPlanner)->text();
    QString label;
    for (int n = 2;; ++n)
    {
        label = QStringLiteral("%1_%2").arg(planner).arg(n);
        if (configs_->findItems(label, Qt::MatchExactly).isEmpty())
            break;
    }
    addConfigurationRow(label, planner, configs_->item(row, kCfgParams)->text(), true);
    configs_->setCurrentCell(configs_->rowCount() - 1, kCfgParams);
}

void ComparePanel::setCheckedPlanners(const QStringList &labels)
{
    for (int r = 0; r < configs_->rowCount(); ++r)
        configs_->item(r, kCfgLabel)
            ->setCheckState(labels.contains(configs_->item(r, kCfgLabel)->text()) ? Qt::Checked : Qt::Unchecked);
}

QStringList ComparePanel::checkedPlanners() const
{
    QStringList out;
    for (int r = 0; r < configs_->rowCount(); ++r)
        if (configs_->item(r, kCfgLabel)->checkState() == Qt::Checked)
            out << configs_->item(r, kCfgLabel)->text();
    return out;
}

void ComparePanel::setRuns(int runs)
{
    runs_->setValue(runs);
}

void ComparePanel::setTimeLimit(double seconds)
{
    time_->setValue(seconds);
}

std::vector<core::PlannerConfig> ComparePanel::configurations() const
{
    std::vector<core::PlannerConfig> out;
    for (int r = 0; r < configs_->rowCount(); ++r)
    {
        if (configs_->item(r, kCfgLabel)->checkState() != Qt::Checked)
            continue;
        core::PlannerConfig c;
        c.label = configs_->item(r, kCfgLabel)->text().trimmed().toStdString();
        c.planner = configs_->item(r, kCfgPlanner)->text().toStdString();
        if (c.label.empty())
            c.label = c.planner;
        std::istringstream params(configs_->item(r, kCfgParams)->text().toStdString());
        std::string kv;
        while (params >> kv)
        {
            const auto eq = kv.find('=');
            if (eq == std::string::npos || eq == 0)
                throw core::Error("configuration '" + c.label + "': parameter '" + kv + "': expected name=value");
            c.params.emplace_back(kv.substr(0, eq), kv.substr(eq + 1));
        }
        const QString time = configs_->item(r, kCfgTime)->text().trimmed();
        if (!time.isEmpty())
        {
            bool ok = false;
            const double t = time.toDouble(&ok);
            if (!ok || t <= 0.0)
                throw core::Error("configuration '" + c.label + "': time limit '" + time.toStdString() +
                                  "': expected a positive number of seconds");
            c.timeLimit = t;
        }
        for (const auto &other : out)
            if (other.label == c.label)
                throw core::Error("configuration label '" + c.label + "' is used twice");
        out.push_back(c);
    }
    return out;
}

void ComparePanel::run()
{
    if (controller_->isRunning())
        return;
    const auto problem = document_->currentProblem();
    try
    {
        if (!problem || !document_->problemCurrent())
            throw core::Error("the scene cannot be planned: " + document_->problemError().toStdString());
        if (!problem->usable())
            throw core::Error(!problem->startStatus().valid ? problem->startStatus().message :
                                                              problem->goalStatus().message);
        core::ComparisonSpec spec;
        spec.planners = configurations();
        if (spec.planners.empty())
            throw core::Error("tick at least one planner configuration");
        spec.runs = static_cast<unsigned int>(runs_->value());
        spec.timeLimit = time_->value();
        spec.seed = static_cast<unsigned int>(seed_->value());
        // The scene file when what ran is what it holds; otherwise export writes the scene that ran beside the
        // results (empty here), so the exported comparison.cfg always names a scene that reproduces the runs.
        spec.scenes = {document_->filePath().empty() || document_->isModified() ? std::string() :
                                                                                  document_->filePath().string()};
        core::LoadedComparison job = core::prepareComparison(
            std::move(spec), {std::make_shared<core::PlanningProblem>(*problem)}, {document_->scene().name});
        QSettings settings;
        settings.setValue(QStringLiteral("compare/planners"), checkedPlanners());
        settings.setValue(QStringLiteral("compare/runs"), runs_->value());
        settings.setValue(QStringLiteral("compare/timeLimit"), time_->value());
        records_.clear();
        controller_->start(std::move(job));
        progress_->setFormat(tr("%v / %m runs"));
        progress_->setRange(0, static_cast<int>(controller_->totalRuns()));
        progress_->setValue(0);
        status_->setText(tr("Running %1 runs…").arg(controller_->totalRuns()));
    }
    catch (const std::exception &e)
    {
        status_->setText(QStringLiteral("<span style='color:#c62828'>%1</span>")
                             .arg(QString::fromStdString(e.what()).toHtmlEscaped()));
    }
    updateButtons();
}

void ComparePanel::cancel()
{
    if (!controller_->isRunning())
        return;
    controller_->cancel();
    // A run under way is not interrupted (its record must be complete): say how long that can take.
    const core::ComparisonSpec &spec = controller_->job().spec;
    double longest = spec.timeLimit;
    for (const auto &p : spec.planners)
        longest = std::max(longest, p.timeLimit.value_or(spec.timeLimit));
    status_->setText(tr("Cancelling: waiting for the current run to end (at most its %1 s time limit)…")
                         .arg(QString::number(longest, 'g', 4)));
    cancelButton_->setEnabled(false);
}

void ComparePanel::clearResults()
{
    records_.clear();
    stale_ = false;
    stats_->setRowCount(0);
    stats_->setEnabled(true);
    chart_->setEnabled(true);
    status_->setText(tr("Tick planners, then Run."));
    updateChart();
    updateButtons();
    emit bestPathsChanged();
}

void ComparePanel::updateStaleness()
{
    const auto &problems = controller_->job().problems;
    const bool stale = !records_.empty() && !controller_->isRunning() &&
                       (problems.empty() || problems.front()->scene() != document_->scene());
    if (stale == stale_)
        return;
    stale_ = stale;
    stats_->setEnabled(!stale_);
    chart_->setEnabled(!stale_);
    if (stale_)
    {
        finishedStatus_ = status_->text();
        status_->setText(
            tr("<span style='color:#757575'>These results were computed on the previous scene, which "
               "has been edited since: Run again for this one (Undo brings that scene back).</span>"));
    }
    else
        status_->setText(finishedStatus_);
    updateButtons();
    emit bestPathsChanged();
}

void ComparePanel::updateButtons()
{
    const bool running = controller_->isRunning();
    runButton_->setEnabled(!running);
    cancelButton_->setEnabled(running);
    exportButton_->setEnabled(!running && !records_.empty() && !stale_);
    configs_->setEnabled(!running);
}

void ComparePanel::onRunFinished(int done, int total, const QString &what)
{
    progress_->setRange(0, total);
    progress_->setValue(done);
    status_->setText(tr("Run %1 of %2: %3").arg(done).arg(total).arg(what));
}

void ComparePanel::onComparisonFinished()
{
    records_ = controller_->records();
    progress_->setValue(static_cast<int>(records_.size()));
    if (controller_->wasCancelled())
        status_->setText(tr("Cancelled after %1 of %2 runs; the table shows the finished ones.")
                             .arg(records_.size())
                             .arg(controller_->totalRuns()));
    else if (!status_->text().contains(QLatin1String("c62828")))
        status_->setText(tr("Done: %1 runs.").arg(records_.size()));
    fillStatistics();
    updateChart();
    stale_ = false;
    updateStaleness();  // the scene may have been edited while the runs went on
    updateButtons();
    emit bestPathsChanged();
}

void ComparePanel::fillStatistics()
{
    stats_->setRowCount(0);
    const auto &planners = controller_->job().spec.planners;
    std::vector<std::string> labels;
    labels.reserve(planners.size());
    for (const auto &p : planners)
        labels.push_back(p.label);
    const std::vector<charts::Rgba> colours = charts::plannerColors(labels);
    for (std::size_t i = 0; i < planners.size(); ++i)
    {
        std::vector<const core::RunRecord *> runs;
        for (const auto &r : records_)
            if (r.label == planners[i].label)
                runs.push_back(&r);
        auto values = [&](const char *property, bool all)
        {
            std::vector<double> v;
            for (const auto *r : runs)
                if (all || r->solved())
                    v.push_back(r->number(property));
            return v;
        };
        const std::size_t solved =
            static_cast<std::size_t>(std::count_if(runs.begin(), runs.end(), [](auto *r) { return r->solved(); }));
        const int row = stats_->rowCount();
        stats_->insertRow(row);
        auto *name = new QTableWidgetItem(QString::fromStdString(planners[i].label));
        name->setForeground(charts::toQColor(colours[i]));
        QFont bold = name->font();
        bold.setBold(true);
        name->setFont(bold);
        stats_->setItem(row, kColPlanner, name);
        stats_->setItem(row, kColRuns, new QTableWidgetItem(QString::number(runs.size())));
        stats_->setItem(row, kColSuccess,
                        new QTableWidgetItem(runs.empty() ?
                                                 QStringLiteral("–") :
                                                 QStringLiteral("%1 %").arg(100.0 * solved / runs.size(), 0, 'f', 0)));
        stats_->setItem(row, kColTime, new QTableWidgetItem(quartileText(values("time", true))));
        stats_->setItem(row, kColLength, new QTableWidgetItem(quartileText(values("joint path length", false))));
        stats_->setItem(row, kColToolLength, new QTableWidgetItem(quartileText(values("tool path length", false), 4)));
        stats_->setItem(row, kColSmoothness, new QTableWidgetItem(quartileText(values("resampled smoothness", false))));
        stats_->setItem(row, kColClearance, new QTableWidgetItem(quartileText(values("min clearance", false))));
        stats_->setItem(row, kColTraversal, new QTableWidgetItem(quartileText(values("traversal time", false))));
    }
}

void ComparePanel::updateChart()
{
    QChart *old = chart_->chart();
    const auto &planners = controller_->job().spec.planners;
    QChart *chart = nullptr;
    if (records_.empty())
    {
        chart = new QChart;
        chart->setTitle(tr("Run a comparison to see its charts here"));
    }
    else if (metric_->currentIndex() == 0)
    {
        charts::BarChartSpec spec;
        spec.title = "Success rate: " + document_->scene().name;
        spec.valueLabel = "Success";
        spec.unit = "%";
        spec.maxValue = 100.0;
        spec.valueFormat = "%.0f%%";
        for (const auto &p : planners)
        {
            int n = 0, ok = 0;
            for (const auto &r : records_)
                if (r.label == p.label)
                {
                    ++n;
                    ok += r.solved() ? 1 : 0;
                }
            spec.bars.push_back({p.label, n > 0 ? 100.0 * ok / n : std::nan(""), std::nullopt});
        }
        chart = charts::makeBarChart(spec);
    }
    else
    {
        const charts::ChartMetric &m = charts::kChartMetrics[static_cast<std::size_t>(metric_->currentIndex() - 1)];
        charts::BoxPlotSpec spec;
        spec.title = std::string(m.title) + ": " + document_->scene().name;
        spec.valueLabel = m.shortAxis;
        spec.unit = m.unit;
        spec.logScale = m.logScale;
        for (const auto &p : planners)
        {
            charts::MetricSamples samples;
            samples.label = p.label;
            for (const auto &r : records_)
                if (r.label == p.label && (m.allRuns || r.solved()))
                    samples.values.push_back(r.number(m.property));
            spec.series.push_back(samples);
        }
        chart = charts::makeBoxPlotChart(spec);
    }
    // The metric combo names what is shown: the chart's own title would cost a fifth of a short dock's height.
    chart->setToolTip(chart->title());
    if (!records_.empty())
        chart->setTitle(QString());
    chart->setMargins(QMargins(4, 4, 4, 4));
    chart->setBackgroundRoundness(0);
    chart_->setChart(chart);
    charts::fitCategoryLabels(chart, std::max(chart_->width(), 300));
    delete old;
}

std::vector<view::PathView> ComparePanel::bestPaths() const
{
    std::vector<view::PathView> out;
    if (!showBest_->isChecked() || stale_)
        return out;
    const auto best = core::bestRuns(records_);
    std::vector<std::string> labels;
    for (const auto &p : controller_->job().spec.planners)
        labels.push_back(p.label);
    const std::vector<charts::Rgba> colours = charts::plannerColors(labels);
    for (std::size_t i = 0; i < labels.size(); ++i)
        for (const auto &[key, record] : best)
            if (key.second == labels[i] && record != nullptr && !record->jointPath.empty())
                out.push_back({labels[i], record->jointPath,
                               render::Rgba{colours[i].r, colours[i].g, colours[i].b, colours[i].a}});
    return out;
}

void ComparePanel::exportTo(const fs::path &dir) const
{
    if (records_.empty())
        throw core::Error("export: no comparison to export yet");
    if (stale_)
        throw core::Error(
            "export: the results were computed on the previous scene, which has been edited since; "
            "run the comparison again (or undo the edits) to export");
    const core::LoadedComparison &job = controller_->job();
    fs::create_directories(dir / "runs");
    core::ComparisonSpec spec = job.spec;
    for (std::size_t i = 0; i < spec.scenes.size() && i < job.problems.size(); ++i)
        if (spec.scenes[i].empty())
        {
            // An unsaved or edited scene: the scene that ran goes beside the results.
            const fs::path copy = core::fileInFolder(dir, job.sceneNames[i], ".yaml");
            core::saveScene(job.problems[i]->scene(), copy);
            spec.scenes[i] = copy.string();
        }
    core::writeFileAtomically(dir / "comparison.cfg", core::comparisonFileText(spec));
    core::writeRunRecords(dir / "runs" / "gui-0.jsonl", records_);
    core::writeComparisonTables(dir, spec, job.problems, job.sceneNames, records_);
    // The plots as `pathlab compare` draws them: the same program on the same results.csv. Without it the export
    // is incomplete, and the user is told so (it used to skip the plots without a word).
    const QString plot = plotProgram_.isEmpty() ?
                             QCoreApplication::applicationDirPath() + QStringLiteral("/pathlab-plot") :
                             plotProgram_;
    const std::string written = "wrote comparison.cfg, runs/, results.csv and summary.md to " + dir.string();
    if (!QFileInfo(plot).isExecutable())
        throw core::Error("export: " + written + " but no plots: the plot program " + plot.toStdString() +
                          " is not there (it is built and installed beside pathlab-gui)");
    fs::create_directories(dir / "plots");
    QProcess process;
    process.start(plot, {QString::fromStdString((dir / "results.csv").string()),
                         QString::fromStdString((dir / "plots").string())});
    if (!process.waitForFinished(120000) || process.exitCode() != 0)
        throw core::Error("export: " + written + " but " + plot.toStdString() + " failed to draw the plots into " +
                          (dir / "plots").string() + ": " + process.readAllStandardError().trimmed().toStdString());
}

QString ComparePanel::statusText() const
{
    return status_->text();
}

}  // namespace pathlab::gui
