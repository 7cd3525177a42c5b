// Displacement (technique = "displacement") against CPU references written from the documented
// formulas (displacement_reference.h):
//  - every vertex the evaluation (or vertex) shader generates, captured in a storage buffer,
//    is P + F N of its (u, v), for the plane, sphere and torus, by both paths;
//  - closed displaced meshes have no cracks or dropped patches: in the "facing" view no back
//    face and no hole shows, at uniform levels and at adaptive levels that vary across a
//    grazing close-up, and culling on or off draws the same image;
//  - the two paths draw the same image at the same effective resolution, also when the
//    tessellated grid is over what one lavapipe draw can index (it is split into draws);
//  - a displaced sphere's silhouette and its shadow match a CPU ray march of r = 1 + F(u, v)
//    and differ from the undisplaced sphere's.
#include "engine/io/color.h"
#include "engine/io/save_image.h"
#include "engine/reference/solid_textures.h"
#include "engine/render/gpu_scene.h"
#include "engine/render/upload.h"
#include "engine/resources/sampler_cache.h"
#include "engine/scene/scene_loader.h"
#include "engine/scene/solid_texture.h"
#include "passes/displacement/displacement_technique.h"
#include "passes/displacement/patch_batches.h"
#include "passes/frame/frame_renderer.h"
#include "passes/frame/frame_resources.h"
#include "shaders/displacement/displace.tesc.h"
#include "shaders/displacement/displace_capture.tese.h"
#include "shaders/displacement/displace_capture.vert.h"
#include "shaders/displacement/patch.vert.h"
#include "tests/conformance/displacement_reference.h"
#include "tests/harness/gpu_test.h"
#include "tests/harness/image_check.h"

#include <glm/glm.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

namespace texel::test {
namespace {

using displace::dvec2;
using displace::dvec3;

std::string meshText(const std::string& shape, const std::string& material,
                     const std::string& transform = "") {
    return "[[mesh]]\nshape = \"" + shape + "\"\n" + transform + "[mesh.material]\n" +
           "technique = \"displacement\"\ntexture = \"white\"\n" + material;
}

std::string cameraText(glm::vec3 position, glm::vec3 target, float fov) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "[camera]\nposition = [%g, %g, %g]\ntarget = [%g, %g, %g]\nfov = %g\n",
                  position.x, position.y, position.z, target.x, target.y, target.z, fov);
    return buf;
}

std::string sceneText(const std::string& camera, const std::string& body, uint32_t size) {
    return camera + body + "[output]\nwidth = " + std::to_string(size) +
           "\nheight = " + std::to_string(size) + "\nbackground = [0.0, 0.0, 0.0]\n";
}

// Linear RGB of an RGBA16F image.
glm::vec3 hdrAt(const ImageData& hdr, uint32_t x, uint32_t y) {
    const uint16_t* p = hdr.data<uint16_t>() + 4 * (size_t(y) * hdr.width + x);
    return {halfToFloat(p[0]), halfToFloat(p[1]), halfToFloat(p[2])};
}

// Covered pixels (anything but the black background).
std::vector<bool> coverage(const ImageData& hdr) {
    std::vector<bool> m(size_t(hdr.width) * hdr.height);
    for (uint32_t y = 0; y < hdr.height; ++y)
        for (uint32_t x = 0; x < hdr.width; ++x) {
            const glm::vec3 c = hdrAt(hdr, x, y);
            m[size_t(y) * hdr.width + x] = c.r + c.g + c.b > 1e-3f;
        }
    return m;
}

// Whether some pixel within `radius` of (x, y) has the other value in `m`.
bool nearEdge(const std::vector<bool>& m, uint32_t size, int x, int y, int radius) {
    const bool v = m[size_t(y) * size + x];
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const int u = x + dx, w = y + dy;
            if (u < 0 || w < 0 || u >= int(size) || w >= int(size)) continue;
            if (m[size_t(w) * size + u] != v) return true;
        }
    return false;
}

