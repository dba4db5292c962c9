#pragma once
// The one place PathLab reaches members that OMPL 1.5.2 keeps protected. Each is needed because OMPL offers no
// public way to do it (checked against 1.5.2's headers; look again on an OMPL upgrade):
//   - Planner::plannerProgressProperties_: planners add progress properties in their constructors and OMPL has
//     a const getter, but no way to remove one; Benchmark starts a sampling thread whenever the map is not empty.
//   - Benchmark::exp_: saveResultsToStream() writes OMPL's log format only from the experiment benchmark()
//     itself recorded, and there is no setter; logs of runs recorded elsewhere (worker processes, shards,
//     resumed comparisons) need it filled in.
// Both go through a class derived from OMPL's, which may name its base's protected members (standard C++; no
// `#define protected public`, no layout assumptions).

#include <ostream>

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

namespace pathlab::core
{

/// Empties @p planner's progress properties (Planning.h's dropProgressProperties() says why).
void clearPlannerProgressProperties(ompl::base::Planner &planner);

/// Writes @p experiment in OMPL's benchmark log format, through OMPL's own Benchmark::saveResultsToStream().
/// @p setup is only what Benchmark's constructor requires; nothing is planned. False when there are no runs.
bool saveBenchmarkLog(ompl::geometric::SimpleSetup &setup, const ompl::tools::Benchmark::CompleteExperiment &experiment,
                      std::ostream &out);

}  // namespace pathlab::core
