#pragma once
/// @file
/// The main window: the 3D viewport in the centre, the scene tree and property editor on the left, planning on
/// the right, the comparison and the log at the bottom; File, Edit, View and Paper menus; settings, recent
/// files and the autosave copy.

#include <filesystem>

#include <QtWidgets/QMainWindow>

#include "SceneDocument.h"
#include "pathlab/view/SceneView.h"

QT_FORWARD_DECLARE_CLASS(QTreeWidget)
QT_FORWARD_DECLARE_CLASS(QTreeWidgetItem)
QT_FORWARD_DECLARE_CLASS(QDockWidget)
QT_FORWARD_DECLARE_CLASS(QMenu)
QT_FORWARD_DECLARE_CLASS(QTimer)
QT_FORWARD_DECLARE_CLASS(QAction)
QT_FORWARD_DECLARE_CLASS(QToolBar)

namespace pathlab::gui
{

class Viewport;
class PropertyPanel;
class PlanningPanel;
class ComparePanel;
class LogPanel;

class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    SceneDocument *document()
    {
        return document_;
    }
    Viewport *viewport()
    {
        return viewport_;
    }
    PropertyPanel *properties()
    {
        return properties_;
    }
    PlanningPanel *planning()
    {
        return planning_;
    }
    ComparePanel *compare()
    {
        return compare_;
    }
    LogPanel *log()
    {
        return log_;
    }
    QTreeWidget *sceneTree()
    {
        return tree_;
    }
    QList<QDockWidget *> docks() const;

    /// Opens @p file, reporting failures in a message box (or the log when prompts are off). True on success.
    bool openFile(const std::filesystem::path &file);
    void select(const Selection &selection);
    const Selection &selection() const
    {
        return selection_;
    }
    /// What the app opens at start-up: the scene named on the command line (@p file, may be empty), else the
    /// paper's first case, else a new scene. False when not even a new scene could be made (no robot).
    bool openStartupScene(const QString &file);
    /// Offers the autosave copy of an earlier session, if there is one.
    void offerRecovery();
    /// Tests turn modal dialogs off: questions take their default answer and errors go to the log.
    void setPromptsEnabled(bool enabled)
    {
        prompts_ = enabled;
    }
    /// Rebuilds the render scene now (normally done on every change).
    void refreshView(bool fit = false);

protected:
    void closeEvent(QCloseEvent *event) override;
    /// Ctrl+Z, Ctrl+Y and Ctrl+Shift+Z in a property field undo and redo the document, not the field's text.
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    void buildActions();
    void buildFileMenu();
    void buildEditMenu();
    void buildViewMenu();
    void buildPlanningMenu();
    void buildPaperMenu();
    void buildHelpMenu();
    void buildToolBars();
    /// The first window's size: most of the screen, with the docks in proportion.
    void sizeToScreen();
    void buildDocks();
    void rebuildTree();
    void syncTreeSelection();
    void updateTitle();
    bool maybeSave();
    bool saveDocument();
    bool saveDocumentAs();
    void openDialog();
    void importDialog();
    void exportComparison();
    void addRecentFile(const std::filesystem::path &file);
    void rebuildRecentMenu();
    /// The paths the view shows: each once in the legend and each in its own colour.
    std::vector<view::PathView> viewPaths() const;
    /// Removes translucent start/goal primitives lying exactly on the solid arm.
    static void dropGhostsOnTheArm(render::Scene &scene);
    void onPrimitiveClicked(const QString &name);
    void onDragMoved(const Eigen::Vector3d &position, bool finished);
    void onTreeSelection();
    void showError(const QString &title, const QString &message);
    QString lastFolder() const;
    void setLastFolder(const std::filesystem::path &file);

    SceneDocument *document_;
    Viewport *viewport_ = nullptr;
    QTreeWidget *tree_ = nullptr;
    PropertyPanel *properties_ = nullptr;
    PlanningPanel *planning_ = nullptr;
    ComparePanel *compare_ = nullptr;
    LogPanel *log_ = nullptr;
    QDockWidget *treeDock_ = nullptr;
    QDockWidget *propertyDock_ = nullptr;
    QDockWidget *planningDock_ = nullptr;
    QDockWidget *compareDock_ = nullptr;
    QDockWidget *logDock_ = nullptr;
    QMenu *recentMenu_ = nullptr;
    QMenu *viewMenu_ = nullptr;
    QTimer *autosave_ = nullptr;
    struct Actions
    {
        QAction *newScene = nullptr;
        QAction *open = nullptr;
        QAction *save = nullptr;
        QAction *undo = nullptr;
        QAction *redo = nullptr;
        QAction *addBox = nullptr;
        QAction *addSphere = nullptr;
        QAction *addCylinder = nullptr;
        QAction *plan = nullptr;
        QToolBar *viewBar = nullptr;
    } actions_;
    QAction *duplicateAction_ = nullptr;
    QAction *deleteAction_ = nullptr;
    QAction *showCollisionAction_ = nullptr;  ///< View > Show collision geometry
    Selection selection_;
    bool prompts_ = true;
    bool updatingTree_ = false;
    bool fitNext_ = true;
    int dragSession_ = 1;
};

}  // namespace pathlab::gui
