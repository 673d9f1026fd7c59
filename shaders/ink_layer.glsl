// The ink layer (charcoal::OutputLayer): the drawing's ink alone, with alpha, for a compositor to lay over
// a plate or another paper. Included by charcoal.frag after srgbToLinear.
//
// The drawing is colour = mix(ink, paper * s, t) in display-referred values, t the drawn tone (coverage and
// smudge, the tooth already in it) and s the paper's shade: the relief shades the paper, not the medium
// (charcoal.frag). The bare paper, the drawing where nothing is covered, is P = paper * s. Then
//   colour = (1 - t) * ink + t * P,
// an over of the ink with alpha 1 - t: exact on display-referred values, whatever the colours. Compositors
// of EXR files blend linear values, where no single alpha is exact for every channel of coloured ink; there
// the alpha is the one that gives the drawing's linear luminance over the linear paper (every channel for
// neutral ink and paper). Zero where nothing is drawn (t = 1) in both.
vec4 inkLayer(float drawn, float shade) {
    vec3 ink = pc.inkColor.rgb;
    float alpha = 1.0 - drawn;
    if (kOutputLayer == kLayerInkLinear) {
        vec3 inkLinear = srgbToLinear(ink);
        vec3 bare = srgbToLinear(pc.paperColor.rgb * shade);
        vec3 drawing = srgbToLinear(mix(ink, pc.paperColor.rgb * shade, drawn));
        const vec3 luminance = vec3(0.2126, 0.7152, 0.0722); // Rec. 709, the output's primaries
        float span = dot(bare - inkLinear, luminance);
        // Where the bare paper is as dark as the ink no alpha is better than another; 1 - t keeps it smooth.
        if (abs(span) > 1e-6) alpha = clamp(dot(bare - drawing, luminance) / span, 0.0, 1.0);
    }
    // The linear layer is EXR's, premultiplied; the display-referred one PNG's, straight (the ink colour).
    // A linear target's ink is at the paper white's scale, as the drawing is (scRGB: pc.paperColor.a).
    vec3 color = kOutputEncoding == kOutputLinear ? srgbToLinear(ink) * pc.paperColor.a
                                                  : ink; // never PQ: refused by record()
    return kOutputLayer == kLayerInkLinear ? vec4(color * alpha, alpha) : vec4(color, alpha);
}
