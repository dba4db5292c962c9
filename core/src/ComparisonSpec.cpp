#include "pathlab/core/ComparisonSpec.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "ComparisonFormat.h"
#include "TextHelpers.h"
#include "pathlab/core/ComparisonInputs.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/PlannerRegistry.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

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
        item = detail::trim(item);
        if (item.empty())
            continue;
        PlannerConfig c;
        if (auto eq = item.find('='); eq != std::string::npos)
        {
            c.label = detail::trim(item.substr(0, eq));
            c.planner = detail::trim(item.substr(eq + 1));
            if (c.label.empty())
                throw Error("--planners: entry '" + item + "' has an empty label (expected LABEL=PLANNER)");
            if (c.planner.empty())
                throw Error("--planners: entry '" + item + "' names no planner (expected LABEL=PLANNER)");
        }
        else
            c.label = c.planner = item;
        if (const std::string problem = plannerLabelProblem(c.label); !problem.empty())
            throw Error("--planners: label " + detail::quote(c.label) + " " + problem);
        for (const auto &other : out)
            if (other.label == c.label)
                throw Error("--planners: '" + c.label + "' is listed twice");
        out.push_back(c);
    }
    if (out.empty())
        throw Error("--planners: no planner given");
    return out;
}

namespace
{

/// readComparisonFile(): one pass over the lines, each error naming the file, line and key.
class ComparisonFileReader
{
public:
    explicit ComparisonFileReader(const std::filesystem::path &file) : file_(file), base_(file.parent_path()) {}

    ComparisonSpec read()
    {
        std::istringstream in(readTextFile(file_, "comparison file"));
        std::string line;
        while (std::getline(in, line))
        {
            ++lineNumber_;
            std::string text = detail::trim(line.substr(0, line.find('#')));
            if (text.empty() || text[0] == ';')
                continue;
            if (text.front() == '[')
            {
                readSectionHeader(text);
                continue;
            }
            auto eq = text.find('=');
            if (eq == std::string::npos)
                fail(section_, "expected 'key = value'");
            const std::string key = detail::trim(text.substr(0, eq));
            const std::string value = detail::trim(text.substr(eq + 1));
            if (section_.empty())
                fail(key, "key outside a section");
            if (section_ == "planner")
                readPlanner(key, value);
            else if (section_ == "inputs")
                readInput(key, value);
            else
                readSetting(key, value);
        }
        checkInputs();
        return spec_;
    }

private:
    [[noreturn]] void fail(const std::string &field, const std::string &what) const
    {
        throw Error(formatLocation(file_.string(), lineNumber_, 0, field, what));
    }

    double toNumber(const std::string &key, const std::string &value, double max) const
    {
        try
        {
            std::size_t used = 0;
            double v = std::stod(value, &used);
            if (used != value.size() || !std::isfinite(v) || v <= 0)
                throw std::invalid_argument(value);
            if (v > max)
                fail(section_ + "." + key, "'" + value + "' is too large (at most " + formatNumber(max) + ")");
            return v;
        }
        catch (const std::logic_error &)  // std::stod's invalid_argument and out_of_range
        {
            fail(section_ + "." + key, "expected a positive number, got '" + value + "'");
        }
    }

