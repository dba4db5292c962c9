// Fixture: a shared library that is not a PathLab plugin (no pathlab_planner_plugin of its own), though it
// depends on pathlab_planners, whose entry point is therefore reachable through its dlopen() handle.
#include "pathlab/planners/GridAStar.h"

extern "C" __attribute__((visibility("default"))) int not_a_plugin_grid_width()
{
    pathlab::planners::GridAStar grid(3, 1, {0, 0, 0});
    return grid.getWidth();
}
