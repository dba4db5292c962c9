// Image-baseline tests (STYLE.md section 7): fixed scenes, fixed cameras, 320x240 through OSMesa, no MSAA,
// compared with tests/render/baselines/*.png at the default tolerance (channel differences under 8 ignored,
// no differing 3x3 block allowed). `PATHLAB_UPDATE_BASELINES=1 ctest -L render` rewrites changed baselines.

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "RenderTestSupport.h"

namespace pathlab::render::test
{
namespace
{

// Deterministic pseudo-random numbers in [0, 1) (a fixed LCG: the same on every platform and library).
struct Lcg
{
    std::uint64_t state = 12345;
    double next()
    {
        state = state * 6364136223846793005ULL + 1442695040888963407ULL;
        return static_cast<double>(state >> 11) / 9007199254740992.0;
    }
};

// A planar scene as PathLab's point-robot scenes look: flat obstacles on the floor at z = 0.
Scene planarScene()
{
    Scene scene;
    scene.axes.length = 0.1;
    scene.grid.size = 1.0;
    scene.grid.spacing = 0.05;
    scene.grid.center = Eigen::Vector3d(0.5, 0.5, 0.0);
    const Rgba wall = rgb(0x6b7380);
    scene.primitives.push_back(makeBox({0.04, 0.5, 0.03}, translation(0.35, 0.35, 0.015), wall));
    scene.primitives.push_back(makeBox({0.04, 0.5, 0.03}, translation(0.65, 0.65, 0.015), wall));
    scene.primitives.push_back(makeBox({0.25, 0.04, 0.03}, translation(0.8, 0.25, 0.015), wall));
    scene.primitives.push_back(makeCylinder(0.06, 0.03, translation(0.25, 0.3, 0.015), wall));
    Primitive start = makeSphere(0.025, translation(0.1, 0.1, 0.0), rgb(0x1f77b4));
    Primitive goal = makeSphere(0.025, translation(0.9, 0.9, 0.0), rgb(0x2ca02c));
    start.ghost = goal.ghost = true;
    start.color.a = goal.color.a = 0.6F;
    scene.primitives.push_back(start);
    scene.primitives.push_back(goal);
    return scene;
}

// Bézier curve through de Casteljau, sampled at n + 1 points.
std::vector<Eigen::Vector3d> bezier(const std::vector<Eigen::Vector3d> &control, int n)
{
    std::vector<Eigen::Vector3d> out;
    for (int i = 0; i <= n; ++i)
    {
        const double t = static_cast<double>(i) / n;
        std::vector<Eigen::Vector3d> p = control;
        for (std::size_t level = p.size() - 1; level > 0; --level)
            for (std::size_t k = 0; k < level; ++k)
                p[k] = (1 - t) * p[k] + t * p[k + 1];
        out.push_back(p[0]);
    }
    return out;
}

TEST(RenderBaseline, ArmWithGhostsAndObstacles)
{
    OffscreenRig rig;
    const Scene scene = armScene();
    const Camera camera = Camera::orbit(Eigen::Vector3d(0.05, 0.0, 0.2), -55.0, 24.0, 1.55, 35.0);
    expectMatchesBaseline(rig.draw(scene, camera), "arm_ghosts");
}

TEST(RenderBaseline, CameraPresets)
{
    OffscreenRig rig;
    const Scene scene = armScene();
    for (CameraPreset preset : {CameraPreset::Iso, CameraPreset::Top, CameraPreset::Front, CameraPreset::Side})
    {
        const Camera camera = Camera::preset(preset, sceneBounds(scene), kAspect);
        expectMatchesBaseline(rig.draw(scene, camera), "preset_" + std::string(toString(preset)));
    }
}

TEST(RenderBaseline, PathsWithLegend)
{
    OffscreenRig rig;
    Scene scene = planarScene();
    // Three paths around the walls, as three planners might find them.
    const std::vector<std::vector<Eigen::Vector3d>> paths = {
        {{0.1, 0.1, 0}, {0.1, 0.65, 0}, {0.5, 0.65, 0}, {0.5, 0.32, 0}, {0.8, 0.32, 0}, {0.8, 0.9, 0}, {0.9, 0.9, 0}},
        {{0.1, 0.1, 0},
         {0.18, 0.42, 0},
         {0.27, 0.71, 0},
         {0.48, 0.76, 0},
         {0.58, 0.55, 0},
         {0.55, 0.36, 0},
         {0.74, 0.33, 0},
         {0.86, 0.52, 0},
         {0.84, 0.78, 0},
         {0.9, 0.9, 0}},
        {{0.1, 0.1, 0},
         {0.2, 0.55, 0},
         {0.32, 0.66, 0},
         {0.45, 0.66, 0},
         {0.52, 0.5, 0},
         {0.6, 0.36, 0},
         {0.7, 0.35, 0},
         {0.76, 0.45, 0},
         {0.78, 0.7, 0},
         {0.9, 0.9, 0}},
    };
    const char *names[] = {"AStar", "RRTConnect", "BITstar"};
    for (std::size_t i = 0; i < paths.size(); ++i)
    {
        Polyline line;
        line.points = paths[i];
        line.color = paletteColor(i);
        line.widthPx = 2.5F;
        line.label = names[i];
        scene.polylines.push_back(line);
    }
    scene.caption = "planar_maze, seed 1";
    scene.axes.visible = false;
    scene.legend.corner = Corner::TopLeft;  // the goal is top right
    const Camera camera = Camera::preset(CameraPreset::Top, sceneBounds(scene, true), kAspect, 1.02);
    expectMatchesBaseline(rig.draw(scene, camera), "paths_legend");
}

TEST(RenderBaseline, BezierControlPolygon)
{
    OffscreenRig rig;
    Scene scene = planarScene();
    const std::vector<Eigen::Vector3d> control = {{0.1, 0.1, 0},   {0.55, 0.05, 0}, {0.5, 0.5, 0},
                                                  {0.45, 0.95, 0}, {0.95, 0.55, 0}, {0.9, 0.9, 0}};
    Polyline curve;
    curve.points = bezier(control, 80);
    curve.color = paletteColor(3);
    curve.widthPx = 3.0F;
    curve.label = "Bezier";
    scene.polylines.push_back(curve);
    scene.polylines.push_back(makeControlPolygon(control, rgb(0x404854), "control polygon"));
    scene.legend.corner = Corner::BottomRight;
    const Camera camera = Camera::orbit(Eigen::Vector3d(0.5, 0.5, 0.0), -70.0, 55.0, 1.75, 35.0);
    expectMatchesBaseline(rig.draw(scene, camera), "control_polygon");
}

TEST(RenderBaseline, GridAndAxes)
{
    OffscreenRig rig;
    Scene scene;
    scene.grid.size = 1.0;
    scene.grid.spacing = 0.1;
    scene.axes.length = 0.3;
    scene.axes.widthPx = 3.5F;
    const Camera camera = Camera::orbit(Eigen::Vector3d::Zero(), -60.0, 30.0, 1.6, 40.0);
    expectMatchesBaseline(rig.draw(scene, camera), "grid_axes");
}

TEST(RenderBaseline, TreeAndExpandedNodes)
{
    OffscreenRig rig;
    Scene scene = planarScene();
    // A sampling planner's tree: each new vertex joins the nearest existing one (fixed pseudo-random points).
    LineSet tree;
    tree.label = "RRT tree";
    tree.color = rgb(0x56657a);  // darker than the grid lines it lies on
    tree.widthPx = 1.2F;
    tree.vertices.push_back({0.1, 0.1, 0});
    Lcg random;
    for (int i = 0; i < 150; ++i)
    {
        // Two statements: the order in which a call's arguments are evaluated is unspecified (GCC goes right to
        // left, clang left to right), and the baseline was drawn with y drawn first.
        const double y = random.next();
        const double x = random.next();
        const Eigen::Vector3d sample(x, y, 0.0);
        std::uint32_t nearest = 0;
        for (std::uint32_t k = 1; k < tree.vertices.size(); ++k)
            if ((tree.vertices[k] - sample).norm() < (tree.vertices[nearest] - sample).norm())
                nearest = k;
        const Eigen::Vector3d step = tree.vertices[nearest] + 0.08 * (sample - tree.vertices[nearest]).normalized();
        tree.vertices.push_back(step);
        tree.edges.push_back({nearest, static_cast<std::uint32_t>(tree.vertices.size() - 1)});
    }
    scene.lineSets.push_back(tree);
    // A*'s expanded lattice nodes: a diamond of cells around the start.
    PointSet nodes;
    nodes.label = "AStar expanded";
    nodes.color = rgb(0xff7f0e);
    nodes.sizePx = 4.0F;
    for (int i = 0; i <= 20; ++i)
        for (int j = 0; j <= 20; ++j)
            if (i + j <= 12)
                nodes.points.push_back({0.1 + 0.05 * i, 0.1 + 0.05 * j, 0.0});
    scene.pointSets.push_back(nodes);
    scene.legend.corner = Corner::TopLeft;  // the goal is top right
    const Camera camera = Camera::preset(CameraPreset::Top, sceneBounds(scene, true), kAspect, 1.02);
    expectMatchesBaseline(rig.draw(scene, camera), "tree_nodes");
}

TEST(RenderBaseline, BitmapFont)
{
    // Every printable ASCII character through the legend, so a broken glyph shows in one picture.
    OffscreenRig rig;
    Scene scene;
    scene.grid.visible = false;
    scene.axes.visible = false;
    scene.background = {rgb(0xf4f6f8), rgb(0xf4f6f8)};
    scene.legend.corner = Corner::TopLeft;
    std::string all;
    for (char c = ' '; c <= '~'; ++c)
        all += c;
    const Rgba swatches[] = {paletteColor(0), paletteColor(1), paletteColor(2), paletteColor(3), paletteColor(4)};
    const LegendSwatch kinds[] = {LegendSwatch::Line, LegendSwatch::DashedLine, LegendSwatch::Square,
                                  LegendSwatch::Point};
    for (std::size_t i = 0, row = 0; i < all.size(); i += 24, ++row)
        scene.legend.entries.push_back({all.substr(i, 24), swatches[row % 5], kinds[row % 4]});
    scene.legend.entries.push_back({"The quick brown fox jumps", rgb(0x333333), LegendSwatch::Line});
    scene.legend.entries.push_back({"over the lazy dog: 0.125 s", rgb(0x333333), LegendSwatch::Line});
    scene.caption = "Caption: pathlab render --view iso";
    expectMatchesBaseline(rig.draw(scene, Camera{}), "font");
}

}  // namespace
}  // namespace pathlab::render::test
