// Per-frame data shared by the mesh passes: camera and lights (std140 uniform, set 0 binding 0),
// and per-draw data in push constants. Must match engine/render/frame_data.h.
#ifndef TEXEL_FRAME_GLSL
#define TEXEL_FRAME_GLSL

#define TEXEL_MAX_LIGHTS 4
#define TEXEL_MAX_SHADOW_LAYERS 24

layout(set = 0, binding = 0, std140) uniform Frame {
    mat4 viewProj;
    vec4 cameraPosition;             // xyz, w = the far plane's distance
    vec4 lightVector[TEXEL_MAX_LIGHTS]; // w = 0: xyz is the direction light travels; w = 1: position
    vec4 lightColor[TEXEL_MAX_LIGHTS];  // rgb = color * intensity
    ivec4 lightCount;                // x
    // Per light: x first layer (-1 = none), y PCF radius (texels), z 1 / map size, w 0 directional
    // (one layer) or 1 point (six: +X, -X, +Y, -Y, +Z, -Z by the major axis of p - light).
    vec4 shadow[TEXEL_MAX_LIGHTS];
    mat4 shadowLayerViewProj[TEXEL_MAX_SHADOW_LAYERS]; // world -> each layer's clip space
    mat4 invViewProj;                // clip space -> world
    vec4 display;                    // x: the exposure direct display output applies
} frame;

layout(push_constant, std430) uniform Draw {
    mat4 model;
    vec4 color;        // rgb multiplies the base texture
    vec4 shading;      // x ambient, y specular, z shininess
    vec4 uvTransform;  // mat2 columns xy, zw: R(uv_rotate) * diag(uv_scale)
#ifdef TEXEL_DRAW_TECHNIQUE_VEC4
    // A technique's own per-draw vec4 after DrawConstants (bump: height_scale, height_bias),
    // filling the 128 bytes every device guarantees; the technique pushes the larger struct.
    vec4 technique;
#endif
} draw;

// Direct display output (FrameVariant::display, passes/frame/frame_resources.h): the target is
// 8-bit sRGB and the shader does the tonemap pass's work, clamp(radiance * exposure) (the
// attachment's sRGB encoding follows on store). Else the target is linear HDR radiance.
layout(constant_id = 66) const bool TEXEL_DISPLAY = false;

// What a surface shader writes for `radiance` (every opaque technique's last line).
vec4 frameOutput(vec3 radiance) {
    if (TEXEL_DISPLAY) return vec4(clamp(radiance * frame.display.x, 0.0, 1.0), 1.0);
    return vec4(radiance, 1.0);
}

#endif
