// The anchor UV as the drawing reads it, and its change per screen pixel: for the surface frame
// (surface_frame.glsl) and the coherent grain's footprint (grain_coherent.glsl).
//
// A UV stored in half floats (steps of 1/2048 of its magnitude, as our raster G-buffer and many engines
// store it) changes by less than a step a pixel once a surface spans a few hundred pixels: it is flat for a
// pixel or two, then steps. Read as it is, the 2x2 quad's differences are 0 or a whole step, the marks'
// frame jumps from quad to quad, and the strokes placed on the plateaus break into blocks: the marks draw a
// grid. So the change is measured over kUvBaseline pixels either side, and where both sides of an axis
// continue the surface the UV itself is the mean of the pixel and those taps (a plane is its own mean, so a
// float UV reads the same; a half one's steps are spread over the taps' offsets, a fifth of a step each).
// An axis whose sides disagree crosses a silhouette or a UV seam: its change is the gentler side's, and the
// quad's where even that is far steeper (a sliver narrower than the baseline); its taps are not averaged. A
// tap where nothing is covered is no side at all, whatever the G-buffer holds there (NaN included).
// Needs: gbuffer_decode.glsl (fetchChannels, kUvRef), pc.

const int kUvBaseline = 4;

struct SmoothUv {
    vec2 uv;     // the anchor UV at the pixel
    vec2 dx, dy; // its change per pixel rightward and downward
};

// Along `axis` from `pixel`, whose stored UV is `uv`: the change per pixel, and in `sum` and `count` the
// taps' predictions of the pixel's UV when both sides continue the surface.
vec2 uvSlopeAlong(ivec2 pixel, vec2 uv, ivec2 axis, vec2 quadSlope, inout vec2 sum, inout float count) {
    // Clamped to the rendered rectangle: what lies beyond it is not this frame's.
    ivec2 last = ivec2(pc.frame.yz) - 1;
    ivec2 before = clamp(pixel - kUvBaseline * axis, ivec2(0), last);
    ivec2 after = clamp(pixel + kUvBaseline * axis, ivec2(0), last);
    float reachBefore = float(dot(pixel - before, axis)), reachAfter = float(dot(after - pixel, axis));
    vec2 uvBefore = fetchChannels(kUvRef, 2u, before).xy, uvAfter = fetchChannels(kUvRef, 2u, after).xy;
    // A tap off the surface (nothing covered there, whatever its UV holds: an engine's cleared garbage,
    // even NaN) is no side of it: the axis is read from the other side alone, or the quad.
    if (!(decodeCoverage(before) > 0.0) || any(isnan(uvBefore)) || any(isinf(uvBefore))) reachBefore = 0.0;
    if (!(decodeCoverage(after) > 0.0) || any(isnan(uvAfter)) || any(isinf(uvAfter))) reachAfter = 0.0;
    vec2 slopeBefore = reachBefore > 0.0 ? (uv - uvBefore) / reachBefore : quadSlope;
    vec2 slopeAfter = reachAfter > 0.0 ? (uvAfter - uv) / reachAfter : quadSlope;
    // What the two sides of one smooth surface may differ by: a quarter of the slope (perspective bends it
    // that much over the baseline only at grazing angles) and two half-float steps of this UV over it.
    float halfStep = exp2(floor(log2(max(max(abs(uv.x), abs(uv.y)), 1e-4))) - 10.0);
    float steep = max(length(slopeBefore), length(slopeAfter));
    if (reachBefore > 0.0 && reachAfter > 0.0 &&
        length(slopeBefore - slopeAfter) <= 0.25 * steep + 2.0 * halfStep / float(kUvBaseline)) {
        vec2 slope = (uvAfter - uvBefore) / (reachBefore + reachAfter);
        sum += uvBefore + slope * reachBefore + uvAfter - slope * reachAfter;
        count += 2.0;
        return slope;
    }
    // Of the sides on the surface, the gentler; with neither, the quad's.
    if (reachBefore <= 0.0 && reachAfter <= 0.0) return quadSlope;
    vec2 gentler = reachBefore <= 0.0 ? slopeAfter
                   : reachAfter <= 0.0 || length(slopeBefore) <= length(slopeAfter) ? slopeBefore
                                                                                     : slopeAfter;
    return length(gentler) > 4.0 * length(quadSlope) + 2.0 * halfStep ? quadSlope : gentler;
}

SmoothUv smoothUv(ivec2 pixel, vec2 uv) {
    SmoothUv s;
    s.uv = uv;
    s.dx = dFdxFine(uv);
    s.dy = dFdyFine(uv);
#ifndef CHARCOAL_BENCH_WITHOUT_GBUFFER
    vec2 sum = uv;
    float count = 1.0;
    s.dx = uvSlopeAlong(pixel, uv, ivec2(1, 0), s.dx, sum, count);
    s.dy = uvSlopeAlong(pixel, uv, ivec2(0, 1), s.dy, sum, count);
    s.uv = sum / count;
#endif
    return s;
}
