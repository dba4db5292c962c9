#include "pathlab/core/RunEnvironment.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <array>
#include <cctype>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <thread>

#include <ompl/config.h>

#include "TextHelpers.h"

// Set for this file by core/CMakeLists.txt; the fallbacks keep a build outside it compiling.
#ifndef PATHLAB_VERSION
#define PATHLAB_VERSION "unknown"
#endif
#ifndef PATHLAB_OMPL_PACKAGE_VERSION
#define PATHLAB_OMPL_PACKAGE_VERSION ""
#endif

namespace pathlab::core
{

namespace
{

#define PATHLAB_STRINGIFY_(x) #x
#define PATHLAB_STRINGIFY(x) PATHLAB_STRINGIFY_(x)
constexpr const char *kOmplVersionNumbers = PATHLAB_STRINGIFY(OMPL_MAJOR_VERSION) "." PATHLAB_STRINGIFY(
    OMPL_MINOR_VERSION) "." PATHLAB_STRINGIFY(OMPL_PATCH_VERSION);

std::string readFile(const char *path)
{
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

/// The value after the first "key<spaces/tabs>:" line of @p text, trimmed; empty when there is none.
std::string fieldValue(std::string_view text, std::string_view key)
{
    std::size_t at = 0;
    while (at < text.size())
    {
        std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos)
            end = text.size();
        const std::string_view line = text.substr(at, end - at);
        if (const std::size_t colon = line.find(':');
            colon != std::string_view::npos && detail::trim(line.substr(0, colon)) == key)
            return detail::trim(line.substr(colon + 1));
        at = end + 1;
    }
    return {};
}

std::string formatted(const char *format, double value)
{
    std::array<char, 64> text{};
    std::snprintf(text.data(), text.size(), format, value);
    return text.data();
}

}  // namespace

OmplVersionInfo resolveOmplVersion(std::string_view compiledIn, std::string_view packageVersion,
                                   const std::function<std::string()> &pkgConfig, std::string_view numbers)
{
    if (std::string v = detail::trim(compiledIn); !v.empty())
        return {v, "ompl/config.h OMPL_VERSION"};
    if (std::string v = detail::trim(packageVersion); !v.empty())
        return {v, "OMPL's CMake package"};
    if (pkgConfig)
        if (std::string v = detail::trim(pkgConfig()); !v.empty())
            return {v, "pkg-config"};
    return {detail::trim(numbers), "ompl/config.h numbers"};
}

const OmplVersionInfo &omplVersion()
{
    static const OmplVersionInfo version = resolveOmplVersion(
        OMPL_VERSION, PATHLAB_OMPL_PACKAGE_VERSION, [] { return pkgConfigModversion("ompl"); }, kOmplVersionNumbers);
    return version;
}

std::string pkgConfigModversion(const std::string &package)
{
    // The package name goes into a shell command: accept only what pkg-config names are made of.
    for (char c : package)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' || c == '+'))
            return {};
    FILE *pipe = ::popen(("pkg-config --modversion " + package + " 2>/dev/null").c_str(), "r");
    if (pipe == nullptr)
        return {};
    std::string out;
    std::array<char, 256> buffer{};
    while (std::fgets(buffer.data(), buffer.size(), pipe))
        out += buffer.data();
    const int status = ::pclose(pipe);
    if (status != 0)
        return {};
    return detail::trim(out);
}

std::string pathlabVersion()
{
    return PATHLAB_VERSION;
}

MachineInfo parseMachineInfo(std::string_view cpuinfo, std::string_view meminfo)
{
    MachineInfo m;
    for (const char *key : {"model name", "Hardware", "Processor", "cpu model"})
        if (m.cpuModel = fieldValue(cpuinfo, key); !m.cpuModel.empty())
            break;
    if (m.cpuModel.empty())
        m.cpuModel = "unknown CPU";
    for (std::size_t at = 0; at < cpuinfo.size();)
    {
        std::size_t end = cpuinfo.find('\n', at);
        if (end == std::string_view::npos)
            end = cpuinfo.size();
        const std::string_view line = cpuinfo.substr(at, end - at);
        if (const std::size_t colon = line.find(':');
            colon != std::string_view::npos && detail::trim(line.substr(0, colon)) == "processor")
            ++m.logicalCores;
        at = end + 1;
    }
    // "MemTotal:       24684544 kB"
    const std::string total = fieldValue(meminfo, "MemTotal");
    if (const auto kb = detail::parseDouble(total.substr(0, total.find(' '))))
        m.memoryMiB = *kb / 1024.0;
    return m;
}

MachineInfo machineInfo()
{
    MachineInfo m = parseMachineInfo(readFile("/proc/cpuinfo"), readFile("/proc/meminfo"));
    if (m.logicalCores == 0)
        m.logicalCores = std::thread::hardware_concurrency();
    std::array<char, 256> host{};
    if (::gethostname(host.data(), host.size() - 1) == 0)
        m.hostname = host.data();
    if (struct utsname u{}; ::uname(&u) == 0)
        m.kernel = std::string(u.sysname) + " " + u.release;
    return m;
}

std::vector<std::string> logHeaderLines()
{
    const MachineInfo m = machineInfo();
    return {"OMPL version " + omplVersion().version, "PathLab version " + pathlabVersion(),
            "Machine " + (m.hostname.empty() ? std::string("unknown") : m.hostname) + ": " + m.cpuModel + ", " +
                std::to_string(m.logicalCores) + " logical cores, " + formatted("%.1f", m.memoryMiB / 1024.0) +
                " GiB memory" + (m.kernel.empty() ? "" : ", " + m.kernel)};
}

std::vector<ExperimentProperty> experimentProperties()
{
    const MachineInfo m = machineInfo();
    return {{"pathlab_version", "STRING", pathlabVersion()},
            {"ompl_version", "STRING", omplVersion().version},
            {"cpu_model", "STRING", m.cpuModel},
            {"logical_cores", "INTEGER", std::to_string(m.logicalCores)},
            {"memory_mib", "REAL", formatted("%.0f", m.memoryMiB)},
            {"kernel", "STRING", m.kernel}};
}

std::string withOmplVersionLine(std::string log)
{
    // OMPL writes "OMPL version " << OMPL_VERSION << std::endl first; blank, only the trailing space is left.
    static constexpr std::string_view kPrefix = "OMPL version";
    if (log.compare(0, kPrefix.size(), kPrefix) != 0)
        return log;
    const std::size_t end = log.find('\n');
    const std::string_view rest = std::string_view(log).substr(kPrefix.size(), end - kPrefix.size());
    if (!detail::trim(rest).empty())
        return log;
    log.replace(0, end == std::string::npos ? log.size() : end, "OMPL version " + omplVersion().version);
    return log;
}

}  // namespace pathlab::core
