// Figure and ground (Params::groundLift, focus, focusRange; docs/drawing.md, "Figure and ground"): an
// artist draws the subject and lets the ground go - the floor, the wall, the distance lighter and looser,
// so a full frame is not one even texture. How much a pixel is ground, 0 (subject) to 1:
//   * the G-buffer's ground mask where it has one (the offline path makes it from object IDs: the objects
//     that fill the frame's edges, or those named; an engine writes its own);
//   * else, with a view depth, its distance from the focus in stops: the subject within focusRange of it,
//     the ground from twice as far; the focus is Params::focus, or the depth at the frame's centre, where
//     a picture's subject is framed (the median of three taps, so a thin object there does not decide it);
//   * else none: everything is subject.
//
// The finish (Params::vignette): a study is left unfinished toward its margins. Past a ragged oval of the
// frame the ground's lines fade to the bare page and its strokes end one by one, each at its own place
// (marks.glsl), the rubbed tone between them fading first and past the edge left only under the strokes
// that reach there (drawOverTone in charcoal.frag); the subject is drawn to the edge. Every
// judge of blind panel 22 put the ground drawn edge to edge last, below all three finishes tried: "evenly
// complete from edge to edge, and that is the surest sign of a filter" (docs/drawing.md).
// Needs: gbuffer_decode.glsl, hash.glsl, drawing, pc.
float medianOf3(float a, float b, float c) {
    return max(min(a, b), min(max(a, b), c));
}

float focusDepth() {
    if (drawing.ground.y > 0.0) return drawing.ground.y;
    ivec2 centre = ivec2(pc.frame.yz) / 2;
    int dx = int(pc.frame.y) / 12;
    return medianOf3(decodeViewDepth(centre - ivec2(dx, 0)), decodeViewDepth(centre),
                     decodeViewDepth(centre + ivec2(dx, 0)));
}

// How far past the finish a point of the frame is (`at` in pixels from the frame's corner): > 0 past it, in
// units of the frame's half-size; -1 everywhere without one. The oval is a superellipse of power 3, so it
// keeps to the frame's shape, at 1.5 - 0.65 vignette from the centre (0.85 by default), its edge moved by
// kFinishRagged of two value noises: a round one 0.18 of the frame's height across, and one streaked along
// the hand's strokes (0.3 of the height long, 0.03 wide), so the wash ends as if laid with the side of the
// stick, stroke by stroke, not in an airbrushed halo (blind panel 23, docs/drawing.md: first in all six
// rankings against the round edge alone). How far the strokes reach past the edge varies along it, from
// kFinishStreaksLeast to kFinishStreaksMost of their reach by a third, slow noise (0.35 of the height
// across): some stretches end in long strokes, others nearly smooth, not one fringe of like tufts all
// round (blind panel 28: first in five of six rankings). It is the page's, not the surface's: it stays on
// the page as the scene moves under it, as the paper's tooth does.
const float kFinishRagged = 0.25;
const float kFinishStreaksLeast = 0.2, kFinishStreaksMost = 2.0;
// The wash between the strokes fades out over kFinishFade inside the edge. The strokes end from
// kFinishStrokesFrom inside it to kFinishStrokesTo past it: each where the share of them still drawn falls
// below its own draw, lifted over kFinishTaper of that share, so the edge is their ends, ragged stroke by
// stroke (blind panel 55, docs/drawing.md: on the two scenes with a finish, both versions of it ranked above
// the feathered one in all twelve rankings, the one shipped at 6.04 against 5.13). Until then a stroke was
// kept or dropped whole by where its patch's centre lay, from 0.12 inside the edge to 0.08 past it, over a
// wash feathered to the page: "a blurred, cloud-like blob", "an airbrushed halo with no stroke ends".
const float kFinishFade = 0.12;
const float kFinishStrokesFrom = -0.08, kFinishStrokesTo = 0.12, kFinishTaper = 0.1;
float pastTheFinish(vec2 at) {
    if (drawing.page.w <= 0.0) return -1.0;
    vec2 size = vec2(pc.frame.yz);
    vec2 a = abs((at / size - 0.5) * 2.0);
    float r = pow(a.x * a.x * a.x + a.y * a.y * a.y, 1.0 / 3.0);
    vec2 hand = vec2(drawing.hand.x, -drawing.hand.y);
    vec2 alongHand = vec2(dot(at, hand), dot(at, vec2(-hand.y, hand.x))) / size.y;
    float blob = valueNoise(at / (size.y * 0.18), 0x1234567u) - 0.5;
    float streaked = valueNoise(alongHand / vec2(0.3, 0.03), 0x2545f491u) - 0.5;
    streaked *= mix(kFinishStreaksLeast, kFinishStreaksMost, valueNoise(at / (size.y * 0.35), 0x68e31da4u));
    return r + kFinishRagged * (0.6 * blob + 0.5 * streaked) - (1.5 - 0.65 * drawing.page.w);
}

