#version 460
#extension GL_GOOGLE_include_directive : require
// The facets technique: each triangle's own plane normal, from the screen-space derivatives of
// the position (so every triangle is flat whatever the mesh's vertex normals say), turned to
// face the camera like the forward pass's back faces.
//   VIEW 0 (facets_view = "lit"): the material colour, Blinn-Phong lit, with shadows.
//   VIEW 1 (facets_view = "normals"): the normal as a colour, n * 0.5 + 0.5.
#include "lighting.glsl"

layout(constant_id = 0) const int VIEW = 0;

layout(location = 0) in vec3 worldPosition;

layout(location = 0) out vec4 outColor; // frameOutput: linear HDR radiance, or display

void main() {
    vec3 n = normalize(cross(dFdx(worldPosition), dFdy(worldPosition)));
    if (dot(n, frame.cameraPosition.xyz - worldPosition) < 0.0) n = -n;
    if (VIEW == 1)
        outColor = frameOutput(n * 0.5 + 0.5);
    else
        outColor = frameOutput(blinnPhong(draw.color.rgb, worldPosition, n));
}
