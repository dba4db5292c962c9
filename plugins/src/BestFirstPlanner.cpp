#include "pathlab/planners/BestFirstPlanner.h"

#include <algorithm>
#include <cmath>

#include <ompl/util/Console.h>

#include "SolveGuard.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

BestFirstPlanner::BestFirstPlanner(const ob::SpaceInformationPtr &si, const std::string &name) : ob::Planner(si, name)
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

BestFirstPlanner::~BestFirstPlanner() = default;

ob::PlannerStatus BestFirstPlanner::solve(const ob::PlannerTerminationCondition &ptc)
{
    return guardedSolve(
        *this, report_, [&] { return search(ptc); }, [&] { abandonSearch(); });
}

void BestFirstPlanner::clear()
{
    ob::Planner::clear();
    report_ = SolveReport{};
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
    bestFirstSettings().heuristicWeight = weight;
}

double BestFirstPlanner::getHeuristicWeight() const
{
    return bestFirstSettings().heuristicWeight;
}

void BestFirstPlanner::setApproximateSolutions(bool approximate)
{
    bestFirstSettings().approximateSolutions = approximate;
}

bool BestFirstPlanner::getApproximateSolutions() const
{
    return bestFirstSettings().approximateSolutions;
}

void BestFirstPlanner::setGoalSamples(unsigned int samples)
{
    bestFirstSettings().goalSamples = std::max(1U, samples);
}

unsigned int BestFirstPlanner::getGoalSamples() const
{
    return bestFirstSettings().goalSamples;
}

void BestFirstPlanner::setCheckSubsteps(unsigned int substeps)
{
    bestFirstSettings().checkSubsteps = std::clamp(substeps, 1U, 32U);
}

unsigned int BestFirstPlanner::getCheckSubsteps() const
{
    return bestFirstSettings().checkSubsteps;
}

}  // namespace pathlab::planners
