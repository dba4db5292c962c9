#include "pathlab/core/Planning.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/RandomNumbers.h>
#include <yaml-cpp/yaml.h>

#include "OmplProtectedAccess.h"
#include "pathlab/core/Seeding.h"
#include "pathlab/core/StopChecksScope.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/JsonWriter.h"
#include "pathlab/core/SceneIO.h"
#include "pathlab/core/StatusWords.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/BezierPaper.h"
#include "pathlab/planners/WorkspaceAStar.h"

namespace pathlab::core
{

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{

/// Empty when @p value fits OMPL's range suggestion (or the suggestion says nothing), else why not.
std::string outsideRange(const std::string &value, const std::string &suggestion)
{
    if (suggestion.empty())
        return {};
    if (suggestion.find(':') != std::string::npos)
    {
        const std::size_t a = suggestion.find(':'), b = suggestion.rfind(':');
        char *end = nullptr;
        const double lo = std::strtod(suggestion.c_str(), &end);
        if (end != suggestion.c_str() + a)
            return {};
        const std::string hiText = suggestion.substr(b + 1);
        const double hi = std::strtod(hiText.c_str(), &end);
        if (end != hiText.c_str() + hiText.size())
            return {};
        const double x = std::strtod(value.c_str(), &end);
        if (end == value.c_str() || *end != '\0')
            return {};  // not a number: setParam() below rejects it with the type's own check
        if (!(x >= lo && x <= hi))
            return "is outside its range " + suggestion + " (low:step:high)";
        return {};
    }
    if (suggestion.find(',') != std::string::npos)
    {
        std::stringstream list(suggestion);
        std::string choice;
        while (std::getline(list, choice, ','))
            if (choice == value)
                return {};
        if (suggestion == "0,1" && (value == "true" || value == "false"))
            return {};
        return "is not one of " + suggestion;
    }
    return {};
}

}  // namespace

void applyPlannerParams(ob::Planner &planner, const std::vector<std::pair<std::string, std::string>> &params)
{
    ob::ParamSet &set = planner.params();
    for (const auto &[name, value] : params)
    {
        if (!set.hasParam(name))
        {
            std::vector<std::string> names;
            set.getParamNames(names);
            std::ostringstream known;
            for (std::size_t i = 0; i < names.size(); ++i)
                known << (i ? ", " : "") << names[i];
            throw Error("planner '" + planner.getName() + "' has no parameter '" + name +
                        "' (it has: " + (names.empty() ? std::string("none") : known.str()) + ")");
        }
        // OMPL's range hint ("lo:step:hi" or "a,b,c") is only advice to GUIs; setParam() itself takes any
        // number, so goal_bias=5 or range=-1 would run silently wrong. Values outside the hint are refused.
        if (std::string why = outsideRange(value, set[name].getRangeSuggestion()); !why.empty())
            throw Error("planner '" + planner.getName() + "': parameter '" + name + "' value '" + value + "' " + why);
        bool accepted = false;
        try
        {
            accepted = set.setParam(name, value);
        }
        catch (const std::exception &)
        {
            accepted = false;  // OMPL's lexical casts throw on text that is not a number
        }
        if (!accepted)
            throw Error("planner '" + planner.getName() + "': parameter '" + name + "' rejected value '" + value +
                        "' (range " + set[name].getRangeSuggestion() + ")");
    }
}

void configurePlanner(const PlanningProblem &problem, ob::Planner &planner)
{
    const Scene &scene = problem.scene();
    // A point robot's motions are checked exactly (SweptSphereMotionValidator): PathLab's planners' extra
    // samples along each motion, there for sampled validators, could find nothing more.
    if (problem.pointRobot() && planner.params().hasParam("check_substeps"))
        planner.params().setParam("check_substeps", "1");
    if (auto *workspace = dynamic_cast<planners::WorkspaceAStar *>(&planner))
    {
        workspace->setToolKinematics(problem.toolKinematics());
        if (scene.bounds && !problem.pointRobot())
            workspace->setWorkspaceBounds(scene.bounds->min, scene.bounds->max);
    }
    if (auto *bezier = dynamic_cast<planners::Bezier *>(&planner))
        bezier->setToolKinematics(problem.toolKinematics());
    if (auto *paper = dynamic_cast<planners::BezierPaper *>(&planner))
    {
        paper->setToolKinematics(problem.toolKinematics());
        if (!scene.bezier || scene.bezier->controlPoints.size() < 2)
            throw Error(sceneLocation(scene, {}, "bezier.control_points",
                                      "planner '" + std::string(kBezierPaperName) +
                                          "' needs the scene's Bezier control points"));
        std::vector<Eigen::VectorXd> points;
        for (const Eigen::Vector3d &p : scene.bezier->controlPoints)
            points.emplace_back(problem.workspaceDimension() == 2 ? Eigen::VectorXd(p.head<2>()) : Eigen::VectorXd(p));
        paper->setControlPoints(std::move(points));
        planner.params().setParam("use_workspace", "1");
    }
}

std::string recheckPath(const PlanningProblem &problem, const std::vector<std::vector<double>> &pathIn,
                        int subdivisions)
{
    if (pathIn.empty())
        return "empty path";
    // Continuous joints the short way round, as the planners moved them.
    const std::vector<std::vector<double>> path = unwrapJointPath(pathIn, continuousJoints(problem.robot()));
    const double step = problem.motionStep() / std::max(1, subdivisions);
    const auto &joints = problem.robot().joints();
    std::vector<double> q(joints.size());
    auto bad = [&](const std::vector<double> &state, std::size_t segment, double t) -> std::string
    {
        for (std::size_t j = 0; j < joints.size(); ++j)
            if (!joints[j].continuous && (state[j] < joints[j].lower - 1e-9 || state[j] > joints[j].upper + 1e-9))
                return "segment " + std::to_string(segment) + " at t=" + std::to_string(t) + ": joint '" +
                       joints[j].name + "' outside its limits";
        CollisionReport report = problem.collision().check(state.data());
        if (report.collision)
            return "segment " + std::to_string(segment) + " at t=" + std::to_string(t) + ": " + report.describe();
        return {};
    };
    if (std::string why = bad(path.front(), 0, 0.0); !why.empty())
        return why;
    for (std::size_t s = 0; s + 1 < path.size(); ++s)
    {
        double d = 0.0;
        for (std::size_t j = 0; j < q.size(); ++j)
            d += (path[s + 1][j] - path[s][j]) * (path[s + 1][j] - path[s][j]);
        d = std::sqrt(d);
        const int n = std::max(1, static_cast<int>(std::ceil(d / step)));
        for (int k = 1; k <= n; ++k)
        {
            const double t = static_cast<double>(k) / n;
            for (std::size_t j = 0; j < q.size(); ++j)
                q[j] = path[s][j] + t * (path[s + 1][j] - path[s][j]);
            if (std::string why = bad(q, s, t); !why.empty())
                return why;
        }
    }
    return {};
}

void dropProgressProperties(ob::Planner &planner)
{
    clearPlannerProgressProperties(planner);  // OMPL keeps the map protected (OmplProtectedAccess.h)
}

PlanResult plan(const PlanningProblem &problem, const PlanRequest &request)
{
    if (!problem.usable())
        throw JobFailed(!problem.startStatus().valid ? problem.startStatus().message : problem.goalStatus().message);
    if (!(request.timeLimit > 0.0) || !std::isfinite(request.timeLimit))
        throw Error("time limit must be a positive number of seconds");
    // With a seed, the planner and its samplers draw their seeds as in a single-threaded run even while other
    // threads plan (SeedScope in Seeding.h).
    std::optional<SeedScope> seeding;
    if (request.seed)
        seeding.emplace(*request.seed);

    og::SimpleSetupPtr setup = problem.makeSetup();
    ob::PlannerPtr planner = PlannerRegistry::global().allocate(request.planner, problem.spaceInformation());
    configurePlanner(problem, *planner);
    applyPlannerParams(*planner, request.params);
    problem.setGoalFor(*setup, *planner);
    setup->setPlanner(planner);
    setup->setup();
    if (seeding)
        seeding->release();

    PlanResult result;
    result.planner = request.planner;
    problem.validityChecker()->resetCheckCount();
    // A timed condition, not solve(double): the latter adds a watcher thread that misstates fast planners.
    const std::atomic<bool> *cancel = request.cancel;
    auto stopCondition = [&request, cancel]
    {
        ob::PlannerTerminationCondition timed = ob::timedPlannerTerminationCondition(request.timeLimit);
        if (cancel == nullptr)
            return timed;
        return ob::plannerOrTerminationCondition(
            timed, ob::PlannerTerminationCondition([cancel] { return cancel->load(std::memory_order_relaxed); }));
    };
    ob::PlannerTerminationCondition solveCondition = stopCondition();
    if (request.onSolveStart)
        request.onSolveStart();
    ob::PlannerStatus status;
    {
        const StopChecksScope stopChecks(solveCondition);
        status = setup->solve(solveCondition);
    }
    if (request.onSolveEnd)
        request.onSolveEnd();
    result.cancelled = cancel != nullptr && cancel->load();
    result.collisionChecks = problem.validityChecker()->checkCount();
    if (request.keepPlannerData)
    {
        ob::PlannerData data(problem.spaceInformation());
        planner->getPlannerData(data);
        for (unsigned int v = 0; v < data.numVertices(); ++v)
        {
            result.graphVertices.push_back(problem.jointLayout().values(data.getVertex(v).getState()));
            std::vector<unsigned int> out;
            data.getEdges(v, out);
            for (unsigned int w : out)
                result.graphEdges.emplace_back(v, w);
        }
    }
    result.planningTime = setup->getLastPlanComputationTime();
    result.status = statusWords(status, outcomeWords(*planner));
    result.solved = status == ob::PlannerStatus::EXACT_SOLUTION;
    result.approximate = status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
    if (!setup->haveSolutionPath())
        return result;
    if (request.simplify && result.solved)
    {
        setup->simplifySolution(stopCondition());
        result.simplifyTime = setup->getLastSimplificationTime();
    }
    og::PathGeometric &path = setup->getSolutionPath();
    result.length = path.length();
    // Continuous joints unwrapped: straight lines between the waypoints are the path OMPL planned.
    result.jointPath = jointPathOf(problem.jointLayout(), path);
    for (const std::vector<double> &q : result.jointPath)
        result.toolPath.push_back(problem.toolPoint(q.data()));
    // Tool path length through a densified copy: straight joint segments curve in the workspace.
    og::PathGeometric dense(path);
    dense.interpolate();
    Eigen::Vector3d previous = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < dense.getStateCount(); ++i)
    {
        Eigen::Vector3d p = problem.toolPoint(JointValues(problem.jointLayout(), dense.getState(i)).data());
        if (i > 0)
            result.toolPathLength += (p - previous).norm();
        previous = p;
    }
    result.recheckMessage = recheckPath(problem, result.jointPath);
    result.recheckValid = result.recheckMessage.empty();
    return result;
}

