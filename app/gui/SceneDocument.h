#pragma once
/// @file
/// The document behind the desktop app: one core::Scene, the QUndoStack that every edit goes through, the
/// file it came from, the PlanningProblem built from it and the last plan's result. Plain model/controller
/// code without widgets, so the QtTest suite drives it directly.

#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QtCore/QObject>
#include <QtCore/QString>
#include <QtCore/QTimer>
#include <QtGui/QUndoStack>

#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/Scene.h"

namespace pathlab::gui
{

/// Which end of the motion an edit is about.
enum class Endpoint
{
    Start,
    Goal
};

/// Obstacle shapes the app can add (walls come only from files).
enum class ShapeKind
{
    Box,
    Sphere,
    Cylinder
};

/// What is selected in the scene tree and the view.
struct Selection
{
    enum class Kind
    {
        None,
        Robot,
        Obstacle,
        Start,
        Goal,
        ControlPoint
    };
    Kind kind = Kind::None;
    int index = -1;  ///< obstacle or control point index

    bool operator==(const Selection &) const = default;
};

/// A scene being edited. Every change of the scene is a QUndoCommand on undoStack(); the document is
/// modified exactly when the stack is not at its clean index.
class SceneDocument : public QObject
{
    Q_OBJECT
public:
    explicit SceneDocument(QObject *parent = nullptr);
    ~SceneDocument() override;

    const core::Scene &scene() const
    {
        return scene_;
    }
    QUndoStack *undoStack()
    {
        return &undo_;
    }
    /// The file the scene is saved in; empty for a new or imported scene.
    const std::filesystem::path &filePath() const
    {
        return path_;
    }
    bool isModified() const
    {
        return !undo_.isClean();
    }
    /// The file name, or the scene name for an unsaved scene.
    QString displayName() const;

    /// The problem built from the current scene; the last one that could be built when the current scene
    /// cannot (then problemError() says why). Null only before the first successful build.
    std::shared_ptr<const core::PlanningProblem> problem() const
    {
        return problem_;
    }
    /// Why the current scene is not a plannable problem (unreachable target, bad joint count); empty when it is.
    const QString &problemError() const
    {
        return problemError_;
    }
    /// Counts scene changes (edits, undo, redo, open), so a worker's result can be matched to its scene.
    unsigned long revision() const
    {
        return revision_;
    }
    /// True when problem() was built from the current scene (not an older one).
    bool problemCurrent() const
    {
        return problemCurrent_;
    }
    /// problem() brought up to date first: what planning must use. During a slider or mouse drag of the start or
    /// goal the rebuild (about 70 ms for the 5250, mostly its self-collision matrix) waits until the drag pauses,
    /// since the obstacles, and so every collision answer, are unchanged.
    std::shared_ptr<const core::PlanningProblem> currentProblem();

    // Files. Each throws core::Error (message naming the file) and leaves the document unchanged on failure.
    /// A Lab-Volt 5250 scene without obstacles, start and goal at the arm's zero pose.
    void newScene();
    void open(const std::filesystem::path &file);
    /// Saves atomically to filePath(). @throws core::Error when there is no file path yet.
    void save();
    void saveAs(const std::filesystem::path &file);
    /// Replaces the obstacles by those of a MoveIt `.scene` file (one undoable edit); the robot, start and goal
    /// stay, since a `.scene` file has none.
    void importMoveIt(const std::filesystem::path &file);
    /// Opens a recovered autosave copy: its content, but no file path (the user chooses where to save it).
    void recover(const std::filesystem::path &autosaveFile, const std::filesystem::path &originalFile);

