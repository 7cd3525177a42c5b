#version 460
#extension GL_GOOGLE_include_directive : require
// Bump mapping (Blinn 1978) with the lecture's normal ("新表面法向量计算"): the surface
// P(u, v) moved F(u, v) along its unit normal N, P~ = P + F N, has the normal
//   N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)        (F small; the Fu Fv (N x N) term is 0)
// which is P~u x P~v with the F Nu, F Nv terms dropped. Everything is in object space (F is in
// object units), then N~ goes to world space by the cofactor of the model matrix (the inverse
// transpose up to a positive factor) and is normalized for lighting.
// The texel shapes are parametrized with Pv x Pu outward (engine/mesh/shapes.h), so the formula
// gives the inward normal there: N~ is multiplied by the sign of (Pu x Pv) . N, which makes it
// outward for any parametrization. Height up = along the outward N.
// Specialization constants (one pipeline per combination used):
//   SURFACE 0: Pu, Pv from the mesh's tangent frame, lengths from screen-space derivatives;
//           1 plane, 2 sphere, 3 torus: exact Pu, Pv of the built-in shape's parametrization.
//   HEIGHT  TEXEL_HEIGHT_* (height_fields.glsl).   ALBEDO  TEXEL_FN_* of the base texture.
//   VIEW    0 lit (Blinn-Phong with shadows), 1 the world normal as a colour, n * 0.5 + 0.5.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "function_textures.glsl"
#include "height_fields.glsl"
#include "lighting.glsl"
#include "parametric_surfaces.glsl"

layout(constant_id = 0) const int SURFACE = 0;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;
layout(constant_id = 2) const int ALBEDO = TEXEL_FN_WHITE;
layout(constant_id = 3) const int VIEW = 0;

layout(set = 0, binding = 1) uniform sampler2D baseTexture; // sRGB formats decode to linear

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec4 objectTangent;

layout(location = 0) out vec4 outColor; // linear HDR radiance

// Any mesh: the screen-space derivatives of position and uv give the triangle's Jacobian,
// [dP/dx dP/dy] = [Pu Pv] [duv/dx duv/dy], so [Pu Pv] = [dP/dx dP/dy] [duv/dx duv/dy]^-1
// (constant over the triangle). Their lengths scale the interpolated tangent T and bitangent
// w (N x T), whose directions vary smoothly across triangles.
SurfaceFrame meshFrame(vec3 dpdx, vec3 dpdy, vec2 duvdx, vec2 duvdy) {
    SurfaceFrame f;
    f.p = objectPosition;
    f.n = normalize(objectNormal);
    vec3 t = normalize(objectTangent.xyz);
    vec3 b = objectTangent.w * cross(f.n, t);
    float det = duvdx.x * duvdy.y - duvdx.y * duvdy.x;
    vec3 pu = vec3(0.0), pv = vec3(0.0);
    if (abs(det) > 1e-30) {
        pu = (dpdx * duvdy.y - dpdy * duvdx.y) / det;
        pv = (dpdy * duvdx.x - dpdx * duvdy.x) / det;
    }
    f.pu = length(pu) * t;
    f.pv = length(pv) * b;
    return f;
}

// (dF/du, dF/dv): F = height_scale * (h(T uv) + height_bias), T = uv_rotate * uv_scale, so
// grad_uv F = height_scale * T^T grad_s h (the bias drops out).
vec2 heightGradient(vec2 uv) {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    vec2 s = t * uv;
    vec2 g = heightFieldGradient(HEIGHT, s);
    return draw.technique.x * (transpose(t) * g);
}

// The base texture at the mesh uv, tiled like the forward pass (uv_scale, uv_rotate): images
// trilinear with implicit derivatives, functions with their analytic box filter.
vec3 albedo(vec2 duvdx, vec2 duvdy) {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    if (ALBEDO == TEXEL_FN_IMAGE) return texture(baseTexture, t * uv).rgb;
    return functionTexture(ALBEDO, t * uv, t * duvdx, t * duvdy);
}

void main() {
    vec3 dpdx = dFdx(objectPosition), dpdy = dFdy(objectPosition);
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);
    SurfaceFrame f;
    if (SURFACE == TEXEL_SURFACE_MESH) {
        f = meshFrame(dpdx, dpdy, duvdx, duvdy);
    } else {
        f = analyticFrame(SURFACE, uv);
    }
    vec3 n = worldNormal(draw.model, perturbedNormal(f, heightGradient(uv)));
    if (!gl_FrontFacing) n = -n;
    if (VIEW == 1) {
        outColor = vec4(n * 0.5 + 0.5, 1.0);
    } else {
        outColor = vec4(blinnPhong(albedo(duvdx, duvdy) * draw.color.rgb, worldPosition, n), 1.0);
    }
}
