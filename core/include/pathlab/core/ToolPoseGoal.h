#pragma once
/// @file
/// A tool-pose goal for OMPL's sampling planners: the configurations whose tool pose is within the target's
/// tolerances, sampled as inverse-kinematics solutions (MoveIt's way of giving a pose goal to OMPL).

#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>

#include "pathlab/core/JointStateSpace.h"
#include "pathlab/core/ToolIk.h"

namespace pathlab::core
{

/// The goal region of a tool target: a state satisfies it when its tool pose is within the target's position
/// and orientation tolerances. sampleGoal() hands out collision-free IK solutions: the ones solved when the
/// problem was set up first, then, each time every known one was handed out, further ones found by more ToolIk
/// runs (up to maxSolutions, or until maxRuns runs were made), so a planner that keeps asking for goal states
/// (RRTConnect grows its goal tree from each) gets several branches. maxSampleCount() is the number known so far,
/// plus one while runs remain (the sample that looks for another).
///
/// distanceGoal() is the joint-space distance to the nearest known solution (continuous joints the short way), a
/// heuristic in the units of path length as OMPL's cost-to-go expects; the threshold is not used by
/// isSatisfied(), which tests the tool pose. Thread-safe: the solutions are guarded by a mutex.
class ToolPoseGoal : public ompl::base::GoalSampleableRegion
{
public:
    /// @p solutions: the solutions known so far (at least one); @p seed the configuration further runs start
    /// from (run 0; the others from ToolIk's random starts, numbered after @p firstRun).
    ToolPoseGoal(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const ToolIk> ik, ToolPoseTarget target,
                 std::vector<double> seed, std::vector<std::vector<double>> solutions, int firstRun,
                 std::size_t maxSolutions = 32, int maxRuns = 64);

    bool isSatisfied(const ompl::base::State *state) const override;
    bool isSatisfied(const ompl::base::State *state, double *distance) const override;
    double distanceGoal(const ompl::base::State *state) const override;
    void sampleGoal(ompl::base::State *state) const override;
    unsigned int maxSampleCount() const override;

    /// The solutions known so far.
    std::vector<std::vector<double>> solutions() const;
    const ToolPoseTarget &target() const
    {
        return target_;
    }

private:
    /// One more ToolIk run when runs remain; true when it added a solution. Called with mutex_ held.
    bool findAnother() const;

    std::shared_ptr<const ToolIk> ik_;
    ToolPoseTarget target_;
    std::vector<double> seed_;
    JointStateLayout layout_;
    std::size_t maxSolutions_;
    int maxRuns_;
    mutable std::mutex mutex_;
    mutable std::vector<std::vector<double>> solutions_;
    mutable int nextRun_;
    mutable std::size_t nextSample_ = 0;
};

}  // namespace pathlab::core