class Displacement : public GpuTest {
  protected:
    RenderResult render(const Scene& scene) {
        FrameRenderer renderer(ctx(), allocator(), scene);
        RenderRequest request;
        request.readHdr = true;
        return renderer.render(request);
    }
    RenderResult render(const std::string& text, const std::string& name) {
        return render(loadSceneText(text, name, testOutputDir()));
    }

    struct Captured {
        std::vector<dvec2> uv;
        std::vector<dvec3> world;
        uint32_t generated = 0;
    };
    // Draws mesh 0 of `scene` (a displacement draw) with the CAPTURE variant of its path's
    // vertex-generating stage, no fragment shader, and reads back every vertex it generated.
    Captured capture(Scene scene, uint32_t capacity = 1u << 19) {
        checkTechniques(scene);
        const GpuScene gpu(ctx(), allocator(), scene);
        const GpuDraw& draw = gpu.draws()[0];
        SamplerCache samplers(ctx());
        const DisplacementTechnique technique(ctx(), samplers);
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
        desc.bindings = {
            {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_ALL_GRAPHICS},
            {kMappingBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_ALL_GRAPHICS},
            {kDisplacementHeightBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             VK_SHADER_STAGE_ALL_GRAPHICS},
            {kDisplacementCaptureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER,
             VK_SHADER_STAGE_ALL_GRAPHICS},
            {kDisplacementRangeBinding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
             VK_SHADER_STAGE_ALL_GRAPHICS}};
        desc.pushConstantBytes = sizeof(DisplacementConstants);
        desc.depthFormat = kDepthFormat;
        desc.cullMode = VK_CULL_MODE_NONE;
        DisplacementTechnique::specialize(desc.specialization, shape, 0, false);
        const Pipeline pipeline = createGraphicsPipeline(ctx(), desc);

        const FrameUniforms uniforms =
            gpu.frameUniforms(float(extent.width) / float(extent.height));
        Buffer ubo(allocator(), sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                   MemoryUsage::Upload, "frame uniforms");
        ubo.write(&uniforms, sizeof uniforms);
        const VkDeviceSize bytes = 16 + VkDeviceSize(capacity) * 32;
        Buffer points(allocator(), bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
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
        struct Data {
            ImageHandle depth, height, range;
            BufferHandle ubo, points, mapping;
        };
        const DisplacementConstants constants =
            DisplacementTechnique::constantsOf(draw, extent, 0.0f);
        const uint32_t vertices = DisplacementTechnique::vertexCount(shape);
        const Data& data = g.addPass<Data>(
            "displacement capture", PassKind::Graphics,
            [&](PassBuilder& b, Data& d) {
                d.depth = b.depthAttachment(depth, AttachmentLoad::clearDepth(1.0f));
                d.ubo = b.read(uboHandle, Access::UniformGraphics);
                d.mapping = b.read(scene0.mapping, Access::UniformGraphics);
                d.points = b.write(pointsHandle, Access::StorageBufferReadWriteGraphics);
                d.height =
                    b.read(heightImage, shape.tessellated ? Access::SampledTessellationEvaluation
                                                          : Access::SampledVertex);
                if (shape.tessellated) b.read(heightImage, Access::SampledTessellationControl);
                d.range = b.read(rangeImage, shape.tessellated ? Access::SampledTessellationControl
                                                               : Access::SampledVertex);
            },
            [&](const PassResources& res, const Data& d, VkCommandBuffer cmd) {
                VkDescriptorBufferInfo u{res.buffer(d.ubo), 0, sizeof(FrameUniforms)};
                VkDescriptorBufferInfo p{res.buffer(d.points), 0, VK_WHOLE_SIZE};
                VkDescriptorBufferInfo m{res.buffer(d.mapping), 0, sizeof(MappingUniforms)};
                VkDescriptorImageInfo h{sampler, res.view(d.height),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkDescriptorImageInfo r{sampler, res.view(d.range),
                                        VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
                VkWriteDescriptorSet writes[] = {bufferWrite(0, &u),
                                                 bufferWrite(kMappingBinding, &m),
                                                 imageWrite(kDisplacementRangeBinding, &r),
                                                 imageWrite(kDisplacementHeightBinding, &h),
                                                 bufferWrite(kDisplacementCaptureBinding, &p,
                                                             VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)};
                pipeline.bind(cmd);
                pipeline.push(cmd, writes);
                pipeline.pushConstants(cmd, constants);
                vkCmdDraw(cmd, vertices, 1, 0, 0);
            });
        g.exportBuffer(data.points, Access::HostRead);
        g.run(ctx(), allocator());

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
};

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
                capture(loadSceneText(text, "displacement_capture", testOutputDir()));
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
            Scene scene = loadSceneText(text, "displacement_solid", testOutputDir());
            checkTechniques(scene);
            const Material& m = scene.meshes[0].material;
            const glm::dmat4 toFrame = glm::inverse(glm::dmat4(solidFrameToObject(m)));
            ref::SolidParams params;
            params.noise = {m.params.integer("solid_octaves"), m.params.number("solid_lacunarity"),
                            m.params.number("solid_gain"),
                            uint32_t(m.params.integer("solid_seed"))};
            params.frequency = m.params.number("solid_frequency");
            const bump::Surface surface = onSphere ? bump::sphere() : bump::plane();
            const Captured got = capture(scene);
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

// In the "facing" view (front green, back red): back-face pixels and holes in the coverage
// (background pixels the border's background cannot reach).
struct Watertightness {
    uint64_t covered = 0, backFaces = 0, holes = 0;
    // Back-face pixels with another one among their 8 neighbours: a crack along an edge is a
    // line of them, while a lone one is where a silhouette's front and back triangles meet at
    // equal depth (the depth test may pick either there).
    uint64_t clustered = 0;
};

Watertightness watertightness(const ImageData& hdr) {
    const uint32_t w = hdr.width, h = hdr.height;
    const std::vector<bool> covered = coverage(hdr);
    Watertightness out;
    std::vector<bool> outside(size_t(w) * h, false);
    std::vector<std::pair<uint32_t, uint32_t>> stack;
    for (uint32_t x = 0; x < w; ++x)
        stack.push_back({x, 0}), stack.push_back({x, h - 1});
    for (uint32_t y = 0; y < h; ++y)
        stack.push_back({0, y}), stack.push_back({w - 1, y});
    while (!stack.empty()) {
        auto [x, y] = stack.back();
        stack.pop_back();
        const size_t i = size_t(y) * w + x;
        if (covered[i] || outside[i]) continue;
        outside[i] = true;
        if (x > 0) stack.push_back({x - 1, y});
        if (y > 0) stack.push_back({x, y - 1});
        if (x + 1 < w) stack.push_back({x + 1, y});
        if (y + 1 < h) stack.push_back({x, y + 1});
    }
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = size_t(y) * w + x;
            if (!covered[i]) {
                out.holes += !outside[i];
                continue;
            }
            ++out.covered;
            const glm::vec3 c = hdrAt(hdr, x, y);
            out.backFaces += c.r > 0.5f;
        }
    for (uint32_t y = 1; y + 1 < h; ++y)
        for (uint32_t x = 1; x + 1 < w; ++x) {
            if (!(hdrAt(hdr, x, y).r > 0.5f)) continue;
            bool neighbour = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    neighbour |= (dx || dy) && hdrAt(hdr, x + dx, y + dy).r > 0.5f;
            out.clustered += neighbour;
        }
    return out;
}

void print(const std::string& what, const Watertightness& w) {
    std::printf("[ measured ] %s: %llu covered pixels, %llu back-face (%llu clustered), %llu "
                "holes\n",
                what.c_str(), (unsigned long long)w.covered, (unsigned long long)w.backFaces,
                (unsigned long long)w.clustered, (unsigned long long)w.holes);
}

// A closed mesh seen from outside shows only front faces; a crack between patches (or a
// patch culled while visible) shows the back faces behind it, or the background.
TEST_F(Displacement, ClosedMeshesHaveNoCracksAtAnyLevel) {
    struct Shape {
        const char* name;
        const char* material;
    };
    const Shape shapes[] = {
        {"sphere", "height = \"sine\"\nuv_scale = [8.0, 4.0]\nheight_scale = 0.2\n"
                   "height_bias = -0.5\n"},
        {"torus", "height = \"box\"\nuv_scale = [12.0, 4.0]\nheight_scale = 0.08\n"},
    };
    struct View {
        const char* name;
        glm::vec3 position, target;
        float fov;
    };
    // The close-up grazes the surface, so edge levels run from the maximum near the camera to
    // a few at the far side (adaptive levels that differ across the screen); levels from the
    // screen-space error also differ between flat and curved parts.
    const View views[] = {{"whole", {0.6f, 1.2f, 3.2f}, {0, 0, 0}, 40},
                          {"close-up", {0.35f, 1.05f, 0.9f}, {-0.6f, -0.2f, -0.9f}, 70}};
    const char* levels[] = {"tess_uniform_level = 1.0\n", "tess_uniform_level = 2.0\n",
                            "tess_uniform_level = 5.0\n", "tess_uniform_level = 16.0\n",
                            "tess_edge_pixels = 3.0\n",   "tess_edge_pixels = 12.0\n",
                            "tess_error_pixels = 0.3\n"};
    for (const Shape& s : shapes)
        for (const View& v : views)
            for (const char* level : levels) {
                std::string material = std::string(s.material) + level +
                                       "displacement_view = \"facing\"\ntess_patches = 12\n";
                const std::string camera = cameraText(v.position, v.target, v.fov);
                const RenderResult culled = render(
                    sceneText(camera, meshText(s.name, material), 128), "displacement_cracks");
                const RenderResult unculled = render(
                    sceneText(camera, meshText(s.name, material + "displacement_cull = false\n"),
                              128),
                    "displacement_cracks");
                const Watertightness w = watertightness(culled.hdr);
                std::string levelText(level);
                levelText.pop_back();
                print(std::string(s.name) + " " + v.name + ", " + levelText, w);
                EXPECT_GT(w.covered, 2000u);
                EXPECT_EQ(w.clustered, 0u) << s.name << " " << v.name << " " << level;
                EXPECT_LE(w.backFaces, 4u) << s.name << " " << v.name << " " << level;
                // The torus's hole is background enclosed by the torus: only the sphere has none.
                if (std::string(s.name) == "sphere") {
                    EXPECT_EQ(w.holes, 0u) << v.name << " " << level;
                }
                // Culling only drops what cannot be seen.
                EXPECT_EQ(culled.hdr.bytes, unculled.hdr.bytes)
                    << "culling changed the image: " << s.name << " " << v.name << " " << level;
            }
}

// The check above sees back faces: a plane seen from below is all back face. And the seams
// are closed by construction (u = 1 is evaluated as u = 0): a sphere tiled 8.5 times around,
// whose height field jumps there, stays closed by both paths (seen from the seam's side).
TEST_F(Displacement, FacingViewSeesBackFacesAndSeamsAreClosed) {
    const RenderResult below =
        render(sceneText(cameraText({0.3f, -2.0f, 0.4f}, {0, 0, 0}, 60),
                         meshText("plane", "height = \"dome\"\nheight_scale = 0.1\n"
                                           "displacement_view = \"facing\"\n"),
                         96),
               "displacement_below");
    const Watertightness b = watertightness(below.hdr);
    print("plane seen from below", b);
    EXPECT_GT(b.covered, 1000u);
    EXPECT_EQ(b.backFaces, b.covered);

    const std::string camera = cameraText({0.6f, 1.2f, -3.2f}, {0, 0, 0}, 40);
    const std::string material = "height = \"sine\"\nuv_scale = [8.5, 4.0]\nheight_scale = "
                                 "0.2\nheight_bias = -0.5\ndisplacement_view = \"facing\"\n";
    for (const char* path : {"tessellation", "vertex"}) {
        const RenderResult r = render(
            sceneText(camera,
                      meshText("sphere", material + "displacement_path = \"" + path + "\"\n"), 128),
            "displacement_seam");
        const Watertightness w = watertightness(r.hdr);
        print(std::string("sphere tiled 8.5 times around, seen at the seam, ") + path, w);
        EXPECT_EQ(w.clustered, 0u) << path;
        EXPECT_LE(w.backFaces, 4u) << path;
        EXPECT_EQ(w.holes, 0u) << path;
    }
}

// Tessellation at level L on P x P patches and the vertex path's grid of P L cells place the
// same vertices (fractional-odd spacing is even at odd integer levels); the images differ only
// where the two split a cell's quad along different diagonals.
TEST_F(Displacement, TessellationAndVertexPathsAgreeAtEqualResolution) {
    const std::string camera = cameraText({0.5f, 1.0f, 3.0f}, {0, 0, 0}, 40);
    const std::string lights = "[[light]]\ntype = \"directional\"\ndirection = [-0.5, -0.6, "
                               "-0.7]\n";
    const std::string material = "height = \"sine\"\nuv_scale = [8.0, 4.0]\n"
                                 "height_scale = 0.2\nheight_bias = -0.5\nspecular = 0.2\n";
    const RenderResult tess =
        render(sceneText(camera,
                         lights + meshText("sphere", material + "tess_patches = 16\n"
                                                                "tess_uniform_level = 5.0\n"),
                         160),
               "displacement_paths");
    const RenderResult vert =
        render(sceneText(camera,
                         lights + meshText("sphere", material + "displacement_path = \"vertex\"\n"
                                                                "vertex_grid = 80\n"),
                         160),
               "displacement_paths");
    Tolerance t;
    t.threshold = 4.0 / 255.0;
    // Measured on lavapipe: 0.8 % of the pixels over 4/255, RMSE 0.013 (whole pixels flip on
    // the bumpy outline, which the two triangulations place a fraction of a pixel apart).
    t.maxFractionOver = 0.015;
    t.maxRmse = 0.02;
    const ImageDiff d = checkImage("displacement_paths", tess.display, vert.display, t);
    (void)d;
}

// lavapipe numbers a draw's tessellated vertices with 16-bit indices (patch_batches.h): 5 x 5
// patches at level 63 make 102 400 points, over the 65 536 one draw can index, so the technique
// splits them (into a draw per patch, its batch size). In one draw the later patches' triangles
// join the wrong vertices (flat sheets across the plane). The image must match the vertex path's
// grid of the same points (5 x 63 cells), as in the test above; at 96 x 96 the tessellation stays
// cheap.
TEST_F(Displacement, TessellationOverLavapipesIndexLimitDrawsWhole) {
    const std::string camera = cameraText({0.2f, 2.0f, 1.5f}, {0, 0, 0}, 55);
    const std::string lights = "[[light]]\ntype = \"directional\"\ndirection = [-0.5, -0.6, "
                               "-0.7]\n";
    const std::string material = "height = \"dome\"\nuv_scale = [3.0, 3.0]\n"
                                 "height_scale = 0.15\nspecular = 0.2\n";
    const uint32_t points = 25 * quadDomainPointBound(63.0f, TessSpacing::FractionalOdd, 64);
    const RenderResult tess =
        render(sceneText(camera,
                         lights + meshText("plane", material + "tess_patches = 5\n"
                                                               "tess_uniform_level = 63.0\n"),
                         96),
               "displacement_index_limit");
    const RenderResult vert =
        render(sceneText(camera,
                         lights + meshText("plane", material + "displacement_path = \"vertex\"\n"
                                                               "vertex_grid = 315\n"),
                         96),
               "displacement_index_limit");
    std::printf("[ measured ] 5 x 5 patches at level 63: %u tessellated points (one draw can "
                "index %u), drawn in %zu draws\n",
                points, kTessIndexLimit, patchBatches(25, points / 25).size());
    EXPECT_GT(points, kTessIndexLimit) << "the case should exceed lavapipe's index range";
    Tolerance t;
    t.threshold = 4.0 / 255.0;
    t.maxFractionOver = 0.015;
    t.maxRmse = 0.02;
    const ImageDiff d = checkImage("displacement_index_limit", tess.display, vert.display, t);
    (void)d;
}

struct MaskComparison {
    uint64_t pixels = 0, edge = 0, mismatched = 0;
};

// GPU mask against a CPU one, pixels within `radius` of the CPU mask's edge not compared.
MaskComparison compareMasks(const std::vector<bool>& gpu, const std::vector<bool>& cpu,
                            uint32_t size, int radius,
                            const std::vector<bool>* consider = nullptr) {
    MaskComparison c;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const size_t i = size_t(y) * size + x;
            if (consider && !(*consider)[i]) continue;
            ++c.pixels;
            if (nearEdge(cpu, size, int(x), int(y), radius)) {
                ++c.edge;
                continue;
            }
            c.mismatched += gpu[i] != cpu[i];
        }
    return c;
}

// The displaced sphere r = 1 + F(u, v) changes the outline: the GPU's matches a CPU ray march
// of that surface (camera_rays.h, no projection matrix) except within a pixel of its edge, and
// differs from the undisplaced sphere's.
TEST_F(Displacement, SilhouetteMatchesRayMarchOfTheDisplacedSphere) {
    constexpr uint32_t kSize = 160;
    const Camera camera{{0.0f, 0.4f, 3.6f}, {0, 0, 0}, {0, 1, 0}, 40.0f};
    displace::DisplacedSphere sphere;
    sphere.field = {"sine", {6, 3}, 0.24, -0.5};
    const std::vector<bool> plain = [&] {
        std::vector<bool> m(kSize * kSize);
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x) {
                const Ray r = pixelRay(camera, kSize, kSize, x, y);
                const glm::dvec3 o(r.origin), d(r.direction);
                const double b = glm::dot(o, d), q = glm::dot(o, o) - 1.0;
                m[y * kSize + x] = b * b - q >= 0 && -b > 0;
            }
        return m;
    }();
    std::vector<bool> displaced(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(camera, kSize, kSize, x, y);
            displaced[y * kSize + x] =
                sphere.hit(glm::dvec3(r.origin), glm::dvec3(r.direction)).has_value();
        }
    for (const char* path : {"tessellation", "vertex"}) {
        const std::string text = sceneText(
            cameraText(camera.position, camera.target, camera.fov),
            meshText("sphere", std::string("height = \"sine\"\nuv_scale = [6.0, 3.0]\n"
                                           "height_scale = 0.24\nheight_bias = -0.5\n"
                                           "displacement_view = \"facing\"\n"
                                           "displacement_path = \"") +
                                   path + "\"\n" +
                                   (std::string(path) == "tessellation" ? "tess_edge_pixels = 4.0\n"
                                                                        : "vertex_grid = 256\n")),
            kSize);
        const std::vector<bool> gpu = coverage(render(text, "displacement_silhouette").hdr);
        const MaskComparison withDisplacement = compareMasks(gpu, displaced, kSize, 1);
        const MaskComparison withoutDisplacement = compareMasks(gpu, plain, kSize, 1);
        uint64_t outlineChange = 0;
        for (size_t i = 0; i < displaced.size(); ++i)
            outlineChange += displaced[i] != plain[i];
        std::printf("[ measured ] silhouette, %s: %llu pixels differ from the ray-marched "
                    "displaced sphere beyond 1 px of its edge (%llu edge pixels), %llu from the "
                    "undisplaced sphere (the CPU outlines differ in %llu pixels)\n",
                    path, (unsigned long long)withDisplacement.mismatched,
                    (unsigned long long)withDisplacement.edge,
                    (unsigned long long)withoutDisplacement.mismatched,
                    (unsigned long long)outlineChange);
        EXPECT_LE(withDisplacement.mismatched, 3u) << path;
        EXPECT_GT(withoutDisplacement.mismatched, 300u) << path;
    }
}

// Shadows come from the displaced surface (the technique's own depth-only variant in the
// shadow pass): a displaced sphere's shadow on a plane matches the CPU's rays toward the light
// against the ray-marched surface except within 2 px of the shadow's edge, and not the round
// shadow of the undisplaced sphere.
TEST_F(Displacement, ShadowMatchesRayMarchOfTheDisplacedSphere) {
    constexpr uint32_t kSize = 192;
    const glm::dvec3 centre(0.0, 1.4, 0.0);
    const glm::dvec3 toLight = -glm::normalize(glm::dvec3(-0.3, -1.0, -0.2));
    // Looking down at the shadow (around (-0.42, 0, -0.28)) past the sphere.
    const Camera camera{{-0.3f, 4.6f, 2.4f}, {-0.42f, 0.0f, -0.28f}, {0, 1, 0}, 36.0f};
    displace::DisplacedSphere sphere;
    sphere.centre = centre;
    sphere.field = {"sine", {4, 2}, 0.4, -0.5};
    std::vector<bool> onPlane(kSize * kSize, false), shadowed(kSize * kSize, false),
        roundShadow(kSize * kSize, false);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Ray r = pixelRay(camera, kSize, kSize, x, y);
            const glm::dvec3 o(r.origin), d(r.direction);
            const double tPlane = -o.y / d.y;
            if (tPlane <= 0) continue;
            const glm::dvec3 p = o + tPlane * d;
            if (std::abs(p.x) > 3.0 || std::abs(p.z) > 3.0) continue;
            const std::optional<double> tSphere = sphere.hit(o, d, 2e-3);
            if (tSphere && *tSphere < tPlane) continue; // the sphere itself
            const size_t i = y * kSize + x;
            onPlane[i] = true;
            shadowed[i] = sphere.hit(p, toLight, 2e-3).has_value();
            const glm::dvec3 q = p - centre;
            const double b = glm::dot(q, toLight), c = glm::dot(q, q) - 1.0;
            roundShadow[i] = b * b - c >= 0 && -b > 0;
        }
    const std::string text =
        cameraText(camera.position, camera.target, camera.fov) + R"(
[[light]]
type = "directional"
direction = [-0.3, -1.0, -0.2]
shadow = true
shadow_map_size = 2048
[[mesh]]
shape = "plane"
scale = [3.0, 1.0, 3.0]
[mesh.material]
texture = "white"
ambient = 0.0
specular = 0.0
)" +
        meshText("sphere",
                 "height = \"sine\"\nuv_scale = [4.0, 2.0]\nheight_scale = 0.4\n"
                 "height_bias = -0.5\nambient = 0.0\nspecular = 0.0\n",
                 "translate = [0.0, 1.4, 0.0]\n") +
        "[output]\nwidth = 192\nheight = 192\nbackground = [0.0, 0.0, 0.0]\n";
    const ImageData hdr = render(text, "displacement_shadow").hdr;
    const float lit = float(toLight.y); // N.L on the plane, white, intensity 1
    std::vector<bool> gpu(kSize * kSize);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x)
            gpu[y * kSize + x] = hdrAt(hdr, x, y).r < 0.5f * lit;
    const MaskComparison displaced = compareMasks(gpu, shadowed, kSize, 2, &onPlane);
    const MaskComparison round = compareMasks(gpu, roundShadow, kSize, 2, &onPlane);
    uint64_t shadowPixels = 0, differ = 0;
    for (size_t i = 0; i < onPlane.size(); ++i)
        if (onPlane[i]) shadowPixels += shadowed[i], differ += shadowed[i] != roundShadow[i];
    std::printf("[ measured ] shadow: %llu plane pixels, %llu in the displaced sphere's shadow "
                "(CPU), %llu mismatched beyond 2 px of its edge (%llu edge pixels); against the "
                "undisplaced sphere's shadow %llu mismatched (the CPU shadows differ in %llu)\n",
                (unsigned long long)displaced.pixels, (unsigned long long)shadowPixels,
                (unsigned long long)displaced.mismatched, (unsigned long long)displaced.edge,
                (unsigned long long)round.mismatched, (unsigned long long)differ);
    EXPECT_GT(shadowPixels, 500u);
    EXPECT_LE(displaced.mismatched, 5u);
    EXPECT_GT(round.mismatched, 300u);
}

