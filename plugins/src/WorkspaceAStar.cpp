#include "pathlab/planners/WorkspaceAStar.h"

#include <cmath>
#include <string>
#include <utility>

#include <ompl/util/Console.h>

#include "search/WorkspaceGraph.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

WorkspaceAStar::WorkspaceAStar(const ob::SpaceInformationPtr &si, ToolKinematicsPtr kinematics)
  : BestFirstPlanner(si, "WorkspaceAStar", settings_), kinematics_(std::move(kinematics))
{
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    setGraph(std::make_unique<search::WorkspaceGraph>(*this, pis_, settings_, kinematics_));

    declareParam<double>("resolution", this, &WorkspaceAStar::setResolution, &WorkspaceAStar::getResolution,
                         "0.:0.001:100.");
    // The six box bounds have no setter of their own in the API (setWorkspaceBounds() sets both corners).
    const char *axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
    {
        const std::string minName = std::string("workspace_min_") + axes[a];
        const std::string maxName = std::string("workspace_max_") + axes[a];
        params_.declareParam<double>(
            minName, [this, a](double v) { settings_.workspaceMin[a] = v; },
            [this, a] { return settings_.workspaceMin[a]; });
        params_.declareParam<double>(
            maxName, [this, a](double v) { settings_.workspaceMax[a] = v; },
            [this, a] { return settings_.workspaceMax[a]; });
        params_[minName].setRangeSuggestion("-1000.:0.01:1000.");
        params_[maxName].setRangeSuggestion("-1000.:0.01:1000.");
    }
}

WorkspaceAStar::~WorkspaceAStar() = default;

void WorkspaceAStar::setup()
{
    BestFirstPlanner::setup();
    if (!kinematics_)
        OMPL_ERROR("%s: no ToolKinematics set: call setToolKinematics() before planning; solve() will return ABORT",
                   getName().c_str());
}

void WorkspaceAStar::setToolKinematics(ToolKinematicsPtr kinematics)
{
    kinematics_ = std::move(kinematics);
}

const ToolKinematicsPtr &WorkspaceAStar::getToolKinematics() const
{
    return kinematics_;
}

void WorkspaceAStar::setSettings(const WorkspaceAStarSettings &settings)
{
    settings_ = settings;
}

const WorkspaceAStarSettings &WorkspaceAStar::getSettings() const
{
    return settings_;
}

void WorkspaceAStar::setResolution(double resolution)
{
    if (!(resolution >= 0.0) || !std::isfinite(resolution))
    {
        OMPL_ERROR("%s: resolution must be >= 0 (0 derives it from the workspace box)", getName().c_str());
        return;
    }
    settings_.resolution = resolution;
}

double WorkspaceAStar::getResolution() const
{
    return settings_.resolution;
}

void WorkspaceAStar::setWorkspaceBounds(const Eigen::Vector3d &min, const Eigen::Vector3d &max)
{
    settings_.workspaceMin = min;
    settings_.workspaceMax = max;
}

double WorkspaceAStar::getLastResolution() const
{
    return static_cast<const search::WorkspaceGraph &>(graph()).step();
}

}  // namespace pathlab::planners
