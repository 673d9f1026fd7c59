// An "engine" that links charcoal::charcoal and nothing else: tests/library_boundary.cmake inspects this
// executable and the library archive for what a drop-in pass must not bring along (a Vulkan loader, dlopen,
// environment reads). It only has to link: every entry point of the public API is referenced, so the whole
// library is pulled in; main() is never run by the test.
#include "charcoal/charcoal.h"
#include "charcoal/version.h"

#include <cstdio>

int main(int argc, char**) {
    if (argc > 1) { // never true under the test; keeps the calls from being optimized away
        charcoal::ContextCreateInfo info;
        charcoal::Context context(info);
        context.record(charcoal::FrameInfo{});
        std::printf("%s %zu\n", charcoal::versionString(),
                    charcoal::Context::supportedOutputFormats().size());
        std::printf("%s\n", charcoal::validateParams(charcoal::Params{}).c_str());
        (void)charcoal::Context::requirements();
    }
    return 0;
}
