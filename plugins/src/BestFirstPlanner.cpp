#include "pathlab/planners/BestFirstPlanner.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <ompl/util/Console.h>

#include "CheckedParam.h"
#include "SolveGuard.h"
#include "search/BestFirstSearch.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

BestFirstPlanner::BestFirstPlanner(const ob::SpaceInformationPtr &si, const std::string &name,
                                   BestFirstSettings &tunables)
  : ob::Planner(si, name), tunables_(tunables)
{
    specs_.approximateSolutions = true;  // only when approximate_solutions is on
    specs_.optimizingPaths = false;      // shortest on the lattice or grid, not for the problem's objective
    specs_.multithreaded = false;
    specs_.directed = false;
    specs_.provingSolutionNonExistence = false;  // "no path at this resolution" is not a proof
    specs_.canReportIntermediateSolutions = false;

    declareCheckedParam<double>(params(), "heuristic_weight", this, &BestFirstPlanner::setHeuristicWeight,
                                &BestFirstPlanner::getHeuristicWeight, "0.:0.1:10.");
    declareCheckedParam<bool>(params(), "approximate_solutions", this, &BestFirstPlanner::setApproximateSolutions,
                              &BestFirstPlanner::getApproximateSolutions, "0,1");
    declareCheckedParam<unsigned int>(params(), "goal_samples", this, &BestFirstPlanner::setGoalSamples,
                                      &BestFirstPlanner::getGoalSamples, "1:1:1000");
    declareCheckedParam<unsigned int>(params(), "check_substeps", this, &BestFirstPlanner::setCheckSubsteps,
                                      &BestFirstPlanner::getCheckSubsteps, "1:1:32");
}

// The graph goes after the derived planner's members (its settings, kinematics): its destructor frees states
// through the space information alone.
BestFirstPlanner::~BestFirstPlanner() = default;

void BestFirstPlanner::setGraph(std::unique_ptr<search::SearchGraph> graph)
{
    graph_ = std::move(graph);
}

const search::SearchGraph &BestFirstPlanner::graph() const
{
    return *graph_;
}

ob::PlannerStatus BestFirstPlanner::solve(const ob::PlannerTerminationCondition &ptc)
{
    return guardedSolve(
        *this, report_, [&] { return graph_->solve(ptc); }, [&] { graph_->resetSearch(); });
}

void BestFirstPlanner::clear()
{
    ob::Planner::clear();
    graph_->clear();
    report_ = SolveReport{};
}

void BestFirstPlanner::getPlannerData(ob::PlannerData &data) const
{
    ob::Planner::getPlannerData(data);
    graph_->plannerData(data);
}

std::size_t BestFirstPlanner::getExpansionCount() const
{
    return graph_->expansions();
}

const SolveReport &BestFirstPlanner::lastReport() const
{
    return report_;
}

bool BestFirstPlanner::setHeuristicWeight(double weight)
{
    if (!(weight >= 0.0) || !std::isfinite(weight))
    {
        OMPL_ERROR("%s: heuristic_weight must be >= 0", getName().c_str());
        return false;
    }
    tunables_.heuristicWeight = weight;
    return true;
}

double BestFirstPlanner::getHeuristicWeight() const
{
    return tunables_.heuristicWeight;
}

bool BestFirstPlanner::setApproximateSolutions(bool approximate)
{
    tunables_.approximateSolutions = approximate;
    return true;
}

bool BestFirstPlanner::getApproximateSolutions() const
{
    return tunables_.approximateSolutions;
}

bool BestFirstPlanner::setGoalSamples(unsigned int samples)
{
    if (samples < 1)
    {
        OMPL_ERROR("%s: goal_samples must be at least 1", getName().c_str());
        return false;
    }
    tunables_.goalSamples = samples;
    return true;
}

unsigned int BestFirstPlanner::getGoalSamples() const
{
    return tunables_.goalSamples;
}

bool BestFirstPlanner::setCheckSubsteps(unsigned int substeps)
{
    if (substeps < 1 || substeps > 32)
    {
        OMPL_ERROR("%s: check_substeps must be 1 to 32, got %u", getName().c_str(), substeps);
        return false;
    }
    tunables_.checkSubsteps = substeps;
    return true;
}

unsigned int BestFirstPlanner::getCheckSubsteps() const
{
    return tunables_.checkSubsteps;
}

}  // namespace pathlab::planners
