// The tangent frame of any mesh with uv at a fragment, in parametric_surfaces.glsl's
// SurfaceFrame, for the techniques that perturb a normal along Pu, Pv (bump, normal):
// the screen-space derivatives of position and uv give the triangle's Jacobian,
// [dP/dx dP/dy] = [Pu Pv] [duv/dx duv/dy], so [Pu Pv] = [dP/dx dP/dy] [duv/dx duv/dy]^-1
// (constant over the triangle). Their lengths scale the interpolated tangent T and bitangent
// w (N x T) (`tangent`.w = w: the bitangent runs along +Pv, engine/mesh/mesh.h), whose
// directions vary smoothly across triangles.
#ifndef TEXEL_MESH_FRAME_GLSL
#define TEXEL_MESH_FRAME_GLSL
#include "parametric_surfaces.glsl"

SurfaceFrame meshFrame(vec3 position, vec3 normal, vec4 tangent, vec3 dpdx, vec3 dpdy,
                       vec2 duvdx, vec2 duvdy) {
    SurfaceFrame f;
    f.p = position;
    f.n = normalize(normal);
    vec3 t = normalize(tangent.xyz);
    vec3 b = tangent.w * cross(f.n, t);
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

#endif
