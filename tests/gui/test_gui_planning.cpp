// Planning and comparing off the GUI thread: PlanController (AStar finds a path; Cancel stops a long plan
// promptly), the generated parameter editor, ComparePanel (two planners, three runs, the statistics table) and
// its export, which must write the files `pathlab compare` writes. No display needed.
#include <chrono>
#include <fstream>
#include <sstream>

#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCore/QProcess>
#include <QtTest/QSignalSpy>
#include <QtTest/QTest>
#include <QtWidgets/QCheckBox>
#include <QtWidgets/QComboBox>
#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QLineEdit>
#include <QtWidgets/QPushButton>
#include <QtWidgets/QTableWidget>

#include "ComparePanel.h"
#include "GuiTestSupport.h"
#include "ParamEditor.h"
#include "PlanningPanel.h"
#include "SceneDocument.h"
#include "Workers.h"
#include "pathlab/core/Comparison.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/SceneIO.h"

using namespace pathlab;
using namespace pathlab::gui;
using Clock = std::chrono::steady_clock;

namespace
{

bool waitFor(const std::function<bool()> &done, int ms)
{
    const auto end = Clock::now() + std::chrono::milliseconds(ms);
    while (!done() && Clock::now() < end)
        QTest::qWait(10);
    return done();
}

}  // namespace

