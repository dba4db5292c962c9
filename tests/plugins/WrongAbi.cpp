// Fixture: a well-formed plugin table, but built for an ABI version this PathLab does not speak. The loader
// must reject it from abiVersion alone, before it reads any other field (which may mean something else).
#include "pathlab/planners/Plugin.h"

namespace
{

ompl::base::PlannerPtr allocateNothing(const ompl::base::SpaceInformationPtr &)
{
    return nullptr;
}

const PathlabPlannerEntry kPlanners[] = {{"WrongAbiPlanner", "must never be registered", &allocateNothing}};

const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION + 1, "wrong_abi", "0.0.1", 1, kPlanners,
                                      PATHLAB_PLUGIN_OMPL_VERSION};

}  // namespace

extern "C" __attribute__((visibility("default"))) const PathlabPlannerPlugin *pathlab_planner_plugin()
{
    return &kPlugin;
}