    // Edits. Each pushes one command; @p mergeKey != 0 merges with the previous command of the same key (one
    // undo step for a whole slider drag or mouse drag).
    /// Adds an obstacle in front of the robot, named uniquely; returns its index.
    int addObstacle(ShapeKind kind);
    int duplicateObstacle(int index);
    void removeObstacle(int index);
    void setObstacle(int index, const core::SceneObstacle &obstacle, int mergeKey = 0);
    void setObstaclePosition(int index, const Eigen::Vector3d &position, int mergeKey = 0);
    /// Start or goal as joint values (rad; point robots: the position in m).
    void setEndpointJoints(Endpoint endpoint, const std::vector<double> &joints, int mergeKey = 0);
    /// Start or goal from a tool point, solved with the problem's inverse kinematics (closed form for the 5250)
    /// from the current joints as seed, so the arm keeps its branch while dragging.
    /// @return false (and nothing changes) when the point is out of reach.
    bool setEndpointTool(Endpoint endpoint, const Eigen::Vector3d &toolPoint, int mergeKey = 0);
    void setControlPoint(int index, const Eigen::Vector3d &point, int mergeKey = 0);
    /// Adds a Bézier control point after the last one (creating the polygon from start to goal if none).
    int addControlPoint();
    void removeControlPoint(int index);
    void setSceneName(const std::string &name);
    /// Any change of the whole scene as one undoable step.
    void applyScene(const core::Scene &scene, const QString &text, int mergeKey = 0);

    /// Resolved joint values of the start or goal (from problem()); empty when unknown.
    std::vector<double> endpointJoints(Endpoint endpoint) const;
    /// Collision report of the robot at @p q against the current problem (live feedback for sliders).
    core::CollisionReport checkConfiguration(const std::vector<double> &q) const;

    /// The last plan on this scene; cleared when the scene changes.
    const std::optional<core::PlanResult> &planResult() const
    {
        return planResult_;
    }
    void setPlanResult(std::optional<core::PlanResult> result);

    /// Writes the scene to autosavePath() when modified (and removes that file when not).
    void writeAutosave() const;
    void removeAutosave() const;
    /// The autosave copy's location (QStandardPaths::AppDataLocation/autosave.yaml).
    static std::filesystem::path autosavePath();
    /// The autosave copy's side file naming the original file (may be empty).
    static std::filesystem::path autosaveOriginPath();

    /// Called by the undo commands only; @p mergeKey != 0 for a drag, whose endpoint edits may defer the rebuild.
    void setSceneFromCommand(const core::Scene &scene, int mergeKey = 0);

signals:
    /// The scene's content changed (edit, undo, redo, open, new).
    void sceneChanged();
    /// The file path or the modified flag changed.
    void fileStateChanged();
    /// Another document took this one's place (open, new, recover): results of the old scene no longer apply.
    /// Emitted before the new scene's sceneChanged().
    void documentReplaced();
    void planResultChanged();
    /// problem() was rebuilt after a deferred endpoint edit (start/goal status, ghosts).
    void problemChanged();

private:
    void rebuildProblem();
    void rebuildDeferred();
    void syncWithSavedFile();
    void replaceDocument(const core::Scene &scene, std::filesystem::path path);
    std::string uniqueObstacleName(const std::string &stem) const;
    /// The place nearest @p wanted, on a whole-millimetre grid, where a cube of @p size overlaps no obstacle.
    Eigen::Vector3d freePlace(const Eigen::Vector3d &wanted, double size) const;

    core::Scene scene_;
    QUndoStack undo_;
    std::filesystem::path path_;
    std::shared_ptr<const core::PlanningProblem> problem_;
    QString problemError_;
    bool problemCurrent_ = false;
    unsigned long revision_ = 0;
    int lastMergeKey_ = 0;  ///< merge key of the command being applied (0: a discrete edit)
    bool rebuildPending_ = false;
    QTimer rebuildTimer_;
    std::optional<core::PlanResult> planResult_;
};

/// Folder of the scenes shipped with PathLab (`scenes/`): beside the installed binary
/// (`../share/pathlab/scenes`) or in the source tree for a build-tree binary.
std::filesystem::path scenesFolder();

/// True for a file inside scenesFolder(): a reference scene that the app opens but never overwrites.
bool isBundledScene(const std::filesystem::path &file);

}  // namespace pathlab::gui
