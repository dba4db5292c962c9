// pathlab-plot: box plots of a comparison from its results.csv, drawn with Qt Charts on the offscreen
// platform (no display). A separate program from `pathlab` because Qt's GUI module links libOpenGL, which
// must not share a process with OSMesa; `pathlab compare` runs it.
//
// usage: pathlab-plot RESULTS.csv OUTDIR    writes OUTDIR/<scene>_<metric>.png and <scene>_success.png
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "pathlab/charts/ChartMetrics.h"
#include "pathlab/charts/Charts.h"
#include "pathlab/charts/Export.h"
#include "pathlab/charts/Palette.h"
#include "pathlab/core/Names.h"

namespace
{

// RFC 4180 fields: quoted fields may hold commas and doubled quotes.
std::vector<std::string> splitCsv(const std::string &line)
{
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i)
    {
        const char c = line[i];
        if (quoted)
        {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                fields.back() += '"', ++i;
            else if (c == '"')
                quoted = false;
            else
                fields.back() += c;
        }
        else if (c == '"')
            quoted = true;
        else if (c == ',')
            fields.emplace_back();
        else
            fields.back() += c;
    }
    return fields;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc != 3)
    {
        std::fprintf(stderr, "usage: pathlab-plot RESULTS.csv OUTDIR\n");
        return 2;
    }
    std::ifstream in(argv[1]);
    if (!in)
    {
        std::fprintf(stderr, "pathlab-plot: error: %s: cannot read\n", argv[1]);
        return 3;
    }
    std::string line;
    std::getline(in, line);
    const std::vector<std::string> header = splitCsv(line);
    std::map<std::string, std::size_t> column;
    for (std::size_t i = 0; i < header.size(); ++i)
        column[header[i]] = i;
    for (const char *needed : {"scene", "planner", "solved"})
        if (!column.count(needed))
        {
            std::fprintf(stderr, "pathlab-plot: error: %s:1: no '%s' column\n", argv[1], needed);
            return 3;
        }
    // scene -> planner (in first-seen order) -> rows
    std::vector<std::string> scenes;
    std::map<std::string, std::vector<std::string>> planners;
    std::map<std::pair<std::string, std::string>, std::vector<std::vector<std::string>>> rows;
    int lineNumber = 1;
    while (std::getline(in, line))
    {
        ++lineNumber;
        if (line.empty())
            continue;
        std::vector<std::string> f = splitCsv(line);
        if (f.size() != header.size())
        {
            std::fprintf(stderr, "pathlab-plot: error: %s:%d: %zu fields, the header has %zu\n", argv[1], lineNumber,
                         f.size(), header.size());
            return 3;
        }
        const std::string &scene = f[column["scene"]], &planner = f[column["planner"]];
        if (!planners.count(scene))
            scenes.push_back(scene);
        auto &list = planners[scene];
        if (std::find(list.begin(), list.end(), planner) == list.end())
            list.push_back(planner);
        rows[{scene, planner}].push_back(f);
    }
    const std::filesystem::path out = argv[2];
    int written = 0;
    try
    {
        for (const std::string &scene : scenes)
        {
            for (const pathlab::charts::ChartMetric &m : pathlab::charts::kChartMetrics)
            {
                if (!column.count(m.column))
                    continue;
                pathlab::charts::BoxPlotSpec spec;
                spec.title = std::string(m.title) + ": " + scene;
                spec.valueLabel = m.axis;
                spec.unit = m.unit;
                spec.logScale = m.logScale;
                for (const std::string &planner : planners[scene])
                {
                    pathlab::charts::MetricSamples samples;
                    samples.label = planner;
                    samples.color = pathlab::charts::plannerColor(planner);
                    for (const auto &f : rows[{scene, planner}])
                    {
                        const bool solved = f[column["solved"]] == "1";
                        const std::string &v = f[column[m.column]];
                        if ((solved || m.allRuns) && !v.empty())
                            samples.values.push_back(std::stod(v));
                    }
                    spec.series.push_back(samples);
                }
                pathlab::charts::writeBoxPlotPng(
                    spec, pathlab::core::fileInFolder(out, scene, std::string("_") + m.file + ".png"));
                ++written;
            }
            pathlab::charts::BarChartSpec success;
            success.title = "Success rate: " + scene;
            success.valueLabel = "Solved runs";
            success.unit = "%";
            success.maxValue = 100.0;
            success.valueFormat = "%.0f %%";
            for (const std::string &planner : planners[scene])
            {
                const auto &r = rows[{scene, planner}];
                double solved = 0;
                for (const auto &f : r)
                    solved += f[column["solved"]] == "1" ? 1 : 0;
                success.bars.push_back({planner, r.empty() ? 0.0 : 100.0 * solved / static_cast<double>(r.size()),
                                        pathlab::charts::plannerColor(planner)});
            }
            pathlab::charts::writeBarChartPng(success, pathlab::core::fileInFolder(out, scene, "_success.png"));
            ++written;
        }
    }
    catch (const std::exception &e)
    {
        std::fprintf(stderr, "pathlab-plot: error: %s\n", pathlab::core::terminalSafe(e.what()).c_str());
        return 3;
    }
    std::printf("pathlab-plot: %d plots in %s\n", written, out.c_str());
    return 0;
}
