#pragma once
/// @file
/// Planner comparisons, every part: what to compare and its comparison file (ComparisonSpec.h), the run matrix
/// (RunMatrix.h), one run through ompl::tools::Benchmark (BenchmarkRun.h), the runner that `pathlab compare`
/// and the desktop app share (ComparisonRunner.h), run records on disk (RunRecord.h) and comparison folders
/// (ComparisonFolder.h), statistics (RunStatistics.h), the tables (ComparisonTables.h) and the paper's report
/// with its Table 4 (PaperReport.h, PaperTable4.h). Include the part you need; this header is for programs that
/// use most of them.

#include "pathlab/core/BenchmarkRun.h"
#include "pathlab/core/ComparisonFolder.h"
#include "pathlab/core/ComparisonRunner.h"
#include "pathlab/core/ComparisonSpec.h"
#include "pathlab/core/ComparisonTables.h"
#include "pathlab/core/PaperReport.h"
#include "pathlab/core/PaperTable4.h"
#include "pathlab/core/RunMatrix.h"
#include "pathlab/core/RunRecord.h"
#include "pathlab/core/RunStatistics.h"
