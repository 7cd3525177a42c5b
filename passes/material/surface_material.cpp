#include "passes/material/surface_material.h"

#include "engine/core/error.h"
#include "engine/render/builtin_textures.h"
#include "engine/render/frame_data.h"
#include "engine/scene/model_images.h"
#include "engine/scene/solid_texture.h"
#include "passes/frame/frame_resources.h"
#include "passes/material/footprint_anisotropy.h"
#include "passes/material/solid_magnification.h"

#include <glm/trigonometric.hpp>

#include <cmath>

namespace texel {
namespace {

// surface_material.glsl's constant_id values.
enum : uint32_t {
    kUberId = kFirstMaterialConstantId,
    kMappingId,
    kInverseId,
    kSeamId,
    kFunctionId,
    kFilterId,
    kSolidId,
    kGreyId,
};
static_assert(kGreyId <= kLastMaterialConstantId);
constexpr int kSolidAtUv = 32;  // TEXEL_SOLID_AT_UV, a flag over the kind
constexpr int kSolidRevolve = 64; // TEXEL_SOLID_REVOLVE: a sweep revolved, not extruded
constexpr int kSolidGrey = 128;   // TEXEL_SOLID_GREY: a baked volume of one grey channel

} // namespace

int shininessConstantOf(float shininess) {
    return shininess >= 1.0f && shininess <= 4095.0f && shininess == std::floor(shininess)
               ? int(shininess)
               : 0;
}

namespace {

// The base colour's choices of MaterialKey::of.
MaterialKey textureKeyOf(const Material& m, bool uber) {
    // The spectral field is an image made at upload (GpuScene binds it as the base texture), so
    // it is mapped and filtered as one: the path below.
    if (const SolidTexture solid = solidTextureOf(m.texture);
        solid != SolidTexture::None && solid != SolidTexture::Spectral) {
        MaterialKey k;
        k.uber = uber;
        // Baked: the shader samples the 3D image, whatever the function was (TEXEL_SOLID_BAKED).
        k.solid = isBakedSolid(m) ? kSolidBaked | (isGreySolid(m) ? kSolidGrey : 0) : int(solid);
        if (isSolidAtUv(m)) k.solid |= kSolidAtUv;
        if (solid == SolidTexture::Sweep) {
            // The profile: an image (bound as the base texture) or a function texture.
            if (m.params.choice("sweep_mode") == "revolve") k.solid |= kSolidRevolve;
            k.function = m.params.isImage(kSweepProfileImage)
                             ? int(FunctionTexture::Image)
                             : int(functionTextureOf(m.params.choice(kSweepProfileImage)));
        }
        return k;
    }
    const TextureFilter filter = textureFilterOf(m.filter);
    const FunctionTexture fn = functionTextureOf(m.texture);
    MaterialKey k;
    if (uber) {
        // One pipeline per filter family, the rest read from MappingUniforms at run time.
        k.uber = true;
        k.filter = int(filter == TextureFilter::Sat || filter == TextureFilter::Reference
                           ? filter
                           : TextureFilter::Trilinear);
        return k;
    }
    k.mapping = int(m.mapping);
    // The inverse matters for the cylinder and sphere only; the seam for every projection
    // (uv mapping uses implicit derivatives whatever it says).
    if (m.mapping == Mapping::Cylindrical || m.mapping == Mapping::Spherical)
        k.inverse = int(m.inverse);
    if (m.mapping != Mapping::UV) k.seam = int(m.seam);
    k.function = int(fn);
    k.filter = int(filter);
    if (fn == FunctionTexture::Image) {
        // The sampler does the filtering: the four sampler filters run the same shader code.
        if (filter != TextureFilter::Sat && filter != TextureFilter::Reference)
            k.filter = int(TextureFilter::Trilinear);
    } else {
        // Functions: nearest = bilinear (a point sample), sat = trilinear (the analytic box).
        if (filter == TextureFilter::Bilinear) k.filter = int(TextureFilter::Nearest);
        if (filter == TextureFilter::Sat) k.filter = int(TextureFilter::Trilinear);
    }
    return k;
}

} // namespace

MaterialKey MaterialKey::of(const Material& m, bool uber) {
    MaterialKey k = textureKeyOf(m, uber);
    // In uber mode too: it measures the material's run-time choices against their variants,
    // and both must draw the same picture (ForwardVariants) through the same lighting.
    k.shininess = shininessConstantOf(m.shininess);
    k.grey = (k.solid & kSolidGrey) != 0 && m.color.r == m.color.g && m.color.g == m.color.b;
    return k;
}

void MaterialKey::specialize(SpecializationConstants& c) const {
    c.set(kUberId, uber);
    c.set(kMappingId, int32_t(mapping));
    c.set(kInverseId, int32_t(inverse));
    c.set(kSeamId, int32_t(seam));
    c.set(kFunctionId, int32_t(function));
    c.set(kFilterId, int32_t(filter));
    c.set(kSolidId, int32_t(solid));
    c.set(kGreyId, grey);
    c.set(kShininessConstantId, int32_t(shininess));
}

std::string MaterialKey::name() const {
    return std::string(uber ? "uber " : "") + "map" + std::to_string(mapping) + " inv" +
           std::to_string(inverse) + " seam" + std::to_string(seam) + " fn" +
           std::to_string(function) + " filter" + std::to_string(filter) +
           (solid ? " solid" + std::to_string(solid) : "") +
           (shininess ? " n" + std::to_string(shininess) : "") + (grey ? " grey" : "");
}

std::vector<DescriptorBinding> materialDescriptorBindings() {
    const VkShaderStageFlags fragment = VK_SHADER_STAGE_FRAGMENT_BIT;
    return {{kBaseTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment},
            {kMappingBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, fragment},
            {kSatTableBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, fragment},
            {kSatMeanBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, fragment},
            {kSolidTextureBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, fragment}};
}

namespace {
SamplerDesc solidVolumeSampler(bool levelZero) {
    SamplerDesc s; // trilinear
    s.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    if (levelZero) s.maxLod = 0.0f;
    return s;
}
} // namespace

MaterialSamplers::MaterialSamplers(Context& ctx, SamplerCache& samplers)
    : samplers_(samplers), maxAnisotropy_(ctx.features().samplerAnisotropy ? 16.0f : 1.0f),
      solid_(samplers.get(solidVolumeSampler(false))),
      solidLevelZero_(samplers.get(solidVolumeSampler(true))) {}

VkSampler MaterialSamplers::of(const Material& m) const {
    SamplerDesc s; // trilinear, repeat
    if (m.filter == "nearest") {
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter == "bilinear") {
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter == "anisotropic") {
        s.maxAnisotropy = maxAnisotropy_;
    } else if (m.filter == "reference") {
        // texelFetch of level 0 only; the sampler's state is not used.
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (m.filter != "trilinear" && m.filter != "sat") {
        throw InputError("material.filter '" + m.filter +
                         "' is not supported (nearest, bilinear, trilinear, anisotropic, sat, "
                         "reference)");
    }
    return samplers_.get(withModelImageWrap(s, m.texture));
}

MaterialSampling MaterialSamplers::resolve(const Material& m, const GpuDraw& draw,
                                           MaterialFootprint footprint) const {
    MaterialSampling s;
    s.base = of(m);
    // uv mapping of an image (the spectral field is one too) on a planar mesh whose uv is one
    // affine map: the footprints are the plane's (footprint_anisotropy.h).
    const SolidTexture solid = solidTextureOf(m.texture);
    if (footprint.image && m.filter == "anisotropic" && m.mapping == Mapping::UV &&
        functionTextureOf(m.texture) == FunctionTexture::Image &&
        (solid == SolidTexture::None || solid == SolidTexture::Spectral) && draw.mesh &&
        draw.mesh->planarUv && draw.texture) {
        const VkExtent3D e = draw.texture->extent();
        const double a = glm::radians(double(m.uvRotate)), c = std::cos(a), sn = std::sin(a);
        // texel = diag(width, height) R(uv_rotate) diag(uv_scale) uv (frame_data.cpp).
        const glm::dmat2 uvTransform(glm::dvec2(c, sn) * double(m.uvScale.x),
                                     glm::dvec2(-sn, c) * double(m.uvScale.y));
        s.texelsPerUv = glm::dmat2(double(e.width), 0.0, 0.0, double(e.height)) * uvTransform;
        s.isotropic = samplers_.get(withModelImageWrap(SamplerDesc{}, m.texture)); // trilinear
    }
    if (footprint.solid && isBakedSolid(m) && !isSolidAtUv(m))
        s.solidTexelsPerUnit = float(m.params.integer("solid_resolution") /
                                     (2.0 * m.params.number("solid_bake_extent")));
    return s;
}

std::vector<SurfaceBinding> MaterialSamplers::bindings(const FrameResources& frame,
                                                       const GpuDraw& draw,
                                                       const DrawResources& r,
                                                       const MaterialSampling& s) const {
    const glm::mat4& model = draw.constants.model;
    // Trilinear where this view's footprints are provably all but round: as close to the exact
    // footprint as llvmpipe's anisotropic filter, or closer, at a fraction of its reads.
    const bool isotropic =
        s.isotropic != VK_NULL_HANDLE && frame.variant.isotropicWhenRound &&
        draw.mesh->planarUv &&
        footprintAnisotropyBound(frame.camera, frame.extent, model, *draw.mesh->planarUv,
                                 s.texelsPerUv) <= kIsotropicRatio;
    // Level 0 alone where this view provably magnifies the volume: the same picture.
    const bool levelZero = s.solidTexelsPerUnit > 0.0f &&
                           frame.variant.solidLevelZeroWhenMagnified &&
                           solidVolumeMagnified(frame.camera, frame.extent, model,
                                                draw.mesh->bounds, s.solidTexelsPerUnit);
    return materialBindings(r, isotropic ? s.isotropic : s.base,
                            levelZero ? solidLevelZero_ : solid_);
}

VkSampler MaterialSamplers::forImage(const std::string& image) const {
    SamplerDesc s; // trilinear
    const std::optional<ModelImageName> name = parseModelImageName(image);
    if (name && name->filter == "nearest") {
        s.magFilter = s.minFilter = VK_FILTER_NEAREST;
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    } else if (name && name->filter == "bilinear") {
        s.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
        s.maxLod = 0.0f;
    }
    return samplers_.get(withModelImageWrap(s, image));
}

SamplerDesc withModelImageWrap(SamplerDesc s, const std::string& image) {
    // A glTF image's sampler wrap modes (engine/scene/model_images.h); REPEAT otherwise.
    if (const std::optional<ModelImageName> name = parseModelImageName(image)) {
        auto mode = [](int gl) {
            return gl == kGlMirroredRepeat ? VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT
                   : gl == kGlClampToEdge  ? VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE
                                           : VK_SAMPLER_ADDRESS_MODE_REPEAT;
        };
        s.addressMode = mode(name->wrapS);
        if (name->wrapT != name->wrapS) s.addressModeV = mode(name->wrapT);
    }
    return s;
}

std::vector<SurfaceBinding> materialBindings(const DrawResources& r, VkSampler baseSampler,
                                             VkSampler solidSampler) {
    return {SurfaceBinding::sampled(kBaseTextureBinding, r.texture, baseSampler),
            SurfaceBinding::uniform(kMappingBinding, r.mapping, sizeof(MappingUniforms)),
            SurfaceBinding::storage(kSatTableBinding, r.satTable),
            SurfaceBinding::storage(kSatMeanBinding, r.satMean, 16),
            SurfaceBinding::sampled(kSolidTextureBinding, r.solid, solidSampler)};
}

} // namespace texel
