#include "command_line.h"

#include "tools/charcoal/camera_options.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/param_options.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <cstring>
#include <sstream>

namespace charcoal::viewer {

std::string shellQuoted(const std::string& text) {
    bool safe = !text.empty() && std::all_of(text.begin(), text.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("_./-+:=,@%", c);
    });
    if (safe) return text;
    std::string quoted = "'";
    for (char c : text)
        quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string charcoalProgram(const char* pathVariable, const std::filesystem::path& viewer) {
    namespace fs = std::filesystem;
    std::error_code error;
    auto executable = [&](const fs::path& file) {
        constexpr fs::perms kAnyExec = fs::perms::owner_exec | fs::perms::group_exec | fs::perms::others_exec;
        return fs::is_regular_file(file, error) &&
               (fs::status(file, error).permissions() & kAnyExec) != fs::perms::none;
    };
    const fs::path sibling = viewer.parent_path() / "charcoal";
    const bool hasSibling = !viewer.empty() && executable(sibling);
    std::istringstream directories(pathVariable ? pathVariable : "");
    for (std::string directory; std::getline(directories, directory, ':');) {
        const fs::path found = fs::path(directory.empty() ? "." : directory) / "charcoal";
        if (!executable(found)) continue;
        // The first one on PATH is what the shell runs.
        if (!hasSibling || fs::equivalent(found, sibling, error)) return "charcoal";
        break;
    }
    return hasSibling ? shellQuoted(fs::absolute(sibling, error).string()) : "charcoal";
}

std::string charcoalProgram() {
    std::error_code error;
    return charcoalProgram(std::getenv("PATH"), std::filesystem::read_symlink("/proc/self/exe", error));
}

std::string renderCommand(const std::string& program, const std::string& model, bool zUp, uint32_t samples,
                          unsigned width, unsigned height, const ViewSettings& view) {
    using tools::shortestDecimal;
    const raster::CameraSettings defaultsCamera{};
    std::string command = program + " render " + shellQuoted(model) + " -o charcoal.png --size " +
                          std::to_string(width) + "x" + std::to_string(height);
    if (zUp) command += " --up z";
    if (samples != tools::CameraOptions{}.samples) command += " --samples " + std::to_string(samples);
    command += " --yaw " + shortestDecimal(view.camera.yawDegrees) + " --pitch " +
               shortestDecimal(view.camera.pitchDegrees);
    if (view.camera.distance > 0) command += " --distance " + shortestDecimal(view.camera.distance);
    if (view.camera.fovYDegrees != defaultsCamera.fovYDegrees)
        command += " --fov " + shortestDecimal(view.camera.fovYDegrees);
    if (view.camera.rollDegrees != defaultsCamera.rollDegrees)
        command += " --roll " + shortestDecimal(view.camera.rollDegrees);
    if (view.dynamicPaper) command += " --dynamic-paper";
    if (std::string flags = tools::paramFlags(view.params); !flags.empty()) command += " " + flags;
    return command;
}

std::string compositeCommand(const std::string& program, const std::string& input, std::optional<int> frame,
                             const Params& params, const Vec3& fileLight) {
    std::string command = program + " composite " + shellQuoted(input);
    if (frame)
        command += " --frames " + std::to_string(*frame) + " -o " + shellQuoted("charcoal.####.png");
    else
        command += " -o charcoal.png";
    // The light is the file's unless it was moved: compared with the file's, not with Params{}'s.
    if (params.light != fileLight)
        for (const ParamField& field : paramFields())
            if (std::string(field.name) == "light") command += " " + tools::paramFlag(params, field);
    if (std::string flags = tools::paramFlags(params, {"light"}); !flags.empty()) command += " " + flags;
    return command;
}

} // namespace charcoal::viewer
