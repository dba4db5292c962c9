#include "pathlab/planners/Bezier.h"

#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/tools/config/SelfConfig.h>

#include "CheckedParam.h"
#include "bezier/CurveShaper.h"
#include "bezier/CurveSpace.h"
#include "bezier/CurveTracer.h"
#include "bezier/Detour.h"
#include "bezier/FineChecks.h"
#include "bezier/LastSolve.h"
#include "bezier/PlannerResults.h"
#include "bezier/ScopedTimer.h"
#include "bezier/SplineFit.h"
#include "bezier/StateList.h"
#include "bezier/WaypointSearch.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

using bezier::LastSolve;
using bezier::ScopedTimer;
using bezier::StateList;

namespace
{

/// The stages of one Bezier::solve() over one problem (start, goal), and the machinery they share: the checks
/// (and what they learn about the problem's obstacles), the tracer, the shaper, the fitter.
class Stages
{
public:
    Stages(const ob::Planner &planner, LastSolve &last, const BezierSettings &settings,
           const ToolKinematics *curveKinematics, ob::StateSampler &sampler, const ob::PlannerTerminationCondition &ptc,
           bezier::StateCache *cache, const ob::State *start, const ob::State *goalState)
      : planner_(planner)
      , si_(planner.getSpaceInformation())
      , last_(last)
      , sampler_(sampler)
      , checks_(si_.get(), settings, ptc, last.stats)
      , tracer_(checks_, curveKinematics)
      , shaper_(checks_, tracer_, sampler, cache)
      , fitter_(checks_, tracer_, sampler, cache)
      , cache_(cache)
      , start_(start)
      , goalState_(goalState)
      , goal_(planner.getProblemDefinition()->getGoal().get())
      , fitStore_(si_.get())
    {
    }

    /// Stage 1: one curve, shaped from the straight start–goal curve.
    bool singleCurve()
    {
        BezierCurve curve;
        bezier::Trace t(si_.get(), cache_);
        bool shaped = false;
        {
            ScopedTimer timer(last_.stats.shapingSeconds);
            shaped = shaper_.shape(start_, goalState_, curve, t);
        }
        if (!shaped)
            return false;
        StateList states(si_.get());
        states.push(start_);
        states.splice(t.states);
        return tracer_.closeToGoal(states, goalState_, goal_) &&
               publish(states, PiecewiseBezier({curve}), BezierMethod::SingleCurve);
    }

    /// Stage 2: a detour around the straight curve's obstacle, a spline around start, detour and goal.
    bool detour()
    {
        StateList detourStore(si_.get());
        const double fitBefore = last_.stats.fitSeconds;
        double detourSeconds = 0.0;
        bool found = false;
        {
            ScopedTimer timer(detourSeconds);
            found = bezier::detour(checks_, sampler_, shaper_.straightFailure(), start_, goalState_, detourStore,
                                   [this](const std::vector<const ob::State *> &w) { return fitAround(w); });
        }
        last_.stats.searchSeconds += detourSeconds - (last_.stats.fitSeconds - fitBefore);  // its fits count as fitting
        return found;
    }

    /// Stage 3: waypoint searches, each with a spline around its chain, until one fits or the termination
    /// condition fires. More goal states come from @p nextGoal.
    bool waypointSearch(const std::vector<const ob::State *> &starts, std::vector<const ob::State *> &goals,
                        const std::function<const ob::State *()> &nextGoal, const ob::GoalSampleableRegion *sampleable)
    {
        while (!checks_.ptc())
        {
            StateList searchStore(si_.get());
            std::vector<const ob::State *> waypoints;
            bool found = false;
            {
                ScopedTimer timer(last_.stats.searchSeconds);
                bezier::WaypointSearch search(planner_, checks_, sampler_, searchStore);
                found = search.run(starts, goals, nextGoal, sampleable, waypoints);
            }
            if (!found)
                return false;
            if (fitAround(waypoints))
                return true;
        }
        return false;
    }

private:
    /// A spline around @p waypoints (their motions only probed: the curve's own checks are the ones that count),
    /// joined to the goal; published when it fits.
    bool fitAround(const std::vector<const ob::State *> &waypoints)
    {
        PiecewiseBezier curve;
        StateList states(si_.get());
        bool fitted = false;
        {
            ScopedTimer timer(last_.stats.fitSeconds);
            fitted = fitter_.fit(waypoints, fitStore_, curve, states, true);
            fitted = fitted && tracer_.closeToGoal(states, waypoints.back(), goal_);
        }
        if (!fitted)
            return false;
        if (last_.curveInWorkspace)
            for (const ob::State *s : waypoints)
                last_.data.keepPolygonState(s);
        return publish(states, std::move(curve), BezierMethod::PiecewiseCurve);
    }

