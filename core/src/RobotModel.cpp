#include "pathlab/core/RobotModel.h"
#include "pathlab/core/SceneIO.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "pathlab/core/Error.h"
#include "robot/UrdfGeometry.h"
#include "robot/UrdfText.h"

namespace pathlab::core
{

using namespace detail;

namespace
{

/// An actuated joint's variable: type, axis, limits, velocity and acceleration, checked.
JointInfo readJointInfo(const urdf::Joint &uj, const std::string &childLink, const XmlFacts &facts,
                        const std::string &source)
{
    const std::string field = "joint '" + uj.name + "'";
    JointInfo info;
    info.name = uj.name;
    info.childLink = childLink;
    info.continuous = uj.type == urdf::Joint::CONTINUOUS;
    if (info.continuous)
    {
        info.lower = -M_PI;
        info.upper = M_PI;
    }
    else
    {
        if (!uj.limits)
            throw Error(formatLocation(source, 0, 0, field, "has no <limit>"));
        info.lower = uj.limits->lower;
        info.upper = uj.limits->upper;
        if (!std::isfinite(info.lower) || !std::isfinite(info.upper))
            throw Error(formatLocation(source, 0, 0, field + " <limit>", "limits must be finite"));
        if (info.lower > info.upper)
            throw Error(formatLocation(source, 0, 0, field + " <limit>",
                                       "lower (" + std::to_string(info.lower) + ") is above upper (" +
                                           std::to_string(info.upper) + ")"));
        // A joint that cannot move gives the state space no extent along it (OMPL then refuses every motion
        // resolution); it is a fixed joint.
        if (info.lower == info.upper)
            throw Error(formatLocation(source, 0, 0, field + " <limit>",
                                       "lower and upper are equal (" + std::to_string(info.lower) +
                                           "): the joint cannot move; make it type=\"fixed\""));
    }
    if (uj.limits)
        info.velocity = uj.limits->velocity;
    if (!std::isfinite(info.velocity) || info.velocity < 0.0)
        throw Error(formatLocation(source, 0, 0, field + " <limit velocity>", "must be a finite number >= 0"));
    // Traversal times divide by it: a zero speed limit would fail every run's metrics.
    if (uj.limits && info.velocity == 0.0)
        throw Error(formatLocation(source, 0, 0, field + " <limit velocity>",
                                   "is 0: the joint could never move; give its speed limit"));
    const auto acc = facts.acceleration.find(uj.name);
    info.accelerationFromUrdf = acc != facts.acceleration.end();
    info.acceleration = info.accelerationFromUrdf ? acc->second : kDefaultAccelerationPerVelocity * info.velocity;
    return info;
}

/// The joint above @p link (its origin, axis and type) into @p link; an actuated, non-mimic joint also becomes
/// a variable in @p joints. Mimic joints are recorded in @p mimics (link index -> master name) and resolved
/// once every joint is known.
void readParentJoint(const urdf::Joint &uj, Link &link, std::vector<JointInfo> &joints,
                     std::map<int, std::string> &mimics, int linkIndex, const XmlFacts &facts,
                     const std::string &source)
{
    const std::string field = "joint '" + uj.name + "'";
    link.jointName = uj.name;
    link.jointOrigin = toIsometry(uj.parent_to_joint_origin_transform);
    if (!isFinite(link.jointOrigin))
        throw Error(formatLocation(source, 0, 0, field + " origin", "not a finite pose"));
    const Eigen::Vector3d axis(uj.axis.x, uj.axis.y, uj.axis.z);
    switch (uj.type)
    {
        case urdf::Joint::FIXED:
            return;
        case urdf::Joint::REVOLUTE:
        case urdf::Joint::CONTINUOUS:
        case urdf::Joint::PRISMATIC:
            break;
        case urdf::Joint::FLOATING:
            throw Error(formatLocation(source, 0, 0, field,
                                       "floating joints are not supported (PathLab plans fixed-base robots; make the "
                                       "joint fixed)"));
        case urdf::Joint::PLANAR:
            throw Error(formatLocation(source, 0, 0, field, "planar joints are not supported"));
        default:
            throw Error(formatLocation(source, 0, 0, field, "unknown joint type"));
    }
    if (!axis.allFinite() || axis.norm() < 1e-12)
        throw Error(formatLocation(source, 0, 0, field + " axis", "must be a non-zero vector"));
    link.axis = axis.normalized();
    link.prismatic = uj.type == urdf::Joint::PRISMATIC;
    if (uj.mimic)
    {
        link.mimicMultiplier = uj.mimic->multiplier;
        link.mimicOffset = uj.mimic->offset;
        if (!std::isfinite(link.mimicMultiplier) || !std::isfinite(link.mimicOffset))
            throw Error(formatLocation(source, 0, 0, field + " <mimic>", "multiplier and offset must be finite"));
        mimics[linkIndex] = uj.mimic->joint_name;
        return;
    }
    link.joint = static_cast<int>(joints.size());
    joints.push_back(readJointInfo(uj, link.name, facts, source));
}

/// Points each mimic link at its master's variable, following mimics of mimics (multipliers and offsets
/// composed). @throws Error for an unknown master, a master that is fixed, or a cycle.
void resolveMimics(std::vector<Link> &links, const std::map<int, std::string> &mimics, const std::string &source)
{
    auto linkOfJoint = [&](const std::string &name)
    {
        for (std::size_t i = 0; i < links.size(); ++i)
            if (links[i].jointName == name)
                return static_cast<int>(i);
        return -1;
    };
    for (const auto &[linkIndex, masterName] : mimics)
    {
        Link &link = links[static_cast<std::size_t>(linkIndex)];
        const std::string field = "joint '" + link.jointName + "' <mimic>";
        double multiplier = link.mimicMultiplier;
        double offset = link.mimicOffset;
        std::string name = masterName;
        for (std::size_t hops = 0;; ++hops)
        {
            const int master = linkOfJoint(name);
            if (master < 0)
                throw Error(formatLocation(source, 0, 0, field, "names joint '" + name + "', which the URDF lacks"));
            const Link &m = links[static_cast<std::size_t>(master)];
            if (m.joint >= 0)
            {
                link.mimicOf = m.joint;
                break;
            }
            const auto next = mimics.find(master);
            if (next == mimics.end())
                throw Error(
                    formatLocation(source, 0, 0, field, "joint '" + name + "' is fixed; it cannot be mimicked"));
            if (hops > links.size())
                throw Error(formatLocation(source, 0, 0, field, "mimic joints form a cycle"));
            // value = multiplier * (m.multiplier * q + m.offset) + offset
            offset += multiplier * m.mimicOffset;
            multiplier *= m.mimicMultiplier;
            name = next->second;
        }
        link.mimicMultiplier = multiplier;
        link.mimicOffset = offset;
    }
}

/// The link's collision and visual elements (meshes read through the options).
void readLinkGeometry(const urdf::Link &ul, Link &link, const std::string &source, const UrdfLoadOptions &options)
{
    GeometryContext context{source, "link '" + ul.name + "' <collision>", &options, true};
    for (const auto &c : ul.collision_array)
        if (c)
            link.collision.push_back(toGeometry(c->geometry, c->origin, context));
    context.field = "link '" + ul.name + "' <visual>";
    context.collision = false;
    for (const auto &v : ul.visual_array)
    {
        if (!v || (!options.visualMeshes && v->geometry && v->geometry->type == urdf::Geometry::MESH))
            continue;
        LinkGeometry g = toGeometry(v->geometry, v->origin, context);
        if (v->material)
        {
            const urdf::Color &c = v->material->color;
            g.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
            g.hasMaterial = true;
        }
        link.visual.push_back(std::move(g));
    }
}

}  // namespace

RobotModel RobotModel::loadUrdfFile(const std::filesystem::path &path, const std::string &toolLink,
                                    const UrdfLoadOptions &options)
{
    const std::string source = path.string();
    std::error_code ec;
    // "cannot read URDF file: no such file", "...: is a directory", "...: not a regular file", size limit.
    const std::string text = readTextFile(path, "URDF file");
    RobotModel model = loadUrdfString(text, toolLink, source, options);
    model.urdfPath_ = std::filesystem::absolute(path, ec).lexically_normal();
    if (ec)
        model.urdfPath_ = path;
    return model;
}

RobotModel RobotModel::loadUrdfString(const std::string &xml, const std::string &toolLink,
                                      const std::string &sourceName, const UrdfLoadOptions &options)
{
    const std::string &source = sourceName;

    // 1. Well-formed XML, with TinyXML's line and column (urdfdom would only print "Error parsing XML").
    checkUrdfText(xml, source);
    TiXmlDocument document;
    document.Parse(xml.c_str());
    if (document.Error())
        throw Error(formatLocation(source, document.ErrorRow(), document.ErrorCol(), "",
                                   std::string("malformed XML: ") + document.ErrorDesc()));
    const TiXmlElement *robotXml = document.RootElement();
    if (!robotXml || robotXml->ValueStr() != "robot")
        throw Error(formatLocation(source, robotXml ? robotXml->Row() : 0, robotXml ? robotXml->Column() : 0, "",
                                   "not a URDF: the root element must be <robot>"));

    // 2. Our own checks with locations: numbers, limits; and the PathLab extension attribute.
    XmlFacts facts;
    scanUrdf(robotXml, source, facts);

    // 3. urdfdom builds the tree (and checks names, parents, cycles).
    urdf::ModelInterfaceSharedPtr urdfModel = parseWithUrdfdom(xml, source);
    urdf::LinkConstSharedPtr root = urdfModel->getRoot();
    if (!root)
        throw Error(formatLocation(source, 0, 0, "", "invalid URDF: no root link"));

    RobotModel model;
    model.name_ = urdfModel->getName();
    model.sourceName_ = source;

    // 4. Depth-first from the root, parents first; children in file order so joint numbering follows the
    //    file even for trees (urdfdom keeps them sorted by name).
    struct Pending
    {
        urdf::LinkConstSharedPtr link;
        int parent;
    };
    std::vector<Pending> stack{{root, -1}};
    auto orderOf = [&](const urdf::LinkSharedPtr &child)
    {
        const auto it = facts.jointOrder.find(child->parent_joint ? child->parent_joint->name : "");
        return it == facts.jointOrder.end() ? 0 : it->second;
    };
    std::map<int, std::string> mimics;
    while (!stack.empty())
    {
        Pending item = stack.back();
        stack.pop_back();
        const urdf::Link &ul = *item.link;
        const int index = static_cast<int>(model.links_.size());

        Link link;
        link.name = ul.name;
        link.parent = item.parent;
        if (item.parent >= 0)
            readParentJoint(*ul.parent_joint, link, model.joints_, mimics, index, facts, source);
        readLinkGeometry(ul, link, source, options);
        model.links_.push_back(std::move(link));

        // Push children in reverse file order so the first child in the file is visited first.
        std::vector<urdf::LinkSharedPtr> children = ul.child_links;
        std::sort(children.begin(), children.end(),
                  [&](const auto &a, const auto &b) { return orderOf(a) > orderOf(b); });
        for (const auto &child : children)
            stack.push_back({child, index});
    }
    resolveMimics(model.links_, mimics, source);

    model.setToolLink(toolLink.empty() ? model.links_.front().name : toolLink);
    return model;
}

void RobotModel::setToolLink(const std::string &toolLink)
{
    toolLink_ = linkIndex(toolLink);
    if (toolLink_ < 0)
    {
        std::string names;
        for (const auto &l : links_)
            names += (names.empty() ? "" : ", ") + l.name;
        throw Error(
            formatLocation(sourceName_, 0, 0, "", "tool link '" + toolLink + "' not found (links: " + names + ")"));
    }
    toolChain_.clear();
    for (int l = toolLink_; l >= 0; l = links_[static_cast<std::size_t>(l)].parent)
        toolChain_.push_back(l);
    std::reverse(toolChain_.begin(), toolChain_.end());
    buildKinematics();
}

RobotModel RobotModel::withToolLink(const std::string &link) const
{
    RobotModel out = *this;
    out.setToolLink(link);
    return out;
}

RobotModel RobotModel::restrictedTo(const std::vector<int> &variables, const std::vector<double> &configuration) const
{
    if (configuration.size() != joints_.size())
        throw Error(formatLocation(sourceName_, 0, 0, "",
                                   "restrictedTo: expected " + std::to_string(joints_.size()) + " joint values, got " +
                                       std::to_string(configuration.size())));
    std::vector<int> newIndex(joints_.size(), -1);
    for (int v : variables)
    {
        if (v < 0 || static_cast<std::size_t>(v) >= joints_.size())
            throw Error(formatLocation(sourceName_, 0, 0, "", "restrictedTo: no joint " + std::to_string(v)));
        newIndex[static_cast<std::size_t>(v)] = 0;
    }
    RobotModel out = *this;
    out.joints_.clear();
    for (std::size_t j = 0; j < joints_.size(); ++j)
        if (newIndex[j] >= 0)
        {
            newIndex[j] = static_cast<int>(out.joints_.size());
            out.joints_.push_back(joints_[j]);
        }
    for (Link &link : out.links_)
    {
        const int source = link.joint >= 0 ? link.joint : link.mimicOf;
        if (source < 0)
            continue;
        const auto s = static_cast<std::size_t>(source);
        if (newIndex[s] >= 0)
        {
            (link.joint >= 0 ? link.joint : link.mimicOf) = newIndex[s];
            continue;
        }
        // Frozen: the joint's motion at its value becomes part of the fixed origin.
        const double value =
            link.joint >= 0 ? configuration[s] : link.mimicMultiplier * configuration[s] + link.mimicOffset;
        Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
        if (link.prismatic)
            motion.translation() = link.axis * value;
        else
            motion.linear() = Eigen::AngleAxisd(value, link.axis).toRotationMatrix();
        link.jointOrigin = link.jointOrigin * motion;
        link.joint = -1;
        link.mimicOf = -1;
        link.frozen = true;
        link.frozenValue = value;
    }
    out.buildKinematics();
    return out;
}

std::vector<double> RobotModel::defaultConfiguration() const
{
    std::vector<double> q;
    q.reserve(joints_.size());
    for (const JointInfo &j : joints_)
        q.push_back(j.continuous || (j.lower <= 0.0 && 0.0 <= j.upper) ? 0.0 : 0.5 * (j.lower + j.upper));
    return q;
}

int RobotModel::linkIndex(const std::string &name) const
{
    for (std::size_t i = 0; i < links_.size(); ++i)
        if (links_[i].name == name)
            return static_cast<int>(i);
    return -1;
}

int RobotModel::jointIndex(const std::string &name) const
{
    for (std::size_t i = 0; i < joints_.size(); ++i)
        if (joints_[i].name == name)
            return static_cast<int>(i);
    return -1;
}

void RobotModel::buildKinematics()
{
    auto setMotion = [](FkStep &step, const Link &link)
    {
        step.joint = link.joint >= 0 ? link.joint : link.mimicOf;
        if (step.joint < 0)
        {
            step.motion = Motion::Fixed;
            return;
        }
        step.mimic = link.joint < 0;
        step.multiplier = link.mimicMultiplier;
        step.offset = link.mimicOffset;
        step.axis = link.axis;
        if (link.prismatic)
        {
            step.motion = Motion::Translate;
            return;
        }
        // Principal axes (the usual URDF case) get the two-column update; anything else Rodrigues.
        step.motion = Motion::RotAxis;
        for (int k = 0; k < 3; ++k)
        {
            if (std::abs(std::abs(link.axis[k]) - 1.0) < 1e-12)
            {
                step.motion = k == 0 ? Motion::RotX : k == 1 ? Motion::RotY : Motion::RotZ;
                step.sign = link.axis[k] > 0 ? 1.0 : -1.0;
            }
        }
    };
    auto setFixed = [](FkStep &step, const Eigen::Isometry3d &t)
    {
        step.rotation = t.linear();
        step.translation = t.translation();
        step.pureTranslation = (step.rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15;
        if (step.pureTranslation)
            step.rotation.setIdentity();
    };

    linkSteps_.assign(links_.size(), FkStep{});
    for (std::size_t i = 0; i < links_.size(); ++i)
    {
        setFixed(linkSteps_[i], links_[i].jointOrigin);
        setMotion(linkSteps_[i], links_[i]);
        linkSteps_[i].parent = links_[i].parent;
    }

    // The tool chain with fixed joints folded into the next actuated joint's origin: one fixed transform
    // and one motion per actuated joint, plus a final fixed transform to the tool frame.
    toolSteps_.clear();
    Eigen::Isometry3d folded = Eigen::Isometry3d::Identity();
    bool pending = false;
    for (std::size_t k = 1; k < toolChain_.size(); ++k)
    {
        const Link &link = links_[static_cast<std::size_t>(toolChain_[k])];
        folded = folded * link.jointOrigin;
        pending = true;
        if (link.joint >= 0 || link.mimicOf >= 0)
        {
            FkStep step;
            setFixed(step, folded);
            setMotion(step, link);
            toolSteps_.push_back(step);
            folded.setIdentity();
            pending = false;
        }
    }
    if (pending)
    {
        FkStep step;
        setFixed(step, folded);
        toolSteps_.push_back(step);
    }
    toolTranslatesOnly_ = std::all_of(toolSteps_.begin(), toolSteps_.end(),
                                      [](const FkStep &step) {
                                          return step.pureTranslation &&
                                                 (step.motion == Motion::Fixed || step.motion == Motion::Translate);
                                      });
}

inline void RobotModel::applyStep(const FkStep &step, const double *q, Eigen::Matrix3d &r, Eigen::Vector3d &t)
{
    t.noalias() += r * step.translation;
    if (!step.pureTranslation)
        r = r * step.rotation;
    switch (step.motion)
    {
        case Motion::Fixed:
            return;
        case Motion::RotX:
        case Motion::RotY:
        case Motion::RotZ:
        {
            // r * R_k(a) changes only the two columns orthogonal to axis k.
            const double a = step.sign * valueOf(step, q);
            const double c = std::cos(a);
            const double s = std::sin(a);
            const int i = step.motion == Motion::RotX ? 1 : step.motion == Motion::RotY ? 2 : 0;
            const int j = step.motion == Motion::RotX ? 2 : step.motion == Motion::RotY ? 0 : 1;
            const Eigen::Vector3d ci = r.col(i);
            const Eigen::Vector3d cj = r.col(j);
            r.col(i) = c * ci + s * cj;
            r.col(j) = c * cj - s * ci;
            return;
        }
        case Motion::RotAxis:
            r = r * Eigen::AngleAxisd(valueOf(step, q), step.axis).toRotationMatrix();
            return;
        case Motion::Translate:
            t.noalias() += r * (step.axis * valueOf(step, q));
            return;
    }
}

void RobotModel::linkPoses(const double *q, Eigen::Isometry3d *poses) const
{
    for (std::size_t i = 0; i < links_.size(); ++i)
    {
        const FkStep &step = linkSteps_[i];
        Eigen::Matrix3d r;
        Eigen::Vector3d t;
        if (step.parent < 0)
        {
            r.setIdentity();
            t.setZero();
        }
        else
        {
            const Eigen::Isometry3d &parent = poses[step.parent];
            r = parent.linear();
            t = parent.translation();
        }
        applyStep(step, q, r, t);
        poses[i].linear() = r;
        poses[i].translation() = t;
        poses[i].makeAffine();
    }
}

std::vector<Eigen::Isometry3d> RobotModel::linkPoses(const Eigen::VectorXd &q) const
{
    if (static_cast<std::size_t>(q.size()) != joints_.size())
        throw Error("RobotModel::linkPoses: expected " + std::to_string(joints_.size()) + " joint values, got " +
                    std::to_string(q.size()));
    std::vector<Eigen::Isometry3d> poses(links_.size());
    linkPoses(q.data(), poses.data());
    return poses;
}

Eigen::Isometry3d RobotModel::toolPose(const double *q) const
{
    Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (const FkStep &step : toolSteps_)
        applyStep(step, q, r, t);
    Eigen::Isometry3d pose;
    pose.linear() = r;
    pose.translation() = t;
    pose.makeAffine();
    return pose;
}

Eigen::Vector3d RobotModel::toolPosition(const double *q) const
{
    if (!toolTranslatesOnly_)
        return toolPose(q).translation();
    Eigen::Vector3d t = Eigen::Vector3d::Zero();
    for (const FkStep &step : toolSteps_)
    {
        t += step.translation;
        if (step.motion == Motion::Translate)
            t += step.axis * valueOf(step, q);
    }
    return t;
}

bool RobotModel::withinLimits(const double *q, double tolerance) const
{
    for (std::size_t i = 0; i < joints_.size(); ++i)
    {
        if (joints_[i].continuous)
        {
            if (!std::isfinite(q[i]))
                return false;
            continue;
        }
        // Written so that NaN fails.
        if (!(q[i] >= joints_[i].lower - tolerance && q[i] <= joints_[i].upper + tolerance))
            return false;
    }
    return true;
}

}  // namespace pathlab::core
