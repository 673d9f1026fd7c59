// The key (Params::exposure, key, whitePoint, blackPoint, keyGamma; docs/drawing.md, "The key"): the
// G-buffer's intensity, in whatever units its producer wrote (a scene-linear beauty's luminance, an
// engine's lighting, Lambert), brought into the drawable range before any tone curve, as an artist keys a
// drawing: the white point is full light, the black point full dark, and the value between them follows
// the key's curve. The points are the frame's own (tone_key.frag, at binding kBindingKey) or the manual
// ones. The classic grain keeps the article's clamp.
// Needs: drawing (drawing_uniforms.glsl), the keyImage binding.
float keyedIntensity(float intensity, bool classic) {
    float exposed = intensity * drawing.key.x;
    if (classic) return clamp(exposed, 0.0, 1.0);
    vec2 points = drawing.key.z != 0.0 ? texelFetch(keyImage, ivec2(0), 0).rg : drawing.keyPoints.xz;
    float linear = clamp((exposed - points.x) / (points.y - points.x), 0.0, 1.0);
    return pow(linear, drawing.key.y);
}
