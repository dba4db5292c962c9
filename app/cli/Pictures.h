#pragma once
// Pictures through OSMesa: one offscreen context and renderer reused for every image of a command.
#include <filesystem>
#include <memory>
#include <string>

#include "pathlab/offscreen/OffscreenContext.h"
#include "pathlab/render/Camera.h"
#include "pathlab/render/Renderer.h"
#include "pathlab/render/Scene.h"

namespace pathlab::cli
{

class PictureWriter
{
public:
    PictureWriter(int width, int height);
    /// Renders @p scene with @p camera and writes a PNG (atomically).
    void write(const render::Scene &scene, const render::Camera &camera, const std::filesystem::path &file);
    int width() const
    {
        return context_.width();
    }
    int height() const
    {
        return context_.height();
    }
    double aspect() const
    {
        return static_cast<double>(width()) / height();
    }
    const std::string &glRenderer() const
    {
        return glRenderer_;
    }

private:
    offscreen::OffscreenContext context_;
    render::Renderer renderer_;  // after the context: destroyed first
    std::string glRenderer_;
};

/// "1280x720" -> {1280, 720}. @throws core::Error on anything else.
std::pair<int, int> parseSize(const std::string &text);

}  // namespace pathlab::cli
