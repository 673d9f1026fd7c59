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
const std::array<ParamField, 42> kFields{{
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
    {"exposure", "stops applied to the G-buffer's intensity first (+1 doubles it)", 1, -16.0f, 16.0f, 0.25f,
     [](Params& p) { return &p.exposure; }},
    {"white-point", "coherent, --key manual: the intensity (after exposure) drawn as full light", 1, 1e-4f,
     65504.0f, 0.1f, [](Params& p) { return &p.whitePoint; }, kAffectsCoherent},
    {"black-point", "coherent, --key manual: the intensity (after exposure) drawn as full dark", 1, 0.0f,
     65504.0f, 0.05f, [](Params& p) { return &p.blackPoint; }, kAffectsCoherent},
    {"key-gamma", "coherent: the value curve between the key's points, value = x^(1/gamma)", 1, 0.25f, 4.0f,
     0.25f, [](Params& p) { return &p.keyGamma; }, kAffectsCoherent},
    {"form-shadows",
     "coherent, automatic key: how much a form shadow is held at a half-tone while cast shadows keep their "
     "dark, 0 to 1",
     1, 0.0f, 1.0f, 0.25f, [](Params& p) { return &p.formShadows; }, kAffectsCoherent},
    {"line-weight", "coherent: the lines' darkness (0: no lines, 1: a contour in shadow in full ink)", 1,
     0.0f, 2.0f, 0.2f, [](Params& p) { return &p.lineWeight; }, kAffectsCoherent},
    {"line-width", "coherent: the lines' width in the darks, pixels of a 1080-line image", 1, 0.5f, 16.0f,
     1.0f, [](Params& p) { return &p.lineWidth; }, kAffectsCoherent},
    {"line-breaks", "coherent: how much the lines break up toward the light, 0 to 1", 1, 0.0f, 1.0f, 0.2f,
     [](Params& p) { return &p.lineBreaks; }, kAffectsCoherent},
    {"line-wobble", "coherent: how far a line strays from the edge, pixels of a 1080-line image", 1, 0.0f,
     8.0f, 1.0f, [](Params& p) { return &p.lineWobble; }, kAffectsCoherent},
    {"creases", "coherent: the creases' weight beside the contours', 0 to 1", 1, 0.0f, 1.0f, 0.2f,
     [](Params& p) { return &p.creases; }, kAffectsCoherent},
    {"marks", "coherent: how much of the tone is laid in directional marks (0: the isotropic grain)", 1, 0.0f,
     1.0f, 0.2f, [](Params& p) { return &p.marks; }, kAffectsCoherent},
    {"stroke-angle", "coherent: the strokes' angle on screen, degrees counter-clockwise from the right", 1,
     -180.0f, 180.0f, 15.0f, [](Params& p) { return &p.strokeAngle; }, kAffectsCoherent},
    {"stroke-jitter", "coherent: how far each patch of strokes turns from the angle, degrees either way", 1,
     0.0f, 30.0f, 5.0f, [](Params& p) { return &p.strokeJitter; }, kAffectsCoherent},
    {"stroke-spacing", "coherent: the strokes' spacing, pixels of a 1080-line image", 1, 2.0f, 32.0f, 1.0f,
     [](Params& p) { return &p.strokeSpacing; }, kAffectsCoherent},
    {"stroke-length", "coherent: the strokes' length, pixels of a 1080-line image", 1, 4.0f, 128.0f, 6.0f,
     [](Params& p) { return &p.strokeLength; }, kAffectsCoherent},
    {"stroke-follow", "coherent: how much the strokes follow the form instead of the hand's angle, 0 to 1", 1,
     0.0f, 1.0f, 0.25f, [](Params& p) { return &p.strokeFollow; }, kAffectsCoherent},
    {"stroke-planes", "coherent: how much the ground's strokes run with its planes' perspective, 0 to 1", 1,
     0.0f, 1.0f, 0.25f, [](Params& p) { return &p.strokePlanes; }, kAffectsCoherent},
    {"stroke-wrap", "coherent: how much the subject's strokes wrap round its forms (cross-contours), 0 to 1",
     1, 0.0f, 1.0f, 0.25f, [](Params& p) { return &p.strokeWrap; }, kAffectsCoherent},
    {"ground-lift", "coherent: how much lighter and looser the ground is drawn, 0 to 1", 1, 0.0f, 1.0f, 0.1f,
     [](Params& p) { return &p.groundLift; }, kAffectsCoherent},
    {"ground-tone",
     "coherent: how dark the ground's lights are drawn (a toned page behind the subject), 0 to 1", 1, 0.0f,
     1.0f, 0.05f, [](Params& p) { return &p.groundTone; }, kAffectsCoherent},
    {"focus", "coherent: the subject's view depth without a ground mask (0: the frame centre's)", 1, 0.0f,
     1e9f, 0.5f, [](Params& p) { return &p.focus; }, kAffectsCoherent},
    {"focus-range", "coherent: how far from the focus the subject reaches, stops of depth", 1, 0.05f, 8.0f,
     0.2f, [](Params& p) { return &p.focusRange; }, kAffectsCoherent},
    {"vignette",
     "coherent: how far in from the frame's edges the ground is left unfinished, 0 (drawn to the edges) to 2",
     1, 0.0f, 2.0f, 0.25f, [](Params& p) { return &p.vignette; }, kAffectsCoherent},
    {"contact",
     "coherent: how dark the accents are where an object meets the ground or another object, 0 (none) to 3",
     1, 0.0f, 3.0f, 0.5f, [](Params& p) { return &p.contact; }, kAffectsCoherent},
    {"ground-shadow",
     "coherent, automatic key: how dark the shadow set under an object standing on bare paper, 0 (none) to 2",
     1, 0.0f, 2.0f, 0.25f, [](Params& p) { return &p.groundShadow; }, kAffectsCoherent},
    {"paper-scale", "paper tiles over the image height (paper grain size)", 1, 0.05f, 64.0f, 0.25f,
     [](Params& p) { return &p.paperScale; }},
    {"paper-light",
     "direction towards the light in paper space (x right, y up, z out of the page), lighting the relief "
     "(coherent: shown with --paper-emboss)",
     3, -1e3f, 1e3f, 0.4f, [](Params& p) { return &p.paperLight.x; }},
    {"paper-relief",
     "height of the paper's lit relief: 0 flat page, 1 as generated (coherent: shown with --paper-emboss; "
     "the "
     "tooth is the relief's own shape at any height)",
     1, 0.0f, 4.0f, 0.2f, [](Params& p) { return &p.paperRelief; }},
    {"paper-emboss", "coherent: how much of the relief's light and shade shows on the page (0: flat)", 1,
     0.0f, 1.0f, 0.2f, [](Params& p) { return &p.paperEmboss; }, kAffectsCoherent},
    {"ink-color", "display-referred sRGB colour of full charcoal", 3, 0.0f, 1.0f, 0.05f,
     [](Params& p) { return &p.inkColor.x; }},
    {"paper-color",
     "display-referred sRGB colour of bare paper: a cream sheet (with --grain classic and neither colour "
     "given, the article's white)",
     3, 0.0f, 1.0f, 0.05f, [](Params& p) { return &p.paperColor.x; }},
}};

