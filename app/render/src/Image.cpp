#include "pathlab/render/Image.h"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace pathlab::render
{

Image Image::filled(int width, int height, std::array<std::uint8_t, 4> color)
{
    Image image;
    image.width = std::max(width, 0);
    image.height = std::max(height, 0);
    image.rgba.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 4);
    for (std::size_t i = 0; i < image.rgba.size(); i += 4)
        std::memcpy(image.rgba.data() + i, color.data(), 4);
    return image;
}

bool Image::valid() const
{
    return width >= 0 && height >= 0 &&
           rgba.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4;
}

std::array<std::uint8_t, 4> Image::pixel(int x, int y) const
{
    const std::size_t o = offset(x, y);
    return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
}

void Image::setPixel(int x, int y, std::array<std::uint8_t, 4> color)
{
    std::memcpy(rgba.data() + offset(x, y), color.data(), 4);
}

void Image::writePng(const std::filesystem::path &path) const
{
    if (empty() || !valid())
        throw RenderError("cannot write " + path.string() + ": the image is empty or its buffer has the wrong size");
    if (path.has_parent_path())
    {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    // libpng's simplified API writes IHDR, IDAT and IEND only: no time chunk, so equal images give equal files.
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(width);
    png.height = static_cast<png_uint_32>(height);
    png.format = PNG_FORMAT_RGBA;
    if (png_image_write_to_file(&png, path.c_str(), 0, rgba.data(), 0, nullptr) == 0)
    {
        const std::string why = png.message;
        png_image_free(&png);
        throw RenderError("cannot write " + path.string() + ": " + why);
    }
}

std::string Image::pngBytes() const
{
    if (empty() || !valid())
        throw RenderError("cannot encode a PNG: the image is empty or its buffer has the wrong size");
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = static_cast<png_uint_32>(width);
    png.height = static_cast<png_uint_32>(height);
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    // The first call measures, the second writes.
    if (png_image_write_to_memory(&png, nullptr, &size, 0, rgba.data(), 0, nullptr) == 0)
    {
        const std::string why = png.message;
        png_image_free(&png);
        throw RenderError("cannot encode a PNG: " + why);
    }
    std::string bytes(size, '\0');
    if (png_image_write_to_memory(&png, bytes.data(), &size, 0, rgba.data(), 0, nullptr) == 0)
    {
        const std::string why = png.message;
        png_image_free(&png);
        throw RenderError("cannot encode a PNG: " + why);
    }
    bytes.resize(size);
    return bytes;
}

Image Image::readPng(const std::filesystem::path &path)
{
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (png_image_begin_read_from_file(&png, path.c_str()) == 0)
    {
        const std::string why = png.message;
        png_image_free(&png);
        throw RenderError("cannot read " + path.string() + ": " + why);
    }
    png.format = PNG_FORMAT_RGBA;  // libpng converts grey, palette and 16-bit images
    Image image;
    image.width = static_cast<int>(png.width);
    image.height = static_cast<int>(png.height);
    image.rgba.resize(PNG_IMAGE_SIZE(png));
    if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0)
    {
        const std::string why = png.message;
        png_image_free(&png);
        throw RenderError("cannot read " + path.string() + ": " + why);
    }
    return image;
}

std::string CompareResult::summary() const
{
    if (sizeMismatch)
        return "image sizes differ";
    char text[160];
    std::snprintf(text, sizeof text, "%.4f%% of 3x3 blocks differ (%zu of %zu), max channel difference %d",
                  100.0 * share, differingBlocks, blocks, maxChannelDifference);
    return text;
}

