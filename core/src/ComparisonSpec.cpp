#include "pathlab/core/ComparisonSpec.h"

#include <charconv>
#include <cstdint>
#include <cmath>
#include <limits>
#include <sstream>

#include "ComparisonFormat.h"
#include "TextHelpers.h"
#include "pathlab/core/Error.h"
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
            else
                readSetting(key, value);
        }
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
        if (section_ != "benchmark" && section_ != "planner" && section_ != "problem")
            fail(section_, "unknown section (known: [benchmark], [problem], [planner])");
    }

    /// `LABEL = [PLANNER] [NAME=VALUE ...] [time_limit=S]`
    void readPlanner(const std::string &key, const std::string &value)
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
        for (const auto &other : spec_.planners)
            if (other.label == c.label)
                fail("planner." + key, "planner configuration '" + key + "' is defined twice");
        spec_.planners.push_back(c);
    }

    /// A [benchmark] (or [problem]) key.
    void readSetting(const std::string &key, const std::string &value)
    {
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

}  // namespace pathlab::core
