#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (texel-bench-peer's quad ablation, BM_PeerQuadAblation, issue 24): the
// forward pass's fragment shader (shaders/forward/mesh.frag.glsl) for the peer's textured quad
// (uv mapping, an image, opaque, no maps) with one part replaced at a time. The bench
// substitutes a variant for the built-in shader while it creates a renderer's pipelines
// (engine/render/shader_substitute.h); bindings, inputs and push constants are mesh.frag's, and
// the sampler (trilinear or 16x anisotropic) is the material's. With no macro this is mesh.frag
// as the quad compiles it (the copy's fidelity is one row of the table).
// Macros (one variant each, shaders/CMakeLists.txt):
//   BIAS        texture(s, uv, bias) with a bias from a push constant that is 0 at run time
//               (the peer's texture.frag passes its UBO's lodBias so)
//   GRAD        textureGrad with dFdx / dFdy of uv (explicit derivatives)
//   QUERY_LOD   textureLod at textureQueryLod's level (an explicit level: no anisotropy)
//   PEER        the peer's texture.frag: texture(s, uv, bias), Lambert + (R.V)^16 * alpha, with a
//               light at the camera (the peer's lies at its eye), no ambient
//   PEER_NOBIAS the same without the bias argument
//   PEER_OWN_V  with PEER: V normalized apart from L, from its own varying (toEye, location 5 of
//               quad_ablation.vert.glsl), as the peer's texture.frag normalizes inViewVec and
//               inLightVec separately (PEER alone takes V = L, one normalize fewer than the peer)
//   SHADER_ANISO  imageAnisotropic below (probes along the major axis, the
//               sampler trilinear); with SLACK0 its k = ceil(ratio) exactly (the spec's count)
//   CONSTANT    a constant colour: the frame without the surface shader's work
//   UNLIT       the base colour's tap alone, no lighting (not texel's picture): the floor of any
//               lighting, texel's or the peer's, around the same tap
// Lighting (issues 24 and 20: texel's lighting is what the peer's shader does not pay), each on
// a copy of lighting.glsl's blinnPhongUnit as it was before these rows changed it (a normalize
// of the directional light per pixel, a `continue` past an unlit light, pow with the pushed
// exponent), for the quad's one directional light without shadows (ablatedBlinnPhong below;
// LIGHT_COPY alone is the old code; production is now the last three replacements at once):
//   LIGHT_COPY       the copy, nothing replaced
//   NO_AMBIENT       without the ambient term (not texel's picture)
//   NO_CONTINUE      the `continue` past unlit lights replaced by a select (the same picture)
//   DIR_UNIT         the directional light's direction used as the CPU normalized it, not
//                    normalized again per pixel
//   SHININESS_CONST  pow(x, 32.0): the exponent a constant, as a specialization constant folds it
//   SHININESS_SQUARES x^32 by five squarings (an integer exponent, constant: multiplies only)
//   VIEW_VS          the vector to the eye interpolated from the vertex stage (location 5,
//                    quad_ablation.vert.glsl) instead of eye - position per pixel
//   NO_SPECULAR      no specular term at all (not texel's picture)
#define TEXEL_DRAW_TECHNIQUE_VEC4
#ifdef SLACK0
#define TEXEL_ANISO_SLACK 0.0
#endif
#include "../common/lighting.glsl"
#include "../common/surface_material.glsl"

#if defined(NO_AMBIENT) || defined(NO_CONTINUE) || defined(DIR_UNIT) || \
    defined(SHININESS_CONST) || defined(SHININESS_SQUARES) || defined(VIEW_VS) || \
    defined(NO_SPECULAR)
#define LIGHT_COPY
#endif
#if defined(VIEW_VS) || defined(PEER_OWN_V)
layout(location = 5) in vec3 toEye;
#endif

// filter = anisotropic on an image, in the shader: the footprint's longer derivative (in texels)
// cut into k pieces along itself, each a trilinear probe of the piece's footprint (textureGrad
// with major / k and the minor derivative, so the sampler takes the level of the larger of the
// two), averaged -- the probes along the major axis that EXT_texture_filter_anisotropic and
// the Vulkan specification describe, and functionTextureAnisotropic's analogue for images. k =
// ceil(ratio - TEXEL_ANISO_SLACK) <= 16 for ratio = |major| / |minor|: a footprint less than 1.25
// times longer than wide is one trilinear probe (the major axis' level, as trilinear takes).
// The sampler is trilinear. Measured slower than llvmpipe's own anisotropic (EWA) sampler: a
// texture read inside a loop costs far more than one outside (BENCHMARKS.md, "The quad's
// anisotropy"), so this is not texel's filter.
#ifndef TEXEL_ANISO_SLACK
#define TEXEL_ANISO_SLACK 0.25
#endif
vec4 imageAnisotropic(vec2 uv, vec2 dx, vec2 dy) {
    vec2 size = vec2(textureSize(baseTexture, 0));
    bool xMajor = dot(dx * size, dx * size) >= dot(dy * size, dy * size);
    vec2 major = xMajor ? dx : dy, minor = xMajor ? dy : dx;
    float ratio = length(major * size) / max(length(minor * size), 1e-12);
    int k = clamp(int(ceil(ratio - TEXEL_ANISO_SLACK)), 1, 16);
#ifdef TEXEL_ANISO_K
    k = TEXEL_ANISO_K;
#endif
    vec4 sum = vec4(0.0);
    vec2 piece = major / float(k);
    for (int i = 0; i < k; ++i)
        sum += textureGrad(baseTexture, uv + (float(i) + 0.5 - 0.5 * float(k)) * piece, piece, minor);
    return sum / float(k);
}

