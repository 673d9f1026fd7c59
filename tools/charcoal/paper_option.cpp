#include "tools/charcoal/paper_option.h"

#include "tools/charcoal/cli_common.h"

#include <CLI/CLI.hpp>

namespace charcoal::tools {

void addPaperOption(CLI::App& app, std::string& paper, const std::string& group) {
    app.add_option(
           "--paper", paper,
           "drawn, or none: the ink alone with alpha (EXR premultiplied, PNG straight), to lay over a "
           "plate; over the bare paper it is the drawing [default drawn]")
        ->option_text("drawn|none")
        ->group(group);
}

void applyPaperOption(const std::string& paper, bool exrOutput, Params& params) {
    if (paper != "drawn" && paper != "none")
        throw UsageError("--paper '" + paper + "': expected drawn or none");
    if (paper == "drawn") return;
    if (params.debugView != DebugView::None)
        throw UsageError("--paper none writes the drawing's ink; --debug-view shows a stage of it instead");
    params.layer = exrOutput ? OutputLayer::InkLinear : OutputLayer::Ink;
}

} // namespace charcoal::tools
