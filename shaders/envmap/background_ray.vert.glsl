#version 460
#extension GL_GOOGLE_include_directive : require
// Measurement only (BackgroundMeasurement::rays, background_pass.h; not faster than the faces in
// loaded runs: BENCHMARKS.md): the environment background where the view magnifies every face,
// as one triangle over the viewport at the far plane (z = w: depth 1), each corner carrying the cube
// lookup vector of its view ray. A direction d projects to clip (x, y, w) = M d, M the rows x, y
// and w of viewProj's 3x3 part (w = 0: the camera's translation drops out), so the ray through
// NDC (x, y) is d = M^-1 (x, y, 1): linear in the screen, with clip w = 1 > 0 (in front; a
// mirror's oblique near plane changes row z only). Its cube vector (the environment's rotation
// and the z flip, both linear) is then exact at every pixel by noperspective interpolation, not
// normalized (face selection divides by the major axis: no length is needed).
#define TEXEL_ENVIRONMENT_BINDINGS
#include "environment.glsl"
#include "frame.glsl"

layout(location = 0) noperspective out vec3 cubeVector;

void main() {
    vec2 p = vec2((gl_VertexIndex << 1) & 2, gl_VertexIndex & 2) * 2.0 - 1.0;
    mat4 m = frame.viewProj; // m[column][row]
    mat3 xyw = mat3(vec3(m[0][0], m[0][1], m[0][3]), vec3(m[1][0], m[1][1], m[1][3]),
                    vec3(m[2][0], m[2][1], m[2][3]));
    vec3 world = inverse(xyw) * vec3(p, 1.0);
    cubeVector = envCubeVector(envRotate(world, env.rotation.xy));
    gl_Position = vec4(p, 1.0, 1.0);
}
