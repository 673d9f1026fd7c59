// tools/charcoal/contact_sheet.h — `charcoal sweep`'s picture: drawings of one size in a grid on a grey
// board, each captioned with its values, a title line above, in the built-in bitmap font.
#pragma once

#include "tools/charcoal/bitmap_font.h"

#include <string>
#include <vector>

namespace charcoal::tools {

struct SheetCell {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;        // RGBA8 sRGB, as render::RenderedImage::rgba8
    std::vector<std::string> caption; // one line each
};

// Every cell must have the first cell's size. Captions are drawn twice as large as the font when the longest
// fits the cell's width, else at the font's size (cut at the cell's edge if even that does not fit).
Canvas layoutSheet(const std::vector<SheetCell>& cells, size_t columns, const std::string& title);

} // namespace charcoal::tools
