#version 460
// A compute G-buffer, as an engine's deferred path writes one: the gradient of engine_frame.cpp's
// gradientGBufferTexels (normal and coverage, intensity and UV in one RGBA16F image), written as a storage
// image (tests/test_engine_compute_gbuffer.cpp).
layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform writeonly image2D gbuffer;

void main() {
    ivec2 size = imageSize(gbuffer);
    ivec2 p = ivec2(gl_GlobalInvocationID.xy);
    if (p.x >= size.x || p.y >= size.y) return;
    imageStore(gbuffer, p, vec4(0.15 + 0.7 * float(p.x) / float(size.x), 0.1 + 0.02 * float(p.y), 0.9, 1.0));
}
