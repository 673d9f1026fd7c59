// Hashes and a value noise for the drawing's marks and lines (marks.glsl, lines.glsl): integer arithmetic
// only, so every driver draws the same marks from the same cells, and no texture read (on a CPU rasterizer
// a read costs more than the arithmetic, docs/performance.md).

// PCG's output permutation of one 32-bit state step (Jarzynski and Olano, "Hash Functions for GPU
// Rendering", JCGT 2020): the best quality per operation of the hashes they measured.
uint pcgHash(uint v) {
    uint state = v * 747796405u + 2891336453u;
    uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

// A cell of a 2D lattice, with a salt telling lattices (layers, octaves) apart: the coordinates mixed by
// two large odd multipliers (a lattice hash's usual first step) and one PCG step, one multiply of the
// permutation's own per cell instead of three PCG steps.
uint cellHash(ivec2 cell, uint salt) {
    return pcgHash(uint(cell.x) * 0x8da6b343u + uint(cell.y) * 0xd8163841u + salt);
}

// A uniform value in [0, 1) from the hash's top 24 bits; `next` gives further independent ones.
float unitOf(uint h) {
    return float(h >> 8u) * (1.0 / 16777216.0);
}

// Four uniform values in [0, 1) from one hash, a byte each: where 256 steps are enough (a stroke's length,
// its offset), one hash instead of four (a 32-bit multiply costs a CPU rasterizer more than the rest).
vec4 bytesOf(uint h) {
    return vec4(uvec4(h, h >> 8u, h >> 16u, h >> 24u) & 255u) * (1.0 / 256.0);
}
uint nextHash(uint h) {
    return pcgHash(h ^ 0x9e3779b9u);
}

// Value noise in [0, 1] at lattice coordinates p: the hashed corners blended by a smoothstep, so it is
// continuous with a continuous gradient. Low frequencies of the surface for the lines' breaks and wobble.
float valueNoise(vec2 p, uint salt) {
    vec2 cell = floor(p);
    vec2 f = p - cell;
    vec2 u = f * f * (3.0 - 2.0 * f);
    ivec2 c = ivec2(cell);
    float a = unitOf(cellHash(c, salt)), b = unitOf(cellHash(c + ivec2(1, 0), salt));
    float d = unitOf(cellHash(c + ivec2(0, 1), salt)), e = unitOf(cellHash(c + ivec2(1, 1), salt));
    return mix(mix(a, b, u.x), mix(d, e, u.x), u.y);
}
