#include "charcoal/params.h"

#include <array>
#include <cmath>
#include <sstream>

namespace charcoal {

namespace {

std::string formatNumber(float value) {
    std::ostringstream out;
    out << value;
    return out.str();
}

// The table every tool and test iterates: one row per field, ranges as documented in params.h.
const std::array<ParamField, 16> kFields{{
    {"light", "direction towards the light, G-buffer normal space (used without G-buffer intensity)", 3,
     -1e3f, 1e3f, 0.15f, [](Params& p) { return &p.light.x; }},
    {"ambient", "ambient term added to the Lambert intensity", 1, 0.0f, 1.0f, 0.05f,
     [](Params& p) { return &p.ambient; }},
    {"oversaturation", "factor on ambient + Lambert before saturation (closure)", 1, 0.1f, 4.0f, 0.1f,
     [](Params& p) { return &p.oversaturation; }},
    {"alpha", "contrast-enhancement exponent y = x^alpha", 1, 0.1f, 8.0f, 0.1f,
     [](Params& p) { return &p.alpha; }},
    {"ratio", "smudge: 0 sharp enhanced intensity, 1 only the noise texture", 1, 0.0f, 1.0f, 0.05f,
     [](Params& p) { return &p.ratio; }},
    {"u-scale", "classic: scale of the random u offset into the contrast-enhanced noise", 1, 0.0f, 1.0f,
     0.02f, [](Params& p) { return &p.uScale; }, kAffectsClassic},
    {"v-scale", "classic: scale of the random v offset into the contrast-enhanced noise", 1, 0.0f, 1.0f,
     0.02f, [](Params& p) { return &p.vScale; }, kAffectsClassic},
    {"grain-scale", "noise repeats per unit of surface UV (classic: the grain's size on the surface)", 1,
     0.01f, 1024.0f, 0.5f, [](Params& p) { return &p.grainScale; }},
    {"grain-size", "coherent: grain wavelength on screen, in pixels of a 1080-line image", 1, 0.5f, 16.0f,
     0.5f, [](Params& p) { return &p.grainSize; }, kAffectsCoherent},
    {"tooth", "coherent: how much the paper's tooth decides where the ink lands, 0 to 1", 1, 0.0f, 1.0f, 0.1f,
     [](Params& p) { return &p.tooth; }, kAffectsCoherent},
    {"abstraction",
     "coherent: tone abstraction, the edge-aware blur of the shading, sigma in pixels of a 1080-line image "
     "(0: off)",
     1, 0.0f, 32.0f, 2.0f, [](Params& p) { return &p.abstraction; }, kAffectsCoherent},
    {"paper-scale", "paper tiles over the image height (paper grain size)", 1, 0.05f, 64.0f, 0.25f,
     [](Params& p) { return &p.paperScale; }},
    {"paper-light", "direction towards the light in paper space (x right, y up, z out of the page)", 3, -1e3f,
     1e3f, 0.4f, [](Params& p) { return &p.paperLight.x; }},
    {"paper-relief", "height of the paper's relief: 0 flat page, 1 as generated", 1, 0.0f, 4.0f, 0.2f,
     [](Params& p) { return &p.paperRelief; }},
    {"ink-color", "display-referred sRGB colour of full charcoal", 3, 0.0f, 1.0f, 0.05f,
     [](Params& p) { return &p.inkColor.x; }},
    {"paper-color", "display-referred sRGB colour of bare paper", 3, 0.0f, 1.0f, 0.05f,
     [](Params& p) { return &p.paperColor.x; }},
}};

constexpr const char* kGrainModels[] = {"coherent", "classic"};
constexpr const char* kDebugViews[] = {"none",  "intensity",    "enhanced", "grain",  "smudged",
                                       "paper", "paper-height", "coverage", "normal", "anchor"};

constexpr const char* kMedia[] = {"dark", "light"};
constexpr const char* kPaperPatterns[] = {"wove", "laid"};

const std::array<ParamChoice, 4> kChoices{{
    {"grain",
     "grain model: coherent (on the surface, constant on screen, nested by tone) or classic (the article's)",
     kGrainModels, [](const Params& p) { return uint32_t(p.grain); },
     [](Params& p, uint32_t value) { p.grain = GrainModel(value); }},
    {"debug-view",
     "draw one stage instead of the drawing (docs/figures.md): intensity, enhanced, grain, smudged, "
     "paper, paper-height, coverage, normal, anchor",
     kDebugViews, [](const Params& p) { return uint32_t(p.debugView); },
     [](Params& p, uint32_t value) { p.debugView = DebugView(value); }},
    {"medium",
     "dark: laid in the shadows, the light left as paper (charcoal); light: laid where the light falls, the "
     "shadows left as paper (white chalk on toned paper, with --ink-color lighter than --paper-color)",
     kMedia, [](const Params& p) { return uint32_t(p.medium); },
     [](Params& p, uint32_t value) { p.medium = Medium(value); }},
    {"paper-pattern",
     "the paper's make: wove (an even tooth) or laid (the fine parallel ribs and chain lines of Ingres "
     "paper, "
     "which streak the charcoal)",
     kPaperPatterns, [](const Params& p) { return uint32_t(p.paperPattern); },
     [](Params& p, uint32_t value) { p.paperPattern = PaperPattern(value); }},
}};

float length(const Vec3& v) {
    return std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
}

} // namespace

std::span<const ParamField> paramFields() {
    return kFields;
}

std::span<const ParamChoice> paramChoices() {
    return kChoices;
}

std::string validateParams(const Params& params) {
    Params copy = params;
    for (const ParamField& field : kFields) {
        const float* values = field.get(copy);
        for (int i = 0; i < field.components; ++i) {
            float value = values[i];
            if (!std::isfinite(value) || value < field.min || value > field.max) {
                std::string name = field.name;
                if (field.components == 3) name += std::string(".") + "xyz"[i];
                return name + " = " + formatNumber(value) + " is out of range [" + formatNumber(field.min) +
                       ", " + formatNumber(field.max) + "]";
            }
        }
    }
    for (const ParamChoice& choice : kChoices)
        if (choice.get(params) >= choice.values.size())
            return std::string(choice.name) + " = " + std::to_string(choice.get(params)) +
                   " is not one of its " + std::to_string(choice.values.size()) + " values";
    if (uint32_t(params.layer) > uint32_t(OutputLayer::InkLinear))
        return "layer = " + std::to_string(uint32_t(params.layer)) + " is not one of its 3 values";
    if (length(params.light) < 1e-6f) return "light = 0,0,0 has no direction: give a non-zero vector";
    // The flat page's shade is the paper light's normalised z, and bare paper is divided by it: at least
    // 1e-3 (a light 0.06 degrees above the page) keeps that factor finite.
    if (!(params.paperLight.z / length(params.paperLight) >= 1e-3f))
        return "paper-light = " + formatNumber(params.paperLight.x) + "," +
               formatNumber(params.paperLight.y) + "," + formatNumber(params.paperLight.z) +
               ": z must be > 0 and at least a thousandth of the vector's length: the light must shine onto "
               "the page";
    return {};
}

} // namespace charcoal
