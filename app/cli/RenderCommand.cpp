// `pathlab render SCENE [--result r.json ...] --out image.png [--size WxH] [--view iso] [--geometry collision]`
#include <cstdio>

#include "Commands.h"
#include "Pictures.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Planning.h"
#include "pathlab/core/Problem.h"
#include "pathlab/view/SceneView.h"

namespace pathlab::cli
{

int runRender(const RenderOptions &options)
{
    core::PlanningProblem problem = core::PlanningProblem::load(options.scene);
    std::vector<view::PathView> paths;
    for (const std::string &file : options.results)
    {
        core::PlanResult result = core::readPlanResultJson(file);
        if (!result.jointPath.empty() && result.jointPath.front().size() != problem.robot().dof())
            throw core::Error(file + ": its joint path has " + std::to_string(result.jointPath.front().size()) +
                              " values per state, scene '" + problem.scene().name + "' has " +
                              std::to_string(problem.robot().dof()) + " joints");
        paths.push_back({result.planner, result.jointPath, std::nullopt});
    }
    const auto [width, height] = parseSize(options.size);
    view::ViewOptions viewOptions;
    viewOptions.robotGeometry =
        options.geometry == "collision" ? view::RobotGeometry::Collision : view::RobotGeometry::Visual;
    // Show what `check` would complain about: colliding links and obstacles are highlighted.
    for (const auto *status : {&problem.startStatus(), &problem.goalStatus()})
        for (const auto &pair : status->collision.pairs)
        {
            viewOptions.highlightLinks.push_back(pair.link);
            if (!pair.self)
                viewOptions.highlightObstacles.push_back(pair.other);
        }
    render::Scene scene = view::makeRenderScene(problem, paths, viewOptions);
    PictureWriter writer(width, height);
    writer.write(scene, view::cameraFor(problem, scene, options.view, writer.aspect()), options.out);
    std::printf("rendered %s (%dx%d, %s view, %zu path(s)) with %s\n", options.out.c_str(), width, height,
                options.view.empty() ? "default" : options.view.c_str(), paths.size(), writer.glRenderer().c_str());
    return 0;
}

void renderPlan(const core::PlanningProblem &problem, const core::PlanResult &result, const std::string &file)
{
    std::vector<view::PathView> paths;
    if (!result.jointPath.empty())
        paths.push_back({result.planner, result.jointPath, std::nullopt});
    view::ViewOptions options;
    options.graphVertices = result.graphVertices;
    options.graphEdges = result.graphEdges;
    options.graphLabel = result.planner + " graph (" + std::to_string(result.graphVertices.size()) + " states)";
    render::Scene scene = view::makeRenderScene(problem, paths, options);
    PictureWriter writer(1280, 720);
    writer.write(scene, view::cameraFor(problem, scene, "", writer.aspect()), file);
}

}  // namespace pathlab::cli
