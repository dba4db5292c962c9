// The main window under Xvfb with a real OpenGL 3.3 core context (Mesa llvmpipe): open a paper scene, edit it,
// set a joint slider and see the collision feedback, plan with AStar and see the path in the view's render scene,
// compare two planners, pick by clicking, and a screenshot check: the viewport is not blank and no dock is empty.
// Screenshots of the main states are written to PATHLAB_GUI_TEST_OUTPUT (the same as docs/images/gui-*.png).
#include <cmath>

#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCore/QDir>
#include <QtGui/QImage>
#include <QtTest/QSignalSpy>
#include <QtTest/QTest>
#include <QtWidgets/QDockWidget>
#include <QtWidgets/QCheckBox>
#include <QtWidgets/QLabel>
#include <QtWidgets/QMenu>
#include <QtWidgets/QMenuBar>
#include <QtWidgets/QMessageBox>
#include <QtWidgets/QPushButton>
#include <QtCore/QTimer>
#include <QtWidgets/QSlider>
#include <QtWidgets/QStatusBar>
#include <QtWidgets/QTableWidget>
#include <QtWidgets/QTreeWidget>

#include "ComparePanel.h"
#include "GuiTestSupport.h"
#include "LogPanel.h"
#include "MainWindow.h"
#include "PlanningPanel.h"
#include "PropertyPanel.h"
#include "Viewport.h"

using namespace pathlab;
using namespace pathlab::gui;

namespace
{

// Variance of the grey level over @p rect of @p image: a flat or gradient-only area stays far below the
// threshold the tests use; a drawn robot, obstacles and a path are far above it.
double greyVariance(const QImage &image, const QRect &rect)
{
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int y = rect.top(); y <= rect.bottom(); y += 2)
        for (int x = rect.left(); x <= rect.right(); x += 2)
        {
            const double g = qGray(image.pixel(x, y));
            sum += g;
            sum2 += g * g;
            ++n;
        }
    const double mean = sum / std::max(n, 1);
    return sum2 / std::max(n, 1) - mean * mean;
}

constexpr double kMinViewportVariance = 150.0;

void saveShot(const QImage &image, const QString &name)
{
    QDir().mkpath(QStringLiteral(PATHLAB_GUI_TEST_OUTPUT));
    image.save(QStringLiteral(PATHLAB_GUI_TEST_OUTPUT "/") + name);
}

int countPolylines(const render::Scene &scene, const std::string &label)
{
    return static_cast<int>(std::count_if(scene.polylines.begin(), scene.polylines.end(),
                                          [&](const render::Polyline &p) { return p.label == label; }));
}

}  // namespace

