// The plugin entry point of pathlab_planners: the same table a third-party plugin exports.
#include "pathlab/planners/Plugin.h"

#include "pathlab/planners/Export.h"

namespace {

const PathlabPlannerEntry kPlanners[] = {
    {nullptr, nullptr, nullptr},  // filled as the planners land (issue 3)
};

const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "pathlab_planners", "0.1.0", 0, kPlanners};

}  // namespace

extern "C" PATHLAB_PLANNERS_EXPORT const PathlabPlannerPlugin *pathlab_planner_plugin()
{
    return &kPlugin;
}
