#include "pathlab/view/SceneView.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/charts/Palette.h"

namespace pathlab::view
{

namespace
{

/// The render copy of one part of a core mesh, made once per part and shared by every frame that draws it (the GPU
/// copy is keyed by it). Holds the core mesh, so a key is never reused while cached.
std::shared_ptr<const render::TriangleMesh> renderMeshOf(const std::shared_ptr<const core::TriangleMesh> &mesh,
                                                         std::size_t part)
{
    using Key = std::pair<const core::TriangleMesh *, std::size_t>;
    static std::mutex mutex;
    static std::map<Key, std::pair<std::shared_ptr<const core::TriangleMesh>, std::shared_ptr<render::TriangleMesh>>>
        cache;
    const std::lock_guard<std::mutex> lock(mutex);
    auto [at, added] = cache.try_emplace(Key{mesh.get(), part});
    if (added)
    {
        const core::MeshPart &p = mesh->parts[part];
        auto out = std::make_shared<render::TriangleMesh>();
        out->vertices.reserve(6 * p.positions.size());
        for (std::size_t v = 0; v < p.positions.size(); ++v)
        {
            out->vertices.insert(out->vertices.end(), p.positions[v].data(), p.positions[v].data() + 3);
            out->vertices.insert(out->vertices.end(), p.normals[v].data(), p.normals[v].data() + 3);
            out->bounds.extend(p.positions[v].cast<double>());
        }
        out->indices = p.indices;
        at->second = {mesh, std::move(out)};
    }
    return at->second.second;
}

/// A shape as render primitives: one for a primitive, one per part (each in its own colour) for a mesh.
/// @p partColor gives a mesh part's colour (the file's material, else the element's).
template <typename PartColor>
void appendShape(std::vector<render::Primitive> &out, const core::Shape &shape, const Eigen::Isometry3d &pose,
                 render::Rgba color, PartColor partColor)
{
    switch (shape.type)
    {
        case core::ShapeType::Box:
            out.push_back(render::makeBox(shape.size, pose, color));
            return;
        case core::ShapeType::Sphere:
            out.push_back(render::makeSphere(shape.radius, pose, color));
            return;
        case core::ShapeType::Mesh:
            for (std::size_t i = 0; shape.mesh && i < shape.mesh->parts.size(); ++i)
                out.push_back(render::makeMesh(renderMeshOf(shape.mesh, i), pose, partColor(shape.mesh->parts[i])));
            return;
        case core::ShapeType::Cylinder:
        case core::ShapeType::Cone:
            break;
    }
    out.push_back(render::makeCylinder(shape.radius, shape.length, pose, color));
}

render::Rgba fromCore(const Eigen::Vector4f &c)
{
    return {c[0], c[1], c[2], c[3]};
}

// The robot at configuration q: one primitive per element (per part of a mesh) of the geometry @p shown.
void addRobot(render::Scene &scene, const core::PlanningProblem &problem, const std::vector<double> &q, bool ghost,
              render::Rgba ghostColor, const std::vector<std::string> &highlight, RobotGeometry shown)
{
    const core::RobotModel &robot = problem.robot();
    std::vector<Eigen::Isometry3d> poses(robot.links().size());
    robot.linkPoses(q.data(), poses.data());
    for (std::size_t l = 0; l < robot.links().size(); ++l)
    {
        const core::Link &link = robot.links()[l];
        const bool lit = std::find(highlight.begin(), highlight.end(), link.name) != highlight.end();
        const bool visual = shown == RobotGeometry::Visual && !link.visual.empty();
        for (const core::LinkGeometry &g : visual ? link.visual : link.collision)
        {
            core::Shape shape = g.shape;
            if (problem.pointRobot() && shape.type == core::ShapeType::Sphere)
                shape.radius = std::max(shape.radius, 0.008);  // a true point would be invisible
            const std::size_t first = scene.primitives.size();
            appendShape(scene.primitives, shape, poses[l] * g.origin, ghost ? ghostColor : fromCore(g.rgba),
                        [&](const core::MeshPart &part) { return ghost ? ghostColor : fromCore(g.colorOf(part)); });
            for (std::size_t i = first; i < scene.primitives.size(); ++i)
            {
                render::Primitive &p = scene.primitives[i];
                p.ghost = ghost;
                p.highlighted = lit;
                p.name = link.name;
            }
        }
    }
}

// The scene's obstacles, one primitive each (one per part for a mesh). Planar scenes draw walls as floor slabs.
void addObstacles(render::Scene &scene, const core::Scene &coreScene, const ViewOptions &options, bool planar)
{
    // Slate: obstacles must not read as the collision red (their colliding ones turn yellow in the app).
    const render::Rgba obstacleColor = render::rgb(0x78869b);
    for (const core::SceneObstacle &o : coreScene.obstacles)
    {
        const bool lit = std::find(options.highlightObstacles.begin(), options.highlightObstacles.end(), o.name) !=
                         options.highlightObstacles.end();
        render::Rgba color = o.color ? render::Rgba{float((*o.color)[0]), float((*o.color)[1]), float((*o.color)[2]),
                                                    float((*o.color)[3])} :
                                       obstacleColor;
        const Eigen::Isometry3d pose = core::obstaclePose(o);
        render::Primitive p;
        if (const auto *box = std::get_if<core::BoxShape>(&o.geometry))
            p = render::makeBox(box->size, pose, color);
        else if (const auto *sphere = std::get_if<core::SphereShape>(&o.geometry))
            p = render::makeSphere(sphere->radius, pose, color);
        else if (const auto *cylinder = std::get_if<core::CylinderShape>(&o.geometry))
            p = render::makeCylinder(cylinder->radius, cylinder->length, pose, color);
        else if (const auto *cone = std::get_if<core::ConeShape>(&o.geometry))
            p = render::makeCylinder(cone->radius, cone->length, pose, color);
        else if (const auto *mesh = std::get_if<core::MeshShape>(&o.geometry))
        {
            // One primitive per part, all in the obstacle's colour.
            std::vector<render::Primitive> parts;
            appendShape(parts, core::meshShape(coreScene, o, *mesh), pose, color,
                        [&](const core::MeshPart &) { return color; });
            for (render::Primitive &part : parts)
            {
                part.highlighted = lit;
                part.name = o.name;
                scene.primitives.push_back(std::move(part));
            }
            continue;
        }
        else
        {
            const auto &wall = std::get<core::WallShape>(o.geometry);
            // Planar walls become slabs a little above the floor, so paths on the floor stay visible.
            const double slab = planar ? 0.01 : 0.0;
            core::WallBox box = core::wallBox(wall, planar ? slab : 2.0);
            Eigen::Isometry3d wallPose = pose * box.pose;
            if (planar)
                wallPose.translation().z() = 0.0;
            p = render::makeBox(box.size, wallPose, color);
        }
        p.highlighted = lit;
        p.name = o.name;
        scene.primitives.push_back(p);
    }
}

}  // namespace

render::Rgba plannerColor(const std::string &label)
{
    const charts::Rgba c = charts::plannerColor(label);  // the plots' palette: one colour per planner everywhere
    return {c.r, c.g, c.b, c.a};
}

std::vector<Eigen::Vector3d> toolTrace(const core::PlanningProblem &problem,
                                       const std::vector<std::vector<double>> &wrappedPath)
{
    // Continuous joints the short way round, as planned (a path read from a file may hold them wrapped).
    const std::vector<std::vector<double>> jointPath =
        core::unwrapJointPath(wrappedPath, core::continuousJoints(problem.robot()));
    std::vector<Eigen::Vector3d> out;
    if (jointPath.empty())
        return out;
    const double step = problem.motionStep();
    out.push_back(problem.toolPoint(jointPath.front().data()));
    std::vector<double> q(jointPath.front().size());
    for (std::size_t s = 0; s + 1 < jointPath.size(); ++s)
    {
        double d = 0.0;
        for (std::size_t j = 0; j < q.size(); ++j)
            d += std::pow(jointPath[s + 1][j] - jointPath[s][j], 2);
        const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(d) / step)));
        for (int k = 1; k <= n; ++k)
        {
            const double t = static_cast<double>(k) / n;
            for (std::size_t j = 0; j < q.size(); ++j)
                q[j] = jointPath[s][j] + t * (jointPath[s + 1][j] - jointPath[s][j]);
            out.push_back(problem.toolPoint(q.data()));
        }
    }
    return out;
}

