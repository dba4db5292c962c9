#include "pathlab/core/Srdf.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <set>

#include <tinyxml2.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

namespace
{

using tinyxml2::XMLElement;

class SrdfReader
{
public:
    SrdfReader(const std::string &source, const RobotModel &robot) : source_(source), robot_(robot) {}

    SrdfModel read(const XMLElement *root)
    {
        SrdfModel srdf;
        srdf.sourceName = source_;
        srdf.robotName = text(root, "name", false);
        for (const XMLElement *e = root->FirstChildElement(); e; e = e->NextSiblingElement())
        {
            const std::string tag = e->Name();
            if (tag == "group")
                srdf.groups.push_back(readGroup(e));
            else if (tag == "group_state")
                srdf.groupStates.push_back(readState(e));
            else if (tag == "end_effector")
                srdf.endEffectors.push_back(
                    {text(e, "name"), text(e, "group"), link(e, "parent_link"), text(e, "parent_group", false)});
            else if (tag == "passive_joint")
                srdf.passiveJoints.push_back(joint(e, "name"));
            else if (tag == "disable_collisions")
                srdf.disabledPairs.push_back({link(e, "link1"), link(e, "link2"), text(e, "reason", false)});
            // virtual_joint, link_sphere_approximations, enable_collisions, ...: not used by PathLab.
        }
        checkGroupNames(srdf, root);
        return srdf;
    }

private:
    [[noreturn]] void fail(const XMLElement *e, const std::string &what) const
    {
        throw Error(
            formatLocation(source_, e ? e->GetLineNum() : 0, 0, e ? std::string("<") + e->Name() + ">" : "", what));
    }

    std::string text(const XMLElement *e, const char *attribute, bool required = true) const
    {
        const char *value = e->Attribute(attribute);
        if (!value && required)
            fail(e, std::string("missing attribute '") + attribute + "'");
        return value ? value : "";
    }

    std::string link(const XMLElement *e, const char *attribute) const
    {
        std::string name = text(e, attribute);
        if (robot_.linkIndex(name) < 0)
            fail(e, std::string(attribute) + " names link '" + name + "', which URDF robot '" + robot_.name() +
                        "' does not have");
        return name;
    }

    bool urdfHasJoint(const std::string &name) const
    {
        return std::any_of(robot_.links().begin(), robot_.links().end(),
                           [&](const Link &l) { return !l.jointName.empty() && l.jointName == name; });
    }

    std::string joint(const XMLElement *e, const char *attribute) const
    {
        std::string name = text(e, attribute);
        if (!urdfHasJoint(name))
            fail(e, std::string(attribute) + " names joint '" + name + "', which URDF robot '" + robot_.name() +
                        "' does not have");
        return name;
    }

    SrdfGroup readGroup(const XMLElement *e) const
    {
        SrdfGroup g;
        g.name = text(e, "name");
        g.line = e->GetLineNum();
        for (const XMLElement *c = e->FirstChildElement(); c; c = c->NextSiblingElement())
        {
            const std::string tag = c->Name();
            if (tag == "chain")
                g.chains.emplace_back(link(c, "base_link"), link(c, "tip_link"));
            else if (tag == "joint")
                g.joints.push_back(joint(c, "name"));
            else if (tag == "link")
                g.links.push_back(link(c, "name"));
            else if (tag == "group")
                g.subgroups.push_back(text(c, "name"));
            else if (tag == "passive_joint")
                continue;  // some SRDFs list them inside the group; the top-level list is what counts
            else
                fail(c, "unknown element in group '" + g.name + "' (expected chain, joint, link or group)");
        }
        for (const auto &[base, tip] : g.chains)
        {
            int l = robot_.linkIndex(tip);
            const int b = robot_.linkIndex(base);
            while (l >= 0 && l != b)
                l = robot_.links()[static_cast<std::size_t>(l)].parent;
            if (l != b)
                fail(e, "group '" + g.name + "': chain base_link '" + base + "' is not above tip_link '" + tip +
                            "' in the URDF");
        }
        return g;
    }

    SrdfGroupState readState(const XMLElement *e) const
    {
        SrdfGroupState s;
        s.name = text(e, "name");
        s.group = text(e, "group");
        s.line = e->GetLineNum();
        for (const XMLElement *c = e->FirstChildElement("joint"); c; c = c->NextSiblingElement("joint"))
        {
            const std::string name = joint(c, "name");
            const std::string value = text(c, "value");
            char *end = nullptr;
            errno = 0;
            const double v = std::strtod(value.c_str(), &end);
            // Multi-DOF joints write several numbers; PathLab's joints have one.
            while (end && *end == ' ')
                ++end;
            if (end == value.c_str() || *end != '\0' || !std::isfinite(v) || errno == ERANGE)
                fail(c, "group state '" + s.name + "': joint '" + name + "' value '" + value +
                            "' is not one finite number");
            s.values.emplace_back(name, v);
        }
        return s;
    }

    /// Groups named by subgroups, states and end effectors exist; subgroups form no cycle.
    void checkGroupNames(const SrdfModel &srdf, const XMLElement *root) const
    {
        auto has = [&](const std::string &name)
        {
            return srdf.group(name) != nullptr;
        };
        for (const XMLElement *e = root->FirstChildElement(); e; e = e->NextSiblingElement())
        {
            const std::string tag = e->Name();
            auto need = [&](const char *attribute, const std::string &name)
            {
                if (!name.empty() && !has(name))
                    fail(e, std::string(attribute) + " names group '" + name + "', which this SRDF does not define");
            };
            if (tag == "group_state")
                need("group", text(e, "group"));
            else if (tag == "end_effector")
            {
                need("group", text(e, "group"));
                need("parent_group", text(e, "parent_group", false));
            }
            else if (tag == "group")
                for (const XMLElement *c = e->FirstChildElement("group"); c; c = c->NextSiblingElement("group"))
                    if (!has(text(c, "name")))
                        fail(c, "subgroup '" + text(c, "name") + "' of group '" + text(e, "name") +
                                    "' is not defined in this SRDF");
        }
        for (const SrdfGroup &g : srdf.groups)
            groupJointNames(srdf, robot_, g.name);  // throws on a cycle
    }

