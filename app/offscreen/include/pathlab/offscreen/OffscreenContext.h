#pragma once
/// @file
/// A headless OpenGL context backed by OSMesa (Mesa's software rasteriser), for the CLI and the render tests.
///
/// This module knows OSMesa only: no Qt, no PathLab core and no renderer. It owns the context and hands out
/// what a renderer needs, a getProcAddress, exactly as QOpenGLContext does in the GUI:
///
/// @code
/// pathlab::offscreen::OffscreenContext context(1280, 720);      // created and made current
/// pathlab::render::Renderer renderer;
/// renderer.initialize(&pathlab::offscreen::OffscreenContext::getProcAddress);
/// renderer.setScene(scene);
/// renderer.render(0, context.width(), context.height());       // 0: the OSMesa buffer
/// pathlab::render::Image image{context.width(), context.height(), context.readPixels()};
/// @endcode
///
/// The pixels come back as plain bytes rather than an image type so that this module does not depend on the
/// renderer; `render::Image` is an aggregate of exactly (width, height, rgba).

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace pathlab::offscreen
{

/// A GL function pointer as getProcAddress returns it (same type as QFunctionPointer and OSMESAproc).
using GlProc = void (*)();

/// Thrown when no OSMesa context can be created or made current.
class OffscreenError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// What the context turned out to be; worth logging with every rendered image (STYLE.md section 7).
struct ContextInfo
{
    std::string renderer;      ///< GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
    std::string version;       ///< GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
    std::string vendor;        ///< GL_VENDOR
    std::string glslVersion;   ///< GL_SHADING_LANGUAGE_VERSION
    bool coreProfile = false;  ///< created through OSMesaCreateContextAttribs with a core profile
    /// "GL_RENDERER=...; GL_VERSION=..." on one line.
    std::string describe() const;
};

/// An RAII OSMesa context with its own RGBA8 colour buffer (plus 24-bit depth, 8-bit stencil), made current
/// on construction. Prefers a GL 3.3 core profile (OSMesaCreateContextAttribs); falls back to a
/// compatibility context of at least 3.3, then to the legacy OSMesaCreateContextExt, and lets the renderer
/// reject a version that is too old.
///
/// The colour buffer is framebuffer 0 while the context is current. No multisampling, so images are
/// reproducible. Not thread-safe: use it on one thread (OSMesa contexts are current per thread).
class OffscreenContext
{
public:
    /// Creates the context and makes it current. Throws OffscreenError on failure or a size outside
    /// [1, 16384].
    OffscreenContext(int width, int height);
    ~OffscreenContext();

    OffscreenContext(const OffscreenContext &) = delete;
    OffscreenContext &operator=(const OffscreenContext &) = delete;
    OffscreenContext(OffscreenContext &&) noexcept;
    OffscreenContext &operator=(OffscreenContext &&) noexcept;

    /// Makes this context current on the calling thread (again). Throws OffscreenError on failure.
    void makeCurrent();

    /// OSMesaGetProcAddress: hand this to the renderer. Valid for any OSMesa context; returns null for an
    /// unknown name.
    static GlProc getProcAddress(const char *name);

    int width() const;
    int height() const;
    const ContextInfo &info() const;

    /// The colour buffer as RGBA8, row-major, top-left origin (width*height*4 bytes). Calls glFinish first.
    /// OSMesa stores rows bottom-up; this is the one place they are flipped.
    std::vector<std::uint8_t> readPixels() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace pathlab::offscreen
