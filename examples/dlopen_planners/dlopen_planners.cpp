// Loads the pathlab_planners library with dlopen(), reads its planner table through the extern "C" entry
// point, and allocates each planner by name to solve a 2D problem (the unit square with a box in the middle).
//
// Usage: dlopen_planners [path/to/libpathlab_planners.so]
// Without an argument it loads the library of the PathLab package it was built against: by its soname
// (libpathlab_planners.so.0) when the package is installed to a standard prefix, else by its full path.
// Exit status: 0 when the table is readable, every planner is allocated, and every planner that needs nothing
// beyond OMPL solves the problem with a path that passes PathGeometric::check(); 1 otherwise; 2 on bad usage.
#include <dlfcn.h>

#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <pathlab/planners/Plugin.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{

bool isFree(const ob::State *state)
{
    const auto *s = state->as<ob::RealVectorStateSpace::StateType>();
    const double x = s->values[0], y = s->values[1];
    return !(x >= 0.4 && x <= 0.6 && y >= 0.2 && y <= 0.8);
}

// What a planner needs that cannot be handed over through the C table, or nullptr: workspace planners plan over
// the tool point and need a ToolKinematics, BezierPaper evaluates the control points it is given; a host sets
// them with setToolKinematics() and setControlPoints() after linking the library.
const char *needsCppSetup(const char *name)
{
    if (std::strcmp(name, "WorkspaceAStar") == 0)
        return "a ToolKinematics";
    if (std::strcmp(name, "BezierPaper") == 0)
        return "control points";
    return nullptr;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc > 2)
    {
        std::fprintf(stderr, "usage: %s [path/to/libpathlab_planners.so]\n", argv[0]);
        return 2;
    }
    const std::string library = argc == 2 ? argv[1] : PATHLAB_PLANNERS_LIBRARY;
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl::RNG::setSeed(1);

    // RTLD_NOW: unresolved symbols are reported here, not in the middle of a plan.
    void *handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle)
    {
        std::fprintf(stderr, "dlopen failed: %s\n", dlerror());
        return 1;
    }
    auto entry = reinterpret_cast<PathlabPlannerPluginFunction>(dlsym(handle, PATHLAB_PLUGIN_ENTRY_POINT));
    if (!entry)
    {
        std::fprintf(stderr, "%s has no %s entry point\n", library.c_str(), PATHLAB_PLUGIN_ENTRY_POINT);
        return 1;
    }
    const PathlabPlannerPlugin *plugin = entry();
    // Check the version before reading anything else: another ABI may lay the table out differently.
    if (!plugin || plugin->abiVersion != PATHLAB_PLUGIN_ABI_VERSION)
    {
        std::fprintf(stderr, "%s: plugin ABI version %d, this program needs %d\n", library.c_str(),
                     plugin ? plugin->abiVersion : -1, PATHLAB_PLUGIN_ABI_VERSION);
        return 1;
    }
    std::printf("%s %s (ABI %d) from %s: %d planners\n", plugin->pluginName, plugin->version, plugin->abiVersion,
                library.c_str(), plugin->plannerCount);
    for (int i = 0; i < plugin->plannerCount; ++i)
        std::printf("  %-16s %s\n", plugin->planners[i].name, plugin->planners[i].description);

    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    og::SimpleSetup ss(space);
    ss.setStateValidityChecker(isFree);
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.1;
    start[1] = 0.5;
    goal[0] = 0.9;
    goal[1] = 0.5;
    ss.setStartAndGoalStates(start, goal);

    bool ok = plugin->plannerCount > 0;
    for (int i = 0; i < plugin->plannerCount; ++i)
    {
        const PathlabPlannerEntry &planner = plugin->planners[i];
        ob::PlannerPtr allocated = planner.allocate(ss.getSpaceInformation());
        if (!allocated)
        {
            std::printf("%-16s could not be allocated\n", planner.name);
            ok = false;
            continue;
        }
        if (const char *need = needsCppSetup(planner.name))
        {
            std::printf("%-16s allocated (%zu parameters); solving needs %s, skipped\n", planner.name,
                        allocated->params().size(), need);
            continue;
        }
        ss.clear();
        ss.setPlanner(allocated);
        ob::PlannerStatus status = ss.solve(ob::timedPlannerTerminationCondition(5.0));
        const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
        const bool valid = exact && ss.getSolutionPath().check();
        std::printf("%-16s %-16s time %.6f s, length %.4f, path check %s\n", planner.name, status.asString().c_str(),
                    ss.getLastPlanComputationTime(), exact ? ss.getSolutionPath().length() : 0.0,
                    valid ? "passed" : "FAILED");
        ok = ok && valid;
    }
    // The library stays loaded until exit: the planners' code must outlive every planner, and SimpleSetup
    // still holds the last one.
    return ok ? 0 : 1;
}
