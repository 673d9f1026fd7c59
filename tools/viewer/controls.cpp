#include "controls.h"

#include "charcoal/error.h"
#include "tools/charcoal/cli_common.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <numbers>

namespace charcoal::viewer {

namespace {

// A key that nudges one Params field: added for the bounded fields, multiplied for the scales (whose
// ranges span four orders of magnitude, so a fixed step would be either too coarse or too slow).
struct ParamKey {
    int key;
    const char* label; // as the help shows it
    const char* field; // ParamField::name
    float amount;
    bool multiply;
};

constexpr float kScaleFactor = 1.25f;
constexpr ParamKey kParamKeys[] = {
    {GLFW_KEY_A, "A", "alpha", +0.1f, false},
    {GLFW_KEY_Z, "Z", "alpha", -0.1f, false},
    {GLFW_KEY_R, "R", "ratio", +0.05f, false},
    {GLFW_KEY_F, "F", "ratio", -0.05f, false},
    {GLFW_KEY_O, "O", "oversaturation", +0.1f, false},
    {GLFW_KEY_L, "L", "oversaturation", -0.1f, false},
    {GLFW_KEY_M, "M", "ambient", +0.05f, false},
    {GLFW_KEY_N, "N", "ambient", -0.05f, false},
    {GLFW_KEY_G, "G", "grain-scale", kScaleFactor, true},
    {GLFW_KEY_B, "B", "grain-scale", 1 / kScaleFactor, true},
    {GLFW_KEY_P, "P", "paper-scale", kScaleFactor, true},
    {GLFW_KEY_SEMICOLON, ";", "paper-scale", 1 / kScaleFactor, true},
    {GLFW_KEY_E, "E", "paper-relief", +0.1f, false},
    {GLFW_KEY_D, "D", "paper-relief", -0.1f, false},
};

constexpr float kDragDegreesPerPixel = 0.4f;
constexpr float kArrowDegrees = 5.0f; // one arrow press orbits as far as a 12.5-pixel drag
constexpr float kMaxPitch = 89.0f;    // the orbit's up vector is degenerate exactly at the poles
constexpr float kZoomPerStep = 0.9f;
constexpr float kMinDistance = 1.05f; // the camera must stay outside the bounding sphere
constexpr float kMaxDistance = 100.0f;
constexpr float kLightAzimuthStep = 15.0f;
constexpr float kLightElevationStep = 10.0f;
constexpr float kMaxLightElevation = 85.0f;

// Rounded to 1 / perUnit so printed values are short and parse back to the same float: dividing by an exact
// integer gives the float nearest to the decimal, where multiplying by 0.001f would not.
float quantize(float value, float perUnit) {
    return std::round(value * perUnit) / perUnit;
}

const ParamField& field(const char* name) {
    for (const ParamField& f : paramFields())
        if (std::strcmp(f.name, name) == 0) return f;
    throw Error(std::string("the viewer's key table names an unknown parameter '") + name + "'");
}

void nudge(Params& params, const ParamKey& key) {
    const ParamField& f = field(key.field);
    float* value = f.get(params);
    float next = key.multiply ? *value * key.amount : *value + key.amount;
    *value = std::clamp(quantize(next, 1000.0f), f.min, f.max);
}

// Shift+arrows turn the light about world +Y (left/right) and raise or lower it (up/down). Turning about +Y
// commutes with the camera's yaw, so "right" moves the light to the right whatever the view.
void moveLight(Params& params, float azimuthDegrees, float elevationDegrees) {
    Vec3& l = params.light;
    float length = std::sqrt(l.x * l.x + l.y * l.y + l.z * l.z);
    float azimuth = std::atan2(l.x, l.z) + azimuthDegrees * std::numbers::pi_v<float> / 180;
    float elevation = std::asin(std::clamp(l.y / length, -1.0f, 1.0f)) * 180 / std::numbers::pi_v<float>;
    elevation = std::clamp(elevation + elevationDegrees, -kMaxLightElevation, kMaxLightElevation);
    elevation *= std::numbers::pi_v<float> / 180;
    l = {quantize(std::cos(elevation) * std::sin(azimuth), 1000.0f), quantize(std::sin(elevation), 1000.0f),
         quantize(std::cos(elevation) * std::cos(azimuth), 1000.0f)};
}

std::string number(float value) {
    return tools::shortestDecimal(value);
}

// Yaw and pitch, in degrees, kept in [-180, 180] and short of the poles.
void orbit(raster::CameraSettings& camera, float yawDegrees, float pitchDegrees) {
    camera.yawDegrees = quantize(std::remainder(camera.yawDegrees + yawDegrees, 360.0f), 100.0f);
    camera.pitchDegrees =
        quantize(std::clamp(camera.pitchDegrees + pitchDegrees, -kMaxPitch, kMaxPitch), 100.0f);
}

// `steps` > 0 moves closer. The "fit" distance (0) becomes a number first, so zooming starts from the view.
void zoom(raster::CameraSettings& camera, float steps, float aspect) {
    float distance = camera.distance > 0 ? camera.distance : raster::fitDistance(camera.fovYDegrees, aspect);
    distance *= std::pow(kZoomPerStep, steps);
    camera.distance = quantize(std::clamp(distance, kMinDistance, kMaxDistance), 1000.0f);
}

// The keys that are not a ParamKey. True when the key did something.
bool applyKey(const KeyPress& press, float aspect, const ViewSettings& initial, ViewSettings& view,
              ControlResult& result) {
    Params& params = view.params;
    raster::CameraSettings& camera = view.camera;
    float arrowX = press.key == GLFW_KEY_LEFT ? -1.0f : press.key == GLFW_KEY_RIGHT ? 1.0f : 0.0f;
    float arrowY = press.key == GLFW_KEY_DOWN ? -1.0f : press.key == GLFW_KEY_UP ? 1.0f : 0.0f;
    if (arrowX != 0 || arrowY != 0) {
        if (press.shift) {
            moveLight(params, arrowX * kLightAzimuthStep, arrowY * kLightElevationStep);
            result.paramsChanged = true;
        } else { // as if dragging the model: right turns it to the right, up tips its top away
            orbit(camera, -arrowX * kArrowDegrees, -arrowY * kArrowDegrees);
            result.cameraChanged = true;
        }
        return true;
    }
    switch (press.key) {
    case GLFW_KEY_LEFT_BRACKET: // roll: the picture turns anticlockwise, ] clockwise; kept in [-180, 180]
    case GLFW_KEY_RIGHT_BRACKET:
        camera.rollDegrees = quantize(
            std::remainder(camera.rollDegrees +
                               (press.key == GLFW_KEY_RIGHT_BRACKET ? kArrowDegrees : -kArrowDegrees),
                           360.0f),
            100.0f);
        result.cameraChanged = true;
        return true;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD:
        zoom(camera, 1, aspect);
        result.cameraChanged = true;
        return true;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT:
        zoom(camera, -1, aspect);
        result.cameraChanged = true;
        return true;
    case GLFW_KEY_S:
        if (!press.shift)
            ++params.seed;
        else if (params.seed > 0)
            --params.seed;
        result.paramsChanged = true;
        return true;
    case GLFW_KEY_BACKSPACE:
        view = initial;
        result.paramsChanged = result.cameraChanged = true;
        return true;
    case GLFW_KEY_H:
        result.helpRequested = true;
        return true;
    case GLFW_KEY_F1:
        result.panelToggled = true;
        return true;
    case GLFW_KEY_ESCAPE:
    case GLFW_KEY_Q:
        result.quitRequested = true;
        return true;
    default:
        return false;
    }
}

} // namespace

ControlResult applyEvents(const InputEvents& events, float aspect, const ViewSettings& initial,
                          ViewSettings& view) {
    ControlResult result;
    if (events.dragX != 0 || events.dragY != 0) {
        orbit(view.camera, -float(events.dragX) * kDragDegreesPerPixel,
              float(events.dragY) * kDragDegreesPerPixel);
        result.cameraChanged = true;
    }
    if (events.scroll != 0) {
        zoom(view.camera, float(events.scroll), aspect);
        result.cameraChanged = true;
    }
    for (const KeyPress& press : events.keys) {
        const auto* paramKey = std::find_if(std::begin(kParamKeys), std::end(kParamKeys),
                                            [&](const ParamKey& k) { return k.key == press.key; });
        if (paramKey != std::end(kParamKeys)) {
            nudge(view.params, *paramKey);
            result.paramsChanged = true;
        } else {
            applyKey(press, aspect, initial, view, result);
        }
    }
    return result;
}

std::string helpText() {
    std::string text =
        "charcoal_viewer controls:\n"
        "  left-drag      orbit the camera (yaw, pitch)\n"
        "  arrows         orbit the camera by 5 degrees\n"
        "  [ / ]          roll the camera 5 degrees: the picture turns anticlockwise / clockwise\n"
        "  wheel, = / -   zoom (camera distance)\n";
    for (size_t i = 0; i + 1 < std::size(kParamKeys); i += 2) {
        const ParamKey& up = kParamKeys[i];
        const ParamKey& down = kParamKeys[i + 1];
        std::string keys = up.label;
        keys += " / ";
        keys += down.label;
        std::string change = up.multiply ? "x" : "+";
        change += number(up.amount);
        change += up.multiply ? " / x" : " / ";
        change += number(down.amount);
        text += "  " + keys + std::string(15 - keys.size(), ' ') + up.field + " " + change + "\n";
    }
    text +=
        "  S / Shift+S    seed + 1 / seed - 1 (new noise and paper)\n"
        "  Shift+arrows   move the light: left/right turn it about the up axis, up/down raise or lower it\n"
        "  Backspace      back to the view and parameters the viewer started with\n"
        "  H              this help, the current values and the command that draws this view offline\n"
        "  F1             hide or show the panel (it also has every parameter, presets and the command)\n"
        "  Esc / Q        quit\n";
    return text;
}

std::string paramsLine(const Params& params) {
    Params copy = params;
    std::string line;
    for (const ParamField& f : paramFields()) {
        const float* value = f.get(copy);
        line += std::string(line.empty() ? "" : "  ") + f.name + " ";
        for (int i = 0; i < f.components; ++i) {
            if (i) line += ','; // appended: GCC 12 warns falsely (-Wrestrict) about "," + string
            line += number(value[i]);
        }
    }
    for (const ParamChoice& c : paramChoices())
        line += std::string("  ") + c.name + " " + c.values[c.get(params)];
    return line + "  seed " + std::to_string(params.seed);
}

} // namespace charcoal::viewer
