// Blinn-Phong lighting (Blinn 1977): diffuse N.L plus specular (N.H)^shininess per light,
// point lights fall off with the inverse square of distance; lights with a shadow map are
// attenuated by percentage-closer filtering of it (Reeves et al. 1987).
#ifndef TEXEL_LIGHTING_GLSL
#define TEXEL_LIGHTING_GLSL
#include "frame.glsl"

// One layer per shadowed directional light, six per point light; compare op LESS_OR_EQUAL, LINEAR (each tap is itself a 2x2
// bilinear PCF), clamped to a border of depth 1 (outside the map is lit). Must match
// kShadowMapsBinding (passes/frame/frame_resources.h).
layout(set = 0, binding = 15) uniform sampler2DArrayShadow shadowMaps;

// False when the frame has no shadow maps (FrameVariant::shadows, set by the technique's
// pipeline as kShadowsConstantId in passes/frame/frame_resources.h): the PCF loop compiles out.
// Every light's slot then says "no shadow" anyway, so the picture is the same either way.
layout(constant_id = 64) const bool TEXEL_SHADOWS = true;
// The scene's light count (FrameVariant::lights), so the light loop has a constant bound
// (llvmpipe unrolls it and pays for no empty slot); -1: the loop reads frame.lightCount.
layout(constant_id = 65) const int TEXEL_LIGHTS = -1;
// Which of those lights are point lights (FrameVariant::pointLights, bit i = light i), so each
// unrolled slot compiles only its own kind's code (llvmpipe runs both sides of a branch on a
// uniform); -1 (or no constant count): the kind is read from lightVector[i].w.
layout(constant_id = 67) const int TEXEL_POINT_LIGHTS = -1;

// Which lights' colours are grey (FrameVariant::greyLights, bit i = light i: r = g = b of
// colour * intensity): read as .rrr, the same numbers, so with a grey material (MATERIAL_GREY)
// every channel's arithmetic is the same and the compiler does it once. 0: read as .rgb.
layout(constant_id = 69) const int TEXEL_GREY_LIGHTS = 0;

bool isGreyLight(int i) { return ((TEXEL_GREY_LIGHTS >> i) & 1) != 0; }

bool isPointLight(int i) {
    if (TEXEL_LIGHTS >= 0 && TEXEL_POINT_LIGHTS >= 0) return ((TEXEL_POINT_LIGHTS >> i) & 1) != 0;
    return frame.lightVector[i].w != 0.0;
}

// Fraction of light i reaching `position`: the mean of a (2r+1)^2 grid of comparisons around
// the point's texel in the light's map (a point light's: the cube face the point is seen in;
// taps past a face's edge read the border and count as lit). The map was rendered with
// slope-scaled depth bias, which covers the receiver's slope across one texel (the bilinear
// comparison's footprint);
// the grid's outer taps are further away, so each tap's reference depth follows the receiver's
// plane to that tap (receiver-plane depth bias, Isidoro 2006): dz/d(uv) from the screen-space
// derivatives of the map coordinates. Call it in uniform control flow (it differentiates).
// The shadow-map layer light i's map holds `position` in (its slot frame.shadow[i] = s has a
// map, s.x >= 0): a directional light's one layer s.x; a point light's (s.w = 1) cube face,
// s.x + 2 axis + (negative side), by the major axis of the direction from the light.
int shadowLayerOf(vec4 s, int i, vec3 position) {
    int layer = int(s.x);
    if (s.w == 1.0) {
        vec3 d = position - frame.lightVector[i].xyz, a = abs(d);
        int axis = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
        layer += 2 * axis + (d[axis] < 0.0 ? 1 : 0);
    }
    return layer;
}

