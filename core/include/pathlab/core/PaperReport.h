#pragma once
/// @file
/// summary.md's section on the paper: its Table 4 beside PathLab's measurements, and whether each of the
/// paper's conclusions holds on them.

#include <string>
#include <vector>

#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/PaperTable4.h"
#include "pathlab/core/RunRecord.h"

namespace pathlab::core
{

/// The section, from "## The paper's Table 4 beside PathLab" on. Scenes are matched to the paper's cases by
/// name (astar_caseN, astar_caseN_arm, bezier_caseN); planners by registry name (AStar and WorkspaceAStar are
/// the paper's A*, Bezier its Bezier method, BezierPaper the paper's own curves, the rest OMPL's).
std::string paperReportMarkdown(const ComparisonSpec &spec, const std::vector<std::string> &sceneNames,
                                const std::vector<RunRecord> &records, const PaperTable4 &table4);

}  // namespace pathlab::core
