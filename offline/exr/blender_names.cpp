#include "offline/exr/blender_names.h"

namespace charcoal::exr {

const std::vector<BlenderPass>& blenderPasses() {
    // chan_id per pass: Combined "RGBA", Depth "Z", Normal "XYZ", UV "UVA", Position "XYZ" (world space,
    // Cycles 3.0 and later), DiffCol / Diffuse Color "RGB", IndexOB / IndexMA "X", Cryptomatte's
    // CryptoObject00 "rgba" (rank 0's ID hash and coverage, then rank 1's).
    static const std::vector<BlenderPass> passes = {
        {"Normal", Role::Normal, {"X", "Y", "Z"}},
        {"UV", Role::Uv, {"U", "V"}},
        {"Combined", Role::Beauty, {"R", "G", "B"}},
        {"Combined", Role::Coverage, {"A"}},
        {"Depth", Role::Depth, {"Z"}},
        {"Position", Role::Position, {"X", "Y", "Z"}},
        {"DiffCol", Role::Albedo, {"R", "G", "B"}},
        {"Diffuse Color", Role::Albedo, {"R", "G", "B"}},
        // Object IDs, the first found: Cryptomatte's object ID of rank 0 (Cycles and EEVEE: one per object
        // always, and named in its manifest), Cycles' object index (all 0 until the scene sets Pass Index),
        // Cryptomatte's material ID, the material index.
        {"CryptoObject00", Role::ObjectId, {"r"}},
        {"IndexOB", Role::ObjectId, {"X"}},
        {"CryptoMaterial00", Role::ObjectId, {"r"}},
        {"IndexMA", Role::ObjectId, {"X"}},
    };
    return passes;
}

bool isBlenderPass(const std::string& pass) {
    for (const BlenderPass& p : blenderPasses())
        if (pass == p.pass) return true;
    return false;
}

bool splitBlenderName(const std::string& name, std::string& layer, std::string& pass, std::string& channel) {
    size_t last = name.rfind('.');
    if (last == std::string::npos || last == 0) return false;
    size_t middle = name.rfind('.', last - 1);
    if (middle == std::string::npos || middle == 0) return false;
    layer = name.substr(0, middle);
    pass = name.substr(middle + 1, last - middle - 1);
    channel = name.substr(last + 1);
    return true;
}

} // namespace charcoal::exr
