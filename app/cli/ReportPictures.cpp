// Rendered pictures of each planner's best path per scene (pathlab::render through OSMesa): one overview per
// scene with every planner's best path, and one picture per planner.
#include <chrono>
#include <filesystem>
#include <memory>
#include <vector>

#include "Pictures.h"
#include "pathlab/core/Comparison.h"
#include "pathlab/core/Names.h"
#include "pathlab/core/Problem.h"
#include "pathlab/view/SceneView.h"

namespace pathlab::cli
{

double writePictures(const std::filesystem::path &out, const core::ComparisonSpec &spec,
                     const std::vector<std::shared_ptr<core::PlanningProblem>> &problems,
                     const std::vector<core::RunRecord> &records)
{
    const auto start = std::chrono::steady_clock::now();
    const auto best = core::bestRuns(records);
    const std::filesystem::path folder = out / "pictures";
    std::filesystem::create_directories(folder);
    PictureWriter writer(960, 540);
    for (const auto &problem : problems)
    {
        const std::string &scene = problem->scene().name;
        std::vector<view::PathView> all;
        for (std::size_t p = 0; p < spec.planners.size(); ++p)
        {
            auto it = best.find({scene, spec.planners[p].label});
            if (it == best.end())
                continue;
            view::PathView path{spec.planners[p].label, it->second->jointPath,
                                view::plannerColor(spec.planners[p].label)};
            all.push_back(path);
            view::ViewOptions options;
            options.caption = scene + ": " + spec.planners[p].label + " (best of " + std::to_string(spec.runs) + ")";
            render::Scene one = view::makeRenderScene(*problem, {path}, options);
            writer.write(one, view::cameraFor(*problem, one, "", writer.aspect()),
                         core::fileInFolder(folder, scene, "_" + spec.planners[p].label + ".png"));
        }
        view::ViewOptions options;
        options.caption = scene + ": best path of each planner";
        render::Scene overview = view::makeRenderScene(*problem, all, options);
        writer.write(overview, view::cameraFor(*problem, overview, "", writer.aspect()),
                     core::fileInFolder(folder, scene, ".png"));
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace pathlab::cli
