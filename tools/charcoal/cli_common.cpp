#include "tools/charcoal/cli_common.h"

#include "offline/io/atomic_file.h"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <iostream>
#include <new>
#include <sstream>

namespace charcoal::tools {

std::string exitStatusHelp() {
    return "Exit status:\n"
           "  0   success\n"
           "  1   bad input: a model, EXR, preset or camera track file that cannot be used, an unwritable\n"
           "      output, a size the device cannot hold, or a Vulkan error; no output was written\n"
           "  2   no Vulkan driver or no device that can run charcoal (install mesa-vulkan-drivers)\n"
           "  64  malformed argument: unknown flag, missing, unparsable or out-of-range value\n";
}

std::optional<float> parseFloat(const std::string& text) {
    size_t used = 0;
    float value = 0;
    try {
        value = std::stof(text, &used);
    } catch (const std::exception&) {
        return std::nullopt;
    }
    if (used == 0 || used != text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

CLI::Validator finiteIn(const std::string& flag, double low, double high, bool exclusive,
                        const std::string& expected) {
    return CLI::Validator(
        [=](std::string& text) -> std::string {
            std::optional<float> value = parseFloat(text);
            if (!value) return flag + " " + text + ": not a finite number; " + expected;
            const bool inside = exclusive ? *value > low && *value < high : *value >= low && *value <= high;
            return inside ? std::string() : flag + " " + text + ": " + expected;
        },
        "NUMBER");
}

std::vector<float> parseNumbers(const std::string& flag, const std::string& text, int expected) {
    std::vector<float> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        std::optional<float> value = parseFloat(item);
        if (!value) throw UsageError("--" + flag + " '" + text + "': '" + item + "' is not a number");
        values.push_back(*value);
    }
    if (int(values.size()) != expected)
        throw UsageError("--" + flag + " '" + text + "': expected " +
                         (expected == 1   ? std::string("one number")
                          : expected == 3 ? std::string("3 numbers X,Y,Z")
                                          : std::to_string(expected) + " comma-separated numbers") +
                         ", got " + std::to_string(values.size()));
    return values;
}

void addDeviceOptions(CLI::App& app, DeviceOptions& options) {
    app.add_option("--device", options.index,
                   "Vulkan device index from 'charcoal devices' (default: $CHARCOAL_DEVICE, else the first "
                   "discrete GPU, then integrated, virtual, CPU)")
        ->option_text("INDEX");
    app.add_flag(
        "--validate", options.validate,
        "run under the Khronos validation layers with synchronization validation; any message makes the "
        "command fail");
}

offline::HeadlessDevice openDevice(const DeviceOptions& options) {
    offline::HeadlessDeviceOptions deviceOptions;
    deviceOptions.validation = options.validate;
    deviceOptions.deviceIndex = options.index;
    deviceOptions.persistentPipelineCache = true; // a second run skips compilation (CHARCOAL_PIPELINE_CACHE)
    return offline::createHeadlessDevice(deviceOptions);
}

void checkValidation(const offline::HeadlessDevice& device, size_t before) {
    if (device.validationLog && device.validationLog->count() > before)
        throw Error("the Vulkan validation layers reported " +
                    std::to_string(device.validationLog->count() - before) + " message(s) (printed above)");
}

namespace {

// render::OfflineRenderer reads the output and both RGBA16F G-buffer images back through one buffer of 16
// bytes per pixel (offline/render/offline_renderer.cpp), its largest allocation.
constexpr uint64_t kReadbackBytesPerPixel = 16;

struct AllocationLimit {
    uint64_t bytes;
    const char* name; // the limit that binds
};

AllocationLimit largestAllocation(const core::Device& d) {
    VkPhysicalDeviceMaintenance4Properties maintenance4{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_4_PROPERTIES};
    VkPhysicalDeviceMaintenance3Properties maintenance3{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    maintenance3.pNext = &maintenance4;
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &maintenance3;
    d.vki.vkGetPhysicalDeviceProperties2(d.physicalDevice, &properties);
    if (maintenance4.maxBufferSize < maintenance3.maxMemoryAllocationSize)
        return {maintenance4.maxBufferSize, "maxBufferSize"};
    return {maintenance3.maxMemoryAllocationSize, "maxMemoryAllocationSize"};
}

} // namespace

void checkExtentFits(const offline::HeadlessDevice& device, VkExtent2D extent, const std::string& sizeText) {
    const uint32_t side = device.device.limits.maxImageDimension2D;
    if (extent.width > side || extent.height > side)
        throw Error("--size " + sizeText + " exceeds " + device.info.name + "'s limit of " +
                    std::to_string(side) + " pixels per side (maxImageDimension2D)");
    const AllocationLimit allocation = largestAllocation(device.device);
    const uint64_t limit = allocation.bytes;
    const uint64_t bytes = uint64_t(extent.width) * extent.height * kReadbackBytesPerPixel;
    if (bytes > limit) {
        const uint64_t pixels = limit / kReadbackBytesPerPixel;
        const uint64_t height = std::min<uint64_t>(pixels / extent.width, side);
        throw Error("--size " + sizeText + " needs a " + std::to_string(bytes >> 20) +
                    " MiB readback buffer (" + std::to_string(kReadbackBytesPerPixel) +
                    " bytes per pixel), but " + device.info.name + " allocates at most " +
                    std::to_string(limit >> 20) + " MiB at once (" + allocation.name + "): at most " +
                    std::to_string(pixels) + " pixels, e.g. " + std::to_string(extent.width) + "x" +
                    std::to_string(height));
    }
}

VkExtent2D parseSize(const std::string& flag, const std::string& text) {
    size_t x = text.find('x');
    auto bad = [&](const std::string& why) { return UsageError("--" + flag + " '" + text + "': " + why); };
    if (x == std::string::npos) throw bad("expected WIDTHxHEIGHT, e.g. 1920x1080");
    auto side = [&](const std::string& part) -> uint32_t {
        if (part.empty() || part.find_first_not_of("0123456789") != std::string::npos)
            throw bad("expected WIDTHxHEIGHT with whole numbers, e.g. 1920x1080");
        if (part.size() > 9) throw bad("at most " + std::to_string(kMaxSide) + " pixels per side");
        unsigned long value = std::stoul(part);
        if (value == 0) throw bad("both sides must be at least 1 pixel");
        if (value > kMaxSide) throw bad("at most " + std::to_string(kMaxSide) + " pixels per side");
        return uint32_t(value);
    };
    return {side(text.substr(0, x)), side(text.substr(x + 1))};
}

std::string shortestDecimal(float value) {
    char text[32];
    auto [end, error] = std::to_chars(text, text + sizeof text, value);
    return error == std::errc() ? std::string(text, end) : std::string("nan");
}

std::filesystem::path prepareOutputDirectory(const std::filesystem::path& output) {
    std::filesystem::path directory = output.parent_path();
    std::filesystem::path outermost;
    std::error_code error;
    for (std::filesystem::path d = directory; !d.empty() && !std::filesystem::exists(d, error);
         d = d.parent_path()) {
        outermost = d;
        if (d == d.parent_path()) break;
    }
    if (!outermost.empty() && !std::filesystem::create_directories(directory, error) && error)
        throw Error("cannot create the output directory '" + directory.string() + "': " + error.message());
    io::checkOutputWritable(output);
    return outermost;
}

std::string createdNote(const std::filesystem::path& created) {
    return created.empty() ? std::string() : " (created " + created.string() + "/)";
}

std::string frameFailureMessage(std::exception_ptr error, const std::string& file) {
    std::string what = "unknown error";
    try {
        std::rethrow_exception(error);
    } catch (const std::bad_alloc&) {
        what = "out of memory";
    } catch (const std::exception& e) {
        what = e.what();
    } catch (...) {
    }
    if (what.find(file) == std::string::npos) what = "'" + file + "': " + what;
    return what;
}

int runGuarded(const std::string& program, const std::function<int()>& body) {
    try {
        return body();
    } catch (const offline::NoVulkanDevice& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return kExitNoDevice;
    } catch (const UsageError& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return kExitUsage;
    } catch (const std::bad_alloc&) {
        std::cerr << program << ": error: out of memory\n";
        return kExitFailure;
    } catch (const std::exception& e) {
        std::cerr << program << ": error: " << e.what() << "\n";
        return kExitFailure;
    }
}

} // namespace charcoal::tools
