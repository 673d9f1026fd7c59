// The lines (Params::lineWeight, lineWidth, lineBreaks, lineWobble, creases; docs/drawing.md, "Lines"):
// contours and creases found in the G-buffer's geometry, as Saito and Takahashi's G-buffer lines (1990)
// and Decaudin's toon edges (1996) find them, drawn as a draughtsman draws them: firm and dark in the
// shadows, thin and broken toward the light ("found and lost"), never wholly lost where a form turns away
// from the page. Nothing here reads the intensity's edges: a cast shadow's boundary is tone, not a line.
//
// A pixel is on a line when, within the line's half-width of it, the geometry breaks:
//   * the coverage ends (a silhouette against the paper), or the depth steps back by more than the
//     contour's share of the depth where the inverse depth is not linear (an occluding contour: inverse
//     depth is linear across any plane, so a receding floor draws no line) - drawn on the near side only,
//     so the line hugs the form in front;
//   * the object ID changes where the depth does not step (a box standing on the floor, the floor meeting
//     the wall): drawn as a crease, on the nearer side;
//   * the normals either side differ by more than the crease angle (a crease), weaker where the crease is
//     concave (the corner of floor and wall), weaker still on the ground.
// The half-width follows the tone; the line wobbles and breaks with noise anchored on the surface, so its
// texture moves with it, and the page's tooth breaks its edge as it breaks the marks'.
// Needs: gbuffer_decode.glsl, surface_frame.glsl, hash.glsl, drawing, pc.

struct Geometry {
    float coverage;
    float depth; // view depth; 0 without one
    float id;
    vec3 normal;
};

Geometry geometryAt(ivec2 pixel) {
    ivec2 p = clamp(pixel, ivec2(0), ivec2(pc.frame.yz) - 1);
    Geometry g;
    g.coverage = decodeCoverage(p);
    g.depth = decodeViewDepth(p);
    g.id = decodeObjectId(p);
    g.normal = decodeNormal(p);
    return g;
}

// The break between the pixel's geometry `c` and the two taps either side of it, `a` and `b`: up to 1 for a
// contour (the silhouette or an occlusion, on c's side), up to `creaseWeight` for a crease, 0 for none.
// Each test is a ramp, not a threshold, of a value that moves continuously with the geometry (the
// coverage, the relative depth, the normals' cosine), so a line moving by a fraction of a pixel changes its
// ink by a fraction, instead of pixels flipping on and off.
float geometricBreak(Geometry c, Geometry a, Geometry b) {
    // Lines are drawn on the figure, never on the paper beside it, and fade with the pixel's coverage.
    float onFigure = smoothstep(0.25, 0.75, c.coverage);
    if (onFigure <= 0.0) return 0.0;
    float edge = smoothstep(0.2, 0.8, c.coverage - min(a.coverage, b.coverage));
    if (kHasViewDepth && c.depth > 0.0 && a.depth > 0.0 && b.depth > 0.0) {
        // The inverse depth's second difference across the pixel, relative: 0 on any plane; about -1 on
        // the near side of a step back (the far side is positive).
        float curvature = c.depth / a.depth + c.depth / b.depth - 2.0;
        float stepBack = max(a.depth, b.depth) / c.depth - 1.0;
        float step = drawing.lineShape.w;
        edge = max(edge, smoothstep(0.25 * step, 0.75 * step, -curvature) * smoothstep(0.5 * step, 1.5 * step, stepBack));
    }
    if (kHasObjectId) {
        // Another object at about the same depth (no step back above): where a box stands on the floor, or
        // the floor meets the wall. Drawn as a crease is, on the nearer side, where the surfaces turn (two
        // pieces of one flat wall meeting are one wall); without depth, a contour.
        bool otherA = abs(a.id - c.id) > 0.5, otherB = abs(b.id - c.id) > 0.5;
        bool nearer = !kHasViewDepth || (otherA && c.depth <= a.depth) || (otherB && c.depth <= b.depth);
        float turns = 1.0 - smoothstep(0.9, 0.97, dot(otherA ? a.normal : b.normal, c.normal)); // 25..14 degrees
        if ((otherA || otherB) && nearer)
            edge = max(edge, kHasViewDepth ? drawing.lineShape.y * turns : 1.0);
    }
    // A crease: the normals either side turned past the crease angle (over 15 degrees of ramp). Concave ones
    // (the corner behind the line between its sides: positive inverse-depth curvature) are drawn lighter: an
    // artist lets the corner of a room go, and keeps a box's edge.
    float cosine = dot(a.normal, b.normal), limit = drawing.lineShape.z;
    float crease = 1.0 - smoothstep(limit - 0.12, limit + 0.12, cosine);
    if (crease > 0.0) {
        bool concave = kHasViewDepth && c.depth > 0.0 && a.depth > 0.0 && b.depth > 0.0 &&
                       c.depth / a.depth + c.depth / b.depth > 2.0;
        edge = max(edge, crease * drawing.lineShape.y * (concave ? 0.45 : 1.0));
    }
    return edge * onFigure;
}

