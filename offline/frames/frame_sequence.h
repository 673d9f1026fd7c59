// offline/frames/frame_sequence.h — frame-numbered file names and frame lists, as render farms and compositors write
// them.
//
// A pattern is a path with frame placeholders, every one replaced by the same frame number:
//   ####     one '#' per digit, zero-padded: shot.####.exr, frame 7 -> shot.0007.exr (Nuke, Houdini,
//   Deadline)
//   @  @@@@  one '@' per digit, zero-padded; a single '@' is not padded (RV, DJV)
//   %04d %d  printf style: %0Nd pads to N digits, %d does not (Blender, FFmpeg, OpenCue)
// Frames wider than the padding are written in full (frame 12345 in #### -> 12345); negative frames keep
// their sign in front of the padded digits (-0007). A path with no placeholder names a single file.
//
// A frame list is a comma-separated list of items, each a frame or a range:
//   7            one frame
//   1-100        every frame from 1 to 100, inclusive (also 1..100, as Blender writes it)
//   1-100x4      every 4th frame from 1: 1, 5, 9, ... 97 (the last frame is only included when on the step)
//   -10--1       negative frames
//   1,5,10-20    any mixture
// Frames keep the order given; a frame listed twice is kept once (its first place).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::frames {

// More frames than this in one list is almost certainly a typo (1-1000000000), and would exhaust memory.
inline constexpr size_t kMaxFramesInList = 1000000;

class FramePattern {
public:
    // Parses the placeholders of `text`. Throws charcoal::Error naming the pattern when a printf conversion
    // other than %d / %0Nd appears ("%s"), padding exceeds 9 digits, or a placeholder is followed by a digit
    // or by another placeholder (the frame number's end would be ambiguous).
    explicit FramePattern(std::string text);

    const std::string& text() const { return text_; }
    bool hasPlaceholder() const { return segments_.size() > 1; }
    // The path of `frame`; the text itself when there is no placeholder.
    std::filesystem::path path(int frame) const;
    // The frame whose path is `path`, if it matches the pattern (every placeholder the same frame).
    std::optional<int> match(const std::string& path) const;
    // The same pattern with every placeholder written as `width` #s ("shot.###.exr" at 4: "shot.####.exr").
    std::string withPadding(int width) const;

private:
    struct Placeholder {
        int width = 0; // digits of zero padding; 0 or 1: none
    };
    std::string text_;
    std::vector<std::string> segments_; // literal text around the placeholders: placeholders_.size() + 1
    std::vector<Placeholder> placeholders_;
};

// Throws charcoal::Error naming the list and the bad item when the text is not a frame list as above, a
// range runs backwards (10-1), a step is not positive, a number does not fit in int, or the list holds more
// than kMaxFramesInList frames.
std::vector<int> parseFrameList(const std::string& text);

// Every frame whose file exists, found by listing the pattern's directory (placeholders in the directory
// part are not expanded), in increasing order. Throws charcoal::Error when the directory cannot be read.
std::vector<int> findFrames(const FramePattern& pattern);

// For the message of a search that found no frame: the files beside the pattern that the same pattern with
// another padding would match ("; 'shot.####.exr' matches 24 files, frames 1 to 24"), the padding that
// matches most; empty when no padding matches any.
std::string otherPaddingHint(const FramePattern& pattern);

} // namespace charcoal::frames
