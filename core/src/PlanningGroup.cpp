#include "pathlab/core/PlanningGroup.h"

#include <algorithm>
#include <sstream>

#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

namespace
{

std::string number(double x)
{
    std::ostringstream out;
    out.precision(6);
    out << x;
    return out.str();
}

/// The link whose parent joint is @p joint, or -1.
int linkOfJoint(const RobotModel &robot, const std::string &joint)
{
    for (std::size_t i = 0; i < robot.links().size(); ++i)
        if (robot.links()[i].jointName == joint)
            return static_cast<int>(i);
    return -1;
}

/// The tool link with an SRDF: the end effector's parent link on this group, else the group's last chain tip.
std::string groupTip(const SrdfModel &srdf, const std::string &group)
{
    for (const SrdfEndEffector &e : srdf.endEffectors)
        if (e.parentGroup == group)
            return e.parentLink;
    if (const SrdfGroup *g = srdf.group(group); g && !g->chains.empty())
        return g->chains.back().second;
    return {};
}

}  // namespace

void PlanningGroup::expand(const double *planning, double *full) const
{
    std::copy(held.begin(), held.end(), full);
    for (std::size_t i = 0; i < joints.size(); ++i)
        full[joints[i]] = planning[i];
}

std::vector<double> PlanningGroup::expand(const std::vector<double> &planning) const
{
    if (planning.size() != joints.size())
        throw Error("PlanningGroup::expand: expected " + std::to_string(joints.size()) + " planning values, got " +
                    std::to_string(planning.size()));
    std::vector<double> full(held.size());
    expand(planning.data(), full.data());
    return full;
}

std::vector<double> PlanningGroup::planningValues(const std::vector<double> &full) const
{
    std::vector<double> out;
    out.reserve(joints.size());
    for (int j : joints)
        out.push_back(full.at(static_cast<std::size_t>(j)));
    return out;
}

PlanningGroup makePlanningGroup(const RobotModel &full, const SrdfModel *srdf, const std::string &group,
                                const std::vector<JointValue> &held, const std::string &source)
{
    PlanningGroup out;
    out.name = group;
    out.held = full.defaultConfiguration();
    if (!srdf)
    {
        for (std::size_t j = 0; j < full.dof(); ++j)
            out.joints.push_back(static_cast<int>(j));
    }
    else
    {
        const std::vector<std::string> names = groupJointNames(*srdf, full, group);
        for (const std::string &name : names)
        {
            const int j = full.jointIndex(name);
            const bool passive =
                std::find(srdf->passiveJoints.begin(), srdf->passiveJoints.end(), name) != srdf->passiveJoints.end();
            if (j >= 0 && !passive)
                out.joints.push_back(j);
        }
        std::sort(out.joints.begin(), out.joints.end());
        if (out.joints.empty())
            throw Error(formatLocation(source, 0, 0, "robot.group",
                                       "planning group '" + group + "' of " + srdf->sourceName +
                                           " has no joint to plan for (only fixed, mimic or passive joints)"));
    }
    for (const JointValue &v : held)
    {
        const int j = full.jointIndex(v.name);
        if (j < 0)
        {
            const int link = linkOfJoint(full, v.name);
            if (link >= 0 && full.links()[static_cast<std::size_t>(link)].mimicOf >= 0)
                throw Error(formatLocation(source, 0, 0, "robot.joints." + v.name,
                                           "is a mimic joint: it follows its master; set the master instead"));
            throw Error(
                formatLocation(source, 0, 0, "robot.joints." + v.name,
                               link >= 0 ? "is a fixed joint" : "robot '" + full.name() + "' has no such joint"));
        }
        const JointInfo &info = full.joints()[static_cast<std::size_t>(j)];
        if (!info.continuous && (v.value < info.lower - 1e-9 || v.value > info.upper + 1e-9))
            throw Error(formatLocation(source, 0, 0, "robot.joints." + v.name,
                                       number(v.value) + " is outside the joint's limits [" + number(info.lower) +
                                           ", " + number(info.upper) + "]"));
        out.held[static_cast<std::size_t>(j)] = v.value;
    }
    return out;
}

std::vector<double> groupStateValues(const RobotModel &full, const SrdfModel &srdf, const PlanningGroup &group,
                                     const std::string &state)
{
    const SrdfGroupState *s = srdf.groupState(group.name, state);
    if (!s)
    {
        std::string names;
        for (const SrdfGroupState &each : srdf.groupStates)
            if (each.group == group.name)
                names += (names.empty() ? "" : ", ") + each.name;
        throw Error("group '" + group.name + "' of " + srdf.sourceName + " has no state '" + state +
                    "' (states: " + (names.empty() ? "none" : names) + ")");
    }
    std::vector<double> values = group.planningValues(group.held);
    for (const auto &[name, value] : s->values)
    {
        const int j = full.jointIndex(name);
        const auto it = std::find(group.joints.begin(), group.joints.end(), j);
        if (j >= 0 && it != group.joints.end())
            values[static_cast<std::size_t>(it - group.joints.begin())] = value;
        // Mimic and passive joints in a state follow their master or stay held.
    }
    return values;
}

SceneRobotModel loadSceneRobot(const Scene &scene, const UrdfRobot &robot)
{
    SceneRobotModel out;
    auto located = [&](const std::string &field, const std::string &what)
    {
        return Error(sceneLocation(scene, scene.robot.mark, field, what));
    };

    UrdfLoadOptions options;
    options.packages = PackagePath::fromEnvironment(scene.packageFolders());
    options.convexHull = robot.convexHull;
    // With an SRDF the tool link may come from it: load with the root as the tool link, choose it afterwards.
    const bool toolFromSrdf = !robot.srdf.empty() && robot.toolLink == "tcp";
    RobotModel full;
    try
    {
        full = RobotModel::loadUrdfFile(robot.urdfPath, toolFromSrdf ? std::string() : robot.toolLink, options);
    }
    catch (const Error &e)
    {
        throw located("robot.urdf", e.what());
    }
    std::string group = robot.group;
    if (!robot.srdf.empty())
    {
        try
        {
            out.srdf = loadSrdfFile(robot.srdfPath, full);
        }
        catch (const Error &e)
        {
            throw located("robot.srdf", e.what());
        }
        if (group.empty())
        {
            if (out.srdf->groups.empty())
                throw located("robot.srdf", robot.srdf + " defines no planning group");
            group = out.srdf->groups.front().name;
        }
        if (!out.srdf->group(group))
        {
            std::string names;
            for (const SrdfGroup &g : out.srdf->groups)
                names += (names.empty() ? "" : ", ") + g.name;
            throw located("robot.group",
                          "no planning group '" + group + "' in " + robot.srdf + " (groups: " + names + ")");
        }
        if (toolFromSrdf && full.linkIndex("tcp") < 0)
        {
            const std::string tip = groupTip(*out.srdf, group);
            if (tip.empty())
                throw located("robot.tool_link", "group '" + group + "' has no chain or end effector: give tool_link");
            full = full.withToolLink(tip);
        }
        else if (toolFromSrdf)
            full = full.withToolLink("tcp");
    }
    out.group = makePlanningGroup(full, out.srdf ? &*out.srdf : nullptr, group, robot.joints, scene.sourceName);
    out.full = std::make_shared<RobotModel>(std::move(full));
    out.planning = out.group.wholeRobot() ?
                       out.full :
                       std::make_shared<RobotModel>(out.full->restrictedTo(out.group.joints, out.group.held));
    return out;
}

}  // namespace pathlab::core
