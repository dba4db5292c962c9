// Fixture: a third-party PathLab plugin, written the way plugins/README.md tells an outsider to write one.
// It uses OMPL and PathLab's Plugin.h only (no PathLab library is linked) and offers one trivial planner.
#include <exception>
#include <memory>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "pathlab/planners/Plugin.h"

namespace
{

namespace ob = ompl::base;
namespace og = ompl::geometric;

/**
   @par Short description
   Connects a start state to a goal state by one straight motion when SpaceInformation::checkMotion()
   accepts it, trying up to goal_samples goal states of a sampleable goal region. A plugin fixture for the
   contract tests, not a useful planner: it fails whenever the straight motion is blocked.
*/
class StraightLine : public ob::Planner
{
public:
    explicit StraightLine(const ob::SpaceInformationPtr &si) : ob::Planner(si, "StraightLine")
    {
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = false;
        specs_.directed = false;
        declareParam<unsigned int>("goal_samples", this, &StraightLine::setGoalSamples, &StraightLine::getGoalSamples,
                                   "1:1:100");
    }

    ~StraightLine() override
    {
        freeStates();
    }

    void setGoalSamples(unsigned int samples)
    {
        goalSamples_ = samples > 0 ? samples : 1;
    }
    unsigned int getGoalSamples() const
    {
        return goalSamples_;
    }

    ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
    {
        checkValidity();
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        if (!goal)
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        freeStates();

        // The start states and goal samples are kept by the planner, not drawn from pis_, so a second
        // solve() without clear() sees them again (pis_ hands out each input state once).
        for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i)
        {
            const ob::State *start = pdef_->getStartState(i);
            if (si_->satisfiesBounds(start) && si_->isValid(start))
                starts_.push_back(si_->cloneState(start));
        }
        if (starts_.empty())
            return ob::PlannerStatus::INVALID_START;

        ob::State *candidate = si_->allocState();
        for (unsigned int i = 0; i < goalSamples_ && goal->canSample() && !ptc; ++i)
        {
            goal->sampleGoal(candidate);
            if (!si_->satisfiesBounds(candidate) || !si_->isValid(candidate))
                continue;
            goals_.push_back(si_->cloneState(candidate));
            for (const ob::State *start : starts_)
            {
                if (ptc)
                    break;
                if (si_->checkMotion(start, goals_.back()))
                {
                    si_->freeState(candidate);
                    connectedStart_ = start;
                    connectedGoal_ = goals_.back();
                    auto path = std::make_shared<og::PathGeometric>(si_, start, connectedGoal_);
                    pdef_->addSolutionPath(path, false, 0.0, getName());
                    return ob::PlannerStatus::EXACT_SOLUTION;
                }
            }
        }
        si_->freeState(candidate);
        if (ptc)
            return ob::PlannerStatus::TIMEOUT;
        if (goals_.empty())
            return ob::PlannerStatus::INVALID_GOAL;
        OMPL_INFORM("%s: no straight motion from a start to a goal state is valid", getName().c_str());
        return ob::PlannerStatus::ABORT;
    }

    void clear() override
    {
        ob::Planner::clear();
        freeStates();
    }

    /// The start and goal states tried, with the edge between the pair that connected.
    void getPlannerData(ob::PlannerData &data) const override
    {
        ob::Planner::getPlannerData(data);
        for (const ob::State *start : starts_)
            data.addStartVertex(ob::PlannerDataVertex(start));
        for (const ob::State *goal : goals_)
            data.addGoalVertex(ob::PlannerDataVertex(goal));
        if (connectedStart_ && connectedGoal_)
            data.addEdge(ob::PlannerDataVertex(connectedStart_), ob::PlannerDataVertex(connectedGoal_));
    }

private:
    void freeStates()
    {
        for (ob::State *s : starts_)
            si_->freeState(s);
        for (ob::State *s : goals_)
            si_->freeState(s);
        starts_.clear();
        goals_.clear();
        connectedStart_ = nullptr;
        connectedGoal_ = nullptr;
    }

    unsigned int goalSamples_ = 10;
    std::vector<ob::State *> starts_;
    std::vector<ob::State *> goals_;
    const ob::State *connectedStart_ = nullptr;
    const ob::State *connectedGoal_ = nullptr;
};

// Never let an exception cross the C entry point: the host sees nullptr and reports it.
ob::PlannerPtr allocateStraightLine(const ob::SpaceInformationPtr &si) noexcept
{
    try
    {
        return si ? std::make_shared<StraightLine>(si) : nullptr;
    }
    catch (const std::exception &e)
    {
        OMPL_ERROR("thirdparty_planner: %s", e.what());
    }
    catch (...)
    {
    }
    return nullptr;
}

const PathlabPlannerEntry kPlanners[] = {
    {"StraightLine", "Straight motion from start to goal, when it is valid (third-party test plugin)",
     &allocateStraightLine},
};

const PathlabPlannerPlugin kPlugin = {PATHLAB_PLUGIN_ABI_VERSION, "thirdparty_planner", "1.0.0", 1, kPlanners,
                                      PATHLAB_PLUGIN_OMPL_VERSION};

}  // namespace

extern "C" __attribute__((visibility("default"))) const PathlabPlannerPlugin *pathlab_planner_plugin()
{
    return &kPlugin;
}
