// Bump mapping's perturbed normal (Blinn 1978, the lecture's "新表面法向量计算"), shared by every
// fragment shader drawn over shaders/bump/bump.vert.glsl's outputs: technique "bump"
// (shaders/bump/bump.frag.glsl) lights with it, "embm" (shaders/envmap/embm.frag.glsl) reflects
// the environment off it. The surface P(u, v) moved F(u, v) along its unit normal N,
// P~ = P + F N, has the normal
//   N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)        (F small; the Fu Fv (N x N) term is 0)
// which is P~u x P~v with the F Nu, F Nv terms dropped. Everything is in object space (F is in
// object units), then N~ goes to world space by the cofactor of the model matrix (the inverse
// transpose up to a positive factor) and is normalized.
// The texel shapes are parametrized with Pv x Pu outward (engine/mesh/shapes.h), so the formula
// gives the inward normal there: N~ is multiplied by the sign of (Pu x Pv) . N, which makes it
// outward for any parametrization. Height up = along the outward N.
// Specialization constants (C++: passes/bump/bump_surface.h):
//   SURFACE 0: Pu, Pv from the mesh's tangent frame, lengths from screen-space derivatives;
//           1 plane, 2 sphere, 3 torus, 5 cylinder: exact Pu, Pv of the built-in shape's
//           parametrization; 4 teapot: Pu, Pv of its Bezier patch, evaluated from the control
//           points at the fragment's (u, v).
//   HEIGHT  TEXEL_HEIGHT_* (height_fields.glsl): a function, or the height image at binding 6,
//           or (SOLID) the material's solid texture at the object point: procedural bump.
// The includer defines TEXEL_DRAW_TECHNIQUE_VEC4 (draw.technique.x = height_scale) and includes
// surface_material.glsl (the solid textures) before this file.
#ifndef TEXEL_BUMP_NORMAL_GLSL
#define TEXEL_BUMP_NORMAL_GLSL

#include "height_fields.glsl"
#include "mesh_frame.glsl"
#include "parametric_surfaces.glsl"

layout(constant_id = 0) const int SURFACE = 0;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;

layout(set = 0, binding = 6) uniform sampler2D heightMap; // HEIGHT == TEXEL_HEIGHT_IMAGE
// SURFACE teapot: 16 control points per patch, index i * 4 + j (i along v, j along u).
layout(set = 0, binding = 7, std430) readonly buffer BezierPatches {
    vec4 controlPoints[];
};

// shaders/bump/bump.vert.glsl's outputs.
layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec4 objectTangent;
layout(location = 5) flat in int bezierPatch;

// The built-in shapes' exact frames (parametric_surfaces.glsl), except the cylinder's caps,
// y = +-1: P = (2 (u - 1/2), y, 2 (v - 1/2) y) (the top's v runs to +Z), told apart from its
// side by the interpolated normal.
SurfaceFrame shapeFrame(vec2 uv) {
    if (SURFACE == TEXEL_SURFACE_CYLINDER && abs(objectNormal.y) > 0.5) {
        float y = sign(objectNormal.y);
        SurfaceFrame f;
        f.p = vec3(2.0 * uv.x - 1.0, y, (2.0 * uv.y - 1.0) * y);
        f.n = vec3(0.0, y, 0.0);
        f.pu = vec3(2.0, 0.0, 0.0);
        f.pv = vec3(0.0, 0.0, 2.0 * y);
        return f;
    }
    return analyticFrame(SURFACE, uv);
}

// The cubic Bernstein polynomials at t and their derivatives.
void bernstein(float t, out vec4 b, out vec4 d) {
    float s = 1.0 - t;
    b = vec4(s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t);
    d = vec4(-3.0 * s * s, 3.0 * s * s - 6.0 * t * s, 6.0 * t * s - 3.0 * t * t, 3.0 * t * t);
}

// Newell's teapot: patch P(u, v) = sum_ij B_i(v) B_j(u) C_ij, so Pu = sum B_i(v) B_j'(u) C_ij and
// Pv = sum B_i'(v) B_j(u) C_ij, exactly (engine/mesh/teapot.h). N = Pu x Pv is outward; where
// a row collapses (the knob, the bottom's centre) Pu = 0 and the vertex normal stands in.
SurfaceFrame teapotFrame(vec2 uv) {
    vec4 bu, du, bv, dv;
    bernstein(uv.x, bu, du);
    bernstein(uv.y, bv, dv);
    SurfaceFrame f;
    f.p = objectPosition;
    f.pu = vec3(0.0);
    f.pv = vec3(0.0);
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            vec3 c = controlPoints[bezierPatch * 16 + i * 4 + j].xyz;
            f.pu += bv[i] * du[j] * c;
            f.pv += dv[i] * bu[j] * c;
        }
    vec3 n = cross(f.pu, f.pv);
    f.n = length(n) > 1e-6 * dot(f.pv, f.pv) ? normalize(n) : normalize(objectNormal);
    return f;
}

// (dF/du, dF/dv): F = height_scale * (h(T uv) + height_bias), T = uv_rotate * uv_scale, so
// grad_uv F = height_scale * T^T grad_s h (the bias drops out).
vec2 heightGradient(vec2 uv) {
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw);
    vec2 s = t * uv;
    vec2 g = vec2(0.0);
    if (HEIGHT == TEXEL_HEIGHT_IMAGE) {
        g = imageHeightGradient(heightMap, s, textureQueryLod(heightMap, s).x);
    } else {
        g = heightFieldGradient(HEIGHT, s);
    }
    return draw.technique.x * (transpose(t) * g);
}

// The unit world-space N~ at this fragment, towards the viewer's side (flipped on back faces).
// Call in uniform control flow (screen-space derivatives).
vec3 bumpWorldNormal() {
    vec3 dpdx = dFdx(objectPosition), dpdy = dFdy(objectPosition);
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);
    SurfaceFrame f;
    if (SURFACE == TEXEL_SURFACE_MESH) {
        f = meshFrame(objectPosition, objectNormal, objectTangent, dpdx, dpdy, duvdx, duvdy);
    } else if (SURFACE == TEXEL_SURFACE_TEAPOT) {
        f = teapotFrame(uv);
    } else {
        f = shapeFrame(uv);
    }
    vec2 fuv;
    if (HEIGHT == TEXEL_HEIGHT_SOLID) {
        // Procedural bump: F = height_scale (h(P) + bias) of the material's solid texture, so
        // Fu = grad F . Pu, Fv = grad F . Pv with the noise's analytic gradient (spectral3d, a
        // baked volume: its central differences, materialBakedHeight).
        int kind = MATERIAL_SOLID & (TEXEL_SOLID_AT_UV - 1);
        vec3 g;
        if (kind == TEXEL_SOLID_BAKED) {
            g = materialBakedHeightSeen(objectPosition).yzw;
        } else {
            g = solidHeight(kind, objectPosition).yzw;
        }
        g *= draw.technique.x;
        fuv = vec2(dot(g, f.pu), dot(g, f.pv));
    } else {
        fuv = heightGradient(uv);
    }
    vec3 n = worldNormal(draw.model, perturbedNormal(f, fuv));
    return gl_FrontFacing ? n : -n;
}

#endif
