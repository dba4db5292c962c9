// SceneDocument: opening, editing through the undo stack, joint edits with collision feedback, saving and
// reopening, autosave recovery, MoveIt import, and errors that name the file. No display needed.
#include <fstream>

#include <QtTest/QSignalSpy>
#include <QtTest/QTest>

#include "GuiTestSupport.h"
#include "SceneDocument.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

using namespace pathlab;
using namespace pathlab::gui;

class DocumentTest : public QObject
{
    Q_OBJECT
private slots:
    void opensAPaperScene()
    {
        SceneDocument doc;
        QSignalSpy changed(&doc, &SceneDocument::sceneChanged);
        doc.open(test::paperScene("bezier_case1"));
        QCOMPARE(changed.count(), 1);
        QCOMPARE(doc.scene().name, std::string("bezier_case1"));
        QCOMPARE(doc.scene().obstacles.size(), std::size_t(2));
        QVERIFY(doc.problem() != nullptr);
        QVERIFY(doc.problemCurrent());
        QVERIFY(doc.problem()->usable());
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.displayName(), QStringLiteral("bezier_case1.yaml"));
    }

    void addUndoRedoObstacle()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        const core::Scene original = doc.scene();
        const int index = doc.addObstacle(ShapeKind::Cylinder);
        QCOMPARE(index, 2);
        QCOMPARE(doc.scene().obstacles.size(), std::size_t(3));
        QVERIFY(std::holds_alternative<core::CylinderShape>(doc.scene().obstacles[2].geometry));
        QCOMPARE(doc.scene().obstacles[2].name, std::string("cylinder1"));
        QVERIFY(doc.isModified());
        // The problem follows the scene: the new obstacle is in the collision checker.
        QCOMPARE(doc.problem()->collision().obstacles().size(), std::size_t(3));
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == original);
        QCOMPARE(doc.problem()->collision().obstacles().size(), std::size_t(2));
        QVERIFY(!doc.isModified());
        doc.undoStack()->redo();
        QCOMPARE(doc.scene().obstacles.size(), std::size_t(3));
        QCOMPARE(doc.undoStack()->undoText(), QStringLiteral("Add cylinder1"));
        // Duplicate and delete are single undoable steps too.
        const int copy = doc.duplicateObstacle(0);
        QCOMPARE(doc.scene().obstacles[static_cast<std::size_t>(copy)].name, std::string("obstacle3"));
        QVERIFY(doc.scene().obstacles[static_cast<std::size_t>(copy)].position != doc.scene().obstacles[0].position);
        doc.removeObstacle(0);
        QCOMPARE(doc.scene().obstacles.front().name, std::string("obstacle2"));
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        doc.undoStack()->undo();
        QVERIFY(doc.scene() == original);
    }

    void dragEditsMergeIntoOneUndoStep()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        const Eigen::Vector3d start = doc.scene().obstacles[0].position;
        for (int i = 1; i <= 5; ++i)
            doc.setObstaclePosition(0, start + Eigen::Vector3d(0.01 * i, 0, 0), 42);
        QCOMPARE(doc.undoStack()->count(), 1);
        QVERIFY((doc.scene().obstacles[0].position - (start + Eigen::Vector3d(0.05, 0, 0))).norm() < 1e-12);
        doc.undoStack()->undo();
        QVERIFY((doc.scene().obstacles[0].position - start).norm() < 1e-12);
    }

    void jointEditChangesCollisionFeedback()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        std::vector<double> q = doc.endpointJoints(Endpoint::Start);
        QCOMPARE(q.size(), std::size_t(5));
        QVERIFY(!doc.checkConfiguration(q).collision);
        // Put an obstacle on the start's tool point: the start now collides, naming the obstacle.
        const Eigen::Vector3d tool = doc.problem()->toolPoint(q.data());
        const int index = doc.addObstacle(ShapeKind::Sphere);
        doc.setObstaclePosition(index, tool);
        const core::CollisionReport hit = doc.checkConfiguration(q);
        QVERIFY(hit.collision);
        QVERIFY(QString::fromStdString(hit.describe()).contains(QStringLiteral("sphere1")));
        QVERIFY(!doc.problem()->startStatus().valid);
        // Moving the base joint swings the arm away from it: feedback is free again.
        q[0] += 1.0;
        doc.setEndpointJoints(Endpoint::Start, q);
        QCOMPARE(doc.endpointJoints(Endpoint::Start), q);
        QVERIFY(!doc.checkConfiguration(q).collision);
        QVERIFY(doc.problem()->startStatus().valid);
        QVERIFY(std::holds_alternative<core::JointTarget>(doc.scene().start->value));
    }

    void endpointDragsDeferTheRebuildButNotTheAnswers()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        const auto before = doc.problem();
        std::vector<double> q = doc.endpointJoints(Endpoint::Start);
        q[0] += 0.2;
        doc.setEndpointJoints(Endpoint::Start, q, 77);  // a slider drag
        // The scene and the collision answer follow at once; the problem is rebuilt when the drag pauses.
        QCOMPARE(doc.endpointJoints(Endpoint::Start), q);
        QVERIFY(!doc.problemCurrent());
        QCOMPARE(doc.problem(), before);
        QSignalSpy rebuilt(&doc, &SceneDocument::problemChanged);
        QVERIFY(rebuilt.wait(2000));
        QVERIFY(doc.problemCurrent());
        QVERIFY(std::abs(doc.problem()->start()[0] - q[0]) < 1e-12);
        // Planning never sees a stale problem: currentProblem() rebuilds at once.
        q[0] += 0.1;
        doc.setEndpointJoints(Endpoint::Start, q, 77);
        QVERIFY(std::abs(doc.currentProblem()->start()[0] - q[0]) < 1e-12);
        QVERIFY(doc.problemCurrent());
        // An obstacle drag rebuilds at once: the collision checker changes.
        doc.setObstaclePosition(0, Eigen::Vector3d(0.1, 0.1, 0.1), 78);
        QVERIFY(doc.problemCurrent());
        QVERIFY((doc.problem()->collision().obstacles()[0].pose.translation() - Eigen::Vector3d(0.1, 0.1, 0.1)).norm() <
                1e-12);
    }

    void toolTargetIsSolvedWithIk()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        const Eigen::Vector3d target(0.30, 0.10, 0.15);
        QVERIFY(doc.setEndpointTool(Endpoint::Goal, target));
        const std::vector<double> q = doc.endpointJoints(Endpoint::Goal);
        QVERIFY((doc.problem()->toolPoint(q.data()) - target).norm() < 1e-4);
        // Out of reach: refused, nothing changes.
        const int steps = doc.undoStack()->count();
        QVERIFY(!doc.setEndpointTool(Endpoint::Goal, Eigen::Vector3d(5.0, 5.0, 5.0)));
        QCOMPARE(doc.undoStack()->count(), steps);
    }

    void controlPointsAreEditable()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        const Eigen::Vector3d p(0.25, 0.2, 0.2);
        doc.setControlPoint(1, p);
        QVERIFY((doc.scene().bezier->controlPoints[1] - p).norm() < 1e-12);
        const int added = doc.addControlPoint();
        QCOMPARE(doc.scene().bezier->controlPoints.size(), std::size_t(5));
        QCOMPARE(added, 3);
        doc.removeControlPoint(added);
        QCOMPARE(doc.scene().bezier->controlPoints.size(), std::size_t(4));
    }

    void saveReopenCompareEqual()
    {
        QTemporaryDir dir;
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        doc.addObstacle(ShapeKind::Box);
        doc.setObstaclePosition(2, Eigen::Vector3d(0.31, 0.12, 0.05));
        const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / "edited.yaml";
        doc.saveAs(file);
        QVERIFY(!doc.isModified());
        QCOMPARE(doc.filePath(), file);
        SceneDocument reopened;
        reopened.open(file);
        QVERIFY(reopened.scene() == doc.scene());
        QVERIFY(reopened.problem()->usable());
        // Undo history survives saving; undoing makes the document modified again.
        doc.undoStack()->undo();
        QVERIFY(doc.isModified());
        doc.save();
        QVERIFY(core::loadScene(file) == doc.scene());
    }

    void saveWithoutPathSaysSo()
    {
        SceneDocument doc;
        doc.newScene();
        try
        {
            doc.save();
            QFAIL("save() without a file must throw");
        }
        catch (const core::Error &e)
        {
            QVERIFY(QString(e.what()).contains(QStringLiteral("Save As")));
        }
    }

    void openErrorNamesTheFileAndKeepsTheDocument()
    {
        QTemporaryDir dir;
        const std::string bad = (dir.path() + QStringLiteral("/bad.yaml")).toStdString();
        std::ofstream(bad) << "name: bad\nrobot: {point: 2}\nbounds: {min: [0, 0], max: [1, 1]}\n"
                              "obstacles:\n  - {box: {size: [1, -2, 1]}}\n";
        SceneDocument doc;
        doc.open(test::paperScene("astar_case1"));
        try
        {
            doc.open(bad);
            QFAIL("a malformed scene must throw");
        }
        catch (const core::Error &e)
        {
            QVERIFY2(QString(e.what()).contains(QStringLiteral("bad.yaml:5")), e.what());
        }
        QCOMPARE(doc.scene().name, std::string("astar_case1"));
    }

    void autosaveCopyIsRecovered()
    {
        SceneDocument doc;
        doc.open(test::paperScene("astar_case2"));
        doc.addObstacle(ShapeKind::Box);
        doc.writeAutosave();
        QVERIFY(std::filesystem::exists(SceneDocument::autosavePath()));
        // Inside this test's own folder, not the user's.
        QVERIFY(QString::fromStdString(SceneDocument::autosavePath().string())
                    .startsWith(qEnvironmentVariable("XDG_DATA_HOME")));
        SceneDocument recovered;
        recovered.recover(SceneDocument::autosavePath(), doc.filePath());
        QVERIFY(recovered.scene() == doc.scene());
        QVERIFY(recovered.isModified());  // not saved yet
        QCOMPARE(recovered.filePath(), doc.filePath());
        // Undo shows the saved file's content.
        recovered.undoStack()->undo();
        QCOMPARE(recovered.scene().obstacles.size(), doc.scene().obstacles.size() - 1);
        QVERIFY(!recovered.isModified());
        recovered.removeAutosave();
        QVERIFY(!std::filesystem::exists(SceneDocument::autosavePath()));
        // An unmodified document leaves no autosave copy.
        SceneDocument clean;
        clean.open(test::paperScene("astar_case2"));
        clean.writeAutosave();
        QVERIFY(!std::filesystem::exists(SceneDocument::autosavePath()));
    }

    void importsMoveItObstacles()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        const auto robot = doc.scene().robot;
        doc.importMoveIt(test::testData("scenes/moveit_new.scene"));
        QVERIFY(doc.scene().robot == robot);
        const core::Scene imported = core::importMoveItScene(test::testData("scenes/moveit_new.scene"));
        QVERIFY(doc.scene().obstacles == imported.obstacles);
        doc.undoStack()->undo();
        QCOMPARE(doc.scene().obstacles.size(), std::size_t(2));
    }

    void newSceneIsPlannable()
    {
        SceneDocument doc;
        doc.newScene();
        QVERIFY(doc.problemCurrent());
        QVERIFY(doc.problem()->usable());
        QVERIFY(doc.filePath().empty());
        QVERIFY(!doc.isModified());
    }
};

PATHLAB_GUI_TEST_MAIN(DocumentTest)
#include "test_gui_document.moc"