constexpr const char* kGrainModels[] = {"coherent", "classic"};
constexpr const char* kDebugViews[] = {"none",  "intensity",    "enhanced", "grain",  "smudged",
                                       "paper", "paper-height", "coverage", "normal", "anchor",
                                       "lines", "marks",        "ground"};
constexpr const char* kKeyModes[] = {"auto", "manual"};

constexpr const char* kMedia[] = {"dark", "light"};
constexpr const char* kPaperPatterns[] = {"wove", "laid"};

const std::array<ParamChoice, 5> kChoices{{
    {"grain",
     "grain model: coherent (on the surface, constant on screen, nested by tone) or classic (the article's)",
     kGrainModels, [](const Params& p) { return uint32_t(p.grain); },
     [](Params& p, uint32_t value) { p.grain = GrainModel(value); }},
    {"key",
     "coherent: where the key's white and black points come from: auto (percentiles of the frame's "
     "intensity) or "
     "manual (--white-point, --black-point)",
     kKeyModes, [](const Params& p) { return uint32_t(p.key); },
     [](Params& p, uint32_t value) { p.key = KeyMode(value); }},
    {"debug-view",
     "draw one stage instead of the drawing (docs/figures.md): intensity, enhanced, grain, smudged, "
     "paper, paper-height, coverage, normal, anchor, lines, marks, ground",
     kDebugViews, [](const Params& p) { return uint32_t(p.debugView); },
     [](Params& p, uint32_t value) { p.debugView = DebugView(value); }},
    {"medium",
     "dark: laid in the shadows, the light left as paper (charcoal); light: laid where the light falls, the "
     "shadows left as paper (white chalk on toned paper: with neither --ink-color nor --paper-color given, "
     "chalk white on blue-grey)",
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
    if (!(params.blackPoint < params.whitePoint))
        return "black-point = " + formatNumber(params.blackPoint) +
               " is not below white-point = " + formatNumber(params.whitePoint) +
               ": the key needs full dark below full light";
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
