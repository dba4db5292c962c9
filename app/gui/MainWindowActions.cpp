// MainWindow's menus, toolbars and keys (split from MainWindow.cpp along that seam).
#include <QtCore/QDir>
#include <QtCore/QFileInfo>
#include <QtGui/QAction>
#include <QtGui/QKeySequence>
#include <QtWidgets/QApplication>
#include <QtWidgets/QDockWidget>
#include <QtWidgets/QMenuBar>
#include <QtWidgets/QMessageBox>
#include <QtWidgets/QStyle>
#include <QtWidgets/QToolBar>
#include <QtWidgets/QToolButton>

#include "ComparePanel.h"
#include "MainWindow.h"
#include "PlanningPanel.h"
#include "Viewport.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::gui
{

namespace fs = std::filesystem;

namespace
{

// "Save the scene (Ctrl+S)": a toolbar tooltip says what the action does and its key.
void describe(QAction *action, const QString &what)
{
    const QKeySequence key = action->shortcut();
    action->setToolTip(key.isEmpty() ? what :
                                       QStringLiteral("%1 (%2)").arg(what, key.toString(QKeySequence::NativeText)));
    action->setStatusTip(what);
}

}  // namespace

void MainWindow::buildActions()
{
    buildFileMenu();
    buildEditMenu();
    buildViewMenu();
    buildPlanningMenu();
    buildPaperMenu();
    buildHelpMenu();
    buildToolBars();
}

void MainWindow::buildFileMenu()
{
    QStyle *s = style();
    QMenu *file = menuBar()->addMenu(tr("&File"));
    actions_.newScene = file->addAction(s->standardIcon(QStyle::SP_FileIcon), tr("&New"), this,
                                        [this]()
                                        {
                                            if (!maybeSave())
                                                return;
                                            fitNext_ = true;
                                            try
                                            {
                                                document_->newScene();
                                            }
                                            catch (const std::exception &e)
                                            {
                                                showError(tr("New scene"), QString::fromStdString(e.what()));
                                            }
                                        });
    actions_.newScene->setShortcut(QKeySequence::New);
    describe(actions_.newScene, tr("Start a new scene: the Lab-Volt 5250 without obstacles"));
    actions_.open =
        file->addAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this, &MainWindow::openDialog);
    actions_.open->setShortcut(QKeySequence::Open);
    describe(actions_.open, tr("Open a scene file"));
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    file->addAction(tr("&Import MoveIt .scene…"), this, &MainWindow::importDialog);
    file->addSeparator();
    actions_.save =
        file->addAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this, &MainWindow::saveDocument);
    actions_.save->setShortcut(QKeySequence::Save);
    describe(actions_.save, tr("Save the scene (bundled scenes: Save As a copy)"));
    QAction *saveAs = file->addAction(tr("Save &As…"), this, &MainWindow::saveDocumentAs);
    saveAs->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    describe(saveAs, tr("Save the scene in another file"));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildEditMenu()
{
    QStyle *s = style();
    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    actions_.undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    actions_.undo->setShortcut(QKeySequence::Undo);
    actions_.undo->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
    actions_.redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    // Ctrl+Y and Ctrl+Shift+Z both redo, whatever the platform's own key is.
    actions_.redo->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_Y), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)});
    actions_.redo->setIcon(s->standardIcon(QStyle::SP_ArrowForward));
    edit->addAction(actions_.undo);
    edit->addAction(actions_.redo);
    edit->addSeparator();
    auto addShape = [this, edit](const QString &text, ShapeKind kind, QKeySequence key, const QString &what)
    {
        QAction *a = edit->addAction(text, this,
                                     [this, kind]() {
                                         select({Selection::Kind::Obstacle, document_->addObstacle(kind)});
                                     });
        a->setShortcut(key);
        describe(a, what);
        return a;
    };
    actions_.addBox = addShape(tr("Add &Box"), ShapeKind::Box, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_B),
                               tr("Add a 40 mm box between start and goal"));
    actions_.addSphere = addShape(tr("Add S&phere"), ShapeKind::Sphere, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P),
                                  tr("Add a 40 mm sphere between start and goal"));
    actions_.addCylinder =
        addShape(tr("Add &Cylinder"), ShapeKind::Cylinder, QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Y),
                 tr("Add a 40 mm cylinder between start and goal"));
    edit->addAction(tr("Add Bézier control &point"), this,
                    [this]() {
                        select({Selection::Kind::ControlPoint, document_->addControlPoint()});
                    });
    duplicateAction_ =
        edit->addAction(tr("&Duplicate"), this,
                        [this]()
                        {
                            if (selection_.kind == Selection::Kind::Obstacle)
                                select({Selection::Kind::Obstacle, document_->duplicateObstacle(selection_.index)});
                        });
    duplicateAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_D));
    describe(duplicateAction_, tr("Duplicate the selected obstacle"));
    deleteAction_ = edit->addAction(s->standardIcon(QStyle::SP_TrashIcon), tr("De&lete"), this,
                                    [this]()
                                    {
                                        if (selection_.kind == Selection::Kind::Obstacle)
                                            document_->removeObstacle(selection_.index);
                                        else if (selection_.kind == Selection::Kind::ControlPoint)
                                            document_->removeControlPoint(selection_.index);
                                        else
                                            return;
                                        select({});
                                    });
    deleteAction_->setShortcut(QKeySequence::Delete);
    describe(deleteAction_, tr("Delete the selected obstacle or control point"));
    duplicateAction_->setEnabled(false);
    deleteAction_->setEnabled(false);
}

