#include "offline/exr/camera_track.h"

#include "charcoal/error.h"
#include "offline/io/json_parse.h"
#include "offline/io/small_file.h"

#include <ImathMatrix.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace charcoal::exr {
namespace {

using Json = nlohmann::json;

constexpr const char* kFormatKey = "charcoal_camera_track";
constexpr int kFormatVersion = 1;

class TrackReader {
public:
    explicit TrackReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error("camera track '" + source_ + "': " + what);
    }

    Matrix44 matrix(const Json& entry, const char* key, const std::string& at) const {
        const auto found = entry.find(key);
        if (found == entry.end()) fail(at + " has no \"" + key + "\" (16 numbers, row by row)");
        const Json& list = *found;
        if (!list.is_array() || list.size() != 16)
            fail(at + " \"" + key + "\": expected 16 numbers, row by row (OpenEXR's row vectors), got " +
                 (list.is_array() ? std::to_string(list.size()) + " values" : list.dump()));
        Matrix44 m;
        for (size_t i = 0; i < 16; ++i) {
            if (!list[i].is_number() || !std::isfinite(list[i].get<double>()) ||
                std::abs(list[i].get<double>()) > 3.0e38)
                fail(at + " \"" + key + "\"[" + std::to_string(i) + "] = " + list[i].dump() +
                     ": expected a finite number");
            m[i] = list[i].get<float>();
        }
        Imath::M44f a;
        for (int i = 0; i < 16; ++i)
            a[i / 4][i % 4] = m[size_t(i)];
        // Both are inverted (positions from depth; NDC back to camera space): a singular one is no camera.
        if (!(std::abs(a.determinant()) > 1e-30f)) fail(at + " \"" + key + "\" has no inverse");
        return m;
    }

    std::map<int, CameraMatrices> read(const std::string& text) const {
        const Json root = io::parseJson<Json>(text, "camera track '" + source_ + "'");
        if (!root.is_object()) fail("expected a JSON object with \"" + std::string(kFormatKey) + "\": 1");
        const auto version = root.find(kFormatKey);
        if (version == root.end() || !version->is_number_integer() ||
            version->get<double>() != kFormatVersion)
            fail("expected \"" + std::string(kFormatKey) + "\": " + std::to_string(kFormatVersion) +
                 ", got " + (version == root.end() ? std::string("no such key") : version->dump()));
        for (const auto& [key, value] : root.items())
            if (key != kFormatKey && key != "source" && key != "frames")
                fail("unknown key \"" + key + "\" (expected " + kFormatKey + ", source, frames)");
        if (const auto source = root.find("source"); source != root.end() && !source->is_string())
            fail("\"source\": expected a string (who wrote the track), got " + source->dump());
        const auto frames = root.find("frames");
        if (frames == root.end() || !frames->is_array() || frames->empty())
            fail("expected \"frames\": a list of {\"frame\": N, \"worldToCamera\": [...], \"worldToNDC\": "
                 "[...]}");
        std::map<int, CameraMatrices> out;
        for (size_t i = 0; i < frames->size(); ++i) {
            const Json& entry = (*frames)[i];
            std::string at = "frames[" + std::to_string(i) + "]";
            if (!entry.is_object()) fail(at + ": expected an object, got " + entry.dump());
            const auto frame = entry.find("frame");
            // Compared as a double: an unsigned 2^64 - 1 read as a signed integer would wrap to -1.
            if (frame == entry.end() || !frame->is_number_integer() ||
                !(std::abs(frame->get<double>()) <= 1e9))
                fail(at + " \"frame\": expected a whole frame number within +-1e9, got " +
                     (frame == entry.end() ? std::string("no such key") : frame->dump()));
            const int number = int(frame->get<double>());
            at += " (frame " + std::to_string(number) + ")";
            for (const auto& [key, value] : entry.items())
                if (key != "frame" && key != "worldToCamera" && key != "worldToNDC")
                    fail(at + ": unknown key \"" + key + "\" (expected frame, worldToCamera, worldToNDC)");
            CameraMatrices camera{matrix(entry, "worldToCamera", at), matrix(entry, "worldToNDC", at)};
            if (!out.emplace(number, camera).second)
                fail(at + ": frame " + std::to_string(number) + " is listed twice");
        }
        return out;
    }

private:
    std::string source_;
};

} // namespace

CameraTrack CameraTrack::load(const std::filesystem::path& path) {
    return parse(io::readSmallFile(path, "camera track '" + path.string() + "'", kMaxCameraTrackBytes,
                                   "a track of a million frames needs"),
                 path.string());
}

CameraTrack CameraTrack::parse(const std::string& json, const std::string& source) {
    CameraTrack track;
    track.source_ = source;
    track.frames_ = TrackReader(source).read(json);
    return track;
}

const CameraMatrices& CameraTrack::at(int frame) const {
    if (frame == kSingleFileFrame) {
        if (frames_.size() != 1)
            throw Error("camera track '" + source_ + "' holds " + std::to_string(frames_.size()) +
                        " frames and the input is one file: give the input as a frame pattern "
                        "(shot.####.exr) so each file takes its frame's camera");
        return frames_.begin()->second;
    }
    const auto found = frames_.find(frame);
    if (found == frames_.end())
        throw Error("camera track '" + source_ + "' has no camera for frame " + std::to_string(frame) +
                    " (it has " + std::to_string(frames_.begin()->first) + "-" +
                    std::to_string(frames_.rbegin()->first) + ", " + std::to_string(frames_.size()) +
                    " frames)");
    return found->second;
}

} // namespace charcoal::exr
