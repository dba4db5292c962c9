#include "pathlab/core/RobotModel.h"
#include "pathlab/core/SceneIO.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <string_view>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"

namespace pathlab::core
{

namespace
{

constexpr const char *kAccelerationAttribute = "pathlab:acceleration";

/// Attributes whose values are numbers (or lists of numbers) somewhere in URDF. They are checked before
/// urdfdom sees the text so a NaN, an infinity or a typo is reported with its line and column, which
/// urdfdom cannot do.
bool isNumericAttribute(const std::string &name)
{
    static const char *const kNames[] = {"xyz",
                                         "rpy",
                                         "size",
                                         "radius",
                                         "length",
                                         "lower",
                                         "upper",
                                         "velocity",
                                         "effort",
                                         "value",
                                         "ixx",
                                         "ixy",
                                         "ixz",
                                         "iyy",
                                         "iyz",
                                         "izz",
                                         "rgba",
                                         "damping",
                                         "friction",
                                         "k_position",
                                         "k_velocity",
                                         "soft_lower_limit",
                                         "soft_upper_limit",
                                         "rising",
                                         "falling",
                                         "multiplier",
                                         "offset",
                                         kAccelerationAttribute};
    return std::any_of(std::begin(kNames), std::end(kNames), [&](const char *n) { return name == n; });
}

std::string describe(const TiXmlElement *element, const std::string &context, const std::string &attribute)
{
    std::string field = context.empty() ? std::string() : context + " ";
    return field + "<" + element->ValueStr() + " " + attribute + ">";
}

/// Parses one number of an attribute value; false for anything that is not a plain finite number.
bool parseFinite(const std::string &token, double &value)
{
    const char *begin = token.c_str();
    char *end = nullptr;
    errno = 0;
    value = std::strtod(begin, &end);
    return end != begin && *end == '\0' && std::isfinite(value) && errno != ERANGE;
}

/// What the text scan learns that urdfdom does not keep.
struct XmlFacts
{
    std::map<std::string, int> jointOrder;       ///< joint name -> position in the file
    std::map<std::string, double> acceleration;  ///< joint name -> pathlab:acceleration
};

class XmlScanner
{
public:
    XmlScanner(const std::string &source, XmlFacts &facts) : source_(source), facts_(facts) {}

    /// Checks the URDF core (links, joints, materials). Other top-level elements (gazebo, transmission,
    /// ros2_control) have their own vocabularies and are left alone.
    void scanRobot(const TiXmlElement *robot)
    {
        for (const TiXmlElement *child = robot->FirstChildElement(); child; child = child->NextSiblingElement())
        {
            const std::string tag = child->ValueStr();
            if (tag == "link" || tag == "joint" || tag == "material")
                scan(child, "");
            if (tag == "joint")
            {
                const char *name = child->Attribute("name");
                scanJoint(child, "joint '" + std::string(name ? name : "") + "'", name ? name : "");
            }
        }
    }

private:
    void scan(const TiXmlElement *element, const std::string &context)
    {
        std::string here = context;
        const std::string tag = element->ValueStr();
        const char *name = element->Attribute("name");
        if (here.empty())
            here = tag + " '" + (name ? name : "") + "'";

        checkNumbers(element, here);
        if (tag == "mesh")
            fail(element, here, "mesh geometry is not supported; use box, cylinder or sphere primitives");
        for (const TiXmlElement *child = element->FirstChildElement(); child; child = child->NextSiblingElement())
            scan(child, here);
    }

    [[noreturn]] void fail(const TiXmlBase *node, const std::string &field, const std::string &what) const
    {
        throw Error(formatLocation(source_, node->Row(), node->Column(), field, what));
    }

    void checkNumbers(const TiXmlElement *element, const std::string &context) const
    {
        for (const TiXmlAttribute *a = element->FirstAttribute(); a; a = a->Next())
        {
            if (!isNumericAttribute(a->NameTStr()))
                continue;
            std::istringstream tokens(a->ValueStr());
            std::string token;
            int count = 0;
            while (tokens >> token)
            {
                double value = 0.0;
                ++count;
                if (!parseFinite(token, value))
                    fail(element, describe(element, context, a->NameTStr()), "'" + token + "' is not a finite number");
            }
            const std::string &name = a->NameTStr();
            const int expected = name == "xyz" || name == "rpy" || name == "size" ? 3 : name == "rgba" ? 4 : 1;
            if (count != expected)
                fail(element, describe(element, context, name),
                     "expected " + std::to_string(expected) + (expected == 1 ? " number" : " numbers") + ", got " +
                         std::to_string(count));
        }
    }