void MainWindow::buildViewMenu()
{
    viewMenu_ = menuBar()->addMenu(tr("&View"));
    actions_.viewBar = new QToolBar(tr("View"), this);
    actions_.viewBar->setObjectName(QStringLiteral("viewToolBar"));
    for (auto [name, preset, key, what] :
         {std::tuple{tr("&Iso"), render::CameraPreset::Iso, Qt::Key_1, tr("Look at the scene from above at an angle")},
          std::tuple{tr("&Top"), render::CameraPreset::Top, Qt::Key_2, tr("Look down on the scene")},
          std::tuple{tr("&Front"), render::CameraPreset::Front, Qt::Key_3, tr("Look at the scene from the front")},
          std::tuple{tr("&Side"), render::CameraPreset::Side, Qt::Key_4, tr("Look at the scene from the side")}})
    {
        QAction *a = viewMenu_->addAction(name, this, [this, p = preset]() { viewport_->setPreset(p); });
        a->setShortcut(QKeySequence(Qt::CTRL | key));
        describe(a, what);
        actions_.viewBar->addAction(a);
    }
    QAction *fit = viewMenu_->addAction(tr("Fit to &scene"), this, [this]() { viewport_->fitToScene(); });
    fit->setShortcut(QKeySequence(Qt::Key_F));
    describe(fit, tr("Zoom so the whole scene fits the view"));
    actions_.viewBar->addAction(fit);
    // Issue 15: the robot drawn as the collision checker sees it instead of its visual meshes.
    showCollisionAction_ = viewMenu_->addAction(tr("Show &collision geometry"));
    showCollisionAction_->setCheckable(true);
    showCollisionAction_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
    describe(showCollisionAction_, tr("Draw the robot's collision geometry instead of its visual meshes"));
    connect(showCollisionAction_, &QAction::toggled, this, [this]() { refreshView(false); });
    viewMenu_->addSeparator();
    for (QDockWidget *d : docks())
        viewMenu_->addAction(d->toggleViewAction());
}

void MainWindow::buildPlanningMenu()
{
    QMenu *planning = menuBar()->addMenu(tr("P&lanning"));
    actions_.plan = planning->addAction(style()->standardIcon(QStyle::SP_MediaPlay), tr("&Plan"), this,
                                        [this]()
                                        {
                                            planningDock_->raise();
                                            planning_->plan();
                                        });
    actions_.plan->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    describe(actions_.plan, tr("Plan with the planner chosen in the Planning panel"));
    QAction *cancel = planning->addAction(tr("&Cancel planning"), this,
                                          [this]()
                                          {
                                              planning_->cancel();
                                              compare_->cancel();
                                          });
    cancel->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_Period));
    describe(cancel, tr("Stop the plan or comparison under way"));
    QAction *compare = planning->addAction(tr("Co&mpare"), this,
                                           [this]()
                                           {
                                               compareDock_->raise();
                                               compare_->run();
                                           });
    compare->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    describe(compare, tr("Run the comparison set up in the Compare panel"));
    planning->addSeparator();
    planning->addAction(actions_.addBox);
    planning->addAction(actions_.addSphere);
    planning->addAction(actions_.addCylinder);
}