// The toned page behind the subject (Params::groundTone), plane by plane: where the frame's key light is
// known (tone_key.frag fits it, with a confidence), a plane of the ground facing the light is toned
// lighter and one turned from it darker, from half the tone facing it to two and a half times it facing
// away, so a floor and a wall read as the planes they are rather than one even cloud (blind panel 24,
// docs/drawing.md: first in five of six rankings). With the frame's own key and a dark medium only, as the
// form shadows (key.glsl).
float groundPlaneTone(vec3 normal) {
    float tone = drawing.ground.w;
    if (drawing.key.z == 0.0 || pc.inkColor.a != 0.0) return tone;
    vec4 light = texelFetch(keyImage, ivec2(1, 0), 0);
    return tone * (1.0 + light.w * (0.5 - dot(normal, light.xyz)));
}

// The same for a pixel whose view depth the caller has read, with the frame's focusDepth(): for one that
// reads many pixels (contact.glsl), the focus found once.
float groundnessAt(ivec2 pixel, float depth, float focus) {
    if (kHasGround) return decodeGround(pixel);
    if (!kHasViewDepth || depth <= 0.0 || focus <= 0.0) return 0.0;
    return smoothstep(1.0, 2.0, abs(log2(depth / focus)) * drawing.ground.z);
}

float groundness(ivec2 pixel) {
    return groundnessAt(pixel, decodeViewDepth(pixel), focusDepth());
}

// The shadow an artist sets under an object drawn standing on nothing (Params::groundShadow; docs/drawing.md,
// "The shadow on the page"): where the frame is a subject on bare paper, the paper beneath it takes a
// flattened, ragged pool of tone as wide as the subject, offset away from its lit side and darkest against
// its base, so the figure stands on a ground instead of floating in the white (every judge of the figure
// in panels 43 to 51 asked for one). The subject is the key's (tone_key.frag, standing): with the frame's
// own key and a dark medium only. Returns the shadow's darkness at a pixel, 0 (none) to
// kPageShadowDarkness times Params::groundShadow.
// Its darkness at 1: 0.42. Blind panel 52 (docs/drawing.md) ranked it drawn at 0.42, 0.7 and 0.7 with half
// its marks rubbed back into its tone above the figure without one in all 18 rankings (4.92, 4.86, 4.58
// against 4.06); the darker ones' marks read as "cobblestone", "brick-like blotches".
const float kPageShadowDarkness = 0.42;
float pageShadow(ivec2 pixel) {
    if (drawing.key.z == 0.0 || drawing.geometry.w <= 0.0 || pc.inkColor.a != 0.0) return 0.0;
    vec4 base = texelFetch(keyImage, ivec2(2, 0), 0);   // bottom, base's left and right, strength
    vec4 figure = texelFetch(keyImage, ivec2(3, 0), 0); // the subject's left and right, the side
    if (base.w <= 0.0) return 0.0;
    vec2 at = vec2(pixel) + 0.5;
    // The pool: an ellipse as wide as the subject, flattened as a ground seen from a little above it,
    // reaching further below the base than behind it, offset away from the light, its edge moved by a page
    // noise so it ends raggedly.
    float reach = 0.65 * (figure.y - figure.x);
    float across = (at.x - (0.5 * (figure.x + figure.y) + figure.z * 0.5 * reach)) / reach;
    float below = at.y - base.x;
    float depth = below > 0.0 ? below / (0.2 * reach) : -below / (0.18 * reach);
    float ragged = (valueNoise(at / (0.05 * float(pc.frame.z)), 0x3c6ef372u) - 0.5) * 0.5;
    float pool = 1.0 - smoothstep(0.1, 1.0, across * across + depth * depth + ragged);
    // Darkest right against the base, under its width, falling off within an eighth of the reach (to exactly
    // 0 past it, as the pool does past its edge: the paper away from the shadow is the paper to the bit).
    float baseHalf = max(0.5 * (base.z - base.y), 1.0);
    float under = 1.0 - smoothstep(0.8, 1.15, abs(at.x - 0.5 * (base.y + base.z)) / baseHalf);
    float near = 1.0 - smoothstep(0.0, 0.12 * reach, abs(below));
    float against = near * near * under;
    return kPageShadowDarkness * drawing.geometry.w * base.w * max(0.65 * pool, against);
}
