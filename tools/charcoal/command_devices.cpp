// charcoal devices: the Vulkan devices on this machine and which one charcoal would use.
#include "tools/charcoal/cli_common.h"

#include <cstdio>
#include <memory>

namespace charcoal::tools {

namespace {

int runDevices() {
    std::vector<offline::PhysicalDeviceInfo> devices = offline::listPhysicalDevices();
    if (devices.empty()) throw offline::NoVulkanDevice("the Vulkan loader found no devices");
    std::optional<uint32_t> chosen = offline::preferredDevice(devices);
    std::printf("%-5s %-8s %-32s %-15s %-8s %s\n", "INDEX", "DEFAULT", "NAME", "TYPE", "VULKAN", "DRIVER");
    for (const offline::PhysicalDeviceInfo& d : devices) {
        std::string version = std::to_string(VK_API_VERSION_MAJOR(d.apiVersion)) + "." +
                              std::to_string(VK_API_VERSION_MINOR(d.apiVersion)) + "." +
                              std::to_string(VK_API_VERSION_PATCH(d.apiVersion));
        std::string note = d.unsuitableBecause.empty() ? "" : "  (unusable: it " + d.unsuitableBecause + ")";
        std::printf("%-5u %-8s %-32s %-15s %-8s %s %s%s\n", d.index, chosen == d.index ? "*" : "",
                    d.name.c_str(), offline::deviceTypeName(d.type), version.c_str(), d.driverName.c_str(),
                    d.driverInfo.c_str(), note.c_str());
    }
    return kExitOk;
}

} // namespace

Command addDevicesCommand(CLI::App& root) {
    CLI::App* app =
        root.add_subcommand("devices", "list the Vulkan devices and the one charcoal uses by default");
    app->description(
        "Lists every Vulkan physical device in enumeration order. INDEX is what --device and\n"
        "CHARCOAL_DEVICE take; '*' marks the default (discrete, then integrated, virtual, CPU).");
    app->footer("Exit status:\n"
                "  0   the devices were listed (some may be marked unusable)\n"
                "  2   no Vulkan driver, or the loader found no device (install mesa-vulkan-drivers)\n"
                "  64  usage error: unknown flag or argument\n");
    return {app, [] { return runDevices(); }};
}

} // namespace charcoal::tools
