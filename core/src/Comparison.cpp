#include "pathlab/core/Comparison.h"
#include "pathlab/core/SceneIO.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>
#include <yaml-cpp/yaml.h>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/JsonWriter.h"
#include "pathlab/core/Metrics.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/Planning.h"
#include "pathlab/planners/BezierFailure.h"

namespace pathlab::core
{

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace
{

/// The items written into @p detail, each followed by "; ", without the last separator.
std::string listed(const std::ostringstream &detail)
{
    std::string text = detail.str();
    if (text.size() >= 2 && text.compare(text.size() - 2, 2, "; ") == 0)
        text.resize(text.size() - 2);
    return text;
}

}  // namespace

namespace
{

std::string trim(const std::string &s)
{
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos)
        return {};
    const auto e = s.find_last_not_of(" \t\r\n");
    return s.substr(b, e - b + 1);
}

std::string formatNumber(double x)
{
    if (!std::isfinite(x))
        return {};
    std::ostringstream out;
    out << std::setprecision(10) << x;
    return out.str();
}

// Four significant digits, for prose.
std::string shortNumber(double x)
{
    if (!std::isfinite(x))
        return "n/a";
    std::ostringstream out;
    out << std::setprecision(4) << x;
    return out.str();
}

// OMPL 1.5.2's RNG::setSeed() logs an error once any RNG exists, but still reseeds the seed generator, so
// every RNG created afterwards (the fresh planner's and its samplers') is deterministic. That is exactly
// what a run needs; the message would only mislead, so it is silenced for this call.
void reseedOmpl(std::uint32_t seed)
{
    const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(seed);
    ompl::msg::setLogLevel(level);
}

// Gives the report writer access to OMPL's experiment record, so the log is written by OMPL's own code.
class LogWriter : public ot::Benchmark
{
public:
    explicit LogWriter(og::SimpleSetup &setup, const std::string &name) : ot::Benchmark(setup, name) {}
    CompleteExperiment &experiment()
    {
        return exp_;
    }
};

}  // namespace

const std::vector<MetricColumn> &metricColumns()
{
    static const std::vector<MetricColumn> columns = {
        {"joint path length", "REAL", "rad", "sum of joint-space segment lengths (point robots: m)"},
        {"tool path length", "REAL", "mm", "tool point travel along the densified path"},
        {"resampled smoothness", "REAL", "", "OMPL's smoothness on the path resampled at equal arc length"},
        {"peak curvature", "REAL", "1/m", "largest curvature of the tool path"},
        {"squared jerk", "REAL", "rad^2/s^5", "integrated squared jerk of the timed trajectory"},
        {"min clearance", "REAL", "mm", "smallest FCL distance to an obstacle along the path"},
        {"traversal time", "REAL", "s",
         "duration under the joint velocity and acceleration limits, following the path without stopping at "
         "small turns (TimingMode::Smooth)"},
        {"traversal time ptp", "REAL", "s",
         "duration as point-to-point moves that stop wherever the path turns (TimingMode::Trapezoidal)"},
        {"recheck valid", "BOOLEAN", "", "independent collision re-check at 10x the planning resolution"},
        {"collision checks", "INTEGER", "", "state validity checks during solve()"},
        {"waypoints", "INTEGER", "", "states in the returned path"},
        {"peak rss", "REAL", "MiB", "the run's process peak resident memory (VmHWM)"},
    };
    return columns;
}

std::vector<PlannerConfig> defaultComparisonPlanners()
{
    std::vector<PlannerConfig> out;
    for (const char *name :
         {"AStar", "WorkspaceAStar", "Bezier", kBezierPaperName, "RRTConnect", "RRTstar", "PRMstar", "BITstar"})
        out.push_back({name, name, {}, std::nullopt});
    return out;
}

std::vector<PlannerConfig> parsePlannerList(const std::string &list)
{
    std::vector<PlannerConfig> out;
    std::stringstream stream(list);
    std::string item;
    while (std::getline(stream, item, ','))
    {
        item = trim(item);
        if (item.empty())
            continue;
        PlannerConfig c;
        if (auto eq = item.find('='); eq != std::string::npos)
        {
            c.label = trim(item.substr(0, eq));
            c.planner = trim(item.substr(eq + 1));
        }
        else
            c.label = c.planner = item;
        for (const auto &other : out)
            if (other.label == c.label)
                throw Error("--planners: '" + c.label + "' is listed twice");
        out.push_back(c);
    }
    if (out.empty())
        throw Error("--planners: no planner given");
    return out;
}

