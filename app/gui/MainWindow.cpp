#include "MainWindow.h"

#include <QtCore/QDir>
#include <QtCore/QFileInfo>
#include <QtCore/QSettings>
#include <QtCore/QTimer>
#include <QtGui/QAction>
#include <QtGui/QCloseEvent>
#include <QtGui/QKeySequence>
#include <QtWidgets/QApplication>
#include <QtWidgets/QDockWidget>
#include <QtWidgets/QFileDialog>
#include <QtWidgets/QHeaderView>
#include <QtWidgets/QMenuBar>
#include <QtWidgets/QMessageBox>
#include <QtWidgets/QStatusBar>
#include <QtWidgets/QStyle>
#include <QtWidgets/QToolBar>
#include <QtWidgets/QToolButton>
#include <QtWidgets/QTreeWidget>

#include "ComparePanel.h"
#include "LogPanel.h"
#include "PlanningPanel.h"
#include "PropertyPanel.h"
#include "Viewport.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/view/SceneView.h"

#include <cstdio>
#include <fstream>

namespace pathlab::gui
{

namespace fs = std::filesystem;

namespace
{

constexpr int kMaxRecent = 8;
constexpr int kKindRole = Qt::UserRole;
constexpr int kIndexRole = Qt::UserRole + 1;

QTreeWidgetItem *treeItem(QTreeWidgetItem *parent, const QString &text, Selection::Kind kind, int index = -1)
{
    auto *item = new QTreeWidgetItem(parent, {text});
    item->setData(0, kKindRole, static_cast<int>(kind));
    item->setData(0, kIndexRole, index);
    return item;
}

QString shapeName(const core::ObstacleGeometry &g)
{
    switch (g.index())
    {
        case 0:
            return QStringLiteral("box");
        case 1:
            return QStringLiteral("sphere");
        case 2:
            return QStringLiteral("cylinder");
        default:
            return QStringLiteral("wall");
    }
}

render::Primitive marker(const Eigen::Vector3d &at, double radius, render::Rgba colour, const std::string &name)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = at;
    render::Primitive p = render::makeSphere(radius, pose, colour);
    p.highlighted = true;
    p.name = name;
    return p;
}

}  // namespace

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent), document_(new SceneDocument(this))
{
    setObjectName(QStringLiteral("pathlabMainWindow"));
    viewport_ = new Viewport(this);
    viewport_->setObjectName(QStringLiteral("viewport"));
    setCentralWidget(viewport_);
    // Presets and fits frame the scene as `pathlab render` does (planar scenes: from the top, whole area).
    viewport_->setFraming(
        [this](const std::string &view, double aspect)
        {
            const auto problem = document_->problem();
            if (!problem)
                return viewport_->camera();
            return view::cameraFor(*problem, viewport_->renderScene(), view, aspect);
        });
    buildDocks();
    buildActions();
    statusBar()->showMessage(
        tr("Left drag: orbit · Middle/Shift drag: pan · Wheel: zoom · Click: select · "
           "Ctrl+drag: move the selection"));

    connect(document_, &SceneDocument::sceneChanged, this,
            [this]()
            {
                rebuildTree();
                refreshView(fitNext_);
                fitNext_ = false;
                if (!document_->problemError().isEmpty())
                    statusBar()->showMessage(tr("The scene cannot be planned: %1").arg(document_->problemError()));
            });
    connect(document_, &SceneDocument::fileStateChanged, this, &MainWindow::updateTitle);
    connect(document_, &SceneDocument::problemChanged, this,
            [this]()
            {
                rebuildTree();
                properties_->refresh();
                refreshView();
            });
    connect(document_, &SceneDocument::planResultChanged, this, [this]() { refreshView(); });
    connect(planning_, &PlanningPanel::displayChanged, this, [this]() { refreshView(); });
    connect(compare_, &ComparePanel::bestPathsChanged, this, [this]() { refreshView(); });
    connect(compare_, &ComparePanel::exportRequested, this, &MainWindow::exportComparison);
    connect(compare_->controller(), &CompareController::comparisonStarted, this, [this]() { compareDock_->raise(); });
    connect(viewport_, &Viewport::primitiveClicked, this, &MainWindow::onPrimitiveClicked);
    connect(viewport_, &Viewport::dragMoved, this, &MainWindow::onDragMoved);
    connect(viewport_, &Viewport::glFailed, this, [this](const QString &m) { log_->append(core::LogLevel::Error, m); });

    autosave_ = new QTimer(this);
    autosave_->setInterval(30000);
    connect(autosave_, &QTimer::timeout, this,
            [this]()
            {
                try
                {
                    document_->writeAutosave();
                }
                catch (const std::exception &e)
                {
                    log_->append(core::LogLevel::Warning,
                                 tr("autosave failed: %1").arg(QString::fromStdString(e.what())));
                }
            });
    autosave_->start();

    QSettings settings;
    resize(1500, 940);
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    updateTitle();
}

