#version 460
// Test-only: marks the pixels that passed the depth test.
layout(location = 0) out vec4 color;

void main() {
    color = vec4(1.0);
}
