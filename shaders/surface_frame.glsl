// Where a pixel is on the surface, for the marks and the lines (marks.glsl, lines.glsl): the anchor's
// coordinates (the UV, or the position's dominant axis plane, in grain-noise texels as the coherent grain
// takes them) and how they map onto the screen, from their change per pixel (the UV's over a few pixels:
// smooth_uv.glsl; the position's across the pixel's 2x2 quad). Marks
// and the lines' texture are placed at these coordinates, so they move with the surface; their sizes are
// set in screen pixels through the mapping, so they keep their size on screen at any distance.
// Needs: gbuffer_decode.glsl (quadCrossesSilhouette), grain_coherent.glsl (squaredFootprint),
// smooth_uv.glsl, pc.
struct SurfaceFrame {
    vec2 s;         // the anchor's coordinates, grain-noise texels
    mat2 toScreen;  // an offset of s to the screen pixels it spans (x right, y down)
    float octave;   // log2 of the texels per screen pixel (the larger axis): the scale of the surface on screen
};

// The screen as the surface: a texel a pixel, counted from the rendered rectangle's corner
// (FrameInfo::outputOffset) as everything the pass draws is. For what is drawn on the page itself.
SurfaceFrame screenFrame() {
    SurfaceFrame f;
    f.s = gl_FragCoord.xy - vec2(pc.frame.w & 0xffffu, pc.frame.w >> 16u);
    f.toScreen = mat2(1.0);
    f.octave = 0.0;
    return f;
}

// `dx`, `dy`: the change of s per pixel rightward and downward.
SurfaceFrame surfaceFrame(vec2 s, vec2 dx, vec2 dy, float coverage) {
    SurfaceFrame f;
    f.s = s;
    float footprint2 = squaredFootprint(dot(dx, dx), dot(dy, dy), coverage);
    // An anchor that does not change across the pixels (a G-buffer cleared to one UV, a flat test
    // surface): nothing to hold the marks to, so they are held to the screen.
    if (footprint2 < 1e-12) return screenFrame();
    f.octave = 0.5 * log2(max(footprint2, 1e-30));
    // The inverse of [dx dy] (texels per pixel along x and y): screen pixels per texel. Across a silhouette
    // the quad's other pixel is on another surface, so only the footprint's scale is kept, unrotated: marks
    // there are a pixel's band along the silhouette, which the line covers.
    bool across = quadCrossesSilhouette(coverage);
    float det = dx.x * dy.y - dx.y * dy.x;
    if (across || abs(det) < 1e-12 * max(footprint2, 1e-30)) {
        f.toScreen = mat2(inversesqrt(max(footprint2, 1e-30)));
    } else {
        f.toScreen = mat2(dy.y, -dx.y, -dy.x, dx.x) * (1.0 / det);
    }
    return f;
}

// The surface frame of the grain's anchor: the UV (smooth_uv.glsl), or the position projected on its
// dominant axis plane (by the position's own geometric normal, as the coherent grain's triplanar mapping
// weighs its planes).
SurfaceFrame anchorFrame(SmoothUv anchorUv, vec3 surfacePosition, float coverage) {
    if (kAnchor != kAnchorPosition)
        return surfaceFrame(anchorUv.uv * pc.grain.x, anchorUv.dx * pc.grain.x, anchorUv.dy * pc.grain.x, coverage);
    vec3 p = surfacePosition * pc.grain.x;
    vec3 n = abs(cross(dFdxFine(p), dFdyFine(p)));
    vec2 planar = n.x >= n.y && n.x >= n.z ? p.yz : n.y >= n.z ? p.zx : p.xy;
    return surfaceFrame(planar, dFdxFine(planar), dFdyFine(planar), coverage);
}

// Value noise on the surface with features about `featurePixels` wide on screen at any distance: the two
// octaves of the lattice nearest that size blended by the fraction of the surface's octave, each octave
// its own lattice, so a change of distance fades one into the other instead of stretching it.
float surfaceNoise(SurfaceFrame f, float featurePixels, uint salt) {
    float k = f.octave + log2(featurePixels);
    float k0 = floor(k), t = k - k0;
    float a = valueNoise(f.s * exp2(-k0), salt + uint(int(k0) & 1023));
    float b = valueNoise(f.s * exp2(-k0 - 1.0), salt + uint(int(k0 + 1.0) & 1023));
    // Renormalised about the mean so the blend keeps the noise's contrast.
    float w0 = 1.0 - t, w1 = t;
    return 0.5 + ((a - 0.5) * w0 + (b - 0.5) * w1) * inversesqrt(w0 * w0 + w1 * w1);
}
