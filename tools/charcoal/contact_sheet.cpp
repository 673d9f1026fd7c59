#include "tools/charcoal/contact_sheet.h"

#include "charcoal/error.h"

#include <algorithm>
#include <cstring>

namespace charcoal::tools {

namespace {

constexpr int kGap = 12;                       // between cells and around the sheet
constexpr uint8_t kBoard[3] = {222, 222, 218}; // a mid-light grey, so white paper shows its edges
constexpr uint8_t kInk[3] = {32, 32, 32};

void copyCell(Canvas& canvas, const SheetCell& cell, int x0, int y0) {
    for (uint32_t y = 0; y < cell.height; ++y)
        std::memcpy(&canvas.rgba[((size_t(y0) + y) * canvas.width + size_t(x0)) * 4],
                    &cell.rgba[size_t(y) * cell.width * 4], size_t(cell.width) * 4);
}

} // namespace

Canvas layoutSheet(const std::vector<SheetCell>& cells, size_t columns, const std::string& title) {
    if (cells.empty() || columns == 0) throw Error("a contact sheet needs at least one cell");
    const uint32_t cellWidth = cells.front().width, cellHeight = cells.front().height;
    size_t lines = 0;
    int widest = 0;
    for (const SheetCell& cell : cells) {
        if (cell.width != cellWidth || cell.height != cellHeight)
            throw Error("contact sheet cells differ in size");
        lines = std::max(lines, cell.caption.size());
        for (const std::string& line : cell.caption)
            widest = std::max(widest, textWidth(line, 1));
    }
    const int scale = 2 * widest <= int(cellWidth) ? 2 : 1;
    const int captionHeight = int(lines) * kLineHeight * scale + kGap / 2;
    const int titleScale = 2;
    const int titleHeight = title.empty() ? 0 : kLineHeight * titleScale + kGap / 2;
    const size_t rows = (cells.size() + columns - 1) / columns;
    const size_t shownColumns = std::min(columns, cells.size());

    Canvas canvas;
    canvas.width = uint32_t(kGap + shownColumns * (cellWidth + kGap));
    canvas.height = uint32_t(kGap + titleHeight + rows * (cellHeight + captionHeight + kGap));
    canvas.rgba.resize(size_t(canvas.width) * canvas.height * 4);
    for (size_t i = 0; i < canvas.rgba.size(); i += 4) {
        std::memcpy(&canvas.rgba[i], kBoard, 3);
        canvas.rgba[i + 3] = 255;
    }
    if (!title.empty()) drawText(canvas, kGap, kGap, title, titleScale, kInk);
    for (size_t i = 0; i < cells.size(); ++i) {
        const int x = kGap + int(i % columns) * int(cellWidth + kGap);
        const int y = kGap + titleHeight + int(i / columns) * int(cellHeight + captionHeight + kGap);
        copyCell(canvas, cells[i], x, y);
        const size_t fits = size_t((int(cellWidth) / scale + kGlyphAdvance - kGlyphWidth) / kGlyphAdvance);
        for (size_t line = 0; line < cells[i].caption.size(); ++line)
            drawText(canvas, x, y + int(cellHeight) + kGap / 2 + int(line) * kLineHeight * scale,
                     cells[i].caption[line].substr(0, fits), scale, kInk);
    }
    return canvas;
}

} // namespace charcoal::tools
