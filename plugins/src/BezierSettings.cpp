#include "pathlab/planners/BezierSettings.h"

#include <algorithm>

namespace pathlab::planners
{

BezierSettings withinRanges(BezierSettings settings)
{
    settings.nodes = std::max(2u, settings.nodes);
    settings.resolution = std::min(1.0, std::max(1e-3, settings.resolution));
    settings.maxDegree = std::max(1u, settings.maxDegree);
    settings.shapingBudget = std::min(16.0, std::max(0.0, settings.shapingBudget));
    settings.segmentDegree = std::min(5u, std::max(3u, settings.segmentDegree));
    settings.range = std::max(0.0, settings.range);
    settings.checkSubsteps = std::min(32u, std::max(1u, settings.checkSubsteps));
    settings.fineChecks = std::min(2u, settings.fineChecks);
    settings.fineRadius = std::min(1000.0, std::max(0.0, settings.fineRadius));
    return settings;
}

}  // namespace pathlab::planners