class WindowTest : public QObject
{
    Q_OBJECT
private:
    MainWindow *window_ = nullptr;

private slots:
    void initTestCase()
    {
        window_ = new MainWindow;
        window_->setPromptsEnabled(false);
        window_->resize(1600, 960);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_));
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
        QTest::qWait(200);
        qInfo("OpenGL: %s", qPrintable(window_->viewport()->glDescription()));
        QVERIFY2(window_->viewport()->glError().isEmpty(), qPrintable(window_->viewport()->glError()));
    }

    void cleanupTestCase()
    {
        window_->close();
        delete window_;
    }

    void sceneIsOpenInTreeAndView()
    {
        QCOMPARE(window_->windowTitle(), QStringLiteral("bezier_case1.yaml[*] — PathLab"));
        QTreeWidget *tree = window_->sceneTree();
        const auto found = tree->findItems(QStringLiteral("obstacle1"), Qt::MatchStartsWith | Qt::MatchRecursive);
        QCOMPARE(found.size(), 1);
        const render::Scene &scene = window_->viewport()->renderScene();
        QVERIFY(std::any_of(scene.primitives.begin(), scene.primitives.end(),
                            [](const auto &p) { return p.name == "obstacle2"; }));
        QVERIFY(countPolylines(scene, "Bezier control polygon") + static_cast<int>(scene.polylines.size()) >= 1);
    }

    void addObstacleUndoRedoThroughTheWindow()
    {
        SceneDocument *doc = window_->document();
        const int index = doc->addObstacle(ShapeKind::Box);
        window_->select({Selection::Kind::Obstacle, index});
        QVERIFY(window_->isWindowModified());
        QCOMPARE(
            window_->sceneTree()->findItems(QStringLiteral("box1"), Qt::MatchStartsWith | Qt::MatchRecursive).size(),
            1);
        auto hasBox = [&]()
        {
            const auto &prims = window_->viewport()->renderScene().primitives;
            return std::any_of(prims.begin(), prims.end(), [](const auto &p) { return p.name == "box1"; });
        };
        QVERIFY(hasBox());
        doc->undoStack()->undo();
        QVERIFY(!hasBox());
        QVERIFY(!window_->isWindowModified());
        doc->undoStack()->redo();
        QVERIFY(hasBox());
        doc->undoStack()->undo();
    }

    void clickingTheTreeSelects()
    {
        QTreeWidget *tree = window_->sceneTree();
        const auto items = tree->findItems(QStringLiteral("obstacle2"), Qt::MatchStartsWith | Qt::MatchRecursive);
        QCOMPARE(items.size(), 1);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier,
                          tree->visualItemRect(items.front()).center());
        QCOMPARE(window_->selection().kind, Selection::Kind::Obstacle);
        QCOMPARE(window_->selection().index, 1);
        const auto goal = tree->findItems(QStringLiteral("Goal"), Qt::MatchStartsWith | Qt::MatchRecursive);
        QCOMPARE(goal.size(), 1);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, Qt::NoModifier,
                          tree->visualItemRect(goal.front()).center());
        QCOMPARE(window_->selection().kind, Selection::Kind::Goal);
        QCOMPARE(window_->properties()->jointSliders().size(), std::size_t(5));
        window_->select({});
        QVERIFY(tree->selectedItems().isEmpty());
    }

    void clickPicksAnObstacle()
    {
        window_->select({});
        Viewport *view = window_->viewport();
        const auto &obstacle = window_->document()->scene().obstacles[0];
        const auto pixel = view->camera().project(obstacle.position, view->width(), view->height());
        QVERIFY(pixel.has_value());
        QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, QPoint(int((*pixel).x()), int((*pixel).y())));
        QCOMPARE(window_->selection().kind, Selection::Kind::Obstacle);
        QCOMPARE(window_->selection().index, 0);
        // The selected obstacle is drawn highlighted.
        const auto &prims = view->renderScene().primitives;
        QVERIFY(std::any_of(prims.begin(), prims.end(),
                            [](const auto &p) { return p.name == "obstacle1" && p.highlighted; }));
    }

    void ctrlDragMovesTheSelectedObstacle()
    {
        window_->select({Selection::Kind::Obstacle, 0});
        Viewport *view = window_->viewport();
        SceneDocument *doc = window_->document();
        const Eigen::Vector3d before = doc->scene().obstacles[0].position;
        const auto pixel = view->camera().project(before, view->width(), view->height());
        QVERIFY(pixel.has_value());
        const QPoint from(int(pixel->x()), int(pixel->y()));
        const int steps = doc->undoStack()->index();
        QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(view, from + QPoint(8 * i, 0));
        QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, from + QPoint(40, 0));
        const Eigen::Vector3d after = doc->scene().obstacles[0].position;
        QVERIFY((after - before).norm() > 1e-3);
        QVERIFY(std::abs(after.z() - before.z()) < 1e-9);  // on the horizontal plane
        QCOMPARE(doc->undoStack()->index(), steps + 1);    // one undo step for the whole drag
        doc->undoStack()->undo();
        QVERIFY((doc->scene().obstacles[0].position - before).norm() < 1e-12);
    }

    void ctrlDragMovesTheToolTargetThroughIk()
    {
        SceneDocument *doc = window_->document();
        window_->select({Selection::Kind::Goal});
        Viewport *view = window_->viewport();
        const std::vector<double> q0 = doc->endpointJoints(Endpoint::Goal);
        const Eigen::Vector3d tool0 = doc->problem()->toolPoint(q0.data());
        const auto pixel = view->camera().project(tool0, view->width(), view->height());
        QVERIFY(pixel.has_value());
        const QPoint from(int(pixel->x()), int(pixel->y()));
        QTest::mousePress(view, Qt::LeftButton, Qt::ControlModifier, from);
        for (int i = 1; i <= 4; ++i)
            QTest::mouseMove(view, from + QPoint(-5 * i, 3 * i));
        QTest::mouseRelease(view, Qt::LeftButton, Qt::ControlModifier, from + QPoint(-20, 12));
        const std::vector<double> q1 = doc->endpointJoints(Endpoint::Goal);
        const Eigen::Vector3d tool1 = doc->currentProblem()->toolPoint(q1.data());
        QVERIFY2((tool1 - tool0).norm() > 1e-3, qPrintable(QString::number((tool1 - tool0).norm())));
        QVERIFY(std::abs(tool1.z() - tool0.z()) < 1e-4);  // the tool point stayed on its horizontal plane
        doc->undoStack()->undo();
        window_->select({});
    }

    void orbitChangesTheCamera()
    {
        Viewport *view = window_->viewport();
        const Eigen::Vector3d eye = view->camera().eye;
        const QPoint c = view->rect().center();
        window_->select({});
        QTest::mousePress(view, Qt::LeftButton, Qt::NoModifier, c);
        QTest::mouseMove(view, c + QPoint(30, 0));
        QTest::mouseMove(view, c + QPoint(60, 10));
        QTest::mouseRelease(view, Qt::LeftButton, Qt::NoModifier, c + QPoint(60, 10));
        QVERIFY((view->camera().eye - eye).norm() > 1e-3);
        QCOMPARE(window_->selection().kind, Selection::Kind::None);  // a drag is not a click
        view->setPreset(render::CameraPreset::Iso);
    }

    void jointSliderGivesCollisionFeedback()
    {
        SceneDocument *doc = window_->document();
        // An obstacle on the start's tool point.
        const std::vector<double> q = doc->endpointJoints(Endpoint::Start);
        const int index = doc->addObstacle(ShapeKind::Sphere);
        doc->setObstaclePosition(index, doc->problem()->toolPoint(q.data()));
        window_->select({Selection::Kind::Start});
        PropertyPanel *panel = window_->properties();
        QCOMPARE(panel->jointSliders().size(), std::size_t(5));
        QVERIFY2(panel->collisionText().contains(QStringLiteral("In collision")), qPrintable(panel->collisionText()));
        QVERIFY(panel->collisionText().contains(QStringLiteral("sphere1")));
        auto litObstacle = [&]()
        {
            const auto &prims = window_->viewport()->renderScene().primitives;
            return std::any_of(prims.begin(), prims.end(),
                               [](const auto &p) { return p.name == "sphere1" && p.highlighted; });
        };
        QVERIFY(litObstacle());
        // The colliding link is drawn red, so it is seen even where the rim is small.
        const auto &prims = window_->viewport()->renderScene().primitives;
        const std::string link = doc->checkConfiguration(q).pairs.front().link;
        QVERIFY(std::any_of(prims.begin(), prims.end(),
                            [&](const auto &p)
                            { return p.name == link && !p.ghost && p.color == render::rgb(0xe53935); }));
        QTest::qWait(50);
        saveShot(window_->grab().toImage(), QStringLiteral("gui-collision.png"));
        // Turn the base: the arm swings away, the feedback turns free and the highlight goes.
        QSlider *base = panel->jointSliders()[0];
        base->setValue(base->value() + base->maximum() / 6);
        QVERIFY2(panel->collisionText().contains(QStringLiteral("Collision-free")), qPrintable(panel->collisionText()));
        QVERIFY(!litObstacle());
        QVERIFY(std::abs(doc->endpointJoints(Endpoint::Start)[0] - q[0]) > 0.1);
        // Undo twice: slider edit and obstacle gone (add + move = 2 steps).
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        doc->undoStack()->undo();
        QVERIFY(!doc->isModified());
        window_->select({});
    }

    void sceneScreenshotIsNotBlank()
    {
        window_->select({Selection::Kind::Obstacle, 0});
        // The status bar is the plain comparison area below: without the opening message, however long its path.
        window_->statusBar()->clearMessage();
        QTest::qWait(100);
        const QImage shot = window_->grab().toImage();
        saveShot(shot, QStringLiteral("gui-scene.png"));
        const QRect viewport(window_->viewport()->mapTo(window_, QPoint(0, 0)), window_->viewport()->size());
        const double variance = greyVariance(shot, viewport);
        qInfo("viewport grey variance %.0f", variance);
        QVERIFY2(variance > kMinViewportVariance, qPrintable(QString::number(variance)));
        // The same measure on a plain area (the status bar) is below the threshold, so the check can fail.
        const QRect status(window_->statusBar()->mapTo(window_, QPoint(0, 0)), window_->statusBar()->size());
        QVERIFY(greyVariance(shot, status.adjusted(600, 2, -2, -2)) < kMinViewportVariance);
        // Laid out: the viewport is large and every dock has a real size (the log shares the compare dock's tab).
        QVERIFY(window_->viewport()->width() >= 500 && window_->viewport()->height() >= 300);
        // The window fits the 1600-pixel screen it was given: no minimum size forces it wider.
        QVERIFY2(window_->width() <= 1600, qPrintable(QString::number(window_->width())));
        for (QDockWidget *dock : window_->docks())
        {
            // A dock behind another's tab is not shown; its tab is.
            if (!dock->isVisible() || dock->visibleRegion().isEmpty())
            {
                QVERIFY2(!window_->tabifiedDockWidgets(dock).isEmpty(), qPrintable(dock->windowTitle()));
                continue;
            }
            QVERIFY2(dock->width() >= 150 && dock->height() >= 150,
                     qPrintable(
                         QStringLiteral("%1: %2x%3").arg(dock->windowTitle()).arg(dock->width()).arg(dock->height())));
        }
        window_->select({});
    }

    void planWithAStarShowsThePath()
    {
        PlanningPanel *planning = window_->planning();
        QVERIFY(planning->setPlanner(QStringLiteral("AStar")));
        planning->setTimeLimit(20.0);
        QSignalSpy finished(planning->controller(), &PlanController::planningFinished);
        planning->plan();
        QVERIFY(finished.wait(60000));
        const auto &result = window_->document()->planResult();
        QVERIFY(result.has_value());
        QVERIFY2(result->solved, result->status.c_str());
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "AStar"), 1);
        QVERIFY(planning->statusText().contains(QStringLiteral("Exact solution")));
        // Scrub half way: the arm is drawn there.
        planning->scrubber()->setValue(planning->scrubber()->maximum() / 2);
        QTest::qWait(100);
        const QImage shot = window_->grab().toImage();
        saveShot(shot, QStringLiteral("gui-plan.png"));
        const QRect viewport(window_->viewport()->mapTo(window_, QPoint(0, 0)), window_->viewport()->size());
        QVERIFY(greyVariance(shot, viewport) > kMinViewportVariance);
        // The planner's graph (A*'s expanded lattice) on demand.
        auto *graph = planning->findChild<QCheckBox *>(QStringLiteral("showGraph"));
        QVERIFY(graph != nullptr);
        QVERIFY(window_->viewport()->renderScene().lineSets.empty());
        graph->setChecked(true);
        const auto &lines = window_->viewport()->renderScene().lineSets;
        QVERIFY(!lines.empty() && !lines.front().edges.empty());
        graph->setChecked(false);
        // Playing the animation advances the scrubber.
        planning->scrubber()->setValue(0);
        planning->setAnimationPlaying(true);
        QTRY_VERIFY_WITH_TIMEOUT(planning->scrubber()->value() > 0, 3000);
        planning->setAnimationPlaying(false);
    }

    void compareShowsTableChartAndBestPaths()
    {
        ComparePanel *compare = window_->compare();
        compare->setCheckedPlanners({QStringLiteral("Bezier"), QStringLiteral("RRTConnect")});
        compare->setRuns(3);
        compare->setTimeLimit(10.0);  // both stop when they have a path; the limit only guards a loaded machine
        QSignalSpy finished(compare->controller(), &CompareController::comparisonFinished);
        compare->run();
        QVERIFY(finished.wait(120000));
        QCOMPARE(compare->statisticsTable()->rowCount(), 2);
        QCOMPARE(compare->statisticsTable()->item(0, kColRuns)->text(), QStringLiteral("3"));
        QVERIFY(compare->chartView()->chart()->series().size() >= 1);
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "Bezier"), 1);
        QCOMPARE(countPolylines(window_->viewport()->renderScene(), "RRTConnect"), 1);
        QTest::qWait(150);
        saveShot(window_->grab().toImage(), QStringLiteral("gui-compare.png"));
    }

    void paperMenuOpensEveryCaseAndRemembersIt()
    {
        QMenu *paper = nullptr;
        for (QAction *a : window_->menuBar()->actions())
            if (a->text() == QStringLiteral("&Paper"))
                paper = a->menu();
        QVERIFY(paper != nullptr);
        const QStringList files =
            QDir(QStringLiteral(PATHLAB_SOURCE_DIR "/scenes/paper")).entryList({QStringLiteral("*.yaml")}, QDir::Files);
        QCOMPARE(paper->actions().size(), files.size());
        QAction *astar = nullptr;
        for (QAction *a : paper->actions())
            if (a->text().startsWith(QStringLiteral("astar_case2 ")))
                astar = a;
        QVERIFY(astar != nullptr);
        QVERIFY(astar->text().contains(QStringLiteral("Paper A* case 2")));  // the scene's description
        astar->trigger();
        QCOMPARE(window_->document()->scene().name, std::string("astar_case2"));
        const QStringList recent = QSettings().value(QStringLiteral("files/recent")).toStringList();
        QVERIFY(recent.first().endsWith(QStringLiteral("astar_case2.yaml")));
        QVERIFY(window_->openFile(test::paperScene("bezier_case1")));
    }

    void closingWithUnsavedChangesAsks()
    {
        window_->setPromptsEnabled(true);
        window_->document()->addObstacle(ShapeKind::Box);
        bool asked = false;
        QTimer::singleShot(200,
                           [&asked]()
                           {
                               if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget()))
                               {
                                   asked = box->text().contains(QStringLiteral("unsaved changes"));
                                   box->button(QMessageBox::Cancel)->click();
                               }
                           });
        window_->close();
        QVERIFY(asked);
        QVERIFY(window_->isVisible());  // Cancel keeps the window open
        window_->setPromptsEnabled(false);
        window_->document()->undoStack()->undo();
        QVERIFY(!window_->isWindowModified());
    }

    void ompLogReachesTheLogDock()
    {
        QTRY_VERIFY_WITH_TIMEOUT(window_->log()->text().contains(QStringLiteral("RRTConnect")), 3000);
    }
};

PATHLAB_GUI_TEST_MAIN(WindowTest)
#include "test_gui_window.moc"
