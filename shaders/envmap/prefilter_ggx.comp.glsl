#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the roughness-prefiltered cube: at each texel's direction N, the environment
// integrated over a GGX lobe (Trowbridge-Reitz, alpha = roughness^2), importance-sampled:
//   prefiltered(N) = sum_i env(L_i) (N.L_i) / sum_i (N.L_i),  H_i ~ D_GGX(H) (N.H),
//   L_i = reflect(-V, H_i) with V = N
// (Karis 2013's split-sum prefilter: the view is taken along the normal, so the lobe is
// isotropic about R). Each sample reads the source cube at the mip whose texel solid angle
// matches the sample's share of the lobe, 1 / (count pdf) (Krivanek and Colbert 2008's
// filtered importance sampling; pdf = D / 4 when V = N), so few samples do not alias. Their
// "+1" level bias is left out: against a Monte Carlo reference of a smooth environment it
// doubled the error (tests/conformance/envmap_sphere_test.cpp, 0.0138 against 0.0061 at 0.4).
// Roughness 0 reads the source's level 0 at the texel's centre: the cube itself, unchanged.
#include "environment.glsl"
layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0) uniform samplerCube source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray level;

layout(push_constant) uniform Params {
    int size;          // of this level
    int sourceSize;    // the source cube's level 0
    int sampleCount;
    float roughness;   // perceptual; alpha = roughness^2
} pc;

// Van der Corput's radical inverse in base 2: the Hammersley set (i / n, radicalInverse(i)).
float radicalInverse(uint bits) {
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return float(bits) * 2.3283064365386963e-10;
}

void main() {
    ivec3 id = ivec3(gl_GlobalInvocationID);
    if (id.x >= pc.size || id.y >= pc.size) return;
    vec3 n = envCubeDirection(id.z, (vec2(id.xy) + 0.5) / float(pc.size) * 2.0 - 1.0);
    if (pc.roughness == 0.0) {
        imageStore(level, id, vec4(textureLod(source, envCubeVector(n), 0.0).rgb, 1.0));
        return;
    }
    float a = pc.roughness * pc.roughness, a2 = a * a;
    vec3 up = abs(n.y) < 0.999 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, n)), b = cross(n, t);
    float texelSolidAngle = 4.0 * ENV_PI / (6.0 * float(pc.sourceSize * pc.sourceSize));
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int i = 0; i < pc.sampleCount; ++i) {
        vec2 xi = vec2((float(i) + 0.5) / float(pc.sampleCount), radicalInverse(uint(i)));
        // GGX's half vector: phi uniform, cos(theta)^2 = (1 - xi) / (1 + (a^2 - 1) xi).
        float phi = 2.0 * ENV_PI * xi.x;
        float cosTheta = sqrt((1.0 - xi.y) / (1.0 + (a2 - 1.0) * xi.y));
        float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
        vec3 h = normalize(t * (sinTheta * cos(phi)) + b * (sinTheta * sin(phi)) + n * cosTheta);
        vec3 l = 2.0 * dot(n, h) * h - n;
        float nl = dot(n, l);
        if (nl <= 0.0) continue;
        float d = a2 / (ENV_PI * pow(cosTheta * cosTheta * (a2 - 1.0) + 1.0, 2.0));
        float sampleSolidAngle = 1.0 / (float(pc.sampleCount) * d * 0.25 + 1e-6);
        float lod = max(0.5 * log2(sampleSolidAngle / texelSolidAngle), 0.0);
        sum += textureLod(source, envCubeVector(l), lod).rgb * nl;
        weight += nl;
    }
    imageStore(level, id, vec4(sum / max(weight, 1e-6), 1.0));
}
