#version 460
// The trivial full-screen pass benchmarks compare against: one constant colour per pixel.
layout(location = 0) out vec4 outColor;
void main() { outColor = vec4(0.25, 0.5, 0.75, 1.0); }
