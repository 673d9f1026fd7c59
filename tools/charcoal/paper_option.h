// tools/charcoal/paper_option.h — `--paper drawn|none`, shared by `charcoal render` and `charcoal composite`:
// the drawing, or its ink alone with alpha (charcoal::OutputLayer, shaders/ink_layer.glsl) to lay over a
// plate or another paper.
#pragma once

#include "charcoal/params.h"

#include "tools/charcoal/cli_fwd.h"

#include <string>

namespace charcoal::tools {

// Adds --paper to `app` in `group`, storing its value in `paper` (default "drawn").
void addPaperOption(CLI::App& app, std::string& paper, const std::string& group);

// Sets params.layer from --paper: each file type's over, since EXR compositors blend linear values
// (premultiplied ink) and PNG editors display-referred ones (straight ink). Throws UsageError for an
// unknown value, or for --paper none with a debug view (that draws a stage, not the ink).
void applyPaperOption(const std::string& paper, bool exrOutput, Params& params);

} // namespace charcoal::tools
