// The plugin entry point of pathlab_planners: the same table a third-party plugin exports, so PathLab
// registers its own planners through exactly the path a run-time plugin takes.
#include <exception>

#include <ompl/util/Console.h>

#include "pathlab/planners/AStar.h"
#include "pathlab/planners/Bezier.h"
#include "pathlab/planners/BezierPaper.h"
#include "pathlab/planners/Export.h"
#include "pathlab/planners/Plugin.h"
#include "pathlab/planners/WorkspaceAStar.h"

namespace
{

namespace ob = ompl::base;
namespace pp = pathlab::planners;

// The allocators are called through a C function pointer, and a C function pointer is no place for an exception to
// unwind through (the ABI is C++ all the same: Plugin.h says what host and plugin must share). A planner constructor can throw
// (a null SpaceInformation, std::bad_alloc, an ompl::Exception from a space that is not set up), so every
// allocator catches, logs through OMPL's output handler (which the host may have redirected) and returns
// nullptr, which the host reports as "could not be allocated".
template <class P>
ob::PlannerPtr allocatePlanner(const ob::SpaceInformationPtr &si) noexcept
{
    try
    {
        if (!si)
        {
            OMPL_ERROR("pathlab_planners: cannot allocate a planner without a SpaceInformation");
            return nullptr;
        }
        return std::make_shared<P>(si);
    }
    catch (const std::exception &e)
    {
        OMPL_ERROR("pathlab_planners: allocating a planner failed: %s", e.what());
    }
    catch (...)
    {
        OMPL_ERROR("pathlab_planners: allocating a planner failed with an unknown exception");
    }
    return nullptr;
}

const PathlabPlannerEntry kPlanners[] = {
    {"AStar", "Lattice A* (any-angle Theta* by default) over real-vector and SO2 spaces", &allocatePlanner<pp::AStar>},
    {"WorkspaceAStar", "The paper's A* over the tool point's workspace grid (needs ToolKinematics)",
     &allocatePlanner<pp::WorkspaceAStar>},
    {"Bezier", "Smooth collision-free Bezier paths (a shaped curve, or C2 splines around waypoints)",
     &allocatePlanner<pp::Bezier>},
    {"BezierPaper", "The paper's Bezier method on the scene's control points (fails honestly if the curve collides)",
     &allocatePlanner<pp::BezierPaper>},
};

constexpr int kPlannerCount = static_cast<int>(sizeof(kPlanners) / sizeof(kPlanners[0]));

const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "pathlab_planners", "0.1.0", kPlannerCount, kPlanners,
                                      PATHLAB_PLUGIN_OMPL_VERSION};

}  // namespace

extern "C" PATHLAB_PLANNERS_EXPORT const PathlabPlannerPlugin *pathlab_planner_plugin()
{
    return &kPlugin;
}
