#include "pathlab/planners/AStar.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <iomanip>
#include <sstream>
#include <utility>

#include <ompl/util/Console.h>

#include "CheckedParam.h"
#include "search/LatticeGraph.h"

namespace ob = ompl::base;

namespace pathlab::planners
{

namespace
{

std::string formatDouble(double v)
{
    // OMPL deduces parameter types from range strings: doubles need a decimal point.
    std::ostringstream out;
    out << std::showpoint << std::setprecision(6) << v;
    return out.str();
}

}  // namespace

AStar::AStar(const ob::SpaceInformationPtr &si) : BestFirstPlanner(si, "AStar", settings_)
{
    specs_.recognizedGoal = ob::GOAL_ANY;
    setGraph(std::make_unique<search::LatticeGraph>(*this, pis_, settings_));

    // Range hints scale with the space so a generic GUI offers sensible steps.
    double extent = 0.0;
    try
    {
        extent = si->getMaximumExtent();
    }
    catch (const std::exception &)
    {
        // Not every space can say before setup(); the hint then falls back to 0..100.
    }
    const double top = std::isfinite(extent) && extent > 0.0 ? extent / 2.0 : 100.0;
    declareCheckedParam<double>(params(), "resolution", this, &AStar::setResolution, &AStar::getResolution,
                                "0.:" + formatDouble(top / 1000.0) + ":" + formatDouble(top));
    // A free-form list has no numeric range: the hint offers "auto" (use `resolution`), and a list is typed in.
    declareCheckedParam<std::string>(params(), "resolutions", this, &AStar::setResolutions, &AStar::getResolutions,
                                     "auto");
    declareCheckedParam<std::string>(params(), "neighbors", this, &AStar::setNeighbors, &AStar::getNeighbors,
                                     "auto,full,axis");
    declareCheckedParam<bool>(params(), "lazy_edges", this, &AStar::setLazyEdges, &AStar::getLazyEdges, "0,1");
    declareCheckedParam<bool>(params(), "any_angle", this, &AStar::setAnyAngle, &AStar::getAnyAngle, "0,1");
    declareCheckedParam<bool>(params(), "tighten_path", this, &AStar::setTightenPath, &AStar::getTightenPath, "0,1");
    declareCheckedParam<std::string>(params(), "heuristic", this, &AStar::setHeuristic, &AStar::getHeuristic,
                                     "auto,euclidean,octile,manhattan");
}

AStar::~AStar() = default;

void AStar::setup()
{
    BestFirstPlanner::setup();
    // Report an unusable space or settings now; solve() checks again (settings may change after setup()).
    std::vector<search::Lattice::Dimension> dims;
    bool realVectorOnly = false;
    std::string error;
    if (!search::Lattice::analyse(*si_, settings_, dims, realVectorOnly, error))
        OMPL_ERROR("%s: %s", getName().c_str(), error.c_str());
}

void AStar::setSettings(const AStarSettings &settings)
{
    settings_ = settings;
}

const AStarSettings &AStar::getSettings() const
{
    return settings_;
}

bool AStar::setResolution(double resolution)
{
    if (!(resolution >= 0.0) || !std::isfinite(resolution))
    {
        OMPL_ERROR("%s: resolution must be >= 0 (0 derives it from the space)", getName().c_str());
        return false;
    }
    settings_.resolution = resolution;
    return true;
}

double AStar::getResolution() const
{
    return settings_.resolution;
}

bool AStar::setResolutions(const std::string &resolutions)
{
    if (resolutions == "auto")
    {
        settings_.resolutions.clear();
        return true;
    }
    std::string text = resolutions;
    std::replace(text.begin(), text.end(), ',', ' ');
    std::istringstream in(text);
    std::vector<double> values;
    std::string token;
    while (in >> token)
    {
        std::size_t used = 0;
        double v = 0.0;
        try
        {
            v = std::stod(token, &used);
        }
        catch (const std::exception &)
        {
            used = 0;
        }
        if (used != token.size() || !(v > 0.0) || !std::isfinite(v))
        {
            OMPL_ERROR("%s: resolutions must be positive numbers separated by spaces, got '%s'", getName().c_str(),
                       resolutions.c_str());
            return false;
        }
        values.push_back(v);
    }
    settings_.resolutions = std::move(values);
    return true;
}

std::string AStar::getResolutions() const
{
    if (settings_.resolutions.empty())
        return "auto";
    std::ostringstream out;
    out << std::setprecision(17);
    for (std::size_t i = 0; i < settings_.resolutions.size(); ++i)
        out << (i == 0 ? "" : " ") << settings_.resolutions[i];
    return out.str();
}

bool AStar::setNeighbors(const std::string &neighbors)
{
    if (neighbors == "full")
        settings_.neighbors = AStarNeighbors::Full;
    else if (neighbors == "axis")
        settings_.neighbors = AStarNeighbors::Axis;
    else if (neighbors == "auto")
        settings_.neighbors = AStarNeighbors::Auto;
    else
    {
        OMPL_ERROR("%s: neighbors must be 'auto', 'full' or 'axis', got '%s'", getName().c_str(), neighbors.c_str());
        return false;
    }
    return true;
}

std::string AStar::getNeighbors() const
{
    switch (settings_.neighbors)
    {
        case AStarNeighbors::Full:
            return "full";
        case AStarNeighbors::Axis:
            return "axis";
        case AStarNeighbors::Auto:
            break;
    }
    return "auto";
}

bool AStar::setLazyEdges(bool lazy)
{
    settings_.lazyEdges = lazy;
    return true;
}

bool AStar::getLazyEdges() const
{
    return settings_.lazyEdges;
}

bool AStar::setAnyAngle(bool anyAngle)
{
    settings_.anyAngle = anyAngle;
    return true;
}

bool AStar::getAnyAngle() const
{
    return settings_.anyAngle;
}

bool AStar::setTightenPath(bool tighten)
{
    settings_.tightenPath = tighten;
    return true;
}

bool AStar::getTightenPath() const
{
    return settings_.tightenPath;
}

const char *AStar::toString(AStarHeuristic heuristic)
{
    switch (heuristic)
    {
        case AStarHeuristic::Euclidean:
            return "euclidean";
        case AStarHeuristic::Octile:
            return "octile";
        case AStarHeuristic::Manhattan:
            return "manhattan";
        case AStarHeuristic::Auto:
            break;
    }
    return "auto";
}

bool AStar::setHeuristic(const std::string &heuristic)
{
    for (const AStarHeuristic h :
         {AStarHeuristic::Auto, AStarHeuristic::Euclidean, AStarHeuristic::Octile, AStarHeuristic::Manhattan})
        if (heuristic == toString(h))
        {
            settings_.heuristic = h;
            return true;
        }
    OMPL_ERROR("%s: heuristic must be 'auto', 'euclidean', 'octile' or 'manhattan', got '%s'", getName().c_str(),
               heuristic.c_str());
    return false;
}

std::string AStar::getHeuristic() const
{
    return toString(settings_.heuristic);
}

AStarHeuristic AStar::getEffectiveHeuristic() const
{
    return static_cast<const search::LatticeGraph &>(graph()).heuristicUsed();
}

AStarNeighbors AStar::getEffectiveNeighbors() const
{
    std::vector<search::Lattice::Dimension> dims;
    bool realVectorOnly = false;
    std::string error;
    search::Lattice::analyse(*si_, settings_, dims, realVectorOnly, error);
    return search::Lattice::effectiveNeighbors(settings_.neighbors, dims.size());
}

std::vector<double> AStar::getLatticeResolution() const
{
    std::vector<search::Lattice::Dimension> dims;
    bool realVectorOnly = false;
    std::string error;
    std::vector<double> steps;
    if (search::Lattice::analyse(*si_, settings_, dims, realVectorOnly, error))
        for (const search::Lattice::Dimension &d : dims)
            steps.push_back(d.step);
    return steps;
}

}  // namespace pathlab::planners
