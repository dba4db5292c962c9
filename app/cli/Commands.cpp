#include "Commands.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <variant>

#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Seeding.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/PlanningGroup.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/planners/AStar.h"

namespace pathlab::cli
{

namespace
{

// Everything printed that a file, URDF or plugin named goes through this (Names.h): no escape sequences.
std::string safe(const std::string &text)
{
    return core::terminalSafe(text);
}

std::string formatJoints(const core::PlanningProblem &problem, const std::vector<double> &q)
{
    std::ostringstream out;
    out.precision(4);
    const bool degrees = problem.scene().units.angle == core::AngleUnit::Degree && !problem.pointRobot();
    for (std::size_t i = 0; i < q.size(); ++i)
    {
        double v = problem.pointRobot() ? problem.toSceneLength(q[i]) : (degrees ? q[i] * 180.0 / M_PI : q[i]);
        out << (i ? ", " : "") << v;
    }
    return "[" + out.str() + "] " + (problem.pointRobot() ? problem.lengthUnitName() : (degrees ? "deg" : "rad"));
}

std::vector<std::pair<std::string, std::string>> parseParams(const std::vector<std::string> &params,
                                                             const std::string &planner)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string &p : params)
    {
        auto eq = p.find('=');
        if (eq == std::string::npos || eq == 0)
            throw core::Error("--param '" + p + "': expected NAME=VALUE");
        std::string name = p.substr(0, eq);
        // Accept OMPL.app's "Planner.name" spelling too, for this plan's planner only: another planner's
        // parameter would otherwise set this one's of the same name.
        if (auto dot = name.find('.'); dot != std::string::npos)
        {
            if (name.substr(0, dot) != planner)
                throw core::Error("--param '" + p + "': this plan runs planner '" + planner + "', not '" +
                                  name.substr(0, dot) + "'");
            name = name.substr(dot + 1);
        }
        out.emplace_back(name, p.substr(eq + 1));
    }
    return out;
}

/// What `pathlab check` says about a URDF robot: its files, its planning group, the joints it holds, and the
/// meshes of every link with their triangle counts.
void printRobotFiles(const core::PlanningProblem &problem)
{
    if (const core::UrdfRobot *urdf = problem.scene().urdfRobot())
    {
        std::cout << "urdf      " << urdf->urdfPath.string() << "\n";
        if (!urdf->srdf.empty())
            std::cout << "srdf      " << urdf->srdfPath.string() << "\n";
    }
    const core::RobotModel &full = problem.fullRobot();
    const core::PlanningGroup &group = problem.planningGroup();
    std::cout << "group     " << (group.name.empty() ? std::string("(whole robot, no SRDF)") : group.name) << ": "
              << group.joints.size() << " planning joints";
    for (std::size_t i = 0; i < group.joints.size(); ++i)
        std::cout << (i ? ", " : " (") << full.joints()[static_cast<std::size_t>(group.joints[i])].name;
    std::cout << (group.joints.empty() ? "" : ")") << "\n";
    bool anyHeld = false;
    for (std::size_t j = 0; j < full.dof(); ++j)
    {
        if (std::find(group.joints.begin(), group.joints.end(), static_cast<int>(j)) != group.joints.end())
            continue;
        std::cout << (anyHeld ? ", " : "held      ") << full.joints()[j].name << " = " << group.held[j];
        anyHeld = true;
    }
    if (anyHeld)
        std::cout << "\n";
    for (const core::Link &link : full.links())
    {
        auto meshes = [&](const char *kind, const std::vector<core::LinkGeometry> &elements)
        {
            for (const core::LinkGeometry &g : elements)
            {
                if (g.shape.type != core::ShapeType::Mesh || !g.shape.mesh)
                    continue;
                std::cout << "  link '" << link.name << "' " << kind << ": " << g.shape.meshUri << " -> "
                          << g.shape.mesh->path.string() << ", " << g.shape.mesh->triangleCount() << " triangles"
                          << (g.shape.convexHull ? " (collides as its convex hull)" : "") << "\n";
            }
        };
        meshes("collision", link.collision);
        meshes("visual", link.visual);
    }
}

}  // namespace

