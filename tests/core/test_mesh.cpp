// Meshes (issue 15): STL (ASCII and binary), OBJ and DAE read alike through assimp, scale, units, the cache,
// convex hulls, mesh obstacles in the collision checker against the same shape as a primitive, and every bad
// mesh file refused with an error naming it.

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "pathlab/core/CollisionChecker.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Mesh.h"
#include "pathlab/core/RobotModel.h"
#include "pathlab/core/SceneIO.h"

namespace fs = std::filesystem;
using namespace pathlab::core;

namespace
{

const fs::path kMeshes = fs::path(PATHLAB_TEST_DATA_DIR) / "meshes";
const fs::path kPanda = fs::path(PATHLAB_SOURCE_DIR) / "scenes/robots/panda_description";
const fs::path k5250 = fs::path(PATHLAB_SOURCE_DIR) / "scenes/robots/labvolt5250/labvolt5250.urdf";

std::string errorOf(const std::function<void()> &f)
{
    try
    {
        f();
    }
    catch (const Error &e)
    {
        return e.what();
    }
    catch (const std::exception &e)
    {
        ADD_FAILURE() << "not a pathlab::core::Error: " << e.what();
        return {};
    }
    ADD_FAILURE() << "no error";
    return {};
}

void expectBox(const TriangleMesh &mesh, const Eigen::Vector3d &half, double tolerance)
{
    EXPECT_EQ(mesh.triangleCount(), 12u);
    EXPECT_TRUE(mesh.bounds.min().isApprox(-half, tolerance) || (mesh.bounds.min() + half).norm() < tolerance)
        << mesh.bounds.min().transpose();
    EXPECT_LT((mesh.bounds.max() - half).norm(), tolerance) << mesh.bounds.max().transpose();
    for (const MeshPart &part : mesh.parts)
    {
        ASSERT_EQ(part.normals.size(), part.positions.size());
        for (const Eigen::Vector3f &n : part.normals)
            EXPECT_NEAR(n.norm(), 1.0f, 1e-5f);
    }
}

}  // namespace

TEST(MeshFiles, StlAsciiStlBinaryObjAndDaeGiveTheSameBox)
{
    const Eigen::Vector3d half(0.1, 0.05, 0.15);
    for (const char *name : {"box_ascii.stl", "box_binary.stl", "box.obj", "box_mm.dae"})
    {
        SCOPED_TRACE(name);
        const auto mesh = loadMesh(kMeshes / name, Eigen::Vector3d::Ones(), "test");
        // box_mm.dae is written in millimetres with <unit meter="0.001">: the unit applies.
        expectBox(*mesh, half, 1e-6);
    }
    const auto dae = loadMesh(kMeshes / "box_mm.dae", Eigen::Vector3d::Ones(), "test");
    ASSERT_EQ(dae->parts.size(), 1u);
    EXPECT_TRUE(dae->parts[0].hasColor);
    EXPECT_NEAR(dae->parts[0].rgba[0], 0.8f, 1e-6f);
    EXPECT_NEAR(dae->parts[0].rgba[1], 0.1f, 1e-6f);
}

TEST(MeshFiles, ScaleAppliesPerAxisAndNormalsStayUnit)
{
    const auto mesh = loadMesh(kMeshes / "box_binary.stl", Eigen::Vector3d(2.0, 1.0, 0.5), "test");
    expectBox(*mesh, Eigen::Vector3d(0.2, 0.05, 0.075), 1e-6);
}

TEST(MeshFiles, EachFileAndScaleIsReadOnce)
{
    const std::size_t before = meshFilesRead();
    const auto a = loadMesh(kMeshes / "box_ascii.stl", Eigen::Vector3d(3.0, 3.0, 3.0), "test");
    const auto b = loadMesh(kMeshes / "box_ascii.stl", Eigen::Vector3d(3.0, 3.0, 3.0), "test");
    EXPECT_EQ(a.get(), b.get());
    EXPECT_EQ(meshFilesRead(), before + 1);
    const auto c = loadMesh(kMeshes / "box_ascii.stl", Eigen::Vector3d(4.0, 4.0, 4.0), "test");
    EXPECT_NE(a.get(), c.get());
    EXPECT_EQ(meshFilesRead(), before + 2);
}

