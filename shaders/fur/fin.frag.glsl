#version 460
#extension GL_GOOGLE_include_directive : require
// Fins' fragments (fin.geom.glsl): the strands of the edge seen from the side, one a cell along
// the edge (the shells' strand function's hashed place, length and tapering radius, in one
// dimension), lit like the shells (per pixel) and faded by the fin's angle to the eye.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"

#include "strands.inc"
#include "lighting.glsl"
#include "surface_material.glsl"
#include "fur_lighting.inc"

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition;
layout(location = 3) in vec3 objectNormal;
layout(location = 4) in vec3 worldNormal;
layout(location = 5) in vec3 strandTangent;
layout(location = 6) in vec2 finCoord;
layout(location = 7) flat in float fade;

layout(location = 0) out vec4 outColor; // linear HDR radiance, straight alpha

void main() {
    float x = finCoord.x, h = clamp(finCoord.y, 0.0, 1.0);
    float footprint = max(abs(dFdx(x)) + abs(dFdy(x)), 1e-6);
    SurfacePoint p = SurfacePoint(uv, dFdx(uv), dFdy(uv), objectPosition, objectNormal,
                                  worldPosition, gl_FrontFacing);
    Strand s = strandOf(ivec2(int(floor(x)), DENSITY / 2));
    // The length map at the strand's root: uv and the object position run along the edge at
    // the fin's foot (fin.geom.glsl), so this pixel's are its root's fur coordinates.
    float r = strandRadius(
        s, h, strandLengthScale(furCoordinates(uv, objectPosition, objectNormal)));
    float d = abs(fract(x) - s.centre.x);
    float alpha = r < 0.0 ? 0.0 : clamp(0.5 + (r - d) / footprint, 0.0, 1.0) * fade;
    if (alpha <= 0.0) discard;
    vec4 noTerms[2] = vec4[2](vec4(0.0), vec4(0.0)); // SHADING 1: evaluated here
    vec3 albedo = materialAlbedo(p) * materialTint();
    vec3 color = furLighting(albedo, worldPosition, normalize(strandTangent),
                             normalize(worldNormal), h, noTerms);
    outColor = vec4(color, alpha);
}