ComparisonSpec readComparisonFile(const std::filesystem::path &file)
{
    std::istringstream in(readTextFile(file, "comparison file"));
    ComparisonSpec spec;
    std::string section;
    std::string line;
    int lineNumber = 0;
    const std::filesystem::path base = file.parent_path();
    auto fail = [&](const std::string &field, const std::string &what)
    {
        throw Error(formatLocation(file.string(), lineNumber, 0, field, what));
    };
    auto toNumber = [&](const std::string &key, const std::string &value, double max)
    {
        try
        {
            std::size_t used = 0;
            double v = std::stod(value, &used);
            if (used != value.size() || !std::isfinite(v) || v <= 0)
                throw std::invalid_argument(value);
            if (v > max)
                fail(section + "." + key, "'" + value + "' is too large (at most " + formatNumber(max) + ")");
            return v;
        }
        catch (const std::logic_error &)  // std::stod's invalid_argument and out_of_range
        {
            fail(section + "." + key, "expected a positive number, got '" + value + "'");
        }
        return 0.0;
    };
    // Whole numbers in [lo, hi]: a fraction or an out-of-range value is refused, never truncated or wrapped.
    auto toCount = [&](const std::string &key, const std::string &value, unsigned long lo, unsigned long hi)
    {
        unsigned long v = 0;
        const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
        if (value.empty() || ec != std::errc() || ptr != value.data() + value.size() || v < lo || v > hi)
            fail(section + "." + key, "expected a whole number from " + std::to_string(lo) + " to " +
                                          std::to_string(hi) + ", got '" + value + "'");
        return static_cast<unsigned int>(v);
    };
    while (std::getline(in, line))
    {
        ++lineNumber;
        std::string text = trim(line.substr(0, line.find('#')));
        if (text.empty() || text[0] == ';')
            continue;
        if (text.front() == '[')
        {
            if (text.back() != ']')
                fail("", "section header without ']'");
            section = trim(text.substr(1, text.size() - 2));
            if (section != "benchmark" && section != "planner" && section != "problem")
                fail(section, "unknown section (known: [benchmark], [problem], [planner])");
            continue;
        }
        auto eq = text.find('=');
        if (eq == std::string::npos)
            fail(section, "expected 'key = value'");
        const std::string key = trim(text.substr(0, eq));
        const std::string value = trim(text.substr(eq + 1));
        if (section.empty())
            fail(key, "key outside a section");
        if (section == "planner")
        {
            PlannerConfig c;
            c.label = key;
            std::stringstream words(value);
            std::string word;
            c.planner = key;
            bool first = true;
            while (words >> word)
            {
                auto peq = word.find('=');
                if (first && peq == std::string::npos)
                    c.planner = word;
                else if (peq == std::string::npos || peq == 0)
                    fail("planner." + key, "expected NAME=VALUE parameters, got '" + word + "'");
                else if (word.substr(0, peq) == "time_limit")
                    c.timeLimit = toNumber(key + ".time_limit", word.substr(peq + 1), kMaxComparisonTimeLimit);
                else
                    c.params.emplace_back(word.substr(0, peq), word.substr(peq + 1));
                first = false;
            }
            for (const auto &other : spec.planners)
                if (other.label == c.label)
                    fail("planner." + key, "planner configuration '" + key + "' is defined twice");
            spec.planners.push_back(c);
        }
        else if (key == "time_limit" || key == "time")
            spec.timeLimit = toNumber(key, value, kMaxComparisonTimeLimit);
        else if (key == "mem_limit" || key == "memory_limit")
            spec.memoryLimitMb = toNumber(key, value, std::numeric_limits<double>::max());
        else if (key == "runs" || key == "run_count")
            spec.runs = toCount(key, value, 1, kMaxComparisonRuns);
        else if (key == "seed")
            spec.seed = toCount(key, value, 1, std::numeric_limits<std::uint32_t>::max());
        else if (key == "simplify")
        {
            if (value != "0" && value != "1" && value != "true" && value != "false")
                fail(section + "." + key, "expected 0, 1, true or false, got '" + value + "'");
            spec.simplify = value == "1" || value == "true";
        }
        else if (key == "scenes" || key == "scene")
        {
            std::stringstream words(value);
            std::string word;
            while (words >> word)
                spec.scenes.push_back(std::filesystem::path(word).is_absolute() ? word : (base / word).string());
        }
        else
            fail(section + "." + key, "unknown key (known: time_limit, mem_limit, runs, seed, simplify, scenes)");
    }
    return spec;
}

