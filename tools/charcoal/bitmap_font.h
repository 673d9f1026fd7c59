// tools/charcoal/bitmap_font.h — a tiny built-in bitmap font for the labels of `charcoal sweep`'s contact
// sheets: 5x7 glyphs (lowercase descenders in an eighth row) drawn for printable ASCII, so no font file is
// needed at run time. A character without a glyph is drawn as a hollow box.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace charcoal::tools {

// RGBA8, rows top-down.
struct Canvas {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

inline constexpr int kGlyphWidth = 5, kGlyphHeight = 8, kGlyphAdvance = 6; // in font pixels
inline constexpr int kLineHeight = 10;                                     // glyph rows and spacing

// The width of `text` in canvas pixels at `scale` canvas pixels per font pixel.
int textWidth(const std::string& text, int scale);

// Draws `text` with its top-left corner at (x, y), clipped to the canvas.
void drawText(Canvas& canvas, int x, int y, const std::string& text, int scale, const uint8_t rgb[3]);

} // namespace charcoal::tools
