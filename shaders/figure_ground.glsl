// Figure and ground (Params::groundLift, focus, focusRange; docs/drawing.md, "Figure and ground"): an
// artist draws the subject and lets the ground go - the floor, the wall, the distance lighter and looser,
// so a full frame is not one even texture. How much a pixel is ground, 0 (subject) to 1:
//   * the G-buffer's ground mask where it has one (the offline path makes it from object IDs: the objects
//     that fill the frame's edges, or those named; an engine writes its own);
//   * else, with a view depth, its distance from the focus in stops: the subject within focusRange of it,
//     the ground from twice as far; the focus is Params::focus, or the depth at the frame's centre, where
//     a picture's subject is framed (the median of three taps, so a thin object there does not decide it);
//   * else none: everything is subject.
// Needs: gbuffer_decode.glsl, drawing, pc.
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

float groundness(ivec2 pixel) {
    if (kHasGround) return decodeGround(pixel);
    if (!kHasViewDepth) return 0.0;
    float depth = decodeViewDepth(pixel), focus = focusDepth();
    if (depth <= 0.0 || focus <= 0.0) return 0.0;
    return smoothstep(1.0, 2.0, abs(log2(depth / focus)) * drawing.ground.z);
}
