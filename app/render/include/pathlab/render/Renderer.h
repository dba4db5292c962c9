#pragma once
/// @file
/// The OpenGL 3.3 core renderer shared by the desktop app (inside a QOpenGLWidget) and the CLI (inside an
/// OSMesa context). It never creates a context and links no GL library: whoever owns the context hands
/// initialize() its getProcAddress, and render() draws into the framebuffer it is told to.
///
/// Qt (paint into the widget's own framebuffer object, not 0):
/// @code
/// void GlWidget::initializeGL()
/// {
///     renderer_.initialize([ctx = context()](const char *name) { return ctx->getProcAddress(name); });
/// }
/// void GlWidget::paintGL()
/// {
///     const qreal dpr = devicePixelRatioF();
///     renderer_.render(static_cast<int>(defaultFramebufferObject()), int(width() * dpr), int(height() * dpr));
/// }
/// // before the context goes away (QOpenGLContext::aboutToBeDestroyed): makeCurrent(); renderer_.releaseGl();
/// @endcode
///
/// Headless: see pathlab/offscreen/OffscreenContext.h.

#include <functional>
#include <memory>
#include <string>

#include "pathlab/render/Camera.h"
#include "pathlab/render/Image.h"
#include "pathlab/render/Scene.h"

namespace pathlab::render
{

/// A GL function pointer (same type as QFunctionPointer and OSMESAproc).
using GlProc = void (*)();
/// Returns the address of a GL function by name in the current context, null if unknown.
using GetProcAddress = std::function<GlProc(const char *name)>;

/// What initialize() found.
struct GlInfo
{
    std::string renderer;  ///< GL_RENDERER
    std::string version;   ///< GL_VERSION
    int major = 0;
    int minor = 0;
};

class Renderer;

/// An offscreen colour (RGBA8) + depth (24/8) framebuffer object created through a renderer's GL functions:
/// for rendering at a size other than the window's, or into a target the caller reads back itself.
/// Create, use and destroy it while the renderer's context is current; it must not outlive the renderer.
class Framebuffer
{
public:
    /// Throws RenderError if the renderer is not initialised or the framebuffer is incomplete.
    Framebuffer(Renderer &renderer, int width, int height);
    ~Framebuffer();
    Framebuffer(const Framebuffer &) = delete;
    Framebuffer &operator=(const Framebuffer &) = delete;

    /// The GL name, for Renderer::render() and Renderer::readPixels().
    int id() const
    {
        return static_cast<int>(framebuffer_);
    }
    int width() const
    {
        return width_;
    }
    int height() const
    {
        return height_;
    }

private:
    Renderer &renderer_;
    unsigned int framebuffer_ = 0;
    unsigned int colorBuffer_ = 0;
    unsigned int depthBuffer_ = 0;
    int width_ = 0;
    int height_ = 0;
};

/// Draws a Scene from a Camera. Set the scene and camera at any time (no GL calls happen there); GPU buffers
/// are rebuilt at the next render() after the scene changed, so repainting a widget does not re-upload.
///
/// Draw order: background gradient; opaque primitives; floor grid (depth-tested, no depth writes, so lines
/// lying on the floor stay visible); line sets, polylines, point sets and axes; ghosts back to front without
/// depth writes; then the 2-D overlay (legend, caption, axis letters) in the built-in bitmap font.
/// No multisampling. Not thread-safe: use it on the thread where its context is current.
class Renderer
{
public:
    Renderer();
    /// Releases GL objects if still initialised: the context must then be current (or already destroyed,
    /// in which case call releaseGl() earlier to be safe).
    ~Renderer();
    Renderer(const Renderer &) = delete;
    Renderer &operator=(const Renderer &) = delete;

    /// Loads the GL 3.3 core functions through @p loader, compiles the shaders and builds the shape meshes.
    /// The context that @p loader belongs to must be current. Throws RenderError when the context is older
    /// than 3.3, a function is missing, or a shader fails to compile. Calling it again re-initialises
    /// (e.g. after Qt recreated the context).
    void initialize(const GetProcAddress &loader);
    bool isInitialized() const;
    /// Frees every GL object; the context must be current. The renderer can be initialised again.
    void releaseGl();
    const GlInfo &glInfo() const;

    void setScene(Scene scene);
    const Scene &scene() const;
    void setCamera(const Camera &camera);
    const Camera &camera() const;

    /// Multiplies every size given in pixels (line widths, point and marker sizes, the font magnification
    /// when Legend::scale is 0). 0, the default, picks it from the image height like the legend does
    /// (1 up to 400 px, 2 up to 800, ...), so a 1280x720 export looks like a 640x360 one, only sharper.
    /// A GUI sets devicePixelRatio() instead, so sizes do not jump when the window is resized.
    void setPixelRatio(float ratio);
    float pixelRatio() const;

    /// Draws into framebuffer @p framebufferId (0 for the default one; Qt: defaultFramebufferObject())
    /// over the viewport (0, 0, width, height). Leaves that framebuffer bound and the program/VAO unbound.
    /// Throws RenderError if not initialised.
    void render(int framebufferId, int width, int height);

    /// Reads (0, 0, width, height) of framebuffer @p framebufferId as an Image with the top row first (GL's
    /// rows run bottom-up; this flips them, once).
    Image readPixels(int framebufferId, int width, int height);

private:
    friend class Framebuffer;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pathlab::render
