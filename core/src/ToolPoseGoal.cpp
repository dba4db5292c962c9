#include "pathlab/core/ToolPoseGoal.h"

#include <algorithm>
#include <limits>

#include "pathlab/core/Error.h"

namespace pathlab::core
{

namespace
{

/// Runs one sampleGoal() may spend looking for a new solution once every known one was handed out: a few IK
/// runs (about a millisecond each on a 7-joint arm), so goal sampling inside solve() stays cheap.
constexpr int kRunsPerRefill = 4;

}  // namespace

ToolPoseGoal::ToolPoseGoal(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const ToolIk> ik,
                           ToolPoseTarget target, std::vector<double> seed, std::vector<std::vector<double>> solutions,
                           int firstRun, std::size_t maxSolutions, int maxRuns)
  : ompl::base::GoalSampleableRegion(si)
  , ik_(std::move(ik))
  , target_(std::move(target))
  , seed_(std::move(seed))
  , layout_(*si->getStateSpace())
  , maxSolutions_(maxSolutions)
  , maxRuns_(maxRuns)
  , solutions_(std::move(solutions))
  , nextRun_(firstRun)
{
    if (!ik_ || solutions_.empty())
        throw Error("ToolPoseGoal: needs inverse kinematics and at least one solution");
    setThreshold(0.0);
}

bool ToolPoseGoal::isSatisfied(const ompl::base::State *state) const
{
    return isSatisfied(state, nullptr);
}

bool ToolPoseGoal::isSatisfied(const ompl::base::State *state, double *distance) const
{
    const JointValues q(layout_, state);
    if (distance != nullptr)
        *distance = distanceGoal(state);
    return target_.reachedBy(ik_->robot().toolPose(q.data()));
}

double ToolPoseGoal::distanceGoal(const ompl::base::State *state) const
{
    const std::vector<double> q = layout_.values(state);
    const std::lock_guard<std::mutex> lock(mutex_);
    double best = std::numeric_limits<double>::infinity();
    for (const std::vector<double> &s : solutions_)
        best = std::min(best, ik_->jointDistance(q, s));
    return best;
}

bool ToolPoseGoal::findAnother() const
{
    for (int k = 0; k < kRunsPerRefill && nextRun_ < maxRuns_ && solutions_.size() < maxSolutions_; ++k)
    {
        std::optional<ToolIkSolution> found = ik_->run(target_, seed_, nextRun_++);
        if (!found)
            continue;
        const bool seen = std::any_of(solutions_.begin(), solutions_.end(),
                                      [&](const std::vector<double> &s)
                                      { return ik_->jointDistance(s, found->q) < ik_->settings().distinctDistance; });
        if (!seen)
        {
            solutions_.push_back(std::move(found->q));
            return true;
        }
    }
    return false;
}

void ToolPoseGoal::sampleGoal(ompl::base::State *state) const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    if (nextSample_ >= solutions_.size() && !findAnother())
        nextSample_ = 0;  // nothing new: hand the known ones out again
    layout_.write(solutions_[nextSample_].data(), state);
    ++nextSample_;
}

unsigned int ToolPoseGoal::maxSampleCount() const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    // One more than known while runs remain: OMPL's PlannerInputStates then asks again, and that sample looks
    // for a new solution.
    const bool more = nextRun_ < maxRuns_ && solutions_.size() < maxSolutions_;
    return static_cast<unsigned int>(solutions_.size() + (more ? 1 : 0));
}

std::vector<std::vector<double>> ToolPoseGoal::solutions() const
{
    const std::lock_guard<std::mutex> lock(mutex_);
    return solutions_;
}

}  // namespace pathlab::core
