// libFuzzer harness: the comparison-file reader (readComparisonFile), then the run matrix built from what it
// read. For any input it either throws pathlab::core::Error or returns a spec whose run matrix can be built.

#include <string>
#include <vector>

#include "FuzzSupport.h"
#include "pathlab/core/Comparison.h"

namespace core = pathlab::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const auto file = pathlab::fuzz::writeInput(data, size, ".cfg");
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            const core::ComparisonSpec spec = core::readComparisonFile(file);
            std::vector<std::string> names;
            for (std::size_t i = 0; i < spec.scenes.size(); ++i)
                names.push_back("scene" + std::to_string(i));
            (void)core::runMatrix(spec, names);
        });
    return 0;
}
