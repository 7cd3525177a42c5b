// Solid (3D) textures: a colour for every object-space point, with no uv and no seams (the
// lecture's "三维纹理域的映射"; formulas in engine/scene/solid_texture.h, CPU twin
// engine/reference/solid_textures.h). The point is first moved into the texture's own frame
// (mapping.solidFrame: the inverse of solid_translate/rotate/scale). Which texture is a
// specialization constant of surface_material.glsl (MATERIAL_SOLID); its numbers are in the
// Mapping uniform (every path reads the same block: the bake, bake_solid.comp.glsl, binds the
// material's uniform too). Point-sampled: no filtering over the pixel footprint yet. solid_eval =
// "baked" evaluates it once per texel of a 3D image instead (bake_solid.comp.glsl).
#ifndef TEXEL_SOLID_TEXTURES_GLSL
#define TEXEL_SOLID_TEXTURES_GLSL
#include "function_textures.glsl"
#include "noise.glsl"
#include "noise2d.glsl"
#include "material.glsl"
#include "fourier_sines.glsl"

#define TEXEL_SOLID_NONE 0
#define TEXEL_SOLID_NOISE 1
#define TEXEL_SOLID_FBM 2
#define TEXEL_SOLID_TURBULENCE 3
#define TEXEL_SOLID_WOOD 4
#define TEXEL_SOLID_MARBLE 5
#define TEXEL_SOLID_SINES 6
// 7: spectral, an image texture (the mapped path), not a solid kind in the shader.
// A sweep of a 2D profile (surface_material.glsl, materialSweep); revolved with the flag below.
#define TEXEL_SOLID_SWEEP 8
// 9: spectral3d, a volume made at upload, always sampled as TEXEL_SOLID_BAKED.
#define TEXEL_SOLID_CHECKER3D 10
#define TEXEL_SOLID_VALUE_NOISE 11
#define TEXEL_SOLID_NOISE2D 12
// solid_eval = "baked": the material module samples its 3D image instead (surface_material.glsl).
#define TEXEL_SOLID_BAKED 16
// solid_space = "uv": a flag over the kind; the texture is read at (u, v, 0) instead of at the
// object-space point.
#define TEXEL_SOLID_AT_UV 32
// sweep_mode = "revolve": a flag over TEXEL_SOLID_SWEEP (cleared with AT_UV by & (AT_UV - 1)).
#define TEXEL_SOLID_REVOLVE 64
// A baked grey texture (noise, fbm, turbulence, spectral3d): a flag over TEXEL_SOLID_BAKED; its
// volume holds one channel, read as r = g = b (cleared with AT_UV by & (AT_UV - 1)).
#define TEXEL_SOLID_GREY 128

vec3 toSolidFrame(vec3 p) {
    return vec3(dot(mapping.solidFrame[0].xyz, p) + mapping.solidFrame[0].w,
                dot(mapping.solidFrame[1].xyz, p) + mapping.solidFrame[1].w,
                dot(mapping.solidFrame[2].xyz, p) + mapping.solidFrame[2].w);
}

uint solidSeed() { return uint(mapping.solidInts.y); }
float solidAmplitude() { return fbmAmplitude(mapping.solidInts.x, mapping.solidNoise.z); }
vec4 solidFbm(vec3 q) {
    return fbmNoise(q * mapping.solidNoise.x, mapping.solidInts.x, mapping.solidNoise.y,
                    mapping.solidNoise.z, solidSeed());
}
vec4 solidTurbulence(vec3 q) {
    return turbulenceNoise(q * mapping.solidNoise.x, mapping.solidInts.x, mapping.solidNoise.y,
                           mapping.solidNoise.z, solidSeed());
}

// Rings about the frame's y axis, perturbed by fBm, with a grain stretched along the axis
// (wood_grain_frequency, wood_grain_stretch), from wood_light to wood_dark.
vec3 woodTexture(vec3 q) {
    vec4 w = mapping.solidWood; // rings, turbulence, sharpness, grain
    float r = w.x * length(q.xz) + w.y * solidFbm(q).x;
    float ring = pow(0.5 - 0.5 * cos(6.28318530718 * r), w.z);
    float grain = gradientNoise(q * mapping.solidWoodGrain.xyz, solidSeed() + 101u).x;
    float dark = clamp(ring + w.w * grain, 0.0, 1.0);
    return mix(mapping.solidWoodLight.rgb, mapping.solidWoodDark.rgb, dark);
}

// Perlin's marble: a sine of x whose phase turbulence shifts, through a white-to-vein ramp.
vec3 marbleTexture(vec3 q) {
    vec4 m = mapping.solidMarble; // frequency, turbulence
    float phase = m.x * q.x + m.y * solidTurbulence(q).x / solidAmplitude();
    float t = 0.5 + 0.5 * sin(6.28318530718 * phase);
    return mix(srgbBytes(58.0, 62.0, 78.0), srgbBytes(236.0, 234.0, 228.0), pow(t, 0.3));
}

