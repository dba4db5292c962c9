#pragma once
/// @file
/// Run-time plugin interface: a shared library that exports `pathlab_planner_plugin()` adds planners to
/// PathLab (or any OMPL program) without rebuilding it.
///
/// Rules for a plugin (plugins/README.md shows a complete one):
/// - the table and its strings have static storage: hosts keep pointers into them while the library is
///   loaded (PathLab never unloads a plugin);
/// - hosts read `abiVersion` first and nothing else when it differs from theirs, so later versions may
///   change every other field;
/// - allocators never throw: a C function pointer is no place for an exception to unwind through.
///
/// What the ABI really is: the entry point and the tables are `extern "C"` (no name mangling, C layout), but an
/// allocator takes and returns `std::shared_ptr` of OMPL classes, and the planner it returns is a C++ object whose
/// virtual functions the host calls. So a plugin and its host must agree on the C++ ABI: the same compiler family
/// and C++ standard library ABI (GCC or Clang with libstdc++'s C++11 ABI on Linux, as Debian builds them), and the
/// same OMPL, down to the version (OMPL's class layouts change between releases). A host that is not a C++ program
/// cannot use a plugin. The descriptor records the OMPL version the plugin was built against (`omplVersion`), and
/// PathLab's loader refuses a plugin whose OMPL is not its own, with a message naming both versions.

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/config.h>

/// Bumped whenever PathlabPlannerEntry or PathlabPlannerPlugin change layout or meaning (2: `omplVersion`).
#define PATHLAB_PLUGIN_ABI_VERSION 2

/// The OMPL version a plugin is being built against, as PathlabPlannerPlugin::omplVersion records it:
/// major · 1000000 + minor · 1000 + patch (OMPL's OMPL_VERSION_VALUE; 1005002 for OMPL 1.5.2).
#define PATHLAB_PLUGIN_OMPL_VERSION OMPL_VERSION_VALUE

extern "C"
{
    /// Allocates a planner for a space. Must not throw across the library boundary: return nullptr on failure.
    typedef ompl::base::PlannerPtr (*PathlabPlannerAllocator)(const ompl::base::SpaceInformationPtr &si);

    /// One planner a plugin offers.
    struct PathlabPlannerEntry
    {
        const char *name;         ///< Unique planner name, as OMPL names its planners ("AStar").
        const char *description;  ///< One line for listings.
        PathlabPlannerAllocator allocate;
    };

    /// What a plugin library describes about itself.
    struct PathlabPlannerPlugin
    {
        int abiVersion;  ///< PATHLAB_PLUGIN_ABI_VERSION the plugin was built with.
        const char *pluginName;
        const char *version;
        int plannerCount;
        const PathlabPlannerEntry *planners;
        int omplVersion;  ///< PATHLAB_PLUGIN_OMPL_VERSION the plugin was built with; hosts refuse another.
    };

/// Name of the entry point a plugin exports, for dlsym().
#define PATHLAB_PLUGIN_ENTRY_POINT "pathlab_planner_plugin"

    /// Signature of the entry point.
    typedef const PathlabPlannerPlugin *(*PathlabPlannerPluginFunction)();

    /// The entry point of the pathlab_planners library itself (programs that link it may call it directly).
    const PathlabPlannerPlugin *pathlab_planner_plugin();
}
