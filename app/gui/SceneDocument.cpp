#include "SceneDocument.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <variant>
#include <fstream>
#include <sstream>

#include <QtCore/QCoreApplication>
#include <QtCore/QDir>
#include <QtCore/QFileInfo>
#include <QtCore/QStandardPaths>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Mesh.h"
#include "pathlab/core/SceneGeometry.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::gui
{

namespace fs = std::filesystem;

namespace
{

// One edit: the whole scene before and after. Scenes are a few kilobytes, so snapshots are simpler and safer
// than per-field inverse operations, and undo restores exactly what was there.
class SceneCommand : public QUndoCommand
{
public:
    SceneCommand(SceneDocument *document, core::Scene before, core::Scene after, const QString &text, int mergeKey)
      : QUndoCommand(text)
      , document_(document)
      , before_(std::move(before))
      , after_(std::move(after))
      , mergeKey_(mergeKey)
    {
    }
    void undo() override
    {
        document_->setSceneFromCommand(before_);
    }
    void redo() override
    {
        document_->setSceneFromCommand(after_, mergeKey_);
    }
    int id() const override
    {
        return mergeKey_ != 0 ? 1 : -1;
    }
    bool mergeWith(const QUndoCommand *other) override
    {
        const auto *next = dynamic_cast<const SceneCommand *>(other);
        if (next == nullptr || next->mergeKey_ != mergeKey_)
            return false;
        after_ = next->after_;  // the stack already applied `next` through its redo()
        return true;
    }

private:
    SceneDocument *document_;
    core::Scene before_;
    core::Scene after_;
    int mergeKey_;
};

std::optional<Eigen::Vector3d> targetPoint(const core::PlanningProblem &problem, const std::vector<double> &q)
{
    if (q.empty())
        return std::nullopt;
    return problem.toolPoint(q.data());
}

}  // namespace

fs::path scenesFolder()
{
    const fs::path exe = QCoreApplication::instance() != nullptr ?
                             fs::path(QCoreApplication::applicationDirPath().toStdString()) :
                             fs::path();
    const fs::path installed = exe / ".." / "share" / "pathlab" / "scenes";
    if (!exe.empty() && fs::exists(installed / "paper"))
        return fs::weakly_canonical(installed);
#ifdef PATHLAB_SOURCE_DIR
    return fs::path(PATHLAB_SOURCE_DIR) / "scenes";
#else
    return installed;
#endif
}

SceneDocument::SceneDocument(QObject *parent) : QObject(parent)
{
    connect(&undo_, &QUndoStack::cleanChanged, this, &SceneDocument::fileStateChanged);
    rebuildTimer_.setSingleShot(true);
    rebuildTimer_.setInterval(150);
    connect(&rebuildTimer_, &QTimer::timeout, this, &SceneDocument::rebuildDeferred);
}

namespace
{

// True when @p a and @p b differ at most in start and goal: the same robot, obstacles and settings, so the same
// collision checker.
bool sameButEndpoints(const core::Scene &a, const core::Scene &b)
{
    core::Scene x = a;
    x.start = b.start;
    x.goal = b.goal;
    return x == b;
}

}  // namespace

std::shared_ptr<const core::PlanningProblem> SceneDocument::currentProblem()
{
    if (rebuildPending_)
        rebuildDeferred();
    return problem_;
}

void SceneDocument::rebuildDeferred()
{
    rebuildTimer_.stop();
    if (!rebuildPending_)
        return;
    rebuildPending_ = false;
    rebuildProblem();
    emit problemChanged();
}

SceneDocument::~SceneDocument()
{
    // The commands point back at this document; clear them before members go away.
    undo_.clear();
}

QString SceneDocument::displayName() const
{
    if (!path_.empty())
        return QString::fromStdString(path_.filename().string());
    return scene_.name.empty() ? QStringLiteral("untitled") : QString::fromStdString(scene_.name);
}

void SceneDocument::setSceneFromCommand(const core::Scene &scene, int mergeKey)
{
    scene_ = scene;
    ++revision_;
    if (planResult_)
    {
        planResult_.reset();
        emit planResultChanged();
    }
    if (mergeKey != 0 && problem_ && problemCurrent_ && sameButEndpoints(problem_->scene(), scene_))
    {
        // A drag of the start or goal: collision answers need no rebuild; do it when the drag pauses.
        rebuildPending_ = true;
        problemCurrent_ = false;
        rebuildTimer_.start();
    }
    else if (mergeKey != 0 && rebuildPending_ && sameButEndpoints(problem_->scene(), scene_))
    {
        rebuildTimer_.start();
    }
    else
    {
        rebuildPending_ = false;
        rebuildTimer_.stop();
        rebuildProblem();
    }
    emit sceneChanged();
}

void SceneDocument::rebuildProblem()
{
    try
    {
        problem_ = std::make_shared<const core::PlanningProblem>(core::PlanningProblem::fromScene(scene_));
        problemError_.clear();
        problemCurrent_ = true;
    }
    catch (const std::exception &e)
    {
        problemError_ = QString::fromStdString(e.what());
        problemCurrent_ = false;
    }
}

void SceneDocument::replaceDocument(const core::Scene &scene, fs::path path)
{
    undo_.clear();
    path_ = std::move(path);
    emit documentReplaced();
    planResult_.reset();
    emit planResultChanged();
    setSceneFromCommand(scene);
    undo_.setClean();
    emit fileStateChanged();
}

void SceneDocument::newScene()
{
    core::Scene scene;
    scene.name = "untitled";
    scene.units = {core::LengthUnit::Millimetre, core::AngleUnit::Degree};
    core::UrdfRobot robot;
    robot.urdfPath = scenesFolder() / "robots" / "labvolt5250" / "labvolt5250.urdf";
    scene.baseDir = fs::current_path();
    // Relative to baseDir, so a save rewrites it relative to the scene file's folder (core::saveScene).
    const fs::path relative = robot.urdfPath.lexically_relative(scene.baseDir);
    robot.urdf = relative.empty() ? robot.urdfPath.string() : relative.generic_string();
    robot.toolLink = "tcp";
    scene.robot.model = robot;
    // The paper's first case's start and goal tool points, gripper down: a reachable pair to start from.
    core::ToolTarget start{Eigen::Vector3d(0.2625, 0.080, 0.130), -M_PI / 2, std::nullopt};
    core::ToolTarget goal{Eigen::Vector3d(0.3625, 0.280, 0.280), -M_PI / 2, std::nullopt};
    scene.start = core::SceneTarget{start, {}};
    scene.goal = core::SceneTarget{goal, {}};
    replaceDocument(std::move(scene), {});
    if (!problemCurrent_)
        throw core::Error("new scene: " + problemError_.toStdString());
}

void SceneDocument::open(const fs::path &file)
{
    core::Scene scene = core::loadScene(file);
    // Build the problem before replacing anything, so a scene that cannot be planned is still refused as a
    // whole with the core's message (file:line: field: what).
    core::PlanningProblem::fromScene(scene);
    replaceDocument(std::move(scene), fs::absolute(file).lexically_normal());
}

bool isBundledScene(const fs::path &file)
{
    std::error_code ec;
    const fs::path bundled = fs::weakly_canonical(scenesFolder(), ec);
    const fs::path target = fs::weakly_canonical(fs::absolute(file), ec);
    const fs::path rel = target.lexically_relative(bundled);
    return !rel.empty() && *rel.begin() != "..";
}

namespace
{

// Saves @p scene to @p file keeping what the user wrote there: the old text's comments, key order and untouched
// parts, and numbers as typed (computed values within 0.1 um or 1e-9 rad of a short decimal are written short).
void saveKeepingText(const core::Scene &scene, const fs::path &file)
{
    if (isBundledScene(file))
        throw core::Error(file.string() +
                          ": a scene bundled with PathLab is a reference and is never overwritten; use Save As to "
                          "keep your changes in a copy");
    core::SceneWriteOptions options;
    options.lengthTolerance = 1e-7;
    options.angleTolerance = 1e-9;
    if (std::ifstream in(file, std::ios::binary); in)
    {
        std::stringstream text;
        text << in.rdbuf();
        options.previousText = text.str();
    }
    core::saveScene(scene, file, options);
}

}  // namespace

void SceneDocument::save()
{
    if (path_.empty())
        throw core::Error("save: the scene has no file yet (use Save As)");
    saveKeepingText(scene_, path_);
    syncWithSavedFile();
    undo_.setClean();
    removeAutosave();
    emit fileStateChanged();
}

void SceneDocument::saveAs(const fs::path &file)
{
    const fs::path target = fs::absolute(file).lexically_normal();
    saveKeepingText(scene_, target);
    path_ = target;
    syncWithSavedFile();
    undo_.setClean();
    removeAutosave();
    emit fileStateChanged();
}

void SceneDocument::syncWithSavedFile()
{
    // The document takes the file's content as read back, so it equals what is on disk: saveScene rewrites a
    // relative URDF path for the file's folder, and a computed length (a midpoint, a drag) written in mm can
    // read back one ulp away. The undo history stays.
    scene_ = core::loadScene(path_);
}

void SceneDocument::importMoveIt(const fs::path &file)
{
    const core::Scene imported = core::importMoveItScene(file);
    core::Scene next = scene_;
    next.obstacles = imported.obstacles;
    applyScene(next, tr("Import %1").arg(QString::fromStdString(file.filename().string())));
}

void SceneDocument::recover(const fs::path &autosaveFile, const fs::path &originalFile)
{
    std::ifstream in(autosaveFile);
    if (!in)
        throw core::Error(autosaveFile.string() + ": cannot read the autosave copy");
    std::stringstream text;
    text << in.rdbuf();
    const fs::path base = originalFile.empty() ? autosaveFile.parent_path() : originalFile.parent_path();
    core::Scene scene = core::parseScene(text.str(), autosaveFile.string(), base);
    // The recovered content is one undoable edit on top of the saved file (when it still loads), so it shows as
    // modified until saved and Undo shows what the file holds.
    core::Scene saved = scene;
    if (!originalFile.empty())
    {
        try
        {
            saved = core::loadScene(originalFile);
        }
        catch (const std::exception &)
        {
        }
    }
    replaceDocument(saved, originalFile);
    applyScene(scene, tr("Recover autosave"));
    if (scene == saved)
        undo_.resetClean();  // nothing to undo to: still unsaved, since the copy was made from unsaved edits
    emit fileStateChanged();
}

void SceneDocument::applyScene(const core::Scene &scene, const QString &text, int mergeKey)
{
    if (scene == scene_)
        return;
    undo_.push(new SceneCommand(this, scene_, scene, text, mergeKey));
}

std::string SceneDocument::uniqueObstacleName(const std::string &stem) const
{
    for (int n = 1;; ++n)
    {
        std::string name = stem + std::to_string(n);
        if (std::none_of(scene_.obstacles.begin(), scene_.obstacles.end(),
                         [&](const core::SceneObstacle &o) { return o.name == name; }))
            return name;
    }
}

int SceneDocument::addObstacle(ShapeKind kind)
{
    core::Scene next = scene_;
    core::SceneObstacle o;
    // Sized like the paper's 40 mm cubes for arms; a tenth of the bounds for point robots.
    double size = 0.04;
    Eigen::Vector3d where(0.3, 0.15, 0.15);
    if (scene_.bounds && scene_.pointRobot())
    {
        size = 0.1 * (scene_.bounds->max - scene_.bounds->min).head<2>().minCoeff();
        where = 0.5 * (scene_.bounds->min + scene_.bounds->max);
    }
    else if (problem_)
    {
        // Between start and goal, where it matters to the planners.
        const auto a = targetPoint(*problem_, problem_->start());
        const auto b = targetPoint(*problem_, problem_->goal());
        if (a && b)
            where = 0.5 * (*a + *b);
    }
    if (scene_.planar())
        where.z() = 0.0;
    where = freePlace(where, size);
    const char *stem = "box";
    switch (kind)
    {
        case ShapeKind::Box:
            o.geometry = core::BoxShape{Eigen::Vector3d::Constant(size)};
            break;
        case ShapeKind::Sphere:
            o.geometry = core::SphereShape{0.5 * size};
            stem = "sphere";
            break;
        case ShapeKind::Cylinder:
            o.geometry = core::CylinderShape{0.5 * size, size};
            stem = "cylinder";
            break;
    }
    o.name = uniqueObstacleName(stem);
    o.position = where;
    next.obstacles.push_back(o);
    applyScene(next, tr("Add %1").arg(QString::fromStdString(o.name)));
    return static_cast<int>(scene_.obstacles.size()) - 1;
}

namespace
{

// Half the side of an axis-aligned cube around the obstacle's position that holds it (m). A mesh that cannot be
// read counts as a point here: the scene's own check reports it.
double halfExtent(const core::Scene &scene, const core::SceneObstacle &o)
{
    const bool turned = !o.rpy.isZero();
    return std::visit(
        [&](const auto &g) -> double
        {
            using G = std::decay_t<decltype(g)>;
            if constexpr (std::is_same_v<G, core::BoxShape>)
                return turned ? 0.5 * g.size.norm() : 0.5 * g.size.maxCoeff();
            else if constexpr (std::is_same_v<G, core::SphereShape>)
                return g.radius;
            else if constexpr (std::is_same_v<G, core::CylinderShape> || std::is_same_v<G, core::ConeShape>)
                return turned ? std::hypot(g.radius, 0.5 * g.length) : std::max(g.radius, 0.5 * g.length);
            else if constexpr (std::is_same_v<G, core::MeshShape>)
            {
                try
                {
                    const core::Shape shape = core::meshShape(scene, o, g);
                    if (!shape.mesh || shape.mesh->bounds.isEmpty())
                        return 0.0;
                    const Eigen::AlignedBox3d &b = shape.mesh->bounds;
                    return std::max(b.min().cwiseAbs().maxCoeff(), b.max().cwiseAbs().maxCoeff()) *
                           (turned ? std::sqrt(3.0) : 1.0);
                }
                catch (const std::exception &)
                {
                    return 0.0;
                }
            }
            else
                return std::max(g.from.norm(), g.to.norm()) + g.thickness + g.height;
        },
        o.geometry);
}

}  // namespace

Eigen::Vector3d SceneDocument::freePlace(const Eigen::Vector3d &wanted, double size) const
{
    // On a grid of whole millimetres (what a user would type), stepping outwards from the wanted place in the
    // horizontal plane until a cube of @p size there touches no obstacle.
    const double step = std::max(0.001, std::ceil(size * 1000.0) / 1000.0);
    const Eigen::Vector3d centre = (wanted * 1000.0).array().round().matrix() / 1000.0;
    auto isFree = [&](const Eigen::Vector3d &p)
    {
        return std::all_of(
            scene_.obstacles.begin(), scene_.obstacles.end(),
            [&](const core::SceneObstacle &o)
            { return (p - o.position).cwiseAbs().maxCoeff() >= 0.5 * size + halfExtent(scene_, o) - 1e-9; });
    };
    for (int ring = 0; ring < 20; ++ring)
        for (int dy = -ring; dy <= ring; ++dy)
            for (int dx = -ring; dx <= ring; ++dx)
            {
                if (std::max(std::abs(dx), std::abs(dy)) != ring)
                    continue;
                const Eigen::Vector3d p = centre + step * Eigen::Vector3d(dx, dy, 0.0);
                if (isFree(p))
                    return p;
            }
    return centre;
}

int SceneDocument::duplicateObstacle(int index)
{
    if (index < 0 || index >= static_cast<int>(scene_.obstacles.size()))
        return -1;
    core::Scene next = scene_;
    core::SceneObstacle copy = scene_.obstacles[static_cast<std::size_t>(index)];
    std::string stem = copy.name;
    while (!stem.empty() && std::isdigit(static_cast<unsigned char>(stem.back())) != 0)
        stem.pop_back();
    copy.name = uniqueObstacleName(stem.empty() ? "obstacle" : stem);
    copy.mark = {};
    // Offset so the copy does not hide inside the original.
    copy.position.x() +=
        0.02 * (scene_.pointRobot() && scene_.bounds ? (scene_.bounds->max - scene_.bounds->min).x() / 0.2 : 1.0);
    next.obstacles.push_back(copy);
    applyScene(next, tr("Duplicate %1").arg(QString::fromStdString(scene_.obstacles[index].name)));
    return static_cast<int>(scene_.obstacles.size()) - 1;
}

void SceneDocument::removeObstacle(int index)
{
    if (index < 0 || index >= static_cast<int>(scene_.obstacles.size()))
        return;
    core::Scene next = scene_;
    const QString name = QString::fromStdString(next.obstacles[static_cast<std::size_t>(index)].name);
    next.obstacles.erase(next.obstacles.begin() + index);
    applyScene(next, tr("Delete %1").arg(name));
}

void SceneDocument::setObstacle(int index, const core::SceneObstacle &obstacle, int mergeKey)
{
    if (index < 0 || index >= static_cast<int>(scene_.obstacles.size()))
        return;
    core::Scene next = scene_;
    next.obstacles[static_cast<std::size_t>(index)] = obstacle;
    applyScene(next, tr("Edit %1").arg(QString::fromStdString(obstacle.name)), mergeKey);
}

void SceneDocument::setObstaclePosition(int index, const Eigen::Vector3d &position, int mergeKey)
{
    if (index < 0 || index >= static_cast<int>(scene_.obstacles.size()))
        return;
    core::SceneObstacle o = scene_.obstacles[static_cast<std::size_t>(index)];
    o.position = position;
    if (scene_.planar())
        o.position.z() = 0.0;
    core::Scene next = scene_;
    next.obstacles[static_cast<std::size_t>(index)] = o;
    applyScene(next, tr("Move %1").arg(QString::fromStdString(o.name)), mergeKey);
}

void SceneDocument::setEndpointJoints(Endpoint endpoint, const std::vector<double> &joints, int mergeKey)
{
    core::Scene next = scene_;
    std::optional<core::SceneTarget> &target = endpoint == Endpoint::Start ? next.start : next.goal;
    core::SceneTarget value;
    if (scene_.pointRobot())
    {
        Eigen::Vector3d p = Eigen::Vector3d::Zero();
        for (std::size_t i = 0; i < joints.size() && i < 3; ++i)
            p[static_cast<Eigen::Index>(i)] = joints[i];
        value.value = core::PointTarget{p};
    }
    else
        value.value = core::JointTarget{joints};
    if (target)
        value.mark = target->mark;
    target = value;
    applyScene(next, endpoint == Endpoint::Start ? tr("Set start") : tr("Set goal"), mergeKey);
}

bool SceneDocument::setEndpointTool(Endpoint endpoint, const Eigen::Vector3d &toolPoint, int mergeKey)
{
    if (!problem_)
        return false;
    if (problem_->pointRobot())
    {
        std::vector<double> p(problem_->robot().dof());
        for (std::size_t i = 0; i < p.size() && i < 3; ++i)
            p[i] = toolPoint[static_cast<Eigen::Index>(i)];
        setEndpointJoints(endpoint, p, mergeKey);
        return true;
    }
    const auto &si = problem_->spaceInformation();
    ompl::base::State *seed = si->allocState();
    ompl::base::State *result = si->allocState();
    const std::vector<double> current = endpointJoints(endpoint);
    if (current.size() == problem_->jointLayout().size())
        problem_->jointLayout().write(current.data(), seed);
    const bool ok = problem_->toolKinematics()->inverse(toolPoint, current.empty() ? nullptr : seed, result);
    std::vector<double> q;
    if (ok)
        q = problem_->jointLayout().values(result);
    si->freeState(seed);
    si->freeState(result);
    if (!ok)
        return false;
    setEndpointJoints(endpoint, q, mergeKey);
    return true;
}

void SceneDocument::setControlPoint(int index, const Eigen::Vector3d &point, int mergeKey)
{
    if (!scene_.bezier || index < 0 || index >= static_cast<int>(scene_.bezier->controlPoints.size()))
        return;
    core::Scene next = scene_;
    next.bezier->controlPoints[static_cast<std::size_t>(index)] = point;
    applyScene(next, tr("Move control point P%1").arg(index), mergeKey);
}

int SceneDocument::addControlPoint()
{
    core::Scene next = scene_;
    if (!next.bezier)
    {
        next.bezier = core::BezierSpec{};
        if (problem_ && !problem_->start().empty() && !problem_->goal().empty())
        {
            next.bezier->controlPoints.push_back(problem_->toolPoint(problem_->start().data()));
            next.bezier->controlPoints.push_back(problem_->toolPoint(problem_->goal().data()));
        }
    }
    auto &points = next.bezier->controlPoints;
    if (points.size() >= 2)
    {
        // Halfway along the last segment: the new point does not change where the curve starts or ends.
        const Eigen::Vector3d mid = 0.5 * (points[points.size() - 2] + points.back());
        points.insert(points.end() - 1, mid);
    }
    else
        points.emplace_back(0.3, 0.15, 0.15);
    applyScene(next, tr("Add control point"));
    return static_cast<int>(scene_.bezier->controlPoints.size()) - 2;
}

void SceneDocument::removeControlPoint(int index)
{
    if (!scene_.bezier || index < 0 || index >= static_cast<int>(scene_.bezier->controlPoints.size()))
        return;
    core::Scene next = scene_;
    next.bezier->controlPoints.erase(next.bezier->controlPoints.begin() + index);
    if (next.bezier->controlPoints.empty())
        next.bezier.reset();
    applyScene(next, tr("Delete control point P%1").arg(index));
}

void SceneDocument::setSceneName(const std::string &name)
{
    core::Scene next = scene_;
    next.name = name;
    applyScene(next, tr("Rename scene"));
}

std::vector<double> SceneDocument::endpointJoints(Endpoint endpoint) const
{
    if (!problem_)
        return {};
    // The scene's own joint values when given, so an unbuildable edit still shows where the sliders are.
    const std::optional<core::SceneTarget> &target = endpoint == Endpoint::Start ? scene_.start : scene_.goal;
    if (target)
    {
        if (const auto *j = std::get_if<core::JointTarget>(&target->value);
            j != nullptr && j->joints.size() == problem_->robot().dof())
            return j->joints;
        if (const auto *p = std::get_if<core::PointTarget>(&target->value); p != nullptr)
        {
            std::vector<double> q(problem_->robot().dof());
            for (std::size_t i = 0; i < q.size() && i < 3; ++i)
                q[i] = p->position[static_cast<Eigen::Index>(i)];
            return q;
        }
    }
    return endpoint == Endpoint::Start ? problem_->start() : problem_->goal();
}

core::CollisionReport SceneDocument::checkConfiguration(const std::vector<double> &q) const
{
    if (!problem_ || q.size() != problem_->robot().dof())
        return {};
    core::CollisionQuery query;
    query.allContacts = true;
    return problem_->collision().check(q.data(), query);
}

void SceneDocument::setPlanResult(std::optional<core::PlanResult> result)
{
    planResult_ = std::move(result);
    emit planResultChanged();
}

fs::path SceneDocument::autosavePath()
{
    QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    if (dir.isEmpty())
        dir = QDir::tempPath() + QStringLiteral("/pathlab");
    return fs::path(dir.toStdString()) / "autosave.yaml";
}

fs::path SceneDocument::autosaveOriginPath()
{
    return autosavePath().parent_path() / "autosave.origin";
}

void SceneDocument::writeAutosave() const
{
    if (!isModified())
    {
        removeAutosave();
        return;
    }
    const fs::path file = autosavePath();
    std::error_code ec;
    fs::create_directories(file.parent_path(), ec);
    core::Scene copy = scene_;
    // Keep the URDF findable from the autosave folder: an absolute path.
    if (auto *robot = std::get_if<core::UrdfRobot>(&copy.robot.model); robot != nullptr && !robot->urdfPath.empty())
        robot->urdf = robot->urdfPath.string();
    core::saveScene(copy, file);
    core::writeFileAtomically(autosaveOriginPath(), path_.string());
}

void SceneDocument::removeAutosave() const
{
    std::error_code ec;
    fs::remove(autosavePath(), ec);
    fs::remove(autosaveOriginPath(), ec);
}

}  // namespace pathlab::gui
