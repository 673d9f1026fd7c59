// tools/viewer/script.h — --script FILE: input for the panel, played one event per frame, for tests and for
// the documentation's screenshots. Each frame, after ImGui's GLFW backend has read the window, the script
// puts its mouse position, button, Ctrl, keys and typed characters in their place, so the panel's widgets
// take them exactly as they take a user's: a slider is Ctrl+clicked into a text box, typed into and
// entered, a combo is opened and its item clicked. Targets are the panel's widget labels (panel.h).
//
//   # a comment
//   set ratio 0.35              Ctrl+click the widget, select all, type the value, Enter
//   set "preset file" out.json  (labels with spaces in double quotes)
//   choose grain classic        open the combo, click the item
//   click "Save preset"         press and release the left button over it
//   wait 3                      let three frames pass, the mouse off the panel
//   quit                        end the viewer after this frame
#pragma once

#include "panel.h"

#include <filesystem>
#include <string>
#include <vector>

namespace charcoal::viewer {

class InputScript {
public:
    // Throws Error naming the file and line of a malformed step, or of one the panel could not take (a
    // value outside its widget's range, a list set instead of chosen, an item it does not have).
    static InputScript load(const std::filesystem::path& path);

    // One frame's input, between ImGui_ImplGlfw_NewFrame and ImGui::NewFrame. Throws Error naming the step
    // when its widget is not in the panel.
    void inject(Panel& panel);
    bool quitRequested() const { return quit_; }
    bool finished() const { return step_ >= steps_.size(); }
    // The line of the step playing now (empty once finished).
    std::string currentStep() const { return finished() ? std::string() : steps_[step_].text; }

private:
    enum class Kind { Set, Choose, Click, Wait, Quit };
    struct Step {
        Kind kind;
        std::string target, value;
        std::string text; // the line, for messages
    };
    std::vector<Step> steps_;
    size_t step_ = 0;
    int phase_ = 0;
    float x_ = -1, y_ = -1;
    bool quit_ = false;
    int misses_ = 0; // frames the aimed-at widget has not been drawn yet (the panel's first frame, a popup)
    size_t failuresBefore_ = 0; // the panel's failures when the step began

    // Moves the mouse over the widget; false while it has not been drawn yet (the phase is then played again
    // next frame, a few times at most).
    bool aim(Panel& panel, const std::string& label);
    // The next step; throws Error when the panel refused or failed something during this one.
    void next(const Panel& panel);
};

} // namespace charcoal::viewer
