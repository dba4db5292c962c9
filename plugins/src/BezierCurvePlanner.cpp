#include "pathlab/planners/BezierCurvePlanner.h"

#include <utility>

#include <ompl/base/PlannerData.h>

#include "bezier/PlannerResults.h"

namespace pathlab::planners
{

static_assert(BezierCurvePlanner::kControlPointTag == bezier::CurvePlannerData::kControlPointTag &&
              BezierCurvePlanner::kCurveNodeTag == bezier::CurvePlannerData::kCurveNodeTag &&
              BezierCurvePlanner::kInvalidNodeTag == bezier::CurvePlannerData::kInvalidNodeTag);

BezierCurvePlanner::BezierCurvePlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name)
  : ompl::base::Planner(si, name), results_(std::make_unique<Results>(si))
{
}

BezierCurvePlanner::~BezierCurvePlanner() = default;

ompl::base::PlannerStatus BezierCurvePlanner::guardedSolve(const std::function<SolveOutcome()> &plan)
{
    return bezier::guardedRun(results_->last.record, getName(), plan);
}

SolveOutcome BezierCurvePlanner::beginSolve(bool workspaceCurves)
{
    results_->last.reset();
    if (!isSetup())
        setup();
    return bezier::checkProblem(getName(), results_->last.record, pdef_, *si_, workspaceCurves);
}

void BezierCurvePlanner::clear()
{
    Planner::clear();
    results_->last.reset();
    results_->stateCache.reset();
}

void BezierCurvePlanner::getPlannerData(ompl::base::PlannerData &data) const
{
    Planner::getPlannerData(data);
    results_->last.data.fill(data, !results_->last.record.failure().failed());
}

void BezierCurvePlanner::setToolKinematics(ToolKinematicsPtr kinematics)
{
    kinematics_ = std::move(kinematics);
}

const SolveReport &BezierCurvePlanner::lastReport() const
{
    return results_->last.record.report();
}

const BezierFailure &BezierCurvePlanner::lastFailure() const
{
    return results_->last.record.failure();
}

const PiecewiseBezier &BezierCurvePlanner::lastCurve() const
{
    return results_->last.curve;
}

bool BezierCurvePlanner::lastCurveInWorkspace() const
{
    return results_->last.curveInWorkspace;
}

const BezierStats &BezierCurvePlanner::lastStats() const
{
    return results_->last.stats;
}

}  // namespace pathlab::planners
