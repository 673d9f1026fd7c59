// libFuzzer target: a PNG or EXR file through `charcoal diff`'s reader (offline/imagediff loadImage), with
// the default channel choice and with an explicit --channels list taken from the file.
#include "input_file.h"

#include "charcoal/error.h"
#include "offline/imagediff/image.h"

#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace charcoal;
    fuzz::InputFile input(data, size);
    try {
        const imagediff::Image image = imagediff::loadImage(input.path());
        // Reading again with the last channel alone exercises the selection path.
        if (!image.channels.empty()) imagediff::loadImage(input.path(), {image.channels.back()});
    } catch (const Error&) {
    }
    return 0;
}
