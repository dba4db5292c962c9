#include "pathlab/planners/WorkspaceAStar.h"

#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include <ompl/util/Console.h>

#include "CheckedParam.h"
#include "search/WorkspaceGraph.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

WorkspaceAStar::WorkspaceAStar(const ob::SpaceInformationPtr &si, ToolKinematicsPtr kinematics)
  : BestFirstPlanner(si, "WorkspaceAStar", settings_), kinematics_(std::move(kinematics))
{
    specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
    setGraph(std::make_unique<search::WorkspaceGraph>(*this, pis_, settings_, kinematics_));

    declareCheckedParam<double>(params(), "resolution", this, &WorkspaceAStar::setResolution,
                                &WorkspaceAStar::getResolution, "0.:0.001:100.");
    // The six box bounds have no setter of their own in the API (setWorkspaceBounds() sets both corners). Any finite
    // value is taken (CheckedParam refuses the rest).
    const char *axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
        for (const bool upper : {false, true})
        {
            Eigen::Vector3d &corner = upper ? settings_.workspaceMax : settings_.workspaceMin;
            auto param = std::make_shared<CheckedParam<double>>(
                std::string(upper ? "workspace_max_" : "workspace_min_") + axes[a],
                [&corner, a](double v)
                {
                    corner[a] = v;
                    return true;
                },
                [&corner, a] { return corner[a]; });
            param->setRangeSuggestion("-1000.:0.01:1000.");
            params_.add(param);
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

bool WorkspaceAStar::setResolution(double resolution)
{
    if (!(resolution >= 0.0) || !std::isfinite(resolution))
    {
        OMPL_ERROR("%s: resolution must be >= 0 (0 derives it from the workspace box)", getName().c_str());
        return false;
    }
    settings_.resolution = resolution;
    return true;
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
