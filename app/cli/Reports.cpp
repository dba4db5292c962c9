#include "Reports.h"

#include <chrono>

#include "pathlab/core/ComparisonTables.h"

namespace pathlab::cli
{

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace
{

double since(Clock::time_point t)
{
    return std::chrono::duration<double>(Clock::now() - t).count();
}

}  // namespace

// Plots and pictures are drawn in ReportPlots.cpp / ReportPictures.cpp.
double writePlots(const fs::path &out, const core::ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                  const std::vector<core::RunRecord> &records);
double writePictures(const fs::path &out, const core::ComparisonSpec &spec,
                     const std::vector<std::shared_ptr<core::PlanningProblem>> &problems,
                     const std::vector<core::RunRecord> &records);

ReportTiming writeReports(const fs::path &out, const core::ComparisonSpec &spec,
                          const std::vector<std::shared_ptr<core::PlanningProblem>> &problems,
                          const std::vector<std::string> &sceneNames, const std::vector<core::RunRecord> &records,
                          bool pictures)
{
    const auto start = Clock::now();
    ReportTiming timing;
    core::writeComparisonTables(out, spec, problems, sceneNames, records);
    timing.plots = writePlots(out, spec, sceneNames, records);
    if (pictures)
        timing.pictures = writePictures(out, spec, problems, records);
    timing.total = since(start);
    return timing;
}

}  // namespace pathlab::cli
