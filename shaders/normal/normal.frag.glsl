#version 460
#extension GL_GOOGLE_include_directive : require
// Tangent-space normal mapping: the normal map holds, per texel, a unit normal n_t in the
// frame of the surface's tangent T (along +u, the image's +x), bitangent B (along +v: v = 0 is
// the image's top row, so +v runs DOWN the image) and outward normal N, encoded as
// rgb = n_t * 0.5 + 0.5. Decoded n_t = normalize(2 rgb - 1) (a mip level's averaged normals are
// shorter than 1), then in object space
//   n = n_t.r T + g_v B + n_t.b N,   g_v = -green (OpenGL: green points up the image, towards -v)
//                                    g_v = +green (DirectX: green points down the image, +v)
// carried to world space like bump's normal (the cofactor of the model matrix). T, B, N are
// the unit directions of Pu, Pv and N exactly as bump uses them (parametric_surfaces.glsl for
// the built-in shapes, mesh_frame.glsl otherwise); a
// negative uv_scale mirrors the image, so that axis's component changes sign. The normal map is
// read at s = uv_scale * uv (uv_rotate must be 0), trilinear, like the base texture.
// Specialization constants (one pipeline per combination used):
//   SURFACE TEXEL_SURFACE_* (parametric_surfaces.glsl).
// The base colour is the material module's (surface_material.glsl: any mapping and filter).
//   VIEW    0 lit (Blinn-Phong with shadows), 1 the world normal as a colour, n * 0.5 + 0.5.
//   GREEN   0 OpenGL (+Y up the image), 1 DirectX (+Y down the image).
#include "normal_interface.inc"

void main() {
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);
    SurfaceFrame f;
    if (SURFACE == TEXEL_SURFACE_MESH) {
        f = meshFrame(objectPosition, objectNormal, objectTangent, dFdx(objectPosition),
                      dFdy(objectPosition), duvdx, duvdy);
    } else {
        f = analyticFrame(SURFACE, uv);
    }
    mat2 t = mat2(draw.uvTransform.xy, draw.uvTransform.zw); // diag(uv_scale)
    vec3 m = normalize(texture(normalMap, t * uv).rgb * 2.0 - 1.0);
    float alongV = GREEN == 0 ? -m.g : m.g;
    // sign(uv_scale): a mirrored axis runs the image backwards along T or B.
    vec2 mirror = vec2(t[0][0] < 0.0 ? -1.0 : 1.0, t[1][1] < 0.0 ? -1.0 : 1.0);
    vec3 n; // world space, not normalized: blinnPhong normalizes
    if (SURFACE == TEXEL_SURFACE_PLANE) {
        // The plane's T, B, N are +X, +Z, +Y for every pixel, so the cofactor C of the model
        // matrix carries them to its columns: C (a X + b Z + c Y) = a C[0] + b C[2] + c C[1]
        // (worldNormal's product, without the object-space sum).
        mat3 m3 = mat3(draw.model);
        n = mirror.x * m.r * cross(m3[1], m3[2]) + mirror.y * alongV * cross(m3[0], m3[1]) +
            m.b * cross(m3[2], m3[0]);
    } else {
        // Pu, Pv may be 0 at a degenerate point (a pole): fall back to the unperturbed normal.
        vec3 tu = dot(f.pu, f.pu) > 0.0 ? normalize(f.pu) : vec3(0.0);
        vec3 tv = dot(f.pv, f.pv) > 0.0 ? normalize(f.pv) : vec3(0.0);
        n = worldNormal(draw.model, mirror.x * m.r * tu + mirror.y * alongV * tv + m.b * f.n);
    }
    if (!gl_FrontFacing) n = -n;
    if (VIEW == 1) {
        outColor = frameOutput(normalize(n) * 0.5 + 0.5);
    } else {
        SurfacePoint p = SurfacePoint(uv, duvdx, duvdy, objectPosition, objectNormal, worldPosition,
                                      gl_FrontFacing);
        outColor = frameOutput(blinnPhong(materialAlbedo(p) * materialTint(), worldPosition, n));
    }
}
