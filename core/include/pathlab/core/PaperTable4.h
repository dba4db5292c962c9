#pragma once
/// @file
/// The paper's Table 4 (time taken and elapsed time of its A* and Bezier methods per case), read from the data
/// file beside the paper's scenes, `scenes/paper/table4.csv`.

#include <filesystem>
#include <vector>

namespace pathlab::core
{

/// One row of the paper's Table 4: seconds to traverse from start to target.
struct PaperCase
{
    int number = 0;  ///< the paper's case (scenes astar_caseN, astar_caseN_arm, bezier_caseN)
    double astarTaken = 0.0, bezierTaken = 0.0;
    double astarElapsed = 0.0, bezierElapsed = 0.0;
};

/// The paper's Table 4, in the file's row order.
struct PaperTable4
{
    std::vector<PaperCase> cases;
};

/// Reads a Table 4 file: `#` comment lines, a header naming the columns `case`, `astar_time_taken_s`,
/// `bezier_time_taken_s`, `astar_elapsed_s`, `bezier_elapsed_s` (any order), then one row per case.
/// @throws Error naming the file, line, column and field of what is malformed (a missing or unknown column,
/// a row with too few or too many fields, a case number that is not a whole number or is repeated, a time that
/// is not a positive number), or when the file cannot be read or has no rows.
PaperTable4 readPaperTable4(const std::filesystem::path &file);

/// Where the paper's Table 4 is: `share/pathlab/scenes/paper/table4.csv` beside an installed executable, else
/// the source tree's `scenes/paper/table4.csv` (build trees), else the configured install prefix's.
/// @throws Error naming the places looked in when it is in none.
std::filesystem::path paperTable4File();

}  // namespace pathlab::core
