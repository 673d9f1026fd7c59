#version 460
// The draw floor's shader (bench/draw_floor.cpp): a gradient, no inputs.
layout(location = 0) out vec4 outColor;

void main() {
    outColor = vec4(fract(gl_FragCoord.xy / 64.0), 0.5, 1.0);
}
