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
#include <QtWidgets/QScrollArea>
#include <QtGui/QScreen>
#include <QtWidgets/QAbstractSpinBox>
#include <QtWidgets/QLineEdit>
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
#include "pathlab/charts/Palette.h"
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
        case 4:
            return QStringLiteral("mesh");
        case 5:
            return QStringLiteral("cone");
        default:
            return QStringLiteral("wall");
    }
}

// A dock's content in a scroll area: a panel taller or wider than a laptop's dock scrolls instead of pushing the
// window's minimum size past the screen.
QScrollArea *scrollable(QWidget *panel, QWidget *parent)
{
    auto *area = new QScrollArea(parent);
    area->setWidget(panel);
    area->setWidgetResizable(true);
    area->setFrameShape(QFrame::NoFrame);
    area->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    return area;
}

// True for the undo and redo keys, which a focused line edit would otherwise take for its own text.
bool isUndoOrRedoKey(const QKeyEvent *key)
{
    const QKeySequence pressed(key->keyCombination());
    return pressed == QKeySequence(Qt::CTRL | Qt::Key_Z) || pressed == QKeySequence(Qt::CTRL | Qt::Key_Y) ||
           pressed == QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z);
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
                else if (statusBar()->currentMessage().startsWith(tr("The scene cannot be planned")))
                    statusBar()->clearMessage();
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
    sizeToScreen();
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    qApp->installEventFilter(this);
    updateTitle();
}

MainWindow::~MainWindow()
{
    qApp->removeEventFilter(this);
}

void MainWindow::sizeToScreen()
{
    const QScreen *s = screen() != nullptr ? screen() : QGuiApplication::primaryScreen();
    if (s == nullptr)
        return;
    const QRect available = s->availableGeometry();
    // Most of the screen, leaving room for the window frame; never more than 1600 x 1000.
    const QSize size(std::min(available.width() * 92 / 100, 1600), std::min(available.height() * 90 / 100, 1000));
    resize(size);
    move(available.center() - QPoint(size.width() / 2, size.height() / 2));
    resizeDocks({compareDock_}, {std::min(380, size.height() * 3 / 10)}, Qt::Vertical);
    // The left docks wide enough for a joint's slider and typed value, the centre keeping over half the width.
    resizeDocks({treeDock_, planningDock_}, {std::min(300, size.width() * 26 / 100), std::min(340, size.width() / 4)},
                Qt::Horizontal);
}

