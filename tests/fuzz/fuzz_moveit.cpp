// libFuzzer harness: the MoveIt `.scene` importer (importMoveItScene). For any input it either throws
// pathlab::core::Error or returns obstacles that become collision objects, and that scene (given a robot, as
// `pathlab` import does before saving) is written by emitScene() and read back equal by parseScene(): an
// imported scene can always be saved and opened again.

#include <cstdio>
#include <cstdlib>
#include <string>

#include "FuzzSupport.h"
#include "pathlab/core/SceneIO.h"

namespace core = pathlab::core;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const auto file = pathlab::fuzz::writeInput(data, size, ".scene");
    core::Scene scene;
    bool imported = false;
    pathlab::fuzz::expectOnlyErrors(
        [&]
        {
            scene = core::importMoveItScene(file);
            (void)core::collisionObstacles(scene);
            imported = true;
        });
    if (!imported)
        return 0;
    core::UrdfRobot robot;
    robot.urdf = "robot.urdf";
    robot.urdfPath = scene.baseDir / "robot.urdf";
    scene.robot.model = robot;
    const std::string emitted = core::emitScene(scene);
    try
    {
        const core::Scene again = core::parseScene(emitted, scene.sourceName, scene.baseDir);
        if (!(again == scene))
        {
            std::fprintf(stderr, "pathlab fuzz: the imported scene changed when saved and read back:\n%s\n",
                         emitted.c_str());
            std::abort();
        }
    }
    catch (const core::Error &e)
    {
        std::fprintf(stderr, "pathlab fuzz: the imported scene, saved, does not read back: %s\n%s\n", e.what(),
                     emitted.c_str());
        std::abort();
    }
    return 0;
}
