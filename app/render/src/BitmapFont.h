#pragma once
// The built-in 5x8 bitmap font for legends and captions: printable ASCII (0x20..0x7e), compiled into the
// library so images never depend on installed fonts (STYLE.md section 7). Rows 0..6 hold capitals and
// digits, row 7 descenders.

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

namespace pathlab::render::font
{

constexpr int kGlyphWidth = 5;
constexpr int kGlyphHeight = 8;
constexpr int kAdvance = 6;      // glyph width plus one column of spacing
constexpr int kLineHeight = 10;  // glyph height plus two rows of spacing
constexpr char kFirst = ' ';
constexpr char kLast = '~';
constexpr int kGlyphCount = kLast - kFirst + 1;

/// Rows top to bottom; bit 4 is the leftmost column.
using Glyph = std::array<std::uint8_t, kGlyphHeight>;

/// The glyph of @p c; '?' for characters outside printable ASCII.
const Glyph &glyph(char c);

/// Index of @p c's cell in the atlas ('?' for unprintable characters).
int glyphIndex(char c);

/// Width in pixels of @p text at magnification 1 (no trailing spacing column).
int textWidth(std::string_view text);

/// All glyphs side by side in one row of kAdvance x kGlyphHeight cells, one byte per pixel (255 = ink),
/// for an R8 texture of width kGlyphCount * kAdvance and height kGlyphHeight.
std::vector<std::uint8_t> atlas();

}  // namespace pathlab::render::font