    // Whole numbers in [lo, hi]: a fraction or an out-of-range value is refused, never truncated or wrapped.
    unsigned int toCount(const std::string &key, const std::string &value, unsigned long lo, unsigned long hi) const
    {
        unsigned long v = 0;
        const auto [ptr, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
        if (value.empty() || ec != std::errc() || ptr != value.data() + value.size() || v < lo || v > hi)
            fail(section_ + "." + key, "expected a whole number from " + std::to_string(lo) + " to " +
                                           std::to_string(hi) + ", got '" + value + "'");
        return static_cast<unsigned int>(v);
    }

    void readSectionHeader(const std::string &text)
    {
        if (text.back() != ']')
            fail("", "section header without ']'");
        section_ = detail::trim(text.substr(1, text.size() - 2));
        if (section_ != "benchmark" && section_ != "planner" && section_ != "problem" && section_ != "inputs")
            fail(section_, "unknown section (known: [benchmark], [problem], [planner], [inputs])");
    }

    /// `LABEL = [PLANNER] [NAME=VALUE ...] [time_limit=S]`
    void readPlanner(const std::string &key, const std::string &value)
    {
        if (const std::string problem = plannerLabelProblem(key); !problem.empty())
            fail("planner", "label " + detail::quote(key) + " " + problem);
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
        for (const auto &other : spec_.planners)
            if (other.label == c.label)
                fail("planner." + key, "planner configuration '" + key + "' is defined twice");
        spec_.planners.push_back(c);
    }

    /// An [inputs] line (what comparisonFileText() writes): `scene.N = HASH`, `robot.N = HASH PATH`,
    /// `planner.LABEL = HASH`, N counting the scenes from 1.
    void readInput(const std::string &key, const std::string &value)
    {
        const std::string field = "inputs." + key;
        const std::string hash = value.substr(0, value.find(' '));
        if (!isContentHash(hash))
            fail(field, "expected a content hash (fnv1a64: and 16 hex digits), got " + detail::quote(hash));
        RecordedInputs &inputs = spec_.inputs;
        if (key.rfind("planner.", 0) == 0)
        {
            if (!inputs.plannerHashes.emplace(key.substr(8), hash).second)
                fail(field, "given twice");
            return;
        }
        const auto dot = key.find('.');
        const std::string kind = key.substr(0, dot);
        if (dot == std::string::npos || (kind != "scene" && kind != "robot"))
            fail(field, "unknown key (known: scene.N, robot.N, planner.LABEL)");
        const std::size_t index = toCount(key, key.substr(dot + 1), 1, kMaxComparisonCells) - 1;
        if (kind == "scene")
        {
            inputs.sceneHashes.resize(std::max(inputs.sceneHashes.size(), index + 1));
            if (!inputs.sceneHashes[index].empty())
                fail(field, "given twice");
            inputs.sceneHashes[index] = hash;
            return;
        }
        const std::string path = detail::trim(value.substr(hash.size()));
        if (path.empty())
            fail(field, "expected a content hash and the robot file's path");
        inputs.robotFiles.resize(std::max(inputs.robotFiles.size(), index + 1));
        inputs.robotFiles[index].push_back({path, hash});
    }

    /// Recorded inputs, when there are any, cover every scene and configuration of the file and nothing else.
    void checkInputs()
    {
        RecordedInputs &inputs = spec_.inputs;
        if (inputs.empty())
            return;
        lineNumber_ = 0;
        if (inputs.sceneHashes.size() != spec_.scenes.size() || inputs.robotFiles.size() > spec_.scenes.size())
            fail("inputs", "holds hashes of " +
                               std::to_string(std::max(inputs.sceneHashes.size(), inputs.robotFiles.size())) +
                               " scenes; the comparison has " + std::to_string(spec_.scenes.size()));
        for (std::size_t i = 0; i < inputs.sceneHashes.size(); ++i)
            if (inputs.sceneHashes[i].empty())
                fail("inputs.scene." + std::to_string(i + 1), "missing");
        inputs.robotFiles.resize(spec_.scenes.size());
        for (const auto &entry : inputs.plannerHashes)  // not a structured binding: clang 14 cannot capture one
        {
            const std::string &label = entry.first;
            if (std::none_of(spec_.planners.begin(), spec_.planners.end(),
                             [&](const PlannerConfig &p) { return p.label == label; }))
                fail("inputs.planner." + label, "no planner configuration has this label");
        }
        for (const auto &p : spec_.planners)
            if (!inputs.plannerHashes.count(p.label))
                fail("inputs.planner." + p.label, "missing");
    }

    /// A setting given twice would silently keep the last: refused, naming the first line. `scenes` lines add up.
    void refuseRepeat(const std::string &key, const std::string &canonical)
    {
        if (canonical == "scenes")
            return;
        const auto [first, inserted] = settingLines_.emplace(canonical, lineNumber_);
        if (!inserted)
            fail(section_ + "." + key, "set twice (first at line " + std::to_string(first->second) + ")");
    }

    /// A [benchmark] (or [problem]) key.
    void readSetting(const std::string &key, const std::string &value)
    {
        static const std::map<std::string, std::string> kCanonical = {
            {"time", "time_limit"}, {"memory_limit", "mem_limit"}, {"run_count", "runs"}, {"scene", "scenes"}};
        const auto alias = kCanonical.find(key);
        refuseRepeat(key, alias == kCanonical.end() ? key : alias->second);
        if (key == "time_limit" || key == "time")
            spec_.timeLimit = toNumber(key, value, kMaxComparisonTimeLimit);
        else if (key == "mem_limit" || key == "memory_limit")
            spec_.memoryLimitMb = toNumber(key, value, std::numeric_limits<double>::max());
        else if (key == "runs" || key == "run_count")
            spec_.runs = toCount(key, value, 1, kMaxComparisonRuns);
        else if (key == "seed")
            spec_.seed = toCount(key, value, 1, std::numeric_limits<std::uint32_t>::max());
        else if (key == "simplify")
        {
            if (value != "0" && value != "1" && value != "true" && value != "false")
                fail(section_ + "." + key, "expected 0, 1, true or false, got '" + value + "'");
            spec_.simplify = value == "1" || value == "true";
        }
        else if (key == "scenes" || key == "scene")
        {
            std::stringstream words(value);
            std::string word;
            while (words >> word)
                spec_.scenes.push_back(std::filesystem::path(word).is_absolute() ? word : (base_ / word).string());
        }
        else
            fail(section_ + "." + key, "unknown key (known: time_limit, mem_limit, runs, seed, simplify, scenes)");
    }

    const std::filesystem::path file_;
    const std::filesystem::path base_;
    ComparisonSpec spec_;
    std::map<std::string, int> settingLines_;  // canonical setting name -> line it was first set on
    std::string section_;
    int lineNumber_ = 0;
};

}  // namespace

ComparisonSpec readComparisonFile(const std::filesystem::path &file)
{
    return ComparisonFileReader(file).read();
}

std::string comparisonFileText(const ComparisonSpec &spec)
{
    std::ostringstream out;
    out << "# Written by pathlab compare; readable with --config.\n[benchmark]\n";
    out << "time_limit = " << spec.timeLimit << "\nmem_limit = " << spec.memoryLimitMb << "\nruns = " << spec.runs
        << "\nseed = " << spec.seed << "\nsimplify = " << (spec.simplify ? 1 : 0) << "\nscenes =";
    for (const auto &s : spec.scenes)
    {
        const std::string path = std::filesystem::absolute(s).lexically_normal().string();
        // Scene paths are separated by white space and '#' starts a comment: such a path would not read back.
        if (path.find_first_of(" \t\r\n#") != std::string::npos)
            throw Error(path +
                        ": a comparison file cannot name a scene whose path holds white space or '#'; "
                        "rename or move it");
        out << " " << path;
    }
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
    if (!spec.inputs.empty())
    {
        out << "[inputs]\n# Content hashes (FNV-1a 64-bit: change detection, not security) of the files and planner\n"
               "# configurations the runs used; pathlab merge and compare --resume refuse runs when one changed.\n";
        for (std::size_t i = 0; i < spec.inputs.sceneHashes.size(); ++i)
            out << "scene." << i + 1 << " = " << spec.inputs.sceneHashes[i] << "\n";
        for (std::size_t i = 0; i < spec.inputs.robotFiles.size(); ++i)
            for (const InputFile &file : spec.inputs.robotFiles[i])
            {
                if (file.path.find_first_of("\r\n#") != std::string::npos)
                    throw Error(file.path +
                                ": a comparison file cannot name a robot file whose path holds '#' or "
                                "a line break; rename or move it");
                out << "robot." << i + 1 << " = " << file.hash << " " << file.path << "\n";
            }
        for (const auto &p : spec.planners)
        {
            const auto hash = spec.inputs.plannerHashes.find(p.label);
            if (hash != spec.inputs.plannerHashes.end())
                out << "planner." << p.label << " = " << hash->second << "\n";
        }
    }
    return out.str();
}

bool sameComparison(const ComparisonSpec &a, const ComparisonSpec &b)
{
    ComparisonSpec x = a, y = b;
    x.inputs = {};
    y.inputs = {};
    return comparisonFileText(x) == comparisonFileText(y);
}

}  // namespace pathlab::core
