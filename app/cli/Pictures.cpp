#include "Pictures.h"

#include <cstdio>

#include "pathlab/core/AtomicFile.h"
#include "pathlab/core/Error.h"
#include "pathlab/core/Log.h"

namespace pathlab::cli
{

PictureWriter::PictureWriter(int width, int height) : context_(width, height)
{
    renderer_.initialize(&offscreen::OffscreenContext::getProcAddress);
    glRenderer_ = context_.info().describe();
    core::log(core::LogLevel::Info, "render: " + glRenderer_);
}

void PictureWriter::write(const render::Scene &scene, const render::Camera &camera, const std::filesystem::path &file)
{
    renderer_.setScene(scene);
    renderer_.setCamera(camera);
    renderer_.render(0, width(), height());
    render::Image image{width(), height(), context_.readPixels()};
    // Saved atomically (a killed run or a full disk never leaves half a PNG under the final name), and only over a
    // regular file (AtomicFile.h): a failure is an Error naming the file.
    std::string png;
    try
    {
        png = image.pngBytes();
    }
    catch (const render::RenderError &e)
    {
        throw core::Error(file.string() + ": " + e.what());
    }
    core::writeFileAtomically(file, png);
}

std::pair<int, int> parseSize(const std::string &text)
{
    int w = 0, h = 0;
    char x = 0;
    if (std::sscanf(text.c_str(), "%d%c%d", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w < 16 || h < 16 ||
        w > 8192 || h > 8192)
        throw core::Error("--size '" + text + "': expected WIDTHxHEIGHT between 16x16 and 8192x8192");
    return {w, h};
}

}  // namespace pathlab::cli
