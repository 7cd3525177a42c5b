#version 460
#extension GL_GOOGLE_include_directive : require
// Fins (Lengyel et al. 2001): where shells become see-through, at the silhouette, a ribbon
// standing on each edge of the base surface from the root to the tip along the strands' curve
// (strand_curve.inc, the shells' P(h), bent by gravity) in FIN_SEGMENTS straight pieces, faded
// in as the fin turns to face the eye: a fin's normal (across the edge and the surface normal)
// meets the view direction where the edge is on the silhouette, so opacity = FIN_OPACITY
// smoothstep(FIN_FADE_FROM, 1, |fin normal . E|) keeps fins there only. Each edge is drawn once:
// an edge of a closed, consistently wound mesh runs a -> b in one triangle and b -> a in the
// other, and only the triangle with index(a) < index(b) draws it (where uv seams duplicate
// vertices the two sides decide apart).
// Needs the FIN variant of fur.vert.glsl (base surface, vertex indices).
#define TEXEL_DRAW_TECHNIQUE_VEC4
#include "frame.glsl"
#include "strand_curve.inc"

// Straight pieces a fin's ribbon follows the curve in: with the default exponent 2 the chord of
// a piece of h^2 over 1/4 of the height strays 1/64 of the gravity offset (h^2's second
// difference / 8), under a pixel for fur a few dozen pixels long.
const int FIN_SEGMENTS = 4;

layout(triangles) in;
layout(triangle_strip, max_vertices = 6 * (FIN_SEGMENTS + 1)) out;

layout(constant_id = 1) const int DENSITY = 64;
layout(constant_id = 9) const int COORDINATES = 0;
layout(constant_id = 12) const float FIN_OPACITY = 0.5;
// |fin normal . E| = 0.99: the surface normal within ~8 degrees of perpendicular to the view.
const float FIN_FADE_FROM = 0.99;

layout(location = 0) in vec3 inWorldPosition[];
layout(location = 1) in vec2 inUV[];
layout(location = 2) in vec3 inObjectPosition[];
layout(location = 3) in vec3 inObjectNormal[];
layout(location = 4) in vec3 inWorldNormal[];
layout(location = 9) flat in int inVertexId[];

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec2 uv;
layout(location = 2) out vec3 objectPosition;
layout(location = 3) out vec3 objectNormal;
layout(location = 4) out vec3 worldNormal;   // the edge's, for N.L
layout(location = 5) out vec3 strandTangent; // root to tip, world, unit
layout(location = 6) out vec2 finCoord;      // x cells along the edge, y height h in [0, 1]
layout(location = 7) flat out float fade;

// Vertex k's strand at height h: its world position and unit world tangent.
void strandAt(int k, float h, vec3 down, out vec3 position, out vec3 tangent) {
    vec3 n = normalize(inObjectNormal[k]);
    position = (draw.model * vec4(inObjectPosition[k] + furOffset(n, down, h), 1.0)).xyz;
    tangent = normalize(mat3(draw.model) * furTangent(n, down, h));
}

void emit(int k, vec3 position, float along, float h, vec3 n, vec3 t, float f) {
    worldPosition = position;
    uv = inUV[k];
    objectPosition = inObjectPosition[k];
    objectNormal = inObjectNormal[k];
    worldNormal = n;
    strandTangent = t;
    finCoord = vec2(along, h);
    fade = f;
    gl_Position = frame.viewProj * vec4(position, 1.0);
    EmitVertex();
}

void main() {
    vec3 down = furDown(mat3(draw.model));
    for (int e = 0; e < 3; ++e) {
        int a = e, b = (e + 1) % 3;
        if (inVertexId[a] > inVertexId[b]) continue;
        vec3 pa = inWorldPosition[a], pb = inWorldPosition[b];
        vec3 n = normalize(normalize(inWorldNormal[a]) + normalize(inWorldNormal[b]));
        vec3 eye = normalize(frame.cameraPosition.xyz - 0.5 * (pa + pb));
        vec3 across = cross(pb - pa, n);
        if (dot(across, across) < 1e-20) continue;
        float f = FIN_OPACITY * smoothstep(FIN_FADE_FROM, 1.0, abs(dot(normalize(across), eye)));
        if (f <= 0.0) continue;
        // Strand cells along the edge, as the shells count them.
        float cells = COORDINATES == 0
                          ? length(inUV[b] - inUV[a]) * float(DENSITY)
                          : length(inObjectPosition[b] - inObjectPosition[a]) * float(DENSITY);
        // A strip up the ribbon: a's and b's strand at each of the pieces' ends.
        for (int j = 0; j <= FIN_SEGMENTS; ++j) {
            float h = float(j) / float(FIN_SEGMENTS);
            vec3 p, t;
            strandAt(a, h, down, p, t);
            emit(a, p, 0.0, h, n, t, f);
            strandAt(b, h, down, p, t);
            emit(b, p, cells, h, n, t, f);
        }
        EndPrimitive();
    }
}
