#include "offline/device/validation_log.h"

#include <iostream>

namespace charcoal::offline {

void ValidationLog::add(std::string message) {
    std::lock_guard lock(mutex_);
    messages_.push_back(std::move(message));
}

std::vector<std::string> ValidationLog::messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
}

size_t ValidationLog::count() const {
    std::lock_guard lock(mutex_);
    return messages_.size();
}

void ValidationLog::clear() {
    std::lock_guard lock(mutex_);
    messages_.clear();
}

VKAPI_ATTR VkBool32 VKAPI_CALL logValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                    VkDebugUtilsMessageTypeFlagsEXT,
                                                    const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                    void* user) {
    auto* sink = static_cast<std::pair<ValidationLog*, bool>*>(user);
    std::string message =
        std::string(severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT ? "error" : "warning") + ": " +
        (data->pMessageIdName ? data->pMessageIdName : "") + " " + (data->pMessage ? data->pMessage : "");
    if (sink->second) std::cerr << "vulkan validation " << message << "\n";
    sink->first->add(std::move(message));
    return VK_FALSE; // never abort the call: the log is the verdict
}

} // namespace charcoal::offline
