#version 460
// Depth-only drawing of a mesh into a light's shadow map: the light's clip transform times the
// mesh's model matrix, computed per draw on the CPU.
layout(location = 0) in vec3 inPosition;

layout(push_constant, std430) uniform Caster {
    mat4 lightModelViewProj;
} caster;

void main() {
    gl_Position = caster.lightModelViewProj * vec4(inPosition, 1.0);
}
