#include "tools/charcoal/presets.h"

#include "charcoal/error.h"
#include "offline/io/atomic_file.h"
#include "offline/io/json_parse.h"
#include "offline/io/small_file.h"
#include "tools/charcoal/cli_common.h"
#include "tools/charcoal/param_options.h"
#include "tools/charcoal/suggest.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string_view>
#include <vector>

namespace charcoal::tools {

namespace {

// A preset with every parameter is about 3 KB: a file a thousand times that is not one.
constexpr std::uintmax_t kMaxPresetBytes = 4u << 20;

using Json = nlohmann::ordered_json; // keeps the keys in the order written: the table's

constexpr const char* kFormatKey = "charcoal_preset";
constexpr int kFormatVersion = 1;

// Built-in presets are written in the file format and read by the same parser, so they obey the same
// checks (a test loads every one) and `charcoal presets NAME` can print one as a starting file.
constexpr BuiltinPreset kBuiltins[] = {
    {"default",
     R"json({"charcoal_preset": 1,
        "description": "the defaults: the drawing (a keyed tone, lines, marks with a direction, a lighter ground) on a cream page",
        "params": {}})json"},
    {"article", R"json({"charcoal_preset": 1,
        "description": "the article's pass exactly: classic grain, black on white (Majumder & Gopi, NPAR 2002)",
        "params": {"grain": "classic", "ink-color": [0, 0, 0], "paper-color": [1, 1, 1]}})json"},
    {"high-contrast", R"json({"charcoal_preset": 1,
        "description": "the article's strongest contrast enhancement (alpha 4.5): deep, hard-edged shadows",
        "params": {"alpha": 4.5, "ambient": 0.05}})json"},
    {"heavy-smudge", R"json({"charcoal_preset": 1,
        "description": "rubbed charcoal: mostly the smudged noise, soft tones, larger grain",
        "params": {"ratio": 0.9, "alpha": 1.5, "grain-size": 5, "paper-relief": 0.4}})json"},
    {"sepia-conte", R"json({"charcoal_preset": 1, "description": "sepia conte crayon on cream paper",
        "params": {"alpha": 2.5, "ratio": 0.5, "paper-relief": 0.8,
                   "ink-color": [0.32, 0.18, 0.09], "paper-color": [0.96, 0.91, 0.8]}})json"},
    {"ingres", R"json({"charcoal_preset": 1,
        "description": "charcoal on cream laid Ingres paper: the ribs streak the mid-tones and darks",
        "params": {"paper-pattern": "laid", "tooth": 0.6, "paper-relief": 0.8,
                   "paper-color": [0.95, 0.93, 0.87]}})json"},
    {"toned-paper",
     R"json({"charcoal_preset": 1, "description": "charcoal on mid-grey toned paper, strong tooth",
        "params": {"oversaturation": 1.8, "paper-relief": 1.2, "paper-scale": 2,
                   "ink-color": [0.06, 0.06, 0.08], "paper-color": [0.66, 0.66, 0.64]}})json"},
    {"white-chalk", R"json({"charcoal_preset": 1,
        "description": "white chalk on dark blue-grey paper, where charcoal would fall: a blackboard negative",
        "params": {"alpha": 1.5, "ink-color": [0.95, 0.94, 0.9], "paper-color": [0.16, 0.19, 0.24]}})json"},
};

// The float as the shortest decimal that reads back as the same float: 0.1f is written 0.1, not
// 0.10000000149011612 (its exact value as a double).
Json number(float value) {
    return Json(std::stod(shortestDecimal(value)));
}

class PresetReader {
public:
    explicit PresetReader(std::string source) : source_(std::move(source)) {}

    [[noreturn]] void fail(const std::string& what) const {
        throw Error("preset '" + source_ + "': " + what);
    }

    Preset read(const std::string& text) {
        const Json root = io::parseJson<Json>(text, "preset '" + source_ + "'");
        if (!root.is_object()) fail("expected a JSON object {\"charcoal_preset\": 1, \"params\": {...}}");
        const std::vector<std::string> params = paramNames();
        for (const auto& [key, value] : root.items()) {
            if (key == kFormatKey || key == "description" || key == "params") continue;
            if (std::find(params.begin(), params.end(), key) != params.end())
                fail("'" + key + "' is a parameter: it goes inside \"params\"");
            fail("unknown key '" + key + "'" + didYouMean(key, {kFormatKey, "description", "params"}));
        }
        auto version = root.find(kFormatKey);
        if (version == root.end() || !version->is_number_integer() ||
            version->get<long long>() != kFormatVersion)
            fail(std::string("\"") + kFormatKey + "\" must be " + std::to_string(kFormatVersion) +
                 (version == root.end() ? " (it is missing)" : ", got " + version->dump()));
        Preset preset;
        preset.source = source_;
        if (auto description = root.find("description"); description != root.end()) {
            if (!description->is_string()) fail("description must be a string, got " + description->dump());
            preset.description = description->get<std::string>();
        }
        auto values = root.find("params");
        if (values == root.end()) fail("\"params\" is missing (an empty {} keeps every default)");
        if (!values->is_object()) fail("params must be an object, got " + values->dump());
        for (const auto& [key, value] : values->items()) {
            readParam(key, value, preset.params);
            preset.keys.insert(key);
        }
        if (std::string problem = validateParams(preset.params); !problem.empty()) fail("params: " + problem);
        return preset;
    }

private:
    std::string source_;

