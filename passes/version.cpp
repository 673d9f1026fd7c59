// The linked library's version (charcoal/version.h): compiled into the library, so a program can tell
// which build it runs against whatever headers it was compiled with.
#include "charcoal/version.h"

namespace charcoal {

Version version() {
    return {CHARCOAL_VERSION_MAJOR, CHARCOAL_VERSION_MINOR, CHARCOAL_VERSION_PATCH};
}

const char* versionString() {
    return CHARCOAL_VERSION_STRING;
}

} // namespace charcoal