int runCheck(const CheckOptions &options)
{
    core::PlanningProblem problem = core::PlanningProblem::load(options.scene);
    const core::Scene &scene = problem.scene();
    std::cout << "scene     " << safe(scene.name) << " (" << safe(options.scene) << ")\n";
    std::cout << "robot     " << safe(problem.robot().name()) << ", " << problem.robot().dof() << " joints, "
              << problem.robot().links().size() << " links";
    if (!problem.pointRobot())
        std::cout << ", tool link '" << safe(problem.robot().links()[problem.robot().toolLink()].name) << "'";
    std::cout << "\n";
    if (!problem.pointRobot())
        printRobotFiles(problem);
    std::cout << "obstacles " << scene.obstacles.size();
    for (const auto &o : scene.obstacles)
        std::cout << (&o == &scene.obstacles.front() ? ": " : ", ") << safe(o.name);
    std::cout << "\n";
    for (const auto &o : scene.obstacles)
        if (const auto *mesh = std::get_if<core::MeshShape>(&o.geometry); mesh && !mesh->file.empty())
            std::cout << "  obstacle '" << o.name << "': " << mesh->file << " -> " << mesh->path.string()
                      << (mesh->convexHull ? " (convex hull)" : "") << "\n";
    if (!problem.pointRobot())
        std::cout << "self-collision pairs checked: " << problem.collision().selfCheckedPairs().size()
                  << ", disabled: " << problem.collision().disabledPairs().size() << "\n";
    std::cout << "motion resolution " << problem.motionFraction() << " of the space extent (" << problem.motionStep()
              << (problem.pointRobot() ? " m" : " rad") << ")\n";
    auto endpoint = [&](const char *label, const std::vector<double> &q, const core::EndpointStatus &status)
    {
        std::cout << label << formatJoints(problem, q) << "  " << (status.valid ? "valid" : "INVALID");
        if (!status.valid)
        {
            std::cout << ": " << safe(status.message);
            for (const auto &pair : status.collision.pairs)
                std::cout << "\n          colliding: link '" << safe(pair.link) << "' with "
                          << (pair.self ? "link '" : "obstacle '") << safe(pair.other) << "'";
        }
        else if (!problem.pointRobot())
        {
            const core::DistanceReport d = problem.collision().distance(q.data());
            if (std::isfinite(d.distance))
                std::cout << ", clearance " << problem.toSceneLength(d.distance) << " " << problem.lengthUnitName()
                          << " (" << safe(d.link) << " to " << safe(d.obstacle) << ")";
        }
        // Which IK branch or seed gave a tool target's configuration (or why it is only reachable in collision).
        if (!status.ik.empty())
            std::cout << "\n          " << status.ik;
        std::cout << "\n";
    };
    endpoint("start     ", problem.start(), problem.startStatus());
    endpoint("goal      ", problem.goal(), problem.goalStatus());
    if (problem.toolPoseGoal())
        std::cout << "goal pose " << problem.goalSolutions().size()
                  << " collision-free IK solutions: sampling planners draw from them (and find more), PathLab's "
                     "planners plan to them\n";
    std::cout << (problem.usable() ? "usable\n" : "NOT usable\n");
    return problem.usable() ? 0 : 1;
}

int runImport(const ImportOptions &options)
{
    namespace fs = std::filesystem;
    core::Scene scene = core::importMoveItScene(options.moveitScene);
    // Paths as the user typed them, relative to the working folder; saveScene() rewrites them relative to --out.
    const fs::path here = fs::current_path();
    auto absoluteOf = [&](const std::string &p)
    {
        return (here / p).lexically_normal();
    };
    core::UrdfRobot robot;
    robot.urdf = options.robot;
    robot.urdfPath = absoluteOf(options.robot);
    robot.srdf = options.srdf;
    if (!options.srdf.empty())
        robot.srdfPath = absoluteOf(options.srdf);
    robot.group = options.group;
    if (!options.toolLink.empty())
        robot.toolLink = options.toolLink;
    scene.robot.model = robot;
    scene.packages = options.packages;
    scene.baseDir = here;
    scene.sourceName = options.out;
    if (!options.start.empty())
        scene.start = core::SceneTarget{core::NamedStateTarget{options.start}, {}};
    if (!options.goal.empty())
        scene.goal = core::SceneTarget{core::NamedStateTarget{options.goal}, {}};
    // Refuse a robot that does not load (URDF, meshes, SRDF, group) before anything is written.
    const core::SceneRobotModel loaded = core::loadSceneRobot(scene, robot);
    core::saveScene(scene, options.out);
    std::cout << "wrote " << options.out << ": " << scene.obstacles.size() << " obstacles from " << options.moveitScene
              << ", robot " << options.robot << " (" << loaded.group.joints.size() << " planning joints)\n";
    return 0;
}

int runPlan(const PlanOptions &options)
{
    // OMPL's seed is process-wide and only takes effect before the first sample, which loading a problem
    // already draws (OMPL's state-space sanity checks): set it first.
    if (options.seed)
        core::seedProcessGenerator(*options.seed);
    core::PlanningProblem problem = core::PlanningProblem::load(options.scene);
    core::PlanRequest request;
    request.planner = options.planner;
    request.timeLimit = options.time;
    request.simplify = options.simplify;
    request.params = parseParams(options.params, options.planner);
    request.keepPlannerData = options.showGraph;
    core::PlanResult result = core::plan(problem, request);
    std::printf(
        "%s on %s: %s in %.4f s, %zu waypoints, length %.4f %s, tool path %.1f mm, re-check %s\n",
        safe(result.planner).c_str(), safe(problem.scene().name).c_str(), result.status.c_str(), result.planningTime,
        result.jointPath.size(), problem.pointRobot() ? problem.toSceneLength(result.length) : result.length,
        problem.pointRobot() ? problem.lengthUnitName().c_str() : "rad", result.toolPathLength * 1000.0,
        result.jointPath.empty() ? "n/a" : (result.recheckValid ? "valid" : safe(result.recheckMessage).c_str()));
    if (!options.out.empty())
        core::writeFileAtomically(options.out, core::planResultJson(problem, result));
    if (!options.render.empty())
        renderPlan(problem, result, options.render);
    if (!result.solved)
        return 1;
    return result.recheckValid ? 0 : 1;
}

