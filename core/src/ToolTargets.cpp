#include "ToolTargets.h"

#include "pathlab/core/Error.h"
#include "pathlab/core/Kinematics.h"

namespace pathlab::core::detail
{

bool is5250Shaped(const RobotModel &robot)
{
    try
    {
        LabVolt5250Kinematics kinematics(robot);
        return true;
    }
    catch (const Error &)
    {
        return false;
    }
}

namespace
{

ToolTargetSolutions solve5250(const std::shared_ptr<const RobotModel> &robot, const ToolTarget &target,
                              std::string *why)
{
    ToolTargetSolutions out;
    LabVolt5250Kinematics kinematics(*robot);
    LabVolt5250Kinematics::Result result;
    if (target.orientation)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = target.position;
        pose.linear() = target.orientation->rotation();
        result = kinematics.solve(pose, target.orientationTolerance.value_or(kDefaultGoalOrientationTolerance));
    }
    else if (target.pitch)
    {
        LabVolt5250Kinematics::Target t;
        t.position = target.position;
        t.pitch = *target.pitch;
        t.roll = target.roll.value_or(0.0);
        result = kinematics.solve(t);
    }
    else
    {
        LabVolt5250Kinematics::PositionOptions options;
        options.roll = target.roll.value_or(0.0);
        result = kinematics.solvePosition(target.position, options);
    }
    if (!result.ok())
    {
        *why = std::string(ikFailureName(result.failure)) + ": " + result.message;
        return out;
    }
    for (std::size_t i = 0; i < result.size(); ++i)
    {
        const auto &solution = result[i];
        std::vector<double> q(robot->dof(), 0.0);
        kinematics.toModel(solution.q, q.data());
        out.candidates.push_back(std::move(q));
        out.notes.push_back(std::string("closed-form IK, ") + (solution.backReach ? "back reach" : "front reach") +
                            (solution.elbowUp ? ", elbow up" : ", elbow down") + " (branch " + std::to_string(i + 1) +
                            " of " + std::to_string(result.size()) + ")");
    }
    return out;
}

}  // namespace

ToolTargetSolutions solveToolTarget(const std::shared_ptr<const RobotModel> &robot,
                                    const std::shared_ptr<const CollisionChecker> &collision, const ToolTarget &target,
                                    const std::vector<double> &seed, std::string *why)
{
    if (is5250Shaped(*robot))
        return solve5250(robot, target, why);
    ToolTargetSolutions out;
    if (target.pitch || target.roll)
    {
        *why = "tool pitch and roll targets need the closed-form kinematics of a 5250-shaped arm; robot '" +
               robot->name() + "' is not one (give an orientation: {rpy: [...]} or {quaternion: [...]}, the " +
               "position only, or joints)";
        return out;
    }
    out.numerical = true;
    out.target = ToolPoseTarget::fromScene(target);
    out.solver = std::make_shared<ToolIk>(robot, collision);
    out.ik = out.solver->solve(out.target, seed);
    const std::string runs = std::to_string(out.ik.attempts) + " run" + (out.ik.attempts == 1 ? "" : "s");
    for (std::size_t i = 0; i < out.ik.solutions.size(); ++i)
    {
        const ToolIkSolution &s = out.ik.solutions[i];
        out.candidates.push_back(s.q);
        out.notes.push_back("numerical IK from " + s.seedName() + " (solution " + std::to_string(i + 1) + " of " +
                            std::to_string(out.ik.solutions.size()) + " collision-free in " + runs + ")");
    }
    if (out.candidates.empty())
        *why = out.ik.message;
    return out;
}

}  // namespace pathlab::core::detail
