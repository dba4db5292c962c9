#pragma once
// Text helpers shared by the comparison's files (comparison file, run records, tables, the paper's report).

#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "pathlab/core/RunRecord.h"
#include "pathlab/core/RunStatistics.h"

namespace pathlab::core
{

/// Ten significant digits, as run properties, results.csv and comparison files write numbers; empty for NaN.
std::string formatNumber(double x);
/// Four significant digits, for prose; "n/a" for NaN.
std::string shortNumber(double x);
/// The items written into @p detail, each followed by "; ", without the last separator.
std::string listed(const std::ostringstream &detail);

/// A report cell: "median [q1, q3]" with @p precision decimals, or "–" without values.
std::string quartileCell(const Quartiles &q, int precision);
/// The values of property @p name (without its type) of @p runs; only the solved runs' when @p solvedOnly.
std::vector<double> metricValues(const std::vector<const RunRecord *> &runs, const std::string &name, bool solvedOnly);

/// Records by (scene name, planner label), in record order.
using RunsByCell = std::map<std::pair<std::string, std::string>, std::vector<const RunRecord *>>;
RunsByCell groupRuns(const std::vector<RunRecord> &records);

}  // namespace pathlab::core
