// The key (Params::exposure, key, whitePoint, blackPoint, keyGamma; docs/drawing.md, "The key"): the
// G-buffer's intensity, in whatever units its producer wrote (a scene-linear beauty's luminance, an
// engine's lighting, Lambert), brought into the drawable range before any tone curve, as an artist keys a
// drawing: the white point is full light, the black point full dark, and the value between them follows
// the key's curve. The points are the frame's own (tone_key.frag, at binding kBindingKey) or the manual
// ones. The classic grain keeps the article's clamp.
// Needs: drawing (drawing_uniforms.glsl), pc, the keyImage binding.
#include "shared/key_params.h"
float keyedIntensity(float intensity, bool classic) {
    float exposed = intensity * drawing.key.x;
    if (classic) return clamp(exposed, 0.0, 1.0);
    vec2 points = drawing.key.z != 0.0 ? texelFetch(keyImage, ivec2(0), 0).rg : drawing.keyPoints.xz;
    float linear = clamp((exposed - points.x) / (points.y - points.x), 0.0, 1.0);
    return pow(linear, drawing.key.y);
}

// A form shadow drawn as a form shadow (Params::formShadows; docs/drawing.md, "The key"): where the surface
// turns from the frame's key light (tone_key.frag fits it), its value is held at a half-tone, darkest at
// the terminator (the core shadow) and lighter past it (the light the ground reflects), so the shadow side
// of a form is one mass an artist would lay in, and the black is kept for the cast shadows and the
// crevices (a surface facing the light, shaded by something between). With the frame's own key only (the
// light is fitted with it) and a dark medium (a light one lays the light, not the shadows).
float formShadowHeld(float value, vec3 normal) {
    if (drawing.key.z == 0.0 || drawing.key.w == 0.0 || pc.inkColor.a != 0.0) return value;
    vec4 light = texelFetch(keyImage, ivec2(1, 0), 0);
    float facing = dot(normal, light.xyz);
    float turned = smoothstep(0.05, -0.2, facing);
    // The held tone is the drawing's (after the closure and the contrast enhancement), brought back to the
    // keyed value that gives it under the frame's ambient, oversaturation and alpha.
    float tone = mix(kFormShadowCore, kFormShadowReflected, smoothstep(-0.05, -0.5, facing));
    float held = max(pow(tone, 1.0 / pc.tone.y) / pc.tone.x - pc.lightAmbient.w, 0.0);
    return max(value, held * turned * light.w * drawing.key.w);
}
