#include "pathlab/view/SceneView.h"

#include <algorithm>
#include <cmath>

#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/charts/Palette.h"

namespace pathlab::view
{

namespace
{

render::Primitive primitive(const core::Shape &shape, const Eigen::Isometry3d &pose, render::Rgba color)
{
    switch (shape.type)
    {
        case core::ShapeType::Box:
            return render::makeBox(shape.size, pose, color);
        case core::ShapeType::Sphere:
            return render::makeSphere(shape.radius, pose, color);
        case core::ShapeType::Cylinder:
            break;
    }
    return render::makeCylinder(shape.radius, shape.length, pose, color);
}

render::Rgba fromCore(const Eigen::Vector4f &c)
{
    return {c[0], c[1], c[2], c[3]};
}

// The robot at configuration q, one primitive per visual element.
void addRobot(render::Scene &scene, const core::PlanningProblem &problem, const std::vector<double> &q, bool ghost,
              render::Rgba ghostColor, const std::vector<std::string> &highlight)
{
    const core::RobotModel &robot = problem.robot();
    std::vector<Eigen::Isometry3d> poses(robot.links().size());
    robot.linkPoses(q.data(), poses.data());
    for (std::size_t l = 0; l < robot.links().size(); ++l)
    {
        const core::Link &link = robot.links()[l];
        const bool lit = std::find(highlight.begin(), highlight.end(), link.name) != highlight.end();
        for (const core::LinkGeometry &g : link.visual.empty() ? link.collision : link.visual)
        {
            core::Shape shape = g.shape;
            if (problem.pointRobot() && shape.type == core::ShapeType::Sphere)
                shape.radius = std::max(shape.radius, 0.008);  // a true point would be invisible
            render::Primitive p = primitive(shape, poses[l] * g.origin, ghost ? ghostColor : fromCore(g.rgba));
            p.ghost = ghost;
            p.highlighted = lit;
            p.name = link.name;
            scene.primitives.push_back(p);
        }
    }
}

}  // namespace

render::Rgba plannerColor(const std::string &label)
{
    const charts::Rgba c = charts::plannerColor(label);  // the plots' palette: one colour per planner everywhere
    return {c.r, c.g, c.b, c.a};
}

std::vector<Eigen::Vector3d> toolTrace(const core::PlanningProblem &problem,
                                       const std::vector<std::vector<double>> &jointPath)
{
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

    // Obstacles.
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
            addRobot(scene, problem, shown, false, {}, options.highlightLinks);
        if (options.ghosts)
        {
            addRobot(scene, problem, problem.start(), true, render::rgb(0x43a047, 0.30F), {});
            addRobot(scene, problem, problem.goal(), true, render::rgb(0x8e24aa, 0.30F), {});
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