// The ground's lines beside the subject's: lighter, so the floor and wall recede.
const float kGroundLineWeight = 0.4;
// A line in the light: its ink, and how much of the extent's band it fills, beside a line in the darks'.
const float kLightWeight = 0.5, kLightExtent = 0.15;

// The lines' ink at a pixel whose tone (after the key, abstraction, enhancement and ground) is `tone`.
float lineInk(ivec2 pixel, SurfaceFrame f, float tone, float ground, float paperHeight) {
    if (drawing.lines.x <= 0.0) return 0.0;
    float darkness = 1.0 - tone;
    // Two slow noises of the surface: one swells and thins the line and breaks it toward the light, the
    // other wobbles it off the geometry's edge (and, turned, the other way).
    float swell = surfaceNoise(f, 50.0 * drawing.hand.w, 0x51ed270bu);
    float stray = surfaceNoise(f, 60.0 * drawing.hand.w, 0x2545f491u) - 0.5;
    vec2 wobble = vec2(stray, 0.6 * stray - 0.8 * (swell - 0.5)) * 2.0 * drawing.lineShape.x;
    ivec2 at = pixel + ivec2(round(wobble));
    Geometry c = geometryAt(at);
    // The immediate neighbours give the line's core, the taps `reach` pixels out (the widest line's
    // width: Params::lineWidth) its extent, the band a line in the darks fills; where a crease rounds
    // over a few pixels (an eye's rim on a smooth head) they are the only ones that see it.
    // The taps' reach is the frame's, not the pixel's: a reach that moved with the tone or the swell would
    // step the taps a pixel out and back as the surface moves. The width is the weight of the extent
    // below, continuous.
    int r = int(drawing.lines.y);
    int d = max(1, int(round(float(r) * 0.7071)));
    // One loop over the six pairs of taps, kept a loop: unrolled, its thirteen G-buffer reads and six tests
    // cost lavapipe about 110 ms of a cold 64x48 composite's 400 to compile; the loop costs about 4 % of a
    // 1080p frame there (docs/performance.md, "Cold start").
    float core = 0.0, extent = 0.0;
    [[dont_unroll]] for (int k = 0; k < 6; ++k) {
        ivec2 offset = k == 0   ? ivec2(1, 0)
                       : k == 1 ? ivec2(0, 1)
                       : k == 2 ? ivec2(r, 0)
                       : k == 3 ? ivec2(0, r)
                       : k == 4 ? ivec2(d, d)
                                : ivec2(d, -d);
        float found = geometricBreak(c, geometryAt(at + offset), geometryAt(at - offset));
        if (k < 2) core = max(core, found);
        else extent = max(extent, found);
    }
    float contour = smoothstep(0.8, 1.0, max(core, extent)); // a contour, not a crease (at most 0.8 by default)
    // The width follows the tone: in the darks the line fills the extent's band, pressed; toward the light
    // it thins to the core (kLightExtent of the band), and the swell thickens and thins it along its length.
    extent *= mix(kLightExtent, drawing.lines.z, smoothstep(0.2, 0.8, darkness)) * (0.7 + 0.6 * swell);
    float found = max(core, extent);
    if (found <= 0.0) return 0.0;
    // Found and lost: toward the light the line breaks where a slow noise along the surface is low; a
    // contour against the paper keeps at least a third of its ink, so the form's edge is never lost.
    // The swell's noise, folded (lost where it is far from its middle): its features are long (50 px of a
    // 1080-line image), so a line is lost over a stretch and found again, not dashed. In the shadows the
    // line is firm, unbroken: only from a half-tone toward the light is it lost (blind panel 27,
    // docs/drawing.md).
    float broken = smoothstep(0.0, 0.3, 1.0 - abs(2.0 * swell - 1.0) - drawing.lines.w * (1.0 - darkness) * 0.75);
    broken = mix(1.0, broken, smoothstep(0.5, 0.9, 1.0 - darkness));
    broken = max(broken, 0.35 * contour);
    // Its ink rises from kLightWeight in the light to full by the half-tone.
    float weight = drawing.lines.x * mix(kLightWeight, 1.0, smoothstep(0.0, 0.5, darkness)) *
                   mix(1.0, kGroundLineWeight, ground);
    // The tooth: the page's deepest valleys are skipped by the line as by the marks.
    float tooth = 1.0 - drawing.page.y * 0.7 * (1.0 - smoothstep(-1.8, -0.9, paperHeight));
    return clamp(found * broken * weight * tooth, 0.0, 1.0);
}
