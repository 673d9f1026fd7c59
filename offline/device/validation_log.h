// The validation layers' messages, collected while a device lives: tests and --validate assert that none
// arrived. The debug-utils callback that feeds a ValidationLog is here too, so every device the tools create
// (headless_device.h, window_device.h) reports the same way.
#pragma once

#include <vulkan/vulkan.h>

#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace charcoal::offline {

// Messages of the validation layers, collected while the device lives. Tests assert this stays empty.
class ValidationLog {
public:
    void add(std::string message);
    std::vector<std::string> messages() const;
    size_t count() const;
    void clear();

private:
    mutable std::mutex mutex_;
    std::vector<std::string> messages_;
};

// A VkDebugUtilsMessengerCallbackEXT whose user data is a std::pair<ValidationLog*, bool>: the log, and
// whether to echo each message to stderr as well. Never aborts the call.
VKAPI_ATTR VkBool32 VKAPI_CALL logValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT type,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                    void* user);

} // namespace charcoal::offline
