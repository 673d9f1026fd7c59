// charcoal/params.h — every artistic parameter of the charcoal pass, with the article's values as defaults.
//
// The pass follows Majumder & Gopi, "Hardware Accelerated Real-Time Charcoal Rendering" (NPAR 2002), as
// described by Nuebel. Per covered pixel:
//   I   = saturate((ambient + lambert) * oversaturation)     lambert: the G-buffer's, or saturate(dot(N, L))
//   I   = abstract(I)                                         coherent: edge-aware blur (abstraction, below)
//   E   = pow(I, alpha)                                       the contrast-enhancement operator OP
//   g   = grain(E)                                            the grain tone, by GrainModel (below)
//   c   = mix(E, g, ratio)                                    the smudge
//   c  *= saturate(dot(paperLight, paperNormal(screenUV)))    the screen-space paper bump (relief-scaled)
// and uncovered pixels are the bare, bumped paper. The tone c is mapped to colour as mix(ink, paper, c).
//
// grain(E), GrainModel::Classic (the article's, step by step):
//   rnd = randomNoise(uv * grainScale)                        uv: the surface UV stored in the G-buffer
//   g   = contrastNoise(rnd.x * uScale, E + rnd.y * vScale)   the noise texture built with the same OP
// grain(E), GrainModel::Coherent (the default; docs/grain.md):
//   u   = Phi(noise octaves at the surface UV, blended by the UV's screen footprint)   uniform in [0, 1]
//   g   = smoothstep(ink(E) - s, ink(E) + s, u)               ink(E): the classic grain's mean ink at E
// so the grain stays on the surface, keeps grainSize on screen at any distance, and a darker tone only adds
// grains to the lighter tone's (nested, as tonal art maps are).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace charcoal {

struct Vec2 {
    float x, y;
    friend bool operator==(const Vec2&, const Vec2&) = default;
};

struct Vec3 {
    float x, y, z;
    friend bool operator==(const Vec3&, const Vec3&) = default;
};

// How the grain is made (the formulas above).
enum class GrainModel : uint32_t {
    Coherent, // on the surface, constant size on screen, nested by tone: holds still under motion and light
    Classic,  // the article's exactly: random offsets into the rows of the contrast-enhanced noise
};

// Where the key's white and black points come from (Params::key).
enum class KeyMode : uint32_t {
    Auto,   // from the frame: percentiles of its covered pixels' intensity
    Manual, // Params::whitePoint and blackPoint
};

// What is drawn with: the tone decides where the medium is laid.
enum class Medium : uint32_t {
    Dark,  // charcoal, graphite, conté: laid in the shadows, the light left as bare paper (the article)
    Light, // white chalk on toned paper: laid where the light falls, the shadows left as bare paper
};

// The paper's make, as papermakers name it: what its relief is, and so where the ink catches first.
enum class PaperPattern : uint32_t {
    Wove, // an even felt of fibres and tooth, no direction (drawing cartridge, most charcoal papers)
    Laid, // wove with the fine parallel ribs of a laid mould across the page (one every 8 texels of the
          // paper tile) and its chain lines down it (every 128): Ingres papers, whose ribs streak the
          // charcoal
};

// The picture record() draws: the drawing, or one of its stages (docs/figures.md). The stages show what the
// article's figures show, and let an integrator check the G-buffer it hands over.
enum class DebugView : uint32_t {
    None,        // the charcoal drawing
    Intensity,   // (ambient + Lambert) * oversaturation, saturated: the article's figure 2.10.1
    Enhanced,    // the contrast-enhanced intensity: figure 2.10.2
    Grain,       // the grain tone alone: figure 2.10.5, "index-textured"
    Smudged,     // the smudge of intensity and grain, before the paper: figure 2.10.7
    Paper,       // the paper's shade
    PaperHeight, // the paper's height, where the coherent grain's ink catches first
    Coverage,    // the G-buffer's coverage
    Normal,      // the decoded unit normal, n * 0.5 + 0.5
    Anchor,      // the grain's anchor: fract of the UV (of the position's x and y)
    Lines,       // the lines alone, on white (coherent)
    Marks,       // the marks alone, before the smudge (coherent)
    Ground,      // the figure and ground: the subject white, the ground grey (coherent)
};

// What record() writes: the drawing, or its ink alone with alpha for a compositor to lay over a plate or
// another paper (docs/composite.md, "Ink layer"). The paper's tooth still decides where the ink lands; the
// paper's colour and its bump's shade are left out, so the ink over the bare paper (the drawing where
// nothing is covered) is the drawing. The two ink layers differ in the space the over is exact in:
//   Ink        alpha = 1 - tone, colour straight (the ink colour, as PNG stores it): the over is exact on
//              display-referred values (sRGB-encoded, as image editors blend a PNG)
//   InkLinear  colour premultiplied (as EXR stores it), alpha chosen so the over on linear values (as EXR
//              compositors blend) gives the drawing's linear value: exact for neutral ink and paper, exact
//              in luminance otherwise
// Ignored by the debug views.
enum class OutputLayer : uint32_t { Drawing, Ink, InkLinear };

