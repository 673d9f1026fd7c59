#include "offline/frames/frame_sequence.h"

#include "charcoal/error.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <climits>
#include <set>
#include <system_error>

namespace charcoal::frames {
namespace {

constexpr int kMaxPadding = 9;

std::string padded(int frame, int width) {
    std::string digits = std::to_string(frame < 0 ? -static_cast<long long>(frame) : frame);
    if (int(digits.size()) < width) digits.insert(0, size_t(width) - digits.size(), '0');
    return frame < 0 ? "-" + digits : digits;
}

// A whole-number token of a frame list: an optional '-' and digits, nothing else.
std::optional<int> parseInt(const std::string& text) {
    int value = 0;
    const char* end = text.data() + text.size();
    auto [ptr, error] = std::from_chars(text.data(), end, value);
    if (error != std::errc() || ptr != end || text.empty() || text[0] == '+') return std::nullopt;
    return value;
}

// Splits "A-B" where either side may carry its own '-' sign: the separator is the first '-' after a digit.
// Blender's "A..B" (its frame_start..frame_end, as in `blender -f 1..24`) is the same range.
bool splitRange(const std::string& item, std::string& first, std::string& last) {
    if (size_t dots = item.find(".."); dots != std::string::npos) {
        first = item.substr(0, dots);
        last = item.substr(dots + 2);
        return true;
    }
    for (size_t i = 1; i < item.size(); ++i)
        if (item[i] == '-' && std::isdigit(static_cast<unsigned char>(item[i - 1]))) {
            first = item.substr(0, i);
            last = item.substr(i + 1);
            return true;
        }
    return false;
}

} // namespace

FramePattern::FramePattern(std::string text) : text_(std::move(text)) {
    std::string literal;
    auto placeholder = [&](int width) {
        if (width > kMaxPadding)
            throw Error("frame pattern '" + text_ + "': padding of " + std::to_string(width) +
                        " digits is more than the " + std::to_string(kMaxPadding) + " allowed");
        segments_.push_back(literal);
        literal.clear();
        placeholders_.push_back({width});
    };
    for (size_t i = 0; i < text_.size();) {
        char c = text_[i];
        if (c == '#' || c == '@') {
            size_t run = text_.find_first_not_of(c, i);
            if (run == std::string::npos) run = text_.size();
            placeholder(int(run - i));
            i = run;
        } else if (c == '%') {
            size_t j = i + 1;
            while (j < text_.size() && std::isdigit(static_cast<unsigned char>(text_[j])))
                ++j;
            if (j + 1 == i + 2 && j < text_.size() && text_[j] == '%') { // "%%" is a literal percent sign
                literal += '%';
                i = j + 1;
                continue;
            }
            if (j >= text_.size() || text_[j] != 'd')
                throw Error("frame pattern '" + text_ + "': '" + text_.substr(i, j - i + 1) +
                            "' is not a frame placeholder, expected %d or %0Nd (e.g. %04d), ####, or @");
            std::string width = text_.substr(i + 1, j - i - 1);
            if (!width.empty() && width[0] != '0')
                throw Error("frame pattern '" + text_ + "': '%" + width +
                            "d' pads with spaces, expected zero padding such as %0" + width + "d");
            placeholder(width.empty() ? 0 : width.size() > 4 ? kMaxPadding + 1 : std::stoi(width));
            i = j + 1;
        } else {
            literal += c;
            ++i;
        }
    }
    segments_.push_back(literal);
    // A frame number runs until the first non-digit: a digit or another placeholder right after one
    // leaves no way to tell where it ends ("shot.##0#.exr" writes frame 12 as "shot.1201.exr", which
    // reads back as frame 1201), so resuming and finding frames would miss files the pattern wrote.
    for (size_t i = 1; i < segments_.size(); ++i) {
        const std::string& next = segments_[i];
        const bool last = i + 1 == segments_.size();
        if ((!last && next.empty()) || (!next.empty() && std::isdigit(static_cast<unsigned char>(next[0]))))
            throw Error(
                "frame pattern '" + text_ + "': a frame placeholder is followed by " +
                (next.empty() ? "another placeholder" : "the digit '" + next.substr(0, 1) + "'") +
                ", so the frame number's end is ambiguous; put a separator such as '.' or '_' between");
    }
}

std::filesystem::path FramePattern::path(int frame) const {
    std::string out = segments_[0];
    for (size_t i = 0; i < placeholders_.size(); ++i)
        out += padded(frame, placeholders_[i].width) + segments_[i + 1];
    return out;
}

std::optional<int> FramePattern::match(const std::string& path) const {
    if (!path.starts_with(segments_[0])) return std::nullopt;
    size_t at = segments_[0].size();
    std::optional<int> frame;
    for (size_t i = 0; i < placeholders_.size(); ++i) {
        size_t start = at;
        if (at < path.size() && path[at] == '-') ++at;
        size_t digitsStart = at;
        while (at < path.size() && std::isdigit(static_cast<unsigned char>(path[at])))
            ++at;
        size_t digits = at - digitsStart;
        if (digits == 0) return std::nullopt;
        int width = std::max(placeholders_[i].width, 1);
        // A padded number is exactly `width` digits, or longer without a leading zero; so is an unpadded one.
        if (int(digits) < width || (int(digits) > width && path[digitsStart] == '0')) return std::nullopt;
        std::optional<int> value = parseInt(path.substr(start, at - start));
        if (!value || (frame && *frame != *value)) return std::nullopt;
        frame = value;
        const std::string& next = segments_[i + 1];
        if (path.compare(at, next.size(), next) != 0) return std::nullopt;
        at += next.size();
    }
    if (at != path.size()) return std::nullopt;
    return frame;
}

std::string FramePattern::withPadding(int width) const {
    std::string out = segments_[0];
    for (size_t i = 1; i < segments_.size(); ++i)
        out += std::string(size_t(width), '#') + segments_[i];
    return out;
}

std::vector<int> parseFrameList(const std::string& text) {
    std::vector<int> frames;
    std::set<int> seen;
    auto bad = [&](const std::string& item, const std::string& why) {
        return Error("--frames '" + text + "': '" + item + "' " + why +
                     "; expected frames and ranges such as 1-100, 1-100x4 or 1,5,10-20");
    };
    auto add = [&](int frame) {
        if (seen.insert(frame).second) frames.push_back(frame);
        if (frames.size() > kMaxFramesInList)
            throw Error("--frames '" + text + "' lists more than " + std::to_string(kMaxFramesInList) +
                        " frames");
    };
    if (text.empty()) throw bad(text, "is empty");
    size_t start = 0;
    while (start <= text.size()) {
        size_t comma = text.find(',', start);
        std::string item = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        start = comma == std::string::npos ? text.size() + 1 : comma + 1;
        if (item.empty()) throw bad(item, "is an empty item");
        std::string range = item, stepText;
        if (size_t x = item.find('x'); x != std::string::npos) {
            range = item.substr(0, x);
            stepText = item.substr(x + 1);
            if (stepText.empty()) throw bad(item, "ends in 'x' without a step (1-100x4: every 4th)");
        }
        std::string firstText, lastText;
        if (!splitRange(range, firstText, lastText)) {
            if (!stepText.empty()) throw bad(item, "has a step but is not a range");
            std::optional<int> frame = parseInt(range);
            if (!frame) throw bad(item, "is not a whole number");
            add(*frame);
            continue;
        }
        std::optional<int> first = parseInt(firstText), last = parseInt(lastText);
        if (!first || !last) throw bad(item, "is not a range of whole numbers");
        if (*last < *first) throw bad(item, "runs backwards");
        long long step = 1;
        if (!stepText.empty()) {
            std::optional<int> parsed = parseInt(stepText);
            if (!parsed || *parsed <= 0) throw bad(item, "has a step that is not a positive whole number");
            step = *parsed;
        }
        if ((static_cast<long long>(*last) - *first) / step + 1 > static_cast<long long>(kMaxFramesInList))
            throw Error("--frames '" + text + "' lists more than " + std::to_string(kMaxFramesInList) +
                        " frames");
        for (long long frame = *first; frame <= *last; frame += step)
            add(int(frame));
    }
    return frames;
}

std::vector<int> findFrames(const FramePattern& pattern) {
    std::filesystem::path path(pattern.text());
    std::filesystem::path directory = path.parent_path();
    if (FramePattern(directory.string()).hasPlaceholder())
        throw Error("input pattern '" + pattern.text() +
                    "' has frame placeholders in its directory: give the frames with --frames");
    FramePattern namePattern(path.filename().string());
    std::set<int> frames;
    std::error_code error;
    std::filesystem::directory_iterator it(directory.empty() ? "." : directory, error);
    if (error)
        throw Error("cannot list directory '" + (directory.empty() ? std::string(".") : directory.string()) +
                    "' to find the frames of '" + pattern.text() + "': " + error.message());
    for (const auto& entry : it) {
        if (std::optional<int> frame = namePattern.match(entry.path().filename().string()))
            frames.insert(*frame);
        if (frames.size() > kMaxFramesInList) break;
    }
    return {frames.begin(), frames.end()};
}

std::string otherPaddingHint(const FramePattern& pattern) {
    if (!pattern.hasPlaceholder()) return {};
    std::string best;
    std::vector<int> bestFrames;
    for (int width = 1; width <= kMaxPadding; ++width) {
        const std::string text = pattern.withPadding(width);
        if (text == pattern.text()) continue;
        std::vector<int> found = findFrames(FramePattern(text));
        if (found.size() > bestFrames.size()) best = text, bestFrames = std::move(found);
    }
    if (bestFrames.empty()) return {};
    return "; '" + best + "' matches " + std::to_string(bestFrames.size()) +
           (bestFrames.size() == 1 ? " file, frame " + std::to_string(bestFrames.front())
                                   : " files, frames " + std::to_string(bestFrames.front()) + " to " +
                                         std::to_string(bestFrames.back()));
}

} // namespace charcoal::frames
