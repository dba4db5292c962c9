#include "pathlab/charts/Palette.h"

#include <algorithm>
#include <array>
#include <utility>

namespace pathlab::charts
{

namespace
{

// Tableau 10 with its red and brick brown replaced (dark teal, ochre): red means a collision in every view. Same
// colours, same order as render::paletteColor.
constexpr std::array<std::uint32_t, kPaletteSize> kPalette = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0x00695c, 0x9467bd,
                                                              0x8c6d31, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};

// Planners that appear in nearly every comparison get fixed, distinct slots, so the paper's two planners and
// the stock baselines never share a colour by accident of hashing.
constexpr std::array<std::pair<std::string_view, std::size_t>, 10> kKnownPlanners = {{
    {"AStar", 0},
    {"Bezier", 1},
    {"RRTConnect", 2},
    {"RRTstar", 3},
    {"PRMstar", 4},
    {"BITstar", 5},
    {"WorkspaceAStar", 6},
    {"BezierPaper", 7},
    {"InformedRRTstar", 8},
    {"RRT", 9},
}};

std::size_t paletteSlot(std::string_view label)
{
    for (const auto &[name, slot] : kKnownPlanners)
        if (name == label)
            return slot;
    // FNV-1a 64: std::hash is not guaranteed to agree between standard libraries or builds.
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (const char c : label)
    {
        h ^= static_cast<unsigned char>(c);
        h *= 0x100000001b3ULL;
    }
    return static_cast<std::size_t>(h % kPaletteSize);
}

}  // namespace

Rgba paletteColor(std::size_t index)
{
    return rgbHex(kPalette[index % kPalette.size()]);
}

Rgba plannerColor(std::string_view label)
{
    return paletteColor(paletteSlot(label));
}

std::vector<Rgba> plannerColors(const std::vector<std::string> &labels)
{
    std::vector<Rgba> colors;
    colors.reserve(labels.size());
    std::array<std::size_t, kPaletteSize> uses{};  // how often each slot is taken
    for (const auto &label : labels)
    {
        std::size_t slot = paletteSlot(label);
        const auto leastUsed = std::min_element(uses.begin(), uses.end());
        if (uses[slot] > *leastUsed)
        {
            // Taken: the least used slot, lowest index first, so colours repeat only after all ten are used.
            slot = static_cast<std::size_t>(leastUsed - uses.begin());
        }
        ++uses[slot];
        colors.push_back(paletteColor(slot));
    }
    return colors;
}

}  // namespace pathlab::charts