TEST(MeshFiles, PandaVisualDaeLinesUpWithItsCollisionStl)
{
    // The DAE is Z_UP in metres: read as written (ROS's convention), it covers the same space as the STL.
    const auto dae = loadMesh(kPanda / "meshes/visual/finger.dae", Eigen::Vector3d::Ones(), "test");
    const auto stl = loadMesh(kPanda / "meshes/collision/finger.stl", Eigen::Vector3d::Ones(), "test");
    EXPECT_GT(dae->triangleCount(), stl->triangleCount());
    EXPECT_LT((dae->bounds.min() - stl->bounds.min()).norm(), 0.005);
    EXPECT_LT((dae->bounds.max() - stl->bounds.max()).norm(), 0.005);
}

TEST(MeshFiles, BadFilesAreLocatedErrors)
{
    struct Case
    {
        const char *file;
        const char *message;
    };
    const Case cases[] = {
        {"missing.stl", "mesh file not found"},
        {"empty.stl", "empty STL file (0 bytes)"},
        {"corrupt.stl", "corrupt binary STL: its header announces"},
        {"billion_triangles.stl",
         "corrupt binary STL: its header announces 1000000000 triangles (50000000084 bytes) but the file has 184 bytes"},
        {"ascii_no_facets.stl", "the mesh has no triangles"},
        {"no_triangles.dae", "the mesh has no triangles"},
        {"box.ply", "unsupported mesh format '.ply' (PathLab reads .stl, .obj and .dae)"},
    };
    for (const Case &c : cases)
    {
        SCOPED_TRACE(c.file);
        const fs::path file = kMeshes / c.file;
        const std::string msg = errorOf([&] { loadMesh(file, Eigen::Vector3d::Ones(), "obstacle 'x' mesh"); });
        EXPECT_EQ(msg.rfind(file.string() + ": obstacle 'x' mesh: ", 0), 0u) << msg;
        EXPECT_NE(msg.find(c.message), std::string::npos) << msg;
    }
    EXPECT_NE(errorOf([&] { loadMesh(kMeshes, Eigen::Vector3d::Ones(), "x"); }).find("unsupported mesh format"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { loadMesh(kMeshes / "box_ascii.stl", Eigen::Vector3d(1, 0, 1), "x"); })
                  .find("mesh scale must be finite and positive"),
              std::string::npos);
}

TEST(ConvexHull, OfABoxIsTheBoxAndOfAConcaveShapeFillsIt)
{
    const auto box = loadMesh(kMeshes / "box_binary.stl", Eigen::Vector3d::Ones(), "test");
    const auto hull = convexHull(*box, "test");
    EXPECT_EQ(hull->vertexCount(), 8u);
    EXPECT_EQ(hull->triangleCount(), 12u);
    // An L made of two boxes: the hull adds the corner's missing volume, so a point there collides only with it.
    std::vector<Eigen::Vector3d> v;
    std::vector<std::array<std::uint32_t, 3>> t;
    auto addBox = [&](const Eigen::Vector3d &lo, const Eigen::Vector3d &hi)
    {
        const auto base = static_cast<std::uint32_t>(v.size());
        for (int i = 0; i < 8; ++i)
            v.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
        for (const auto &f : std::vector<std::array<std::uint32_t, 3>>{{0, 2, 3},
                                                                       {0, 3, 1},
                                                                       {4, 5, 7},
                                                                       {4, 7, 6},
                                                                       {0, 1, 5},
                                                                       {0, 5, 4},
                                                                       {2, 6, 7},
                                                                       {2, 7, 3},
                                                                       {0, 4, 6},
                                                                       {0, 6, 2},
                                                                       {1, 3, 7},
                                                                       {1, 7, 5}})
            t.push_back({base + f[0], base + f[1], base + f[2]});
    };
    addBox({0, 0, 0}, {1, 0.2, 0.2});
    addBox({0, 0, 0}, {0.2, 1, 0.2});
    const auto l = meshFromTriangles(v, t, "L");
    const auto lHull = convexHull(*l, "L");
    auto robot = std::make_shared<RobotModel>(RobotModel::loadUrdfString(
        "<robot name=\"p\"><link name=\"w\"/><link name=\"ball\"><collision><geometry><sphere radius=\"0.05\"/>"
        "</geometry></collision></link><joint name=\"x\" type=\"prismatic\"><parent link=\"w\"/><child "
        "link=\"ball\"/><axis xyz=\"1 0 0\"/><limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
        "</robot>",
        "ball", "ball.urdf"));
    Obstacle concave{"L", {}, Eigen::Isometry3d::Identity()};
    concave.shape.type = ShapeType::Mesh;
    concave.shape.mesh = l;
    Obstacle convex = concave;
    convex.shape.mesh = lHull;
    convex.shape.convexHull = true;
    // The ball slides along world x; the L is placed so that x = 0.5 puts the ball at (0.5, 0.5, 0.1) in the L's
    // frame: in the notch, 0.3 m from the mesh and inside its hull (x + y < 1.2).
    concave.pose.translation() = Eigen::Vector3d(0.0, -0.5, -0.1);
    convex.pose = concave.pose;
    CollisionSettings noSelf;
    noSelf.selfCollision = false;
    CollisionChecker withMesh(robot, {concave}, noSelf);
    CollisionChecker withHull(robot, {convex}, noSelf);
    const double inNotch = 0.5;
    EXPECT_FALSE(withMesh.inCollision(&inNotch));
    EXPECT_TRUE(withHull.inCollision(&inNotch));
}

