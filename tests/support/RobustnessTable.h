#pragma once
/// @file
/// The rows of docs/robustness.md, read by the tests that run them (tests/cli/test_robustness.cpp runs the
/// `pathlab` commands, tests/core/test_input_robustness.cpp the core calls), so that page and tests agree.

#include <fstream>
#include <string>
#include <vector>

namespace pathlab::test
{

/// One row: | `id` | input | what is wrong | `command` | exit | `message` |.
struct RobustnessRow
{
    std::string id, input, wrong, command, exit, message;
    int line = 0;  ///< line in docs/robustness.md
};

inline std::string trimmed(const std::string &s)
{
    const auto a = s.find_first_not_of(" \t");
    const auto b = s.find_last_not_of(" \t");
    return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

/// `text` -> text (the table writes ids, commands and messages as code, with `\|` for a literal bar).
inline std::string unquoted(std::string s)
{
    s = trimmed(s);
    if (s.size() >= 2 && s.front() == '`' && s.back() == '`')
        s = s.substr(1, s.size() - 2);
    std::string out;
    for (std::size_t i = 0; i < s.size(); ++i)
        if (!(s[i] == '\\' && i + 1 < s.size() && s[i + 1] == '|'))
            out += s[i];
    return out;
}

/// Every row of every table in @p file whose first cell is a `row-id`.
inline std::vector<RobustnessRow> robustnessRows(const std::string &file)
{
    std::ifstream in(file);
    std::vector<RobustnessRow> rows;
    std::string line;
    int number = 0;
    while (std::getline(in, line))
    {
        ++number;
        if (line.rfind("| `", 0) != 0)
            continue;
        std::vector<std::string> cells;
        std::string cell;
        for (std::size_t i = 1; i < line.size(); ++i)
        {
            if (line[i] == '|' && line[i - 1] != '\\')
            {
                cells.push_back(cell);
                cell.clear();
            }
            else
                cell += line[i];
        }
        if (cells.size() < 6)
            continue;
        rows.push_back({unquoted(cells[0]), trimmed(cells[1]), trimmed(cells[2]), unquoted(cells[3]), trimmed(cells[4]),
                        unquoted(cells[5]), number});
    }
    return rows;
}

}  // namespace pathlab::test
