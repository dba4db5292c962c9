// The main window as a first user meets it (issue 19), under Xvfb with Mesa's OpenGL: results that belong to
// their scene, the animation with an endpoint selected, undo from a focused field, dialogs that never default
// to overwriting, errors that go with their cause, colours that do not mislead, and the smaller things (recent
// files, a table that shows every planner).
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include <QtCore/QTemporaryDir>
#include <QtCore/QTimer>
#include <QtTest/QSignalSpy>
#include <QtTest/QTest>
#include <QtWidgets/QDoubleSpinBox>
#include <QtWidgets/QMenu>
#include <QtWidgets/QMenuBar>
#include <QtWidgets/QMessageBox>
#include <QtWidgets/QPushButton>
#include <QtWidgets/QSlider>
#include <QtWidgets/QStatusBar>
#include <QtWidgets/QTableWidget>
#include <QtWidgets/QTreeWidget>

#include "ComparePanel.h"
#include "GuiTestSupport.h"
#include "MainWindow.h"
#include "PlanningPanel.h"
#include "PropertyPanel.h"
#include "Viewport.h"
#include "pathlab/core/Error.h"
#include "pathlab/view/SceneView.h"

using namespace pathlab;
using namespace pathlab::gui;

namespace
{

int countPolylines(const render::Scene &scene, const std::string &label)
{
    return static_cast<int>(std::count_if(scene.polylines.begin(), scene.polylines.end(),
                                          [&](const render::Polyline &p) { return p.label == label; }));
}

std::vector<std::string> polylineLabels(const render::Scene &scene)
{
    std::vector<std::string> out;
    for (const auto &p : scene.polylines)
        if (p.label != "Bezier control polygon")
            out.push_back(p.label);
    return out;
}

// A copy of a paper scene in @p folder whose robot path is absolute, so it opens from anywhere.
std::filesystem::path copyOfPaperScene(const QString &folder, const std::string &name)
{
    std::ifstream in(test::paperScene(name));
    std::stringstream text;
    text << in.rdbuf();
    std::string s = text.str();
    s.replace(s.find("../robots"), 9, (std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes" / "robots").string());
    const std::filesystem::path out = std::filesystem::path(folder.toStdString()) / (name + ".yaml");
    std::filesystem::create_directories(out.parent_path());
    std::ofstream(out) << s;
    return out;
}

QMenu *menuNamed(QMainWindow *window, const QString &text)
{
    const QList<QMenu *> menus = window->menuBar()->findChildren<QMenu *>();
    for (QMenu *m : menus)
        if (m->title() == text)
            return m;
    return nullptr;
}

}  // namespace

class TrialTest : public QObject
{
    Q_OBJECT
private:
    MainWindow *window_ = nullptr;

    void compare(const QStringList &planners, int runs, double timeLimit = 5.0)
    {
        ComparePanel *compare = window_->compare();
        compare->setCheckedPlanners(planners);
        compare->setRuns(runs);
        compare->setTimeLimit(timeLimit);
        QSignalSpy finished(compare->controller(), &CompareController::comparisonFinished);
        compare->run();
        QVERIFY2(finished.wait(120000), qPrintable(compare->statusText()));
    }

    void plan(const QString &planner, double timeLimit)
    {
        PlanningPanel *planning = window_->planning();
        QVERIFY(planning->setPlanner(planner));
        planning->setTimeLimit(timeLimit);
        QSignalSpy finished(planning->controller(), &PlanController::planningFinished);
        planning->plan();
        QVERIFY(finished.wait(60000));
        QVERIFY(window_->document()->planResult().has_value());
    }

private slots:
    void initTestCase()
    {
        window_ = new MainWindow;
        window_->setPromptsEnabled(false);
        window_->resize(1600, 960);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
    }

    void cleanupTestCase()
    {
        window_->close();
        delete window_;
    }

    // Item 1: a comparison belongs to the scene it ran on.
    void resultsDoNotOutliveTheirScene()
    {
        compare({QStringLiteral("RRTConnect")}, 2);
        ComparePanel *compare = window_->compare();
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "RRTConnect"), 1);
        QVERIFY(window_->openFile(test::paperScene("bezier_case3")));
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "RRTConnect"), 0);
        QVERIFY(compare->bestPaths().empty());
        QCOMPARE(compare->statisticsTable()->rowCount(), 0);
        QTemporaryDir dir;
        QVERIFY_THROWS_EXCEPTION(core::Error, compare->exportTo(dir.path().toStdString()));

        // An edit after a comparison: its paths leave the view and Export refuses rather than write results
        // that do not match the scene.
        this->compare({QStringLiteral("RRTConnect")}, 1);
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "RRTConnect"), 1);
        window_->document()->addObstacle(ShapeKind::Box);
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "RRTConnect"), 0);
        QVERIFY2(compare->statusText().contains(QStringLiteral("previous scene")), qPrintable(compare->statusText()));
        try
        {
            compare->exportTo(dir.path().toStdString());
            QFAIL("exporting results of a scene edited since must be refused");
        }
        catch (const core::Error &e)
        {
            QVERIFY2(QString(e.what()).contains(QStringLiteral("previous scene")), e.what());
        }
        window_->document()->undoStack()->undo();
    }

    // Item 1 and 9: a plan and a comparison in one view: each path once in the legend, each in its own colour.
    void onePathPerLabelAndNoSharedColours()
    {
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
        compare({QStringLiteral("Bezier"), QStringLiteral("RRTConnect")}, 1);
        plan(QStringLiteral("RRTConnect"), 5.0);
        // KPIECE1 hashes onto Bezier's orange: a result of it beside the comparison must get another colour.
        core::PlanResult kpiece = *window_->document()->planResult();
        kpiece.planner = "KPIECE1";
        window_->document()->setPlanResult(kpiece);
        const render::Scene &scene = window_->viewport()->renderScene();
        const std::vector<std::string> labels = polylineLabels(scene);
        QCOMPARE(labels.size(), std::size_t(3));
        QCOMPARE(std::set<std::string>(labels.begin(), labels.end()).size(), labels.size());
        std::set<std::tuple<float, float, float>> colours;
        for (const auto &p : scene.polylines)
            if (p.label != "Bezier control polygon")
                colours.insert({p.color.r, p.color.g, p.color.b});
        QCOMPARE(colours.size(), labels.size());
        // The same planner planned and compared: two labels, not "RRTConnect" twice.
        plan(QStringLiteral("RRTConnect"), 5.0);
        const std::vector<std::string> again = polylineLabels(window_->viewport()->renderScene());
        QCOMPARE(std::set<std::string>(again.begin(), again.end()).size(), again.size());
    }

    // Item 3: the animation moves the arm even while the start or goal is selected.
    void animationShowsWithAnEndpointSelected()
    {
        plan(QStringLiteral("RRTConnect"), 5.0);
        PlanningPanel *planning = window_->planning();
        window_->select({Selection::Kind::Goal});
        planning->scrubber()->setValue(planning->scrubber()->maximum() / 2);
        const auto q = planning->animatedConfiguration();
        QVERIFY(q.has_value());
        const auto problem = window_->document()->problem();
        view::ViewOptions options;
        options.robotAt = *q;
        options.ghosts = false;
        const render::Scene expected = view::makeRenderScene(*problem, {}, options);
        // The outermost link that is drawn (the tool link itself may have no geometry).
        std::string tool;
        for (const auto &link : problem->robot().links())
            for (const auto &p : expected.primitives)
                if (!p.ghost && p.name == link.name)
                    tool = link.name;
        auto solidPose = [&](const render::Scene &scene) -> std::optional<Eigen::Vector3d>
        {
            for (const auto &p : scene.primitives)
                if (!p.ghost && p.name == tool)
                    return p.pose.translation();
            return std::nullopt;
        };
        const auto shown = solidPose(window_->viewport()->renderScene());
        QVERIFY(shown && solidPose(expected));
        QVERIFY2((*shown - *solidPose(expected)).norm() < 1e-9, "the arm is not where the animation is");
        planning->scrubber()->setValue(0);
        window_->select({});
    }

    // Item 4: Ctrl+Z undoes the document even when a property field has the focus; Ctrl+Y and Ctrl+Shift+Z redo.
    void undoFromAFocusedField()
    {
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_));
        SceneDocument *doc = window_->document();
        window_->select({Selection::Kind::Obstacle, 0});
        auto *x = window_->properties()->findChild<QDoubleSpinBox *>(QStringLiteral("position0"));
        QVERIFY(x != nullptr);
        const double before = doc->scene().obstacles[0].position.x();
        x->setFocus();
        QTRY_VERIFY(x->hasFocus());
        x->selectAll();
        QTest::keyClicks(x, QStringLiteral("250"));
        QTest::keyClick(x, Qt::Key_Return);
        QVERIFY(std::abs(doc->scene().obstacles[0].position.x() - 0.25) < 1e-9);
        QVERIFY(x->hasFocus());
        QTest::keyClick(x, Qt::Key_Z, Qt::ControlModifier);
        QVERIFY2(std::abs(doc->scene().obstacles[0].position.x() - before) < 1e-12, "Ctrl+Z did not undo");
        QTest::keyClick(x, Qt::Key_Y, Qt::ControlModifier);
        QVERIFY2(std::abs(doc->scene().obstacles[0].position.x() - 0.25) < 1e-9, "Ctrl+Y did not redo");
        QTest::keyClick(x, Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(x, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY2(std::abs(doc->scene().obstacles[0].position.x() - 0.25) < 1e-9, "Ctrl+Shift+Z did not redo");
        doc->undoStack()->undo();
        QVERIFY(!doc->isModified());
        window_->select({});
    }

    // Item 6: the discard question never has Save as its default; a failed open on the command line gives an
    // empty untitled scene, not a bundled one to edit in place.
    void dialogsNeverDefaultToOverwriting()
    {
        window_->setPromptsEnabled(true);
        window_->document()->addObstacle(ShapeKind::Box);
        QMessageBox::StandardButton defaultButton = QMessageBox::Save;
        QTimer::singleShot(200,
                           [&defaultButton]()
                           {
                               if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget()))
                               {
                                   defaultButton = box->standardButton(box->defaultButton());
                                   box->button(QMessageBox::Cancel)->click();
                               }
                           });
        window_->close();
        window_->setPromptsEnabled(false);
        QVERIFY(window_->isVisible());
        QVERIFY2(defaultButton != QMessageBox::Save, "Enter would save over the file");
        window_->document()->undoStack()->undo();

        MainWindow fresh;
        fresh.setPromptsEnabled(false);
        QVERIFY(fresh.openStartupScene(QStringLiteral("/no/such/scene.yaml")));
        QVERIFY(fresh.document()->filePath().empty());
        QVERIFY(fresh.document()->scene().obstacles.empty());
        QCOMPARE(fresh.document()->displayName(), QStringLiteral("untitled"));
    }

    // Item 8: errors go with their cause; the tree and Properties agree after a failed open.
    void errorsDoNotOutliveTheirCause()
    {
        QVERIFY(!window_->openFile("/no/such/scene.yaml"));
        QVERIFY(window_->statusBar()->currentMessage().contains(QStringLiteral("no such file")));
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
        QVERIFY2(!window_->statusBar()->currentMessage().contains(QStringLiteral("no such file")),
                 qPrintable(window_->statusBar()->currentMessage()));
        window_->select({Selection::Kind::Start});
        QVERIFY(!window_->openFile("/no/such/scene.yaml"));
        const auto items = window_->sceneTree()->selectedItems();
        const Selection shown = window_->properties()->selection();
        QCOMPARE(shown.kind, window_->selection().kind);
        if (shown.kind == Selection::Kind::None)
            QVERIFY2(items.isEmpty(), qPrintable(items.isEmpty() ? QString() : items.front()->text(0)));
        else
            QVERIFY(items.size() == 1 && items.front()->text(0).startsWith(QStringLiteral("Start")));
        window_->select({});
    }

    // Item 9: no translucent pose is drawn where the solid arm is (z-fighting, and a purple overlay that makes
    // the arm read as colliding).
    void noGhostOnTheSolidArm()
    {
        for (const Selection::Kind kind : {Selection::Kind::None, Selection::Kind::Start, Selection::Kind::Goal})
        {
            window_->select({kind});
            const render::Scene &scene = window_->viewport()->renderScene();
            for (const auto &ghost : scene.primitives)
            {
                if (!ghost.ghost)
                    continue;
                for (const auto &solid : scene.primitives)
                    QVERIFY2(solid.ghost || solid.name != ghost.name || !solid.pose.isApprox(ghost.pose, 1e-9) ||
                                 solid.shape != ghost.shape,
                             qPrintable(QStringLiteral("a ghost of %1 on the solid arm (selection %2)")
                                            .arg(QString::fromStdString(ghost.name))
                                            .arg(static_cast<int>(kind))));
            }
        }
        window_->select({});
    }

    // Item 10: four compared planners fit the table; two recent files of one name can be told apart.
    void fourPlannersFitTheTable()
    {
        compare(
            {QStringLiteral("RRTConnect"), QStringLiteral("RRT"), QStringLiteral("BKPIECE1"), QStringLiteral("Bezier")},
            1, 2.0);
        QTableWidget *table = window_->compare()->statisticsTable();
        QCOMPARE(table->rowCount(), 4);
        QTest::qWait(50);
        const int bottom = table->rowViewportPosition(3) + table->rowHeight(3);
        QVERIFY2(bottom <= table->viewport()->height(),
                 qPrintable(QStringLiteral("row 4 ends at %1 of %2").arg(bottom).arg(table->viewport()->height())));
    }

    void recentFilesOfOneNameDiffer()
    {
        QTemporaryDir dir;
        QVERIFY(window_->openFile(copyOfPaperScene(dir.path() + QStringLiteral("/lab"), "bezier_case1")));
        QVERIFY(window_->openFile(copyOfPaperScene(dir.path() + QStringLiteral("/home"), "bezier_case1")));
        QMenu *recent = menuNamed(window_, QStringLiteral("Open &Recent"));
        QVERIFY(recent != nullptr);
        QStringList texts;
        for (QAction *a : recent->actions())
            texts << a->text();
        QVERIFY(texts.size() >= 2);
        QVERIFY2(texts[0] != texts[1], qPrintable(texts.join(QStringLiteral(" | "))));
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
    }
};

PATHLAB_GUI_TEST_MAIN(TrialTest)
#include "test_gui_window_trial.moc"
