#pragma once
// The files a comparison writes from its run records: OMPL logs, results.csv, summary.md, plots, pictures.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/RunRecord.h"
#include "pathlab/core/Problem.h"

namespace pathlab::cli
{

struct ReportTiming
{
    double total = 0.0;     ///< s
    double plots = 0.0;     ///< s spent drawing plots
    double pictures = 0.0;  ///< s spent rendering best paths
};

/// Writes every report into @p out. @p pictures false skips the rendered pictures (plots are always drawn).
ReportTiming writeReports(const std::filesystem::path &out, const core::ComparisonSpec &spec,
                          const std::vector<std::shared_ptr<core::PlanningProblem>> &problems,
                          const std::vector<std::string> &sceneNames, const std::vector<core::RunRecord> &records,
                          bool pictures);

}  // namespace pathlab::cli