// A height image (smooth random gray texels, read with explicit levels of detail where vertices are
// made, a different level per patch edge) keeps the sphere closed too, at uniform and adaptive
// levels; culling (frustum only, for images) draws the same image as none.
TEST_F(Displacement, HeightImageKeepsTheSurfaceClosed) {
    // Random values on an 8 x 8 grid, interpolated bilinearly (periodic) to 64 x 64 texels:
    // rough, but without spikes that would fold the surface over itself at coarse levels.
    ImageData gray = ImageData::make(64, 64, 1, PixelType::U8, ColorSpace::Linear);
    std::mt19937 rng(9);
    float grid[8][8];
    for (auto& row : grid)
        for (float& v : row)
            v = float(rng() % 256);
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) {
            const float fx = x / 8.0f, fy = y / 8.0f;
            const int x0 = int(fx), y0 = int(fy);
            const float ax = fx - x0, ay = fy - y0;
            const float v =
                (1 - ay) * ((1 - ax) * grid[y0][x0] + ax * grid[y0][(x0 + 1) % 8]) +
                ay * ((1 - ax) * grid[(y0 + 1) % 8][x0] + ax * grid[(y0 + 1) % 8][(x0 + 1) % 8]);
            gray.bytes[y * 64 + x] = std::byte(uint8_t(v));
        }
    const std::filesystem::path file = testOutputDir() / "displacement_height.png";
    std::filesystem::create_directories(file.parent_path());
    saveImage(file, gray);
    // The last: range levels (tess_error_bound = "range", the min-max chain's bound per edge).
    const char* levels[] = {"tess_uniform_level = 3.0\n", "tess_edge_pixels = 2.0\n",
                            "tess_edge_pixels = 10.0\n", "tess_error_pixels = 1.0\n"};
    const std::string camera = cameraText({0.35f, 1.05f, 0.9f}, {-0.6f, -0.2f, -0.9f}, 70);
    for (const char* path : {"tessellation", "vertex"})
        for (const char* level : levels) {
            // The vertex path reads neither the levels nor culling (setting them is an error).
            const bool vertex = std::string(path) == "vertex";
            if (vertex && level != levels[0]) continue;
            const std::string material = "height = \"" + file.string() +
                                         "\"\nuv_scale = [2.0, 1.0]\nheight_scale = 0.15\n"
                                         "height_bias = -0.5\ndisplacement_view = \"facing\"\n"
                                         "displacement_path = \"" +
                                         path + "\"\n" + (vertex ? "" : level);
            const RenderResult culled =
                render(sceneText(camera, meshText("sphere", material), 128), "displacement_image");
            const RenderResult unculled =
                render(sceneText(camera,
                                 meshText("sphere",
                                          material + (vertex ? "" : "displacement_cull = false\n")),
                                 128),
                       "displacement_image");
            const Watertightness w = watertightness(culled.hdr);
            std::string levelText(vertex ? "its default vertex_grid\n" : level);
            levelText.pop_back();
            print(std::string("sphere with a height image, ") + path + ", " + levelText, w);
            EXPECT_GT(w.covered, 2000u);
            EXPECT_EQ(w.clustered, 0u) << path << " " << level;
            EXPECT_LE(w.backFaces, 4u) << path << " " << level;
            EXPECT_EQ(w.holes, 0u) << path << " " << level;
            EXPECT_EQ(culled.hdr.bytes, unculled.hdr.bytes) << path << " " << level;
        }
}

} // namespace
} // namespace texel::test