std::uint32_t runSeed(unsigned int baseSeed, const std::string &scene, const std::string &label, unsigned int run)
{
    // FNV-1a over the run's identity: stable across processes, platforms and shard layouts.
    std::uint32_t h = 2166136261u;
    auto mix = [&](const std::string &s)
    {
        for (unsigned char c : s)
        {
            h ^= c;
            h *= 16777619u;
        }
        h ^= 0xffu;
        h *= 16777619u;
    };
    mix(std::to_string(baseSeed));
    mix(scene);
    mix(label);
    mix(std::to_string(run));
    return h == 0 ? 1 : h;
}

std::vector<RunCell> runMatrix(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames)
{
    // Checked by division, so the product is formed only once it cannot overflow.
    if (spec.runs != 0 && !sceneNames.empty() &&
        (spec.planners.size() > kMaxComparisonCells / spec.runs ||
         spec.planners.size() * spec.runs > kMaxComparisonCells / sceneNames.size()))
        throw Error("comparison of " + std::to_string(sceneNames.size()) + " scenes x " +
                    std::to_string(spec.planners.size()) + " planner configurations x " + std::to_string(spec.runs) +
                    " runs is more than the " + std::to_string(kMaxComparisonCells) +
                    " runs PathLab does in one comparison");
    std::vector<RunCell> cells;
    cells.reserve(sceneNames.size() * spec.planners.size() * spec.runs);
    for (std::size_t s = 0; s < sceneNames.size(); ++s)
        for (std::size_t p = 0; p < spec.planners.size(); ++p)
            for (unsigned int r = 0; r < spec.runs; ++r)
                cells.push_back({cells.size(), s, p, r, runSeed(spec.seed, sceneNames[s], spec.planners[p].label, r)});
    return cells;
}

std::vector<RunCell> shardCells(const std::vector<RunCell> &cells, unsigned int k, unsigned int n)
{
    if (n == 0 || k == 0 || k > n)
        throw Error("--shard K/N needs 1 <= K <= N, got " + std::to_string(k) + "/" + std::to_string(n));
    std::vector<RunCell> out;
    for (const RunCell &c : cells)
        if (c.index % n == k - 1)
            out.push_back(c);
    return out;
}

double RunRecord::number(const std::string &name) const
{
    for (const char *type : {" REAL", " INTEGER", " BOOLEAN"})
    {
        auto it = properties.find(name + type);
        if (it != properties.end() && !it->second.empty())
        {
            try
            {
                return std::stod(it->second);
            }
            catch (const std::exception &)
            {
                return std::nan("");
            }
        }
    }
    return std::nan("");
}

bool RunRecord::exact() const
{
    auto it = properties.find("status ENUM");
    return it != properties.end() && it->second == std::to_string(static_cast<int>(ob::PlannerStatus::EXACT_SOLUTION));
}

bool RunRecord::solved() const
{
    return exact() && number("recheck valid") == 1.0;
}

