#pragma once
// A curve walked node by node: its states after the start state, and what the checks found at each node.

#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

#include "StateList.h"
#include "pathlab/planners/BezierFailure.h"

namespace pathlab::planners::bezier
{

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

/// How a curve node became a state.
enum class NodeMap : char
{
    Ok,
    Unreachable,  ///< no configuration for the tool point (workspace curves)
    Jump          ///< the configuration jumped from the previous node's (workspace curves)
};

/// How much of a curve a trace looks at.
enum class TraceMode
{
    FirstFailure,  ///< stop at the first failing node (repair: only "does it fail" matters)
    FirstRun,      ///< stop when the first failing run ends (shaping: where and how long)
    Full           ///< everything (the paper's curve: report every interval)
};

/// A curve walked node by node: the states after the start state, and what was found.
struct Trace
{
    explicit Trace(const ompl::base::SpaceInformation *si, StateCache *cache = nullptr) : states(si, cache) {}
    StateList states;
    std::vector<double> lambdas;
    std::vector<NodeMap> mapping;
    std::vector<char> valid;
    std::vector<char> fine;       // the step into the node has had its fine checks
    std::vector<char> probed;     // a probe pass checked the node's validity
    std::vector<char> certified;  // the validity checker vouched for the node's neighbourhood (ValidityCertifier)
    std::vector<BezierCurveIssue> issues;
    std::vector<std::pair<std::size_t, std::size_t>> issueNodes;  // first and last node of each issue
    bool complete = false;
    bool timedOut = false;

    bool ok() const
    {
        return complete && issues.empty();
    }
    const ompl::base::State *last(const ompl::base::State *start) const
    {
        return states.empty() ? start : states.back();
    }
    void reset()
    {
        states.clear();
        lambdas.clear();
        mapping.clear();
        valid.clear();
        fine.clear();
        probed.clear();
        certified.clear();
        issues.clear();
        issueNodes.clear();
        complete = false;
        timedOut = false;
    }
    /// Turns a complete, valid trace into one failing at node @p i (a fine check found a collision there).
    void failAt(std::size_t i)
    {
        valid[i] = 0;
        issues.push_back(BezierCurveIssue{BezierFailureKind::Collision, lambdas[i], lambdas[i], 0, {}});
        issueNodes.emplace_back(i, i);
    }
};

}  // namespace pathlab::planners::bezier
