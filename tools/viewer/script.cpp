#include "script.h"

#include "charcoal/error.h"
#include "charcoal/params.h"
#include "tools/charcoal/presets.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

namespace charcoal::viewer {

namespace {

// Words of a line; "double quoted" words may hold spaces.
std::vector<std::string> words(const std::string& line) {
    std::vector<std::string> out;
    std::istringstream in(line);
    std::string word;
    while (in >> std::ws && !in.eof()) {
        if (in.peek() == '"') {
            in.get();
            std::getline(in, word, '"');
        } else {
            in >> word;
        }
        out.push_back(word);
    }
    return out;
}

// What a step would give the panel that it cannot take, found before the window opens: a value out of its
// widget's range or no number at all (the widget would clamp or drop it, silently), a list `set` instead
// of chosen, an item the list does not have. Empty when the step is fine or its widget is not one of the
// parameters' (the panel's other widgets are checked when the step is played).
std::string problemOf(const std::string& verb, const std::string& label, const std::string& value) {
    for (const ParamChoice& choice : paramChoices()) {
        if (label != choice.name) continue;
        std::string items;
        for (const char* item : choice.values)
            items += (items.empty() ? "" : ", ") + std::string(item);
        if (verb == "set")
            return "'" + label + "' is a list: choose " + label + " ITEM (one of " + items + ")";
        for (const char* item : choice.values)
            if (value == item) return {};
        return "'" + label + "' has no item '" + value + "': expected one of " + items;
    }
    if (label == "built-in") {
        if (verb == "set") return "'built-in' is a list: choose built-in NAME";
        for (const tools::BuiltinPreset& preset : tools::builtinPresets())
            if (value == preset.name) return {};
        return "no built-in preset '" + value + "' ('charcoal presets' lists them)";
    }
    if (verb != "set") return {};
    auto number = [&](double& out) {
        char* end = nullptr;
        out = std::strtod(value.c_str(), &end);
        return !value.empty() && end == value.c_str() + value.size() && std::isfinite(out);
    };
    double v = 0;
    if (label == "seed") {
        if (!number(v) || v < 0 || v > 4294967295.0 || v != std::floor(v))
            return "set seed " + value + ": expected a whole number from 0 to 4294967295";
        return {};
    }
    if (label == "frame") { // a frame number, as the files name them (the slider goes to the nearest on disk)
        if (!number(v) || std::abs(v) > 2147483647.0 || v != std::floor(v))
            return "set frame " + value + ": expected a frame number (a whole number)";
        return {};
    }
    for (const ParamField& field : paramFields()) {
        const std::string name = field.name;
        const bool vector = field.components > 1;
        if (vector ? label.rfind(name + ".", 0) != 0 || label.size() != name.size() + 2 ||
                         std::string("xyz").find(label.back()) == std::string::npos
                   : label != name)
            continue;
        if (!number(v) || v < field.min || v > field.max) {
            std::ostringstream range;
            range << "set " << label << " " << value << ": expected a number from " << field.min << " to "
                  << field.max;
            return range.str();
        }
        return {};
    }
    return {};
}

// The GLFW backend maps ImGui's keys to GLFW key codes in io.KeyMap, and io.KeysDown is indexed by them.
void setKey(int glfwKey, bool down) {
    ImGui::GetIO().KeysDown[glfwKey] = down;
}

} // namespace

InputScript InputScript::load(const std::filesystem::path& path) {
    std::error_code error;
    if (std::filesystem::is_directory(path, error))
        throw Error("the script '" + path.string() + "' is a directory: expected a file of steps");
    std::ifstream in(path);
    if (!in) throw Error("cannot read the script '" + path.string() + "'");
    InputScript script;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        std::vector<std::string> w = words(line.substr(0, line.find('#')));
        if (w.empty()) continue;
        auto bad = [&](const std::string& why) {
            return Error("script '" + path.string() + "', line " + std::to_string(number) + ": " + why);
        };
        Step step{Kind::Quit, "", "", line};
        if (w[0] == "set" && w.size() == 3)
            step = {Kind::Set, w[1], w[2], line};
        else if (w[0] == "choose" && w.size() == 3)
            step = {Kind::Choose, w[1], w[2], line};
        else if (w[0] == "click" && w.size() == 2)
            step = {Kind::Click, w[1], "", line};
        else if (w[0] == "wait" && w.size() == 2 && w[1].find_first_not_of("0123456789") == std::string::npos)
            step = {Kind::Wait, "", w[1], line};
        else if (w[0] == "quit" && w.size() == 1)
            step = {Kind::Quit, "", "", line};
        else
            throw bad("expected set LABEL VALUE, choose LABEL ITEM, click LABEL, wait FRAMES or quit");
        if (step.kind == Kind::Set || step.kind == Kind::Choose)
            if (std::string problem = problemOf(w[0], step.target, step.value); !problem.empty())
                throw bad(problem);
        script.steps_.push_back(step);
    }
    return script;
}

