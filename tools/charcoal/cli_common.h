// Pieces every `charcoal` command shares: the exit codes and the one error style, option parsers, and
// opening the headless device.
#pragma once

#include "charcoal/error.h"
#include "offline/device/headless_device.h"

#include "tools/charcoal/cli_fwd.h"

#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace charcoal::tools {

// Exit codes of every command but `charcoal diff`, documented in `charcoal --help` (exitStatusHelp).
// The line between 64 and 1: 64 when the command line alone is wrong (it could be refused without looking
// at a file or a device), 1 when what it names cannot be used.
enum ExitCode : int {
    kExitOk = 0,
    kExitFailure =
        1, // bad input: unreadable model or EXR, bad preset file, unwritable output, a Vulkan error
    kExitNoDevice = 2, // no Vulkan driver or no device that can run charcoal
    kExitUsage = 64, // malformed argument: unknown flag, missing or unparsable value, out of range (EX_USAGE)
};

// The "Exit status:" block of a command's --help, from the codes above.
std::string exitStatusHelp();

// A malformed argument (exit 64). Thrown by the parsers below; runGuarded maps it.
class UsageError : public Error {
public:
    using Error::Error;
};

// Runs `parse` (a parser of argument text from offline/, which throws charcoal::Error) and rethrows its
// Error as a UsageError: the same message, the usage exit code.
template <typename Parse> auto asUsage(Parse&& parse) -> decltype(parse()) {
    try {
        return parse();
    } catch (const UsageError&) {
        throw;
    } catch (const Error& e) {
        throw UsageError(e.what());
    }
}

// A subcommand: its CLI11 app and what runs when it was chosen. `run` returns an ExitCode.
// What a run of the command line borrows from its caller.
struct CommandEnvironment {
    // Non-null: `composite` draws on this device (kept warm by the caller across runs) instead of opening
    // one; --device and --validate are then the caller's choice, made when the device was. Validation
    // messages are counted from the run's start.
    offline::HeadlessDevice* device = nullptr;
};

struct Command {
    CLI::App* app = nullptr;
    std::function<int()> run;
};

Command addRenderCommand(CLI::App& root);
Command addTexturesCommand(CLI::App& root);
Command addDevicesCommand(CLI::App& root);
Command addCompositeCommand(CLI::App& root, const CommandEnvironment& environment);
Command addGBufferCommand(CLI::App& root);
Command addDiffCommand(CLI::App& root);
Command addAnimateCommand(CLI::App& root);
Command addPresetsCommand(CLI::App& root);
Command addSweepCommand(CLI::App& root);

// Rewrites OpenImageIO idiff's spellings among `charcoal diff`'s arguments (args[0] is "diff") into ours:
// -fail T, -failpercent P, -warn T, -warnpercent P, -hardfail T, -o FILE, -q... (command_diff.cpp).
void translateIdiffSpellings(std::vector<std::string>& args);

struct DeviceOptions {
    std::optional<uint32_t> index;
    bool validate = false;
};

// --device INDEX and --validate.
void addDeviceOptions(CLI::App& app, DeviceOptions& options);
offline::HeadlessDevice openDevice(const DeviceOptions& options);
// After a --validate run: throws when the validation layers reported anything.
// `before`: the messages the log held when the run started (a device the caller keeps across runs).
void checkValidation(const offline::HeadlessDevice& device, size_t before = 0);

// The headless device and its teardown, for commands that draw.
// Not copied: a copy would destroy the device twice.
struct DeviceGuard {
    explicit DeviceGuard(offline::HeadlessDevice& guarded) : device(guarded) {}
    DeviceGuard(const DeviceGuard&) = delete;
    DeviceGuard& operator=(const DeviceGuard&) = delete;
    ~DeviceGuard() { offline::destroyHeadlessDevice(device); }
    offline::HeadlessDevice& device;
};

// Throws Error when the device cannot draw `extent` offline: a side over maxImageDimension2D, or a readback
// buffer over the largest allocation the device promises (maxMemoryAllocationSize, maxBufferSize). Said up
// front with the largest size that fits, instead of a Vulkan error from deep inside a run.
void checkExtentFits(const offline::HeadlessDevice& device, VkExtent2D extent, const std::string& sizeText);

// "1024x768" -> extent; throws UsageError naming the flag and value when malformed or out of [1, kMaxSide]
// on either side.
inline constexpr uint32_t kMaxSide = 16384;
VkExtent2D parseSize(const std::string& flag, const std::string& text);

// The whole of `text` as a finite float, strictly (no trailing junk, no NaN or infinity), else nothing.
std::optional<float> parseFloat(const std::string& text);

// A CLI11 check for a floating-point flag: the whole value a finite number in [low, high] (in (low, high)
// when `exclusive`), else the message "FLAG VALUE: `expected`" (e.g. "--fov 180: the vertical field of view
// must be between 1 and 170 degrees, exclusive"). NaN and infinities are refused by name: a range check
// written `x < low || x > high` lets NaN through.
CLI::Validator finiteIn(const std::string& flag, double low, double high, bool exclusive,
                        const std::string& expected);

// "X,Y,Z" (or one number, or any count) -> exactly `expected` finite floats, strictly: no trailing junk.
// Throws UsageError naming --flag, the value, and what was expected.
std::vector<float> parseNumbers(const std::string& flag, const std::string& text, int expected);

// The shortest decimal that reads back as the same float (0.1f is "0.1"): what command lines and presets
// written by the tools hold, so they reproduce a value bit for bit.
std::string shortestDecimal(float value);

// Creates the missing directories above `output` (as Blender, Houdini's ROPs and Nuke's Write node do) and
// returns the outermost one it created, empty when all existed; then checks the output can be written there
// (io::checkOutputWritable). Throws Error naming the directory when one cannot be made.
std::filesystem::path prepareOutputDirectory(const std::filesystem::path& output);
// " (created DIR/)" for a log line, empty when nothing was created.
std::string createdNote(const std::filesystem::path& created);

// What a failed frame of `file` says: the exception's message ("out of memory" for std::bad_alloc), with
// "'FILE': " in front unless it names the file already (most do; out of memory or a Vulkan call's failure,
// raised far from the file, do not).
std::string frameFailureMessage(std::exception_ptr error, const std::string& file);

// Runs a command body: maps UsageError, charcoal::Error and NoVulkanDevice to one "PROGRAM: error: ..."
// line on stderr (`program` is "charcoal render", "charcoal_viewer") and the matching exit code.
int runGuarded(const std::string& program, const std::function<int()>& body);

} // namespace charcoal::tools