// Acceptance: a box obstacle given as an STL file and the same box as a primitive agree on 10,000 random
// states of the 5250 (validity, and FCL distance within 1e-6 m).
TEST(MeshCollision, StlBoxAgreesWithPrimitiveBoxOnTenThousandStates)
{
    auto robot = std::make_shared<RobotModel>(RobotModel::loadUrdfFile(k5250, "tcp"));
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(0.40, 0.05, 0.30);
    pose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    // The STL box (0.2 x 0.1 x 0.3 m) scaled to 0.4 x 0.2 x 0.3 m, and the primitive of that size.
    Obstacle primitive{"box", {}, pose};
    primitive.shape.type = ShapeType::Box;
    primitive.shape.size = Eigen::Vector3d(0.4, 0.2, 0.3);
    Obstacle mesh{"box", {}, pose};
    mesh.shape.type = ShapeType::Mesh;
    mesh.shape.mesh = loadMesh(kMeshes / "box_binary.stl", Eigen::Vector3d(2.0, 2.0, 1.0), "box");
    CollisionSettings settings;
    settings.selfCollision = false;
    CollisionChecker a(robot, {primitive}, settings);
    CollisionChecker b(robot, {mesh}, settings);

    std::mt19937 rng(15);
    std::vector<double> q(robot->dof());
    int colliding = 0;
    int compared = 0;
    double worst = 0.0;
    for (int s = 0; s < 10000; ++s)
    {
        for (std::size_t j = 0; j < q.size(); ++j)
            q[j] = std::uniform_real_distribution<double>(robot->joints()[j].lower, robot->joints()[j].upper)(rng);
        const bool hitA = a.inCollision(q.data());
        ASSERT_EQ(hitA, b.inCollision(q.data())) << "state " << s;
        colliding += hitA ? 1 : 0;
        if (!hitA)
        {
            const double da = a.clearance(q.data());
            const double db = b.clearance(q.data());
            worst = std::max(worst, std::abs(da - db));
            ASSERT_NEAR(da, db, 1e-6) << "state " << s;
            ++compared;
        }
    }
    // Both outcomes occur often enough for the comparison to mean something.
    EXPECT_GT(colliding, 500);
    EXPECT_GT(compared, 500);
    std::printf("colliding %d of 10000, distances compared %d, largest difference %.3g m\n", colliding, compared,
                worst);
}

TEST(MeshCollision, SceneMeshObstacleFromAFileCollidesLikeTheBox)
{
    const std::string yaml =
        "name: m\nrobot: {urdf: " + k5250.string() +
        "}\nobstacles:\n  - {name: b, mesh: {file: box_binary.stl, scale: [1, 1, 1]}, "
        "position: [0.3, 0.05, 0.15]}\nstart: {joints: [0, 0, 0, 0, 0]}\ngoal: {joints: [0, 0, 0, 0, 0]}\n";
    const Scene scene = parseScene(yaml, "m.yaml", kMeshes);
    const std::vector<Obstacle> obstacles = collisionObstacles(scene);
    ASSERT_EQ(obstacles.size(), 1u);
    EXPECT_EQ(obstacles[0].shape.type, ShapeType::Mesh);
    EXPECT_EQ(obstacles[0].shape.mesh->triangleCount(), 12u);
    // Round trip through the writer keeps the file name as written.
    EXPECT_EQ(parseScene(emitScene(scene), "m.yaml", kMeshes), scene);

    const std::string missing = yaml.substr(0, yaml.find("box_binary")) + "none.stl" +
                                yaml.substr(yaml.find("box_binary") + std::string("box_binary.stl").size());
    const Scene bad = parseScene(missing, "m.yaml", kMeshes);
    const std::string msg = errorOf([&] { collisionObstacles(bad); });
    EXPECT_EQ(msg.rfind("m.yaml:4:5: obstacle 'b': ", 0), 0u) << msg;
    EXPECT_NE(msg.find((kMeshes / "none.stl").string() + ": obstacle 'b' mesh: mesh file not found"), std::string::npos)
        << msg;
}
