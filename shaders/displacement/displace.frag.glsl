#version 460
#extension GL_GOOGLE_include_directive : require
// Shading of the displaced surface (both paths): lit with the normal of the displaced
// surface, the lecture's N~ = Pu x Pv + Fu (N x Pv) + Fv (Pu x N) at the fragment's (u, v)
// with the shape's exact Pu, Pv (parametric_surfaces.glsl) and the field's exact gradient:
// the bump technique's normal, now on geometry that really moved. The base colour is the
// material module's (surface_material.glsl: any mapping and filter), from the shape's uv, the
// displaced point P~ and that normal in object space.
//   VIEW 0 lit (Blinn-Phong with shadows), 1 the world normal as a colour (n * 0.5 + 0.5),
//        2 which side is seen: front faces green, back faces red (on a closed surface seen
//        from outside any red pixel is a crack or a dropped patch), 3 the wireframe's lines.
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "displaced_surface.glsl"
#include "lighting.glsl"
#include "surface_material.glsl"

layout(constant_id = 0) const int SURFACE = TEXEL_SURFACE_PLANE;
layout(constant_id = 1) const int HEIGHT = TEXEL_HEIGHT_SINE;
layout(constant_id = 3) const int VIEW = 0;

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec3 objectPosition; // P~

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    if (VIEW == 3) {
        outColor = frameOutput(vec3(1.0, 0.85, 0.2));
        return;
    }
    if (VIEW == 2) {
        outColor = gl_FrontFacing ? frameOutput(vec3(0.0, 1.0, 0.0)) : frameOutput(vec3(1.0, 0.0, 0.0));
        return;
    }
    vec2 duvdx = dFdx(uv), duvdy = dFdy(uv);
    SurfaceFrame f = analyticFrame(SURFACE, uv);
    vec2 g;
    if (HEIGHT == TEXEL_HEIGHT_IMAGE) { // as the bump technique: at the level it is seen at
        mat2 t = heightTransform();
        vec2 s = t * uv;
        g = draw.technique.x *
            (transpose(t) * imageHeightGradient(heightMap, s, textureQueryLod(heightMap, s).x));
    } else if (HEIGHT == TEXEL_HEIGHT_SOLID) {
        // Procedural height: Fu = grad F . Pu, Fv = grad F . Pv with the noise's analytic
        // gradient at the undisplaced point (as bump.frag.glsl); a volume's by its central
        // differences at the level it is seen at.
        vec3 gp;
        if (isVolumeHeight(SOLID_KIND)) {
            gp = materialBakedHeightSeen(f.p).yzw;
        } else {
            gp = solidHeight(SOLID_KIND, f.p).yzw;
        }
        gp *= draw.technique.x;
        g = vec2(dot(gp, f.pu), dot(gp, f.pv));
    } else {
        g = heightOffsetGradient(HEIGHT, uv);
    }
    vec3 objectN = perturbedNormal(f, g);
    vec3 n = worldNormal(draw.model, objectN);
    if (!gl_FrontFacing) n = -n;
    if (VIEW == 1) {
        outColor = frameOutput(n * 0.5 + 0.5);
    } else {
        SurfacePoint p = SurfacePoint(uv, duvdx, duvdy, objectPosition, objectN, worldPosition,
                                      gl_FrontFacing);
        outColor = frameOutput(blinnPhong(materialAlbedo(p) * materialTint(), worldPosition, n));
    }
}
