#pragma once
/// @file
/// The one image type (RGBA8, top-left origin), PNG input and output, and the image comparison used by the
/// baseline tests (STYLE.md section 7, after OpenSCAD's tests/image_compare.py and F3D's image tests).

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace pathlab::render
{

/// Thrown by the renderer and by PNG input/output, with a message naming what failed.
class RenderError : public std::runtime_error
{
public:
    using std::runtime_error::runtime_error;
};

/// An RGBA8 image: rows from the top, 4 bytes per pixel, no padding (`rgba.size() == width * height * 4`).
struct Image
{
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    /// A width x height image filled with one colour.
    static Image filled(int width, int height, std::array<std::uint8_t, 4> color);

    bool empty() const
    {
        return width <= 0 || height <= 0;
    }
    /// True when the buffer holds exactly width * height * 4 bytes.
    bool valid() const;
    /// Byte offset of pixel (x, y), x from the left, y from the top.
    std::size_t offset(int x, int y) const
    {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
    }
    std::array<std::uint8_t, 4> pixel(int x, int y) const;
    void setPixel(int x, int y, std::array<std::uint8_t, 4> color);

    /// Writes an 8-bit RGBA PNG (no time stamp, so equal images give equal files). Creates missing parent
    /// folders. Throws RenderError.
    void writePng(const std::filesystem::path &path) const;
    /// The PNG file writePng() would write, as bytes (for a caller that saves them atomically).
    /// @throws RenderError when the image is empty or cannot be encoded.
    std::string pngBytes() const;
    /// Reads any PNG libpng reads (grey, palette, 16-bit, with or without alpha) as RGBA8. Throws RenderError.
    static Image readPng(const std::filesystem::path &path);

    bool operator==(const Image &) const = default;
};

/// Tolerances of compareImages().
struct CompareOptions
{
    /// Per-channel differences below this are ignored (rasteriser rounding).
    int channelTolerance = 8;
    /// Largest share (0..1) of 3x3 blocks that may differ and still pass. 0: none may. A test that raises
    /// it must say why in a comment.
    double threshold = 0.0;
};

/// What compareImages() found.
struct CompareResult
{
    bool passed = false;
    bool sizeMismatch = false;
    std::size_t differingBlocks = 0;  ///< 3x3 blocks (overlapping, one per interior pixel) that differ
    std::size_t blocks = 0;           ///< all such blocks
    double share = 0.0;               ///< differingBlocks / blocks
    int maxChannelDifference = 0;     ///< largest per-channel difference anywhere
    /// The expected image dimmed to grey, with pixels of differing blocks in red and other pixels beyond
    /// the tolerance in orange; empty when sizes differ.
    Image diff;
    /// One line: "0.0123% of 3x3 blocks differ (4 of 32604), max channel difference 87".
    std::string summary() const;
};

/// Compares @p actual with @p expected. A channel difference below the tolerance counts as none. A 3x3 block
/// differs when, in one channel, all nine of its pixels differ in the same direction (all brighter or all
/// darker): isolated pixels and edges that moved by a pixel are rasteriser noise, a patch that changed is
/// not. Passes when the share of differing blocks is at most the threshold. Images of different sizes fail.
CompareResult compareImages(const Image &actual, const Image &expected, const CompareOptions &options = {});

/// Outcome of checkBaseline().
struct BaselineResult
{
    bool passed = false;
    bool updated = false;              ///< PATHLAB_UPDATE_BASELINES=1 wrote the baseline
    std::filesystem::path actualPath;  ///< written when the check failed
    std::filesystem::path diffPath;    ///< written when the images differ
    CompareResult comparison;
    std::string message;  ///< what happened, with the paths written; print it
};

/// The baseline workflow of the image tests and of any CLI rendering test:
/// - environment PATHLAB_UPDATE_BASELINES=1: writes @p actual to @p baseline unless the existing baseline
///   already passes (so unchanged baselines keep their files), and passes;
/// - baseline missing: writes `<outputDir>/<stem>.actual.png` and fails;
/// - otherwise compares; on failure writes `<stem>.actual.png` and `<stem>.diff.png` into @p outputDir.
BaselineResult checkBaseline(const Image &actual, const std::filesystem::path &baseline,
                             const std::filesystem::path &outputDir, const CompareOptions &options = {});

}  // namespace pathlab::render
