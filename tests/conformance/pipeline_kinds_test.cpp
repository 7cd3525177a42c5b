// Every pipeline kind the builders make (tessellated, geometry, instanced, depth-only with a
// bias, wireframe, specialized, per-attachment blending) and a comparison sampler, each built
// and drawn on a 32x32 target, read back through the render graph and checked against
// coverage, barycentrics and depths computed here on the CPU.
#include "engine/core/error.h"
#include "engine/render/pipeline.h"
#include "engine/render/upload.h"
#include "engine/resources/sampler_cache.h"
#include "shaders/test/colour.frag.h"
#include "shaders/test/depth_ramp.vert.h"
#include "shaders/test/fullscreen.vert.h"
#include "shaders/test/instanced.vert.h"
#include "shaders/test/shadow_probe.frag.h"
#include "shaders/test/shifted_copy.geom.h"
#include "shaders/test/spec_colour.frag.h"
#include "shaders/test/spec_value.comp.h"
#include "shaders/test/tri.tesc.h"
#include "shaders/test/tri.tese.h"
#include "shaders/test/tri.vert.h"
#include "shaders/test/two_targets.frag.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <cstring>
#include <functional>
#include <optional>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 32;
constexpr VkFormat kColor = VK_FORMAT_R8G8B8A8_UNORM;

// tri.vert's push constants: a triangle in pixels (y down) and the geometry shader's shift.
struct TriPush {
    std::array<glm::vec2, 3> corners;
    glm::vec2 viewport{kSize, kSize};
    glm::vec2 shift{0, 0};
};

enum class Side { Inside, Outside, Edge };
struct Coverage {
    Side side;
    glm::vec3 bary; // signed barycentrics of the point
};

// Where point p lies against a triangle: within `margin` pixels of an edge's line it is Edge,
// where rasterizers (and a tessellator's rounding) may decide either way.
Coverage classify(const std::array<glm::vec2, 3>& c, glm::vec2 p, float margin = 0.05f) {
    auto cross = [](glm::vec2 a, glm::vec2 b) { return a.x * b.y - a.y * b.x; };
    const float area = cross(c[1] - c[0], c[2] - c[0]);
    Coverage out{Side::Inside, {}};
    bool nearEdge = false;
    for (int i = 0; i < 3; ++i) {
        const glm::vec2 a = c[(i + 1) % 3], b = c[(i + 2) % 3];
        out.bary[i] = cross(b - a, p - a) / area;
        const float distance = out.bary[i] * std::abs(area) / glm::length(b - a); // + inside
        if (distance < -margin) return {Side::Outside, out.bary};
        nearEdge |= distance < margin;
    }
    if (nearEdge) out.side = Side::Edge;
    return out;
}

float segmentDistance(glm::vec2 p, glm::vec2 a, glm::vec2 b) {
    const float t = glm::clamp(glm::dot(p - a, b - a) / glm::dot(b - a, b - a), 0.0f, 1.0f);
    return glm::length(p - (a + t * (b - a)));
}

const uint8_t* px(const ImageData& image, uint32_t x, uint32_t y) {
    return image.data<uint8_t>() + 4 * (y * image.width + x);
}

// Pixels of `image` differing from `want` by more than 1 in some channel.
int mismatches(const ImageData& image, std::array<int, 4> want) {
    int wrong = 0;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x)
            for (int c = 0; c < 4; ++c)
                wrong += std::abs(px(image, x, y)[c] - want[c]) > 1;
    return wrong;
}

ImageDesc imageDesc(VkFormat format) {
    ImageDesc d;
    d.format = format;
    d.width = d.height = kSize;
    return d;
}

