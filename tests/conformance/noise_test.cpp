// shaders/common/noise.glsl on lavapipe against the CPU reference (engine/reference/noise.h, in
// double): gradient noise, fBm, turbulence and value noise with their analytic gradients at
// 12,000 points,
// the GPU's gradient against central differences of its own values, and the same seed giving
// the same bits in two runs while another seed gives another field.
#include "engine/graph/render_graph.h"
#include "engine/reference/noise.h"
#include "engine/render/pipeline.h"
#include "engine/resources/buffer.h"
#include "shaders/test/noise_points.comp.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

namespace texel::test {
namespace {

class Noise : public GpuTest {};

struct Push {
    glm::ivec4 counts; // points, octaves, seed
    glm::vec4 octave;  // lacunarity, gain
};

// Results per point of noise_points.comp: noise, fBm, turbulence, value noise.
constexpr size_t kPer = 4;

// noise_points.comp at `points`: per point noise, fBm, turbulence, value noise as (value,
// gradient).
std::vector<glm::vec4> evaluateOnGpu(Context& ctx, Allocator& allocator,
                                     const std::vector<glm::vec4>& points,
                                     const ref::FbmParams& params) {
    ComputePipelineDesc cd;
    cd.name = "noise points";
    cd.shader = {spirvOf(spv_test_noise_points_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    cd.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    cd.pushConstantBytes = sizeof(Push);
    const Pipeline pipeline = createComputePipeline(ctx, cd);
    const VkDeviceSize inBytes = points.size() * sizeof(glm::vec4), outBytes = kPer * inBytes;
    Buffer in(allocator, inBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload,
              "noise points");
    std::memcpy(in.mapped(), points.data(), inBytes);
    in.flush();
    Buffer out(allocator, outBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
               "noise results");
    const Push push{{int(points.size()), params.octaves, int(params.seed), 0},
                    {float(params.lacunarity), float(params.gain), 0, 0}};
    RenderGraph g;
    const BufferHandle inHandle = g.importBuffer(in.name(), in.handle(), inBytes);
    const BufferHandle outHandle = g.importBuffer(out.name(), out.handle(), outBytes);
    struct Data {
        BufferHandle in, out;
    };
    const Data& pass = g.addPass<Data>(
        "noise points", PassKind::Compute,
        [&](PassBuilder& pb, Data& d) {
            d.in = pb.read(inHandle, Access::StorageBufferReadCompute);
            d.out = pb.write(outHandle, Access::StorageBufferWriteCompute);
        },
        [&](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
            const VkDescriptorBufferInfo infos[2] = {{r.buffer(d.in), 0, inBytes},
                                                     {r.buffer(d.out), 0, outBytes}};
            const VkWriteDescriptorSet writes[2] = {
                bufferWrite(0, &infos[0], VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
                bufferWrite(1, &infos[1], VK_DESCRIPTOR_TYPE_STORAGE_BUFFER)};
            pipeline.bind(cmd);
            pipeline.push(cmd, writes);
            pipeline.pushConstants(cmd, push);
            vkCmdDispatch(cmd, uint32_t((points.size() + 63) / 64), 1, 1);
        });
    g.exportBuffer(pass.out, Access::HostRead);
    g.run(ctx, allocator);
    out.invalidate();
    std::vector<glm::vec4> results(kPer * points.size());
    std::memcpy(results.data(), out.mapped(), outBytes);
    return results;
}

// Points in [-8, 8]^3 (float, so the CPU evaluates exactly the point the GPU got).
std::vector<glm::vec4> randomPoints(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-8.0f, 8.0f);
    std::vector<glm::vec4> points(n);
    for (glm::vec4& p : points)
        p = {u(rng), u(rng), u(rng), 0.0f};
    return points;
}

struct Error {
    double value = 0, gradient = 0;
};

TEST_F(Noise, GpuMatchesCpuReference) {
    const ref::FbmParams params{4, 2.0, 0.5, 1234};
    const std::vector<glm::vec4> points = randomPoints(12000, 1);
    const std::vector<glm::vec4> gpu = evaluateOnGpu(ctx(), allocator(), points, params);
    Error errors[kPer];
    for (size_t i = 0; i < points.size(); ++i) {
        const glm::dvec3 p(points[i]);
        const ref::NoiseSample cpu[kPer] = {ref::gradientNoise(p, params.seed), ref::fbm(p, params),
                                            ref::turbulence(p, params),
                                            ref::valueNoise(p, params.seed)};
        for (size_t f = 0; f < kPer; ++f) {
            const glm::dvec4 g(gpu[kPer * i + f]);
            errors[f].value = std::max(errors[f].value, std::abs(g.x - cpu[f].value));
            errors[f].gradient = std::max(errors[f].gradient,
                                          glm::length(glm::dvec3(g.y, g.z, g.w) - cpu[f].gradient));
        }
    }
    const char* names[kPer] = {"noise", "fBm (4 octaves)", "turbulence (4 octaves)", "value noise"};
    for (size_t f = 0; f < kPer; ++f)
        std::printf("[ measured ] %s, 12000 points: max |GPU - CPU| value %.3g, gradient %.3g\n",
                    names[f], errors[f].value, errors[f].gradient);
    // float against double: f = p - floor(p) loses ~1e-6 at |p| = 8, the top octave works at
    // 8x that; gradients carry the extra factor of the octave's frequency.
    // Measured ~1e-6 for values, ~4e-6 for gradients.
    for (size_t f = 0; f < kPer; ++f) {
        EXPECT_LT(errors[f].value, 1e-5) << names[f];
        EXPECT_LT(errors[f].gradient, 5e-5) << names[f];
    }
}

// The GPU's analytic gradient against central differences of the GPU's own values, h = 2^-8 (a
// step float represents exactly at these magnitudes): truncation h^2 |n'''| / 6 with |n'''| up
// to a few hundred for the top octave, plus float rounding of the values, 2e-6 / h.
TEST_F(Noise, GpuGradientMatchesCentralDifferences) {
    const ref::FbmParams params{4, 2.0, 0.5, 77};
    const float h = 1.0f / 256.0f;
    const std::vector<glm::vec4> centres = randomPoints(2000, 2);
    std::vector<glm::vec4> points;
    for (const glm::vec4& c : centres) {
        points.push_back(c);
        for (int a = 0; a < 3; ++a) {
            glm::vec4 e(0.0f);
            e[a] = h;
            points.push_back(c + e);
            points.push_back(c - e);
        }
    }
    const std::vector<glm::vec4> gpu = evaluateOnGpu(ctx(), allocator(), points, params);
    double worst[3] = {0, 0, 0};
    const size_t functions[3] = {0, 1, 3}; // noise, fBm, value noise
    for (size_t i = 0; i < centres.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            const size_t f = functions[k], base = 7 * i;
            for (int a = 0; a < 3; ++a) {
                const double plus = gpu[kPer * (base + 1 + 2 * a) + f].x;
                const double minus = gpu[kPer * (base + 2 + 2 * a) + f].x;
                const double central = (plus - minus) / (2.0 * h);
                worst[k] = std::max(worst[k], std::abs(central - gpu[kPer * base + f][1 + a]));
            }
        }
    std::printf("[ measured ] GPU analytic gradient vs central differences (h = 1/256), 2000 "
                "points: noise %.3g, fBm (4 octaves) %.3g, value noise %.3g\n",
                worst[0], worst[1], worst[2]);
    EXPECT_LT(worst[0], 2e-3);
    EXPECT_LT(worst[1], 5e-2);
    EXPECT_LT(worst[2], 2e-3);
}

TEST_F(Noise, SameSeedSameBitsOtherSeedOtherField) {
    const std::vector<glm::vec4> points = randomPoints(4096, 3);
    const ref::FbmParams a{4, 2.0, 0.5, 5}, b{4, 2.0, 0.5, 6};
    const std::vector<glm::vec4> first = evaluateOnGpu(ctx(), allocator(), points, a);
    const std::vector<glm::vec4> again = evaluateOnGpu(ctx(), allocator(), points, a);
    const std::vector<glm::vec4> other = evaluateOnGpu(ctx(), allocator(), points, b);
    EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(glm::vec4)), 0);
    double differ = 0;
    for (size_t i = 0; i < points.size(); ++i)
        differ += std::abs(first[kPer * i + 1].x - other[kPer * i + 1].x);
    std::printf("[ measured ] mean |fBm(seed 5) - fBm(seed 6)| over 4096 points: %.3f\n",
                differ / double(points.size()));
    EXPECT_GT(differ / double(points.size()), 0.1);
}

} // namespace
} // namespace texel::test
