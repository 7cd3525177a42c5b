#pragma once
// CPU mirrors of shaders/common/frame.glsl: the per-frame uniform block and per-draw push
// constants of the mesh passes. Layouts are std140/std430 with vec4-only members, so the
// C++ structs match without padding rules to remember.
#include "engine/scene/scene.h"

#include <glm/glm.hpp>

namespace texel {

constexpr int kMaxLights = 4;
// A directional light's shadow map is one layer of the shadow-map array, a point light's six
// (cube faces +X, -X, +Y, -Y, +Z, -Z).
constexpr int kMaxShadowLayers = 6 * kMaxLights;

struct FrameUniforms {
    glm::mat4 viewProj;
    glm::vec4 cameraPosition;          // xyz; w = camera far distance
    glm::vec4 lightVector[kMaxLights]; // w = 0 directional (travel direction), 1 point (position)
    glm::vec4 lightColor[kMaxLights];
    glm::ivec4 lightCount;
    // Shadow maps (lighting.glsl): per light x = its first layer of the shadow-map array
    // (-1: no shadow), y = PCF radius in texels, z = 1 / map size, w = 0 directional (one
    // layer), 1 point (six, by the major axis of position - light); per layer world -> clip.
    glm::vec4 shadow[kMaxLights];
    glm::mat4 shadowLayerViewProj[kMaxShadowLayers];
    // The inverse of viewProj: clip space -> world (a background's ray through a pixel).
    glm::mat4 invViewProj;
    // x: the exposure a surface shader applies itself with direct display output (frame.glsl's
    // frameOutput); a value, so a live exposure change creates no pipeline.
    glm::vec4 display;
};

struct DrawConstants {
    glm::mat4 model;
    glm::vec4 color;
    glm::vec4 shading;     // ambient, specular, shininess, unused
    glm::vec4 uvTransform; // 2x2 column-major: R(uv_rotate) * diag(uv_scale) (xy, zw columns)
};
static_assert(sizeof(DrawConstants) <= 128, "push constants must fit the guaranteed 128 bytes");

// Per-draw texture-mapping parameters (std140 uniform, set 0 binding 2 of the forward pass):
// they do not fit next to DrawConstants in 128 bytes of push constants.
// The most terms a "sines" texture sums (solid_texture.h; material.glsl's TEXEL_MAX_SINES).
inline constexpr int kMaxSines = 16;

struct MappingUniforms {
    // Rows of the affine object -> projection-frame transform:
    //   q_i = dot(toFrame[i].xyz, p) + toFrame[i].w,  q = B^T (p - centre) / scale,
    // B = (R, U, A): A the normalized axis, R, U completing a right-handed frame (projectionFrame).
    glm::vec4 toFrame[3];
    glm::ivec4 mode;   // x Mapping, y MappingInverse, z SeamHandling, w FunctionTexture
    glm::vec4 params;  // x triplanar sharpness
    glm::ivec4 filter; // x TextureFilter (shaders/common/filters.glsl)
    // Solid textures (engine/scene/solid_texture.h; zero for other textures): rows of the
    // affine object -> solid-frame transform, then the parameters solid_textures.glsl reads.
    glm::vec4 solidFrame[3];
    glm::ivec4 solidInts;    // x solid_octaves, y solid_seed
    glm::vec4 solidNoise;    // x solid_frequency, y solid_lacunarity, z solid_gain, w bake extent
    glm::vec4 solidWood;     // x wood_rings, y wood_turbulence, z wood_sharpness, w wood_grain
    glm::vec4 solidMarble;   // x marble_frequency, y marble_turbulence, z sines_offset
    // Wood's grain noise frequency per axis of the solid frame (wood_grain_frequency across,
    // divided by wood_grain_stretch along y); its two colours in linear RGB, decoded from the
    // sRGB codes of wood_light and wood_dark as function_textures.glsl's srgbBytes decodes.
    glm::vec4 solidWoodGrain;
    glm::vec4 solidWoodLight, solidWoodDark;
    // texture = "sines" (Gardner's sum of sinusoids, engine/scene/solid_texture.h): term i's
    // frequency vector (xyz) and phase (w), its amplitude in component i % 4 of sinesAmplitude[i
    // / 4]; solidInts.z terms.
    glm::vec4 sinesWave[kMaxSines];
    glm::vec4 sinesAmplitude[kMaxSines / 4];
};

// Material::filter as the shader's TEXEL_FILTER_* value (the index in textureFilterNames()).
enum class TextureFilter : int { Nearest = 0, Bilinear, Trilinear, Anisotropic, Sat, Reference };
TextureFilter textureFilterOf(const std::string& name);

// The projection frame's basis for an axis: A = normalize(axis); "up" reference +Y, or -Z / +Z
// when A is (anti)parallel to Y; R = normalize(cross(up, A)), U = cross(A, R). For A = +Z this
// is the lecture's frame (R = X, U = Y); for the default A = +Y it is R = X, U = -Z.
struct ProjectionBasis {
    glm::vec3 r, u, a;
};
ProjectionBasis projectionBasis(glm::vec3 axis);

// Vulkan-convention projection: right-handed view looking down -Z, depth in [0,1], and the
// y axis flipped so +Y is up in the image.
glm::mat4 viewMatrix(const Camera& camera);
glm::mat4 projectionMatrix(const Camera& camera, float aspect);

// Camera and lights; every light's shadow slot says "no shadow" (FrameRenderer fills them).
FrameUniforms makeFrameUniforms(const Scene& scene, float aspect);
// The lights alone (camera fields zero): what every view of a frame shares.
FrameUniforms makeLightUniforms(const Scene& scene);
// The camera fields: viewProj, its inverse, the eye and the far distance.
void setViewUniforms(FrameUniforms& uniforms, const glm::mat4& viewProj, glm::vec3 eye, float far);
DrawConstants makeDrawConstants(const MeshInstance& mesh);
MappingUniforms makeMappingUniforms(const Material& material);

} // namespace texel
