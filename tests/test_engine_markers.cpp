// What a GPU debugger or profiler sees of the pass: with ContextCreateInfo::debugLabels, record() wraps
// its commands in a "charcoal" debug-utils label (seen by intercepting the calls, and in the command
// buffer labels the validation layer attaches to a message raised inside the pass); with a timestamp
// query pool in FrameInfo, two timestamps around its commands.
#include "engine_frame.h"
#include "error_message.h"
#include "gpu_test.h"

#include "core/vk_check.h"

#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace charcoal::testing {
namespace {

constexpr VkExtent2D kExtent{32, 24};

// A G-buffer image and an output, and the frame that draws one into the other.
struct Images {
    offline::HeadlessDevice& device;
    EngineImage gbuffer = createEngineImage(device, VK_FORMAT_R16G16B16A16_SFLOAT, kExtent, kInputUsage);
    EngineImage output = createEngineImage(device, VK_FORMAT_R8G8B8A8_UNORM, kExtent, kOutputUsage);
    ~Images() { destroyEngineImage(device, gbuffer), destroyEngineImage(device, output); }

    FrameInfo frame(VkCommandBuffer cmd) const {
        return singleImageFrame(cmd, gbuffer, imageStates::discard, output, kExtent);
    }
};

// The label calls the pass makes, seen on their way to the validation layer and the driver.
struct LabelCalls {
    std::vector<std::string> begun;
    int ended = 0;
    VkCommandBuffer lastCommandBuffer = VK_NULL_HANDLE;
};
LabelCalls* calls = nullptr;                             // set by the test while it records
PFN_vkGetDeviceProcAddr realGetDeviceProcAddr = nullptr; // likewise
PFN_vkCmdBeginDebugUtilsLabelEXT realBegin = nullptr;
PFN_vkCmdEndDebugUtilsLabelEXT realEnd = nullptr;

void VKAPI_CALL beginLabel(VkCommandBuffer cmd, const VkDebugUtilsLabelEXT* label) {
    calls->begun.push_back(label->pLabelName);
    calls->lastCommandBuffer = cmd;
    realBegin(cmd, label);
}
void VKAPI_CALL endLabel(VkCommandBuffer cmd) {
    ++calls->ended;
    realEnd(cmd);
}

PFN_vkVoidFunction VKAPI_CALL interceptLabels(VkDevice device, const char* name) {
    if (std::string_view(name) == "vkCmdBeginDebugUtilsLabelEXT") {
        realBegin = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(realGetDeviceProcAddr(device, name));
        return realBegin ? reinterpret_cast<PFN_vkVoidFunction>(beginLabel) : nullptr;
    }
    if (std::string_view(name) == "vkCmdEndDebugUtilsLabelEXT") {
        realEnd = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(realGetDeviceProcAddr(device, name));
        return realEnd ? reinterpret_cast<PFN_vkVoidFunction>(endLabel) : nullptr;
    }
    return realGetDeviceProcAddr(device, name);
}

PFN_vkVoidFunction VKAPI_CALL withoutLabels(VkDevice device, const char* name) {
    if (std::string_view(name).find("DebugUtilsLabel") != std::string_view::npos) return nullptr;
    return realGetDeviceProcAddr(device, name);
}

class EngineMarkers : public GpuTest {};

TEST_F(EngineMarkers, LabelsWrapThePassOnlyWhenAskedFor) {
    Images images{device()};
    realGetDeviceProcAddr = device().device.vki.vkGetDeviceProcAddr;
    for (bool labels : {true, false}) {
        SCOPED_TRACE(labels ? "debugLabels" : "no debugLabels");
        LabelCalls seen;
        calls = &seen;
        ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
        info.getDeviceProcAddr = interceptLabels;
        info.debugLabels = labels;
        VkCommandBuffer recordedInto = VK_NULL_HANDLE;
        {
            Context context(info);
            offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
                recordedInto = cmd;
                context.record(images.frame(cmd));
            });
        }
        if (labels) {
            // Balanced (the validation layer would report an unmatched end), and in the caller's buffer.
            EXPECT_EQ(seen.begun, std::vector<std::string>{"charcoal"});
            EXPECT_EQ(seen.ended, 1);
            EXPECT_EQ(seen.lastCommandBuffer, recordedInto);
        } else {
            EXPECT_TRUE(seen.begun.empty());
            EXPECT_EQ(seen.ended, 0);
        }
        calls = nullptr;
    }
}

TEST_F(EngineMarkers, LabelsWithoutTheExtensionAreRefusedByName) {
    realGetDeviceProcAddr = device().device.vki.vkGetDeviceProcAddr;
    ContextCreateInfo info = contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM);
    info.getDeviceProcAddr = withoutLabels;
    info.debugLabels = true;
    std::string message = errorOf([&] { Context context(info); });
    EXPECT_NE(message.find("ContextCreateInfo::debugLabels is set but vkCmdBeginDebugUtilsLabelEXT is not "
                           "provided: enable VK_EXT_debug_utils"),
              std::string::npos)
        << message;
}

// The labels of the command buffer a validation message was raised in, as a messenger receives them.
struct MessageLabels {
    std::vector<std::string> messages;
    std::vector<std::vector<std::string>> labels;
};

