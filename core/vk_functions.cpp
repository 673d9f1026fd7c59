#include "core/vk_functions.h"

#include "charcoal/error.h"

namespace charcoal::core {

namespace {

template <typename Pfn, typename Getter, typename Handle>
void loadRequired(Pfn& slot, Getter get, Handle handle, const char* name) {
    slot = reinterpret_cast<Pfn>(get(handle, name));
    if (!slot)
        throw Error(std::string("the Vulkan loader does not provide ") + name +
                    ": charcoal needs a Vulkan 1.3 device and a VkInstance created with "
                    "VkApplicationInfo::apiVersion of VK_API_VERSION_1_3 or later (core 1.3 entry points are "
                    "not exposed to an instance created for an older version)");
}

} // namespace

InstanceFunctions loadInstanceFunctions(PFN_vkGetInstanceProcAddr getInstanceProcAddr, VkInstance instance) {
    if (!getInstanceProcAddr) throw Error("vkGetInstanceProcAddr is null");
    InstanceFunctions fn;
#define CHARCOAL_LOAD(name) loadRequired(fn.name, getInstanceProcAddr, instance, #name);
    CHARCOAL_INSTANCE_FUNCTIONS(CHARCOAL_LOAD)
#undef CHARCOAL_LOAD
#define CHARCOAL_LOAD_OPTIONAL(name)                                                                         \
    fn.name = reinterpret_cast<PFN_##name>(getInstanceProcAddr(instance, #name));
    CHARCOAL_OPTIONAL_INSTANCE_FUNCTIONS(CHARCOAL_LOAD_OPTIONAL)
#undef CHARCOAL_LOAD_OPTIONAL
    return fn;
}

DeviceFunctions loadDeviceFunctions(PFN_vkGetDeviceProcAddr getDeviceProcAddr, VkDevice device) {
    if (!getDeviceProcAddr) throw Error("vkGetDeviceProcAddr is null");
    DeviceFunctions fn;
#define CHARCOAL_LOAD(name) loadRequired(fn.name, getDeviceProcAddr, device, #name);
    CHARCOAL_DEVICE_FUNCTIONS(CHARCOAL_LOAD)
#undef CHARCOAL_LOAD
#define CHARCOAL_LOAD_OPTIONAL(name) fn.name = reinterpret_cast<PFN_##name>(getDeviceProcAddr(device, #name));
    CHARCOAL_OWNER_DEVICE_FUNCTIONS(CHARCOAL_LOAD_OPTIONAL)
    CHARCOAL_OPTIONAL_DEVICE_FUNCTIONS(CHARCOAL_LOAD_OPTIONAL)
#undef CHARCOAL_LOAD_OPTIONAL
    return fn;
}

void requireOwnerDeviceFunctions(const DeviceFunctions& fn) {
#define CHARCOAL_REQUIRE(name)                                                                               \
    if (!fn.name) throw Error("the Vulkan loader does not provide " #name " for this device");
    CHARCOAL_OWNER_DEVICE_FUNCTIONS(CHARCOAL_REQUIRE)
#undef CHARCOAL_REQUIRE
}

} // namespace charcoal::core
