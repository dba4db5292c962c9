#pragma once
/// @file
/// Where a comparison ran, for its logs' header lines: the installed OMPL's version (Debian's compiled-in
/// OMPL_VERSION string is blank, so OMPL's own log writer prints "OMPL version " and ompl_benchmark_statistics
/// records the version as "OMPL version"), PathLab's version, and the machine (CPU model, cores, memory).

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace pathlab::core
{

/// A version and where it was read.
struct OmplVersionInfo
{
    std::string version;  ///< "1.5.2"; never empty
    std::string
        source;  ///< "ompl/config.h OMPL_VERSION", "OMPL's CMake package", "pkg-config", "ompl/config.h numbers"
};

/// The installed OMPL's version: ompl/config.h's OMPL_VERSION when it is not blank; else the version OMPL's CMake
/// package (omplConfig.cmake's OMPL_VERSION, or omplConfigVersion.cmake's) gave at PathLab's configure time, baked
/// in as a compile definition; else `pkg-config --modversion ompl` at run time; else config.h's
/// OMPL_MAJOR_VERSION.OMPL_MINOR_VERSION.OMPL_PATCH_VERSION. Computed once per process.
const OmplVersionInfo &omplVersion();

/// The rule of omplVersion() on given inputs: the first non-blank of @p compiledIn, @p packageVersion and
/// @p pkgConfig() (called only when needed), else @p numbers. Leading and trailing white space is dropped.
OmplVersionInfo resolveOmplVersion(std::string_view compiledIn, std::string_view packageVersion,
                                   const std::function<std::string()> &pkgConfig, std::string_view numbers);

/// `pkg-config --modversion PACKAGE`, trimmed; empty when pkg-config is missing or does not know the package.
std::string pkgConfigModversion(const std::string &package);

/// PathLab's version (the CMake project's, "0.1.0").
std::string pathlabVersion();

/// The machine a comparison ran on.
struct MachineInfo
{
    std::string hostname;
    std::string cpuModel;  ///< /proc/cpuinfo's "model name" (or "Hardware", "Processor"); "unknown CPU" otherwise
    unsigned int logicalCores = 0;  ///< processors listed in /proc/cpuinfo (else std::thread::hardware_concurrency)
    double memoryMiB = 0.0;         ///< /proc/meminfo's MemTotal
    std::string kernel;             ///< uname: "Linux 6.1.0-18-amd64"
};

/// This machine. Fields it cannot read stay empty or 0.
MachineInfo machineInfo();
/// CPU model, logical cores and memory from the texts of /proc/cpuinfo and /proc/meminfo.
MachineInfo parseMachineInfo(std::string_view cpuinfo, std::string_view meminfo);

/// The header lines for a log, without newlines:
/// ```
/// OMPL version 1.5.2
/// PathLab version 0.1.0
/// Machine vm: Intel(R) Xeon(R) CPU @ 2.20GHz, 2 logical cores, 23.5 GiB memory, Linux 6.1.0-18-amd64
/// ```
/// The first is word for word the first line of OMPL's own logs, which ompl_benchmark_statistics reads.
std::vector<std::string> logHeaderLines();

/// One experiment property for ompl::tools::Benchmark::addExperimentParameter(name, type, value): OMPL writes them
/// into the log's "N experiment properties" block and ompl_benchmark_statistics adds each as a column of its
/// experiments table (so names have no spaces).
struct ExperimentProperty
{
    std::string name;   ///< "pathlab_version"
    std::string type;   ///< "STRING", "INTEGER" or "REAL"
    std::string value;  ///< "0.1.0"
};
/// pathlab_version, ompl_version, cpu_model, logical_cores, memory_mib, kernel.
std::vector<ExperimentProperty> experimentProperties();

/// @p log (the text of an OMPL benchmark log) with a blank first "OMPL version" line filled in with
/// omplVersion(); any other text is returned as it is.
std::string withOmplVersionLine(std::string log);

}  // namespace pathlab::core
