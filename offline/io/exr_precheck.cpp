#include "offline/io/exr_precheck.h"

#include "charcoal/error.h"

#include <openexr.h>

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace charcoal::io {
namespace {

// The core library reports through a callback; this keeps its first message for ours (and keeps it
// off stderr, where its default handler would print it).
struct Messages {
    std::string first;
};

extern "C" void keepMessage(exr_const_context_t context, exr_result_t code, const char* message) {
    void* data = nullptr;
    if (exr_get_user_data(context, &data) != EXR_ERR_SUCCESS || !data) return;
    auto* messages = static_cast<Messages*>(data);
    if (messages->first.empty()) messages->first = message ? message : exr_get_error_code_as_string(code);
}

class Checker {
public:
    Checker(const std::filesystem::path& path, const ExrLimits& limits) : path_(path), limits_(limits) {
        exr_context_initializer_t init = EXR_DEFAULT_CONTEXT_INITIALIZER;
        init.error_handler_fn = keepMessage;
        init.user_data = &messages_;
        // The core library recovers from some damage it reports (it skips an attribute whose size exceeds
        // the file), but OpenEXR's C++ library, which reads the file next, would not: any report fails.
        const exr_result_t started = exr_start_read(&context_, path.c_str(), &init);
        if (started != EXR_ERR_SUCCESS || !messages_.first.empty()) {
            exr_finish(&context_); // the destructor does not run for a constructor that throws
            fail("");
        }
    }
    ~Checker() { exr_finish(&context_); }
    Checker(const Checker&) = delete;
    Checker& operator=(const Checker&) = delete;

    void checkChunks() {
        std::error_code error;
        fileBytes_ = std::filesystem::file_size(path_, error);
        if (error) fail("cannot measure the file: " + error.message());
        int parts = 0;
        if (exr_get_count(context_, &parts) != EXR_ERR_SUCCESS) fail("");
        for (int part = 0; part < parts; ++part)
            checkWindows(part);
        for (int part = 0; part < parts; ++part)
            checkPart(part);
        std::sort(spans_.begin(), spans_.end());
        for (size_t i = 1; i < spans_.size(); ++i)
            if (spans_[i].first < spans_[i - 1].second)
                missing("two chunks share the bytes at offset " + std::to_string(spans_[i].first));
    }

private:
    std::filesystem::path path_;
    ExrLimits limits_;
    exr_context_t context_ = nullptr;
    Messages messages_;
    uint64_t fileBytes_ = 0;
    std::vector<std::pair<uint64_t, uint64_t>> spans_; // [begin, end) of every chunk's data

    [[noreturn]] void fail(const std::string& what) const {
        std::string why = !what.empty()              ? what
                          : !messages_.first.empty() ? messages_.first
                                                     : "damaged header";
        if (why.find("data window") != std::string::npos)
            why += " (the data window must hold at least one pixel)";
        throw Error("cannot read EXR '" + path_.string() + "': " + why);
    }
    [[noreturn]] void missing(const std::string& what) const {
        fail("pixel data is missing (a truncated file or an unfinished render): " + what);
    }

    static int64_t side(int32_t min, int32_t max) { return int64_t(max) - min + 1; }

    void checkWindows(int part) {
        exr_attr_box2i_t display{}, data{};
        if (exr_get_display_window(context_, part, &display) != EXR_ERR_SUCCESS ||
            exr_get_data_window(context_, part, &data) != EXR_ERR_SUCCESS)
            fail("");
        const int64_t width = side(display.min.x, display.max.x), height = side(display.min.y, display.max.y);
        if (part == 0 && (width > limits_.maxDisplaySide || height > limits_.maxDisplaySide))
            throw Error("input '" + path_.string() + "': display window " + std::to_string(width) + "x" +
                        std::to_string(height) + " exceeds the limit of " +
                        std::to_string(limits_.maxDisplaySide) + " pixels per side");
        const int64_t dataPixels = side(data.min.x, data.max.x) * side(data.min.y, data.max.y);
        if (part == 0 && limits_.maxDisplayOverData > 0 && width * height > limits_.freeDisplayPixels &&
            width * height > dataPixels * limits_.maxDisplayOverData)
            throw Error("input '" + path_.string() + "': display window " + std::to_string(width) + "x" +
                        std::to_string(height) + " around a data window of " +
                        std::to_string(side(data.min.x, data.max.x)) + "x" +
                        std::to_string(side(data.min.y, data.max.y)) + ": a frame over " +
                        std::to_string(limits_.freeDisplayPixels) + " pixels may be at most " +
                        std::to_string(limits_.maxDisplayOverData) +
                        " times the data window the file holds (the rest would be blank paper, drawn at the "
                        "display window's cost)");
        if (side(data.min.x, data.max.x) > limits_.maxDataSide ||
            side(data.min.y, data.max.y) > limits_.maxDataSide)
            throw Error("input '" + path_.string() + "': part " + std::to_string(part) + " data window (" +
                        std::to_string(data.min.x) + "," + std::to_string(data.min.y) + ")-(" +
                        std::to_string(data.max.x) + "," + std::to_string(data.max.y) +
                        ") exceeds the limit of " + std::to_string(limits_.maxDataSide) + " pixels per side");
    }

    void check(exr_result_t result, const char* what) {
        if (result == EXR_ERR_SUCCESS) return;
        missing(std::string(what) + ": " +
                (messages_.first.empty() ? exr_get_error_code_as_string(result) : messages_.first));
    }

    void add(const exr_chunk_info_t& chunk) {
        if (chunk.data_offset > fileBytes_ || chunk.packed_size > fileBytes_ - chunk.data_offset)
            missing("a chunk lies past the end of the file");
        spans_.emplace_back(chunk.data_offset, chunk.data_offset + chunk.packed_size);
    }

    void checkPart(int part) {
        exr_storage_t storage = EXR_STORAGE_LAST_TYPE;
        int32_t chunks = 0;
        if (exr_get_storage(context_, part, &storage) != EXR_ERR_SUCCESS ||
            exr_get_chunk_count(context_, part, &chunks) != EXR_ERR_SUCCESS || chunks < 0)
            fail("");
        // The chunk table is 8 bytes a chunk inside the file: a header claiming more chunks than that is
        // not this file's.
        if (uint64_t(chunks) * 8 > fileBytes_)
            missing("part " + std::to_string(part) + " claims " + std::to_string(chunks) + " chunks");
        if (storage == EXR_STORAGE_SCANLINE) return scanlines(part);
        if (storage == EXR_STORAGE_TILED) return tiles(part);
    }

    void scanlines(int part) {
        exr_attr_box2i_t window{};
        int32_t lines = 0;
        if (exr_get_data_window(context_, part, &window) != EXR_ERR_SUCCESS ||
            exr_get_scanlines_per_chunk(context_, part, &lines) != EXR_ERR_SUCCESS || lines < 1)
            fail("");
        for (int64_t y = window.min.y; y <= window.max.y; y += lines) {
            exr_chunk_info_t chunk{};
            check(exr_read_scanline_chunk_info(context_, part, int(y), &chunk), "scanline chunk");
            add(chunk);
        }
    }

    void tiles(int part) {
        uint32_t tileWidth = 0, tileHeight = 0;
        exr_tile_level_mode_t mode = EXR_TILE_ONE_LEVEL;
        exr_tile_round_mode_t round = EXR_TILE_ROUND_DOWN;
        int32_t levelsX = 0, levelsY = 0;
        if (exr_get_tile_descriptor(context_, part, &tileWidth, &tileHeight, &mode, &round) !=
                EXR_ERR_SUCCESS ||
            exr_get_tile_levels(context_, part, &levelsX, &levelsY) != EXR_ERR_SUCCESS)
            fail("");
        for (int lx = 0; lx < levelsX; ++lx)
            for (int ly = 0; ly < levelsY; ++ly) {
                if (mode != EXR_TILE_RIPMAP_LEVELS && lx != ly) continue; // mipmaps are square levels only
                int32_t width = 0, height = 0;
                if (exr_get_level_sizes(context_, part, lx, ly, &width, &height) != EXR_ERR_SUCCESS) fail("");
                const int64_t across = (int64_t(width) + tileWidth - 1) / tileWidth;
                const int64_t down = (int64_t(height) + tileHeight - 1) / tileHeight;
                for (int64_t ty = 0; ty < down; ++ty)
                    for (int64_t tx = 0; tx < across; ++tx) {
                        exr_chunk_info_t chunk{};
                        check(exr_read_tile_chunk_info(context_, part, int(tx), int(ty), lx, ly, &chunk),
                              "tile chunk");
                        add(chunk);
                    }
            }
    }
};

} // namespace

void precheckExr(const std::filesystem::path& path, const ExrLimits& limits) {
    Checker checker(path, limits);
    checker.checkChunks();
}

} // namespace charcoal::io
