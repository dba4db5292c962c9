// Rendering through OSMesa, checked without baselines: the context, row order, colours landing where the
// camera matrices say, framebuffer ids honoured, and the renderer's life cycle. These never skip: a missing
// or broken OSMesa fails them.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "RenderTestSupport.h"

namespace pathlab::render::test
{
namespace
{

using Pixel = std::array<std::uint8_t, 4>;

bool isRed(const Pixel &p)
{
    return p[0] > 150 && p[1] < 90 && p[2] < 90;
}

// A flat white background and nothing else, so any coloured pixel comes from what the test adds.
Scene emptyScene()
{
    Scene scene;
    scene.background = {rgb(0xffffff), rgb(0xffffff)};
    scene.grid.visible = false;
    scene.axes.visible = false;
    return scene;
}

// Front view, parallel projection: world x to the right, z up; the view spans x in [-4/3, 4/3], z in [-1, 1].
Camera frontOrtho()
{
    Camera camera;
    camera.eye = Eigen::Vector3d(0, -5, 0);
    camera.target = Eigen::Vector3d::Zero();
    camera.up = Eigen::Vector3d::UnitZ();
    camera.projection = Projection::Orthographic;
    camera.orthoHeight = 2.0;
    camera.nearClip = 0.1;
    camera.farClip = 20.0;
    return camera;
}

int countIf(const Image &image, int x0, int y0, int x1, int y1, bool (*predicate)(const Pixel &))
{
    int n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
            n += predicate(image.pixel(x, y)) ? 1 : 0;
    return n;
}

TEST(Offscreen, CreatesACoreProfileContextAndReportsTheRenderer)
{
    offscreen::OffscreenContext context(kWidth, kHeight);
    std::cout << "[render] " << context.info().describe() << "\n";
    EXPECT_FALSE(context.info().renderer.empty());
    EXPECT_FALSE(context.info().version.empty());
    EXPECT_TRUE(context.info().coreProfile) << context.info().describe();
    EXPECT_EQ(context.width(), kWidth);
    EXPECT_EQ(context.height(), kHeight);
    EXPECT_NE(offscreen::OffscreenContext::getProcAddress("glDrawArrays"), nullptr);

    Renderer renderer;
    renderer.initialize(&offscreen::OffscreenContext::getProcAddress);
    EXPECT_TRUE(renderer.isInitialized());
    EXPECT_GE(renderer.glInfo().major * 10 + renderer.glInfo().minor, 33) << renderer.glInfo().version;
    EXPECT_EQ(renderer.glInfo().renderer, context.info().renderer);
}

TEST(Offscreen, RejectsBadSizes)
{
    EXPECT_THROW(offscreen::OffscreenContext(0, 10), offscreen::OffscreenError);
    EXPECT_THROW(offscreen::OffscreenContext(10, -1), offscreen::OffscreenError);
}

TEST(Render, RowOrderIsTopFirst)
{
    // An asymmetric picture: one red box in the top-left of the view, nothing elsewhere. If rows came back
    // bottom-up (or were flipped twice) the red would be in the bottom-left.
    OffscreenRig rig;
    Scene scene = emptyScene();
    Primitive box = makeBox({0.4, 0.4, 0.4}, translation(-0.8, 0, 0.5), rgb(0xff0000));
    scene.primitives.push_back(box);
    Camera camera = frontOrtho();
    const Image image = rig.draw(scene, camera);

    const int w = kWidth;
    const int h = kHeight;
    EXPECT_GT(countIf(image, 0, 0, w / 2, h / 2, isRed), 500);
    EXPECT_EQ(countIf(image, w / 2, h / 2, w, h, isRed), 0);
    EXPECT_EQ(countIf(image, 0, h / 2, w / 2, h, isRed), 0);  // not mirrored vertically
    EXPECT_EQ(countIf(image, w / 2, 0, w, h / 2, isRed), 0);  // not mirrored horizontally
    EXPECT_TRUE(isRed(image.pixel(64, 60)));                  // the box covers x 40..88, y 36..84 in pixels

    // Both read-back paths flip exactly once: the renderer's glReadPixels and the context's buffer copy.
    EXPECT_EQ(rig.renderer.readPixels(0, w, h), image);
}

TEST(Render, ObstacleColourAppearsWhereItsCentreProjects)
{
    OffscreenRig rig;
    Scene scene = emptyScene();
    scene.grid.visible = true;  // the floor grid must not hide or tint an obstacle's centre
    struct Obstacle
    {
        Primitive primitive;
        int channel;  // the channel that dominates its colour
    };
    const std::vector<Obstacle> obstacles = {
        {makeBox({0.15, 0.15, 0.2}, translation(0.3, 0.1, 0.1), rgb(0xe02020)), 0},
        {makeSphere(0.08, translation(-0.25, -0.2, 0.25), rgb(0x20c020)), 1},
        {makeCylinder(0.06, 0.3, translation(-0.1, 0.35, 0.15), rgb(0x2040e0)), 2},
    };
    for (const Obstacle &o : obstacles)
        scene.primitives.push_back(o.primitive);
    const Camera camera = Camera::preset(CameraPreset::Iso, sceneBounds(scene), kAspect);
    const Image image = rig.draw(scene, camera);

    for (const Obstacle &o : obstacles)
    {
        const auto p = camera.project(o.primitive.pose.translation(), kWidth, kHeight);
        ASSERT_TRUE(p);
        const int x = static_cast<int>(p->x());
        const int y = static_cast<int>(p->y());
        ASSERT_TRUE(x >= 0 && x < kWidth && y >= 0 && y < kHeight) << x << "," << y;
        const Pixel c = image.pixel(x, y);
        for (int other = 0; other < 3; ++other)
        {
            if (other == o.channel)
                continue;
            EXPECT_GT(c[static_cast<std::size_t>(o.channel)], c[static_cast<std::size_t>(other)] + 60)
                << "pixel (" << x << ", " << y << ") = " << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);
        }
    }
    // And the corners of the image are background (the fit leaves a margin).
    EXPECT_EQ(image.pixel(0, 0), (Pixel{255, 255, 255, 255}));
    EXPECT_EQ(image.pixel(kWidth - 1, kHeight - 1), (Pixel{255, 255, 255, 255}));
}

TEST(Render, GhostsLetWhatIsBehindShowThrough)
{
    OffscreenRig rig;
    Scene scene = emptyScene();
    scene.primitives.push_back(makeBox({0.2, 0.2, 0.2}, translation(0, 0.5, 0), rgb(0xff0000)));  // behind
    Primitive ghost = makeBox({0.6, 0.1, 0.6}, translation(0, 0, 0), rgb(0x0000ff));              // in front
    ghost.ghost = true;
    scene.primitives.push_back(ghost);
    const Image image = rig.draw(scene, frontOrtho());
    const Pixel centre = image.pixel(kWidth / 2, kHeight / 2);
    EXPECT_GT(centre[0], 80) << "the red box shows through the ghost";
    EXPECT_GT(centre[2], 30) << "tinted by the ghost";
    EXPECT_EQ(centre[3], 255) << "the image stays opaque where translucent things were blended";
    const Pixel ghostOnly = image.pixel(kWidth / 2 + 30, kHeight / 2);  // ghost, not the box
    EXPECT_GT(ghostOnly[2], ghostOnly[0]) << "ghost over the white background is bluish";
    EXPECT_GT(ghostOnly[0], 100) << "and translucent";
}

TEST(Render, HonoursTheFramebufferId)
{
    OffscreenRig rig;
    Scene sceneA = emptyScene();
    sceneA.background = {rgb(0x3060c0), rgb(0x3060c0)};
    Scene sceneB = emptyScene();
    sceneB.primitives.push_back(makeBox({0.4, 0.4, 0.4}, translation(-0.8, 0, 0.5), rgb(0xff0000)));

    // Framebuffer 0 (the OSMesa buffer) gets scene A ...
    const Image a = rig.draw(sceneA, frontOrtho());
    ASSERT_EQ(a.pixel(10, 10), (Pixel{0x30, 0x60, 0xc0, 255}));

    // ... then scene B goes into a framebuffer object of another size.
    const int fw = 200;
    const int fh = 150;
    Framebuffer fbo(rig.renderer, fw, fh);
    ASSERT_NE(fbo.id(), 0);
    rig.renderer.setScene(sceneB);
    rig.renderer.render(fbo.id(), fw, fh);
    const Image b = rig.renderer.readPixels(fbo.id(), fw, fh);

    EXPECT_EQ(b.width, fw);
    EXPECT_EQ(b.pixel(fw - 1, fh - 1), (Pixel{255, 255, 255, 255}));
    EXPECT_GT(countIf(b, 0, 0, fw / 2, fh / 2, isRed), 100) << "scene B, right way up, in the FBO";
    EXPECT_EQ(countIf(b, fw / 2, fh / 2, fw, fh, isRed), 0);
    // The OSMesa buffer still holds scene A untouched.
    const Image stillA{kWidth, kHeight, rig.context.readPixels()};
    EXPECT_EQ(stillA, a);
    EXPECT_EQ(rig.renderer.readPixels(0, kWidth, kHeight), a);
}

TEST(Render, PixelRatioScalesLineWidths)
{
    OffscreenRig rig;
    Scene scene = emptyScene();
    Polyline line;
    line.points = {Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(1, 0, 0)};
    line.color = rgb(0xff0000);
    line.widthPx = 3.0F;
    scene.polylines.push_back(line);
    const auto redInColumn = [&](float ratio)
    {
        rig.renderer.setPixelRatio(ratio);
        const Image image = rig.draw(scene, frontOrtho());
        return countIf(image, kWidth / 2, 0, kWidth / 2 + 1, kHeight, isRed);
    };
    EXPECT_EQ(rig.renderer.pixelRatio(), 0.0F);  // automatic by default: 1 at 240 px
    const int automatic = redInColumn(0.0F);
    EXPECT_EQ(redInColumn(1.0F), automatic);
    EXPECT_NEAR(automatic, 3, 1);
    EXPECT_NEAR(redInColumn(2.0F), 6, 1);
}

TEST(Render, ReinitialiseReleaseAndErrors)
{
    OffscreenRig rig;
    const Scene scene = armScene();
    const Camera camera = Camera::preset(CameraPreset::Iso, sceneBounds(scene), kAspect);
    const Image first = rig.draw(scene, camera);
    rig.renderer.initialize(&offscreen::OffscreenContext::getProcAddress);  // e.g. Qt recreated its context
    EXPECT_EQ(rig.draw(scene, camera), first);
    rig.renderer.releaseGl();
    EXPECT_FALSE(rig.renderer.isInitialized());
    EXPECT_THROW(rig.renderer.render(0, kWidth, kHeight), RenderError);
    EXPECT_THROW(rig.renderer.initialize(GetProcAddress{}), RenderError);
    // A loader that finds nothing is reported, not crashed on.
    EXPECT_THROW(rig.renderer.initialize([](const char *) -> GlProc { return nullptr; }), RenderError);
}

TEST(Render, SameSceneSameImage)
{
    // Fixed scene, fixed camera, no MSAA: two renders in two contexts are identical to the byte, which is
    // what makes a zero-threshold baseline comparison meaningful.
    const Scene scene = armScene();
    const Camera camera = Camera::preset(CameraPreset::Iso, sceneBounds(scene), kAspect);
    Image first;
    {
        OffscreenRig rig;
        first = rig.draw(scene, camera);
    }
    OffscreenRig rig;
    EXPECT_EQ(rig.draw(scene, camera), first);
}

}  // namespace
}  // namespace pathlab::render::test