render::Scene makeRenderScene(const core::PlanningProblem &problem, const std::vector<PathView> &paths,
                              const ViewOptions &options)
{
    const core::Scene &coreScene = problem.scene();
    render::Scene scene;
    const bool planar = problem.pointRobot() && problem.workspaceDimension() == 2;

    addObstacles(scene, coreScene, options, planar);

    // Robot, start and goal.
    if (problem.pointRobot())
    {
        auto marker = [&](const std::vector<double> &q, render::Rgba color, const std::string &label)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = problem.toolPoint(q.data());
            const double r =
                std::max(0.006, 0.012 * (coreScene.bounds ?
                                             (coreScene.bounds->max - coreScene.bounds->min).head<2>().maxCoeff() :
                                             1.0));
            render::Primitive p = render::makeSphere(r, pose, color);
            p.name = label;
            scene.primitives.push_back(p);
            scene.legend.entries.push_back({label, color, render::LegendSwatch::Point});
        };
        marker(problem.start(), render::rgb(0x2e7d32), "start");
        marker(problem.goal(), render::rgb(0x6a1b9a), "goal");
    }
    else
    {
        const std::vector<double> &shown = options.robotAt ? *options.robotAt : problem.start();
        if (options.robotAtStart || options.robotAt)
            addRobot(scene, problem, shown, false, {}, options.highlightLinks, options.robotGeometry);
        if (options.ghosts)
        {
            addRobot(scene, problem, problem.start(), true, render::rgb(0x43a047, 0.30F), {}, options.robotGeometry);
            addRobot(scene, problem, problem.goal(), true, render::rgb(0x8e24aa, 0.30F), {}, options.robotGeometry);
            scene.legend.entries.push_back({"start", render::rgb(0x43a047), render::LegendSwatch::Square});
            scene.legend.entries.push_back({"goal", render::rgb(0x8e24aa), render::LegendSwatch::Square});
        }
    }

    // Paths.
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        render::Polyline line;
        line.points = toolTrace(problem, paths[i].jointPath);
        line.color = paths[i].color ? *paths[i].color : plannerColor(paths[i].label);
        line.label = paths[i].label;
        line.widthPx = 2.5F;
        scene.polylines.push_back(std::move(line));
    }
    if (options.controlPolygon && coreScene.bezier && !coreScene.bezier->controlPoints.empty())
        scene.polylines.push_back(render::makeControlPolygon(coreScene.bezier->controlPoints, render::rgb(0x455a64),
                                                             "Bezier control polygon"));
    if (!options.nodes.empty())
    {
        render::PointSet nodes;
        nodes.points = options.nodes;
        nodes.color = render::rgb(0x90a4ae);
        nodes.sizePx = 3.0F;
        nodes.label = "expanded nodes";
        scene.pointSets.push_back(nodes);
    }

    if (!options.graphVertices.empty())
    {
        // Edges are drawn as straight lines between the vertices' tool points: enough to see where a
        // planner searched, though a joint-space edge's true tool trace is curved.
        render::LineSet graph;
        for (const auto &q : options.graphVertices)
            graph.vertices.push_back(problem.toolPoint(q.data()));
        for (const auto &[a, b] : options.graphEdges)
            graph.edges.push_back({a, b});
        graph.color = render::rgb(0x78909c, 0.55F);
        graph.widthPx = 1.0F;
        graph.label = options.graphLabel;
        if (graph.edges.empty())
        {
            render::PointSet nodes;
            nodes.points = graph.vertices;
            nodes.color = render::rgb(0x78909c);
            nodes.sizePx = 3.0F;
            nodes.label = options.graphLabel;
            scene.pointSets.push_back(nodes);
        }
        else
            scene.lineSets.push_back(graph);
    }

    // Floor grid under the workspace.
    render::Bounds bounds = render::sceneBounds(scene);
    if (coreScene.bounds)
    {
        bounds.extend(coreScene.bounds->min);
        bounds.extend(coreScene.bounds->max);
    }
    scene.grid.visible = options.grid;
    if (!bounds.isEmpty())
    {
        const Eigen::Vector3d extent = bounds.max - bounds.min;
        const double size = std::max(extent.x(), extent.y()) * (planar ? 1.1 : 1.3);
        // A grid step of 1, 2 or 5 times a power of ten, about 20 cells across.
        const double raw = size / 20.0;
        const double decade = std::pow(10.0, std::floor(std::log10(raw)));
        const double step = raw / decade < 2 ? decade : raw / decade < 5 ? 2 * decade : 5 * decade;
        scene.grid.spacing = step;
        scene.grid.size = std::ceil(size / step) * step;
        scene.grid.center = {bounds.center().x(), bounds.center().y(), 0.0};
        scene.axes.length = std::max(step * 2.0, 0.02);
    }
    scene.axes.visible = options.axes;
    scene.caption = options.caption.empty() ? coreScene.name : options.caption;
    return scene;
}

render::Camera cameraFor(const core::PlanningProblem &problem, const render::Scene &scene, const std::string &view,
                         double aspect)
{
    std::string name = view;
    if (name.empty())
        name = problem.pointRobot() && problem.workspaceDimension() == 2 ? "top" : "iso";
    const auto preset = render::cameraPresetFromString(name);
    if (!preset)
        throw core::Error("unknown view '" + view + "' (known: iso, top, front, side)");
    // Planar scenes frame their whole declared area (the grid covers it), arms what is drawn.
    const bool planar = problem.pointRobot() && problem.workspaceDimension() == 2;
    return render::Camera::preset(*preset, render::sceneBounds(scene, planar), aspect, planar ? 0.95 : 1.12);
}

}  // namespace pathlab::view
