#pragma once
/// @file
/// The paper's scenes as PlanningProblems for the benchmark programs, each loaded once per process.
#include <map>
#include <memory>
#include <string>

#include "pathlab/core/Problem.h"

namespace pathlab::bench
{

/// scenes/paper/@p scene.yaml, loaded on first use and kept for the process. Not thread-safe: benchmark
/// programs call it from their main thread.
inline const core::PlanningProblem &paperProblem(const std::string &scene)
{
    static std::map<std::string, std::unique_ptr<core::PlanningProblem>> cache;
    auto &slot = cache[scene];
    if (!slot)
        slot = std::make_unique<core::PlanningProblem>(
            core::PlanningProblem::load(std::string(PATHLAB_SOURCE_DIR) + "/scenes/paper/" + scene + ".yaml"));
    return *slot;
}

}  // namespace pathlab::bench
