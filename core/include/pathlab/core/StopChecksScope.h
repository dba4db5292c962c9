#pragma once
/// @file
/// Cancellation that reaches into motion checking: while a StopChecksScope is alive, PathLab's motion
/// validators reject every motion on its thread once the scope's termination condition holds.

#include <ompl/base/PlannerTerminationCondition.h>

namespace pathlab::core
{

/// While alive, StoppableMotionValidator and SweptSphereMotionValidator answer "invalid" on this thread without
/// checking once @p stop holds. A planner in the middle of a long batch of motion checks (FMT*'s neighbourhood
/// expansion checks dozens of motions between two looks at its termination condition) then reaches its own
/// check within microseconds, so cancel and deadline take effect promptly for every planner. It can only reject
/// motions, never accept one, and plan() re-checks every path independently anyway. States are not rejected:
/// some OMPL planners assert that a state they found valid stays valid (SPARStwo::addGuard).
class StopChecksScope
{
public:
    explicit StopChecksScope(const ompl::base::PlannerTerminationCondition &stop);
    ~StopChecksScope();
    StopChecksScope(const StopChecksScope &) = delete;
    StopChecksScope &operator=(const StopChecksScope &) = delete;

private:
    const ompl::base::PlannerTerminationCondition *previous_;
};

/// Whether the calling thread's StopChecksScope condition holds: motion validators then reject at once.
bool motionChecksStopped();

}  // namespace pathlab::core