std::string planResultJson(const PlanningProblem &problem, const PlanResult &result)
{
    JsonWriter json;
    json.beginObject();
    json.key("scene").value(problem.scene().name);
    json.key("planner").value(result.planner);
    json.key("status").value(result.status);
    json.key("solved").value(result.solved);
    json.key("approximate").value(result.approximate);
    json.key("planning_time_s").value(result.planningTime);
    json.key("simplify_time_s").value(result.simplifyTime);
    json.key("collision_checks").value(static_cast<long long>(result.collisionChecks));
    json.key("joint_names").beginArray();
    for (const auto &j : problem.robot().joints())
        json.value(j.name);
    json.endArray();
    const bool point = problem.pointRobot();
    json.key("joint_path_units").value(point ? problem.lengthUnitName() : std::string("rad"));
    json.key("joint_path").beginArray();
    for (const auto &q : result.jointPath)
    {
        std::vector<double> row = q;
        if (point)
            for (double &x : row)
                x = problem.toSceneLength(x);
        json.array(row);
    }
    json.endArray();
    json.key("tool_path_mm").beginArray();
    for (const auto &p : result.toolPath)
        json.array({p.x() * 1000.0, p.y() * 1000.0, p.z() * 1000.0});
    json.endArray();
    json.key("path_length").value(point ? problem.toSceneLength(result.length) : result.length);
    json.key("path_length_units").value(point ? problem.lengthUnitName() : std::string("rad"));
    json.key("tool_path_length_mm").value(result.toolPathLength * 1000.0);
    json.key("recheck_valid").value(result.recheckValid);
    if (!result.recheckValid)
        json.key("recheck_message").value(result.recheckMessage);
    json.endObject();
    return json.str() + "\n";
}