bool InputScript::aim(Panel& panel, const std::string& label) {
    constexpr int kPatience = 10;
    std::optional<WidgetRect> rect = panel.find(label);
    if (!rect) {
        if (++misses_ <= kPatience) {
            --phase_; // this phase again, next frame
            return false;
        }
        throw Error("script step '" + steps_[step_].text + "': the panel has no widget '" + label + "'");
    }
    // Below the window's edge (a small window): scrolled into view first, as a user would. An open list's
    // items are in their own popup, placed on the screen by ImGui.
    if (label.find('/') == std::string::npos && !panel.visible(*rect)) {
        panel.scrollTo(label);
        if (++misses_ <= kPatience) {
            --phase_;
            return false;
        }
        throw Error("script step '" + steps_[step_].text + "': the widget '" + label +
                    "' cannot be scrolled into the window: make it taller (--size)");
    }
    misses_ = 0;
    // Left of centre: a vector's boxes are narrow, and a combo's arrow is at its right.
    x_ = rect->x0 + (rect->x1 - rect->x0) * 0.4f;
    y_ = (rect->y0 + rect->y1) / 2;
    return true;
}

void InputScript::next(const Panel& panel) {
    // A refusal or a failed action since the step began (a combination the pass refuses, a preset that
    // cannot be written) fails the script: its author expected the step to take.
    if (panel.failures() != failuresBefore_)
        throw Error("script step '" + steps_[step_].text + "' failed: " + panel.lastFailure());
    ++step_;
    phase_ = 0;
}

void InputScript::inject(Panel& panel) {
    ImGuiIO& io = ImGui::GetIO();
    io.MouseDown[0] = false;
    io.KeyCtrl = false;
    setKey(GLFW_KEY_A, false);
    setKey(GLFW_KEY_ENTER, false);
    if (finished()) { // the script's hand leaves the window: no tooltip stays up in a screenshot
        io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
        return;
    }
    const Step& step = steps_[step_];
    if (phase_ == 0 && misses_ == 0) {
        std::cout << "script: " << step.text << std::endl;
        failuresBefore_ = panel.failures();
    }
    const int phase = phase_++;
    switch (step.kind) {
    case Kind::Click: // over it, press, release (the button acts in that frame), see what it did
        if (phase == 0 && !aim(panel, step.target)) break;
        io.MouseDown[0] = phase == 1;
        if (phase == 3) next(panel);
        break;
    case Kind::Set: // Ctrl+click into the text box, Ctrl+A, the characters, Enter
        if (phase == 0 && !aim(panel, step.target)) break;
        io.KeyCtrl = phase == 1 || phase == 2 || phase == 4;
        io.MouseDown[0] = phase == 1;
        setKey(GLFW_KEY_A, phase == 4);
        if (phase == 5) io.AddInputCharactersUTF8(step.value.c_str());
        setKey(GLFW_KEY_ENTER, phase == 6);
        if (phase == 7) next(panel);
        break;
    case Kind::Choose: // open the combo, let its items be placed (a new popup's first frame is a layout
                       // pass at a provisional position), click the item
        if (phase == 0 && !aim(panel, step.target)) break;
        if (phase == 4 && !aim(panel, step.target + "/" + step.value)) break;
        io.MouseDown[0] = phase == 1 || phase == 5;
        if (phase == 7) next(panel);
        break;
    case Kind::Wait: // the hand off the panel meanwhile, so no tooltip opens
        x_ = y_ = -FLT_MAX;
        if (phase + 1 >= std::stoi(step.value)) next(panel);
        break;
    case Kind::Quit:
        quit_ = true;
        next(panel);
        break;
    }
    io.MousePos = ImVec2(x_, y_);
}

} // namespace charcoal::viewer