GraphicsPipelineDesc triDesc(const std::string& name) {
    GraphicsPipelineDesc d;
    d.name = name;
    d.shaders = {{spirvOf(spv_test_tri_vert), VK_SHADER_STAGE_VERTEX_BIT},
                 {spirvOf(spv_test_colour_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantBytes = sizeof(TriPush);
    d.colorFormats = {kColor};
    d.cullMode = VK_CULL_MODE_NONE; // winding is not what these tests are about
    return d;
}

GraphicsPipelineDesc tessDesc(const std::string& name, float level) {
    GraphicsPipelineDesc d = triDesc(name);
    d.shaders.push_back({spirvOf(spv_test_tri_tesc), VK_SHADER_STAGE_TESSELLATION_CONTROL_BIT});
    d.shaders.push_back({spirvOf(spv_test_tri_tese), VK_SHADER_STAGE_TESSELLATION_EVALUATION_BIT});
    d.patchControlPoints = 3; // topology left at its default: the builder makes it PATCH_LIST
    d.specialization.set(0, level);
    return d;
}

GraphicsPipelineDesc fullscreenDesc(const std::string& name, std::span<const uint32_t> frag) {
    GraphicsPipelineDesc d;
    d.name = name;
    d.shaders = {{spirvOf(spv_test_fullscreen_vert), VK_SHADER_STAGE_VERTEX_BIT},
                 {frag, VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.colorFormats = {kColor};
    d.cullMode = VK_CULL_MODE_NONE;
    return d;
}

class PipelineKinds : public GpuTest {
  protected:
    // One graphics pass into a 32x32 RGBA8 image cleared to transparent black, read back.
    // `vertexBuffers` (host-written) are declared as vertex input and bound at 0, 1, ...
    ImageData render(const std::string& name, const std::function<void(VkCommandBuffer)>& draw,
                     const std::vector<const Buffer*>& vertexBuffers = {}) {
        RenderGraph g;
        const ImageDesc desc = imageDesc(kColor);
        const ImageHandle target = g.createImage(name, desc);
        std::vector<BufferHandle> buffers;
        for (const Buffer* b : vertexBuffers)
            buffers.push_back(
                g.importBuffer(b->name(), b->handle(), b->size(),
                               {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_WRITE_BIT}));
        struct Data {
            ImageHandle target;
            std::vector<BufferHandle> vertices;
        };
        const Data& pass = g.addPass<Data>(
            name, PassKind::Graphics,
            [&](PassBuilder& b, Data& d) {
                d.target = b.colorAttachment(target, AttachmentLoad::clearColor(0, 0, 0, 0));
                for (BufferHandle h : buffers)
                    d.vertices.push_back(b.read(h, Access::VertexBuffer));
            },
            [&draw](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
                std::vector<VkBuffer> vbs;
                for (BufferHandle h : d.vertices)
                    vbs.push_back(r.buffer(h));
                const std::vector<VkDeviceSize> offsets(vbs.size(), 0);
                if (!vbs.empty())
                    vkCmdBindVertexBuffers(cmd, 0, uint32_t(vbs.size()), vbs.data(),
                                           offsets.data());
                draw(cmd);
            });
        Readback readback(allocator(), g, pass.target, desc, name);
        g.run(ctx(), allocator());
        return readback.result();
    }

    ImageData drawTriangle(const Pipeline& p, const TriPush& tri, const std::string& name) {
        return render(name, [&](VkCommandBuffer cmd) {
            p.bind(cmd);
            p.pushConstants(cmd, tri);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    }
};

const TriPush kTriangle{{glm::vec2(3.3f, 2.7f), glm::vec2(28.6f, 6.2f), glm::vec2(9.1f, 29.4f)}};

TEST_F(PipelineKinds, TessellatedTriangleCoversTheSamePixelsAndRunsTheEvaluationShader) {
    const Pipeline plain = createGraphicsPipeline(ctx(), triDesc("plain triangle"));
    const Pipeline fine = createGraphicsPipeline(ctx(), tessDesc("tessellated, level 4", 4.0f));
    const Pipeline coarse = createGraphicsPipeline(ctx(), tessDesc("tessellated, level 1", 1.0f));
    const ImageData a = drawTriangle(plain, kTriangle, "plain triangle");
    const ImageData b = drawTriangle(fine, kTriangle, "tessellated, level 4");
    const ImageData c = drawTriangle(coarse, kTriangle, "tessellated, level 1");

    int inside = 0;
    float fineError = 0, coarseError = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Coverage cov = classify(kTriangle.corners, {x + 0.5f, y + 0.5f});
            if (cov.side == Side::Edge) continue;
            const bool in = cov.side == Side::Inside;
            inside += in;
            for (const ImageData* image : {&a, &b, &c})
                ASSERT_EQ(px(*image, x, y)[3], in ? 255 : 0) << "coverage at " << x << "," << y;
            if (!in) continue;
            for (int i = 0; i < 3; ++i) {
                // The plain triangle interpolates one-hot vertex colours: its barycentrics.
                EXPECT_NEAR(px(a, x, y)[i] / 255.0f, cov.bary[i], 1.5f / 255) << x << "," << y;
                const float squared = cov.bary[i] * cov.bary[i];
                fineError = std::max(fineError, std::abs(px(b, x, y)[i] / 255.0f - squared));
                coarseError = std::max(coarseError, std::abs(px(c, x, y)[i] / 255.0f - squared));
            }
        }
    EXPECT_GT(inside, 250); // the triangle's area is 327 pixels
    // The evaluation shader colours vertices with their squared barycentrics. Level 1 is one
    // triangle whose one-hot corners interpolate to b, not b^2: off by up to 1/4 (at b = 1/2;
    // measured 0.252). Level 4 puts generated vertices close together, where linear
    // interpolation of b^2 errs by at most the weighted variance of b over a small triangle
    // (measured 0.028 on lavapipe).
    EXPECT_GT(coarseError, 0.2f);
    EXPECT_LT(fineError, 0.06f);
}

TEST_F(PipelineKinds, GeometryShaderEmitsAShiftedCopy) {
    TriPush tri{{glm::vec2(2.3f, 3.1f), glm::vec2(13.7f, 8.4f), glm::vec2(5.2f, 27.6f)}};
    tri.shift = {16.0f, 0.0f};
    GraphicsPipelineDesc d = triDesc("shifted copy");
    d.shaders.push_back({spirvOf(spv_test_shifted_copy_geom), VK_SHADER_STAGE_GEOMETRY_BIT});
    const Pipeline p = createGraphicsPipeline(ctx(), d);
    const ImageData image = drawTriangle(p, tri, "shifted copy");

    std::array<glm::vec2, 3> moved = tri.corners;
    for (glm::vec2& c : moved)
        c += tri.shift;
    int red = 0, green = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const glm::vec2 centre(x + 0.5f, y + 0.5f);
            const Side first = classify(tri.corners, centre).side;
            const Side second = classify(moved, centre).side;
            if (first == Side::Edge || second == Side::Edge) continue;
            std::array<int, 4> want = {0, 0, 0, 0};
            if (first == Side::Inside) want = {255, 0, 0, 255}, ++red;
            if (second == Side::Inside) want = {0, 255, 0, 255}, ++green;
            for (int c = 0; c < 4; ++c)
                ASSERT_EQ(px(image, x, y)[c], want[c]) << x << "," << y << " channel " << c;
        }
    EXPECT_GT(red, 100);
    EXPECT_EQ(red, green); // the same triangle moved by whole pixels covers as many
}

TEST_F(PipelineKinds, InstancedSquaresSitAtTheirInstanceOffsets) {
    struct Instance {
        glm::vec2 offset; // pixels
        uint8_t rgba[4];
    };
    static_assert(sizeof(Instance) == 12);
    const glm::vec2 square[6] = {{0, 0}, {4, 0}, {4, 4}, {0, 0}, {4, 4}, {0, 4}};
    const Instance instances[] = {{{2, 2}, {255, 0, 0, 255}},
                                  {{10, 3}, {0, 255, 0, 255}},
                                  {{25, 5}, {0, 0, 255, 255}},
                                  {{4, 20}, {255, 255, 0, 255}},
                                  {{17, 26}, {0, 255, 255, 255}}};
    constexpr uint32_t kInstances = std::size(instances);
    Buffer corners(allocator(), sizeof square, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT,
                   MemoryUsage::Upload, "square corners");
    corners.write(square, sizeof square);
    // Sized for 6 entries, not 5: the validation layer (1.3.239) takes a draw's read of every
    // vertex binding as vertexCount * stride, also for per-instance ones, and would see the
    // read overlap the next buffer in the memory block (a false sync hazard).
    Buffer perInstance(allocator(), std::max<size_t>(kInstances, 6) * sizeof(Instance),
                       VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, MemoryUsage::Upload, "instances");
    perInstance.write(instances, sizeof instances);

    GraphicsPipelineDesc d;
    d.name = "instanced squares";
    d.shaders = {{spirvOf(spv_test_instanced_vert), VK_SHADER_STAGE_VERTEX_BIT},
                 {spirvOf(spv_test_colour_frag), VK_SHADER_STAGE_FRAGMENT_BIT}};
    d.pushConstantBytes = sizeof(glm::vec2);
    d.colorFormats = {kColor};
    d.cullMode = VK_CULL_MODE_NONE;
    d.vertices.stride = sizeof(glm::vec2);
    d.vertices.attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}};
    // The attributes' binding field is left 0: the builder sets it to their binding.
    d.vertexBindings = {{1,
                         sizeof(Instance),
                         VK_VERTEX_INPUT_RATE_INSTANCE,
                         {{1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Instance, offset)},
                          {2, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(Instance, rgba)}}}};
    const Pipeline p = createGraphicsPipeline(ctx(), d);
    const glm::vec2 viewport(kSize, kSize);
    const ImageData image = render("instanced squares",
                                   [&](VkCommandBuffer cmd) {
                                       p.bind(cmd);
                                       p.pushConstants(cmd, viewport);
                                       vkCmdDraw(cmd, 6, kInstances, 0, 0);
                                   },
                                   {&corners, &perInstance});

    std::array<int, kInstances> covered{};
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            std::array<int, 4> want = {0, 0, 0, 0};
            for (uint32_t i = 0; i < kInstances; ++i) {
                const glm::vec2 o = instances[i].offset; // squares on whole pixels: no ties
                if (x >= o.x && x < o.x + 4 && y >= o.y && y < o.y + 4) {
                    want = {instances[i].rgba[0], instances[i].rgba[1], instances[i].rgba[2],
                            instances[i].rgba[3]};
                    ++covered[i];
                }
            }
            for (int c = 0; c < 4; ++c)
                ASSERT_EQ(px(image, x, y)[c], want[c]) << x << "," << y << " channel " << c;
        }
    for (uint32_t i = 0; i < kInstances; ++i)
        EXPECT_EQ(covered[i], 16) << "instance " << i; // each square lies inside the image
}

// depth_ramp.vert: a full-viewport quad whose depth goes linearly from `left` to `right`.
struct Ramp {
    float left, right;
};
float rampDepth(Ramp r, uint32_t x) {
    return r.left + (r.right - r.left) * (x + 0.5f) / kSize;
}

GraphicsPipelineDesc depthOnlyDesc(const std::string& name, DepthBias bias) {
    GraphicsPipelineDesc d;
    d.name = name;
    d.shaders = {{spirvOf(spv_test_depth_ramp_vert), VK_SHADER_STAGE_VERTEX_BIT}};
    d.pushConstantBytes = sizeof(Ramp);
    d.depthFormat = VK_FORMAT_D32_SFLOAT;
    d.depthCompareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    d.cullMode = VK_CULL_MODE_NONE;
    d.depthBias = bias;
    return d;
}

TEST_F(PipelineKinds, DepthOnlyPassWithBiasAndAComparisonSamplerReadingIt) {
    constexpr Ramp kRamp{0.25f, 0.75f}, kFlat{0.5f, 0.5f};
    constexpr float kSlope = (kRamp.right - kRamp.left) / kSize; // dz per pixel, dz/dy = 0
    const Pipeline plain = createGraphicsPipeline(ctx(), depthOnlyDesc("depth", {}));
    const Pipeline biased = createGraphicsPipeline(
        ctx(), depthOnlyDesc("biased depth", {.enable = true, .constant = 4.0f, .slope = 1.0f}));
    const bool clampable = ctx().features().depthBiasClamp;
    const DepthBias clampedBias{.enable = true, .constant = 4.0f, .slope = 1.0f, .clamp = 0.01f};
    Pipeline clamped;
    if (clampable)
        clamped = createGraphicsPipeline(ctx(), depthOnlyDesc("clamped", clampedBias));
    else
        EXPECT_THROW(createGraphicsPipeline(ctx(), depthOnlyDesc("clamped", clampedBias)),
                     InputError);

    SamplerCache samplers(ctx());
    SamplerDesc shadowDesc;
    shadowDesc.magFilter = shadowDesc.minFilter = VK_FILTER_NEAREST; // one comparison, no PCF
    shadowDesc.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    shadowDesc.addressMode = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
    shadowDesc.compareEnable = true;
    shadowDesc.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
    shadowDesc.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
    const VkSampler shadowSampler = samplers.get(shadowDesc);
    SamplerDesc other = shadowDesc;
    other.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK;
    EXPECT_NE(samplers.get(other), shadowSampler); // every field is in the cache key
    other = shadowDesc;
    other.compareEnable = false;
    EXPECT_NE(samplers.get(other), shadowSampler);
    EXPECT_EQ(samplers.get(shadowDesc), shadowSampler);

    GraphicsPipelineDesc probeDesc =
        fullscreenDesc("shadow probe", spirvOf(spv_test_shadow_probe_frag));
    probeDesc.bindings = {
        {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT}};
    struct ProbePush {
        glm::vec2 viewport{kSize, kSize};
        float reference = 0.5f;
    };
    probeDesc.pushConstantBytes = sizeof(ProbePush);
    const Pipeline probe = createGraphicsPipeline(ctx(), probeDesc);

    RenderGraph g;
    const ImageDesc depthDesc = imageDesc(VK_FORMAT_D32_SFLOAT);
    struct DepthPass {
        ImageHandle depth;
    };
    auto depthPass = [&](const std::string& name, const Pipeline& p, std::vector<Ramp> ramps) {
        const ImageHandle image = g.createImage(name, depthDesc);
        return g
            .addPass<DepthPass>(
                name, PassKind::Graphics,
                [&](PassBuilder& b, DepthPass& d) { d.depth = b.depthAttachment(image, 1.0f); },
                [&p, ramps](const PassResources&, const DepthPass&, VkCommandBuffer cmd) {
                    p.bind(cmd);
                    for (const Ramp& r : ramps) {
                        p.pushConstants(cmd, r);
                        vkCmdDraw(cmd, 6, 1, 0, 0);
                    }
                })
            .depth;
    };
    // The flat quad at 0.5 after the ramp: LESS_OR_EQUAL keeps min(ramp, 0.5).
    const ImageHandle plainDepth = depthPass("depth", plain, {kRamp, kFlat});
    const ImageHandle biasedDepth = depthPass("biased depth", biased, {kRamp});
    std::optional<Readback> clampedBack;
    if (clampable)
        clampedBack.emplace(allocator(), g, depthPass("clamped depth", clamped, {kRamp}), depthDesc,
                            "clamped depth");

    struct Probe {
        ImageHandle shadow, out;
    };
    const ImageHandle probeImage = g.createImage("shadow probe", imageDesc(kColor));
    const Probe& probed = g.addPass<Probe>(
        "shadow probe", PassKind::Graphics,
        [&](PassBuilder& b, Probe& d) {
            d.shadow = b.sample(plainDepth);
            d.out = b.colorAttachment(probeImage, AttachmentLoad::clearColor(0, 0, 0, 0));
        },
        [&](const PassResources& r, const Probe& d, VkCommandBuffer cmd) {
            const VkDescriptorImageInfo info{shadowSampler, r.view(d.shadow),
                                             VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
            const VkWriteDescriptorSet write = imageWrite(0, &info);
            probe.bind(cmd);
            probe.push(cmd, {&write, 1});
            probe.pushConstants(cmd, ProbePush{});
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    Readback plainBack(allocator(), g, plainDepth, depthDesc, "depth");
    Readback biasedBack(allocator(), g, biasedDepth, depthDesc, "biased depth");
    Readback probeBack(allocator(), g, probed.out, imageDesc(kColor), "shadow probe");
    g.run(ctx(), allocator());

    const ImageData depth = plainBack.result(), biasedResult = biasedBack.result();
    const ImageData probeResult = probeBack.result();
    const ImageData clampedResult = clampedBack ? clampedBack->result() : ImageData{};
    // D32_SFLOAT's r is 2^(e - 23) for the primitive's largest depth 0.75 (e = -1); the slope
    // term is slope * max(|dz/dx|, |dz/dy|) (Vulkan spec, "Depth Bias").
    const float expectedBias = 1.0f * kSlope + 4.0f * std::ldexp(1.0f, -24);
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const size_t i = y * kSize + x;
            const float ramp = rampDepth(kRamp, x);
            ASSERT_NEAR(depth.data<float>()[i], std::min(ramp, 0.5f), 1e-6f) << x << "," << y;
            // Only the ramp, not the flat quad, went into the biased image.
            const float biasOverRamp = biasedResult.data<float>()[i] - ramp;
            EXPECT_GT(biasOverRamp, 0.0f) << x << "," << y << " (bias moves depth away)";
            EXPECT_NEAR(biasOverRamp, expectedBias, 1e-5f) << x << "," << y;
            if (clampedBack) {
                EXPECT_NEAR(clampedResult.data<float>()[i] - ramp, 0.01f, 1e-5f)
                    << x << "," << y << " (clamp 0.01 < the 1/64 slope term)";
            }
            // Red: reference 0.5 <= stored depth (x >= 16 holds exactly 0.5: equal passes).
            // Green: the white border, depth 1, beyond the right edge.
            const uint8_t* p = px(probeResult, x, y);
            EXPECT_EQ(p[0], x >= kSize / 2 ? 255 : 0) << x << "," << y;
            EXPECT_EQ(p[1], 255) << x << "," << y;
        }
}

TEST_F(PipelineKinds, WireframeDrawsOnlyTheEdges) {
    if (!ctx().features().fillModeNonSolid)
        GTEST_SKIP() << ctx().deviceName() << " has no fillModeNonSolid";
    GraphicsPipelineDesc d = triDesc("wireframe triangle");
    d.polygonMode = VK_POLYGON_MODE_LINE;
    const Pipeline p = createGraphicsPipeline(ctx(), d);
    const ImageData image = drawTriangle(p, kTriangle, "wireframe triangle");

    const auto& c = kTriangle.corners;
    std::array<int, 3> nearEdge{};
    int lit = 0;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            if (px(image, x, y)[3] == 0) continue;
            ++lit;
            const glm::vec2 centre(x + 0.5f, y + 0.5f);
            float closest = 1e9f;
            for (int e = 0; e < 3; ++e) {
                const float dist = segmentDistance(centre, c[e], c[(e + 1) % 3]);
                closest = std::min(closest, dist);
                nearEdge[e] += dist < 1.0f;
            }
            // A 1-pixel line lights pixels whose centre is within ~0.71 of it (diamond rule).
            EXPECT_LT(closest, 1.0f) << "lit pixel " << x << "," << y << " is off every edge";
        }
    for (int e = 0; e < 3; ++e) {
        const glm::vec2 span = glm::abs(c[(e + 1) % 3] - c[e]);
        EXPECT_GE(nearEdge[e], int(std::max(span.x, span.y)) - 2) << "edge " << e << " has gaps";
    }
    EXPECT_LT(lit, 150); // the filled triangle covers ~327
}

TEST_F(PipelineKinds, SpecializationConstantsPickTheColour) {
    GraphicsPipelineDesc a = fullscreenDesc("mode 1", spirvOf(spv_test_spec_colour_frag));
    a.specialization.set(0, int32_t(1));
    a.specialization.set(1, 2.0f);
    a.specialization.set(1, 0.6f); // setting an id again replaces its value
    GraphicsPipelineDesc b = fullscreenDesc("mode 2", spirvOf(spv_test_spec_colour_frag));
    b.specialization.set(0, int32_t(2));
    b.specialization.set(2, true);
    b.specialization.set(9, 7u); // declared by no stage: ignored
    const GraphicsPipelineDesc defaults =
        fullscreenDesc("defaults", spirvOf(spv_test_spec_colour_frag));
    auto fill = [&](const GraphicsPipelineDesc& desc) {
        const Pipeline p = createGraphicsPipeline(ctx(), desc);
        return render(desc.name, [&](VkCommandBuffer cmd) {
            p.bind(cmd);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    };
    EXPECT_EQ(mismatches(fill(a), {153, 0, 31, 255}), 0);        // (1, 0, 0.2) * 0.6
    EXPECT_EQ(mismatches(fill(b), {153, 255, 0, 255}), 0);       // (0, 1, 0.6).bgr
    EXPECT_EQ(mismatches(fill(defaults), {51, 51, 51, 255}), 0); // 0.2 grey

    ComputePipelineDesc cd;
    cd.name = "spec value";
    cd.shader = {spirvOf(spv_test_spec_value_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    cd.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    cd.specialization.set(0, 1234u);
    const Pipeline compute = createComputePipeline(ctx(), cd);
    Buffer out(allocator(), 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
               "spec value out");
    RenderGraph g;
    const BufferHandle outHandle = g.importBuffer(out.name(), out.handle(), out.size());
    struct Data {
        BufferHandle out;
    };
    const Data& pass = g.addPass<Data>(
        "spec value", PassKind::Compute,
        [&](PassBuilder& pb, Data& d) {
            d.out = pb.write(outHandle, Access::StorageBufferWriteCompute);
        },
        [&](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
            const VkDescriptorBufferInfo info{r.buffer(d.out), 0, 4};
            const VkWriteDescriptorSet write =
                bufferWrite(0, &info, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
            compute.bind(cmd);
            compute.push(cmd, {&write, 1});
            vkCmdDispatch(cmd, 1, 1, 1);
        });
    g.exportBuffer(pass.out, Access::HostRead);
    g.run(ctx(), allocator());
    out.invalidate();
    uint32_t value = 0;
    std::memcpy(&value, out.mapped(), 4);
    EXPECT_EQ(value, 1234u);
}

TEST_F(PipelineKinds, EachColourAttachmentBlendsByItsOwnState) {
    GraphicsPipelineDesc d = fullscreenDesc("two targets", spirvOf(spv_test_two_targets_frag));
    d.colorFormats = {kColor, kColor};
    ColorBlend additiveNoBlue = ColorBlend::additive();
    additiveNoBlue.writeMask =
        VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT | VK_COLOR_COMPONENT_A_BIT;
    d.colorBlends = {ColorBlend::opaque(), additiveNoBlue};
    const Pipeline p = createGraphicsPipeline(ctx(), d);

    RenderGraph g;
    const ImageHandle first = g.createImage("first", imageDesc(kColor));
    const ImageHandle second = g.createImage("second", imageDesc(kColor));
    struct Data {
        ImageHandle first, second;
    };
    const Data& pass = g.addPass<Data>(
        "two targets", PassKind::Graphics,
        [&](PassBuilder& b, Data& out) {
            const AttachmentLoad clear = AttachmentLoad::clearColor(0.5f, 0.0f, 0.4f, 1.0f);
            out.first = b.colorAttachment(first, clear);
            out.second = b.colorAttachment(second, clear);
        },
        [&](const PassResources&, const Data&, VkCommandBuffer cmd) {
            p.bind(cmd);
            vkCmdDraw(cmd, 3, 1, 0, 0);
        });
    Readback a(allocator(), g, pass.first, imageDesc(kColor), "first");
    Readback b(allocator(), g, pass.second, imageDesc(kColor), "second");
    g.run(ctx(), allocator());
    // The shader writes 0.25 grey to both. Opaque replaces; additive sums, except blue,
    // which the write mask keeps at the clear's 0.4.
    EXPECT_EQ(mismatches(a.result(), {64, 64, 64, 255}), 0);
    EXPECT_EQ(mismatches(b.result(), {191, 64, 102, 255}), 0);
}

TEST_F(PipelineKinds, DescMistakesAreErrorsNamingThePipeline) {
    auto expectError = [&](const GraphicsPipelineDesc& d, const std::string& what) {
        try {
            createGraphicsPipeline(ctx(), d);
            ADD_FAILURE() << d.name << ": no Error";
        } catch (const InputError& e) {
            ADD_FAILURE() << d.name << ": InputError (a missing feature?): " << e.what();
        } catch (const Error& e) {
            const std::string m = e.what();
            EXPECT_NE(m.find("'" + d.name + "'"), std::string::npos) << m;
            EXPECT_NE(m.find(what), std::string::npos) << m;
        }
    };
    GraphicsPipelineDesc d = tessDesc("tess with lines", 4.0f);
    d.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
    expectError(d, "PATCH_LIST");
    d = tessDesc("tess without control points", 4.0f);
    d.patchControlPoints = 0;
    expectError(d, "patchControlPoints 0");
    d = tessDesc("control shader only", 4.0f);
    d.shaders.pop_back();
    expectError(d, "evaluation");
    d = triDesc("patches untessellated");
    d.topology = VK_PRIMITIVE_TOPOLOGY_PATCH_LIST;
    expectError(d, "PATCH_LIST");
    d = triDesc("two blends, one attachment");
    d.colorBlends = {ColorBlend::opaque(), ColorBlend::alpha()};
    expectError(d, "2 colorBlends for 1");
    d = triDesc("both blend settings");
    d.alphaBlend = true;
    d.colorBlends = {ColorBlend::alpha()};
    expectError(d, "not both");
    d = triDesc("binding 0 twice");
    d.vertices.stride = 8;
    d.vertexBindings = {{0, 8, VK_VERTEX_INPUT_RATE_INSTANCE, {}}};
    expectError(d, "binding 0");
}

} // namespace
} // namespace texel::test
