// Issue 6, "Inputs": the rows of docs/robustness.md that are core API calls rather than `pathlab` commands
// (MoveIt .scene import has no command of its own). As in tests/cli/test_robustness.cpp, each row's fixture
// builds the input, the row's call must be the fixture's, the error must contain the row's message, and rows
// and fixtures must match one to one. PATHLAB_ROBUSTNESS_PRINT=1 prints the actual outcomes.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "pathlab/core/Error.h"
#include "pathlab/core/SceneIO.h"

#include "../support/RobustnessTable.h"

using namespace pathlab::core;
namespace fs = std::filesystem;

namespace
{

using Row = pathlab::test::RobustnessRow;

/// Rows whose command is a core call (not `pathlab ...`).
std::vector<Row> coreRows()
{
    std::vector<Row> rows;
    for (Row &row : pathlab::test::robustnessRows(std::string(PATHLAB_SOURCE_DIR) + "/docs/robustness.md"))
        if (row.command.find("pathlab ") == std::string::npos)
            rows.push_back(std::move(row));
    return rows;
}

const std::string kMoveIt =
    "pathlab_table\n* table\n1\nbox\n1.2 0.8 0.04\n0.5 0 0.38\n0 0 0 1\n0.6 0.4 0.2 1\n"
    "* ball\n1\nsphere\n0.05\n0.4 0.1 0.45\n0 0 0 1\n0 0 0 0\n.\n";

std::string replaced(std::string text, const std::string &from, const std::string &to)
{
    const auto at = text.find(from);
    if (at != std::string::npos)
        text.replace(at, from.size(), to);
    return text;
}

using Fixture = std::function<std::string(const fs::path &dir)>;

std::map<std::string, Fixture> fixtures()
{
    std::map<std::string, Fixture> f;
    auto moveit = [&f](const std::string &id, std::function<std::string()> text)
    {
        f[id] = [text](const fs::path &dir)
        {
            std::ofstream(dir / "m.scene", std::ios::binary) << text();
            return std::string("importMoveItScene(DIR/m.scene)");
        };
    };
    moveit("moveit-empty", [] { return std::string(); });
    moveit("moveit-binary", [] { return std::string("pathlab\0\x01\x02", 10); });
    moveit("moveit-truncated", [] { return kMoveIt.substr(0, kMoveIt.find("0.4 0.1 0.45") + 8); });
    moveit("moveit-wrong-type", [] { return replaced(kMoveIt, "1.2 0.8 0.04", "1.2 wide 0.04"); });
    moveit("moveit-nan", [] { return replaced(kMoveIt, "0.05\n", "nan\n"); });
    moveit("moveit-negative-size", [] { return replaced(kMoveIt, "1.2 0.8 0.04", "1.2 -0.8 0.04"); });
    moveit("moveit-unknown-shape", [] { return replaced(kMoveIt, "sphere", "blob"); });
    moveit("moveit-plane", [] { return replaced(kMoveIt, "sphere", "plane"); });
    // A mesh triangle naming vertex 7 of 3.
    moveit("moveit-mesh-bad-index",
           [] { return replaced(kMoveIt, "sphere\n0.05", "mesh\n3 1\n0 0 0\n1 0 0\n0 1 0\n0 1 7"); });
    moveit("moveit-huge-count", [] { return replaced(kMoveIt, "* table\n1\n", "* table\n99999999999\n"); });
    moveit("moveit-zero-quaternion", [] { return replaced(kMoveIt, "0.5 0 0.38\n0 0 0 1", "0.5 0 0.38\n0 0 0 0"); });
    f["moveit-missing"] = [](const fs::path &)
    {
        return std::string("importMoveItScene(DIR/none.scene)");
    };
    return f;
}

std::string substituted(std::string text, const fs::path &dir)
{
    for (auto at = text.find("DIR"); at != std::string::npos; at = text.find("DIR", at + dir.string().size()))
        text.replace(at, 3, dir.string());
    return text;
}

TEST(InputRobustness, EveryCoreRowGivesItsError)
{
    const auto rows = coreRows();
    const auto all = fixtures();
    const bool print = std::getenv("PATHLAB_ROBUSTNESS_PRINT") != nullptr;
    std::set<std::string> seen;
    for (const Row &row : rows)
    {
        seen.insert(row.id);
        EXPECT_TRUE(all.count(row.id)) << "docs/robustness.md:" << row.line << ": row '" << row.id
                                       << "' is neither a pathlab command nor a fixture here";
    }
    const fs::path root = fs::temp_directory_path() / ("pathlab_input_robustness_" + std::to_string(::getpid()));
    fs::remove_all(root);
    for (const auto &[id, fixture] : all)
    {
        SCOPED_TRACE(id);
        EXPECT_TRUE(print || seen.count(id)) << "fixture '" << id << "' has no row in docs/robustness.md";
        const fs::path dir = root / id;
        fs::create_directories(dir);
        const std::string call = fixture(dir);
        std::string message;
        try
        {
            importMoveItScene(dir / (call.find("none.scene") != std::string::npos ? "none.scene" : "m.scene"));
        }
        catch (const Error &e)
        {
            message = e.what();
        }
        if (print)
        {
            std::string shown = message;
            for (auto at = shown.find(dir.string()); at != std::string::npos; at = shown.find(dir.string()))
                shown.replace(at, dir.string().size(), "DIR");
            std::printf("| `%s` | MoveIt .scene | | `%s` | Error | `%s` |\n", id.c_str(), call.c_str(), shown.c_str());
            continue;
        }
        for (const Row &row : rows)
            if (row.id == id)
            {
                EXPECT_EQ(row.command, call) << "docs/robustness.md:" << row.line;
                EXPECT_FALSE(message.empty()) << call << " did not throw";
                EXPECT_NE(message.find(substituted(row.message, dir)), std::string::npos)
                    << "docs/robustness.md:" << row.line << "\nexpected: " << substituted(row.message, dir)
                    << "\ngot: " << message;
            }
    }
    fs::remove_all(root);
}

}  // namespace
