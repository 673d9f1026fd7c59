#include "panel.h"

#include "tools/charcoal/param_options.h"
#include "tools/charcoal/presets.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cfloat>
#include <iostream>
#include <string_view>

namespace charcoal::viewer {

namespace {

constexpr float kPanelWidth = float(kPanelRoom - 2 * kPanelMargin);
constexpr ImGuiSliderFlags kClamp = ImGuiSliderFlags_AlwaysClamp; // typed values too stay in the range

// A float of the table: a slider when the range is a few dozen steps wide, a logarithmic slider when it spans
// orders of magnitude above zero (the scales), else a drag box (the light directions, +-1000).
bool floatWidget(const char* id, const ParamField& field, float* value) {
    const float span = field.max - field.min;
    if (span <= 50 * field.step) return ImGui::SliderFloat(id, value, field.min, field.max, "%.3f", kClamp);
    if (field.min > 0)
        return ImGui::SliderFloat(id, value, field.min, field.max, "%.3f",
                                  kClamp | ImGuiSliderFlags_Logarithmic);
    return ImGui::DragFloat(id, value, field.step / 10, field.min, field.max, "%.3f", kClamp);
}

void tooltip(const char* text) {
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

} // namespace

Panel::Panel(std::string presetPath, const std::string& startPreset) : presetPath_(std::move(presetPath)) {
    // The preset the viewer started from, shown where it would be loaded again: a built-in in the list, a
    // file in the path box.
    if (startPreset.empty()) return;
    const auto builtins = tools::builtinPresets();
    for (size_t i = 0; i < builtins.size(); ++i)
        if (startPreset == builtins[i].name) {
            builtin_ = int(i);
            return;
        }
    presetPath_ = startPreset;
}

void Panel::remember(const std::string& label) {
    ImVec2 min = ImGui::GetItemRectMin(), max = ImGui::GetItemRectMax();
    widgets_[label] = {min.x, min.y, max.x, max.y};
    if (label == scrollTo_) {
        ImGui::SetScrollFromPosY(min.y - ImGui::GetWindowPos().y, 0.5f);
        scrollTo_.clear();
    }
}

void Panel::fail(const std::string& message) {
    // Said once while it repeats (a drag that keeps hitting the same refusal, frame after frame).
    if (message != lastFailure_) std::cerr << "charcoal_viewer: " << message << std::endl;
    message_ = message;
    lastFailure_ = message;
    ++failures_;
}

std::optional<WidgetRect> Panel::find(const std::string& label) const {
    auto at = widgets_.find(label);
    if (at == widgets_.end()) return std::nullopt;
    return at->second;
}

void Panel::parameters(Params& params, bool light) {
    for (const ParamField& field : paramFields()) {
        if (!light && std::string_view(field.name) == "light") {
            ImGui::TextDisabled("light: the file's own intensity shades it");
            continue;
        }
        float* v = field.get(params);
        if (field.components == 1) {
            floatWidget(field.name, field, v);
            remember(field.name);
            tooltip(field.description);
            continue;
        }
        // A vector: one box per component on a line, so each can be set on its own (and by a script).
        ImGui::PushID(field.name);
        const float width = (ImGui::CalcItemWidth() - 2 * ImGui::GetStyle().ItemInnerSpacing.x) / 3;
        for (int i = 0; i < field.components; ++i) {
            if (i) ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
            ImGui::SetNextItemWidth(width);
            const std::string component = std::string(field.name) + "." + "xyz"[i];
            floatWidget(("##" + component).c_str(), field, &v[i]);
            remember(component);
            tooltip(field.description);
        }
        ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
        if (field.min == 0 && field.max == 1) { // a colour: its picker too
            ImGui::ColorEdit3("##picker", v, ImGuiColorEditFlags_NoInputs | ImGuiColorEditFlags_Float);
            ImGui::SameLine(0, ImGui::GetStyle().ItemInnerSpacing.x);
        }
        ImGui::TextUnformatted(field.name);
        tooltip(field.description);
        ImGui::PopID();
    }
    for (const ParamChoice& choice : paramChoices()) {
        const uint32_t current = choice.get(params);
        if (ImGui::BeginCombo(choice.name, choice.values[current])) {
            for (uint32_t i = 0; i < choice.values.size(); ++i) {
                if (ImGui::Selectable(choice.values[i], i == current)) choice.set(params, i);
                remember(std::string(choice.name) + "/" + choice.values[i]);
            }
            ImGui::EndCombo();
        }
        remember(choice.name);
        tooltip(choice.description);
    }
    const uint32_t step = 1;
    ImGui::InputScalar("seed", ImGuiDataType_U32, &params.seed, &step);
    remember("seed");
    tooltip("seed of the noise and paper textures");
}

void Panel::actions(ViewSettings& view, const Scene& scene, VkExtent2D window) {
    if (ImGui::Button("Copy command line")) {
        std::string command = scene.commandLine(view, window);
        ImGui::SetClipboardText(command.c_str());
        std::cout << "command: " << command << std::endl;
        message_ = "copied: " + command;
    }
    remember("Copy command line");
    ImGui::InputText("preset file", &presetPath_);
    remember("preset file");
    if (ImGui::Button("Save preset")) {
        try {
            tools::savePreset(presetPath_, view.params, "saved by charcoal_viewer");
            message_ = "saved " + presetPath_;
            std::cout << "preset: " << message_ << std::endl;
        } catch (const std::exception& e) {
            fail(std::string("preset not saved: ") + e.what());
        }
    }
    remember("Save preset");
    ImGui::SameLine();
    auto load = [&](const std::string& nameOrFile) {
        try {
            tools::Preset preset = tools::loadPreset(nameOrFile);
            const Vec3 light = view.params.light;
            view.params = preset.params;
            if (!preset.keys.count("light"))
                view.params.light = light; // a look, not a scene: the light stays
            // As `--preset` draws it: the classic grain or the light medium in colours of their own unless
            // the preset names one.
            tools::applyOwnColours(view.params,
                                   preset.keys.count("ink-color") || preset.keys.count("paper-color"));
            message_ = "loaded " + preset.source;
            std::cout << "preset: " << message_ << std::endl;
        } catch (const std::exception& e) {
            fail(std::string("preset not loaded: ") + e.what());
        }
    };
    if (ImGui::Button("Load preset")) load(presetPath_);
    remember("Load preset");
    const auto builtins = tools::builtinPresets();
    ImGui::SetNextItemWidth(ImGui::CalcItemWidth() * 0.6f);
    if (ImGui::BeginCombo("##builtin", builtins[size_t(builtin_)].name)) {
        for (size_t i = 0; i < builtins.size(); ++i) {
            if (ImGui::Selectable(builtins[i].name, int(i) == builtin_)) builtin_ = int(i);
            remember(std::string("built-in/") + builtins[i].name);
        }
        ImGui::EndCombo();
    }
    remember("built-in");
    ImGui::SameLine();
    if (ImGui::Button("Load built-in")) load(builtins[size_t(builtin_)].name);
    remember("Load built-in");
    if (!message_.empty()) ImGui::TextWrapped("%s", message_.c_str());
}

void Panel::draw(ViewSettings& view, const Scene& scene, VkExtent2D window, const PanelStats& stats) {
    const float margin = float(kPanelMargin);
    ImGui::SetNextWindowPos(ImVec2(margin, margin), ImGuiCond_FirstUseEver);
    ImGui::SetNextWindowSize(ImVec2(kPanelWidth, 0), ImGuiCond_FirstUseEver);
    // No taller than the window, so a small window scrolls the panel instead of hiding its lower widgets; and
    // exactly kPanelWidth wide, whatever a widget's text, so it keeps to the room beside the picture
    // (scene.h's kPanelRoom). It can still be moved by its title and collapsed by its arrow.
    const float room = std::max(100.0f, ImGui::GetIO().DisplaySize.y - 2 * margin);
    ImGui::SetNextWindowSizeConstraints(ImVec2(kPanelWidth, 0), ImVec2(kPanelWidth, room));
    ImGui::Begin("charcoal", nullptr, ImGuiWindowFlags_AlwaysAutoResize);
    visibleTop_ = ImGui::GetWindowPos().y + ImGui::GetStyle().WindowPadding.y;
    visibleBottom_ = ImGui::GetWindowPos().y + ImGui::GetWindowSize().y - ImGui::GetStyle().WindowPadding.y;
    ImGui::TextWrapped("%s", scene.description().c_str());
    if (stats.fps > 0)
        ImGui::Text("%.1f fps  %.2f ms/frame  pass %.2f ms", stats.fps, stats.frameMs, scene.passMs());
    else // the rate is measured over the first half second
        ImGui::Text("fps: measuring  pass %.2f ms", scene.passMs());
    tooltip(scene.passMsMeaning());
    const std::vector<int>& frames = scene.frames();
    if (!frames.empty()) {
        // Over the frame numbers, as the files name them (what a typed value means too); a number between
        // two frames on disk (a sequence with holes) goes to the nearer one.
        int number = frames.at(view.frame);
        if (ImGui::SliderInt("##frame", &number, frames.front(), frames.back(), "frame %d", kClamp)) {
            auto next = std::lower_bound(frames.begin(), frames.end(), number);
            if (next == frames.end() || (next != frames.begin() && number - *(next - 1) < *next - number))
                --next;
            view.frame = size_t(next - frames.begin());
        }
        remember("frame");
    }
    ImGui::Separator();
    ImGui::PushItemWidth(kPanelWidth * 0.55f);
    const Params before = view.params;
    parameters(view.params, scene.usesLight());
    ImGui::PopItemWidth();
    if (std::string problem = validateParams(view.params); !problem.empty()) {
        view.params = before; // e.g. paper-light.z dragged to 0: the pass would refuse it
        fail("refused: " + problem);
    }
    if (scene.followsCamera()) {
        ImGui::Checkbox("dynamic paper", &view.dynamicPaper);
        remember("dynamic paper");
        tooltip(scene.followsCameraMeaning());
    }
    ImGui::Separator();
    actions(view, scene, window);
    ImGui::TextDisabled("F1 hides this panel; H prints the keys");
    ImGui::End();
}

} // namespace charcoal::viewer