// The article's page: black charcoal on white paper, as Majumder and Gopi's figures are printed.
inline constexpr Vec3 kArticleInkColor{0.0f, 0.0f, 0.0f};
inline constexpr Vec3 kArticlePaperColor{1.0f, 1.0f, 1.0f};

struct Params {
    // Direction towards the light, in world space (for view-space normals the pass turns it into view space
    // with GBufferInput::worldToView). Any non-zero length; normalized by the pass. Used when the G-buffer
    // carries no intensity.
    Vec3 light{-1.0f, 0.6f, 0.6f};
    // Ambient term added to the Lambert intensity before oversaturation. Range [0, 1].
    float ambient = 0.1f;
    // Factor applied to ambient + Lambert before saturation; > 1 whitens the lit side (the closure effect).
    // Range [0.1, 4]. The article uses 1.5.
    float oversaturation = 1.5f;
    // Exponent of the contrast-enhancement operator y = x^alpha, applied to the intensity and used to build
    // the contrast-enhanced noise texture. Range [0.1, 8]. The article shows 0.5, 1.5 and 4.5.
    float alpha = 2.0f;
    // Smudge: 0 keeps the sharp enhanced intensity, 1 takes only the noise texture. Range [0, 1]; the
    // article's figures use 0.6 and 0.4.
    float ratio = 0.6f;
    // Scales of the random offsets into the contrast-enhanced noise texture (the article's 0.05): small
    // values keep neighbouring lookups close so mipmapping does not band. Range [0, 1] each. Classic only:
    // the coherent grain fades to bare paper over the last 0.05 of tone, as the classic lookups with the
    // default vScale run past the white end of the texture.
    float uScale = 0.05f;
    float vScale = 0.05f;
    // How many times the noise repeats per unit of surface UV. Classic: the size of the grain on the surface.
    // Coherent: only which grains (the size on screen is grainSize). Range [0.01, 1024].
    float grainScale = 1.0f;
    // The grain model; Classic reproduces the article's figures and the project's first goldens.
    GrainModel grain = GrainModel::Coherent;
    // Coherent: the grain's wavelength on screen (its dominant spacing), in pixels of a 1080-line image; it
    // scales with the output's height, as the paper does. Range [0.5, 16].
    float grainSize = 3.5f;
    // Coherent: how much the paper's tooth decides where the ink lands, 0 (the surface's grain alone) to 1
    // (the page's height alone): charcoal catches on the ridges first. Range [0, 1].
    float tooth = 0.35f;
    // Coherent: tone abstraction, the shading simplified the way an artist draws the form and not every
    // ripple of the mesh: the intensity I blurred across the surface, edge-aware (not across silhouettes,
    // nor across a large step of tone such as a cast shadow's). The blur's Gaussian sigma, in pixels of a
    // 1080-line image (it scales with the output, as grainSize does); 0 draws the shading as lit, exactly.
    // Range [0, 32].
    float abstraction = 8.0f;
    // --- The key (docs/drawing.md, "The key"): the intensity brought into the drawable range. ---
    // Stops applied to the G-buffer's intensity before anything else (every model): +1 doubles it.
    // Range [-16, 16].
    float exposure = 0.0f;
    // Coherent: the key from the frame itself (KeyMode::Auto: the white point at a high percentile of the
    // covered pixels' intensity, the black point at a low one, computed on the GPU every frame) or from
    // whitePoint and blackPoint below (Manual).
    KeyMode key = KeyMode::Auto;
    // Coherent, manual key: the intensity (after exposure) drawn as full light, and as full dark. A
    // scene-linear beauty's luminance, an engine's lighting or Lambert: whatever unit the G-buffer holds.
    // whitePoint range [1e-4, 65504], blackPoint [0, 65504), below the white point.
    float whitePoint = 1.0f;
    float blackPoint = 0.0f;
    // Coherent: the value curve between them, value = x^(1/keyGamma): 1 draws the intensity's linear
    // steps, 2.2 a scene-linear render's mid-grey near the middle of the scale as a display shows it.
    // Range [0.25, 4].
    float keyGamma = 2.2f;
    // Coherent, with the frame's own key (KeyMode::Auto): how much a form shadow - a surface turned from
    // the light the key finds in the frame - is held at a half-tone, darkest at the terminator and lighter
    // where the ground's reflected light would reach, while a cast shadow keeps its dark (docs/drawing.md,
    // "The key"). 0: every shadow as dark as it is keyed. Range [0, 1].
    float formShadows = 1.0f;
    // --- The lines (docs/drawing.md, "Lines"): contours and creases from the G-buffer's geometry. ---
    // Coherent: the lines' darkness, 0 (none) to 2; 1 draws a contour in shadow in full ink.
    float lineWeight = 1.0f;
    // Coherent: the lines' width in the darks, pixels of a 1080-line image (at least 2 output pixels); from
    // the half-tone toward the light a line thins to its one-pixel core. Range [0.5, 16].
    float lineWidth = 6.0f;
    // Coherent: how much the lines break up toward the light, 0 (unbroken) to 1 (lost in the lights but
    // at silhouettes).
    float lineBreaks = 0.6f;
    // Coherent: how far a line strays from the geometry's edge, pixels of a 1080-line image. Range [0, 8].
    float lineWobble = 1.0f;
    // Coherent: the creases' weight (the normal turning by more than 40 degrees) beside a contour's, 0 to 1.
    float creases = 0.8f;
    // --- The marks (docs/drawing.md, "Marks"): the tone laid in strokes with a direction. ---
    // Coherent: how much of the tone is laid in marks, 0 (the coherent grain alone, isotropic) to 1.
    float marks = 1.0f;
    // Coherent: the strokes' angle on screen, degrees counter-clockwise from the right (45: a right hand's
    // hatching, lower left to upper right); darker tones add strokes turned from it. Range [-180, 180].
    float strokeAngle = 45.0f;
    // Coherent: how far each patch of strokes turns from that angle, degrees either way. Range [0, 30].
    float strokeJitter = 12.0f;
    // Coherent: the strokes' spacing across, and their length, pixels of a 1080-line image. Spacing range
    // [2, 32], length [4, 128].
    float strokeSpacing = 10.0f;
    float strokeLength = 80.0f;
    // Coherent: how much the strokes turn from the hand's angle to follow the form (along the tone's
    // isophotes, wrapping round it), 0 to 1.
    float strokeFollow = 0.8f;
    // Coherent: how much the ground's strokes run with its planes instead of the hand's angle, 0 to 1: into
    // a floor's perspective, level along a side wall into the distance, at the hand's angle on a wall facing
    // the view; found in the view depth (a plane's inverse depth is linear on screen). 1 by default (blind
    // panels 33 and 34, docs/drawing.md).
    float strokePlanes = 1.0f;
    // Coherent: how much the subject's strokes wrap round its forms instead, 0 to 1: cross-contours, the
    // lines where the surface meets a stack of parallel planes (level ones, tilted as to a view from a
    // little above), so they curve round a sphere and ring a cylinder; where they wrap they no longer turn
    // with the isophotes (strokeFollow). Found in the view depth; nothing without one. 0 by default (blind
    // panels 43 to 50, docs/drawing.md: level with the default on the still life, behind it on a lumpy
    // figure, whose bumps the level sections cut across).
    float strokeWrap = 0.0f;
    // --- Figure and ground (docs/drawing.md, "Figure and ground"). ---
    // Coherent: how much lighter the ground is drawn (the G-buffer's ground mask, or what is out of focus),
    // 0 to 1; its lines and marks are also looser.
    float groundLift = 0.45f;
    // Coherent: how dark the ground's lights are drawn, 0 (bare paper) to 1: the wall and the floor as a
    // toned page, charcoal rubbed in and lightly hatched, which the subject's lit side stands out against
    // as a draughtsman tones a background; the ground's darks (a cast shadow) stay as dark as they are.
    float groundTone = 0.2f;
    // Coherent: the subject's view depth, in the G-buffer's depth unit; 0: the depth at the frame's centre.
    // Used without a ground mask. Range [0, 1e9].
    float focus = 0.0f;
    // Coherent: how far from the focus the subject reaches, in stops of depth (ground from twice that).
    // Range [0.05, 8].
    float focusRange = 0.6f;
    // Coherent: how far in from the frame's edges the ground is left unfinished, 0 (drawn to the edges) to
    // 2: past a ragged oval of the frame the ground's wash, marks and lines fade to the bare page, its
    // strokes thinning out one by one, as a study is left unfinished toward its margins; the subject is
    // drawn to the edge. The oval is the page's: it stays put as the scene moves under it; its edge is streaked
    // along the strokes. 1 by default (blind panels 22 and 23, docs/drawing.md). Range [0, 2].
    float vignette = 1.0f;
    // Coherent: how dark the contact accents are, 0 (none) to 3: where an object stands on the ground or on
    // another (a box on the floor, a head on its neck) the passage's darkest dark, softening away from the
    // contact, found in the view depth's hollows (shaders/contact.glsl); a crease of the ground alone (the
    // floor meeting the wall) takes none. Drawn with the tone abstraction (Params::abstraction > 0) and a
    // view depth. 1 by default (blind panel 29, docs/drawing.md). Range [0, 3].
    float contact = 1.0f;
    // Coherent, with the frame's own key (KeyMode::Auto): how dark the shadow an artist sets under an object
    // drawn standing on bare paper, 0 (none) to 2: where the frame is a subject on the page (not a floor or a
    // wall filling it, nor a figure the frame's bottom cuts), the paper beneath it takes a flattened pool of
    // tone as wide as the subject, offset away from its lit side and darkest against its base, laid in the
    // ground's loose marks, so it stands on a ground instead of floating in the white (the key finds the
    // subject: shaders/tone_key.frag; figure_ground.glsl draws it). 1 by default (blind panel 52,
    // docs/drawing.md). Range [0, 2].
    float groundShadow = 1.0f;
    // What to draw: the drawing, or one of its stages.
    DebugView debugView = DebugView::None;
    // The drawing, or its ink alone (OutputLayer above). Not a look: presets and sweeps leave it alone.
    OutputLayer layer = OutputLayer::Drawing;
    // How many times the paper texture repeats over the image height (square tiles): the size of the paper
    // grain relative to the picture, independent of the output resolution. Range [0.05, 64].
    float paperScale = 1.5f;
    // Direction towards the light in paper space (x right, y up, z out of the page). z must be > 0; any
    // length; normalized by the pass. Tilting it away from z deepens the paper's relief.
    Vec3 paperLight{-0.2f, 0.25f, 1.0f};
    // Height of the paper's relief: 0 is a flat page, 1 the generated fibre/grain normals as they are.
    // Range [0, 4].
    float paperRelief = 0.6f;
    // Coherent: how much of the relief's light and shade shows on the page, 0 (flat, in exactly the paper
    // colour: the tooth shows only where the medium skips it) to 1 (the article's embossed page). Half by
    // default: the lights the drawing leaves are paper with its grain, not a whiter cut-out (blind panel
    // 19, docs/drawing.md).
    float paperEmboss = 0.5f;
    // The paper's make: an even wove page, or a laid one whose ribs the charcoal catches on (PaperPattern).
    PaperPattern paperPattern = PaperPattern::Wove;
    // Colours of full charcoal (tone 0) and of bare paper (tone 1), display-referred sRGB in [0, 1]. The
    // paper's relief shades the paper, not the medium laid over it: colour = mix(inkColor, paperColor *
    // paperShade, tone). Black charcoal on a cream sheet by default: the same drawing on a white page was
    // never ranked first in blind panel 61's 18 rankings, and below both tinted sheets in 15 ("stark white
    // makes it look more processed", docs/drawing.md); the article's black on white
    // (kArticleInkColor, kArticlePaperColor) gives its output exactly, and is what the command line's
    // --grain classic draws unless a colour is given.
    Vec3 inkColor{0.0f, 0.0f, 0.0f};
    Vec3 paperColor{0.95f, 0.93f, 0.87f};
    // A dark medium on light paper, or a light one (inkColor lighter than paperColor) on toned paper.
    Medium medium = Medium::Dark;
    // Seed of the generated noise and paper textures. Same seed and parameters: same image, bit for bit,
    // on the same driver.
    uint32_t seed = 1;

