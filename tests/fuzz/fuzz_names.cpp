// libFuzzer harness: the name rules (Names.h) every reader applies to scene names and planner labels, and the
// file names derived from them. For any bytes: fileInFolder() either throws pathlab::core::Error or gives a file
// directly inside the folder; a name the rules accept holds no separator, control byte or '..'; terminalSafe()
// output holds no control byte but tab.

#include <string>

#include "FuzzSupport.h"
#include "pathlab/core/Names.h"

namespace core = pathlab::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string name(reinterpret_cast<const char *>(data), size);
    const std::string shown = core::terminalSafe(name);
    for (unsigned char c : shown)
        if ((c < 0x20 && c != '\t') || c == 0x7f)
        {
            std::fprintf(stderr, "pathlab fuzz: terminalSafe() let a control byte through\n");
            std::abort();
        }
    if (core::plannerLabelProblem(name).empty() && !core::fileNameProblem(name).empty())
        std::abort();  // a valid label is a valid file name
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            const std::filesystem::path folder = "/out";
            const std::filesystem::path file = core::fileInFolder(folder, name, "_RRTConnect.png");
            if (file.parent_path() != folder || file.filename() == ".." || file.filename() == "." ||
                name.find_first_of(std::string("/\\\0", 3)) != std::string::npos || name.size() > core::kMaxNameBytes)
            {
                std::fprintf(stderr, "pathlab fuzz: fileInFolder() accepted a name that leaves the folder\n");
                std::abort();
            }
        });
    return 0;
}
