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
    /// What could not be made ("plots: ..."), also said at the top of summary.md; empty when every report was.
    std::vector<std::string> incomplete;
};

/// Writes every report into @p out. @p pictures false skips the rendered pictures (plots are always drawn). The
/// tables come first: when the plots or pictures then fail (a full disk, no pathlab-plot), the tables stay and
/// summary.md says what is missing and why (ReportTiming::incomplete). @throws Error when the tables fail.
ReportTiming writeReports(const std::filesystem::path &out, const core::ComparisonSpec &spec,
                          const std::vector<std::shared_ptr<core::PlanningProblem>> &problems,
                          const std::vector<std::string> &sceneNames, const std::vector<core::RunRecord> &records,
                          bool pictures);

}  // namespace pathlab::cli