    friend bool operator==(const Params&, const Params&) = default;
};

// Which grain models a field changes the picture of (ParamField::models).
inline constexpr uint32_t kAffectsClassic = 1u << uint32_t(GrainModel::Classic);
inline constexpr uint32_t kAffectsCoherent = 1u << uint32_t(GrainModel::Coherent);
inline constexpr uint32_t kAffectsAll = kAffectsClassic | kAffectsCoherent;

// Describes one adjustable field of Params, for command lines, tools and tests that treat them uniformly.
struct ParamField {
    const char* name;              // flag-style name: "oversaturation", "u-scale", "paper-light"
    const char* description;       // one line
    int components;                // 1 for a float, 3 for a Vec3
    float min, max;                // valid range of each component
    float step;                    // a small change that must visibly change the image (sensitivity tests)
    float* (*get)(Params&);        // address of the first component
    uint32_t models = kAffectsAll; // the grain models whose picture it changes
};

// The float and Vec3 fields of Params (all but the choices and the seed), in declaration order.
std::span<const ParamField> paramFields();

// One field of Params that takes one of a few named values (the grain model).
struct ParamChoice {
    const char* name;                    // flag-style name: "grain"
    const char* description;             // one line
    std::span<const char* const> values; // the names, in the enum's order; the first is the default
    uint32_t (*get)(const Params&);
    void (*set)(Params&, uint32_t);
};

std::span<const ParamChoice> paramChoices();

// Empty when every field is in range; else one message naming the first bad field, its value and its
// range, e.g. "ratio = 1.2 is out of range [0, 1]".
std::string validateParams(const Params& params);

} // namespace charcoal
