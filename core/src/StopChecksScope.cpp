#include "pathlab/core/StopChecksScope.h"

namespace pathlab::core
{

namespace
{

thread_local const ompl::base::PlannerTerminationCondition *tlsStop = nullptr;

}  // namespace

StopChecksScope::StopChecksScope(const ompl::base::PlannerTerminationCondition &stop) : previous_(tlsStop)
{
    tlsStop = &stop;
}

StopChecksScope::~StopChecksScope()
{
    tlsStop = previous_;
}

bool motionChecksStopped()
{
    return tlsStop != nullptr && (*tlsStop)();
}

}  // namespace pathlab::core
