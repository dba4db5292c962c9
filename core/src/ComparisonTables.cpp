#include "pathlab/core/ComparisonTables.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ompl/base/PlannerStatus.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>

#include "ComparisonFormat.h"
#include "OmplProtectedAccess.h"
#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/RunStatistics.h"
#include "pathlab/core/StatusWords.h"

namespace pathlab::core
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

void writeOmplLog(const PlanningProblem &problem, const ComparisonSpec &spec, const std::vector<RunRecord> &records,
                  const std::filesystem::path &file)
{
    og::SimpleSetupPtr setup = problem.makeSetup();
    ot::Benchmark::CompleteExperiment exp;
    exp.name = problem.scene().name;
    exp.host = ompl::machine::getHostname();
    exp.cpuInfo = ompl::machine::getCPUInfo();
    exp.startTime = ompl::time::now();
    exp.maxTime = spec.timeLimit;
    exp.maxMem = spec.memoryLimitMb;
    exp.runCount = spec.runs;
    exp.seed = spec.seed;
    exp.totalDuration = 0.0;
    std::ostringstream info;
    setup->getSpaceInformation()->printSettings(info);
    exp.setupInfo = info.str();
    for (const PlannerConfig &config : spec.planners)
    {
        ot::Benchmark::PlannerExperiment planner;
        planner.name = config.label;
        for (const RunRecord &r : records)
        {
            if (r.scene != problem.scene().name || r.label != config.label)
                continue;
            if (planner.common.empty())
                planner.common = r.plannerParams;
            planner.runs.push_back(r.properties);
            exp.totalDuration += std::isfinite(r.number("time")) ? r.number("time") : 0.0;
        }
        if (!planner.runs.empty())
            exp.planners.push_back(planner);
    }
    std::ostringstream out;
    if (!saveBenchmarkLog(*setup, exp, out))
        throw Error(file.string() + ": no runs to write");
    writeFileAtomically(file, out.str());
}

void writeResultsCsv(const std::vector<RunRecord> &records, const std::filesystem::path &file)
{
    auto quote = [](const std::string &s)
    {
        if (s.find_first_of(",\"\n") == std::string::npos)
            return s;
        std::string q = "\"";
        for (char c : s)
            q += c == '"' ? std::string("\"\"") : std::string(1, c);
        return q + "\"";
    };
    std::ostringstream out;
    out << "scene,planner,planner_type,run,seed,status,solved,time_s,memory_mb";
    for (const MetricColumn &c : metricColumns())
    {
        std::string name = c.name;
        std::replace(name.begin(), name.end(), ' ', '_');
        out << "," << name << (c.unit.empty() ? "" : "_" + c.unit);
    }
    out << "\n";
    for (const RunRecord &r : records)
    {
        auto status = r.properties.find("status ENUM");
        std::string statusText;
        if (status != r.properties.end())
        {
            try
            {
                const auto outcome = r.properties.find("outcome STRING");
                statusText = statusWords(static_cast<ob::PlannerStatus::StatusType>(std::stoi(status->second)),
                                         outcome == r.properties.end() ? std::string_view{} : outcome->second);
            }
            catch (const std::exception &)
            {
                statusText = status->second;
            }
        }
        out << quote(r.scene) << "," << quote(r.label) << "," << quote(r.planner) << "," << r.run << "," << r.seed
            << "," << quote(statusText) << "," << (r.solved() ? 1 : 0) << "," << formatNumber(r.number("time")) << ","
            << formatNumber(r.number("memory"));
        for (const MetricColumn &c : metricColumns())
            out << "," << formatNumber(r.number(c.name));
        out << "\n";
    }
    writeFileAtomically(file, out.str());
}

std::string summaryMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                            const std::vector<RunRecord> &records, const PaperTable4 &table4)
{
    std::ostringstream md;
    md << "# PathLab comparison\n\n";
    md << spec.planners.size() << " planner configurations, " << sceneNames.size() << " scenes, " << spec.runs
       << " runs each, " << spec.timeLimit << " s per run, base seed " << spec.seed << ", simplification "
       << (spec.simplify ? "on" : "off") << ". " << records.size() << " runs recorded.\n\n";
    md << "Cells are median [first quartile, third quartile] over the solved runs. A run counts as solved when "
          "the planner returned an exact solution and the path passed PathLab's independent collision re-check "
          "at 10x the planning resolution. Definitions: docs/metrics.md.\n\n";

    // Per scene tables.
    const RunsByCell byCell = groupRuns(records);
    for (const std::string &scene : sceneNames)
    {
        md << "## " << scene << "\n\n";
        md << "| planner | solved | planning time (s) | joint path length (rad) | tool path length (mm) | smoothness | "
              "min clearance (mm) | traversal time (s) |\n";
        md << "|---|---|---|---|---|---|---|---|\n";
        for (const PlannerConfig &p : spec.planners)
        {
            auto it = byCell.find({scene, p.label});
            if (it == byCell.end())
                continue;
            const auto &runs = it->second;
            std::size_t solved = 0, exact = 0;
            for (const RunRecord *r : runs)
            {
                solved += r->solved() ? 1 : 0;
                exact += r->exact() ? 1 : 0;
            }
            md << "| " << p.label << " | " << solved << "/" << runs.size();
            if (exact != solved)
                md << " (" << exact - solved << " more failed the re-check)";
            md << " | " << quartileCell(quartiles(metricValues(runs, "time", false)), 4) << " | "
               << quartileCell(quartiles(metricValues(runs, "joint path length", true)), 3) << " | "
               << quartileCell(quartiles(metricValues(runs, "tool path length", true)), 1) << " | "
               << quartileCell(quartiles(metricValues(runs, "resampled smoothness", true)), 4) << " | "
               << quartileCell(quartiles(metricValues(runs, "min clearance", true)), 1) << " | "
               << quartileCell(quartiles(metricValues(runs, "traversal time", true)), 2) << " |\n";
        }
        md << "\n";
    }
    md << paperReportMarkdown(spec, sceneNames, records, table4);
    return md.str();
}

std::string summaryMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                            const std::vector<RunRecord> &records)
{
    return summaryMarkdown(spec, sceneNames, records, readPaperTable4(paperTable4File()));
}

void writeComparisonTables(const std::filesystem::path &out, const ComparisonSpec &spec,
                           const std::vector<std::shared_ptr<PlanningProblem>> &problems,
                           const std::vector<std::string> &sceneNames, const std::vector<RunRecord> &records)
{
    for (std::size_t s = 0; s < problems.size() && s < sceneNames.size(); ++s)
    {
        std::vector<RunRecord> sceneRecords;
        for (const auto &r : records)
            if (r.scene == sceneNames[s])
                sceneRecords.push_back(r);
        if (!sceneRecords.empty())
            writeOmplLog(*problems[s], spec, sceneRecords, out / (sceneNames[s] + ".log"));
    }
    writeResultsCsv(records, out / "results.csv");
    writeFileAtomically(out / "summary.md", summaryMarkdown(spec, sceneNames, records));
}

}  // namespace pathlab::core