class PlanningTest : public QObject
{
    Q_OBJECT
private slots:
    void aStarFindsAPathInTheWorker()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        PlanController controller;
        QSignalSpy finished(&controller, &PlanController::planningFinished);
        core::PlanRequest request;
        request.planner = "AStar";
        request.timeLimit = 5.0;
        controller.start(doc.problem(), request);
        QVERIFY(controller.isRunning());
        // The GUI thread keeps processing events while the worker plans.
        QVERIFY(finished.wait(20000));
        QVERIFY(!controller.isRunning());
        const auto &outcome = controller.lastOutcome();
        QVERIFY(outcome.has_value());
        QVERIFY2(outcome->error.empty(), outcome->error.c_str());
        QVERIFY(outcome->result.solved);
        QVERIFY(outcome->result.jointPath.size() >= 2);
        QVERIFY(outcome->metrics.has_value());
        QVERIFY(outcome->metrics->jointPathLength > 0.9);  // (0,0) to (0.7,0.6) m around the walls: > 0.92 m
    }

    void cancelStopsALongPlanPromptly()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case2"));
        PlanController controller;
        QSignalSpy finished(&controller, &PlanController::planningFinished);
        core::PlanRequest request;
        request.planner = "RRTstar";  // optimizing: would use all of its 60 s
        request.timeLimit = 60.0;
        controller.start(doc.problem(), request);
        QTest::qWait(300);
        QVERIFY(controller.isRunning());
        const auto cancelled = Clock::now();
        controller.cancel();
        QVERIFY(finished.wait(5000));
        const double seconds = std::chrono::duration<double>(Clock::now() - cancelled).count();
        qInfo("cancel to planningFinished: %.3f s", seconds);
        QVERIFY2(seconds < 5.0, qPrintable(QString::number(seconds)));
        QVERIFY(controller.lastOutcome()->result.cancelled);
        QVERIFY(controller.lastOutcome()->result.planningTime < 30.0);
    }

    void planErrorsComeBackAsMessages()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        PlanController controller;
        core::PlanRequest request;
        request.planner = "RRTConnect";
        request.params = {{"no_such_param", "1"}};
        controller.start(doc.problem(), request);
        QVERIFY(controller.wait(10000));
        QVERIFY(QString::fromStdString(controller.lastOutcome()->error).contains(QStringLiteral("no_such_param")));
    }

    void paramEditorIsGeneratedFromDeclaredParams()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        ParamEditor editor;
        editor.setPlanner("RRTConnect", doc.problem()->spaceInformation());
        QVERIFY(editor.fieldCount() >= 2);
        // range has a "lo:step:hi" hint: a spin box; intermediate_states "0,1": a check box.
        auto *range = editor.findChild<QDoubleSpinBox *>(QStringLiteral("param_range"));
        QVERIFY(range != nullptr);
        QVERIFY(editor.findChild<QCheckBox *>(QStringLiteral("param_intermediate_states")) != nullptr);
        QVERIFY(editor.changedValues().empty());
        range->setValue(0.25);
        const auto values = editor.changedValues();
        QCOMPARE(values.size(), std::size_t(1));
        QCOMPARE(values[0].first, std::string("range"));
        QCOMPARE(values[0].second, std::string("0.25"));
        // The values are what plan() accepts.
        core::PlanRequest request;
        request.planner = "RRTConnect";
        request.timeLimit = 2.0;
        request.params = values;
        QVERIFY(core::plan(*doc.problem(), request).solved);
        editor.resetToDefaults();
        QVERIFY(editor.changedValues().empty());
        // Our own planner's parameters too.
        editor.setPlanner("AStar", doc.problem()->spaceInformation());
        QVERIFY(editor.fieldCount() >= 1);
    }

    void everyPlannerGetsAnEditorThatReadsBackItsDefaults()
    {
        // Every registered planner (OMPL's, ours, plugins): the generated fields hold the declared defaults, so
        // an untouched editor sends no parameters, and a changed value is one plan() accepts.
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        ParamEditor editor;
        int planners = 0;
        for (const std::string &name : core::PlannerRegistry::global().names())
        {
            editor.setPlanner(name, doc.problem()->spaceInformation());
            std::string changed;
            for (const auto &[k, v] : editor.changedValues())
                changed += " " + k + "=" + v;
            QVERIFY2(changed.empty(), qPrintable(QString::fromStdString(name + ":" + changed)));
            ++planners;
        }
        QVERIFY(planners >= 36);
    }

    void planningAnUnusableSceneSaysWhy()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        // An obstacle on the start's tool point makes the start unusable.
        const std::vector<double> q = doc.endpointJoints(Endpoint::Start);
        const int index = doc.addObstacle(ShapeKind::Sphere);
        doc.setObstaclePosition(index, doc.problem()->toolPoint(q.data()));
        PlanningPanel panel(&doc);
        panel.plan();
        QVERIFY(!panel.controller()->isRunning());
        QVERIFY2(panel.statusText().contains(QStringLiteral("sphere1")), qPrintable(panel.statusText()));
    }

    void resultOfAnOutdatedSceneIsDiscarded()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        PlanningPanel panel(&doc);
        QVERIFY(panel.setPlanner(QStringLiteral("RRTstar")));
        panel.setTimeLimit(0.5);
        QSignalSpy finished(panel.controller(), &PlanController::planningFinished);
        panel.plan();
        doc.addObstacle(ShapeKind::Box);  // while the worker plans
        QVERIFY(finished.wait(10000));
        QVERIFY(!doc.planResult().has_value());
        QVERIFY(panel.statusText().contains(QStringLiteral("changed while planning")));
    }

    void planningPanelPlansWithAStar()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        PlanningPanel panel(&doc);
        QVERIFY(panel.setPlanner(QStringLiteral("AStar")));
        QVERIFY(!panel.setPlanner(QStringLiteral("NoSuchPlanner")));
        panel.setTimeLimit(5.0);
        QSignalSpy finished(panel.controller(), &PlanController::planningFinished);
        panel.plan();
        QVERIFY(finished.wait(20000));
        QVERIFY(doc.planResult().has_value());
        QVERIFY(doc.planResult()->solved);
        QVERIFY(panel.statusText().contains(QStringLiteral("Exact solution")));
        // Scrubbing moves the arm (here the point) along the path, from start to goal.
        panel.scrubber()->setValue(0);
        const auto first = panel.animatedConfiguration();
        panel.scrubber()->setValue(panel.scrubber()->maximum());
        const auto last = panel.animatedConfiguration();
        QVERIFY(first && last);
        QVERIFY(std::abs((*first)[0] - doc.problem()->start()[0]) < 1e-9);
        QVERIFY(std::abs((*last)[0] - doc.problem()->goal()[0]) < 1e-9);
        // Any edit invalidates the result.
        doc.addObstacle(ShapeKind::Box);
        QVERIFY(!doc.planResult().has_value());
    }

    void compareTwoPlannersThreeRunsAndExport()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        ComparePanel panel(&doc);
        panel.setCheckedPlanners({QStringLiteral("AStar"), QStringLiteral("RRTConnect")});
        panel.setRuns(3);
        // Both planners stop when they have a path (about 0.1 s alone); the generous limit only keeps a loaded
        // CI machine from turning a run into a timeout.
        panel.setTimeLimit(10.0);
        QSignalSpy finished(panel.controller(), &CompareController::comparisonFinished);
        QSignalSpy progress(panel.controller(), &CompareController::runFinished);
        panel.run();
        QVERIFY(panel.controller()->isRunning());
        QVERIFY(finished.wait(60000));
        QCOMPARE(progress.count(), 6);
        QTableWidget *table = panel.statisticsTable();
        QCOMPARE(table->rowCount(), 2);
        QCOMPARE(table->item(0, kColPlanner)->text(), QStringLiteral("AStar"));
        QCOMPARE(table->item(1, kColPlanner)->text(), QStringLiteral("RRTConnect"));
        for (int r = 0; r < 2; ++r)
        {
            QCOMPARE(table->item(r, kColRuns)->text(), QStringLiteral("3"));
            QCOMPARE(table->item(r, kColSuccess)->text(), QStringLiteral("100 %"));
            QVERIFY(table->item(r, kColTime)->text().contains(QLatin1Char('[')));
            QVERIFY(table->item(r, kColLength)->text() != QStringLiteral("–"));
        }
        // The chart shows the chosen metric; the best paths are there for the view.
        QVERIFY(panel.chartView()->chart() != nullptr);
        QVERIFY(panel.chartView()->chart()->toolTip().contains(QStringLiteral("Planning time")));
        QCOMPARE(panel.chartView()->chart()->series().size() >= 1, true);
        panel.metricCombo()->setCurrentIndex(0);
        QVERIFY(panel.chartView()->chart()->toolTip().contains(QStringLiteral("Success")));
        QCOMPARE(panel.bestPaths().size(), std::size_t(2));

        // Export writes what `pathlab compare --out` writes.
        QTemporaryDir dir;
        const std::filesystem::path out = dir.path().toStdString();
        panel.exportTo(out);
        for (const char *f : {"comparison.cfg", "results.csv", "summary.md", "astar_case1.log", "runs/gui-0.jsonl"})
            QVERIFY2(std::filesystem::exists(out / f), f);
        QVERIFY(std::filesystem::exists(out / "plots") && !std::filesystem::is_empty(out / "plots"));
        // Without the plot program the export says that the plots are missing, after writing the rest.
        QTemporaryDir noPlots;
        panel.setPlotProgram(noPlots.path() + QStringLiteral("/pathlab-plot"));
        try
        {
            panel.exportTo(noPlots.path().toStdString());
            QFAIL("export without a plot program did not say so");
        }
        catch (const core::Error &e)
        {
            QVERIFY2(QString::fromUtf8(e.what()).contains(QStringLiteral("but no plots: the plot program")), e.what());
        }
        QVERIFY(std::filesystem::exists(std::filesystem::path(noPlots.path().toStdString()) / "results.csv"));
        panel.setPlotProgram({});
        const std::vector<core::RunRecord> records = core::readRunRecords(out);
        QCOMPARE(records.size(), std::size_t(6));
        const core::ComparisonSpec spec = core::readComparisonFile(out / "comparison.cfg");
        QCOMPARE(spec.runs, 3u);
        QCOMPARE(spec.planners.size(), std::size_t(2));
        // The scene file is named as it is on disk (unmodified document).
        QCOMPARE(std::filesystem::path(spec.scenes.front()), test::paperScene("astar_case1"));
        std::ifstream csv(out / "results.csv");
        std::string header;
        std::getline(csv, header);
        QVERIFY(QString::fromStdString(header).contains(QStringLiteral("planner")));
        // `pathlab merge` reads the export as one of its own comparisons and writes the same tables from it.
        QProcess merge;
        merge.start(QStringLiteral(PATHLAB_CLI),
                    {QStringLiteral("merge"), QString::fromStdString(out.string()), QStringLiteral("--out"),
                     QString::fromStdString((out / "merged").string()), QStringLiteral("--no-pictures")});
        QVERIFY(merge.waitForFinished(120000));
        QVERIFY2(merge.exitCode() == 0, merge.readAllStandardError().constData());
        auto read = [](const std::filesystem::path &file)
        {
            std::ifstream in(file);
            std::stringstream text;
            text << in.rdbuf();
            return text.str();
        };
        QCOMPARE(read(out / "merged" / "results.csv"), read(out / "results.csv"));
        QCOMPARE(read(out / "merged" / "summary.md"), read(out / "summary.md"));
        QCOMPARE(read(out / "merged" / "astar_case1.log").size() > 0, true);
    }

    void exportOfAnEditedSceneCarriesTheSceneThatRan()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        doc.addObstacle(ShapeKind::Box);  // not saved
        ComparePanel panel(&doc);
        panel.setCheckedPlanners({QStringLiteral("AStar")});
        panel.setRuns(1);
        panel.setTimeLimit(10.0);
        QSignalSpy finished(panel.controller(), &CompareController::comparisonFinished);
        panel.run();
        QVERIFY(finished.wait(60000));
        QTemporaryDir dir;
        const std::filesystem::path out = dir.path().toStdString();
        panel.exportTo(out);
        const core::ComparisonSpec spec = core::readComparisonFile(out / "comparison.cfg");
        QCOMPARE(std::filesystem::path(spec.scenes.front()), out / "astar_case1.yaml");
        QVERIFY(core::loadScene(spec.scenes.front()) == doc.scene());
    }

    void compareCancelsBetweenRuns()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        ComparePanel panel(&doc);
        panel.setCheckedPlanners({QStringLiteral("RRTstar")});
        panel.setRuns(50);
        panel.setTimeLimit(0.2);
        QSignalSpy finished(panel.controller(), &CompareController::comparisonFinished);
        panel.run();
        QVERIFY(waitFor([&]() { return !panel.controller()->records().empty(); }, 10000));
        panel.cancel();
        QVERIFY(finished.wait(5000));
        QVERIFY(panel.controller()->wasCancelled());
        const int rows = panel.statisticsTable()->item(0, kColRuns)->text().toInt();
        QVERIFY(rows >= 1 && rows < 50);
        QVERIFY(panel.statusText().contains(QStringLiteral("Cancelled")));
    }

    // Issue 19, item 10: a cancelled comparison says that it waits for the run under way, and for how long at
    // most; Cancel cannot be pressed twice.
    void compareCancelSaysWhatItWaitsFor()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        ComparePanel panel(&doc);
        panel.setCheckedPlanners({QStringLiteral("RRTstar")});
        panel.setRuns(3);
        panel.setTimeLimit(1.5);
        QSignalSpy finished(panel.controller(), &CompareController::comparisonFinished);
        panel.run();
        QVERIFY(panel.controller()->isRunning());
        auto *cancel = panel.findChild<QPushButton *>(QStringLiteral("cancelCompare"));
        QVERIFY(cancel != nullptr && cancel->isEnabled());
        panel.cancel();
        QVERIFY2(panel.statusText().contains(QStringLiteral("current run")) &&
                     panel.statusText().contains(QStringLiteral("1.5 s")),
                 qPrintable(panel.statusText()));
        QVERIFY(!cancel->isEnabled());
        QVERIFY(finished.wait(10000));
        QVERIFY(panel.statusText().contains(QStringLiteral("Cancelled")));
    }

    void compareRefusesBadConfigurations()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        ComparePanel panel(&doc);
        panel.setCheckedPlanners({QStringLiteral("RRTConnect")});
        QTableWidget *configs = panel.configurationTable();
        for (int r = 0; r < configs->rowCount(); ++r)
            if (configs->item(r, 0)->text() == QStringLiteral("RRTConnect"))
                configs->item(r, 2)->setText(QStringLiteral("range"));
        try
        {
            panel.configurations();
            QFAIL("a parameter without '=' must be refused");
        }
        catch (const core::Error &e)
        {
            QVERIFY(QString(e.what()).contains(QStringLiteral("expected name=value")));
        }
        panel.run();
        QVERIFY(!panel.controller()->isRunning());
        QVERIFY(panel.statusText().contains(QStringLiteral("expected name=value")));
    }
};

PATHLAB_GUI_TEST_MAIN(PlanningTest)
#include "test_gui_planning.moc"