    void scanJoint(const TiXmlElement *joint, const std::string &context, const std::string &name)
    {
        facts_.jointOrder.emplace(name, static_cast<int>(facts_.jointOrder.size()));
        const char *type = joint->Attribute("type");
        const std::string jointType = type ? type : "";
        const TiXmlElement *limit = joint->FirstChildElement("limit");
        if ((jointType == "revolute" || jointType == "prismatic") && !limit)
            fail(joint, context, jointType + " joint has no <limit> (lower, upper, velocity and effort are required)");
        if (limit)
        {
            // urdfdom requires both on every <limit>; saying so here gives the line and the joint.
            for (const char *required : {"velocity", "effort"})
                if (!limit->Attribute(required))
                    fail(limit, context + " <limit>", std::string("missing attribute '") + required + "'");
            if (const char *acc = limit->Attribute(kAccelerationAttribute))
            {
                double value = 0.0;
                parseFinite(acc, value);  // finiteness already checked by checkNumbers
                if (value <= 0.0)
                    fail(limit, describe(limit, context, kAccelerationAttribute), "must be positive");
                facts_.acceleration[name] = value;
            }
        }
    }

    const std::string &source_;
    XmlFacts &facts_;
};

/// Collects urdfdom's console_bridge messages during one parse, so a failure becomes one Error line
/// instead of several lines on stderr. console_bridge's handler is process-wide, hence the mutex.
class ConsoleCapture : public console_bridge::OutputHandler
{
public:
    void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override
    {
        std::string line = text;
        while (!line.empty() && (line.back() == '\n' || line.back() == ' '))
            line.pop_back();
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
            errors.push_back(line);
        else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
            warnings.push_back(line);
    }
    std::vector<std::string> errors;
    std::vector<std::string> warnings;
};

std::mutex &consoleMutex()
{
    static std::mutex m;
    return m;
}

urdf::ModelInterfaceSharedPtr parseWithUrdfdom(const std::string &xml, const std::string &source)
{
    ConsoleCapture capture;
    urdf::ModelInterfaceSharedPtr model;
    std::string exceptionText;
    {
        std::lock_guard<std::mutex> lock(consoleMutex());
        console_bridge::useOutputHandler(&capture);
        try
        {
            model = urdf::parseURDF(xml);
        }
        catch (const std::exception &e)
        {
            exceptionText = e.what();
        }
        console_bridge::restorePreviousOutputHandler();
    }
    for (const auto &w : capture.warnings)
        log(LogLevel::Warning, source + ": urdfdom: " + w);
    if (!model)
    {
        // urdfdom reports from the innermost parser outwards ("joint limit: no effort", then which joint):
        // keep them all, in order, on one line.
        std::string why;
        for (const auto &e : capture.errors)
            if (why.find(e) == std::string::npos)
                why += (why.empty() ? "" : "; ") + e;
        if (why.empty())
            why = !exceptionText.empty() ? exceptionText : "urdfdom rejected the model";
        throw Error(formatLocation(source, 0, 0, "", "invalid URDF: " + why));
    }
    return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose &pose)
{
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    Eigen::Quaterniond q(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z);
    t.linear() = q.normalized().toRotationMatrix();
    t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
    return t;
}

bool isFinite(const Eigen::Isometry3d &t)
{
    return t.matrix().allFinite();
}

LinkGeometry toGeometry(const urdf::GeometrySharedPtr &geometry, const urdf::Pose &origin, const std::string &source,
                        const std::string &field)
{
    if (!geometry)
        throw Error(formatLocation(source, 0, 0, field, "has no geometry"));
    LinkGeometry out;
    out.origin = toIsometry(origin);
    switch (geometry->type)
    {
        case urdf::Geometry::BOX:
        {
            const auto &box = static_cast<const urdf::Box &>(*geometry);
            out.shape.type = ShapeType::Box;
            out.shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
            if (!(out.shape.size.minCoeff() > 0.0))
                throw Error(formatLocation(source, 0, 0, field + " box", "sizes must be positive"));
            break;
        }
        case urdf::Geometry::SPHERE:
            out.shape.type = ShapeType::Sphere;
            out.shape.radius = static_cast<const urdf::Sphere &>(*geometry).radius;
            if (!(out.shape.radius > 0.0))
                throw Error(formatLocation(source, 0, 0, field + " sphere", "radius must be positive"));
            break;
        case urdf::Geometry::CYLINDER:
        {
            const auto &cylinder = static_cast<const urdf::Cylinder &>(*geometry);
            out.shape.type = ShapeType::Cylinder;
            out.shape.radius = cylinder.radius;
            out.shape.length = cylinder.length;
            if (!(out.shape.radius > 0.0) || !(out.shape.length > 0.0))
                throw Error(formatLocation(source, 0, 0, field + " cylinder", "radius and length must be positive"));
            break;
        }
        default:
            throw Error(formatLocation(source, 0, 0, field,
                                       "mesh geometry is not supported; use box, cylinder or sphere primitives"));
    }
    if (!isFinite(out.origin))
        throw Error(formatLocation(source, 0, 0, field + " origin", "not a finite pose"));
    return out;
}

/// Refuses text TinyXML must not see: too large, or elements nested deeper than kMaxUrdfNesting (TinyXML
/// recurses once per level and would overflow the stack). Counts `<name ...>` opens and `</name>` closes,
/// skipping comments, CDATA, declarations and quoted attribute values; TinyXML then checks everything else.
void checkUrdfText(const std::string &xml, const std::string &source)
{
    if (xml.size() > kMaxUrdfBytes)
        throw Error(formatLocation(source, 0, 0, "",
                                   "URDF is too large (over " + std::to_string(kMaxUrdfBytes / (1024 * 1024)) +
                                       " MiB); refused"));
    int depth = 0;
    int line = 1;
    int column = 1;
    std::size_t i = 0;
    auto step = [&]
    {
        if (xml[i] == '\n')
        {
            ++line;
            column = 1;
        }
        else
            ++column;
        ++i;
    };
    auto skipPast = [&](std::string_view end)
    {
        while (i < xml.size() && xml.compare(i, end.size(), end) != 0)
            step();
        for (std::size_t k = 0; k < end.size() && i < xml.size(); ++k)
            step();
    };
    while (i < xml.size())
    {
        if (xml[i] != '<')
        {
            step();
            continue;
        }
        const int openLine = line;
        const int openColumn = column;
        if (xml.compare(i, 4, "<!--") == 0)
            skipPast("-->");
        else if (xml.compare(i, 9, "<![CDATA[") == 0)
            skipPast("]]>");
        else if (xml.compare(i, 2, "<?") == 0)
            skipPast("?>");
        else if (xml.compare(i, 2, "<!") == 0 || xml.compare(i, 2, "</") == 0)
        {
            const bool close = xml[i + 1] == '/';
            skipPast(">");
            if (close && depth > 0)
                --depth;
        }
        else
        {
            char quote = 0;
            char last = 0;
            step();
            while (i < xml.size() && (quote != 0 || xml[i] != '>'))
            {
                if (quote == 0 && (xml[i] == '"' || xml[i] == '\''))
                    quote = xml[i];
                else if (xml[i] == quote)
                    quote = 0;
                if (!std::isspace(static_cast<unsigned char>(xml[i])))
                    last = xml[i];
                step();
            }
            if (i < xml.size())
                step();
            if (last != '/' && ++depth > kMaxUrdfNesting)
                throw Error(formatLocation(source, openLine, openColumn, "",
                                           "elements nested deeper than " + std::to_string(kMaxUrdfNesting) +
                                               " levels; refused"));
        }
    }
}

}  // namespace

RobotModel RobotModel::loadUrdfFile(const std::filesystem::path &path, const std::string &toolLink)
{
    const std::string source = path.string();
    std::error_code ec;
    // "cannot read URDF file: no such file", "...: is a directory", "...: not a regular file", size limit.
    const std::string text = readTextFile(path, "URDF file");
    RobotModel model = loadUrdfString(text, toolLink, source);
    model.urdfPath_ = std::filesystem::absolute(path, ec).lexically_normal();
    if (ec)
        model.urdfPath_ = path;
    return model;
}

RobotModel RobotModel::loadUrdfString(const std::string &xml, const std::string &toolLink,
                                      const std::string &sourceName)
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

