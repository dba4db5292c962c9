#pragma once
/// @file
/// The Compare tab: planner configurations (a checklist of every planner, each row with its own label,
/// parameters and time limit; rows can be duplicated for several configurations of one planner), runs and
/// time limit, Run/Cancel with a progress bar (the runs go in a worker thread), a table of per-planner
/// statistics, Qt Charts box plots and bars (pathlab::charts, as `pathlab-plot` draws them), each planner's best
/// path for the view, and an export that writes what `pathlab compare` writes.

#include <filesystem>
#include <vector>

#include <QtWidgets/QWidget>

#include "SceneDocument.h"
#include "Workers.h"
#include "pathlab/view/SceneView.h"

QT_FORWARD_DECLARE_CLASS(QTableWidget)
QT_FORWARD_DECLARE_CLASS(QSpinBox)
QT_FORWARD_DECLARE_CLASS(QDoubleSpinBox)
QT_FORWARD_DECLARE_CLASS(QPushButton)
QT_FORWARD_DECLARE_CLASS(QProgressBar)
QT_FORWARD_DECLARE_CLASS(QLabel)
QT_FORWARD_DECLARE_CLASS(QComboBox)
QT_FORWARD_DECLARE_CLASS(QCheckBox)
QT_FORWARD_DECLARE_CLASS(QChartView)

namespace pathlab::gui
{

/// Statistics columns of the table, in order.
enum CompareColumn
{
    kColPlanner,
    kColRuns,
    kColSuccess,
    kColTime,
    kColLength,
    kColToolLength,
    kColSmoothness,
    kColClearance,
    kColTraversal,
    kColumnCount
};

class ComparePanel : public QWidget
{
    Q_OBJECT
public:
    explicit ComparePanel(SceneDocument *document, QWidget *parent = nullptr);

    CompareController *controller()
    {
        return controller_;
    }
    /// Checks exactly the planners named (by label), unchecking the rest.
    void setCheckedPlanners(const QStringList &labels);
    QStringList checkedPlanners() const;
    void setRuns(int runs);
    void setTimeLimit(double seconds);
    /// The configurations the checked rows describe. @throws core::Error for a malformed parameter field.
    std::vector<core::PlannerConfig> configurations() const;
    QTableWidget *statisticsTable()
    {
        return stats_;
    }
    QTableWidget *configurationTable()
    {
        return configs_;
    }
    QChartView *chartView()
    {
        return chart_;
    }
    QComboBox *metricCombo()
    {
        return metric_;
    }
    /// Best solved path of each planner of the last comparison (for the view), when shown.
    std::vector<view::PathView> bestPaths() const;
    /// Writes comparison.cfg, runs/gui-0.jsonl, <scene>.log, results.csv, summary.md and plots/, as
    /// `pathlab compare --out DIR` does. @throws core::Error; when the plot program is missing or fails, after
    /// writing the rest, saying that the plots are not there.
    void exportTo(const std::filesystem::path &dir) const;
    /// The program that draws the plots (default: pathlab-plot beside the app).
    void setPlotProgram(const QString &program)
    {
        plotProgram_ = program;
    }
    QString statusText() const;

public slots:
    void run();
    void cancel();

signals:
    /// The best paths to overlay changed (a comparison finished, or the option was toggled).
    void bestPathsChanged();
    void exportRequested();

private:
    QString plotProgram_;
    void addConfigurationRow(const QString &label, const QString &planner, const QString &params, bool checked);
    void duplicateSelectedRow();
    void onRunFinished(int done, int total, const QString &what);
    void onComparisonFinished();
    void fillStatistics();
    void updateChart();
    void updateButtons();
    QWidget *buildSetup(QWidget *parent);
    QWidget *buildResults(QWidget *parent);
    void addRegistryRows();
    /// Forgets the results (another file or a new scene was opened).
    void clearResults();
    /// Marks the results stale (greyed, not drawn, not exported) while the scene differs from the one they ran on.
    void updateStaleness();

    SceneDocument *document_;
    CompareController *controller_;
    QTableWidget *configs_ = nullptr;
    QSpinBox *runs_ = nullptr;
    QDoubleSpinBox *time_ = nullptr;
    QSpinBox *seed_ = nullptr;
    QPushButton *runButton_ = nullptr;
    QPushButton *cancelButton_ = nullptr;
    QPushButton *exportButton_ = nullptr;
    QProgressBar *progress_ = nullptr;
    QLabel *status_ = nullptr;
    QTableWidget *stats_ = nullptr;
    QComboBox *metric_ = nullptr;
    QCheckBox *showBest_ = nullptr;
    QChartView *chart_ = nullptr;
    std::vector<core::RunRecord> records_;
    bool stale_ = false;
    QString finishedStatus_;  ///< the status line before the results went stale
};

}  // namespace pathlab::gui