VKAPI_ATTR VkBool32 VKAPI_CALL keepLabels(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                          VkDebugUtilsMessageTypeFlagsEXT,
                                          const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    if (!(severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)) return VK_FALSE;
    auto* out = static_cast<MessageLabels*>(user);
    out->messages.push_back(data->pMessage ? data->pMessage : "");
    std::vector<std::string> names;
    for (uint32_t i = 0; i < data->cmdBufLabelCount; ++i)
        names.push_back(data->pCmdBufLabels[i].pLabelName ? data->pCmdBufLabels[i].pLabelName : "");
    out->labels.push_back(names);
    return VK_FALSE;
}

// A mistake inside the pass, on a device of its own (the fixture's must stay silent): an output created
// as B8G8R8A8 but declared R8G8B8A8 (the Context's format), so the pass's draw renders into a view its
// pipeline was not built for. The validation layer reports that at vkCmdDraw, naming the command buffer,
// while the pass's label is open; its messenger callback then lists the command buffer's open labels. (A
// barrier error would not do: those name only the image, and carry no command buffer labels.) The command
// buffer is recorded, never submitted.
TEST_F(EngineMarkers, AValidationMessageFromInsideThePassCarriesItsLabel) {
    offline::HeadlessDeviceOptions options;
    options.validation = true;
    options.echoValidation = false; // the error is the point of this test
    offline::HeadlessDevice own = offline::createHeadlessDevice(options);
    const core::Device& d = own.device;
    MessageLabels seen;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messengerInfo.pfnUserCallback = keepLabels;
    messengerInfo.pUserData = &seen;
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    ASSERT_TRUE(d.vki.vkCreateDebugUtilsMessengerEXT);
    CHARCOAL_VK_CHECK(
        d.vki.vkCreateDebugUtilsMessengerEXT(own.instance, &messengerInfo, nullptr, &messenger));
    {
        Images images{own};
        EngineImage bgra = createEngineImage(own, VK_FORMAT_B8G8R8A8_UNORM, kExtent, kOutputUsage);
        ContextCreateInfo info = contextInfoFor(own, kExtent, VK_FORMAT_R8G8B8A8_UNORM);
        info.debugLabels = true;
        Context context(info);
        VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        poolInfo.queueFamilyIndex = d.queueFamily;
        VkCommandPool pool = VK_NULL_HANDLE;
        CHARCOAL_VK_CHECK(d.vk.vkCreateCommandPool(d.device, &poolInfo, nullptr, &pool));
        VkCommandBufferAllocateInfo allocInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        allocInfo.commandPool = pool;
        allocInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        allocInfo.commandBufferCount = 1;
        VkCommandBuffer cmd = VK_NULL_HANDLE;
        CHARCOAL_VK_CHECK(d.vk.vkAllocateCommandBuffers(d.device, &allocInfo, &cmd));
        VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        CHARCOAL_VK_CHECK(d.vk.vkBeginCommandBuffer(cmd, &begin));
        FrameInfo frame = images.frame(cmd);
        frame.output.image = bgra.image.image; // the lie: output.format still says R8G8B8A8_UNORM
        frame.output.view = bgra.image.view;
        context.record(frame);
        CHARCOAL_VK_CHECK(d.vk.vkEndCommandBuffer(cmd));
        d.vk.vkDestroyCommandPool(d.device, pool, nullptr);
        destroyEngineImage(own, bgra);
    }
    d.vki.vkDestroyDebugUtilsMessengerEXT(own.instance, messenger, nullptr);
    offline::destroyHeadlessDevice(own);
    ASSERT_FALSE(seen.messages.empty()) << "the validation layer reported nothing: the test proves nothing";
    bool labelled = false;
    for (size_t i = 0; i < seen.messages.size(); ++i)
        labelled = labelled || (!seen.labels[i].empty() && seen.labels[i].back() == "charcoal");
    EXPECT_TRUE(labelled) << "no message carried the label \"charcoal\"; first message: " << seen.messages[0];
}

TEST_F(EngineMarkers, TimestampsBracketThePass) {
    const core::Device& d = device().device;
    Images images{device()};
    VkQueryPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    poolInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    poolInfo.queryCount = 4;
    VkQueryPool pool = VK_NULL_HANDLE;
    CHARCOAL_VK_CHECK(d.vk.vkCreateQueryPool(d.device, &poolInfo, nullptr, &pool));
    {
        Context context(contextInfoFor(device(), kExtent, VK_FORMAT_R8G8B8A8_UNORM));
        offline::submitAndWait(device(), [&](VkCommandBuffer cmd) {
            FrameInfo frame = images.frame(cmd);
            frame.timestampQueryPool = pool;
            frame.firstTimestampQuery = 2; // not 0, to see the index is honoured
            context.record(frame);
        });
    }
    uint64_t ticks[2] = {};
    CHARCOAL_VK_CHECK(d.vk.vkGetQueryPoolResults(d.device, pool, 2, 2, sizeof(ticks), ticks, sizeof(uint64_t),
                                                 VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    EXPECT_GT(ticks[1], ticks[0]) << "the end of the pass must come after its start";
    double ms = double(ticks[1] - ticks[0]) * d.limits.timestampPeriod * 1e-6;
    EXPECT_LT(ms, 10000.0) << "a 32x24 pass cannot take " << ms << " ms";
    d.vk.vkDestroyQueryPool(d.device, pool, nullptr);
}

} // namespace
} // namespace charcoal::testing