MainWindow::~MainWindow() = default;

QList<QDockWidget *> MainWindow::docks() const
{
    return {treeDock_, propertyDock_, planningDock_, compareDock_, logDock_};
}

void MainWindow::buildDocks()
{
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowTabbedDocks);
    setCorner(Qt::BottomLeftCorner, Qt::LeftDockWidgetArea);
    setCorner(Qt::BottomRightCorner, Qt::RightDockWidgetArea);

    tree_ = new QTreeWidget(this);
    tree_->setObjectName(QStringLiteral("sceneTree"));
    tree_->setHeaderHidden(true);
    tree_->setMinimumWidth(220);
    connect(tree_, &QTreeWidget::itemSelectionChanged, this, &MainWindow::onTreeSelection);
    treeDock_ = new QDockWidget(tr("Scene"), this);
    treeDock_->setObjectName(QStringLiteral("sceneDock"));
    treeDock_->setWidget(tree_);
    addDockWidget(Qt::LeftDockWidgetArea, treeDock_);

    properties_ = new PropertyPanel(document_, this);
    properties_->setObjectName(QStringLiteral("propertyPanel"));
    propertyDock_ = new QDockWidget(tr("Properties"), this);
    propertyDock_->setObjectName(QStringLiteral("propertyDock"));
    propertyDock_->setWidget(properties_);
    addDockWidget(Qt::LeftDockWidgetArea, propertyDock_);

    planning_ = new PlanningPanel(document_, this);
    planning_->setObjectName(QStringLiteral("planningPanel"));
    planning_->setMinimumWidth(300);
    planningDock_ = new QDockWidget(tr("Planning"), this);
    planningDock_->setObjectName(QStringLiteral("planningDock"));
    planningDock_->setWidget(planning_);
    addDockWidget(Qt::RightDockWidgetArea, planningDock_);

    compare_ = new ComparePanel(document_, this);
    compare_->setObjectName(QStringLiteral("comparePanel"));
    compareDock_ = new QDockWidget(tr("Compare"), this);
    compareDock_->setObjectName(QStringLiteral("compareDock"));
    compareDock_->setWidget(compare_);
    addDockWidget(Qt::BottomDockWidgetArea, compareDock_);

    log_ = new LogPanel(this);
    log_->setObjectName(QStringLiteral("logPanel"));
    logDock_ = new QDockWidget(tr("Log"), this);
    logDock_->setObjectName(QStringLiteral("logDock"));
    logDock_->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, logDock_);
    tabifyDockWidget(compareDock_, logDock_);
    compareDock_->raise();
    resizeDocks({compareDock_}, {380}, Qt::Vertical);
    resizeDocks({treeDock_, planningDock_}, {260, 340}, Qt::Horizontal);
}