CompareResult compareImages(const Image &actual, const Image &expected, const CompareOptions &options)
{
    CompareResult result;
    if (actual.width != expected.width || actual.height != expected.height || !actual.valid() || !expected.valid())
    {
        result.sizeMismatch = true;
        return result;
    }
    const int w = expected.width;
    const int h = expected.height;
    const std::size_t n = expected.rgba.size();

    // Sign of each channel's difference after the tolerance: -1, 0 or +1.
    std::vector<std::int8_t> sign(n, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
        const int d = static_cast<int>(actual.rgba[i]) - static_cast<int>(expected.rgba[i]);
        result.maxChannelDifference = std::max(result.maxChannelDifference, std::abs(d));
        if (std::abs(d) >= options.channelTolerance)
            sign[i] = d > 0 ? 1 : -1;
    }

    // One block per interior pixel (blocks overlap), as in OpenSCAD's image_compare.py.
    std::vector<std::uint8_t> inBadBlock(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x)
        {
            ++result.blocks;
            bool differs = false;
            for (int c = 0; c < 4 && !differs; ++c)
            {
                int sum = 0;
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        sum += sign[expected.offset(x + dx, y + dy) + static_cast<std::size_t>(c)];
                differs = std::abs(sum) == 9;
            }
            if (!differs)
                continue;
            ++result.differingBlocks;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    inBadBlock[static_cast<std::size_t>(y + dy) * static_cast<std::size_t>(w) +
                               static_cast<std::size_t>(x + dx)] = 1;
        }
    result.share =
        result.blocks == 0 ? 0.0 : static_cast<double>(result.differingBlocks) / static_cast<double>(result.blocks);
    result.passed = result.share <= options.threshold;
    if (result.blocks == 0)  // smaller than 3x3: no block rule to apply, so any real difference fails
        result.passed = std::none_of(sign.begin(), sign.end(), [](std::int8_t s) { return s != 0; });

    result.diff = Image::filled(w, h, {0, 0, 0, 255});
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
        {
            const std::size_t o = expected.offset(x, y);
            const bool beyondTolerance = sign[o] != 0 || sign[o + 1] != 0 || sign[o + 2] != 0 || sign[o + 3] != 0;
            std::array<std::uint8_t, 4> out{};
            if (inBadBlock[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] !=
                0)
                out = {255, 40, 40, 255};
            else if (beyondTolerance)
                out = {255, 170, 0, 255};
            else
            {
                // Dimmed grey of the expected image keeps the picture recognisable under the marks.
                const int luma =
                    (299 * expected.rgba[o] + 587 * expected.rgba[o + 1] + 114 * expected.rgba[o + 2]) / 1000;
                const auto grey = static_cast<std::uint8_t>(64 + luma / 2);
                out = {grey, grey, grey, 255};
            }
            result.diff.setPixel(x, y, out);
        }
    return result;
}

BaselineResult checkBaseline(const Image &actual, const std::filesystem::path &baseline,
                             const std::filesystem::path &outputDir, const CompareOptions &options)
{
    BaselineResult result;
    const std::string stem = baseline.stem().string();
    const char *update = std::getenv("PATHLAB_UPDATE_BASELINES");
    const bool updating = update != nullptr && std::strcmp(update, "1") == 0;
    const bool exists = std::filesystem::exists(baseline);

    if (exists)
        result.comparison = compareImages(actual, Image::readPng(baseline), options);

    if (updating)
    {
        result.passed = true;
        if (exists && result.comparison.passed)
        {
            result.message = "baseline " + baseline.string() + " unchanged (matches)";
            return result;
        }
        actual.writePng(baseline);
        result.updated = true;
        result.message =
            "PATHLAB_UPDATE_BASELINES=1: wrote baseline " + baseline.string() + " (look at it before committing)";
        return result;
    }

    if (!exists)
    {
        result.actualPath = outputDir / (stem + ".actual.png");
        actual.writePng(result.actualPath);
        result.message = "missing baseline " + baseline.string() + "; actual image written to " +
                         result.actualPath.string() +
                         " (look at it, then run with PATHLAB_UPDATE_BASELINES=1 to accept it)";
        return result;
    }

    if (result.comparison.passed)
    {
        result.passed = true;
        result.message = "matches " + baseline.string() + ": " + result.comparison.summary();
        return result;
    }
    result.actualPath = outputDir / (stem + ".actual.png");
    actual.writePng(result.actualPath);
    if (!result.comparison.diff.empty())
    {
        result.diffPath = outputDir / (stem + ".diff.png");
        result.comparison.diff.writePng(result.diffPath);
    }
    result.message = "differs from baseline " + baseline.string() + ": " + result.comparison.summary() +
                     "\n  actual: " + result.actualPath.string() +
                     (result.diffPath.empty() ? std::string{} : "\n  diff:   " + result.diffPath.string());
    return result;
}

}  // namespace pathlab::render
