#pragma once
/// @file
/// The planner colours shared by the plots, the 3D renderer's path legend and the GUI.
///
/// Plain floats and no Qt, so code that must not see Qt (the CLI's render set-up, core) can use the same
/// colours: a caller converts Rgba to `render::Rgba` field by field, or to QColor with toQColor()
/// (Charts.h).

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace pathlab::charts
{

/// A colour with straight (not premultiplied) alpha, each channel in [0, 1], sRGB.
struct Rgba
{
    float r = 0.0F;
    float g = 0.0F;
    float b = 0.0F;
    float a = 1.0F;

    bool operator==(const Rgba &) const = default;
};

/// A colour from 0xRRGGBB, e.g. `rgbHex(0x1f77b4)`.
constexpr Rgba rgbHex(std::uint32_t hex, float alpha = 1.0F)
{
    return {static_cast<float>((hex >> 16U) & 0xffU) / 255.0F, static_cast<float>((hex >> 8U) & 0xffU) / 255.0F,
            static_cast<float>(hex & 0xffU) / 255.0F, alpha};
}

/// Number of colours in the palette before paletteColor() cycles.
inline constexpr std::size_t kPaletteSize = 10;

/// The i-th colour (cycling) of Tableau 10 with its red and brown replaced, since red means a collision: blue,
/// orange, green, dark teal, purple, ochre, pink, grey, olive, cyan. Identical to `render::paletteColor`, so index-based colouring agrees
/// between the plots and the 3D views.
Rgba paletteColor(std::size_t index);

/// The colour of one planner label, the same in every picture whatever else is plotted beside it.
///
/// PathLab's own planners and the stock planners the demo runs have fixed, distinct colours (AStar blue,
/// Bezier orange, RRTConnect green, RRTstar red, PRMstar purple, BITstar brown, ...). Any other label is
/// hashed (FNV-1a, so the same on every platform and run) onto the palette; two such labels can share a
/// colour. Use plannerColors() when the full list of labels is known and the colours must differ.
Rgba plannerColor(std::string_view label);

/// Colours for the labels of one comparison, in order: each label gets plannerColor(label) unless an
/// earlier label already took that colour, in which case it gets the first unused palette colour (palette
/// order cycles only when there are more labels than colours). Deterministic for a given label list.
std::vector<Rgba> plannerColors(const std::vector<std::string> &labels);

}  // namespace pathlab::charts
