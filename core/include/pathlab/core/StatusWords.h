#pragma once
/// @file
/// The words PathLab prints for a planner's status: in `pathlab plan`, results.csv and OMPL benchmark logs.

#include <string>
#include <string_view>

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>

namespace pathlab::core
{

/// OMPL's words for @p status (PlannerStatus::asString()), except ABORT, which OMPL 1.5.2 prints as
/// "Unknown status": PathLab writes "Abort", followed by the planner's outcome when it gave one
/// ("Abort: no path at this resolution", "Abort: paper curve collides"; plugins/README.md, PlannerStatus rule).
std::string statusWords(ompl::base::PlannerStatus::StatusType status, std::string_view outcome = {});

/// The outcome words of a PathLab planner's last solve() (planners::toString(SolveOutcome)); empty for a planner
/// that does not report one (OMPL's own).
std::string outcomeWords(const ompl::base::Planner &planner);

/// OMPL's name for ABORT in benchmark logs (the status enum's names), where 1.5.2 writes "Unknown status".
inline constexpr std::string_view kAbortWord = "Abort";

}  // namespace pathlab::core
