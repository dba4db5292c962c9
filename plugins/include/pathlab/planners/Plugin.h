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

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>

/// Bumped whenever PathlabPlannerEntry or PathlabPlannerPlugin change layout or meaning.
#define PATHLAB_PLUGIN_ABI_VERSION 1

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
    };

/// Name of the entry point a plugin exports, for dlsym().
#define PATHLAB_PLUGIN_ENTRY_POINT "pathlab_planner_plugin"

    /// Signature of the entry point.
    typedef const PathlabPlannerPlugin *(*PathlabPlannerPluginFunction)();

    /// The entry point of the pathlab_planners library itself (programs that link it may call it directly).
    const PathlabPlannerPlugin *pathlab_planner_plugin();
}
