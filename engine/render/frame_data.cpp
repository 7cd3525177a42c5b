#include "engine/render/frame_data.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "engine/scene/solid_texture.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace texel {

glm::mat4 viewMatrix(const Camera& c) {
    return glm::lookAtRH(c.position, c.target, c.up);
}

glm::mat4 projectionMatrix(const Camera& c, float aspect) {
    glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(c.fov), aspect, c.near, c.far);
    p[1][1] *= -1.0f; // Vulkan's framebuffer y points down
    return p;
}

FrameUniforms makeFrameUniforms(const Scene& scene, float aspect) {
    FrameUniforms u = makeLightUniforms(scene);
    setViewUniforms(u, projectionMatrix(scene.camera, aspect) * viewMatrix(scene.camera),
                    scene.camera.position, scene.camera.far);
    return u;
}

void setViewUniforms(FrameUniforms& u, const glm::mat4& viewProj, glm::vec3 eye, float far) {
    u.viewProj = viewProj;
    u.invViewProj = glm::inverse(viewProj);
    u.cameraPosition = glm::vec4(eye, far); // w: far (filters.glsl)
}

FrameUniforms makeLightUniforms(const Scene& scene) {
    FrameUniforms u{};
    if (scene.lights.size() > size_t(kMaxLights))
        throw InputError("scene '" + scene.name + "': " + std::to_string(scene.lights.size()) +
                         " lights, at most " + std::to_string(kMaxLights) + " are supported");
    int n = 0;
    for (const Light& l : scene.lights) {
        u.lightVector[n] = l.type == Light::Type::Directional
                               ? glm::vec4(glm::normalize(l.direction), 0.0f)
                               : glm::vec4(l.position, 1.0f);
        u.lightColor[n] = glm::vec4(l.color * l.intensity, 0.0f);
        u.shadow[n] = glm::vec4(-1.0f, 0.0f, 0.0f, 0.0f);
        ++n;
    }
    u.lightCount = glm::ivec4(n, 0, 0, 0);
    u.display = glm::vec4(scene.output.exposure, 0.0f, 0.0f, 0.0f);
    return u;
}

DrawConstants makeDrawConstants(const MeshInstance& mesh) {
    const Material& m = mesh.material;
    // uv' = R(uv_rotate) (uv_scale * uv): the columns of R * diag(uv_scale).
    const float a = glm::radians(m.uvRotate), c = std::cos(a), s = std::sin(a);
    const glm::vec4 uvTransform(m.uvScale.x * glm::vec2(c, s), m.uvScale.y * glm::vec2(-s, c));
    return DrawConstants{mesh.transform(), glm::vec4(m.color, 1.0f),
                         glm::vec4(m.ambient, m.specular, m.shininess, 0.0f), uvTransform};
}

ProjectionBasis projectionBasis(glm::vec3 axis) {
    const glm::vec3 a = glm::normalize(axis);
    glm::vec3 up(0, 1, 0);
    if (std::abs(a.y) > 0.999f) up = a.y > 0 ? glm::vec3(0, 0, -1) : glm::vec3(0, 0, 1);
    const glm::vec3 r = glm::normalize(glm::cross(up, a));
    return {r, glm::cross(a, r), a};
}

static_assert(kMaxSines == kMaxSineTerms && kMaxSines % 4 == 0);

namespace {

// function_textures.glsl's srgbBytes, in float with the same operations: sRGB codes 0-255 to
// linear (the shader's constants were decoded there; decoded here, the defaults give the same
// floats, so the pictures stay as they were).
glm::vec3 srgbCodesToLinear(glm::vec3 codes) {
    glm::vec3 l;
    for (int i = 0; i < 3; ++i) {
        const float c = codes[i] / 255.0f;
        l[i] = c > 0.04045f ? std::pow((c + 0.055f) / 1.055f, 2.4f) : c / 12.92f;
    }
    return l;
}

} // namespace

MappingUniforms makeMappingUniforms(const Material& m) {
    MappingUniforms u{};
    const ProjectionBasis b = projectionBasis(m.projectionAxis);
    const glm::vec3 rows[3] = {b.r, b.u, b.a};
    for (int i = 0; i < 3; ++i) {
        const glm::vec3 row = rows[i] / m.projectionScale;
        u.toFrame[i] = glm::vec4(row, -glm::dot(row, m.projectionCenter));
    }
    u.mode =
        glm::ivec4(int(m.mapping), int(m.inverse), int(m.seam), int(functionTextureOf(m.texture)));
    u.params = glm::vec4(m.triplanarSharpness, 0, 0, 0);
    u.filter = glm::ivec4(int(textureFilterOf(m.filter)), 0, 0, 0);
    if (isSolidTexture(m.texture)) {
        const glm::mat4 toFrame = glm::inverse(solidFrameToObject(m));
        for (int i = 0; i < 3; ++i)
            u.solidFrame[i] = glm::vec4(toFrame[0][i], toFrame[1][i], toFrame[2][i], toFrame[3][i]);
        const TechniqueParams& p = m.params;
        u.solidInts = glm::ivec4(p.integer("solid_octaves"), p.integer("solid_seed"), 0, 0);
        u.solidNoise = glm::vec4(p.number("solid_frequency"), p.number("solid_lacunarity"),
                                 p.number("solid_gain"), p.number("solid_bake_extent"));
        u.solidWood = glm::vec4(p.number("wood_rings"), p.number("wood_turbulence"),
                                p.number("wood_sharpness"), p.number("wood_grain"));
        u.solidMarble = glm::vec4(p.number("marble_frequency"), p.number("marble_turbulence"),
                                  p.number("sines_offset"), 0);
        const float grain = float(p.number("wood_grain_frequency"));
        u.solidWoodGrain =
            glm::vec4(grain, grain / float(p.number("wood_grain_stretch")), grain, 0.0f);
        u.solidWoodLight = glm::vec4(srgbCodesToLinear(woodColorCodes(m, "wood_light")), 0.0f);
        u.solidWoodDark = glm::vec4(srgbCodesToLinear(woodColorCodes(m, "wood_dark")), 0.0f);
        if (solidTextureOf(m.texture) == SolidTexture::Sines) {
            const SineTerms terms = sineTermsOf(m);
            u.solidInts.z = int(terms.size());
            for (size_t i = 0; i < terms.size(); ++i) {
                u.sinesWave[i] = glm::vec4(terms[i].frequency, terms[i].phase);
                u.sinesAmplitude[i / 4][int(i % 4)] = terms[i].amplitude;
            }
        }
    }
    return u;
}

TextureFilter textureFilterOf(const std::string& name) {
    const auto& names = textureFilterNames();
    const auto it = std::find(names.begin(), names.end(), name);
    if (it == names.end()) {
        std::string known;
        for (const std::string& n : names)
            known += (known.empty() ? "" : ", ") + n;
        throw InputError("material.filter '" + name + "' is not one of " + known);
    }
    return TextureFilter(it - names.begin());
}

} // namespace texel