    // 2. Our own checks with locations: numbers, meshes, limits; and the PathLab extension attribute.
    XmlFacts facts;
    XmlScanner(source, facts).scanRobot(robotXml);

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
    while (!stack.empty())
    {
        Pending item = stack.back();
        stack.pop_back();
        const urdf::Link &ul = *item.link;

        Link link;
        link.name = ul.name;
        link.parent = item.parent;
        if (item.parent >= 0)
        {
            const urdf::JointSharedPtr &uj = ul.parent_joint;
            const std::string field = "joint '" + uj->name + "'";
            link.jointName = uj->name;
            link.jointOrigin = toIsometry(uj->parent_to_joint_origin_transform);
            if (!isFinite(link.jointOrigin))
                throw Error(formatLocation(source, 0, 0, field + " origin", "not a finite pose"));
            Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
            switch (uj->type)
            {
                case urdf::Joint::FIXED:
                    break;
                case urdf::Joint::REVOLUTE:
                case urdf::Joint::CONTINUOUS:
                case urdf::Joint::PRISMATIC:
                {
                    if (!axis.allFinite() || axis.norm() < 1e-12)
                        throw Error(formatLocation(source, 0, 0, field + " axis", "must be a non-zero vector"));
                    link.axis = axis.normalized();
                    link.prismatic = uj->type == urdf::Joint::PRISMATIC;
                    JointInfo info;
                    info.name = uj->name;
                    info.childLink = ul.name;
                    info.continuous = uj->type == urdf::Joint::CONTINUOUS;
                    if (info.continuous)
                    {
                        info.lower = -M_PI;
                        info.upper = M_PI;
                    }
                    else
                    {
                        if (!uj->limits)
                            throw Error(formatLocation(source, 0, 0, field, "has no <limit>"));
                        info.lower = uj->limits->lower;
                        info.upper = uj->limits->upper;
                        if (!std::isfinite(info.lower) || !std::isfinite(info.upper))
                            throw Error(formatLocation(source, 0, 0, field + " <limit>", "limits must be finite"));
                        if (info.lower > info.upper)
                            throw Error(formatLocation(source, 0, 0, field + " <limit>",
                                                       "lower (" + std::to_string(info.lower) + ") is above upper (" +
                                                           std::to_string(info.upper) + ")"));
                        // A joint that cannot move gives the state space no extent along it (OMPL then refuses
                        // every motion resolution); it is a fixed joint.
                        if (info.lower == info.upper)
                            throw Error(formatLocation(source, 0, 0, field + " <limit>",
                                                       "lower and upper are equal (" + std::to_string(info.lower) +
                                                           "): the joint cannot move; make it type=\"fixed\""));
                    }
                    if (uj->limits)
                        info.velocity = uj->limits->velocity;
                    if (!std::isfinite(info.velocity) || info.velocity < 0.0)
                        throw Error(
                            formatLocation(source, 0, 0, field + " <limit velocity>", "must be a finite number >= 0"));
                    // Traversal times divide by it: a zero speed limit would fail every run's metrics.
                    if (uj->limits && info.velocity == 0.0)
                        throw Error(formatLocation(source, 0, 0, field + " <limit velocity>",
                                                   "is 0: the joint could never move; give its speed limit"));
                    const auto acc = facts.acceleration.find(uj->name);
                    info.accelerationFromUrdf = acc != facts.acceleration.end();
                    info.acceleration =
                        info.accelerationFromUrdf ? acc->second : kDefaultAccelerationPerVelocity * info.velocity;
                    link.joint = static_cast<int>(model.joints_.size());
                    model.joints_.push_back(std::move(info));
                    break;
                }
                case urdf::Joint::FLOATING:
                    throw Error(formatLocation(source, 0, 0, field, "floating joints are not supported"));
                case urdf::Joint::PLANAR:
                    throw Error(formatLocation(source, 0, 0, field, "planar joints are not supported"));
                default:
                    throw Error(formatLocation(source, 0, 0, field, "unknown joint type"));
            }
        }

        const std::string linkField = "link '" + ul.name + "'";
        for (const auto &c : ul.collision_array)
            if (c)
                link.collision.push_back(toGeometry(c->geometry, c->origin, source, linkField + " <collision>"));
        for (const auto &v : ul.visual_array)
        {
            if (!v)
                continue;
            LinkGeometry g = toGeometry(v->geometry, v->origin, source, linkField + " <visual>");
            if (v->material)
            {
                const urdf::Color &c = v->material->color;
                g.rgba = Eigen::Vector4f(c.r, c.g, c.b, c.a);
            }
            link.visual.push_back(std::move(g));
        }

        const int index = static_cast<int>(model.links_.size());
        model.links_.push_back(std::move(link));

        // Push children in reverse file order so the first child in the file is visited first.
        std::vector<urdf::LinkSharedPtr> children = ul.child_links;
        std::sort(children.begin(), children.end(),
                  [&](const auto &a, const auto &b) { return orderOf(a) > orderOf(b); });
        for (const auto &child : children)
            stack.push_back({child, index});
    }

    model.toolLink_ = model.linkIndex(toolLink);
    if (model.toolLink_ < 0)
    {
        std::string names;
        for (const auto &l : model.links_)
            names += (names.empty() ? "" : ", ") + l.name;
        throw Error(formatLocation(source, 0, 0, "", "tool link '" + toolLink + "' not found (links: " + names + ")"));
    }
    for (int l = model.toolLink_; l >= 0; l = model.links_[static_cast<std::size_t>(l)].parent)
        model.toolChain_.push_back(l);
    std::reverse(model.toolChain_.begin(), model.toolChain_.end());

    model.buildKinematics();
    return model;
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
        step.joint = link.joint;
        if (link.joint < 0)
        {
            step.motion = Motion::Fixed;
            return;
        }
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
        if (link.joint >= 0)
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
            const double a = step.sign * q[step.joint];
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
            r = r * Eigen::AngleAxisd(q[step.joint], step.axis).toRotationMatrix();
            return;
        case Motion::Translate:
            t.noalias() += r * (step.axis * q[step.joint]);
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
            t += step.axis * q[step.joint];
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
