// The interface of the forward vertex shader (forward/mesh.vert.glsl): what it writes and the
// fragment shaders drawn behind it read (forward/mesh.frag.glsl, envmap/envmap.frag.glsl,
// envmap/envmap_probe.frag.glsl and the benches' substitutes for mesh.frag,
// bench/quad_ablation.frag.glsl and bench/solid_ablation.frag.glsl). Declared once, so the
// locations cannot drift apart: the vertex shader defines TEXEL_MESH_VARYINGS_OUT before
// including it (the block as outputs), every fragment shader includes it as it is (inputs).
// Three fragment shaders behind mesh.vert read only the first locations and declare those
// themselves rather than take unused inputs: pattern/pattern.frag.glsl (0-2),
// decal/polygon.frag.glsl (0-2, uv named st) and facets/facets.frag.glsl (0).
#ifndef TEXEL_MESH_VARYINGS_GLSL
#define TEXEL_MESH_VARYINGS_GLSL

#ifdef TEXEL_MESH_VARYINGS_OUT
#define TEXEL_MESH_VARYING out
#else
#define TEXEL_MESH_VARYING in
#endif

layout(location = 0) TEXEL_MESH_VARYING vec3 worldPosition;
layout(location = 1) TEXEL_MESH_VARYING vec3 worldNormal;
layout(location = 2) TEXEL_MESH_VARYING vec2 uv;
// Object space, for the projection mappings computed per fragment (mapping.glsl).
layout(location = 3) TEXEL_MESH_VARYING vec3 objectPosition;
layout(location = 4) TEXEL_MESH_VARYING vec3 objectNormal;

#undef TEXEL_MESH_VARYING
#endif
