// tools/charcoal/input_options.h — how a composite reads its input's channels: what `charcoal composite`'s
// --profile, --layer, --part, --channel, --normal-space, --camera, --intensity, --fov, --colorspace,
// --ocio-config, --ground-ids and --subject-ids say, and the Python module's composite keywords of the
// same names (python/), turned into the decoder's settings by one function, so both read a file alike.
#pragma once

#include "offline/exr/channel_profiles.h"
#include "offline/exr/gbuffer_from_exr.h"

#include <string>
#include <vector>

namespace charcoal::tools {

struct InputOptions {
    std::string profile = "auto", layer, part;
    std::vector<std::string> channels; // ROLE=CHANNELS overrides
    std::string normalSpace = "world";
    std::string camera; // 16 numbers, a worldToCamera row by row; empty: the file's
    std::string intensity = "auto";
    std::string colorspace, ocioConfig;
    float fov = exr::kBlenderDefaultFovDegrees;
    std::vector<std::string> groundIds, subjectIds;
};

// Throws UsageError naming the option for a malformed value: an unknown profile, role, normal space or
// intensity source, a singular camera, an object ID given as both ground and subject.
void applyInputOptions(const InputOptions& options, exr::ProfileRequest& profile, exr::Interpretation& how);

} // namespace charcoal::tools