// Wood's ring darkness (woodTexture's mix factor) and its gradient d/dq in the solid frame:
// the chain rule through r, the ring profile, the grain and the clamp (0 outside (0, 1)).
vec4 woodHeight(vec3 q) {
    vec4 w = mapping.solidWood; // rings, turbulence, sharpness, grain
    float f = mapping.solidNoise.x;
    vec4 n = solidFbm(q);
    float axis = max(length(q.xz), 1e-7);
    float r = w.x * length(q.xz) + w.y * n.x;
    vec3 dr = w.x * vec3(q.x, 0.0, q.z) / axis + w.y * f * n.yzw;
    float c = 0.5 - 0.5 * cos(6.28318530718 * r);
    float ring = pow(c, w.z);
    // d ring / dr = s c^(s-1) pi sin(2 pi r); c^(s-1) is kept finite where c = 0.
    float dring = w.z * pow(max(c, 1e-6), w.z - 1.0) * 3.14159265359 * sin(6.28318530718 * r);
    vec3 scale = mapping.solidWoodGrain.xyz;
    vec4 g = gradientNoise(q * scale, solidSeed() + 101u);
    float dark = ring + w.w * g.x;
    vec3 grad = dring * dr + w.w * scale * g.yzw;
    if (dark <= 0.0 || dark >= 1.0) grad = vec3(0.0);
    return vec4(clamp(dark, 0.0, 1.0), grad);
}

// Marble's ramp input t = 1/2 + 1/2 sin(2 pi phase) (marbleTexture's, before its pow) and its
// gradient d/dq.
vec4 marbleHeight(vec3 q) {
    vec4 m = mapping.solidMarble; // frequency, turbulence
    float f = mapping.solidNoise.x;
    vec4 n = solidTurbulence(q) / solidAmplitude();
    float phase = m.x * q.x + m.y * n.x;
    vec3 dphase = vec3(m.x, 0.0, 0.0) + m.y * f * n.yzw;
    float a = 6.28318530718 * phase;
    return vec4(0.5 + 0.5 * sin(a), 3.14159265359 * cos(a) * dphase);
}

// A solid texture as a height h at object-space point p, with its analytic object-space
// gradient: vec4(h, dh/dp). noise, fbm, turbulence, sines: the grey value; wood: the ring darkness;
// marble: the vein ramp's input (woodHeight, marbleHeight). The frame is affine, q = A p + t, so
// dh/dp = A^T dh/dq (A's rows are solidFrame's xyz).
vec4 solidHeight(int kind, vec3 p) {
    vec3 q = toSolidFrame(p);
    float f = mapping.solidNoise.x;
    vec4 h;
    if (kind == TEXEL_SOLID_NOISE) {
        vec4 n = gradientNoise(q * f, solidSeed());
        h = vec4(0.5 + 0.5 * n.x, 0.5 * f * n.yzw);
    } else if (kind == TEXEL_SOLID_VALUE_NOISE) {
        vec4 n = valueNoise(q * f, solidSeed());
        h = vec4(0.5 + 0.5 * n.x, 0.5 * f * n.yzw);
    } else if (kind == TEXEL_SOLID_NOISE2D) {
        vec3 n = gradientNoise2d(q.xy * f, solidSeed());
        h = vec4(0.5 + 0.5 * n.x, 0.5 * f * n.yz, 0.0);
    } else if (kind == TEXEL_SOLID_FBM) {
        vec4 n = solidFbm(q) / solidAmplitude();
        h = vec4(0.5 + 0.5 * n.x, 0.5 * f * n.yzw);
    } else if (kind == TEXEL_SOLID_TURBULENCE) {
        vec4 n = solidTurbulence(q) / solidAmplitude();
        h = vec4(n.x, f * n.yzw);
    } else if (kind == TEXEL_SOLID_SINES) {
        h = sinesTexture(q);
    } else if (kind == TEXEL_SOLID_WOOD) {
        h = woodHeight(q);
    } else {
        h = marbleHeight(q);
    }
    vec3 g = h.y * mapping.solidFrame[0].xyz + h.z * mapping.solidFrame[1].xyz +
             h.w * mapping.solidFrame[2].xyz;
    return vec4(h.x, g);
}

// A 3D checkerboard: cubes of side 1 / solid_frequency, the one at the frame's origin light, in
// the 2D checker's greys (function_textures.glsl). Point-sampled, like the other solid textures.
vec3 checker3dTexture(vec3 q) {
    vec3 cell = floor(q * mapping.solidNoise.x);
    bool light = mod(cell.x + cell.y + cell.z, 2.0) == 0.0;
    return light ? srgbBytes(230.0, 230.0, 230.0) : srgbBytes(40.0, 40.0, 40.0);
}

// The linear colour of solid texture `kind` at object-space point p.
vec3 solidTextureColor(int kind, vec3 p) {
    vec3 q = toSolidFrame(p);
    if (kind == TEXEL_SOLID_NOISE)
        return vec3(0.5 + 0.5 * gradientNoise(q * mapping.solidNoise.x, solidSeed()).x);
    if (kind == TEXEL_SOLID_FBM) return vec3(0.5 + 0.5 * solidFbm(q).x / solidAmplitude());
    if (kind == TEXEL_SOLID_TURBULENCE) return vec3(solidTurbulence(q).x / solidAmplitude());
    if (kind == TEXEL_SOLID_WOOD) return woodTexture(q);
    if (kind == TEXEL_SOLID_SINES) return vec3(sinesTexture(q).x);
    if (kind == TEXEL_SOLID_CHECKER3D) return checker3dTexture(q);
    if (kind == TEXEL_SOLID_VALUE_NOISE)
        return vec3(0.5 + 0.5 * valueNoise(q * mapping.solidNoise.x, solidSeed()).x);
    if (kind == TEXEL_SOLID_NOISE2D)
        return vec3(0.5 + 0.5 * gradientNoise2d(q.xy * mapping.solidNoise.x, solidSeed()).x);
    return marbleTexture(q);
}

#endif