bool MainWindow::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::ShortcutOverride && isUndoOrRedoKey(static_cast<QKeyEvent *>(event)))
    {
        // A spin box or line edit of the Properties panel would take Ctrl+Z for its own text (and its edit is
        // already in the document since Enter): the document's undo runs instead. Other fields keep theirs.
        auto *widget = qobject_cast<QWidget *>(watched);
        if (widget != nullptr && properties_->isAncestorOf(widget) &&
            (qobject_cast<QLineEdit *>(widget) != nullptr || qobject_cast<QAbstractSpinBox *>(widget) != nullptr))
        {
            event->ignore();
            return true;
        }
    }
    return QMainWindow::eventFilter(watched, event);
}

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
    tree_->setMinimumWidth(160);
    connect(tree_, &QTreeWidget::itemSelectionChanged, this, &MainWindow::onTreeSelection);
    treeDock_ = new QDockWidget(tr("Scene"), this);
    treeDock_->setObjectName(QStringLiteral("sceneDock"));
    treeDock_->setWidget(tree_);
    addDockWidget(Qt::LeftDockWidgetArea, treeDock_);

    properties_ = new PropertyPanel(document_, this);
    properties_->setObjectName(QStringLiteral("propertyPanel"));
    propertyDock_ = new QDockWidget(tr("Properties"), this);
    propertyDock_->setObjectName(QStringLiteral("propertyDock"));
    propertyDock_->setWidget(scrollable(properties_, propertyDock_));
    addDockWidget(Qt::LeftDockWidgetArea, propertyDock_);

    planning_ = new PlanningPanel(document_, this);
    planning_->setObjectName(QStringLiteral("planningPanel"));
    planning_->setMinimumWidth(240);
    planningDock_ = new QDockWidget(tr("Planning"), this);
    planningDock_->setObjectName(QStringLiteral("planningDock"));
    planningDock_->setWidget(scrollable(planning_, planningDock_));
    addDockWidget(Qt::RightDockWidgetArea, planningDock_);

    compare_ = new ComparePanel(document_, this);
    compare_->setObjectName(QStringLiteral("comparePanel"));
    compareDock_ = new QDockWidget(tr("Compare"), this);
    compareDock_->setObjectName(QStringLiteral("compareDock"));
    compareDock_->setWidget(scrollable(compare_, compareDock_));
    addDockWidget(Qt::BottomDockWidgetArea, compareDock_);

    log_ = new LogPanel(this);
    log_->setObjectName(QStringLiteral("logPanel"));
    logDock_ = new QDockWidget(tr("Log"), this);
    logDock_->setObjectName(QStringLiteral("logDock"));
    logDock_->setWidget(log_);
    addDockWidget(Qt::BottomDockWidgetArea, logDock_);
    tabifyDockWidget(compareDock_, logDock_);
    compareDock_->raise();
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
    if (showCollisionAction_ && showCollisionAction_->isChecked())
        options.robotGeometry = view::RobotGeometry::Collision;
    const std::vector<view::PathView> paths = viewPaths();
    const auto &result = document_->planResult();
    const Selection &sel = selection_;
    std::optional<Eigen::Vector3d> anchor;
    // The animation, when it is under way, shows even while an endpoint is selected (its marker stays).
    const auto animated = planning_->animatedConfiguration();
    const bool animating = animated && planning_->scrubber()->value() > 0;
    if (animating)
        options.robotAt = *animated;
    if (sel.kind == Selection::Kind::Start || sel.kind == Selection::Kind::Goal)
    {
        // Show the arm at the endpoint being edited, with whatever it hits highlighted.
        const std::vector<double> q =
            document_->endpointJoints(sel.kind == Selection::Kind::Start ? Endpoint::Start : Endpoint::Goal);
        if (q.size() == problem->robot().dof() && animating)
            anchor = problem->toolPoint(q.data());
        else if (q.size() == problem->robot().dof())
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
    else if (!animating && !problem->startStatus().valid)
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
    dropGhostsOnTheArm(scene);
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

std::vector<view::PathView> MainWindow::viewPaths() const
{
    // The comparison's best paths in the colours of its table and charts, then the last plan, labelled as a
    // plan and in a colour none of them has: one legend entry and one colour per path.
    std::vector<view::PathView> paths = compare_->bestPaths();
    const auto &result = document_->planResult();
    if (!result || result->jointPath.empty())
        return paths;
    std::string label = result->planner;
    const bool compared = std::any_of(paths.begin(), paths.end(), [&](const auto &p) { return p.label == label; });
    if (compared)
        label += " (plan)";
    auto taken = [&](const render::Rgba &c)
    {
        return std::any_of(paths.begin(), paths.end(),
                           [&](const view::PathView &p)
                           { return p.color && p.color->r == c.r && p.color->g == c.g && p.color->b == c.b; });
    };
    render::Rgba colour = view::plannerColor(result->planner);
    for (std::size_t i = 0; taken(colour) && i < charts::kPaletteSize; ++i)
        colour = render::paletteColor(i);
    paths.insert(paths.begin(), view::PathView{label, result->jointPath, colour});
    return paths;
}

void MainWindow::dropGhostsOnTheArm(render::Scene &scene)
{
    // A translucent pose exactly where the solid arm is z-fights with it (flickering stripes) and tints it (a
    // purple goal overlay reads as the collision red): the solid arm alone says where it is.
    std::vector<const render::Primitive *> solid;
    for (const auto &p : scene.primitives)
        if (!p.ghost)
            solid.push_back(&p);
    std::erase_if(scene.primitives,
                  [&](const render::Primitive &ghost)
                  {
                      return ghost.ghost && std::any_of(solid.begin(), solid.end(),
                                                        [&](const render::Primitive *p) {
                                                            return p->name == ghost.name && p->shape == ghost.shape &&
                                                                   p->pose.isApprox(ghost.pose, 1e-9);
                                                        });
                  });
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
    // The selection goes either way (the tree, Properties and the actions agree): the old scene's items are
    // about to go, and after a failure what was selected may be half-edited.
    select({});
    try
    {
        fitNext_ = true;
        document_->open(file);
        addRecentFile(document_->filePath());
        setLastFolder(file);
        const QString opened = QString::fromStdString(document_->filePath().string());
        log_->append(core::LogLevel::Info, tr("opened %1").arg(opened));
        // Replaces an earlier error; a bundled scene says it is kept as it is.
        statusBar()->showMessage(
            isBundledScene(document_->filePath()) ?
                tr("Opened %1: a bundled scene, so Save As keeps your changes in a copy").arg(opened) :
                tr("Opened %1").arg(opened),
            6000);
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
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);  // Enter changes nothing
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
    const QString home = QDir::homePath();
    for (const QString &path : recent)
    {
        // The file name and its folder (~ for home): two bezier_case1.yaml in different folders differ.
        QString folder = QFileInfo(path).absolutePath();
        if (folder.startsWith(home))
            folder = QStringLiteral("~") + folder.mid(home.size());
        recentMenu_
            ->addAction(QStringLiteral("%1  —  %2").arg(QFileInfo(path).fileName(), folder), this,
                        [this, path]()
                        {
                            if (maybeSave())
                                openFile(path.toStdString());
                        })
            ->setToolTip(path);
    }
    recentMenu_->setEnabled(!recent.isEmpty());
}

bool MainWindow::openStartupScene(const QString &file)
{
    // A file named on the command line that does not open gives an empty untitled scene, never a bundled one
    // that could be edited in place; without a file the paper's first case opens (bundled: saved only as a copy).
    const auto first = scenesFolder() / "paper" / "bezier_case1.yaml";
    if (!file.isEmpty() ? openFile(file.toStdString()) : fs::exists(first) && openFile(first))
        return true;
    try
    {
        fitNext_ = true;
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
