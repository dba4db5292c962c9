// libFuzzer harness: the URDF loading path (RobotModel::loadUrdfString: TinyXML, PathLab's own checks,
// urdfdom, the kinematic tree). For any input it either throws pathlab::core::Error or returns a model whose
// forward kinematics run at the joints' lower limits, zero and upper limits.

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "FuzzSupport.h"
#include "pathlab/core/RobotModel.h"

namespace core = pathlab::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string xml(reinterpret_cast<const char *>(data), size);
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            // "tcp" is the 5250's tool link (the seed); inputs without it exercise the missing-tool-link error.
            const core::RobotModel robot = core::RobotModel::loadUrdfString(xml, "tcp", "fuzz.urdf");
            std::vector<double> q(robot.dof(), 0.0);
            std::vector<Eigen::Isometry3d> poses(robot.links().size());
            for (int pass = 0; pass < 3; ++pass)
            {
                for (std::size_t i = 0; i < q.size(); ++i)
                    q[i] = pass == 0 ? robot.joints()[i].lower : pass == 1 ? 0.0 : robot.joints()[i].upper;
                robot.linkPoses(q.data(), poses.data());
                (void)robot.toolPose(q.data());
                (void)robot.withinLimits(q.data());
            }
        });
    return 0;
}
