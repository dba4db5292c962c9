#include "pathlab/offscreen/OffscreenContext.h"

#include <GL/osmesa.h>

#include <cstring>
#include <utility>

namespace pathlab::offscreen
{

namespace
{

// OSMesa 22 caps the buffer at 16384 (SWRAST_MAX_WIDTH); checked here for a clearer message.
constexpr int kMaxSize = 16384;

// GL entry points are fetched through OSMesaGetProcAddress rather than called directly: the calls then go
// to this context's implementation whatever else the process has loaded, and nothing here needs libGL.
using GetStringFn = const GLubyte *(*)(GLenum);
using FinishFn = void (*)();

std::string glString(GLenum name)
{
    auto getString = reinterpret_cast<GetStringFn>(OSMesaGetProcAddress("glGetString"));
    if (getString == nullptr)
        return {};
    const GLubyte *value = getString(name);
    return value != nullptr ? reinterpret_cast<const char *>(value) : std::string{};
}

}  // namespace

std::string ContextInfo::describe() const
{
    return "GL_RENDERER=" + renderer + "; GL_VERSION=" + version + "; GL_VENDOR=" + vendor + "; GLSL=" + glslVersion +
           (coreProfile ? "; core profile" : "; compatibility profile");
}

struct OffscreenContext::Impl
{
    OSMesaContext context = nullptr;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> buffer;  // OSMesa renders straight into this memory
    ContextInfo info;

    ~Impl()
    {
        if (context != nullptr)
        {
            if (OSMesaGetCurrentContext() == context)
                OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
            OSMesaDestroyContext(context);
        }
    }
};

OffscreenContext::OffscreenContext(int width, int height) : impl_(std::make_unique<Impl>())
{
    if (width < 1 || height < 1 || width > kMaxSize || height > kMaxSize)
        throw OffscreenError("offscreen context: size " + std::to_string(width) + "x" + std::to_string(height) +
                             " is outside 1.." + std::to_string(kMaxSize));
    impl_->width = width;
    impl_->height = height;
    impl_->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);

    // 1. The renderer's target: a 3.3 core profile (Mesa gives the highest core version it has).
    const int core[] = {OSMESA_FORMAT,
                        OSMESA_RGBA,
                        OSMESA_DEPTH_BITS,
                        24,
                        OSMESA_STENCIL_BITS,
                        8,
                        OSMESA_PROFILE,
                        OSMESA_CORE_PROFILE,
                        OSMESA_CONTEXT_MAJOR_VERSION,
                        3,
                        OSMESA_CONTEXT_MINOR_VERSION,
                        3,
                        0};
    impl_->context = OSMesaCreateContextAttribs(core, nullptr);
    impl_->info.coreProfile = impl_->context != nullptr;
    // 2. Builds whose OSMesa lacks core profiles (classic swrast) may still offer a 3.3 compatibility one.
    if (impl_->context == nullptr)
    {
        const int compat[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              3,
                              0};
        impl_->context = OSMesaCreateContextAttribs(compat, nullptr);
    }
    // 3. Very old OSMesa without the attribute entry point; the renderer then checks the version it got.
    if (impl_->context == nullptr)
        impl_->context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (impl_->context == nullptr)
        throw OffscreenError("offscreen context: OSMesa could not create a context (is libosmesa6 installed?)");

    makeCurrent();
    impl_->info.renderer = glString(GL_RENDERER);
    impl_->info.version = glString(GL_VERSION);
    impl_->info.vendor = glString(GL_VENDOR);
    impl_->info.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
}

OffscreenContext::~OffscreenContext() = default;
OffscreenContext::OffscreenContext(OffscreenContext &&) noexcept = default;
OffscreenContext &OffscreenContext::operator=(OffscreenContext &&) noexcept = default;

void OffscreenContext::makeCurrent()
{
    if (OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, impl_->width, impl_->height) ==
        GL_FALSE)
        throw OffscreenError("offscreen context: OSMesaMakeCurrent failed for " + std::to_string(impl_->width) + "x" +
                             std::to_string(impl_->height));
}

GlProc OffscreenContext::getProcAddress(const char *name)
{
    return OSMesaGetProcAddress(name);
}

int OffscreenContext::width() const
{
    return impl_->width;
}

int OffscreenContext::height() const
{
    return impl_->height;
}

const ContextInfo &OffscreenContext::info() const
{
    return impl_->info;
}

std::vector<std::uint8_t> OffscreenContext::readPixels() const
{
    // OSMesa may defer rasterisation (llvmpipe runs threads); glFinish makes the buffer complete.
    if (auto finish = reinterpret_cast<FinishFn>(OSMesaGetProcAddress("glFinish")))
        finish();

    GLint yUp = 1;
    if (OSMesaGetCurrentContext() == impl_->context)
        OSMesaGetIntegerv(OSMESA_Y_UP, &yUp);

    const std::size_t rowBytes = static_cast<std::size_t>(impl_->width) * 4;
    std::vector<std::uint8_t> pixels(impl_->buffer.size());
    for (int row = 0; row < impl_->height; ++row)
    {
        // With Y up (OSMesa's default, GL's convention) buffer row 0 is the bottom of the image.
        const int source = yUp != 0 ? impl_->height - 1 - row : row;
        std::memcpy(pixels.data() + static_cast<std::size_t>(row) * rowBytes,
                    impl_->buffer.data() + static_cast<std::size_t>(source) * rowBytes, rowBytes);
    }
    return pixels;
}

}  // namespace pathlab::offscreen