void MainWindow::buildPaperMenu()
{
    QMenu *paper = menuBar()->addMenu(tr("&Paper"));
    const fs::path paperDir = scenesFolder() / "paper";
    QStringList files =
        QDir(QString::fromStdString(paperDir.string())).entryList({QStringLiteral("*.yaml")}, QDir::Files, QDir::Name);
    for (const QString &f : files)
    {
        const fs::path path = paperDir / f.toStdString();
        QString title = QFileInfo(f).baseName();
        try
        {
            const std::string description = core::loadScene(path).description;
            if (!description.empty())
                title += QStringLiteral(" — ") + QString::fromStdString(description);
        }
        catch (const std::exception &)
        {
        }
        paper->addAction(title, this,
                         [this, path]()
                         {
                             if (maybeSave())
                                 openFile(path);
                         });
    }
    if (files.isEmpty())
        paper->addAction(tr("(no paper scenes found in %1)").arg(QString::fromStdString(paperDir.string())))
            ->setEnabled(false);
}

void MainWindow::buildHelpMenu()
{
    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&Controls"), this,
                    [this]()
                    {
                        QMessageBox::information(
                            this, tr("Controls"),
                            tr("<b>View</b>: left drag orbits, middle drag or Shift+left drag pans, the wheel zooms; "
                               "Ctrl+1…4 iso/top/front/side, F fits the scene.<br><b>Select</b>: click an obstacle "
                               "in the view or any item in the Scene tree.<br><b>Move</b>: Ctrl+drag moves the "
                               "selected obstacle, control point or start/goal tool target on the horizontal "
                               "plane; Ctrl+Shift+drag moves it up and down.<br><b>Plan</b>: Ctrl+R plans, "
                               "Ctrl+Shift+R compares, Ctrl+. cancels.<br>Every edit can be undone (Ctrl+Z; "
                               "Ctrl+Y or Ctrl+Shift+Z redoes)."));
                    });
    help->addAction(tr("&About PathLab"), this,
                    [this]()
                    {
                        QMessageBox::about(
                            this, tr("About PathLab"),
                            tr("<b>PathLab</b> %1<br>Collision-free path planning for the Lab-Volt 5250 with OMPL.<br>"
                               "OpenGL: %2")
                                .arg(QCoreApplication::applicationVersion(), viewport_->glDescription()));
                    });
}

void MainWindow::buildToolBars()
{
    QToolBar *main = addToolBar(tr("File and edit"));
    main->setObjectName(QStringLiteral("mainToolBar"));
    main->addAction(actions_.newScene);
    main->addAction(actions_.open);
    main->addAction(actions_.save);
    main->addSeparator();
    main->addAction(actions_.undo);
    main->addAction(actions_.redo);
    main->addSeparator();
    main->addAction(actions_.addBox);
    main->addAction(actions_.addSphere);
    main->addAction(actions_.addCylinder);
    main->addAction(duplicateAction_);
    main->addAction(deleteAction_);
    main->addSeparator();
    main->addAction(actions_.plan);
    main->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    // Undo and redo texts name the edit ("Undo Move box1"): icons only, so the toolbar does not jump. Their
    // tooltips follow the text, with the key.
    for (QAction *a : {actions_.undo, actions_.redo})
    {
        if (auto *button = qobject_cast<QToolButton *>(main->widgetForAction(a)))
            button->setToolButtonStyle(Qt::ToolButtonIconOnly);
        connect(a, &QAction::changed, this,
                [a]()
                {
                    const QString tip = QStringLiteral("%1 (%2)").arg(a->text().remove(QLatin1Char('&')),
                                                                      a->shortcut().toString(QKeySequence::NativeText));
                    if (a->toolTip() != tip)
                        a->setToolTip(tip);
                });
    }
    addToolBar(actions_.viewBar);
}

}  // namespace pathlab::gui
