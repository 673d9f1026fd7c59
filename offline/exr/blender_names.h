// offline/exr/blender_names.h — how Blender names the channels of the multilayer EXR files it renders:
// <ViewLayer>.<Pass>.<Channel>, with Blender 4's long pass names next to the older short ones. Sources and
// the conventions behind them: docs/gbuffer.md, "EXR files".
#pragma once

#include "offline/exr/roles.h"

#include <string>
#include <vector>

namespace charcoal::exr {

struct BlenderPass {
    const char* pass; // as Blender writes it: "Normal", "DiffCol", "Diffuse Color"
    Role role;
    std::vector<std::string> channels; // the pass's chan_id letters the role uses
};

// The passes charcoal reads, both spellings where Blender 4 renamed them.
const std::vector<BlenderPass>& blenderPasses();
bool isBlenderPass(const std::string& pass);

// "ViewLayer.001.Diffuse Color.R" -> layer "ViewLayer.001", pass "Diffuse Color", channel "R": layer names
// may hold dots, pass names do not, so the last two fields are the pass and the channel. False when the
// name has fewer than three fields.
bool splitBlenderName(const std::string& name, std::string& layer, std::string& pass, std::string& channel);

} // namespace charcoal::exr
