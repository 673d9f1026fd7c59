// libFuzzer target: the frame-pattern and frame-list parsers of composite and gbuffer
// (offline/frames/frame_sequence.h). The input is "PATTERN\nLIST\nPATH": the pattern is parsed, expanded
// for the listed frames and matched against PATH.
#include "charcoal/error.h"
#include "offline/frames/frame_sequence.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal;
    const std::string text(reinterpret_cast<const char*>(data), size);
    const size_t first = text.find('\n');
    const size_t second = first == std::string::npos ? std::string::npos : text.find('\n', first + 1);
    const std::string pattern = text.substr(0, first);
    const std::string list = first == std::string::npos ? "" : text.substr(first + 1, second - first - 1);
    const std::string path = second == std::string::npos ? "" : text.substr(second + 1);
    try {
        const frames::FramePattern parsed(pattern);
        parsed.match(path);
        const std::vector<int> frames = frames::parseFrameList(list);
        // Expanding every frame of a million-frame list would only measure the allocator.
        for (size_t i = 0; i < frames.size() && i < 64; ++i)
            if (parsed.match(parsed.path(frames[i]).string()) != frames[i] && parsed.hasPlaceholder())
                __builtin_trap(); // a frame's own path must match back to it
    } catch (const Error&) {
    }
    return 0;
}