    bool publish(StateList &states, PiecewiseBezier curve, BezierMethod method)
    {
        last_.publish(planner_.getName(), si_, *planner_.getProblemDefinition(), states, std::move(curve), method,
                      tracer_.space());
        return true;
    }

    const ob::Planner &planner_;
    const ob::SpaceInformationPtr &si_;
    LastSolve &last_;
    ob::StateSampler &sampler_;
    bezier::FineChecks checks_;
    bezier::CurveTracer tracer_;
    bezier::CurveShaper shaper_;
    bezier::SplineFitter fitter_;
    bezier::StateCache *cache_;
    const ob::State *start_;
    const ob::State *goalState_;
    const ob::Goal *goal_;
    StateList fitStore_;  // waypoints the fits add
};

}  // namespace

Bezier::Bezier(const ob::SpaceInformationPtr &si) : BezierCurvePlanner(si, "Bezier")
{
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    specs_.approximateSolutions = false;
    specs_.optimizingPaths = false;
    specs_.multithreaded = false;
    specs_.directed = true;  // every motion is checked in path direction, also from the goal tree
    specs_.provingSolutionNonExistence = false;
    specs_.canReportIntermediateSolutions = false;

    declareCheckedParam<unsigned int>(params(), "nodes", this, &Bezier::setNodes, &Bezier::getNodes, "2:1:10000");
    declareCheckedParam<double>(params(), "resolution", this, &Bezier::setResolution, &Bezier::getResolution,
                                "0.05:0.05:1.");
    declareCheckedParam<unsigned int>(params(), "max_degree", this, &Bezier::setMaxDegree, &Bezier::getMaxDegree,
                                      "1:1:24");
    declareCheckedParam<unsigned int>(params(), "max_iterations", this, &Bezier::setMaxIterations,
                                      &Bezier::getMaxIterations, "0:1:1000");
    declareCheckedParam<double>(params(), "shaping_budget", this, &Bezier::setShapingBudget, &Bezier::getShapingBudget,
                                "0.:0.25:16.");
    declareCheckedParam<unsigned int>(params(), "segment_degree", this, &Bezier::setSegmentDegree,
                                      &Bezier::getSegmentDegree, "3:1:5");
    declareCheckedParam<bool>(params(), "use_workspace", this, &Bezier::setUseWorkspace, &Bezier::getUseWorkspace,
                              "0,1");
    declareCheckedParam<double>(params(), "range", this, &Bezier::setRange, &Bezier::getRange, "0.:1.:10000.");
    declareCheckedParam<bool>(params(), "shortcut", this, &Bezier::setShortcut, &Bezier::getShortcut, "0,1");
    declareCheckedParam<unsigned int>(params(), "check_substeps", this, &Bezier::setCheckSubsteps,
                                      &Bezier::getCheckSubsteps, "1:1:32");
    declareCheckedParam<unsigned int>(params(), "fine_checks", this, &Bezier::setFineChecks, &Bezier::getFineChecks,
                                      "0:1:2");
    declareCheckedParam<double>(params(), "fine_radius", this, &Bezier::setFineRadius, &Bezier::getFineRadius,
                                "0.:1.:1000.");
    declareCheckedParam<bool>(params(), "certify", this, &Bezier::setCertify, &Bezier::getCertify, "0,1");
    declareCheckedParam<bool>(params(), "lazy_search", this, &Bezier::setLazySearch, &Bezier::getLazySearch, "0,1");
}

Bezier::~Bezier() = default;

void Bezier::setSettings(const BezierSettings &settings)
{
    settings_ = withinRanges(settings);
}

namespace
{

/// Stores one setting when withinRanges(), the one place that knows the parameters' ranges, keeps it as given;
/// false (the settings unchanged) when it would move it.
template <class T>
bool storeSetting(BezierSettings &settings, T BezierSettings::*field, T value)
{
    BezierSettings changed = settings;
    changed.*field = value;
    if (!(withinRanges(changed).*field == value))
        return false;
    settings = changed;
    return true;
}

}  // namespace

bool Bezier::setNodes(unsigned int value)
{
    return storeSetting(settings_, &BezierSettings::nodes, value);
}

bool Bezier::setResolution(double value)
{
    return storeSetting(settings_, &BezierSettings::resolution, value);
}

bool Bezier::setMaxDegree(unsigned int value)
{
    return storeSetting(settings_, &BezierSettings::maxDegree, value);
}

bool Bezier::setMaxIterations(unsigned int value)
{
    return storeSetting(settings_, &BezierSettings::maxIterations, value);
}