RunRecord runCell(const PlanningProblem &problem, const ComparisonSpec &spec, const RunCell &cell)
{
    const PlannerConfig &config = spec.planners.at(cell.planner);
    reseedOmpl(cell.seed);
    og::SimpleSetupPtr setup = problem.makeSetup();
    ot::Benchmark benchmark(*setup, problem.scene().name);
    ob::PlannerPtr planner = PlannerRegistry::global().allocate(config.planner, problem.spaceInformation());
    configurePlanner(problem, *planner);
    applyPlannerParams(*planner, config.params);
    // BIT* names its default k-nearest variant "kBITstar" and refuses (with a warning per run) to be renamed
    // "BITstar", a name OMPL keeps for the r-disc variant; records carry the label either way.
    if (planner->getName() != "k" + config.label)
        planner->setName(config.label);
    dropProgressProperties(*planner);
    benchmark.addPlanner(planner);

    RunRecord record;
    record.cell = cell.index;
    record.scene = problem.scene().name;
    record.label = config.label;
    record.planner = config.planner;
    record.run = cell.run;
    record.seed = cell.seed;

    benchmark.setPreRunEvent([&](const ob::PlannerPtr &) { problem.validityChecker()->resetCheckCount(); });
    benchmark.setPostRunEvent(
        [&](const ob::PlannerPtr &ran, ot::Benchmark::RunProperties &properties)
        {
            const std::uint64_t checks = problem.validityChecker()->checkCount();
            // Bezier and BezierPaper say why a curve failed (interval, link, obstacle): the report quotes it. OMPL's log separates
            // values with ';', so none may appear in one.
            if (const auto *bezier = dynamic_cast<const planners::BezierFailureReporter *>(ran.get());
                bezier && bezier->lastFailure().failed())
            {
                std::string why = bezier->lastFailure().message;
                std::replace(why.begin(), why.end(), ';', ',');
                std::replace(why.begin(), why.end(), '\n', ' ');
                properties["failure STRING"] = why;
            }
            const ob::ProblemDefinitionPtr &pdef = setup->getProblemDefinition();
            properties["collision checks INTEGER"] = std::to_string(checks);
            properties["peak rss REAL"] = formatNumber(currentMemoryUsage().peakRssMiB);
            if (!pdef->hasExactSolution())
            {
                properties["recheck valid BOOLEAN"] = "0";
                return;
            }
            const auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
            const unsigned int dof = problem.spaceInformation()->getStateDimension();
            for (std::size_t i = 0; i < path->getStateCount(); ++i)
            {
                const double *v = path->getState(i)->as<ob::RealVectorStateSpace::StateType>()->values;
                record.jointPath.emplace_back(v, v + dof);
            }
            const PathMetrics m = computeMetrics(problem, record.jointPath);
            properties["joint path length REAL"] = formatNumber(m.jointPathLength);
            properties["tool path length REAL"] = formatNumber(m.toolPathLengthMm);
            properties["resampled smoothness REAL"] = formatNumber(m.smoothness);
            properties["peak curvature REAL"] = formatNumber(m.peakCurvature);
            properties["squared jerk REAL"] = formatNumber(m.integratedSquaredJerk);
            properties["min clearance REAL"] = formatNumber(m.minClearanceMm);
            // The comparison's traversal time follows the path as a trajectory controller would; stopping at every
            // waypoint (point-to-point moves) would penalise finely sampled curves for their sampling.
            properties["traversal time REAL"] = formatNumber(m.traversalTimeSmooth);
            properties["traversal time ptp REAL"] = formatNumber(m.traversalTimeTrapezoidal);
            properties["recheck valid BOOLEAN"] = m.recheckValid ? "1" : "0";
            properties["waypoints INTEGER"] = std::to_string(m.waypoints);
        });

    ot::Benchmark::Request request(config.timeLimit.value_or(spec.timeLimit), spec.memoryLimitMb, 1, 0.05, false, false,
                                   spec.simplify);
    benchmark.benchmark(request);
    const auto &experiment = benchmark.getRecordedExperimentData();
    if (!experiment.planners.empty() && !experiment.planners[0].runs.empty())
    {
        record.properties = experiment.planners[0].runs[0];
        record.plannerParams = experiment.planners[0].common;
    }
    return record;
}

std::string runRecordToJson(const RunRecord &r)
{
    JsonWriter json;
    json.beginObject();
    json.key("cell").value(static_cast<long long>(r.cell));
    json.key("scene").value(r.scene);
    json.key("label").value(r.label);
    json.key("planner").value(r.planner);
    json.key("run").value(static_cast<long long>(r.run));
    json.key("seed").value(static_cast<long long>(r.seed));
    json.key("properties").beginObject();
    for (const auto &[k, v] : r.properties)
        json.key(k).value(v);
    json.endObject();
    json.key("planner_params").beginObject();
    for (const auto &[k, v] : r.plannerParams)
        json.key(k).value(v);
    json.endObject();
    json.key("joint_path").beginArray();
    for (const auto &q : r.jointPath)
        json.array(q);
    json.endArray();
    json.endObject();
    return json.str();
}

