#pragma once
// Shared by the render tests: an OSMesa context with a renderer at the fixed test size, the baseline check,
// and the scenes the baselines show.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "pathlab/offscreen/OffscreenContext.h"
#include "pathlab/render/Renderer.h"

namespace pathlab::render::test
{

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr double kAspect = static_cast<double>(kWidth) / kHeight;
constexpr double kPi = 3.14159265358979323846;

/// A fresh OSMesa context (made current) with an initialised renderer. Logs GL_RENDERER for every test
/// (STYLE.md section 7), so a baseline mismatch can be told apart from a different rasteriser.
/// A context that cannot be created throws, which fails the test: these tests never skip.
struct OffscreenRig
{
    offscreen::OffscreenContext context;
    Renderer renderer;

    explicit OffscreenRig(int width = kWidth, int height = kHeight) : context(width, height)
    {
        renderer.initialize(&offscreen::OffscreenContext::getProcAddress);
        const std::string info = context.info().describe();
        std::cout << "[render] " << info << "\n";
        ::testing::Test::RecordProperty("GL_RENDERER", context.info().renderer);
        ::testing::Test::RecordProperty("GL_VERSION", context.info().version);
    }

    /// Renders into the OSMesa buffer (framebuffer 0) and reads it back through the context.
    Image draw(const Scene &scene, const Camera &camera)
    {
        renderer.setScene(scene);
        renderer.setCamera(camera);
        renderer.render(0, context.width(), context.height());
        return Image{context.width(), context.height(), context.readPixels()};
    }
};

/// Compares with tests/render/baselines/<name>.png (see render::checkBaseline) and prints what happened.
inline void expectMatchesBaseline(const Image &actual, const std::string &name, const CompareOptions &options = {})
{
    const BaselineResult result =
        checkBaseline(actual, std::filesystem::path(PATHLAB_RENDER_BASELINE_DIR) / (name + ".png"),
                      PATHLAB_RENDER_OUTPUT_DIR, options);
    std::cout << "[render] " << name << ": " << result.message << "\n";
    EXPECT_TRUE(result.passed) << result.message;
}

inline Eigen::Isometry3d translation(double x, double y, double z)
{
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = Eigen::Vector3d(x, y, z);
    return pose;
}

/// An arm in the spirit of the Lab-Volt 5250 (base, waist, shoulder, upper arm, elbow, forearm, wrist,
/// gripper) at joint angles (rad), built as boxes and cylinders along a kinematic chain.
inline std::vector<Primitive> armPrimitives(double waist, double shoulder, double elbow, double wristPitch,
                                            bool ghost = false, Rgba ghostColor = rgb(0x2ca02c))
{
    const Rgba body = ghost ? ghostColor : rgb(0xe8a33d);   // Lab-Volt orange
    const Rgba joint = ghost ? ghostColor : rgb(0x4a5261);  // dark grey joints
    const Rgba metal = ghost ? ghostColor : rgb(0xb8bfc9);
    std::vector<Primitive> out;
    auto add = [&](Primitive p)
    {
        p.ghost = ghost;
        if (ghost)
            p.color.a = 0.3F;
        out.push_back(p);
    };
    const Eigen::Isometry3d yAxisCylinder(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()));

    if (!ghost)  // the fixed base is the same in every pose: draw it once
        add(makeCylinder(0.09, 0.04, translation(0, 0, 0.02), joint));
    Eigen::Isometry3d frame = translation(0, 0, 0.04) * Eigen::AngleAxisd(waist, Eigen::Vector3d::UnitZ());
    add(makeBox({0.11, 0.1, 0.14}, frame * translation(0, 0, 0.07), body));
    frame = frame * translation(0, 0, 0.17);
    add(makeCylinder(0.045, 0.13, frame * yAxisCylinder, joint));

    frame = frame * Eigen::AngleAxisd(-shoulder, Eigen::Vector3d::UnitY());
    add(makeBox({0.22, 0.06, 0.06}, frame * translation(0.11, 0, 0), body));
    frame = frame * translation(0.22, 0, 0);
    add(makeCylinder(0.038, 0.1, frame * yAxisCylinder, joint));

