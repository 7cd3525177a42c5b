// Displacement's generated vertices (technique = "displacement") against CPU references written
// from the documented formulas (displacement_reference.h): every vertex the evaluation (or
// vertex) shader generates, captured in a storage buffer, is P + F N of its (u, v), for the
// plane, sphere and torus, by both paths; and with height = "solid", P + F(h(q)) N with h the
// solid texture's CPU reference at the object point, or (texture spectral3d) the CPU's trilinear
// sample of the read-back volume there.
#include "engine/reference/solid_textures.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/upload.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/solid_texture.h"
#include "passes/displacement/displacement_technique.h"
#include "passes/frame/frame_resources.h"
#include "passes/procedural/solid_volume.h"
#include "passes/procedural/spectral_field.h"
#include "shaders/displacement/displace.tesc.h"
#include "shaders/displacement/displace_capture.tese.h"
#include "shaders/displacement/displace_capture.vert.h"
#include "shaders/displacement/patch.vert.h"
#include "tests/conformance/displacement_reference.h"
#include "tests/conformance/displacement_scenes.h"
#include "tests/conformance/spectral_readback.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace texel::test {
namespace {

using displace::dvec2;
using displace::dvec3;

struct Captured {
    std::vector<dvec2> uv;
    std::vector<dvec3> world;
    uint32_t generated = 0;
};

// Draws mesh 0 of `scene` (a displacement draw) with the CAPTURE variant of its path's
// vertex-generating stage, no fragment shader, and reads back every vertex it generated.
// `derived`: the scene's derived images (a solid volume), made in its upload.
Captured capture(Context& ctx, Allocator& allocator, Scene scene,
                 const std::vector<DerivedImageRecorder>& derived = {},
                 uint32_t capacity = 1u << 19) {
    checkTechniques(scene);
    const GpuScene gpu(ctx, allocator, scene, {}, {}, derived);
    const GpuDraw& draw = gpu.draws()[0];
    SamplerCache samplers(ctx);
    const DisplacementTechnique technique(ctx, samplers);
    const DisplacementTechnique::Shape shape = technique.shapeOf(*draw.instance);
    const VkExtent2D extent{scene.output.width, scene.output.height};

    GraphicsPipelineDesc desc;
    desc.name = "displacement capture";
    if (shape.tessellated) {
        desc.shaders = {
            {spirvOf(spv_displacement_patch_vert), VK_SHADER_STAGE_VERTEX_BIT},
            {spirvOf(spv_displacement_displace_tesc), VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT},
            {spirvOf(spv_displacement_displace_capture_tese),
             VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT}};
        desc.patchControlPoints = 1;
    } else {
        desc.shaders = {
            {spirvOf(spv_displacement_displace_capture_vert), VK_SHADER_STAGE_VERTEX_BIT}};
    }
    desc.bindings = displacementVertexBindings();
    desc.bindings.push_back({kDisplacementCaptureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
                             VK_SHADER_STAGE_ALL_GRAPHICS});
    desc.pushConstantBytes = sizeof(DisplacementConstants);
    desc.depthFormat = kDepthFormat;
    desc.cullMode = VK_CULL_MODE_NONE;
    DisplacementTechnique::specialize(desc.specialization, shape, 0, false);
    const Pipeline pipeline = createGraphicsPipeline(ctx, desc);

    const FrameUniforms uniforms = gpu.frameUniforms(float(extent.width) / float(extent.height));
    Buffer ubo(allocator, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
               MemoryUsage::Upload, "frame uniforms");
    ubo.write(&uniforms, sizeof uniforms);
    const VkDeviceSize bytes = 16 + VkDeviceSize(capacity) * 32;
    Buffer points(allocator, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
                  "captured vertices");
    const uint32_t header[4] = {0, capacity, 0, 0};
    points.write(header, sizeof header);

    RenderGraph g;
    const BufferState written{VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT};
    const BufferHandle uboHandle =
        g.importBuffer("frame uniforms", ubo.handle(), ubo.size(), written);
    const BufferHandle pointsHandle =
        g.importBuffer("captured vertices", points.handle(), points.size(), written);
    const ImageHandle depth = g.createImage(
        "capture depth", {ImageKind::Image2D, kDepthFormat, extent.width, extent.height});
    // The height image, or (function fields) the base texture standing in.
    const DrawResources scene0 = gpu.import(g).draws[0];
    const ImageHandle heightImage =
        scene0.images.count("height") ? scene0.images.at("height") : scene0.texture;
    // The min-max chain of range levels, or the height image standing in.
    const ImageHandle rangeImage =
        scene0.images.count("height_range") ? scene0.images.at("height_range") : heightImage;
    const VkSampler sampler = samplers.get(SamplerDesc{});
    const VkSampler volumeSampler = MaterialSamplers(ctx, samplers).solid();
    struct Data {
        ImageHandle depth, height, range, volume;
        BufferHandle ubo, points, mapping;
    };
    const DisplacementConstants constants = DisplacementTechnique::constantsOf(draw, extent, 0.0f);
    const uint32_t vertices = DisplacementTechnique::vertexCount(shape);
    const Data& data = g.addPass<Data>(
        "displacement capture", PassKind::Graphics,
        [&](PassBuilder& b, Data& d) {
            d.depth = b.depthAttachment(depth, AttachmentLoad::clearDepth(1.0f));
            d.ubo = b.read(uboHandle, Access::UniformGraphics);
            d.mapping = b.read(scene0.mapping, Access::UniformGraphics);
            d.points = b.write(pointsHandle, Access::StorageBufferReadWriteGraphics);
            d.height = b.read(heightImage, shape.tessellated ? Access::SampledTessellationEvaluation
                                                             : Access::SampledVertex);
            if (shape.tessellated) b.read(heightImage, Access::SampledTessellationControl);
            d.range = b.read(rangeImage, shape.tessellated ? Access::SampledTessellationControl
                                                           : Access::SampledVertex);
            // The solid volume (binding 5), or GpuScene's placeholder.
            d.volume =
                b.read(scene0.solid, shape.tessellated ? Access::SampledTessellationEvaluation
                                                       : Access::SampledVertex);
            if (shape.tessellated) b.read(scene0.solid, Access::SampledTessellationControl);
        },
        [&](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
            VkDescriptorBufferInfo u{res.buffer(d.ubo), 0, sizeof(FrameUniforms)};
            VkDescriptorBufferInfo p{res.buffer(d.points), 0, VK_WHOLE_SIZE};
            VkDescriptorBufferInfo m{res.buffer(d.mapping), 0, sizeof(MappingUniforms)};
            VkDescriptorImageInfo h{sampler, res.view(d.height),
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkDescriptorImageInfo r{sampler, res.view(d.range),
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkDescriptorImageInfo v{volumeSampler, res.view(d.volume),
                                    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            VkWriteDescriptorSet writes[] = {
                bufferWrite(0, &u),
                bufferWrite(kMappingBinding, &m),
                imageWrite(kSolidTextureBinding, &v),
                imageWrite(kDisplacementRangeBinding, &r),
                imageWrite(kDisplacementHeightBinding, &h),
                bufferWrite(kDisplacementCaptureBinding, &p, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)};
            pipeline.bind(cmd);
            pipeline.push(cmd, writes);
            pipeline.pushConstants(cmd, constants);
            vkCmdDraw(cmd, vertices, 1, 0, 0);
        });
    g.exportBuffer(data.points, Access::HostRead);
    g.run(ctx, allocator);

    points.invalidate();
    Captured out;
    std::memcpy(&out.generated, points.mapped(), 4);
    const float* f = reinterpret_cast<const float*>(points.mapped() + 16);
    const uint32_t n = std::min(out.generated, capacity);
    for (uint32_t i = 0; i < n; ++i) {
        out.uv.push_back({f[8 * i], f[8 * i + 1]});
        out.world.push_back({f[8 * i + 4], f[8 * i + 5], f[8 * i + 6]});
    }
    return out;
}

TEST_F(Displacement, GeneratedVerticesAreThePointPlusFAlongTheNormal) {
    if (!ctx().features().vertexPipelineStoresAndAtomics)
        GTEST_SKIP() << "no vertexPipelineStoresAndAtomics: cannot capture vertices";
    struct Case {
        const char* shape;
        bump::Surface surface;
        bump::HeightField field;
    };
    const Case cases[] = {
        {"plane", bump::plane(), {"dome", {3, 3}, 0.15, 0.0}},
        {"sphere", bump::sphere(), {"sine", {8, 4}, 0.1, -0.5}},
        {"torus", displace::torus(), {"box", {12, 4}, 0.05, 0.2}},
    };
    const glm::dvec3 offset(0.25, -0.5, 0.125); // the meshes' translate
    for (const Case& c : cases)
        for (const char* path : {"tessellation", "vertex"}) {
            char material[512];
            // Only the path's own keys: one the path does not read is an input error.
            const bool tess = std::string(path) == "tessellation";
            std::snprintf(
                material, sizeof material,
                "height = \"%s\"\nuv_scale = [%g, %g]\nheight_scale = %g\n"
                "height_bias = %g\ndisplacement_path = \"%s\"\n%s",
                c.field.name.c_str(), c.field.uvScale.x, c.field.uvScale.y, c.field.scale,
                c.field.bias, path,
                tess ? "tess_patches = 8\ntess_edge_pixels = 6.0\ndisplacement_cull = false\n"
                     : "vertex_grid = 96\n");
            const std::string text =
                sceneText(cameraText({0.4f, 1.6f, 2.6f}, {0, -0.3f, 0}, 45),
                          meshText(c.shape, material, "translate = [0.25, -0.5, 0.125]\n"), 128);
            const Captured got =
                capture(ctx(), allocator(), sceneFromText(text, "displacement_capture"));
            ASSERT_GT(got.generated, 0u);
            ASSERT_EQ(got.uv.size(), got.generated) << "capture buffer too small";
            double maxError = 0, maxOffset = 0;
            for (size_t i = 0; i < got.uv.size(); ++i) {
                const dvec2 uv = got.uv[i];
                ASSERT_TRUE(uv.x >= 0 && uv.x <= 1 && uv.y >= 0 && uv.y <= 1)
                    << uv.x << "," << uv.y;
                const dvec3 want = displace::displaced(c.surface, c.field, uv) + offset;
                maxError = std::max(maxError, glm::length(got.world[i] - want));
                maxOffset = std::max(maxOffset, std::abs(c.field.at(uv)));
            }
            std::printf("[ measured ] %s, %s: %u vertices, max |P~ - (P + F N)| = %.2e (|F| up "
                        "to %.3f)\n",
                        c.shape, path, got.generated, maxError, maxOffset);
            EXPECT_LT(maxError, 2e-6) << c.shape << " " << path;
            EXPECT_GT(maxOffset, 0.4 * c.field.scale) << "the surface should really move";
        }
}

// height = "solid": the material's solid texture is h at the undisplaced object point P, so
// every generated vertex is P + height_scale (h(q) + bias) N with q = P in the solid frame, h
// from the CPU reference (engine/reference/solid_textures.h: noise in double). Each solid
// texture on the sphere or the plane, both paths, the solid frame moved and scaled.
TEST_F(Displacement, SolidHeightVerticesArePPlusHOfTheObjectPoint) {
    if (!ctx().features().vertexPipelineStoresAndAtomics)
        GTEST_SKIP() << "no vertexPipelineStoresAndAtomics: cannot capture vertices";
    const char* textures[] = {"noise", "fbm", "turbulence", "wood", "marble"};
    const glm::dvec3 offset(0.25, -0.5, 0.125); // the meshes' translate
    for (const char* texture : textures)
        for (const char* path : {"tessellation", "vertex"}) {
            const bool tess = std::string(path) == "tessellation";
            const bool onSphere = std::string(texture) != "wood";
            const std::string material =
                std::string("height = \"solid\"\nheight_scale = 0.1\nheight_bias = -0.25\n") +
                "displacement_path = \"" + path + "\"\n" +
                (tess ? "tess_patches = 8\ntess_edge_pixels = 6.0\ndisplacement_cull = false\n"
                      : "vertex_grid = 96\n") +
                "solid_frequency = 3.0\nsolid_translate = [0.1, 0.0, -0.2]\n"
                "solid_scale = [1.0, 0.8, 1.25]\nsolid_seed = 11\n";
            std::string text = sceneText(cameraText({0.4f, 1.6f, 2.6f}, {0, -0.3f, 0}, 45),
                                         meshText(onSphere ? "sphere" : "plane", material,
                                                  "translate = [0.25, -0.5, 0.125]\n"),
                                         128);
            text.replace(text.find("texture = \"white\""), 17,
                         std::string("texture = \"") + texture + "\"");
            const Scene scene = checkedSceneFromText(text, "displacement_solid");
            const Material& m = scene.meshes[0].material;
            const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(m)));
            ref::SolidParams params;
            params.noise = {m.params.integer("solid_octaves"), m.params.number("solid_lacunarity"),
                            m.params.number("solid_gain"),
                            uint32_t(m.params.integer("solid_seed"))};
            params.frequency = m.params.number("solid_frequency");
            const bump::Surface surface = onSphere ? bump::sphere() : bump::plane();
            const Captured got = capture(ctx(), allocator(), scene);
            ASSERT_GT(got.generated, 0u);
            ASSERT_EQ(got.uv.size(), got.generated) << "capture buffer too small";
            double maxError = 0, lo = 1e9, hi = -1e9;
            for (size_t i = 0; i < got.uv.size(); ++i) {
                const dvec3 p = surface.point(got.uv[i]);
                const double h =
                    ref::solidHeight(texture, dvec3(toFrame * glm::dvec4(p, 1.0)), params).value;
                const dvec3 want = p + 0.1 * (h - 0.25) * surface.normal(got.uv[i]) + offset;
                maxError = std::max(maxError, glm::length(got.world[i] - want));
                lo = std::min(lo, h), hi = std::max(hi, h);
            }
            std::printf("[ measured ] solid height %s on the %s, %s: %u vertices, max |P~ - (P + "
                        "F(h(q)) N)| = %.2e (h in [%.3f, %.3f])\n",
                        texture, onSphere ? "sphere" : "plane", path, got.generated, maxError, lo,
                        hi);
            // Measured 2.6e-7 (noise) to 1.1e-6 (marble: its sine of turbulence is the steepest).
            EXPECT_LT(maxError, 5e-6) << texture << " " << path;
            EXPECT_GT(hi - lo, 0.2) << "the surface should really move";
        }
}

// height = "solid" with texture spectral3d: h is the baked volume's trilinear value at the
// undisplaced object point P (shaders/common/solid_volume.glsl), so every generated vertex is
// P + height_scale (h(P) + bias) N with h the CPU's trilinear sample of the same volume read back
// (spectral_readback.h: the FFT's halves, which the R16F volume holds). solid_mips = false: the
// volume has level 0 only, so the level the stage asks for (from its vertices' spacing) reads
// it. Tolerance: the sampler's weights may be 8-bit fixed point (1/256 of a texel step, ~1e-3 of
// h here) times height_scale 0.1: 1e-4.
TEST_F(Displacement, SolidVolumeHeightVerticesArePPlusTheVolumeAtTheObjectPoint) {
    if (!ctx().features().vertexPipelineStoresAndAtomics)
        GTEST_SKIP() << "no vertexPipelineStoresAndAtomics: cannot capture vertices";
    const glm::dvec3 offset(0.25, -0.5, 0.125); // the meshes' translate
    const double extent = 1.25;
    SpectralFieldSynth synth(ctx());
    SolidVolumeBaker volumes(ctx(), allocator(), &synth);
    for (const char* shape : {"sphere", "plane"})
        for (const char* path : {"tessellation", "vertex"}) {
            const bool tess = std::string(path) == "tessellation";
            const std::string material =
                std::string("height = \"solid\"\nheight_scale = 0.1\nheight_bias = -0.5\n") +
                "displacement_path = \"" + path + "\"\n" +
                (tess ? "tess_patches = 8\ntess_edge_pixels = 6.0\ndisplacement_cull = false\n"
                      : "vertex_grid = 96\n") +
                "solid_eval = \"baked\"\nsolid_resolution = 32\nsolid_bake_extent = 1.25\n"
                "solid_mips = false\nspectral_beta = 2.5\nsolid_seed = 9\n";
            std::string text =
                sceneText(cameraText({0.4f, 1.6f, 2.6f}, {0, -0.3f, 0}, 45),
                          meshText(shape, material, "translate = [0.25, -0.5, 0.125]\n"), 128);
            text.replace(text.find("texture = \"white\""), 17, "texture = \"spectral3d\"");
            const Scene scene = checkedSceneFromText(text, "displacement_spectral3d");
            const SpectralField f = spectralFieldOf(scene.meshes[0].material);
            const std::vector<double> volume = synthesizeField(ctx(), allocator(), f);
            const VolumeSampler sampler{volume, int(f.size)};
            const bump::Surface surface =
                std::string(shape) == "sphere" ? bump::sphere() : bump::plane();
            const Captured got = capture(ctx(), allocator(), scene, {volumes.recorder()});
            ASSERT_GT(got.generated, 0u);
            ASSERT_EQ(got.uv.size(), got.generated) << "capture buffer too small";
            double maxError = 0, lo = 1e9, hi = -1e9;
            for (size_t i = 0; i < got.uv.size(); ++i) {
                const dvec3 p = surface.point(got.uv[i]);
                const double h = sampler.trilinear(p / (2 * extent) + 0.5);
                const dvec3 want = p + 0.1 * (h - 0.5) * surface.normal(got.uv[i]) + offset;
                maxError = std::max(maxError, glm::length(got.world[i] - want));
                lo = std::min(lo, h), hi = std::max(hi, h);
            }
            std::printf("[ measured ] spectral3d 32^3 height on the %s, %s: %u vertices, max |P~ - "
                        "(P + F(h(P)) N)| = %.2e against the CPU's trilinear sample of the volume "
                        "(h in [%.3f, %.3f])\n",
                        shape, path, got.generated, maxError, lo, hi);
            EXPECT_LT(maxError, 1e-4) << shape << " " << path;
            EXPECT_GT(hi - lo, 0.2) << "the surface should really move";
        }
}

} // namespace
} // namespace texel::test
