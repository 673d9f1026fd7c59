// tools/viewer/controls.h — what the viewer's mouse and keys do to the camera and the charcoal Params.
//
// The window's callbacks only record InputEvents; the frame loop hands them to applyEvents once per frame,
// so all state changes happen in one place, in order, between frames. Every Params change is clamped to the
// field's range in charcoal::paramFields() and rounded to a short decimal, so the values printed (and the
// command line of the H key and the panel) reproduce exactly what is on screen.
#pragma once

#include "charcoal/params.h"
#include "offline/raster/camera.h"

#include <string>
#include <vector>

namespace charcoal::viewer {

// One key pressed or auto-repeated.
struct KeyPress {
    int key = 0;        // GLFW key code
    bool shift = false; // either Shift key held
};

// Input since the last frame, in the order it happened (keys) or summed (drag, scroll).
struct InputEvents {
    std::vector<KeyPress> keys;
    double dragX = 0, dragY = 0; // cursor travel with the left button held, in screen coordinates
    double scroll = 0;           // wheel steps, positive away from the user (zoom in)
};

// What the viewer shows: the orbit camera (meshes), the pass's parameters, and which of a sequence's frames.
struct ViewSettings {
    raster::CameraSettings camera;
    Params params;
    size_t frame = 0;          // index into the scene's frames (scene.h)
    bool dynamicPaper = false; // the page follows the orbit's centre, as `charcoal render --dynamic-paper`
};

struct ControlResult {
    bool paramsChanged = false;
    bool cameraChanged = false;
    bool helpRequested = false;
    bool quitRequested = false;
    bool panelToggled = false; // F1: show or hide the panel
};

// Applies the events to `view`. `aspect` (framebuffer width / height) turns the default "fit" distance
// into a number the first time the view zooms; Backspace puts `view` back to `initial`.
ControlResult applyEvents(const InputEvents& events, float aspect, const ViewSettings& initial,
                          ViewSettings& view);

// The keys and what they do, one per line.
std::string helpText();

// Every value of Params in the tables' order, e.g. "light -1,0.6,0.6  ambient 0.1  ...  seed 1".
std::string paramsLine(const Params& params);

} // namespace charcoal::viewer
