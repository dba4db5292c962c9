// libFuzzer harness: the run-record reader (runRecordFromJson, what `merge` and `--resume` read from runs/*.jsonl)
// and the check of records against a comparison's matrix (verifyRunRecords). For any line it either throws
// pathlab::core::Error or returns a record that writes back to JSON and reads back equal in its matrix fields;
// verifyRunRecords refuses it (Error) or accepts it only when it is the matrix's own cell.

#include <string>

#include "FuzzSupport.h"
#include "pathlab/core/ComparisonFolder.h"
#include "pathlab/core/RunRecord.h"

namespace core = pathlab::core;

namespace
{

/// A two-scene, two-planner, two-run comparison without scenes loaded: enough for verifyRunRecords().
const core::LoadedComparison &matrix()
{
    static const core::LoadedComparison comparison = []
    {
        core::LoadedComparison c;
        c.spec.runs = 2;
        c.spec.planners = {{"RRTConnect", "RRTConnect", {}, {}}, {"fast", "RRT", {}, {}}};
        c.sceneNames = {"p", "astar_case2"};
        c.cells = core::runMatrix(c.spec, c.sceneNames);
        return c;
    }();
    return comparison;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string line(reinterpret_cast<const char *>(data), size);
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            const core::RunRecord r = core::runRecordFromJson(line, "runs/part.jsonl", 1);
            const core::RunRecord back = core::runRecordFromJson(core::runRecordToJson(r), "written", 1);
            if (back.cell != r.cell || back.scene != r.scene || back.label != r.label || back.run != r.run ||
                back.seed != r.seed || back.sceneHash != r.sceneHash || back.configHash != r.configHash)
            {
                std::fprintf(stderr, "pathlab fuzz: a run record does not read back as written\n");
                std::abort();
            }
            core::verifyRunRecords(matrix(), {r});
            const core::RunCell &cell = matrix().cells.at(r.cell);  // accepted: it must be a cell of the matrix
            if (matrix().sceneNames[cell.scene] != r.scene)
                std::abort();
        });
    return 0;
}
