// tools/viewer/panel.h — the viewer's Dear ImGui panel: live FPS and pass time, the frame of a sequence, a
// widget for every Params field generated from charcoal::paramFields() (a slider, a logarithmic slider or a
// drag box by the field's range; three for a vector, with a colour picker when its range is [0, 1]), a combo
// for every charcoal::paramChoices() row, the seed, and buttons that copy the equivalent command line and
// save or load presets. Every widget's rectangle is kept by its label, for scripted input (script.h).
#pragma once

#include "scene.h"

#include <map>
#include <optional>
#include <string>

namespace charcoal::viewer {

struct WidgetRect {
    float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

struct PanelStats {
    double fps = 0;     // presented frames per second, over the last half second
    double frameMs = 0; // wall time per presented frame
};

class Panel {
public:
    // `presetPath`: the preset file the Save and Load buttons start with; `startPreset`: --preset's value
    // (a built-in's name selects it in the list, a file replaces `presetPath`), or empty.
    Panel(std::string presetPath, const std::string& startPreset);

    // Draws the panel inside an ImGui frame and applies its edits to `view`. A combination the pass refuses
    // (validateParams) is put back and said in the panel. Copying the command line prints it on stdout as
    // "command: ..." as well, for scripts and for terminals without a clipboard.
    void draw(ViewSettings& view, const Scene& scene, VkExtent2D window, const PanelStats& stats);

    // Where the widget labelled `label` was drawn in the last frame ("ratio", "light.y", "grain/classic" for
    // a combo's item once open, "Save preset"...).
    std::optional<WidgetRect> find(const std::string& label) const;
    // Whether a widget of the panel (not of an open list) lies inside the panel's visible part: the panel
    // is no taller than the window, and scrolls.
    bool visible(const WidgetRect& rect) const { return rect.y0 >= visibleTop_ && rect.y1 <= visibleBottom_; }
    // Scrolls the panel in the next frame so that the widget labelled `label` is in view (scripts).
    void scrollTo(const std::string& label) { scrollTo_ = label; }

    // How many edits the panel refused and actions that failed so far, and the last one's message: a
    // script step that causes one fails (script.h).
    size_t failures() const { return failures_; }
    const std::string& lastFailure() const { return lastFailure_; }

private:
    std::map<std::string, WidgetRect> widgets_;
    std::string presetPath_;
    int builtin_ = 0;
    std::string message_; // the last action's outcome, under the buttons
    size_t failures_ = 0;
    float visibleTop_ = 0, visibleBottom_ = 0; // the panel's inner rectangle, last frame, in y
    std::string scrollTo_;
    std::string lastFailure_;

    void remember(const std::string& label);
    void fail(const std::string& message); // said in the panel and on stderr, and counted
    // Every parameter's widget; `light` only when the scene is shaded by it (Scene::usesLight).
    void parameters(Params& params, bool light);
    void actions(ViewSettings& view, const Scene& scene, VkExtent2D window);
};

} // namespace charcoal::viewer
