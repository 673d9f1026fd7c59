#include "core/vk_check.h"

#include "core/vulkan_error.h"

#include <string>

namespace charcoal::core {

const char* resultName(VkResult result) {
    switch (result) {
#define CHARCOAL_RESULT(name)                                                                                \
    case name:                                                                                               \
        return #name;
        CHARCOAL_RESULT(VK_SUCCESS)
        CHARCOAL_RESULT(VK_NOT_READY)
        CHARCOAL_RESULT(VK_TIMEOUT)
        CHARCOAL_RESULT(VK_INCOMPLETE)
        CHARCOAL_RESULT(VK_ERROR_OUT_OF_HOST_MEMORY)
        CHARCOAL_RESULT(VK_ERROR_OUT_OF_DEVICE_MEMORY)
        CHARCOAL_RESULT(VK_ERROR_INITIALIZATION_FAILED)
        CHARCOAL_RESULT(VK_ERROR_DEVICE_LOST)
        CHARCOAL_RESULT(VK_ERROR_MEMORY_MAP_FAILED)
        CHARCOAL_RESULT(VK_ERROR_LAYER_NOT_PRESENT)
        CHARCOAL_RESULT(VK_ERROR_EXTENSION_NOT_PRESENT)
        CHARCOAL_RESULT(VK_ERROR_FEATURE_NOT_PRESENT)
        CHARCOAL_RESULT(VK_ERROR_INCOMPATIBLE_DRIVER)
        CHARCOAL_RESULT(VK_ERROR_TOO_MANY_OBJECTS)
        CHARCOAL_RESULT(VK_ERROR_FORMAT_NOT_SUPPORTED)
        CHARCOAL_RESULT(VK_ERROR_FRAGMENTED_POOL)
        CHARCOAL_RESULT(VK_ERROR_UNKNOWN)
        CHARCOAL_RESULT(VK_ERROR_OUT_OF_POOL_MEMORY)
        CHARCOAL_RESULT(VK_ERROR_INVALID_EXTERNAL_HANDLE)
        CHARCOAL_RESULT(VK_ERROR_FRAGMENTATION)
        CHARCOAL_RESULT(VK_ERROR_INVALID_OPAQUE_CAPTURE_ADDRESS)
        CHARCOAL_RESULT(VK_PIPELINE_COMPILE_REQUIRED)
        CHARCOAL_RESULT(VK_ERROR_SURFACE_LOST_KHR)
        CHARCOAL_RESULT(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
        CHARCOAL_RESULT(VK_SUBOPTIMAL_KHR)
        CHARCOAL_RESULT(VK_ERROR_OUT_OF_DATE_KHR)
        CHARCOAL_RESULT(VK_ERROR_VALIDATION_FAILED_EXT)
#undef CHARCOAL_RESULT
    default:
        return "VkResult(unknown)";
    }
}

void throwVkError(const char* call, VkResult result, const char* file, int line) {
    std::string message = std::string(call);
    // "vk.vkCreateImage(device, &info, ...)" reads as "vkCreateImage".
    if (auto paren = message.find('('); paren != std::string::npos) message.resize(paren);
    if (auto member = message.find_last_of(".>"); member != std::string::npos) message.erase(0, member + 1);
    throw VulkanError(message + " failed with " + resultName(result) + " (" + std::to_string(int(result)) +
                          ") at " + file + ":" + std::to_string(line),
                      result);
}

} // namespace charcoal::core
