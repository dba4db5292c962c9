// Box plots of a comparison (pathlab::charts, Qt Charts rendered offscreen). Written once the charts
// library lands; until then no plots are drawn and the report says so.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "pathlab/core/Comparison.h"

namespace pathlab::cli {

double writePlots(const std::filesystem::path &, const core::ComparisonSpec &, const std::vector<std::string> &,
                  const std::vector<core::RunRecord> &)
{
    std::fprintf(stderr, "pathlab compare: plots not drawn: this build has no charts library yet\n");
    return 0.0;
}

}  // namespace pathlab::cli
