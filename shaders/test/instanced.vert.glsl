#version 460
// A square's corner (binding 0, per vertex) moved by its instance's offset and coloured by its
// instance's colour (binding 1, per instance).
layout(location = 0) in vec2 corner; // pixels
layout(location = 1) in vec2 offset; // pixels
layout(location = 2) in vec4 instanceColour;

layout(push_constant) uniform Push {
    vec2 viewport;
} pc;

layout(location = 0) out vec4 colour;

void main() {
    gl_Position = vec4((corner + offset) / pc.viewport * 2.0 - 1.0, 0.0, 1.0);
    colour = instanceColour;
}
