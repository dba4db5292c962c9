#pragma once
// Tool targets (start or goal `tool:` of a scene) turned into joint configurations: the 5250's closed-form IK,
// or numerical IK with restarts for any other arm (private to core).

#include <memory>
#include <string>
#include <vector>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/Scene.h"
#include "pathlab/core/ToolIk.h"

namespace pathlab::core::detail
{

/// True when @p robot has the 5250's shape (LabVolt5250Kinematics accepts it).
bool is5250Shaped(const RobotModel &robot);

/// The configurations reaching a tool target, best first, each with a line saying how it was found.
struct ToolTargetSolutions
{
    std::vector<std::vector<double>> candidates;
    std::vector<std::string> notes;  ///< per candidate: "closed-form IK, front reach, elbow up (branch 1 of 4)"
    /// Numerical IK (arms other than the 5250): candidates are collision-free; none with a reason in ik.
    bool numerical = false;
    ToolIkResult ik;
    std::shared_ptr<const ToolIk> solver;  ///< numerical: the solver, for goal regions that find more
    ToolPoseTarget target;                 ///< numerical: what was solved
};

/// Solves @p target for @p robot. The 5250: every closed-form branch (collisions unchecked). Other arms: ToolIk
/// from @p seed, collision-free solutions only. @p why gets the reason when there is no candidate and no
/// colliding solution to report (ik.failure says which).
ToolTargetSolutions solveToolTarget(const std::shared_ptr<const RobotModel> &robot,
                                    const std::shared_ptr<const CollisionChecker> &collision, const ToolTarget &target,
                                    const std::vector<double> &seed, std::string *why);

}  // namespace pathlab::core::detail
