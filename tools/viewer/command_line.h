// tools/viewer/command_line.h — the command that draws offline what the viewer shows: `charcoal render` for a
// mesh, `charcoal composite` for EXR files. The parameter flags come from tools::paramFlags (the Params tables),
// numbers in their shortest exact form, so the command reproduces the drawing bit for bit.
#pragma once

#include "controls.h"

#include <filesystem>
#include <optional>
#include <string>

namespace charcoal::viewer {

// Single quotes unless the text is plainly safe for a POSIX shell.
std::string shellQuoted(const std::string& text);

// How the copied command names charcoal, so that it runs as pasted and runs the build the viewer is: the
// bare `charcoal` when `pathVariable` (a $PATH) finds the charcoal that stands beside `viewer` (this
// executable), or finds one and none stands beside it; else the sibling's path, quoted (a build tree's
// bin/, not on PATH, or another charcoal installed first on it).
std::string charcoalProgram(const char* pathVariable, const std::filesystem::path& viewer);
// The same for this process: $PATH and /proc/self/exe.
std::string charcoalProgram();

// The current view of `model` at `width` x `height`, rasterized at `samples` per pixel: camera, --samples and
// every Params field that differs from its default.
// `program` is charcoalProgram()'s.
std::string renderCommand(const std::string& program, const std::string& model, bool zUp, uint32_t samples,
                          unsigned width, unsigned height, const ViewSettings& view);

// The EXR `input` (a file, or a pattern with `frame` its shown frame) drawn with `params`; --light only when
// it is not `fileLight`, the light the file itself gives.
std::string compositeCommand(const std::string& program, const std::string& input, std::optional<int> frame,
                             const Params& params, const Vec3& fileLight);

} // namespace charcoal::viewer