void MainWindow::buildActions()
{
    QStyle *s = style();
    QMenu *file = menuBar()->addMenu(tr("&File"));
    QAction *newAction = file->addAction(s->standardIcon(QStyle::SP_FileIcon), tr("&New"), this,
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
    newAction->setShortcut(QKeySequence::New);
    QAction *openAction =
        file->addAction(s->standardIcon(QStyle::SP_DialogOpenButton), tr("&Open…"), this, &MainWindow::openDialog);
    openAction->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &Recent"));
    rebuildRecentMenu();
    file->addAction(tr("&Import MoveIt .scene…"), this, &MainWindow::importDialog);
    file->addSeparator();
    QAction *saveAction =
        file->addAction(s->standardIcon(QStyle::SP_DialogSaveButton), tr("&Save"), this, &MainWindow::saveDocument);
    saveAction->setShortcut(QKeySequence::Save);
    QAction *saveAsAction = file->addAction(tr("Save &As…"), this, &MainWindow::saveDocumentAs);
    saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu *edit = menuBar()->addMenu(tr("&Edit"));
    QAction *undo = document_->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    undo->setIcon(s->standardIcon(QStyle::SP_ArrowBack));
    QAction *redo = document_->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    redo->setIcon(s->standardIcon(QStyle::SP_ArrowForward));
    edit->addAction(undo);
    edit->addAction(redo);
    edit->addSeparator();
    QAction *addBox = edit->addAction(tr("Add &Box"), this,
                                      [this]() {
                                          select({Selection::Kind::Obstacle, document_->addObstacle(ShapeKind::Box)});
                                      });
    QAction *addSphere =
        edit->addAction(tr("Add S&phere"), this,
                        [this]() {
                            select({Selection::Kind::Obstacle, document_->addObstacle(ShapeKind::Sphere)});
                        });
    QAction *addCylinder =
        edit->addAction(tr("Add &Cylinder"), this,
                        [this]() {
                            select({Selection::Kind::Obstacle, document_->addObstacle(ShapeKind::Cylinder)});
                        });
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
    duplicateAction_->setEnabled(false);
    deleteAction_->setEnabled(false);

    viewMenu_ = menuBar()->addMenu(tr("&View"));
    QToolBar *viewBar = new QToolBar(tr("View"), this);
    viewBar->setObjectName(QStringLiteral("viewToolBar"));
    for (auto [name, preset, key] : {std::tuple{tr("&Iso"), render::CameraPreset::Iso, Qt::Key_1},
                                     std::tuple{tr("&Top"), render::CameraPreset::Top, Qt::Key_2},
                                     std::tuple{tr("&Front"), render::CameraPreset::Front, Qt::Key_3},
                                     std::tuple{tr("&Side"), render::CameraPreset::Side, Qt::Key_4}})
    {
        QAction *a = viewMenu_->addAction(name, this, [this, p = preset]() { viewport_->setPreset(p); });
        a->setShortcut(QKeySequence(Qt::CTRL | key));
        viewBar->addAction(a);
    }
    QAction *fit = viewMenu_->addAction(tr("Fit to &scene"), this, [this]() { viewport_->fitToScene(); });
    fit->setShortcut(QKeySequence(Qt::Key_F));
    viewBar->addAction(fit);
    viewMenu_->addSeparator();
    for (QDockWidget *d : docks())
        viewMenu_->addAction(d->toggleViewAction());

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
                               "plane; Ctrl+Shift+drag moves it up and down.<br>Every edit can be undone."));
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

    QToolBar *main = addToolBar(tr("File and edit"));
    main->setObjectName(QStringLiteral("mainToolBar"));
    main->addAction(newAction);
    main->addAction(openAction);
    main->addAction(saveAction);
    main->addSeparator();
    main->addAction(undo);
    main->addAction(redo);
    main->addSeparator();
    main->addAction(addBox);
    main->addAction(addSphere);
    main->addAction(addCylinder);
    main->addAction(duplicateAction_);
    main->addAction(deleteAction_);
    main->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    // Undo and redo texts name the edit ("Undo Move box1"): icons only, so the toolbar does not jump.
    for (QAction *a : {undo, redo})
        if (auto *button = qobject_cast<QToolButton *>(main->widgetForAction(a)))
            button->setToolButtonStyle(Qt::ToolButtonIconOnly);
    addToolBar(viewBar);
}

