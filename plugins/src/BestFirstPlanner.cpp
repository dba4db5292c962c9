#include "pathlab/planners/BestFirstPlanner.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include <ompl/util/Console.h>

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

    declareParam<double>("heuristic_weight", this, &BestFirstPlanner::setHeuristicWeight,
                         &BestFirstPlanner::getHeuristicWeight, "0.:0.1:10.");
    declareParam<bool>("approximate_solutions", this, &BestFirstPlanner::setApproximateSolutions,
                       &BestFirstPlanner::getApproximateSolutions, "0,1");
    declareParam<unsigned int>("goal_samples", this, &BestFirstPlanner::setGoalSamples,
                               &BestFirstPlanner::getGoalSamples, "1:1:1000");
    declareParam<unsigned int>("check_substeps", this, &BestFirstPlanner::setCheckSubsteps,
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

void BestFirstPlanner::setHeuristicWeight(double weight)
{
    if (!(weight >= 0.0) || !std::isfinite(weight))
    {
        OMPL_ERROR("%s: heuristic_weight must be >= 0", getName().c_str());
        return;
    }
    tunables_.heuristicWeight = weight;
}

double BestFirstPlanner::getHeuristicWeight() const
{
    return tunables_.heuristicWeight;
}

void BestFirstPlanner::setApproximateSolutions(bool approximate)
{
    tunables_.approximateSolutions = approximate;
}

bool BestFirstPlanner::getApproximateSolutions() const
{
    return tunables_.approximateSolutions;
}

void BestFirstPlanner::setGoalSamples(unsigned int samples)
{
    tunables_.goalSamples = std::max(1U, samples);
}

unsigned int BestFirstPlanner::getGoalSamples() const
{
    return tunables_.goalSamples;
}

void BestFirstPlanner::setCheckSubsteps(unsigned int substeps)
{
    tunables_.checkSubsteps = std::clamp(substeps, 1U, 32U);
}

unsigned int BestFirstPlanner::getCheckSubsteps() const
{
    return tunables_.checkSubsteps;
}

}  // namespace pathlab::planners
