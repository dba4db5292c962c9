// Rendered pictures of each planner's best path per scene (pathlab::render through OSMesa).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <vector>

#include "pathlab/core/Comparison.h"
#include "pathlab/core/Problem.h"

namespace pathlab::cli {

double writePictures(const std::filesystem::path &, const core::ComparisonSpec &,
                     const std::vector<std::shared_ptr<core::PlanningProblem>> &,
                     const std::vector<core::RunRecord> &)
{
    std::fprintf(stderr, "pathlab compare: pictures not rendered: this build has no renderer yet\n");
    return 0.0;
}

}  // namespace pathlab::cli