RunRecord runRecordFromJson(const std::string &line, const std::string &source, int lineNumber)
{
    RunRecord r;
    try
    {
        // JSON is YAML: yaml-cpp, already a dependency, reads the records.
        YAML::Node n = YAML::Load(line);
        if (!n.IsMap())
            throw Error("not a JSON object");
        r.cell = n["cell"].as<std::size_t>();
        r.scene = n["scene"].as<std::string>();
        r.label = n["label"].as<std::string>();
        r.planner = n["planner"].as<std::string>();
        r.run = n["run"].as<unsigned int>();
        r.seed = n["seed"].as<std::uint32_t>();
        for (const auto &kv : n["properties"])
            r.properties[kv.first.as<std::string>()] = kv.second.as<std::string>();
        for (const auto &kv : n["planner_params"])
            r.plannerParams[kv.first.as<std::string>()] = kv.second.as<std::string>();
        for (const auto &q : n["joint_path"])
            r.jointPath.push_back(q.as<std::vector<double>>());
    }
    catch (const std::exception &e)
    {
        throw Error(formatLocation(source, lineNumber, 0, "", std::string("malformed run record: ") + e.what()));
    }
    return r;
}

std::vector<RunRecord> readRunRecords(const std::filesystem::path &dir)
{
    std::vector<RunRecord> out;
    std::set<std::size_t> seen;
    const std::filesystem::path runs = dir / "runs";
    std::error_code ec;
    if (!std::filesystem::is_directory(runs, ec))
        return out;
    std::vector<std::filesystem::path> files;
    for (const auto &entry : std::filesystem::directory_iterator(runs))
        if (entry.path().extension() == ".jsonl")
            files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    for (const auto &file : files)
    {
        std::ifstream in(file);
        std::string line;
        std::vector<std::string> lines;
        while (std::getline(in, line))
            lines.push_back(line);
        for (std::size_t i = 0; i < lines.size(); ++i)
        {
            if (trim(lines[i]).empty())
                continue;
            try
            {
                RunRecord r = runRecordFromJson(lines[i], file.string(), static_cast<int>(i + 1));
                if (seen.insert(r.cell).second)
                    out.push_back(std::move(r));
            }
            catch (const Error &)
            {
                if (i + 1 == lines.size())
                    continue;  // the run being written when the comparison was killed
                throw;
            }
        }
    }
    std::sort(out.begin(), out.end(), [](const RunRecord &a, const RunRecord &b) { return a.cell < b.cell; });
    return out;
}

