// Pieces every `charcoal` command shares: the exit codes, option parsers, the Params flags generated from
// charcoal::paramFields(), and opening the headless device.
#pragma once

#include "charcoal/params.h"
#include "offline/device/headless_device.h"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace charcoal::tools {

// Exit codes of every command, documented in `charcoal --help`.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure = 1,  // bad input, unreadable model, unwritable output, a Vulkan error
    kExitNoDevice = 2, // no Vulkan driver or no device that can run charcoal
    kExitUsage = 64,   // unknown flag, missing argument (EX_USAGE)
};

// A subcommand: its CLI11 app and what runs when it was chosen. `run` returns an ExitCode.
struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
    // Exit codes main() uses when this command's flags fail to parse (CLI11's errors) or one of our own
    // flag parsers throws. `charcoal diff` overrides them: its 1 and 2 mean WARNING and FAILURE.
    int usageExitCode = kExitUsage;
    int badValueExitCode = kExitFailure;
};

Command addRenderCommand(CLI::App& root);
Command addTexturesCommand(CLI::App& root);
Command addDevicesCommand(CLI::App& root);
Command addCompositeCommand(CLI::App& root);
Command addGBufferCommand(CLI::App& root);
Command addDiffCommand(CLI::App& root);
Command addAnimateCommand(CLI::App& root);

struct DeviceOptions {
    std::optional<uint32_t> index;
    bool validate = false;
};

// --device INDEX and --validate.
void addDeviceOptions(CLI::App& app, DeviceOptions& options);
offline::HeadlessDevice openDevice(const DeviceOptions& options);
// After a --validate run: throws when the validation layers reported anything.
void checkValidation(const offline::HeadlessDevice& device);

// One flag per Params field (--ambient, --light X,Y,Z, ...) plus --seed, defaults shown from Params{}.
void addParamOptions(CLI::App& app, Params& params);

// "1024x768" -> extent; throws charcoal::Error naming the flag and value when malformed or out of
// [1, kMaxSide] on either side.
inline constexpr uint32_t kMaxSide = 16384;
VkExtent2D parseSize(const std::string& flag, const std::string& text);

// "X,Y,Z" (or one number, or any count) -> exactly `expected` finite floats, strictly: no trailing junk.
// Throws charcoal::Error naming --flag, the value, and what was expected.
std::vector<float> parseNumbers(const std::string& flag, const std::string& text, int expected);

// Runs a command body: maps charcoal::Error and NoVulkanDevice to one "charcoal CMD: error: ..." line on
// stderr and the matching exit code.
int runGuarded(const std::string& command, const std::function<int()>& body);

} // namespace charcoal::tools
