// Preloaded in the sanitizer job only (scripts/sanitize.sh, LD_PRELOAD): dlclose() that keeps every module
// mapped. LeakSanitizer reports at exit, after the Vulkan loader has unloaded the driver and the
// validation layer; their allocations then show as "<unknown module>" (112 bytes from lavapipe on every
// GPU test), which no suppression can name. With the modules kept, each report names its module and
// tests/lsan.supp suppresses by module.
#include <dlfcn.h>

extern "C" int dlclose(void*) {
    return 0;
}
