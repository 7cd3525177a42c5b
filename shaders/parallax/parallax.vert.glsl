#version 460
#extension GL_GOOGLE_include_directive : require
// The parallax family's vertex shader: bump's outputs (world position, uv, object-space frame)
// and the eye in object space, where the fragment shader marches the view ray (the height
// field is in object units along the object-space normal, as displacement moves it).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUV;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 objectPosition;
layout(location = 3) out vec3 objectNormal;
layout(location = 4) out vec4 objectTangent; // w: bitangent = w * cross(N, T), along dP/dv
layout(location = 5) flat out vec3 objectEye;
#ifdef SHADOW_CASTER
// SHADOW_CASTER (shaders/CMakeLists.txt): drawn into shadow-map layer draw.technique.z, the ray
// the light's: a directional light's direction in object space here (objectEye unused), else 0
// and objectEye the point light's position.
layout(location = 6) flat out vec3 objectRay;
#endif

void main() {
    vec4 world = draw.model * vec4(inPosition, 1.0);
    worldPosition = world.xyz;
    uv = inUV;
    objectPosition = inPosition;
    objectNormal = inNormal;
    objectTangent = inTangent;
    // The same for every vertex of the draw; a vertex is far cheaper than a fragment here.
#ifdef SHADOW_CASTER
    int layer = int(draw.technique.z);
    // The light whose layers hold this one (frame.shadow[i]: first layer, 1 or 6 layers).
    int light = 0;
    for (int i = 0; i < frame.lightCount.x; ++i) {
        vec4 s = frame.shadow[i];
        if (s.x >= 0.0 && layer >= int(s.x) && layer < int(s.x) + (s.w == 1.0 ? 6 : 1)) light = i;
    }
    vec4 lv = frame.lightVector[light];
    objectRay = lv.w == 0.0 ? inverse(mat3(draw.model)) * lv.xyz : vec3(0.0);
    objectEye = (inverse(draw.model) * vec4(lv.w == 0.0 ? vec3(0.0) : lv.xyz, 1.0)).xyz;
    gl_Position = frame.shadowLayerViewProj[layer] * world;
#else
    objectEye = (inverse(draw.model) * vec4(frame.cameraPosition.xyz, 1.0)).xyz;
    gl_Position = frame.viewProj * world;
#endif
}