float shadowVisibility(int i, vec3 position) {
    if (!TEXEL_SHADOWS) return 1.0;
    vec4 s = frame.shadow[i];
    if (s.x < 0.0) return 1.0;
    int layer = shadowLayerOf(s, i, position);
    vec4 clip = frame.shadowLayerViewProj[layer] * vec4(position, 1.0);
    vec3 map = vec3(clip.xy / clip.w * 0.5 + 0.5, clip.z / clip.w);
    vec3 dx = dFdx(map), dy = dFdy(map);
    // dz = g . d(uv) along both screen axes: [dx.xy; dy.xy] g = (dx.z, dy.z).
    mat2 rows = transpose(mat2(dx.xy, dy.xy));
    float det = determinant(rows);
    vec2 g = abs(det) > 1e-20 ? inverse(rows) * vec2(dx.z, dy.z) : vec2(0.0);
    // Where a 2x2 quad straddles two cube faces its derivatives mix two projections: no plane.
    if (fwidth(float(layer)) > 0.0) g = vec2(0.0);
    int r = int(s.y);
    // Receivers nearly edge-on to the light would extrapolate far: limit the tilt to the
    // depth change of 64 texels per texel.
    float maxSlope = 64.0 * s.z;
    float sum = 0.0;
    for (int y = -r; y <= r; ++y)
        for (int x = -r; x <= r; ++x) {
            vec2 offset = vec2(x, y) * s.z;
            float ref = map.z + clamp(dot(g, offset), -maxSlope, maxSlope);
            sum += texture(shadowMaps, vec4(map.xy + offset, float(layer), ref));
        }
    return sum / float((2 * r + 1) * (2 * r + 1));
}

// The material's shininess when it is a whole number 1..4095 (MaterialKey::shininess, the
// pipeline variant of every technique whose key holds the material's key); 0: any other
// exponent, or a technique without that key, reads draw.shading.z. Mesa 22.3's NIR turns only
// pow(x, 1), pow(x, 2) and pow(x, 4) into multiplies and llvmpipe computes every other pow as
// exp2(y * log2(x)), two polynomial approximations per pixel, a constant exponent or not; a
// whole exponent known when the pipeline is made is a few multiplies (binary exponentiation:
// the loop unrolls and the bits the exponent lacks fold away; 32 is five squarings), and more
// accurate than the approximations.
layout(constant_id = 68) const int TEXEL_SHININESS = 0;

// c^shininess for c >= 0: the specular lobe of blinnPhongUnit.
float specularPower(float c) {
    if (TEXEL_SHININESS <= 0) return pow(c, draw.shading.z);
    float result = 1.0, square = c;
    for (int bit = 0; bit < 12; ++bit) {
        if (((TEXEL_SHININESS >> bit) & 1) != 0) result *= square;
        square *= square;
    }
    return result;
}

// With the unit normal n and unit direction to the viewer v already at hand (a reflecting
// technique has both: shaders/envmap/env_reflection.inc), so they are not normalized twice.
vec3 blinnPhongUnit(vec3 albedo, vec3 position, vec3 n, vec3 v) {
    vec3 result = draw.shading.x * albedo;
    int lights = TEXEL_LIGHTS >= 0 ? TEXEL_LIGHTS : frame.lightCount.x;
    for (int i = 0; i < lights; ++i) {
        // Before any per-fragment branch: shadowVisibility takes derivatives.
        float visibility = shadowVisibility(i, position);
        vec3 l;
        vec3 radiance = frame.lightColor[i].rgb;
        if (isGreyLight(i)) radiance = frame.lightColor[i].rrr;
        if (!isPointLight(i)) {
            // Unit already: makeLightUniforms normalizes it once on the CPU (llvmpipe would
            // normalize a uniform for every pixel).
            l = -frame.lightVector[i].xyz;
        } else {
            vec3 d = frame.lightVector[i].xyz - position;
            l = normalize(d);
            radiance /= max(dot(d, d), 1e-4);
        }
        float nl = max(dot(n, l), 0.0);
#ifdef TEXEL_LIGHT_VISIBILITY
        // A technique's own occlusion of light i (parallax self-shadowing), defined before the
        // include as a function of (i, l): a march, so only where the light reaches the surface.
        if (nl <= 0.0) continue;
        visibility *= TEXEL_LIGHT_VISIBILITY(i, l);
#endif
        radiance *= visibility;
        vec3 h = normalize(l + v);
        float spec = draw.shading.y * specularPower(max(dot(n, h), 0.0));
        // No specular where the light is behind the surface: a select, not a branch past the
        // light (llvmpipe runs a branch's both sides under lane masks, so a branch only adds
        // the masks' work), the same picture.
        spec = nl > 0.0 ? spec : 0.0;
        result += radiance * (albedo * nl + vec3(spec));
    }
    return result;
}

vec3 blinnPhong(vec3 albedo, vec3 position, vec3 normal) {
    return blinnPhongUnit(albedo, position, normalize(normal),
                          normalize(frame.cameraPosition.xyz - position));
}

#endif