void MainWindow::rebuildTree()
{
    updatingTree_ = true;
    tree_->clear();
    const core::Scene &scene = document_->scene();
    auto *root = tree_->invisibleRootItem();
    QString robot = tr("Robot");
    if (const auto *u = scene.urdfRobot())
        robot += QStringLiteral(": ") + QString::fromStdString(fs::path(u->urdf).stem().string());
    else if (const auto *p = scene.pointRobot())
        robot += tr(": point (%1-D)").arg(p->dimension);
    treeItem(root, robot, Selection::Kind::Robot);
    auto *obstacles = treeItem(root, tr("Obstacles (%1)").arg(scene.obstacles.size()), Selection::Kind::None);
    for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        treeItem(obstacles,
                 QStringLiteral("%1  (%2)")
                     .arg(QString::fromStdString(scene.obstacles[i].name), shapeName(scene.obstacles[i].geometry)),
                 Selection::Kind::Obstacle, static_cast<int>(i));
    const auto problem = document_->problem();
    auto endpointText = [&](const QString &name, bool valid)
    {
        return problem && !valid ? name + tr("  ⚠ in collision") : name;
    };
    treeItem(root, endpointText(tr("Start"), problem && problem->startStatus().valid), Selection::Kind::Start);
    treeItem(root, endpointText(tr("Goal"), problem && problem->goalStatus().valid), Selection::Kind::Goal);
    if (scene.bezier)
    {
        auto *points = treeItem(root, tr("Bézier control points (%1)").arg(scene.bezier->controlPoints.size()),
                                Selection::Kind::None);
        for (std::size_t i = 0; i < scene.bezier->controlPoints.size(); ++i)
            treeItem(points, QStringLiteral("P%1").arg(i), Selection::Kind::ControlPoint, static_cast<int>(i));
    }
    tree_->expandAll();
    updatingTree_ = false;
    syncTreeSelection();
}

void MainWindow::syncTreeSelection()
{
    // Selects the item of selection_ without rebuilding the tree: this also runs inside the tree's own
    // selection signal, where its items must stay alive.
    updatingTree_ = true;
    for (QTreeWidgetItemIterator it(tree_); *it; ++it)
    {
        const bool selected = selection_.kind != Selection::Kind::None &&
                              (*it)->data(0, kKindRole).toInt() == static_cast<int>(selection_.kind) &&
                              (*it)->data(0, kIndexRole).toInt() == selection_.index;
        if ((*it)->isSelected() != selected)
            (*it)->setSelected(selected);
    }
    updatingTree_ = false;
}

void MainWindow::onTreeSelection()
{
    if (updatingTree_)
        return;
    const auto items = tree_->selectedItems();
    if (items.isEmpty())
        select({});
    else
        select({static_cast<Selection::Kind>(items.front()->data(0, kKindRole).toInt()),
                items.front()->data(0, kIndexRole).toInt()});
}

void MainWindow::select(const Selection &selection)
{
    selection_ = selection;
    properties_->setSelection(selection);
    selection_ = properties_->selection();  // the panel drops selections that no longer exist
    duplicateAction_->setEnabled(selection_.kind == Selection::Kind::Obstacle);
    deleteAction_->setEnabled(selection_.kind == Selection::Kind::Obstacle ||
                              selection_.kind == Selection::Kind::ControlPoint);
    syncTreeSelection();
    refreshView();
}

