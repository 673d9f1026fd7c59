// libFuzzer target: an EXR file through the G-buffer decoder of `charcoal composite` (offline/io ExrFile,
// offline/exr mapChannels, requireRoles, decodeGBuffer). Every input must end in a G-buffer or a
// charcoal::Error; a crash, a hang, a leak or a sanitizer report is a finding.
#include "input_file.h"

#include "charcoal/error.h"
#include "offline/exr/gbuffer_from_exr.h"
#include "offline/io/exr_channels.h"

#include <ImfThreading.h>

#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal;
    fuzz::InputFile input(data, size);
    try {
        io::ExrFile file(input.path(), 0);
        // The tools accept 16384x16384 by design, and a one-pixel data window in a huge display window is a
        // valid file whose G-buffer really is that big. The harness stays within libFuzzer's 2 GB RSS limit
        // by skipping displays over a million pixels; their header checks above have run.
        if (int64_t(file.width()) * file.height() > (1 << 20)) return 0;
        const exr::ChannelMapping mapping = exr::mapChannels(file, exr::ProfileRequest{});
        exr::Interpretation how;
        const std::vector<exr::Role> roles = exr::requiredRoles(mapping, how);
        exr::requireRoles(file, mapping, roles, "roles the charcoal pass needs");
        exr::decodeGBuffer(file, mapping, how);
    } catch (const Error&) {
        // A refusal with a message: what every bad input must get.
    }
    return 0;
}
