#include "tools/charcoal/cli_common.h"

#include "charcoal/error.h"

#include <cmath>
#include <iostream>
#include <sstream>

namespace charcoal::tools {

namespace {

std::string formatVector(const float* v, int components) {
    std::ostringstream out;
    for (int i = 0; i < components; ++i)
        out << (i ? "," : "") << v[i];
    return out.str();
}

} // namespace

std::vector<float> parseNumbers(const std::string& flag, const std::string& text, int expected) {
    std::vector<float> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        size_t used = 0;
        float value = 0;
        try {
            value = std::stof(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used == 0 || used != item.size() || !std::isfinite(value))
            throw Error("--" + flag + " '" + text + "': '" + item + "' is not a number");
        values.push_back(value);
    }
    if (int(values.size()) != expected)
        throw Error("--" + flag + " '" + text + "': expected " +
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

void checkValidation(const offline::HeadlessDevice& device) {
    if (device.validationLog && device.validationLog->count() > 0)
        throw Error("the Vulkan validation layers reported " + std::to_string(device.validationLog->count()) +
                    " message(s) (printed above)");
}

void addParamOptions(CLI::App& app, Params& params) {
    static const Params defaults{};
    for (const ParamField& field : paramFields()) {
        Params copy = defaults;
        std::string defaultText = formatVector(field.get(copy), field.components);
        std::ostringstream range;
        range << field.min << ".." << field.max;
        std::string description =
            std::string(field.description) + " [" + range.str() + "; default " + defaultText + "]";
        std::string flag = field.name;
        auto* option = app.add_option_function<std::string>(
            "--" + flag,
            [&params, &field, flag](const std::string& text) {
                std::vector<float> values = parseNumbers(flag, text, field.components);
                float* target = field.get(params);
                for (int i = 0; i < field.components; ++i)
                    target[i] = values[size_t(i)];
            },
            description);
        option->option_text(field.components == 3 ? "X,Y,Z" : "VALUE");
        option->group("Charcoal parameters");
    }
    for (const ParamChoice& choice : paramChoices()) {
        std::string names;
        for (const char* value :
             choice.values) { // appended: GCC 12 warns falsely (-Wrestrict) about "|" + string
            if (!names.empty()) names += '|';
            names += value;
        }
        std::string flag = choice.name;
        app.add_option_function<std::string>(
               "--" + flag,
               [&params, &choice, flag, names](const std::string& text) {
                   for (uint32_t i = 0; i < choice.values.size(); ++i)
                       if (text == choice.values[i]) return choice.set(params, i);
                   throw Error("--" + flag + " '" + text + "': expected one of " + names);
               },
               std::string(choice.description) + " [default " + choice.values[0] + "]")
            ->option_text(names)
            ->group("Charcoal parameters");
    }
    app.add_option("--seed", params.seed, "seed of the noise and paper textures [default 1]")
        ->option_text("N")
        ->group("Charcoal parameters");
}

VkExtent2D parseSize(const std::string& flag, const std::string& text) {
    size_t x = text.find('x');
    auto bad = [&](const std::string& why) { return Error("--" + flag + " '" + text + "': " + why); };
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

int runGuarded(const std::string& command, const std::function<int()>& body) {
    try {
        return body();
    } catch (const offline::NoVulkanDevice& e) {
        std::cerr << "charcoal " << command << ": error: " << e.what() << "\n";
        return kExitNoDevice;
    } catch (const std::exception& e) {
        std::cerr << "charcoal " << command << ": error: " << e.what() << "\n";
        return kExitFailure;
    }
}

} // namespace charcoal::tools
