#pragma once
/// @file
/// Names read from files people share (scene names, obstacle names, planner labels) and what PathLab does with
/// them: it prints them, and it names output files after some of them. Readers check names with these rules
/// where they read them (a located error); writers build file names only through fileInFolder(), so nothing is
/// written outside an output folder whatever a name holds; text from a file is printed through terminalSafe().

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace pathlab::core
{

/// Longest name PathLab accepts, in bytes: a scene name, a planner label and a suffix still fit in one file name
/// (255 bytes on Linux file systems).
inline constexpr std::size_t kMaxNameBytes = 100;

/// Why @p name cannot be a name PathLab prints (an obstacle's name, a scene's description line): empty or blank,
/// over kMaxNameBytes, not UTF-8, or holding a control character (NUL, a line break, ESC, which starts terminal
/// escape sequences, DEL or a C1 control). Empty when it can.
std::string printableNameProblem(std::string_view name);

/// Why @p name cannot be a name output files are named after (a scene's name: `<scene>.log`,
/// `pictures/<scene>_<label>.png`): what printableNameProblem() refuses, a path separator (`/` or `\`), or a name
/// that is `.` or `..`. Empty when it can.
std::string fileNameProblem(std::string_view name);

/// Why @p label cannot be a planner configuration's label: what fileNameProblem() refuses, and the characters
/// comparison files and `--planners` lists use themselves (`#`, `=`, `,`, `;`, a leading `[`), which would not
/// read back from the `comparison.cfg` PathLab writes. Empty when it can.
std::string plannerLabelProblem(std::string_view label);

/// @p folder / (@p name + @p suffix): a file directly inside @p folder. @throws Error naming @p name when it is
/// not a valid file name (fileNameProblem()), or when @p suffix holds a path separator; so a name that slipped
/// past its reader (an API caller, a desktop-app edit) still cannot write outside @p folder.
std::filesystem::path fileInFolder(const std::filesystem::path &folder, std::string_view name, std::string_view suffix);

/// @p text with every byte that could control a terminal shown as `\xNN`: C0 controls (but tab, and line
/// breaks when @p keepLineBreaks), DEL, C1 controls and bytes that are not UTF-8. For printing anything read from
/// a file, a plugin or a record.
std::string terminalSafe(std::string_view text, bool keepLineBreaks = false);

}  // namespace pathlab::core
