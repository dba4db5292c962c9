// Camera maths: presets look where they say, fitting keeps the scene in view, projection conventions.
// No GL involved.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pathlab/render/Camera.h"
#include "pathlab/render/Scene.h"

namespace pathlab::render
{
namespace
{

Bounds unitBox()
{
    Bounds b;
    b.extend(Eigen::Vector3d(-0.5, -0.25, 0.0));
    b.extend(Eigen::Vector3d(0.5, 0.25, 0.6));
    return b;
}

// Where the camera looks from, relative to its target.
Eigen::Vector3d viewFrom(const Camera &c)
{
    return (c.eye - c.target).normalized();
}

TEST(Camera, PresetNamesRoundTrip)
{
    for (const char *name : {"iso", "top", "front", "side"})
    {
        const auto preset = cameraPresetFromString(name);
        ASSERT_TRUE(preset) << name;
        EXPECT_EQ(toString(*preset), name);
    }
    EXPECT_FALSE(cameraPresetFromString("Iso"));
    EXPECT_FALSE(cameraPresetFromString(""));
}

TEST(Camera, PresetsLookAlongTheDocumentedAxes)
{
    const Bounds b = unitBox();
    const double eps = 1e-9;
    EXPECT_TRUE(viewFrom(Camera::preset(CameraPreset::Top, b, 4.0 / 3)).isApprox(Eigen::Vector3d::UnitZ(), eps));
    EXPECT_TRUE(viewFrom(Camera::preset(CameraPreset::Front, b, 4.0 / 3)).isApprox(-Eigen::Vector3d::UnitY(), eps));
    EXPECT_TRUE(viewFrom(Camera::preset(CameraPreset::Side, b, 4.0 / 3)).isApprox(Eigen::Vector3d::UnitX(), eps));
    EXPECT_TRUE(
        viewFrom(Camera::preset(CameraPreset::Iso, b, 4.0 / 3)).isApprox(Eigen::Vector3d(1, -1, 1).normalized(), 1e-9));
}

TEST(Camera, ImageAxesOfThePresets)
{
    // +x to the right in front and top views, +y up in the top view, +z up in front and side views,
    // +y to the right in the side view.
    const Bounds b = unitBox();
    const auto screenDelta = [](const Camera &c, const Eigen::Vector3d &d)
    {
        const Eigen::Vector3d a = *c.project(c.target, 320, 240);
        const Eigen::Vector3d e = *c.project(c.target + 0.1 * d, 320, 240);
        return Eigen::Vector2d(e.x() - a.x(), e.y() - a.y());
    };
    const Camera top = Camera::preset(CameraPreset::Top, b, 4.0 / 3);
    EXPECT_GT(screenDelta(top, Eigen::Vector3d::UnitX()).x(), 1.0);
    EXPECT_LT(screenDelta(top, Eigen::Vector3d::UnitY()).y(), -1.0);  // image y grows downwards
    const Camera front = Camera::preset(CameraPreset::Front, b, 4.0 / 3);
    EXPECT_GT(screenDelta(front, Eigen::Vector3d::UnitX()).x(), 1.0);
    EXPECT_LT(screenDelta(front, Eigen::Vector3d::UnitZ()).y(), -1.0);
    const Camera side = Camera::preset(CameraPreset::Side, b, 4.0 / 3);
    EXPECT_GT(screenDelta(side, Eigen::Vector3d::UnitY()).x(), 1.0);
    EXPECT_LT(screenDelta(side, Eigen::Vector3d::UnitZ()).y(), -1.0);
}

TEST(Camera, FitKeepsEveryCornerInViewAndTouchesTheBorder)
{
    const Bounds b = unitBox();
    for (CameraPreset preset : {CameraPreset::Iso, CameraPreset::Top, CameraPreset::Front, CameraPreset::Side})
        for (Projection projection : {Projection::Perspective, Projection::Orthographic})
        {
            Camera camera = Camera::preset(preset, b, 4.0 / 3, 1.0);
            camera.projection = projection;
            camera.fitToBounds(b, 4.0 / 3, 1.0);
            double closestToBorder = 1e9;
            for (int c = 0; c < 8; ++c)
            {
                const Eigen::Vector3d corner((c & 1) ? b.max.x() : b.min.x(), (c & 2) ? b.max.y() : b.min.y(),
                                             (c & 4) ? b.max.z() : b.min.z());
                const auto p = camera.project(corner, 320, 240);
                ASSERT_TRUE(p);
                EXPECT_GE(p->x(), -1e-6);
                EXPECT_LE(p->x(), 320 + 1e-6);
                EXPECT_GE(p->y(), -1e-6);
                EXPECT_LE(p->y(), 240 + 1e-6);
                EXPECT_GT(p->z(), 0.0);  // between near and far
                EXPECT_LT(p->z(), 1.0);
                closestToBorder = std::min({closestToBorder, p->x(), 320 - p->x(), p->y(), 240 - p->y()});
            }
            EXPECT_NEAR(closestToBorder, 0.0, 1e-6) << toString(preset);  // tight with margin 1
        }
}

TEST(Camera, ProjectionConventions)
{
    Camera camera;
    camera.eye = Eigen::Vector3d(0, -2, 0);
    camera.target = Eigen::Vector3d::Zero();
    camera.up = Eigen::Vector3d::UnitZ();
    // The target lands in the image centre; behind the camera there is no projection.
    const auto centre = camera.project(camera.target, 320, 240);
    ASSERT_TRUE(centre);
    EXPECT_NEAR(centre->x(), 160.0, 1e-9);
    EXPECT_NEAR(centre->y(), 120.0, 1e-9);
    EXPECT_FALSE(camera.project(Eigen::Vector3d(0, -3, 0), 320, 240));
    // The view matrix maps the eye to the origin and the target onto -z.
    const Eigen::Matrix4d view = camera.viewMatrix();
    EXPECT_TRUE((view * camera.eye.homogeneous()).head<3>().isZero(1e-12));
    EXPECT_NEAR((view * camera.target.homogeneous()).z(), -2.0, 1e-12);
}

TEST(Camera, OrbitTopViewHasYUp)
{
    const Camera c = Camera::orbit(Eigen::Vector3d::Zero(), -90.0, 90.0, 2.0);
    EXPECT_TRUE(c.eye.isApprox(Eigen::Vector3d(0, 0, 2), 1e-9));
    EXPECT_TRUE(c.up.isApprox(Eigen::Vector3d::UnitY(), 1e-9));
}

TEST(SceneBounds, CoverRotatedPrimitivesAndLines)
{
    Scene scene;
    scene.axes.visible = false;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.rotate(Eigen::AngleAxisd(0.25 * 3.14159265358979323846, Eigen::Vector3d::UnitZ()));
    scene.primitives.push_back(makeBox({1, 1, 1}, pose, rgb(0xff0000)));
    const Bounds boxOnly = sceneBounds(scene);
    EXPECT_NEAR(boxOnly.max.x(), std::sqrt(0.5), 1e-9);  // the rotated square's corner
    Polyline line;
    line.points = {Eigen::Vector3d(3, 0, 0), Eigen::Vector3d(0, 0, -2)};
    scene.polylines.push_back(line);
    const Bounds withLine = sceneBounds(scene);
    EXPECT_NEAR(withLine.max.x(), 3.0, 1e-12);
    EXPECT_NEAR(withLine.min.z(), -2.0, 1e-12);
    Scene nothing;
    nothing.axes.visible = false;
    EXPECT_TRUE(sceneBounds(nothing).isEmpty());
    EXPECT_FALSE(sceneBounds(nothing, true).isEmpty());  // the grid, when asked for
}

TEST(SceneLegend, AutomaticEntriesFollowExplicitOnes)
{
    Scene scene;
    scene.legend.entries.push_back({"start", rgb(0x0000ff), LegendSwatch::Square});
    Polyline path;
    path.label = "AStar";
    scene.polylines.push_back(path);
    scene.polylines.push_back(makeControlPolygon({}, rgb(0x333333), "control polygon"));
    scene.polylines.push_back(Polyline{});  // unlabelled: no entry
    PointSet nodes;
    nodes.label = "expanded";
    scene.pointSets.push_back(nodes);
    const auto entries = legendEntries(scene);
    ASSERT_EQ(entries.size(), 4U);
    EXPECT_EQ(entries[0].label, "start");
    EXPECT_EQ(entries[1].label, "AStar");
    EXPECT_EQ(entries[2].swatch, LegendSwatch::DashedLine);
    EXPECT_EQ(entries[3].swatch, LegendSwatch::Point);
    scene.legend.automatic = false;
    EXPECT_EQ(legendEntries(scene).size(), 1U);
}

}  // namespace
}  // namespace pathlab::render
