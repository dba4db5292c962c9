#include "Reports.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "pathlab/core/AtomicFile.h"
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

namespace
{

/// Puts a note on what is missing at the top of summary.md, under its title.
void noteIncomplete(const fs::path &summary, const std::vector<std::string> &incomplete)
{
    std::ifstream in(summary);
    std::stringstream text;
    text << in.rdbuf();
    std::string md = text.str();
    std::string note = "**Reports incomplete.** This comparison's runs and tables are complete, but:\n\n";
    for (const std::string &problem : incomplete)
        note += "- " + problem + "\n";
    note +=
        "\nOnce the cause is fixed, `pathlab merge` of this folder into another `--out` makes every report again "
        "from the runs.\n\n";
    const auto body = md.find("\n\n");
    md.insert(body == std::string::npos ? 0 : body + 2, note);
    core::writeFileAtomically(summary, md);
}

}  // namespace

ReportTiming writeReports(const fs::path &out, const core::ComparisonSpec &spec,
                          const std::vector<std::shared_ptr<core::PlanningProblem>> &problems,
                          const std::vector<std::string> &sceneNames, const std::vector<core::RunRecord> &records,
                          bool pictures)
{
    const auto start = Clock::now();
    ReportTiming timing;
    core::writeComparisonTables(out, spec, problems, sceneNames, records);
    try
    {
        timing.plots = writePlots(out, spec, sceneNames, records);
    }
    catch (const std::exception &e)
    {
        timing.incomplete.push_back(std::string("plots: ") + e.what());
    }
    try
    {
        if (pictures)
            timing.pictures = writePictures(out, spec, problems, records);
    }
    catch (const std::exception &e)
    {
        timing.incomplete.push_back(std::string("pictures: ") + e.what());
    }
    if (!timing.incomplete.empty())
    {
        try
        {
            noteIncomplete(out / "summary.md", timing.incomplete);
        }
        catch (const std::exception &e)
        {
            timing.incomplete.push_back(std::string("the note about it in summary.md: ") + e.what());
        }
    }
    timing.total = since(start);
    return timing;
}

}  // namespace pathlab::cli
