#include "script.h"

#include "charcoal/error.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>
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

// The GLFW backend maps ImGui's keys to GLFW key codes in io.KeyMap, and io.KeysDown is indexed by them.
void setKey(int glfwKey, bool down) {
    ImGui::GetIO().KeysDown[glfwKey] = down;
}

} // namespace

InputScript InputScript::load(const std::filesystem::path& path) {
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
        script.steps_.push_back(step);
    }
    return script;
}

bool InputScript::aim(const Panel& panel, const std::string& label) {
    constexpr int kPatience = 10;
    std::optional<WidgetRect> rect = panel.find(label);
    if (!rect) {
        if (++misses_ <= kPatience) {
            --phase_; // this phase again, next frame
            return false;
        }
        throw Error("script step '" + steps_[step_].text + "': the panel has no widget '" + label + "'");
    }
    misses_ = 0;
    // Left of centre: a vector's boxes are narrow, and a combo's arrow is at its right.
    x_ = rect->x0 + (rect->x1 - rect->x0) * 0.4f;
    y_ = (rect->y0 + rect->y1) / 2;
    return true;
}

void InputScript::next() {
    ++step_;
    phase_ = 0;
}

void InputScript::inject(const Panel& panel) {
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
    if (phase_ == 0 && misses_ == 0) std::cout << "script: " << step.text << std::endl;
    const int phase = phase_++;
    switch (step.kind) {
    case Kind::Click: // over it, press, release
        if (phase == 0 && !aim(panel, step.target)) break;
        io.MouseDown[0] = phase == 1;
        if (phase == 2) next();
        break;
    case Kind::Set: // Ctrl+click into the text box, Ctrl+A, the characters, Enter
        if (phase == 0 && !aim(panel, step.target)) break;
        io.KeyCtrl = phase == 1 || phase == 2 || phase == 4;
        io.MouseDown[0] = phase == 1;
        setKey(GLFW_KEY_A, phase == 4);
        if (phase == 5) io.AddInputCharactersUTF8(step.value.c_str());
        setKey(GLFW_KEY_ENTER, phase == 6);
        if (phase == 7) next();
        break;
    case Kind::Choose: // open the combo, let its items be placed (a new popup's first frame is a layout
                       // pass at a provisional position), click the item
        if (phase == 0 && !aim(panel, step.target)) break;
        if (phase == 4 && !aim(panel, step.target + "/" + step.value)) break;
        io.MouseDown[0] = phase == 1 || phase == 5;
        if (phase == 6) next();
        break;
    case Kind::Wait: // the hand off the panel meanwhile, so no tooltip opens
        x_ = y_ = -FLT_MAX;
        if (phase + 1 >= std::stoi(step.value)) next();
        break;
    case Kind::Quit:
        quit_ = true;
        next();
        break;
    }
    io.MousePos = ImVec2(x_, y_);
}

} // namespace charcoal::viewer
