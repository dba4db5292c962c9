#pragma once
/// @file
/// The tables a comparison writes from its run records: one OMPL benchmark log per scene (what
/// `ompl_benchmark_statistics` reads), results.csv (one row per run) and summary.md.

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/PaperReport.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/RunRecord.h"

namespace pathlab::core
{

/// Writes the per-scene OMPL benchmark log (what `ompl_benchmark_statistics` reads) for the records of
/// @p sceneName, through OMPL's own log writer.
void writeOmplLog(const PlanningProblem &problem, const ComparisonSpec &spec, const std::vector<RunRecord> &records,
                  const std::filesystem::path &file);
/// One row per run, every metric.
void writeResultsCsv(const std::vector<RunRecord> &records, const std::filesystem::path &file);
/// summary.md: per scene and planner, success rate, median and quartiles of each metric; then the paper's
/// Table 4 beside PathLab's measurements and the conclusions drawn from them (paperReportMarkdown(), with
/// @p table4, by default the one readPaperTable4(paperTable4File()) reads).
std::string summaryMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                            const std::vector<RunRecord> &records);
std::string summaryMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                            const std::vector<RunRecord> &records, const PaperTable4 &table4);

/// Writes a comparison's tables into @p out: `<scene>.log` (writeOmplLog()) for every scene with records,
/// `results.csv` and `summary.md`. @p problems and @p sceneNames are parallel (one per scene of @p spec).
/// `pathlab compare` and the desktop app's export both call it, so they write the same files.
void writeComparisonTables(const std::filesystem::path &out, const ComparisonSpec &spec,
                           const std::vector<std::shared_ptr<PlanningProblem>> &problems,
                           const std::vector<std::string> &sceneNames, const std::vector<RunRecord> &records);

}  // namespace pathlab::core