#include "../common/mesh_varyings.glsl"

layout(location = 0) out vec4 outColor;

#ifdef PEER_NOBIAS
#define PEER
#endif

#ifdef LIGHT_COPY
// lighting.glsl's blinnPhongUnit before these rows, as the quad compiles it (TEXEL_LIGHTS = 1, a directional
// light, TEXEL_SHADOWS false), with one part replaced by the macros above.
vec3 ablatedBlinnPhong(vec3 albedo, vec3 position, vec3 n, vec3 v) {
#ifdef NO_AMBIENT
    vec3 result = vec3(0.0);
#else
    vec3 result = draw.shading.x * albedo;
#endif
    int lights = TEXEL_LIGHTS >= 0 ? TEXEL_LIGHTS : frame.lightCount.x;
    for (int i = 0; i < lights; ++i) {
        float visibility = shadowVisibility(i, position);
        vec3 l;
        vec3 radiance = frame.lightColor[i].rgb;
        if (!isPointLight(i)) {
#ifdef DIR_UNIT
            l = -frame.lightVector[i].xyz;
#else
            l = normalize(-frame.lightVector[i].xyz);
#endif
        } else {
            vec3 d = frame.lightVector[i].xyz - position;
            l = normalize(d);
            radiance /= max(dot(d, d), 1e-4);
        }
        float nl = max(dot(n, l), 0.0);
#ifndef NO_CONTINUE
        if (nl <= 0.0) continue;
#endif
        radiance *= visibility;
        vec3 h = normalize(l + v);
        float c = max(dot(n, h), 0.0);
#if defined(NO_SPECULAR)
        float spec = 0.0;
#elif defined(SHININESS_CONST)
        float spec = draw.shading.y * pow(c, 32.0);
#elif defined(SHININESS_SQUARES)
        float c2 = c * c, c4 = c2 * c2, c8 = c4 * c4, c16 = c8 * c8;
        float spec = draw.shading.y * (c16 * c16);
#else
        float spec = draw.shading.y * pow(c, draw.shading.z);
#endif
#ifdef NO_CONTINUE
        spec = nl > 0.0 ? spec : 0.0;
#endif
        result += radiance * (albedo * nl + vec3(spec));
    }
    return result;
}
#endif

vec4 baseSample(vec2 s) {
    float bias = draw.shading.w; // "unused": 0, but not known to the compiler
#if defined(PEER_NOBIAS)
    return texture(baseTexture, s);
#elif defined(BIAS) || defined(PEER)
    return texture(baseTexture, s, bias);
#elif defined(GRAD)
    return textureGrad(baseTexture, s, dFdx(s), dFdy(s));
#elif defined(SHADER_ANISO)
    return imageAnisotropic(s, dFdx(s), dFdy(s));
#elif defined(QUERY_LOD)
    return textureLod(baseTexture, s, textureQueryLod(baseTexture, s).x);
#else
    return texture(baseTexture, s);
#endif
}

void main() {
#ifdef CONSTANT
    outColor = frameOutput(vec3(0.5, 0.4, 0.3));
#elif defined(UNLIT)
    vec2 s = mat2(draw.uvTransform.xy, draw.uvTransform.zw) * uv;
    outColor = frameOutput(baseSample(s).rgb * draw.color.rgb);
#elif defined(PEER)
    vec2 s = mat2(draw.uvTransform.xy, draw.uvTransform.zw) * uv;
    vec4 color = baseSample(s);
    vec3 N = normalize(worldNormal);
    vec3 L = normalize(frame.cameraPosition.xyz - worldPosition);
#ifdef PEER_OWN_V
    vec3 V = normalize(toEye);
#else
    vec3 V = L;
#endif
    vec3 R = reflect(-L, N);
    vec3 diffuse = max(dot(N, L), 0.0) * vec3(1.0);
    float specular = pow(max(dot(R, V), 0.0), 16.0) * color.a;
    outColor = frameOutput(diffuse * color.rgb + specular);
#else
    bool front = gl_FrontFacing;
    vec2 s = mat2(draw.uvTransform.xy, draw.uvTransform.zw) * uv;
    vec3 albedo = baseSample(s).rgb * draw.color.rgb;
    vec3 n = front ? worldNormal : -worldNormal;
#if defined(VIEW_VS)
    vec3 radiance = ablatedBlinnPhong(albedo, worldPosition, normalize(n), normalize(toEye));
#elif defined(LIGHT_COPY)
    vec3 radiance = ablatedBlinnPhong(albedo, worldPosition, normalize(n),
                                      normalize(frame.cameraPosition.xyz - worldPosition));
#else
    vec3 radiance = blinnPhong(albedo, worldPosition, n);
#endif
    radiance += draw.technique.rgb;
    outColor = frameOutput(radiance);
#endif
}
