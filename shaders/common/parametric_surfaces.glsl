// The built-in parametric shapes at their default sizes (engine/mesh/shapes.h, makeShape), as
// exact functions of (u, v): the point P, its partial derivatives Pu, Pv and the unit outward
// normal N. Shared by the bump and displacement techniques, which take Pu, Pv from here instead
// of from mesh tangents. phi = 2 pi (u - 1/2), so d(phi)/du = 2 pi; the sphere's theta = pi v,
// the torus's theta = 2 pi v. Their parametrization has Pv x Pu outward.
#ifndef TEXEL_PARAMETRIC_SURFACES_GLSL
#define TEXEL_PARAMETRIC_SURFACES_GLSL

#define TEXEL_SURFACE_MESH 0
#define TEXEL_SURFACE_PLANE 1
#define TEXEL_SURFACE_SPHERE 2
#define TEXEL_SURFACE_TORUS 3
#define TEXEL_SURFACE_TEAPOT 4   // Bezier patches: not here (shaders/bump/bump.frag.glsl)
#define TEXEL_SURFACE_CYLINDER 5 // the side here; the caps need the mesh's normal

const float kSurfacePi = 3.14159265358979;

struct SurfaceFrame {
    vec3 p;      // P(u, v), object space
    vec3 pu, pv; // dP/du, dP/dv in object space, with their lengths
    vec3 n;      // unit outward normal
};

// `surface` is one of TEXEL_SURFACE_PLANE, _SPHERE, _TORUS, _CYLINDER (its side) (a constant
// in every caller).
SurfaceFrame analyticFrame(int surface, vec2 uv) {
    SurfaceFrame f;
    if (surface == TEXEL_SURFACE_PLANE) { // P = 2 (u - 1/2, 0, v - 1/2)
        f.p = vec3(2.0 * uv.x - 1.0, 0.0, 2.0 * uv.y - 1.0);
        f.pu = vec3(2.0, 0.0, 0.0);
        f.pv = vec3(0.0, 0.0, 2.0);
        f.n = vec3(0.0, 1.0, 0.0);
        return f;
    }
    float phi = 2.0 * kSurfacePi * (uv.x - 0.5);
    vec3 around = vec3(sin(phi), 0.0, cos(phi)), east = vec3(cos(phi), 0.0, -sin(phi));
    if (surface == TEXEL_SURFACE_SPHERE) { // P = (sin th sin phi, cos th, sin th cos phi)
        float theta = kSurfacePi * uv.y, st = sin(theta), ct = cos(theta);
        f.n = st * around + vec3(0.0, ct, 0.0);
        f.p = f.n;
        f.pu = 2.0 * kSurfacePi * st * east;
        f.pv = kSurfacePi * (ct * around - vec3(0.0, st, 0.0));
        return f;
    }
    if (surface == TEXEL_SURFACE_CYLINDER) { // side: P = (sin phi, 1 - 2 v, cos phi)
        f.n = around;
        f.p = around + vec3(0.0, 1.0 - 2.0 * uv.y, 0.0);
        f.pu = 2.0 * kSurfacePi * east;
        f.pv = vec3(0.0, -2.0, 0.0);
        return f;
    }
    // Torus, R = 0.7, r = 0.3: P = (R + r cos th) around(phi) - r sin th Y.
    float theta = 2.0 * kSurfacePi * uv.y, st = sin(theta), ct = cos(theta);
    f.n = ct * around - vec3(0.0, st, 0.0);
    f.p = (0.7 + 0.3 * ct) * around - vec3(0.0, 0.3 * st, 0.0);
    f.pu = 2.0 * kSurfacePi * (0.7 + 0.3 * ct) * east;
    f.pv = 2.0 * kSurfacePi * 0.3 * (-st * around - vec3(0.0, ct, 0.0));
    return f;
}

// The parameters of the same point with the seams closed: u = 1 is u = 0 on the sphere and
// torus, v = 1 is v = 0 on the torus. Geometry generated from uv on both sides of a seam (the
// displacement technique's patches) then meets bit for bit, without a crack.
vec2 closeSeams(int surface, vec2 uv) {
    if (surface == TEXEL_SURFACE_PLANE) return uv;
    vec2 w = uv;
    if (w.x >= 1.0) w.x = 0.0;
    if (surface == TEXEL_SURFACE_TORUS && w.y >= 1.0) w.y = 0.0;
    return w;
}

// The lecture's normal of the surface moved F along N ("新表面法向量计算"):
//   N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N)      (F small; the Fu Fv (N x N) term is 0)
// which is P~u x P~v with the F Nu, F Nv terms dropped; `g` = (Fu, Fv). Multiplied by the sign
// of (Pu x Pv) . N, so it is outward for any parametrization. Object space, not normalized.
vec3 perturbedNormal(SurfaceFrame f, vec2 g) {
    vec3 c = cross(f.pu, f.pv);
    float side = dot(c, f.n) < 0.0 ? -1.0 : 1.0;
    return side * (c + g.x * cross(f.n, f.pv) + g.y * cross(f.pu, f.n));
}

// An object-space normal to world space by the cofactor of the model matrix (the inverse
// transpose up to a positive factor), normalized.
vec3 worldNormal(mat4 model, vec3 n) {
    mat3 m = mat3(model);
    mat3 cofactor = mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
    return normalize(cofactor * n);
}

#endif
