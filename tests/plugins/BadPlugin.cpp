// Fixture: plugins that break Plugin.h's rules in the ways a careless or hostile plugin could (issue 16, item 4).
// One source, one variant per library (BAD_PLUGIN_VARIANT): the loader must report each and skip it, never crash,
// abort or run with it.
#include <stdexcept>

#include "pathlab/planners/Plugin.h"

namespace
{

#define BAD_PLUGIN_NULL_TABLE 1
#define BAD_PLUGIN_THROWING_ENTRY 2
#define BAD_PLUGIN_THROWING_ALLOCATOR 3
#define BAD_PLUGIN_ESCAPE_NAME 4

[[maybe_unused]] ompl::base::PlannerPtr allocateNothing(const ompl::base::SpaceInformationPtr &)
{
    return nullptr;
}

[[maybe_unused]] ompl::base::PlannerPtr allocateThrowing(const ompl::base::SpaceInformationPtr &)
{
    throw std::runtime_error("allocator exploded");
}

#if BAD_PLUGIN_VARIANT == BAD_PLUGIN_NULL_TABLE
// A million planners and no list: reading it would crash.
const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "null_table", "1.0", 1000000, nullptr,
                                      PATHLAB_PLUGIN_OMPL_VERSION};
#elif BAD_PLUGIN_VARIANT == BAD_PLUGIN_THROWING_ALLOCATOR
const PathlabPlannerEntry kPlanners[] = {{"ThrowingPlanner", "allocator throws", &allocateThrowing}};
const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "throwing_allocator", "1.0", 1, kPlanners,
                                      PATHLAB_PLUGIN_OMPL_VERSION};
#elif BAD_PLUGIN_VARIANT == BAD_PLUGIN_ESCAPE_NAME
const PathlabPlannerEntry kPlanners[] = {{"Evil\x1b[31m", "a name with a terminal escape", &allocateNothing}};
const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "escape_name", "1.0", 1, kPlanners,
                                      PATHLAB_PLUGIN_OMPL_VERSION};
#else
const PathlabPlannerEntry kPlanners[] = {{"NeverRegistered", "", &allocateNothing}};
const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "throwing_entry", "1.0", 1, kPlanners,
                                      PATHLAB_PLUGIN_OMPL_VERSION};
#endif

}  // namespace

extern "C" __attribute__((visibility("default"))) const PathlabPlannerPlugin *pathlab_planner_plugin()
{
#if BAD_PLUGIN_VARIANT == BAD_PLUGIN_THROWING_ENTRY
    if (kPlugin.plannerCount > 0)
        throw std::runtime_error("entry point exploded");
#endif
    return &kPlugin;
}
