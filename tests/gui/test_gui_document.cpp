// SceneDocument: opening, editing through the undo stack, joint edits with collision feedback, saving and
// reopening, autosave recovery, MoveIt import, and errors that name the file. No display needed.
#include <fstream>
#include <regex>
#include <sstream>

#include <QtTest/QSignalSpy>
#include <QtTest/QTest>

#include "GuiTestSupport.h"
#include "SceneDocument.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

using namespace pathlab;
using namespace pathlab::gui;

namespace
{

std::string readText(const std::filesystem::path &file)
{
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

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

    // Issue 19, item 6: the bundled scenes are references; a save must never overwrite one.
    void bundledScenesAreReadOnly()
    {
        const std::filesystem::path paper = test::paperScene("bezier_case1");
        const std::string before = readText(paper);
        SceneDocument doc;
        doc.open(paper);
        doc.addObstacle(ShapeKind::Box);
        bool refused = false;
        try
        {
            doc.save();
        }
        catch (const core::Error &e)
        {
            refused = QString(e.what()).contains(QStringLiteral("Save As"));
        }
        const bool untouched = readText(paper) == before;
        if (!untouched)
            std::ofstream(paper, std::ios::binary) << before;  // put the reference scene back
        QVERIFY2(untouched, "saving a bundled scene overwrote it");
        QVERIFY(refused);
        QVERIFY(doc.isModified());
        // Save As elsewhere works, and the copy is an ordinary file.
        QTemporaryDir dir;
        const std::filesystem::path copy = std::filesystem::path(dir.path().toStdString()) / "mine.yaml";
        doc.saveAs(copy);
        doc.addObstacle(ShapeKind::Sphere);
        doc.save();
        QCOMPARE(core::loadScene(copy).obstacles.size(), std::size_t(4));
    }

    // Issue 19, item 7: a save keeps the file's comments, untouched lines and typed numbers.
    void saveKeepsWhatTheUserWrote()
    {
        QTemporaryDir dir;
        const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / "case1.yaml";
        std::string text = readText(test::paperScene("bezier_case1"));
        const std::string robots = (std::filesystem::path(PATHLAB_SOURCE_DIR) / "scenes" / "robots").string();
        text.replace(text.find("../robots"), 9, robots);
        std::ofstream(file, std::ios::binary) << text;
        SceneDocument doc;
        doc.open(file);
        doc.duplicateObstacle(1);  // computed in metres: 162.5 mm + an offset
        doc.addObstacle(ShapeKind::Box);
        doc.save();
        const std::string saved = readText(file);
        QVERIFY2(saved.rfind("# Paper, Table 1", 0) == 0, saved.c_str());
        QVERIFY2(saved.find("  - {name: obstacle1, box: {size: [40, 40, 40]}, position: [302.5, 180, 180]}\n") !=
                     std::string::npos,
                 saved.c_str());
        // No float noise: every number has at most 4 decimals (0.1 um in mm).
        QVERIFY2(!std::regex_search(saved, std::regex("[0-9]\\.[0-9]{5,}")), saved.c_str());
        QVERIFY(!doc.isModified());
        QVERIFY(core::loadScene(file) == doc.scene());
    }

    void newSceneSavesARelativeRobotPath()
    {
        QTemporaryDir dir;
        SceneDocument doc;
        doc.newScene();
        const std::filesystem::path file = std::filesystem::path(dir.path().toStdString()) / "sub" / "new.yaml";
        std::filesystem::create_directories(file.parent_path());
        doc.saveAs(file);
        const core::Scene saved = core::loadScene(file);
        const auto *robot = saved.urdfRobot();
        QVERIFY(robot != nullptr);
        QVERIFY2(std::filesystem::path(robot->urdf).is_relative(), robot->urdf.c_str());
        QVERIFY(std::filesystem::exists(robot->urdfPath));
    }

    // Issue 19, item 10: added obstacles do not overlap each other, and sit at round numbers.
    void addedObstaclesDoNotOverlap()
    {
        SceneDocument doc;
        doc.open(test::paperScene("bezier_case1"));
        for (int i = 0; i < 6; ++i)
            doc.addObstacle(ShapeKind::Box);
        const auto &obstacles = doc.scene().obstacles;
        for (std::size_t a = 2; a < obstacles.size(); ++a)
        {
            const Eigen::Vector3d p = obstacles[a].position * 1000.0;  // mm
            QVERIFY2((p - p.array().round().matrix()).norm() < 1e-6, qPrintable(QString::number(p.x(), 'g', 17)));
            for (std::size_t b = 0; b < obstacles.size(); ++b)
                if (a != b)
                {
                    // 40 mm cubes overlap unless their centres are 40 mm apart along some axis.
                    const double gap = (obstacles[a].position - obstacles[b].position).cwiseAbs().maxCoeff();
                    QVERIFY2(gap >= 0.04 - 1e-9, qPrintable(QStringLiteral("%1 and %2: %3 mm")
                                                                .arg(QString::fromStdString(obstacles[a].name),
                                                                     QString::fromStdString(obstacles[b].name))
                                                                .arg(gap * 1000)));
                }
        }
    }
};

PATHLAB_GUI_TEST_MAIN(DocumentTest)
#include "test_gui_document.moc"
