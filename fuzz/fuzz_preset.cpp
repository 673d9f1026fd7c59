// libFuzzer target: the preset reader of `--preset FILE` (tools/charcoal/presets.h). Any text is parsed; a
// preset that is accepted must write back (presetJson) to a file that reads as the same Params: the writer
// and the reader agree on every key, value and range the fuzzer reaches. Run with fuzz/dictionaries/json.dict,
// whose tokens (brackets by the dozen, numbers past a double, the keys) reach the depth and size limits.
#include "charcoal/error.h"
#include "tools/charcoal/presets.h"

#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal;
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const tools::Preset preset = tools::parsePreset(text, "fuzz.json");
        const std::string written = tools::presetJson(preset.params, preset.description);
        const tools::Preset reread = tools::parsePreset(written, "written.json");
        if (tools::presetJson(reread.params, reread.description) != written) __builtin_trap();
    } catch (const Error&) {
    }
    return 0;
}
