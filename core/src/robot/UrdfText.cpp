#include "UrdfText.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>
#include <string_view>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"
#include "pathlab/core/RobotModel.h"

namespace pathlab::core::detail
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
                                         "scale",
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
            const int expected = name == "xyz" || name == "rpy" || name == "size" || name == "scale" ? 3 :
                                 name == "rgba"                                                      ? 4 :
                                                                                                       1;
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

}  // namespace

void scanUrdf(const TiXmlElement *robot, const std::string &source, XmlFacts &facts)
{
    XmlScanner(source, facts).scanRobot(robot);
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

}  // namespace pathlab::core::detail
