#include "pathlab/core/PaperTable4.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <set>
#include <sstream>

#include "ComparisonFormat.h"
#include "TextHelpers.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

namespace pathlab::core
{

namespace fs = std::filesystem;

namespace
{

constexpr std::array<const char *, 5> kColumns = {"case", "astar_time_taken_s", "bezier_time_taken_s",
                                                  "astar_elapsed_s", "bezier_elapsed_s"};

/// One comma-separated field of a line and where it starts (1-based column).
struct Field
{
    std::string text;
    int column = 0;
};

std::vector<Field> splitFields(const std::string &line)
{
    std::vector<Field> fields;
    std::size_t start = 0;
    while (true)
    {
        const std::size_t comma = line.find(',', start);
        const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        const std::size_t lead = raw.find_first_not_of(" \t");
        fields.push_back({detail::trim(raw), static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1});
        if (comma == std::string::npos)
            return fields;
        start = comma + 1;
    }
}

class Table4Reader
{
public:
    explicit Table4Reader(const fs::path &file) : file_(file) {}

    PaperTable4 read()
    {
        std::istringstream in(readTextFile(file_, "the paper's Table 4"));
        std::string line;
        bool header = false;
        while (std::getline(in, line))
        {
            ++lineNumber_;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (detail::trim(line).empty() || detail::trim(line).front() == '#')
                continue;
            if (!header)
                readHeader(splitFields(line));
            else
                readRow(splitFields(line));
            header = true;
        }
        if (table_.cases.empty())
            fail(0, "",
                 header ? "no cases after the header" :
                          "no header and no cases (expected the columns " + columnList() + ")");
        return table_;
    }

private:
    [[noreturn]] void fail(int column, const std::string &field, const std::string &what) const
    {
        throw Error(formatLocation(file_.string(), lineNumber_, column, field, what));
    }

    static std::string columnList()
    {
        std::string list;
        for (const char *c : kColumns)
            list += (list.empty() ? "" : ", ") + std::string(c);
        return list;
    }

    void readHeader(const std::vector<Field> &fields)
    {
        for (const Field &f : fields)
        {
            std::size_t known = 0;
            while (known < kColumns.size() && f.text != kColumns[known])
                ++known;
            if (known == kColumns.size())
                fail(f.column, f.text, "unknown column (known: " + columnList() + ")");
            for (std::size_t other : order_)
                if (other == known)
                    fail(f.column, f.text, "column named twice");
            order_.push_back(known);
        }
        for (std::size_t c = 0; c < kColumns.size(); ++c)
            if (std::find(order_.begin(), order_.end(), c) == order_.end())
                fail(0, kColumns[c], "missing column (the header names " + columnList() + ")");
    }

    void readRow(const std::vector<Field> &fields)
    {
        if (fields.size() != order_.size())
            fail(0, "",
                 "expected " + std::to_string(order_.size()) + " comma-separated fields, got " +
                     std::to_string(fields.size()));
        PaperCase row;
        for (std::size_t i = 0; i < fields.size(); ++i)
        {
            const Field &f = fields[i];
            const char *column = kColumns[order_[i]];
            switch (order_[i])
            {
                case 0:
                    row.number = caseNumber(f);
                    break;
                case 1:
                    row.astarTaken = seconds(f, column);
                    break;
                case 2:
                    row.bezierTaken = seconds(f, column);
                    break;
                case 3:
                    row.astarElapsed = seconds(f, column);
                    break;
                default:
                    row.bezierElapsed = seconds(f, column);
                    break;
            }
        }
        table_.cases.push_back(row);
    }

    int caseNumber(const Field &f)
    {
        int n = 0;
        const auto [ptr, ec] = std::from_chars(f.text.data(), f.text.data() + f.text.size(), n);
        if (f.text.empty() || ec != std::errc() || ptr != f.text.data() + f.text.size() || n < 1)
            fail(f.column, "case", "expected a whole case number from 1, got '" + f.text + "'");
        if (!numbers_.insert(n).second)
            fail(f.column, "case", "case " + f.text + " is listed twice");
        return n;
    }

    double seconds(const Field &f, const char *column) const
    {
        char *end = nullptr;
        const double v = std::strtod(f.text.c_str(), &end);
        if (f.text.empty() || end != f.text.c_str() + f.text.size() || !std::isfinite(v) || v <= 0.0)
            fail(f.column, column, "expected a positive number of seconds, got '" + f.text + "'");
        return v;
    }

    const fs::path file_;
    int lineNumber_ = 0;
    std::vector<std::size_t> order_;  ///< kColumns index of each of the file's columns
    std::set<int> numbers_;
    PaperTable4 table_;
};

}  // namespace

PaperTable4 readPaperTable4(const fs::path &file)
{
    return Table4Reader(file).read();
}

fs::path paperTable4File()
{
    const fs::path relative = fs::path("paper") / "table4.csv";
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec)
        candidates.push_back(exe.parent_path() / ".." / "share" / "pathlab" / "scenes" / relative);
#ifdef PATHLAB_SOURCE_SCENES_DIR
    candidates.push_back(fs::path(PATHLAB_SOURCE_SCENES_DIR) / relative);
#endif
#ifdef PATHLAB_INSTALL_SCENES_DIR
    candidates.push_back(fs::path(PATHLAB_INSTALL_SCENES_DIR) / relative);
#endif
    std::string tried;
    for (const fs::path &c : candidates)
    {
        if (fs::is_regular_file(c, ec))
            return c.lexically_normal();
        tried += (tried.empty() ? "" : ", ") + c.lexically_normal().string();
    }
    throw Error("the paper's Table 4 (scenes/paper/table4.csv) is not installed; looked in: " + tried);
}

}  // namespace pathlab::core