    void readParam(const std::string& key, const Json& value, Params& params) const {
        const std::string at = "params." + key;
        for (const ParamField& field : paramFields()) {
            if (key != field.name) continue;
            std::vector<float> numbers;
            if (field.components == 1 && value.is_number()) numbers.push_back(value.get<float>());
            if (field.components > 1 && value.is_array() && value.size() == size_t(field.components))
                for (const Json& item : value)
                    if (item.is_number()) numbers.push_back(item.get<float>());
            if (numbers.size() != size_t(field.components))
                fail(at + " = " + value.dump() + ": expected " +
                     (field.components == 1 ? std::string("a number")
                                            : "[X, Y, Z], " + std::to_string(field.components) + " numbers"));
            float* target = field.get(params);
            for (int i = 0; i < field.components; ++i) {
                float v = numbers[size_t(i)];
                if (!std::isfinite(v) || v < field.min || v > field.max)
                    fail(at + " = " + value.dump() + " is out of range [" + shortestDecimal(field.min) +
                         ", " + shortestDecimal(field.max) + "]");
                target[i] = v;
            }
            return;
        }
        for (const ParamChoice& choice : paramChoices()) {
            if (key != choice.name) continue;
            std::string names;
            for (const char* name : choice.values)
                names += std::string(names.empty() ? "" : ", ") + name;
            if (value.is_string())
                for (uint32_t i = 0; i < choice.values.size(); ++i)
                    if (value.get<std::string>() == choice.values[i]) return choice.set(params, i);
            fail(at + " = " + value.dump() + ": expected one of " + names);
        }
        if (key == "seed") {
            if (!value.is_number_unsigned() || value.get<unsigned long long>() > UINT32_MAX)
                fail(at + " = " + value.dump() + ": expected a whole number from 0 to " +
                     std::to_string(UINT32_MAX));
            params.seed = uint32_t(value.get<unsigned long long>());
            return;
        }
        fail("unknown key '" + at + "'" + didYouMean(key, paramNames(), "params."));
    }
};

} // namespace

std::span<const BuiltinPreset> builtinPresets() {
    return kBuiltins;
}

Preset parsePreset(const std::string& json, const std::string& source) {
    return PresetReader(source).read(json);
}

Preset loadPreset(const std::string& nameOrFile) {
    for (const BuiltinPreset& builtin : kBuiltins)
        if (nameOrFile == builtin.name) return parsePreset(builtin.json, "built-in " + nameOrFile);
    std::error_code error;
    if (!std::filesystem::exists(nameOrFile, error)) {
        std::vector<std::string> names;
        std::string list;
        for (const BuiltinPreset& builtin : kBuiltins) {
            names.emplace_back(builtin.name);
            list += std::string(list.empty() ? "" : ", ") + builtin.name;
        }
        throw Error("--preset '" + nameOrFile + "': no such file, and no built-in preset of that name" +
                    didYouMean(nameOrFile, names) + " (built-in: " + list + ")");
    }
    return parsePreset(io::readSmallFile(nameOrFile, "preset file '" + nameOrFile + "'", kMaxPresetBytes,
                                         "allowed for a preset (one with every parameter is 3 KB)"),
                       nameOrFile);
}

std::string presetJson(const Params& params, const std::string& description, bool withLight) {
    Json root;
    root[kFormatKey] = kFormatVersion;
    if (!description.empty()) root["description"] = description;
    Json values = Json::object();
    Params copy = params;
    for (const ParamField& field : paramFields()) {
        if (!withLight && std::string_view(field.name) == "light") continue;
        const float* v = field.get(copy);
        if (field.components == 1) {
            values[field.name] = number(v[0]);
        } else {
            Json list = Json::array();
            for (int i = 0; i < field.components; ++i)
                list.push_back(number(v[i]));
            values[field.name] = list;
        }
    }
    for (const ParamChoice& choice : paramChoices())
        values[choice.name] = choice.values[choice.get(params)];
    values["seed"] = params.seed;
    root["params"] = values;
    return root.dump(2) + "\n";
}

void savePreset(const std::filesystem::path& path, const Params& params, const std::string& description) {
    std::string text = presetJson(params, description);
    io::writeAtomically(path, [&](const std::filesystem::path& temp) {
        std::ofstream out(temp, std::ios::binary | std::ios::trunc);
        out << text;
        out.close();
        if (!out) throw Error("cannot write the preset file '" + path.string() + "'");
    });
}

} // namespace charcoal::tools