    frame = frame * Eigen::AngleAxisd(-elbow, Eigen::Vector3d::UnitY());
    add(makeBox({0.2, 0.05, 0.05}, frame * translation(0.1, 0, 0), body));
    frame = frame * translation(0.2, 0, 0);
    add(makeSphere(0.032, frame, joint));

    frame = frame * Eigen::AngleAxisd(-wristPitch, Eigen::Vector3d::UnitY());
    add(makeBox({0.05, 0.07, 0.04}, frame * translation(0.04, 0, 0), metal));
    add(makeBox({0.05, 0.012, 0.025}, frame * translation(0.09, 0.025, 0), joint));
    add(makeBox({0.05, 0.012, 0.025}, frame * translation(0.09, -0.025, 0), joint));
    return out;
}

/// Tool point of armPrimitives() at the given joints (between the fingers).
inline Eigen::Vector3d armToolPoint(double waist, double shoulder, double elbow, double wristPitch)
{
    Eigen::Isometry3d frame = translation(0, 0, 0.21) * Eigen::AngleAxisd(waist, Eigen::Vector3d::UnitZ());
    frame = frame * Eigen::AngleAxisd(-shoulder, Eigen::Vector3d::UnitY()) * translation(0.22, 0, 0);
    frame = frame * Eigen::AngleAxisd(-elbow, Eigen::Vector3d::UnitY()) * translation(0.2, 0, 0);
    frame = frame * Eigen::AngleAxisd(-wristPitch, Eigen::Vector3d::UnitY());
    return frame * Eigen::Vector3d(0.1, 0, 0);
}

/// The workbench scene: the arm at a middle pose, start and goal ghosts, three obstacles, a tool path.
inline Scene armScene()
{
    Scene scene;
    scene.grid.size = 1.0;
    scene.grid.spacing = 0.05;
    scene.axes.length = 0.2;  // longer than the base radius, so the axes stick out of it
    struct Joints
    {
        double q[4];
    };
    const Joints start{{-1.5, 0.6, -0.9, 0.3}};
    const Joints goal{{0.9, 0.4, -0.5, 0.1}};
    for (const Primitive &p : armPrimitives(0.0, 0.7, -0.8, 0.2))
        scene.primitives.push_back(p);
    for (const Primitive &p : armPrimitives(start.q[0], start.q[1], start.q[2], start.q[3], true, rgb(0x1f77b4)))
        scene.primitives.push_back(p);
    for (const Primitive &p : armPrimitives(goal.q[0], goal.q[1], goal.q[2], goal.q[3], true, rgb(0x2ca02c)))
        scene.primitives.push_back(p);

    scene.primitives.push_back(makeBox({0.12, 0.12, 0.2}, translation(0.34, 0.02, 0.1), rgb(0xc0504d)));
    Primitive ball = makeSphere(0.06, translation(0.12, 0.3, 0.42), rgb(0x8064a2));
    ball.highlighted = true;  // e.g. the obstacle a link touches
    scene.primitives.push_back(ball);
    scene.primitives.push_back(makeCylinder(0.04, 0.3, translation(-0.25, 0.25, 0.15), rgb(0x4bacc6)));

    Polyline path;
    path.color = paletteColor(1);
    path.widthPx = 2.5F;
    path.label = "RRTConnect";
    for (int i = 0; i <= 40; ++i)
    {
        const double t = i / 40.0;
        double q[4];
        for (int j = 0; j < 4; ++j)
            q[j] = start.q[j] + t * (goal.q[j] - start.q[j]);
        q[1] += 0.5 * std::sin(kPi * t);  // lift over the box
        path.points.push_back(armToolPoint(q[0], q[1], q[2], q[3]));
    }
    scene.polylines.push_back(path);
    scene.legend.entries.push_back({"start", rgb(0x1f77b4, 0.5F), LegendSwatch::Square});
    scene.legend.entries.push_back({"goal", rgb(0x2ca02c, 0.5F), LegendSwatch::Square});
    return scene;
}

}  // namespace pathlab::render::test
