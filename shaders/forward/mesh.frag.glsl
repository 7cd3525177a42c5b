#version 460
#extension GL_GOOGLE_include_directive : require
// The forward pass's fragment shader: the material module's base colour (surface_material.glsl:
// mapping, inverse, seam, function texture and filter, each a specialization constant, so each
// pipeline -- ForwardPass keeps one per combination its draws use -- holds only its own path:
// lavapipe folds the constants when it compiles the pipeline, and pays for every branch left in
// a shader, taken or not), lit by Blinn-Phong. Its UBER mode (texel-bench-frame) is the
// module's. Forward's own material (passes/forward/forward_material.h): alpha (mask discards,
// blend writes it for the pipeline's blending), the occlusion map on the ambient term and the
// emission added, each map read only by the pipelines whose constant says it has one.
#define TEXEL_DRAW_TECHNIQUE_VEC4 // draw.technique: emissive rgb, occlusion strength
#include "lighting.glsl"
#include "surface_material.glsl"

layout(constant_id = 0) const int ALPHA_MODE = 0; // 0 opaque, 1 mask, 2 blend
layout(constant_id = 1) const float ALPHA_CUTOFF = 0.5;
layout(constant_id = 2) const bool OCCLUSION_MAP = false;
layout(constant_id = 3) const bool EMISSIVE_MAP = false;
// The draw's transform mirrors: its front faces wind clockwise, so gl_FrontFacing is inverted.
layout(constant_id = 4) const bool MIRRORED = false;
// A grey material (MATERIAL_GREY) whose emission is grey too, with no emissive map
// (ForwardMaterial::Key::greyEmission): read as .rrr, so the channels stay one computation.
layout(constant_id = 5) const bool GREY_EMISSION = false;

layout(set = 0, binding = 6) uniform sampler2D occlusionMap; // red channel, linear
layout(set = 0, binding = 7) uniform sampler2D emissiveMap;  // sRGB, decoded by the format

#include "mesh_varyings.glsl"

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    bool front = gl_FrontFacing != MIRRORED;
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, front);
    vec3 albedo = materialAlbedo(p) * materialTint();
    vec3 n = front ? worldNormal : -worldNormal;
    vec3 radiance = blinnPhong(albedo, worldPosition, n);
    // The maps and the base image's alpha are read at the mesh uv after uv_scale / uv_rotate.
    vec2 s = mat2(draw.uvTransform.xy, draw.uvTransform.zw) * uv;
    if (OCCLUSION_MAP) {
        // glTF 2.0 3.9.4: ambient * lerp(1, ao, strength); blinnPhong's ambient is
        // draw.shading.x * albedo.
        float ao = texture(occlusionMap, s).r;
        radiance += draw.shading.x * albedo * (draw.technique.w * (ao - 1.0));
    }
    vec3 emission = draw.technique.rgb;
    if (GREY_EMISSION) emission = draw.technique.rrr;
    if (EMISSIVE_MAP) emission *= texture(emissiveMap, s).rgb;
    radiance += emission;
    outColor = frameOutput(radiance);
    if (ALPHA_MODE != 0) {
        float alpha = draw.color.a;
        // Only an image has alpha (function and solid textures are opaque).
        if (MATERIAL_FUNCTION == TEXEL_FN_IMAGE && MATERIAL_SOLID == TEXEL_SOLID_NONE)
            alpha *= texture(baseTexture, s).a;
        // After every derivative (lighting's shadow lookup): the discard comes last.
        if (ALPHA_MODE == 1 && alpha < ALPHA_CUTOFF) discard;
        if (ALPHA_MODE == 2) outColor.a = alpha;
    }
}
