// The Error a failed Vulkan call throws (core/vk_check.h): a charcoal::Error that keeps the VkResult, so the
// C interface (capi/charcoal_c.cpp) can report a Vulkan failure apart from a refused description.
#pragma once

#include "charcoal/error.h"

#include <vulkan/vulkan.h>

#include <string>
#include <utility>

namespace charcoal::core {

class VulkanError : public Error {
public:
    VulkanError(std::string message, VkResult result) : Error(std::move(message)), result_(result) {}
    VkResult result() const { return result_; }

private:
    VkResult result_;
};

} // namespace charcoal::core