int runDemo(const DemoOptions &options)
{
    std::printf("%-20s %-6s %-6s %-7s %10s %12s %s\n", "scene", "start", "goal", "solved", "time [s]", "length",
                "note");
    int failures = 0;
    // OMPL's seed is process-wide and takes effect only before the first sample: set it once, up front.
    core::seedProcessGenerator(options.seed);
    for (const std::string &file : options.scenes)
    {
        try
        {
            core::PlanningProblem problem = core::PlanningProblem::load(file);
            std::string note;
            bool solved = false;
            double time = 0.0, length = 0.0;
            std::string unit = problem.pointRobot() ? problem.lengthUnitName() : "rad";
            if (problem.usable())
            {
                core::PlanRequest request;
                request.planner = options.planner;
                request.timeLimit = options.time;
                core::PlanResult r = core::plan(problem, request);
                solved = r.solved && r.recheckValid;
                time = r.planningTime;
                length = problem.pointRobot() ? problem.toSceneLength(r.length) : r.length;
                note = r.solved ? (r.recheckValid ? "" : "re-check: " + r.recheckMessage) : r.status;
            }
            else
                note = !problem.startStatus().valid ? problem.startStatus().message : problem.goalStatus().message;
            std::printf("%-20s %-6s %-6s %-7s %10.4f %8.3f %-3s %s\n", safe(problem.scene().name).c_str(),
                        problem.startStatus().valid ? "valid" : "BAD", problem.goalStatus().valid ? "valid" : "BAD",
                        solved ? "yes" : "NO", time, length, unit.c_str(), safe(note).c_str());
            failures += solved ? 0 : 1;
        }
        catch (const core::Error &e)
        {
            std::printf("%-20s error: %s\n", safe(file).c_str(), safe(e.what()).c_str());
            ++failures;
        }
    }
    std::printf("%zu scenes, %d solved with %s, %d failed\n", options.scenes.size(),
                static_cast<int>(options.scenes.size()) - failures, options.planner.c_str(), failures);
    return failures == 0 ? 0 : 1;
}

int runPlanners(bool namesOnly)
{
    const core::PlannerRegistry &registry = core::PlannerRegistry::global();
    // A small space to instantiate each planner and read its declared parameters.
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State *) { return true; });
    si->setup();
    for (const auto &factory : registry.planners())
    {
        if (namesOnly)
        {
            std::cout << safe(factory.name) << "\n";
            continue;
        }
        const char *origin = factory.origin == core::PlannerOrigin::Ompl    ? "ompl" :
                             factory.origin == core::PlannerOrigin::PathLab ? "pathlab" :
                                                                              "plugin";
        // A plugin planner that cannot be made (its allocator throws or returns nothing) is reported and skipped;
        // the listing goes on.
        std::ostringstream lines;
        try
        {
            ompl::base::PlannerPtr planner = registry.allocate(factory.name, si);
            for (const auto &[name, param] : planner->params().getParams())
                lines << "    " << safe(name) << " = " << safe(param->getValue()) << "  (range "
                      << (param->getRangeSuggestion().empty() ? "-" : safe(param->getRangeSuggestion())) << ")\n";
            // AStar's default lattice depends on the space: show the one it derives here, and how (issue 18).
            if (dynamic_cast<const planners::AStar *>(planner.get()) != nullptr)
            {
                ompl::base::PlannerData data(si);
                planner->getPlannerData(data);
                lines << "    lattice on this listing's unit square: steps " << data.properties["lattice_steps"] << " ("
                      << data.properties["lattice_rule"] << "; an OccupancyGrid's checker gives its cell size)\n";
            }
        }
        catch (const std::exception &e)
        {
            std::cerr << "pathlab: planner " << safe(factory.name) << " skipped: " << safe(e.what()) << "\n";
            continue;
        }
        std::cout << safe(factory.name) << "  [" << origin << "]  " << safe(factory.description) << "\n" << lines.str();
    }
    for (const auto &error : registry.loadErrors())
        std::cerr << "pathlab: plugin \"" << safe(error.library.string()) << "\" skipped: " << safe(error.message)
                  << "\n";
    return 0;
}

}  // namespace pathlab::cli