void writeOmplLog(const PlanningProblem &problem, const ComparisonSpec &spec, const std::vector<RunRecord> &records,
                  const std::filesystem::path &file)
{
    og::SimpleSetupPtr setup = problem.makeSetup();
    LogWriter writer(*setup, problem.scene().name);
    auto &exp = writer.experiment();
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
    if (!writer.saveResultsToStream(out))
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
                statusText =
                    ob::PlannerStatus(static_cast<ob::PlannerStatus::StatusType>(std::stoi(status->second))).asString();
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

Quartiles quartiles(std::vector<double> values)
{
    values.erase(std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
                 values.end());
    Quartiles q;
    q.count = values.size();
    if (values.empty())
        return q;
    std::sort(values.begin(), values.end());
    auto at = [&](double p)
    {
        const double h = p * static_cast<double>(values.size() - 1);
        const auto lo = static_cast<std::size_t>(std::floor(h));
        const std::size_t hi = std::min(lo + 1, values.size() - 1);
        return values[lo] + (h - static_cast<double>(lo)) * (values[hi] - values[lo]);
    };
    q.min = values.front();
    q.max = values.back();
    q.q1 = at(0.25);
    q.median = at(0.5);
    q.q3 = at(0.75);
    return q;
}

std::map<std::pair<std::string, std::string>, const RunRecord *> bestRuns(const std::vector<RunRecord> &records)
{
    std::map<std::pair<std::string, std::string>, const RunRecord *> best;
    for (const RunRecord &r : records)
    {
        if (!r.solved() || r.jointPath.empty())
            continue;
        auto &slot = best[{r.scene, r.label}];
        if (!slot || r.number("joint path length") < slot->number("joint path length"))
            slot = &r;
    }
    return best;
}

namespace
{

std::string cell(const Quartiles &q, int precision)
{
    if (q.count == 0)
        return "–";
    std::ostringstream out;
    out << std::fixed << std::setprecision(precision) << q.median << " [" << q.q1 << ", " << q.q3 << "]";
    return out.str();
}

std::vector<double> column(const std::vector<const RunRecord *> &runs, const std::string &name, bool solvedOnly)
{
    std::vector<double> out;
    for (const RunRecord *r : runs)
        if (!solvedOnly || r->solved())
            out.push_back(r->number(name));
    return out;
}

struct PaperCase
{
    int number;
    double astarTaken, bezierTaken, astarElapsed, bezierElapsed;
};

// Table 4 of the paper: time taken and elapsed time (s) to traverse from start to target.
const PaperCase kTable4[] = {
    {1, 1.922, 160.424, 0.522, 158.056},
    {2, 3.334, 78.054, 0.906, 73.450},
    {3, 4.671, 95.571, 1.671, 91.782},
};

}  // namespace

std::string summaryMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                            const std::vector<RunRecord> &records)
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
    std::map<std::pair<std::string, std::string>, std::vector<const RunRecord *>> byCell;
    for (const RunRecord &r : records)
        byCell[{r.scene, r.label}].push_back(&r);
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
            md << " | " << cell(quartiles(column(runs, "time", false)), 4) << " | "
               << cell(quartiles(column(runs, "joint path length", true)), 3) << " | "
               << cell(quartiles(column(runs, "tool path length", true)), 1) << " | "
               << cell(quartiles(column(runs, "resampled smoothness", true)), 4) << " | "
               << cell(quartiles(column(runs, "min clearance", true)), 1) << " | "
               << cell(quartiles(column(runs, "traversal time", true)), 2) << " |\n";
        }
        md << "\n";
    }

    // The paper's Table 4 beside PathLab's measurements.
    auto median = [&](const std::string &scene, const std::string &label, const std::string &metric)
    {
        auto it = byCell.find({scene, label});
        if (it == byCell.end())
            return Quartiles{};
        return quartiles(column(it->second, metric, metric != "time"));
    };
    auto solvedShare = [&](const std::string &scene, const std::string &label) -> std::string
    {
        auto it = byCell.find({scene, label});
        if (it == byCell.end())
            return "not run";
        std::size_t solved = 0;
        for (const RunRecord *r : it->second)
            solved += r->solved() ? 1 : 0;
        return std::to_string(solved) + "/" + std::to_string(it->second.size());
    };
    auto has = [&](const std::string &scene)
    {
        return std::find(sceneNames.begin(), sceneNames.end(), scene) != sceneNames.end();
    };
    md << "## The paper's Table 4 beside PathLab\n\n";
    md << "The paper reports, per case, the time taken and the elapsed time for the robot to go from start to "
          "target with its A* and Bezier methods. PathLab reports the planning time and the traversal time of "
          "the planned path timed under the 5250's joint velocity and acceleration limits (A* rows: the planar "
          "A* case and its arm variant; Bezier rows: the Bezier case). Medians over the solved runs.\n\n";
    md << "| case | method | paper: time taken (s) | paper: elapsed (s) | scene | PathLab planner | solved | "
          "planning time (s) | traversal time (s) | path length | smoothness |\n";
    md << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    auto row = [&](const PaperCase &c, const char *method, double taken, double elapsed, const std::string &scene,
                   const std::string &label)
    {
        if (!has(scene))
            return;
        const bool arm = scene.rfind("bezier", 0) == 0 || scene.find("_arm") != std::string::npos;
        // One metric for both: a point robot's joint space is its position, so its joint path length is in m.
        const Quartiles length = median(scene, label, "joint path length");
        std::ostringstream l;
        if (length.count)
            l << std::fixed << std::setprecision(3) << length.median << (arm ? " rad" : " m");
        else
            l << "–";
        auto paperValue = [](double v)
        {
            return std::isfinite(v) ? formatNumber(v) : std::string("–");
        };
        md << "| " << c.number << " | " << method << " | " << paperValue(taken) << " | " << paperValue(elapsed) << " | "
           << scene << " | " << label << " | " << solvedShare(scene, label) << " | "
           << cell(median(scene, label, "time"), 4) << " | " << cell(median(scene, label, "traversal time"), 2) << " | "
           << l.str() << " | " << cell(median(scene, label, "resampled smoothness"), 4) << " |\n";
    };
    for (const PaperCase &c : kTable4)
    {
        const std::string n = std::to_string(c.number);
        for (const PlannerConfig &p : spec.planners)
        {
            const bool astarLike = p.planner == "AStar" || p.planner == "WorkspaceAStar";
            const bool bezierLike = p.planner == "Bezier";
            if (astarLike)
            {
                row(c, "A*", c.astarTaken, c.astarElapsed, "astar_case" + n, p.label);
                row(c, "A*", c.astarTaken, c.astarElapsed, "astar_case" + n + "_arm", p.label);
            }
            if (bezierLike)
                row(c, "Bezier", c.bezierTaken, c.bezierElapsed, "bezier_case" + n, p.label);
            if (p.planner == kBezierPaperName)
                row(c, "Bezier (the paper's curve)", c.bezierTaken, c.bezierElapsed, "bezier_case" + n, p.label);
        }
        for (const PlannerConfig &p : spec.planners)
            if (p.planner != "AStar" && p.planner != "WorkspaceAStar" && p.planner != "Bezier" &&
                p.planner != kBezierPaperName)
                row(c, "OMPL", std::nan(""), std::nan(""), "bezier_case" + n, p.label);
    }
    md << "\n";

    // Conclusions, stated from the measurements.
    md << "### Do the paper's conclusions hold?\n\n";
    auto bestOther =
        [&](const std::string &scene, const std::string &metric, const std::string &exclude, std::string *who)
    {
        double best = std::numeric_limits<double>::infinity();
        for (const PlannerConfig &p : spec.planners)
        {
            if (p.label == exclude)
                continue;
            Quartiles q = median(scene, p.label, metric);
            if (q.count && q.median < best)
            {
                best = q.median;
                *who = p.label;
            }
        }
        return best;
    };
    auto labelOf = [&](const std::string &planner) -> std::string
    {
        for (const PlannerConfig &p : spec.planners)
            if (p.planner == planner)
                return p.label;
        return {};
    };
    const std::string bezier = labelOf("Bezier");
    // The paper's A* is the workspace formulation; the joint-space lattice A* is judged too when it ran.
    std::vector<std::string> astars;
    for (const char *name : {"WorkspaceAStar", "AStar"})
        if (!labelOf(name).empty())
            astars.push_back(labelOf(name));
    if (astars.empty())
        astars.push_back({});
    std::string paperLabel;
    for (const PlannerConfig &p : spec.planners)
        if (p.planner == kBezierPaperName || p.label == kBezierPaperName)
            paperLabel = p.label;
    for (const std::string &astar : astars)
    {
        // 1. A* near-shortest.
        md << "- **A* gives near-shortest paths** (A* = " << (astar.empty() ? std::string("none") : astar) << "). ";
        {
            std::ostringstream detail;
            int near = 0, cases = 0;
            for (const PaperCase &c : kTable4)
            {
                const std::string scene = "astar_case" + std::to_string(c.number);
                if (!has(scene) || astar.empty())
                    continue;
                Quartiles a = median(scene, astar, "joint path length");
                std::string who;
                double other = bestOther(scene, "joint path length", astar, &who);
                if (!a.count)
                    continue;
                ++cases;
                const bool isNear = a.median <= 1.01 * other || !std::isfinite(other);
                near += isNear ? 1 : 0;
                detail << "case " << c.number << ": A* " << std::fixed << std::setprecision(4) << a.median
                       << " m, shortest other "
                       << (std::isfinite(other) ? shortNumber(other) + " m (" + who + ")" : "none") << "; ";
            }
            if (cases == 0)
                md << "Not measured (AStar or the planar A* scenes were not run).\n";
            else
                md << (near == cases ? "Holds" : "Does not hold everywhere") << ": in " << near << " of " << cases
                   << " planar cases A*'s median path is within 1% of the shortest median of all planners ("
                   << listed(detail) << ").\n";
        }
        // 2. Bezier smoother than A*.
        md << "- **Bezier paths are smoother than A*'s** (A* = " << (astar.empty() ? std::string("none") : astar)
           << "). ";
        {
            std::ostringstream detail;
            int smoother = 0, cases = 0;
            for (const std::string &scene : sceneNames)
            {
                if (astar.empty() || bezier.empty())
                    break;
                Quartiles a = median(scene, astar, "resampled smoothness");
                Quartiles b = median(scene, bezier, "resampled smoothness");
                if (!a.count || !b.count)
                    continue;
                ++cases;
                smoother += b.median < a.median ? 1 : 0;
                Quartiles ca = median(scene, astar, "peak curvature");
                Quartiles cb = median(scene, bezier, "peak curvature");
                detail << scene << ": Bezier " << shortNumber(b.median) << " vs A* " << shortNumber(a.median);
                if (ca.count && cb.count)
                    detail << ", peak tool-path curvature " << shortNumber(cb.median) << " vs "
                           << shortNumber(ca.median) << " 1/m";
                detail << "; ";
            }
            if (cases == 0)
                md << "Not measured (no scene where both solved).\n";
            else
                md << (smoother == cases ? "Holds" : (smoother == 0 ? "Does not hold" : "Holds only partly"))
                   << ": Bezier's "
                   << "median OMPL smoothness (lower is smoother) is lower in " << smoother << " of " << cases
                   << " scenes where both solved (" << listed(detail) << ").\n";
        }
        // 3. Traversal time.
        md << "- **A* paths are faster to traverse than Bezier paths** (the paper's Table 4; A* = "
           << (astar.empty() ? std::string("none") : astar) << "). ";
        {
            std::ostringstream detail;
            int faster = 0, cases = 0;
            for (const std::string &scene : sceneNames)
            {
                if (astar.empty() || bezier.empty())
                    break;
                Quartiles a = median(scene, astar, "traversal time");
                Quartiles b = median(scene, bezier, "traversal time");
                if (!a.count || !b.count)
                    continue;
                ++cases;
                faster += a.median < b.median ? 1 : 0;
                detail << scene << ": A* " << shortNumber(a.median) << " s vs Bezier " << shortNumber(b.median)
                       << " s; ";
            }
            if (cases == 0)
                md << "Not measured.\n";
            else
                md << "A* is faster in " << faster << " of " << cases << " scenes where both solved (" << listed(detail)
                   << "). The paper's gap (A* 0.5-1.7 s against Bezier 73-158 s of elapsed time) is far larger than "
                      "anything a path's geometry explains under the same joint limits: it reflects the paper's "
                      "implementation (its Bezier method moved the arm through 100s of IK points), not the methods.\n";
        }
    }
    // 4. The paper's own curves.
    md << "- **Are the paper's own Bezier curves collision-free for the arm?** ";
    if (paperLabel.empty())
        md << "Not measured (" << kBezierPaperName << " was not run).\n";
    else
    {
        std::ostringstream detail;
        int free = 0, cases = 0;
        for (const PaperCase &c : kTable4)
        {
            const std::string scene = "bezier_case" + std::to_string(c.number);
            auto it = byCell.find({scene, paperLabel});
            if (it == byCell.end())
                continue;
            ++cases;
            bool ok = !it->second.empty() && it->second.front()->solved();
            free += ok ? 1 : 0;
            detail << "case " << c.number << ": ";
            if (ok)
                detail << "collision-free";
            else if (it->second.empty())
                detail << "not run";
            else
            {
                const RunRecord &r = *it->second.front();
                auto failure = r.properties.find("failure STRING");
                detail << (failure != r.properties.end() && !failure->second.empty() ? failure->second :
                                                                                       std::string("no valid path"));
            }
            detail << "; ";
        }
        md << free << " of " << cases << " (" << listed(detail)
           << "). The curve is deterministic, so one run decides; a failure gives the planner's own account: the "
              "curve-parameter interval and the colliding links and obstacles.\n";
    }
    md << "\n";
    return md.str();
}

std::string comparisonFileText(const ComparisonSpec &spec)
{
    std::ostringstream out;
    out << "# Written by pathlab compare; readable with --config.\n[benchmark]\n";
    out << "time_limit = " << spec.timeLimit << "\nmem_limit = " << spec.memoryLimitMb << "\nruns = " << spec.runs
        << "\nseed = " << spec.seed << "\nsimplify = " << (spec.simplify ? 1 : 0) << "\nscenes =";
    for (const auto &s : spec.scenes)
        out << " " << std::filesystem::absolute(s).lexically_normal().string();
    out << "\n[planner]\n";
    for (const auto &p : spec.planners)
    {
        out << p.label << " = " << p.planner;
        for (const auto &[k, v] : p.params)
            out << " " << k << "=" << v;
        if (p.timeLimit)
            out << " time_limit=" << *p.timeLimit;
        out << "\n";
    }
    return out.str();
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