PlanResult readPlanResultJson(const std::filesystem::path &file)
{
    PlanResult result;
    YAML::Node n;
    try
    {
        n = YAML::Load(readTextFile(file, "result file"));  // JSON is YAML; yaml-cpp is already a dependency
    }
    catch (const YAML::Exception &e)
    {
        throw Error(formatLocation(file.string(), e.mark.line + 1, e.mark.column + 1, "", "invalid JSON: " + e.msg));
    }
    try
    {
        if (!n.IsMap() || !n["joint_path"] || !n["planner"])
            throw Error("not a pathlab plan result (no planner or joint_path)");
        result.planner = n["planner"].as<std::string>();
        result.status = n["status"] ? n["status"].as<std::string>() : "";
        result.solved = n["solved"] && n["solved"].as<bool>();
        result.planningTime = n["planning_time_s"] ? n["planning_time_s"].as<double>() : 0.0;
        const std::string units = n["joint_path_units"] ? n["joint_path_units"].as<std::string>() : "rad";
        if (units != "rad" && units != "mm" && units != "cm" && units != "m")
            throw Error("joint_path_units: unknown unit '" + units + "' (expected rad, mm, cm or m)");
        const double scale = units == "mm" ? 0.001 : units == "cm" ? 0.01 : 1.0;
        if (!n["joint_path"].IsSequence())
            throw Error("joint_path: expected a list of joint-value lists");
        std::size_t index = 0;
        for (const auto &q : n["joint_path"])
        {
            if (!q.IsSequence())
                throw Error("joint_path[" + std::to_string(index) + "]: expected a list of numbers");
            std::vector<double> row = q.as<std::vector<double>>();
            for (double &x : row)
            {
                if (!std::isfinite(x))
                    throw Error("joint_path[" + std::to_string(index) + "]: not a finite number");
                x *= scale;
            }
            result.jointPath.push_back(std::move(row));
            ++index;
        }
    }
    catch (const Error &e)
    {
        throw Error(file.string() + ": " + e.what());
    }
    catch (const YAML::Exception &e)
    {
        throw Error(formatLocation(file.string(), e.mark.line + 1, e.mark.column + 1, "", e.msg));
    }
    return result;
}

}  // namespace pathlab::core
