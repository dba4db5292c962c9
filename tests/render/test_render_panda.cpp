// Issue 15: the Panda drawn from its visual meshes (Collada, with their normals and materials) and, toggled, from
// its collision meshes (STL), through makeRenderScene() and OSMesa, against image baselines. Also: mesh parts keep
// their files' colours, and the collision view has other triangles than the visual one.

#include <gtest/gtest.h>

#include <set>
#include <string>

#include "RenderTestSupport.h"
#include "pathlab/core/Problem.h"
#include "pathlab/view/SceneView.h"

namespace pathlab::render::test
{
namespace
{

const std::string kScene = std::string(PATHLAB_SOURCE_DIR) + "/scenes/panda/table_reach.yaml";

Scene pandaScene(const core::PlanningProblem &problem, view::RobotGeometry geometry)
{
    view::ViewOptions options;
    options.ghosts = false;
    options.axes = false;
    options.robotGeometry = geometry;
    return view::makeRenderScene(problem, {}, options);
}

Camera pandaCamera()
{
    return Camera::orbit(Eigen::Vector3d(0.3, 0.0, 0.4), -60.0, 20.0, 1.9, 35.0);
}

TEST(RenderPanda, VisualMeshesKeepTheirMaterialsAndDifferFromCollisionMeshes)
{
    const core::PlanningProblem problem = core::PlanningProblem::load(kScene);
    const Scene visual = pandaScene(problem, view::RobotGeometry::Visual);
    const Scene collision = pandaScene(problem, view::RobotGeometry::Collision);
    std::set<const TriangleMesh *> visualMeshes;
    std::set<std::string> visualColours;
    std::size_t visualTriangles = 0;
    for (const Primitive &p : visual.primitives)
        if (p.shape == Shape::Mesh)
        {
            visualMeshes.insert(p.mesh.get());
            visualTriangles += p.mesh->indices.size() / 3;
            visualColours.insert(std::to_string(p.color.r) + "," + std::to_string(p.color.g) + "," +
                                 std::to_string(p.color.b));
        }
    std::size_t collisionTriangles = 0;
    for (const Primitive &p : collision.primitives)
        if (p.shape == Shape::Mesh)
        {
            EXPECT_EQ(visualMeshes.count(p.mesh.get()), 0u) << p.name << ": a visual mesh in the collision view";
            collisionTriangles += p.mesh->indices.size() / 3;
        }
    // The DAE files carry several materials (white shells, black joints, ...); the STL files none.
    EXPECT_GE(visualColours.size(), 2u);
    EXPECT_GT(visualTriangles, collisionTriangles);
    EXPECT_GT(collisionTriangles, 0u);
    // The same scene twice shares the render meshes (uploaded to the GPU once).
    const Scene again = pandaScene(problem, view::RobotGeometry::Visual);
    for (std::size_t i = 0; i < again.primitives.size(); ++i)
        EXPECT_EQ(again.primitives[i].mesh, visual.primitives[i].mesh);
}

TEST(RenderBaseline, PandaVisualAndCollisionMeshes)
{
    const core::PlanningProblem problem = core::PlanningProblem::load(kScene);
    OffscreenRig rig;
    expectMatchesBaseline(rig.draw(pandaScene(problem, view::RobotGeometry::Visual), pandaCamera()), "panda_visual");
    expectMatchesBaseline(rig.draw(pandaScene(problem, view::RobotGeometry::Collision), pandaCamera()),
                          "panda_collision");
}

}  // namespace
}  // namespace pathlab::render::test
