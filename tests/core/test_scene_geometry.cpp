// Scene geometry (core/src/scene/SceneGeometry.cpp): collision obstacles, walls as boxes, rpy conversions.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "SceneTestSupport.h"

using namespace pathlab::core;
using namespace pathlab::test;

// ------------------------------------------------------------------------------------------------------------
// Helpers for later checks.

TEST(SceneIO, CollisionObstaclesAndWallBoxes)
{
    const Scene s = loadScene(kData / "every_key.yaml");
    const std::vector<Obstacle> c = collisionObstacles(s);
    ASSERT_EQ(c.size(), s.obstacles.size());
    EXPECT_EQ(c[0].name, "table");
    EXPECT_EQ(c[0].shape.type, ShapeType::Box);
    EXPECT_TRUE(c[0].pose.translation().isApprox(Eigen::Vector3d(0, 0, -0.01)));
    EXPECT_EQ(c[2].shape.type, ShapeType::Cylinder);
    EXPECT_TRUE(c[2].pose.linear().isApprox(rpyToRotation(s.obstacles[2].rpy)));
    // The fence: 40 cm long plus square caps of half the 0.5 cm thickness at each end, 40 cm tall, on z = 0.
    EXPECT_EQ(c[3].shape.type, ShapeType::Box);
    EXPECT_TRUE(c[3].shape.size.isApprox(Eigen::Vector3d(0.405, 0.005, 0.4)));
    EXPECT_NEAR(c[3].pose.translation().z(), 0.2, 1e-12);

    // A planar diagonal wall: centred between its ends, turned along them, 2 m of extrusion about the plane.
    const WallBox w = wallBox(WallShape{{0.2, 0.4}, {0.4, 0.2}, 0.02, 0.0});
    EXPECT_NEAR(w.size.x(), std::hypot(0.2, 0.2) + 0.02, 1e-12);
    EXPECT_EQ(w.size.z(), 2.0);
    EXPECT_TRUE(w.pose.translation().isApprox(Eigen::Vector3d(0.3, 0.3, 0.0)));
    EXPECT_TRUE((w.pose.linear() * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d(1, -1, 0).normalized()));

    // rpy conversions are inverse to each other away from gimbal lock.
    const Eigen::Vector3d rpy(0.3, -1.2, 2.9);
    EXPECT_TRUE(rotationToRpy(rpyToRotation(rpy)).isApprox(rpy, 1e-12));
    // sceneLocation cites the obstacle's line.
    EXPECT_EQ(sceneLocation(s, s.obstacles[1].mark, "obstacles[1]", "in collision"),
              (kData / "every_key.yaml").string() + ":20:5: obstacles[1]: in collision");
}
