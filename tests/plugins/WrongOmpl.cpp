// Fixture: a plugin of this ABI version, but built against another OMPL (the descriptor says 1.6.2). Its planners
// would be objects of another OMPL's classes: the loader must refuse it, naming both versions.
#include "pathlab/planners/Plugin.h"

namespace
{

ompl::base::PlannerPtr allocateNothing(const ompl::base::SpaceInformationPtr &)
{
    return nullptr;
}

const PathlabPlannerEntry kPlanners[] = {{"WrongOmplPlanner", "must never be registered", &allocateNothing}};

const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "wrong_ompl", "0.0.1", 1, kPlanners, 1006002};

}  // namespace

extern "C" __attribute__((visibility("default"))) const PathlabPlannerPlugin *pathlab_planner_plugin()
{
    return &kPlugin;
}