bool Bezier::setShapingBudget(double value)
{
    return storeSetting(settings_, &BezierSettings::shapingBudget, value);
}

bool Bezier::setSegmentDegree(unsigned int value)
{
    return storeSetting(settings_, &BezierSettings::segmentDegree, value);
}

bool Bezier::setUseWorkspace(bool value)
{
    return storeSetting(settings_, &BezierSettings::useWorkspace, value);
}

bool Bezier::setRange(double value)
{
    return storeSetting(settings_, &BezierSettings::range, value);
}

bool Bezier::setShortcut(bool value)
{
    return storeSetting(settings_, &BezierSettings::shortcut, value);
}

bool Bezier::setCheckSubsteps(unsigned int value)
{
    return storeSetting(settings_, &BezierSettings::checkSubsteps, value);
}

bool Bezier::setFineChecks(unsigned int value)
{
    return storeSetting(settings_, &BezierSettings::fineChecks, value);
}

bool Bezier::setCertify(bool value)
{
    return storeSetting(settings_, &BezierSettings::certify, value);
}

bool Bezier::setFineRadius(double value)
{
    return storeSetting(settings_, &BezierSettings::fineRadius, value);
}

bool Bezier::setLazySearch(bool value)
{
    return storeSetting(settings_, &BezierSettings::lazySearch, value);
}

void Bezier::setup()
{
    Planner::setup();
    ompl::tools::SelfConfig sc(si_, getName());
    double range = settings_.range;
    sc.configurePlannerRange(range);  // logs the automatic choice once, as OMPL's planners do
}

void Bezier::clear()
{
    BezierCurvePlanner::clear();
    sampler_.reset();
}

ob::PlannerStatus Bezier::solve(const ob::PlannerTerminationCondition &ptc)
{
    return guardedSolve([&] { return plan(ptc); });
}

SolveOutcome Bezier::plan(const ob::PlannerTerminationCondition &ptc)
{
    if (const SolveOutcome refused = beginSolve(useWorkspace()); refused != SolveOutcome::None)
        return refused;
    LastSolve &last = results().last;
    bezier::SolveRecord &record = last.record;
    if (!sampler_)
        sampler_ = si_->allocStateSampler();
    StateList store(si_.get());  // the start and goal states
    std::vector<const ob::State *> starts;
    if (const SolveOutcome missing = bezier::collectStarts(getName(), record, pis_, store, starts);
        missing != SolveOutcome::None)
        return missing;
    last.curveInWorkspace = useWorkspace();
    const ob::Goal *goal = pdef_->getGoal().get();
    const auto *sampleable = dynamic_cast<const ob::GoalSampleableRegion *>(goal);
    if (!sampleable)
        return record.fail(getName(), SolveOutcome::UnrecognizedGoal,
                           {BezierFailureKind::InvalidInput, "Bezier needs a sampleable goal region", {}});
    std::vector<const ob::State *> goals;
    if (const ob::State *g = pis_.nextGoal(ptc))
        goals.push_back(store.push(g));
    if (goals.empty())
        return ptc ? record.fail(getName(), SolveOutcome::Timeout,
                                 {BezierFailureKind::Timeout, "no valid goal state", {}}) :
                     record.fail(getName(), SolveOutcome::InvalidGoal,
                                 {BezierFailureKind::InvalidInput, "no valid goal state", {}});

    // Curve spaces: the workspace where the tool point fixes the configuration up to the branch (and the
    // kinematics are not the identity, where both are the same), else joint space, which any space of real
    // vectors and SO2 angles allows (SO2 values turn the short way).
    const bool workspaceCurves =
        useWorkspace() && bezier::planInWorkspace(*si_, *kinematics_, starts.front(), goals.front());
    last.curveInWorkspace = workspaceCurves;
    Stages stages(*this, last, settings_, workspaceCurves ? kinematics_.get() : nullptr, *sampler_, ptc,
                  results().cache(si_.get()), starts.front(), goals.front());
    auto nextGoal = [&]() -> const ob::State *
    {
        const ob::State *g = pis_.nextGoal();
        return g ? store.push(g) : nullptr;
    };
    if (stages.singleCurve() || stages.detour() || stages.waypointSearch(starts, goals, nextGoal, sampleable))
        return SolveOutcome::ExactSolution;
    if (ptc)
        return record.fail(
            getName(), SolveOutcome::Timeout,
            {BezierFailureKind::Timeout, "no collision-free curve before the termination condition", {}});
    // The search ran out of goal states to grow a tree from.
    return record.fail(getName(), SolveOutcome::InvalidGoal,
                       {BezierFailureKind::NoPath, "no goal state to connect to", {}});
}

}  // namespace pathlab::planners