    const std::string &source_;
    const RobotModel &robot_;
};

/// Visits group @p name and its subgroups once each; @throws Error for a cycle or an unknown group.
void forEachGroup(const SrdfModel &srdf, const std::string &name, const std::function<void(const SrdfGroup &)> &visit)
{
    std::vector<std::string> path;
    std::set<std::string> done;
    std::function<void(const std::string &)> walk = [&](const std::string &n)
    {
        if (std::find(path.begin(), path.end(), n) != path.end())
            throw Error(formatLocation(srdf.sourceName, 0, 0, "group '" + name + "'",
                                       "subgroups form a cycle through group '" + n + "'"));
        const SrdfGroup *g = srdf.group(n);
        if (!g)
        {
            std::string names;
            for (const SrdfGroup &each : srdf.groups)
                names += (names.empty() ? "" : ", ") + each.name;
            throw Error(
                formatLocation(srdf.sourceName, 0, 0, "",
                               "no planning group '" + n + "' (groups: " + (names.empty() ? "none" : names) + ")"));
        }
        if (!done.insert(n).second)
            return;
        path.push_back(n);
        visit(*g);
        for (const std::string &sub : g->subgroups)
            walk(sub);
        path.pop_back();
    };
    walk(name);
}

}  // namespace

const SrdfGroup *SrdfModel::group(const std::string &name) const
{
    for (const SrdfGroup &g : groups)
        if (g.name == name)
            return &g;
    return nullptr;
}

const SrdfGroupState *SrdfModel::groupState(const std::string &groupName, const std::string &name) const
{
    for (const SrdfGroupState &s : groupStates)
        if (s.group == groupName && s.name == name)
            return &s;
    return nullptr;
}

SrdfModel parseSrdf(const std::string &xml, const std::string &sourceName, const RobotModel &robot)
{
    if (xml.size() > kMaxSrdfBytes)
        throw Error(formatLocation(sourceName, 0, 0, "", "SRDF is too large; refused"));
    tinyxml2::XMLDocument doc;
    if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS)
        throw Error(
            formatLocation(sourceName, doc.ErrorLineNum(), 0, "", std::string("malformed XML: ") + doc.ErrorStr()));
    const XMLElement *root = doc.RootElement();
    if (!root || std::string(root->Name()) != "robot")
        throw Error(formatLocation(sourceName, root ? root->GetLineNum() : 0, 0, "",
                                   "not an SRDF: the root element must be <robot>"));
    return SrdfReader(sourceName, robot).read(root);
}

SrdfModel loadSrdfFile(const std::filesystem::path &file, const RobotModel &robot)
{
    return parseSrdf(readTextFile(file, "SRDF file"), file.string(), robot);
}

std::vector<std::string> groupJointNames(const SrdfModel &srdf, const RobotModel &robot, const std::string &group)
{
    const auto &links = robot.links();
    std::vector<bool> in(links.size(), false);  // by child link: the joint above it is in the group
    auto jointLink = [&](const std::string &joint)
    {
        for (std::size_t i = 0; i < links.size(); ++i)
            if (links[i].jointName == joint)
                return static_cast<int>(i);
        return -1;
    };
    forEachGroup(srdf, group,
                 [&](const SrdfGroup &g)
                 {
                     for (const auto &[base, tip] : g.chains)
                     {
                         const int b = robot.linkIndex(base);
                         for (int l = robot.linkIndex(tip); l >= 0 && l != b;
                              l = links[static_cast<std::size_t>(l)].parent)
                             in[static_cast<std::size_t>(l)] = true;
                     }
                     for (const std::string &j : g.joints)
                         if (const int l = jointLink(j); l >= 0)
                             in[static_cast<std::size_t>(l)] = true;
                     for (const std::string &name : g.links)
                         if (const int l = robot.linkIndex(name); l > 0)
                             in[static_cast<std::size_t>(l)] = true;
                 });
    std::vector<std::string> out;
    for (std::size_t i = 0; i < links.size(); ++i)
        if (in[i] && !links[i].jointName.empty())
            out.push_back(links[i].jointName);
    return out;
}

std::vector<std::string> groupLinkNames(const SrdfModel &srdf, const RobotModel &robot, const std::string &group)
{
    const auto &links = robot.links();
    std::vector<bool> in(links.size(), false);
    for (const std::string &joint : groupJointNames(srdf, robot, group))
        for (std::size_t i = 0; i < links.size(); ++i)
            if (links[i].jointName == joint)
                in[i] = true;
    forEachGroup(srdf, group,
                 [&](const SrdfGroup &g)
                 {
                     for (const auto &[base, tip] : g.chains)
                         in[static_cast<std::size_t>(robot.linkIndex(base))] = true;
                     for (const std::string &name : g.links)
                         in[static_cast<std::size_t>(robot.linkIndex(name))] = true;
                 });
    std::vector<std::string> out;
    for (std::size_t i = 0; i < links.size(); ++i)
        if (in[i])
            out.push_back(links[i].name);
    return out;
}

}  // namespace pathlab::core
