// charcoal devices: the Vulkan devices on this machine and which one charcoal would use.
#include "tools/charcoal/cli_common.h"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <string>

namespace charcoal::tools {

namespace {

int runDevices() {
    std::vector<offline::PhysicalDeviceInfo> devices = offline::listPhysicalDevices();
    if (devices.empty()) throw offline::NoVulkanDevice("the Vulkan loader found no devices");
    // The device a command without --device would open: CHARCOAL_DEVICE's when set (as
    // offline::createHeadlessDevice reads it), else the preferred one.
    // As an index or -1 (none), not an optional: GCC 12 warns falsely of an uninitialized optional here.
    const std::optional<uint32_t> preferred = offline::preferredDevice(devices);
    long long chosen = preferred ? (long long)*preferred : -1;
    std::string environmentProblem;
    if (const char* value = std::getenv("CHARCOAL_DEVICE"); value && *value) {
        const std::string text = value;
        chosen = -1;
        if (text.find_first_not_of("0123456789") != std::string::npos || text.size() > 4)
            environmentProblem = "CHARCOAL_DEVICE='" + text + "' is not a device index";
        else if (std::stoul(text) >= devices.size())
            environmentProblem = "CHARCOAL_DEVICE=" + text + " names no device: the indices are 0.." +
                                 std::to_string(devices.size() - 1);
        else
            chosen = (long long)std::stoul(text);
        if (!environmentProblem.empty())
            environmentProblem += "; every command without --device would fail on it";
    }
    std::printf("%-5s %-8s %-32s %-15s %-8s %s\n", "INDEX", "DEFAULT", "NAME", "TYPE", "VULKAN", "DRIVER");
    for (const offline::PhysicalDeviceInfo& d : devices) {
        std::string version = std::to_string(VK_API_VERSION_MAJOR(d.apiVersion)) + "." +
                              std::to_string(VK_API_VERSION_MINOR(d.apiVersion)) + "." +
                              std::to_string(VK_API_VERSION_PATCH(d.apiVersion));
        std::string note = d.unsuitableBecause.empty() ? "" : "  (unusable: it " + d.unsuitableBecause + ")";
        std::printf("%-5u %-8s %-32s %-15s %-8s %s %s%s\n", d.index, chosen == (long long)d.index ? "*" : "",
                    d.name.c_str(), offline::deviceTypeName(d.type), version.c_str(), d.driverName.c_str(),
                    d.driverInfo.c_str(), note.c_str());
    }
    if (!environmentProblem.empty()) throw Error(environmentProblem);
    return kExitOk;
}

} // namespace

Command addDevicesCommand(CLI::App& root) {
    CLI::App* app =
        root.add_subcommand("devices", "list the Vulkan devices and the one charcoal uses by default");
    app->description(
        "Lists every Vulkan physical device in enumeration order. INDEX is what --device and\n"
        "CHARCOAL_DEVICE take; '*' marks the default: $CHARCOAL_DEVICE when set, else the first discrete\n"
        "device, then integrated, virtual, CPU.");
    app->footer("Exit status:\n"
                "  0   the devices were listed (some may be marked unusable)\n"
                "  1   the devices were listed, but $CHARCOAL_DEVICE is not the index of one of them\n"
                "  2   no Vulkan driver, or the loader found no device (install mesa-vulkan-drivers)\n"
                "  64  usage error: unknown flag or argument\n");
    return {app, [] { return runDevices(); }};
}

} // namespace charcoal::tools
