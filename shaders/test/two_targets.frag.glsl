#version 460
// The same colour into two attachments, so each attachment's blend state shows in its result.
layout(location = 0) out vec4 first;
layout(location = 1) out vec4 second;

void main() {
    first = second = vec4(0.25, 0.25, 0.25, 1.0);
}
