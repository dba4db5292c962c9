#include "Commands.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Seeding.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::cli
{

namespace
{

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

std::vector<std::pair<std::string, std::string>> parseParams(const std::vector<std::string> &params)
{
    std::vector<std::pair<std::string, std::string>> out;
    for (const std::string &p : params)
    {
        auto eq = p.find('=');
        if (eq == std::string::npos || eq == 0)
            throw core::Error("--param '" + p + "': expected NAME=VALUE");
        std::string name = p.substr(0, eq);
        // Accept OMPL.app's "Planner.name" spelling too.
        if (auto dot = name.find('.'); dot != std::string::npos)
            name = name.substr(dot + 1);
        out.emplace_back(name, p.substr(eq + 1));
    }
    return out;
}

}  // namespace

int runCheck(const CheckOptions &options)
{
    core::PlanningProblem problem = core::PlanningProblem::load(options.scene);
    const core::Scene &scene = problem.scene();
    std::cout << "scene     " << scene.name << " (" << options.scene << ")\n";
    std::cout << "robot     " << problem.robot().name() << ", " << problem.robot().dof() << " joints, "
              << problem.robot().links().size() << " links";
    if (!problem.pointRobot())
        std::cout << ", tool link '" << problem.robot().links()[problem.robot().toolLink()].name << "'";
    std::cout << "\n";
    std::cout << "obstacles " << scene.obstacles.size();
    for (const auto &o : scene.obstacles)
        std::cout << (&o == &scene.obstacles.front() ? ": " : ", ") << o.name;
    std::cout << "\n";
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
            std::cout << ": " << status.message;
            for (const auto &pair : status.collision.pairs)
                std::cout << "\n          colliding: link '" << pair.link << "' with "
                          << (pair.self ? "link '" : "obstacle '") << pair.other << "'";
        }
        else if (!problem.pointRobot())
        {
            const core::DistanceReport d = problem.collision().distance(q.data());
            if (std::isfinite(d.distance))
                std::cout << ", clearance " << problem.toSceneLength(d.distance) << " " << problem.lengthUnitName()
                          << " (" << d.link << " to " << d.obstacle << ")";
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
    request.params = parseParams(options.params);
    request.keepPlannerData = options.showGraph;
    core::PlanResult result = core::plan(problem, request);
    std::printf("%s on %s: %s in %.4f s, %zu waypoints, length %.4f %s, tool path %.1f mm, re-check %s\n",
                result.planner.c_str(), problem.scene().name.c_str(), result.status.c_str(), result.planningTime,
                result.jointPath.size(), problem.pointRobot() ? problem.toSceneLength(result.length) : result.length,
                problem.pointRobot() ? problem.lengthUnitName().c_str() : "rad", result.toolPathLength * 1000.0,
                result.jointPath.empty() ? "n/a" : (result.recheckValid ? "valid" : result.recheckMessage.c_str()));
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
            std::printf("%-20s %-6s %-6s %-7s %10.4f %8.3f %-3s %s\n", problem.scene().name.c_str(),
                        problem.startStatus().valid ? "valid" : "BAD", problem.goalStatus().valid ? "valid" : "BAD",
                        solved ? "yes" : "NO", time, length, unit.c_str(), note.c_str());
            failures += solved ? 0 : 1;
        }
        catch (const core::Error &e)
        {
            std::printf("%-20s error: %s\n", file.c_str(), e.what());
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
            std::cout << factory.name << "\n";
            continue;
        }
        const char *origin = factory.origin == core::PlannerOrigin::Ompl    ? "ompl" :
                             factory.origin == core::PlannerOrigin::PathLab ? "pathlab" :
                                                                              "plugin";
        std::cout << factory.name << "  [" << origin << "]  " << factory.description << "\n";
        ompl::base::PlannerPtr planner = factory.allocate(si);
        if (!planner)
            continue;
        for (const auto &[name, param] : planner->params().getParams())
            std::cout << "    " << name << " = " << param->getValue() << "  (range "
                      << (param->getRangeSuggestion().empty() ? "-" : param->getRangeSuggestion()) << ")\n";
    }
    for (const auto &error : registry.loadErrors())
        std::cerr << "pathlab: plugin " << error.library << " skipped: " << error.message << "\n";
    return 0;
}

}  // namespace pathlab::cli
