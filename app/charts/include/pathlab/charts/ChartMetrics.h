#pragma once
/// @file
/// The run metrics PathLab draws as box plots, in one table for `pathlab-plot` (which reads results.csv) and
/// the desktop app (which holds run records), so a report's chart and the app's chart of the same metric are
/// titled, labelled and scaled alike. Plain data, no Qt.

#include <array>

namespace pathlab::charts
{

/// One chartable metric: where to find it, and how to draw it.
struct ChartMetric
{
    const char *property;   ///< run property name, as in the OMPL log (core::RunRecord::number())
    const char *column;     ///< results.csv column
    const char *file;       ///< PNG file stem in pathlab-plot's output (`SCENE_FILE.png`)
    const char *title;      ///< chart title
    const char *menu;       ///< the app's metric menu entry: short, the combo box's width is the dock's
    const char *axis;       ///< value axis label
    const char *shortAxis;  ///< value axis label where the chart is small (the app's dock)
    const char *unit;       ///< unit shown on the axis ("" for none)
    bool logScale;          ///< spans decades: log axis
    bool allRuns;           ///< unsolved runs count too (planning time); path metrics use solved runs only
};

inline constexpr std::array<ChartMetric, 6> kChartMetrics{{
    {"time", "time_s", "planning_time", "Planning time", "Planning time", "Planning time", "Time", "s", true, true},
    {"joint path length", "joint_path_length_rad", "path_length", "Path length (joint space)",
     "Path length (joint space)", "Path length", "Length", "rad", false, false},
    {"tool path length", "tool_path_length_mm", "tool_path_length", "Tool path length", "Tool path length",
     "Tool path length", "Tool path", "mm", false, false},
    {"resampled smoothness", "resampled_smoothness", "smoothness", "Smoothness (OMPL, resampled; lower is smoother)",
     "Smoothness (lower is smoother)", "Smoothness", "Smoothness", "", true, false},
    {"min clearance", "min_clearance_mm", "clearance", "Minimum clearance", "Minimum clearance", "Clearance",
     "Clearance", "mm", false, false},
    {"traversal time", "traversal_time_s", "traversal_time", "Traversal time under the joint limits", "Traversal time",
     "Traversal time", "Traversal", "s", false, false},
}};

}  // namespace pathlab::charts
