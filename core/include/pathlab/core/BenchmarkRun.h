#pragma once
/// @file
/// One comparison run: one cell of the run matrix, planned once through ompl::tools::Benchmark with PathLab's
/// metrics added as run properties.

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/RunMatrix.h"
#include "pathlab/core/RunRecord.h"

namespace pathlab::core
{

/// Runs one cell: seeds OMPL from the cell (SeedScope, SamplerSeeding::ProcessGenerator), allocates a fresh
/// planner, and runs it once through ompl::tools::Benchmark on a fresh SimpleSetup of @p problem, adding
/// PathLab's metrics (metricColumns()) in the post-run event. The result depends only on the cell as long as no
/// other thread of the process draws from OMPL's generator meanwhile (ComparisonRunner.h).
RunRecord runCell(const PlanningProblem &problem, const ComparisonSpec &spec, const RunCell &cell);

}  // namespace pathlab::core