void MainWindow::refreshView(bool fit)
{
    const auto problem = document_->problem();
    if (!problem)
        return;
    view::ViewOptions options;
    std::vector<view::PathView> paths;
    const auto &result = document_->planResult();
    if (result && !result->jointPath.empty())
        paths.push_back({result->planner, result->jointPath, std::nullopt});
    for (auto &p : compare_->bestPaths())
        paths.push_back(std::move(p));
    const Selection &sel = selection_;
    std::optional<Eigen::Vector3d> anchor;
    if (sel.kind == Selection::Kind::Start || sel.kind == Selection::Kind::Goal)
    {
        // Show the arm at the endpoint being edited, with whatever it hits highlighted.
        const std::vector<double> q =
            document_->endpointJoints(sel.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal);
        if (q.size() == problem->robot().dof())
        {
            options.robotAt = q;
            const core::CollisionReport report = document_->checkConfiguration(q);
            for (const auto &pair : report.pairs)
            {
                options.highlightLinks.push_back(pair.link);
                if (pair.self)
                    options.highlightLinks.push_back(pair.other);
                else
                    options.highlightObstacles.push_back(pair.other);
            }
            anchor = problem->toolPoint(q.data());
        }
    }
    else if (const auto q = planning_->animatedConfiguration(); q && planning_->scrubber()->value() > 0)
        options.robotAt = *q;
    else if (!problem->startStatus().valid)
    {
        // The arm is drawn at the start: show what makes the start unusable.
        for (const auto &pair : problem->startStatus().collision.pairs)
        {
            options.highlightLinks.push_back(pair.link);
            if (pair.self)
                options.highlightLinks.push_back(pair.other);
            else
                options.highlightObstacles.push_back(pair.other);
        }
    }
    if (sel.kind == Selection::Kind::Obstacle && sel.index >= 0 &&
        sel.index < static_cast<int>(document_->scene().obstacles.size()))
        anchor = document_->scene().obstacles[static_cast<std::size_t>(sel.index)].position;
    if (planning_->showPlannerGraph() && result)
    {
        options.graphVertices = result->graphVertices;
        options.graphEdges = result->graphEdges;
    }
    // What collides is in options.highlight* until here; the selected obstacle is added below.
    const std::vector<std::string> collidingLinks = options.highlightLinks;
    const std::vector<std::string> collidingObstacles = options.highlightObstacles;
    if (sel.kind == Selection::Kind::Obstacle && anchor)
        options.highlightObstacles.push_back(document_->scene().obstacles[static_cast<std::size_t>(sel.index)].name);
    render::Scene scene = view::makeRenderScene(*problem, paths, options);
    // A rim alone is easy to miss on a small link: colliding links turn red and colliding obstacles yellow.
    auto contains = [](const std::vector<std::string> &names, const std::string &name)
    {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    for (render::Primitive &p : scene.primitives)
    {
        if (p.ghost)
            continue;
        if (contains(collidingObstacles, p.name) && problem->robot().linkIndex(p.name) < 0)
            p.color = render::rgb(0xffc400);
        else if (contains(collidingLinks, p.name))
            p.color = render::rgb(0xe53935);
    }
    const double markerRadius = 0.012 * std::max(render::sceneBounds(scene).radius(), 0.05);
    if (sel.kind == Selection::Kind::ControlPoint && document_->scene().bezier &&
        sel.index < static_cast<int>(document_->scene().bezier->controlPoints.size()))
    {
        anchor = document_->scene().bezier->controlPoints[static_cast<std::size_t>(sel.index)];
        scene.primitives.push_back(
            marker(*anchor, 1.5 * markerRadius, render::rgb(0xff8f00), "selected control point"));
    }
    else if ((sel.kind == Selection::Kind::Start || sel.kind == Selection::Kind::Goal) && anchor)
        scene.primitives.push_back(marker(*anchor, markerRadius, render::rgb(0xff8f00), "tool target"));
    viewport_->setDragAnchor(anchor);
    viewport_->setPlanar(problem->workspaceDimension() == 2);
    viewport_->setRenderScene(std::move(scene), fit);
}

void MainWindow::onPrimitiveClicked(const QString &name)
{
    const auto &obstacles = document_->scene().obstacles;
    for (std::size_t i = 0; i < obstacles.size(); ++i)
        if (obstacles[i].name == name.toStdString())
        {
            select({Selection::Kind::Obstacle, static_cast<int>(i)});
            return;
        }
    if (name.isEmpty())
        select({});
    else if (document_->problem() && document_->problem()->robot().linkIndex(name.toStdString()) >= 0)
        select({Selection::Kind::Robot});
}

void MainWindow::onDragMoved(const Eigen::Vector3d &position, bool finished)
{
    const int key = 500000 + dragSession_;
    switch (selection_.kind)
    {
        case Selection::Kind::Obstacle:
            document_->setObstaclePosition(selection_.index, position, key);
            break;
        case Selection::Kind::ControlPoint:
            document_->setControlPoint(selection_.index, position, key);
            break;
        case Selection::Kind::Start:
        case Selection::Kind::Goal:
            if (!document_->setEndpointTool(
                    selection_.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal, position, key))
                statusBar()->showMessage(tr("The tool cannot reach that point."), 2000);
            break;
        default:
            break;
    }
    if (finished)
        ++dragSession_;
}

void MainWindow::updateTitle()
{
    setWindowTitle(QStringLiteral("%1[*] — PathLab").arg(document_->displayName()));
    setWindowModified(document_->isModified());
}

bool MainWindow::openFile(const fs::path &file)
{
    try
    {
        fitNext_ = true;
        selection_ = {};
        properties_->setSelection({});
        document_->open(file);
        addRecentFile(document_->filePath());
        setLastFolder(file);
        log_->append(core::LogLevel::Info, tr("opened %1").arg(QString::fromStdString(file.string())));
        return true;
    }
    catch (const std::exception &e)
    {
        fitNext_ = false;
        showError(tr("Open scene"), QString::fromStdString(e.what()));
        return false;
    }
}

void MainWindow::showError(const QString &title, const QString &message)
{
    log_->append(core::LogLevel::Error, message);
    if (prompts_)
        QMessageBox::warning(this, title, message);
    statusBar()->showMessage(message, 10000);
}

QString MainWindow::lastFolder() const
{
    const QString stored = QSettings().value(QStringLiteral("files/lastFolder")).toString();
    return stored.isEmpty() ? QString::fromStdString((scenesFolder() / "paper").string()) : stored;
}

void MainWindow::setLastFolder(const fs::path &file)
{
    QSettings().setValue(QStringLiteral("files/lastFolder"),
                         QString::fromStdString(fs::absolute(file).parent_path().string()));
}

void MainWindow::openDialog()
{
    if (!maybeSave())
        return;
    const QString file = QFileDialog::getOpenFileName(this, tr("Open scene"), lastFolder(),
                                                      tr("PathLab scenes (*.yaml *.yml);;All files (*)"));
    if (!file.isEmpty())
        openFile(file.toStdString());
}

void MainWindow::importDialog()
{
    const QString file = QFileDialog::getOpenFileName(this, tr("Import MoveIt scene"), lastFolder(),
                                                      tr("MoveIt scenes (*.scene);;All files (*)"));
    if (file.isEmpty())
        return;
    try
    {
        document_->importMoveIt(file.toStdString());
        setLastFolder(file.toStdString());
    }
    catch (const std::exception &e)
    {
        showError(tr("Import MoveIt scene"), QString::fromStdString(e.what()));
    }
}

bool MainWindow::saveDocument()
{
    if (document_->filePath().empty())
        return saveDocumentAs();
    try
    {
        document_->save();
        statusBar()->showMessage(tr("Saved %1").arg(QString::fromStdString(document_->filePath().string())), 4000);
        return true;
    }
    catch (const std::exception &e)
    {
        showError(tr("Save scene"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::saveDocumentAs()
{
    const QString start = document_->filePath().empty() ?
                              lastFolder() + QStringLiteral("/") + QString::fromStdString(document_->scene().name) +
                                  QStringLiteral(".yaml") :
                              QString::fromStdString(document_->filePath().string());
    QString file = QFileDialog::getSaveFileName(this, tr("Save scene as"), start, tr("PathLab scenes (*.yaml)"));
    if (file.isEmpty())
        return false;
    if (!file.endsWith(QLatin1String(".yaml")) && !file.endsWith(QLatin1String(".yml")))
        file += QStringLiteral(".yaml");
    try
    {
        document_->saveAs(file.toStdString());
        addRecentFile(document_->filePath());
        setLastFolder(file.toStdString());
        updateTitle();
        return true;
    }
    catch (const std::exception &e)
    {
        showError(tr("Save scene"), QString::fromStdString(e.what()));
        return false;
    }
}

bool MainWindow::maybeSave()
{
    if (!document_->isModified())
        return true;
    if (!prompts_)
        return true;
    const auto answer = QMessageBox::warning(
        this, tr("Unsaved changes"), tr("%1 has unsaved changes. Save them?").arg(document_->displayName()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save)
        return saveDocument();
    return answer == QMessageBox::Discard;
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (!maybeSave())
    {
        event->ignore();
        return;
    }
    planning_->controller()->cancel();
    compare_->controller()->cancel();
    planning_->controller()->wait(-1);
    compare_->controller()->wait(-1);
    document_->removeAutosave();
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    event->accept();
}

void MainWindow::exportComparison()
{
    const QString dir = QFileDialog::getExistingDirectory(this, tr("Export comparison to folder"), lastFolder());
    if (dir.isEmpty())
        return;
    try
    {
        compare_->exportTo(dir.toStdString());
        statusBar()->showMessage(tr("Exported the comparison to %1").arg(dir), 6000);
        log_->append(core::LogLevel::Info, tr("exported the comparison to %1").arg(dir));
    }
    catch (const std::exception &e)
    {
        showError(tr("Export comparison"), QString::fromStdString(e.what()));
    }
}

void MainWindow::addRecentFile(const fs::path &file)
{
    QSettings settings;
    QStringList recent = settings.value(QStringLiteral("files/recent")).toStringList();
    const QString path = QString::fromStdString(file.string());
    recent.removeAll(path);
    recent.prepend(path);
    while (recent.size() > kMaxRecent)
        recent.removeLast();
    settings.setValue(QStringLiteral("files/recent"), recent);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    recentMenu_->clear();
    const QStringList recent = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (const QString &path : recent)
        recentMenu_
            ->addAction(QFileInfo(path).fileName(), this,
                        [this, path]()
                        {
                            if (maybeSave())
                                openFile(path.toStdString());
                        })
            ->setToolTip(path);
    recentMenu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::openStartupScene(const QString &file)
{
    bool opened = false;
    if (!file.isEmpty())
        opened = openFile(file.toStdString());
    const auto first = scenesFolder() / "paper" / "bezier_case1.yaml";
    if (!opened && fs::exists(first))
        opened = openFile(first);
    if (opened)
        return true;
    try
    {
        document_->newScene();
        return true;
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "pathlab-gui: error: %s\n", e.what());  // the window is about to go
        return false;
    }
}

void MainWindow::offerRecovery()
{
    const fs::path copy = SceneDocument::autosavePath();
    if (!fs::exists(copy))
        return;
    fs::path origin;
    if (std::ifstream in(SceneDocument::autosaveOriginPath()); in)
    {
        std::string line;
        std::getline(in, line);
        origin = line;
    }
    const QString from = origin.empty() ? tr("an unsaved scene") : QString::fromStdString(origin.string());
    const bool recover =
        !prompts_ || QMessageBox::question(this, tr("Recover unsaved changes"),
                                           tr("PathLab did not close normally. Recover the autosaved "
                                              "edits of %1?")
                                               .arg(from),
                                           QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes;
    if (!recover)
    {
        document_->removeAutosave();
        return;
    }
    try
    {
        fitNext_ = true;
        document_->recover(copy, origin);
        log_->append(core::LogLevel::Info, tr("recovered the autosave copy of %1").arg(from));
    }
    catch (const std::exception &e)
    {
        showError(tr("Recover"), QString::fromStdString(e.what()));
    }
}

}  // namespace pathlab::gui
