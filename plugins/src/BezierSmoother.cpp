#include "pathlab/planners/BezierSmoother.h"

#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Goal.h>

#include "bezier/CurveSpace.h"
#include "bezier/CurveTracer.h"
#include "bezier/FineChecks.h"
#include "bezier/ScopedTimer.h"
#include "bezier/SolveRecord.h"
#include "bezier/SplineFit.h"
#include "bezier/StateList.h"
#include "bezier/WaypointSearch.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace pathlab::planners
{

using bezier::StateList;

struct BezierSmoother::Impl
{
    bezier::SolveRecord record;
    std::unique_ptr<bezier::StateCache> stateCache;  // spare states, from run to run
};

namespace
{

const std::string kName = "BezierSmoother";

/// The smoothed path must end where the input ends.
class EndGoal : public ob::Goal
{
public:
    EndGoal(const ob::SpaceInformationPtr &si, const ob::State *end) : ob::Goal(si), end_(end) {}
    bool isSatisfied(const ob::State *st) const override
    {
        return si_->distance(st, end_) <= 1e-9;
    }

private:
    const ob::State *end_;
};

}  // namespace

BezierSmoother::BezierSmoother(ob::SpaceInformationPtr si) : si_(std::move(si)), impl_(std::make_unique<Impl>()) {}

BezierSmoother::~BezierSmoother() = default;

void BezierSmoother::setSettings(const BezierSettings &settings)
{
    settings_ = withinRanges(settings);
}

void BezierSmoother::setToolKinematics(ToolKinematicsPtr kinematics)
{
    kinematics_ = std::move(kinematics);
}

const SolveReport &BezierSmoother::lastReport() const
{
    return impl_->record.report();
}

const BezierFailure &BezierSmoother::lastFailure() const
{
    return impl_->record.failure();
}

ob::PlannerStatus BezierSmoother::smooth(const og::PathGeometric &input, og::PathGeometric &output, double seconds)
{
    return smooth(input, output, ob::timedPlannerTerminationCondition(seconds));
}

ob::PlannerStatus BezierSmoother::smooth(const og::PathGeometric &input, og::PathGeometric &output,
                                         const ob::PlannerTerminationCondition &ptc)
{
    return bezier::guardedRun(impl_->record, kName, [&] { return run(input, output, ptc); });
}

SolveOutcome BezierSmoother::run(const og::PathGeometric &input, og::PathGeometric &output,
                                 const ob::PlannerTerminationCondition &ptc)
{
    bezier::SolveRecord &record = impl_->record;
    record.reset();
    lastCurve_ = PiecewiseBezier{};
    lastCurveInWorkspace_ = false;
    stats_ = BezierStats{};
    if (!si_->isSetup())
        si_->setup();
    auto refuse = [&](std::string why)
    {
        return record.fail(kName, SolveOutcome::UnsupportedProblem,
                           {BezierFailureKind::InvalidInput, std::move(why), {}});
    };
    const bool workspace = kinematics_ && settings_.useWorkspace;
    if (!workspace && !bezier::CurveSpace::jointCurvesPossible(*si_->getStateSpace()))
        return refuse(
            "joint-space curves need a space of real vectors and SO2 angles (set tool kinematics for other "
            "spaces)");
    if (input.getStateCount() < 2)
        return refuse("the path to smooth needs at least two states");
    if (!sampler_)
        sampler_ = si_->allocStateSampler();
    StateList store(si_.get());
    std::vector<const ob::State *> waypoints;
    for (std::size_t i = 0; i < input.getStateCount(); ++i)
        waypoints.push_back(store.push(input.getState(i)));
    if (!si_->isValid(waypoints.front()))
        return refuse("the path to smooth starts in an invalid state");
    for (std::size_t i = 1; i < waypoints.size(); ++i)
        if (!si_->checkMotion(waypoints[i - 1], waypoints[i]))
            return refuse("edge " + std::to_string(i - 1) + "-" + std::to_string(i) +
                          " of the path to smooth is invalid");

    // Bezier's curve space for these end points.
    const bool workspaceFit =
        workspace && bezier::planInWorkspace(*si_, *kinematics_, waypoints.front(), waypoints.back());
    if (!impl_->stateCache)
        impl_->stateCache = std::make_unique<bezier::StateCache>(si_.get());
    bezier::FineChecks checks(si_.get(), settings_, ptc, stats_);
    bezier::CurveTracer tracer(checks, workspaceFit ? kinematics_.get() : nullptr);
    bezier::SplineFitter fitter(checks, tracer, *sampler_, impl_->stateCache.get());
    lastCurveInWorkspace_ = workspaceFit;
    if (settings_.shortcut)
    {
        bezier::ScopedTimer timer(stats_.shortcutSeconds);
        bezier::shortcutWaypoints(checks, waypoints);
    }
    PiecewiseBezier curve;
    StateList states(si_.get());
    const ob::State *end = waypoints.back();
    const EndGoal endGoal(si_, end);
    if (!fitter.fit(waypoints, store, curve, states) || !tracer.closeToGoal(states, end, &endGoal))
    {
        if (ptc)
            return record.fail(kName, SolveOutcome::Timeout,
                               {BezierFailureKind::Timeout, "smoothing stopped by the termination condition", {}});
        return record.fail(kName, SolveOutcome::NoPathAtResolution,
                           {BezierFailureKind::NoPath, "no collision-free curve around the given path", {}});
    }
    output = og::PathGeometric(si_);
    for (std::size_t i = 0; i < states.size(); ++i)
        output.append(states[i]);
    stats_.method = BezierMethod::Smoothing;
    stats_.states = states.size();
    stats_.segments = curve.segmentCount();
    stats_.degree = curve.empty() ? 0 : curve.segment(0).degree();
    lastCurve_ = std::move(curve);
    return record.succeed(std::to_string(stats_.states) + " states on " + std::to_string(stats_.segments) +
                          " Bezier segment(s)");
}

}  // namespace pathlab::planners
