// Uses the installed pathlab::core and pathlab::planners: loads the 5250's URDF, runs forward kinematics,
// and allocates a planner by name. Exit 0 only when all of it works.
#include <cmath>
#include <cstdio>

#include <ompl/base/SpaceInformation.h>
#include <pathlab/core/OmplGlue.h>
#include <pathlab/core/PlannerRegistry.h>
#include <pathlab/core/RobotModel.h>
#include <pathlab/planners/Plugin.h>

int main(int argc, char **argv)
{
    if (argc != 2)
    {
        std::fprintf(stderr, "usage: consumer URDF\n");
        return 2;
    }
    auto robot = pathlab::core::RobotModel::loadUrdfFile(argv[1], "tcp");
    double q[5] = {0, 0, 0, 0, 0};
    Eigen::Vector3d tcp = robot.toolPose(q).translation();
    // Zero pose: arm stretched forward; the tool point is a1 + a2 + a3 + d5 = 0.7568 m out, 0.3835 m up.
    if (std::abs(tcp.x() - 0.7568) > 1e-6 || std::abs(tcp.z() - 0.3835) > 1e-6)
    {
        std::fprintf(stderr, "unexpected tool point %f %f %f\n", tcp.x(), tcp.y(), tcp.z());
        return 1;
    }
    auto si = std::make_shared<ompl::base::SpaceInformation>(pathlab::core::makeJointStateSpace(robot));
    const auto &registry = pathlab::core::PlannerRegistry::global();
    auto planner = registry.allocate("RRTConnect", si);
    std::printf("consumer: %s has %zu joints, tool at (%.4f, %.4f, %.4f), %zu planners, allocated %s, plugin ABI %d\n",
                robot.name().c_str(), robot.dof(), tcp.x(), tcp.y(), tcp.z(), registry.planners().size(),
                planner->getName().c_str(), pathlab_planner_plugin()->abiVersion);
    return 0;
}
