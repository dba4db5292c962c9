// libFuzzer harness: the scene reader (parseScene) and what loading a shared scene does next.
// For any input: parseScene either throws pathlab::core::Error or returns a scene that emitScene() writes and
// parseScene() reads back equal (the round trip SceneIO.h promises), whose obstacles become collision objects
// and which, for point robots, PlanningProblem::fromScene() either builds or refuses with Error.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "FuzzSupport.h"
#include "pathlab/core/Problem.h"
#include "pathlab/core/SceneIO.h"

namespace core = pathlab::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string text(reinterpret_cast<const char *>(data), size);
    // Relative URDF paths resolve as for the paper scenes, so the seeds' arm scenes load their robot.
    const std::string base = PATHLAB_FUZZ_SCENE_DIR;
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            const core::Scene scene = core::parseScene(text, "fuzz.yaml", base);
            const std::string emitted = core::emitScene(scene);
            const core::Scene again = core::parseScene(emitted, "fuzz.yaml", base);
            if (!(again == scene))
            {
                std::fprintf(stderr, "pathlab fuzz: emitScene/parseScene round trip changed the scene:\n%s\n",
                             emitted.c_str());
                std::abort();
            }
            (void)core::collisionObstacles(scene);
            // Point robots only: an arm's problem loads its URDF and solves IK (~70 ms a run under ASan), which
            // would cut the fuzzer's speed a hundredfold; fuzz_urdf covers the robot path.
            if (scene.pointRobot() != nullptr)
                (void)core::PlanningProblem::fromScene(scene);
        });
    return 0;
}
