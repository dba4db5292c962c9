#pragma once
/// @file
/// Statistics over run records that every report shares: quartiles and each planner's best run.

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "pathlab/core/RunRecord.h"

namespace pathlab::core
{

/// Quartiles by linear interpolation between order statistics (numpy's default, type 7).
struct Quartiles
{
    std::size_t count = 0;
    double q1 = 0.0, median = 0.0, q3 = 0.0, min = 0.0, max = 0.0;
};
Quartiles quartiles(std::vector<double> values);

/// The best run of each (scene, label): solved and re-checked, shortest joint path.
std::map<std::pair<std::string, std::string>, const RunRecord *> bestRuns(const std::vector<RunRecord> &records);

}  // namespace pathlab::core
