// shaders/common/noise2d.glsl (the true 2D gradient noise) on lavapipe against the CPU reference
// (engine/reference/noise2d.h, in double, its gradients from angles rather than the shader's
// selects): value and analytic gradient at 12,000 points; the GPU's gradient against central
// differences of its own values; one seed the same bits twice, another seed another field.
#include "engine/graph/render_graph.h"
#include "engine/reference/noise2d.h"
#include "engine/render/pipeline.h"
#include "engine/resources/buffer.h"
#include "shaders/test/noise2d_points.comp.h"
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

class Noise2d : public GpuTest {};

// noise2d_points.comp at `points` (xy): per point vec4(value, gradient, 0).
std::vector<glm::vec4> evaluateOnGpu(Context& ctx, Allocator& allocator,
                                     const std::vector<glm::vec4>& points, uint32_t seed) {
    ComputePipelineDesc cd;
    cd.name = "noise2d points";
    cd.shader = {spirvOf(spv_test_noise2d_points_comp), VK_SHADER_STAGE_COMPUTE_BIT};
    cd.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    cd.pushConstantBytes = sizeof(glm::ivec4);
    const Pipeline pipeline = createComputePipeline(ctx, cd);
    const VkDeviceSize bytes = points.size() * sizeof(glm::vec4);
    Buffer in(allocator, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload,
              "noise2d points");
    std::memcpy(in.mapped(), points.data(), bytes);
    in.flush();
    Buffer out(allocator, bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
               "noise2d results");
    const glm::ivec4 push(int(points.size()), int(seed), 0, 0);
    RenderGraph g;
    const BufferHandle inHandle = g.importBuffer(in.name(), in.handle(), bytes);
    const BufferHandle outHandle = g.importBuffer(out.name(), out.handle(), bytes);
    struct Data {
        BufferHandle in, out;
    };
    const Data& pass = g.addPass<Data>(
        "noise2d points", PassKind::Compute,
        [&](PassBuilder& pb, Data& d) {
            d.in = pb.read(inHandle, Access::StorageBufferReadCompute);
            d.out = pb.write(outHandle, Access::StorageBufferWriteCompute);
        },
        [&](const PassResources& r, const Data& d, VkCommandBuffer cmd) {
            const VkDescriptorBufferInfo infos[2] = {{r.buffer(d.in), 0, bytes},
                                                     {r.buffer(d.out), 0, bytes}};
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
    std::vector<glm::vec4> results(points.size());
    std::memcpy(results.data(), out.mapped(), bytes);
    return results;
}

// Points in [-8, 8]^2 (float, so the CPU evaluates exactly the point the GPU got).
std::vector<glm::vec4> randomPoints(size_t n, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-8.0f, 8.0f);
    std::vector<glm::vec4> points(n);
    for (glm::vec4& p : points)
        p = {u(rng), u(rng), 0.0f, 0.0f};
    return points;
}

// float against double: f = p - floor(p) loses ~1e-6 at |p| = 8 (as the 3D noise's test).
TEST_F(Noise2d, GpuMatchesCpuReference) {
    const uint32_t seed = 1234;
    const std::vector<glm::vec4> points = randomPoints(12000, 1);
    const std::vector<glm::vec4> gpu = evaluateOnGpu(ctx(), allocator(), points, seed);
    double value = 0, gradient = 0, range = 0;
    for (size_t i = 0; i < points.size(); ++i) {
        const ref::NoiseSample2d cpu = ref::gradientNoise2d(glm::dvec2(points[i]), seed);
        value = std::max(value, std::abs(double(gpu[i].x) - cpu.value));
        gradient = std::max(gradient, glm::length(glm::dvec2(gpu[i].y, gpu[i].z) - cpu.gradient));
        range = std::max(range, std::abs(cpu.value));
    }
    std::printf("[ measured ] 2D gradient noise, 12000 points: max |GPU - CPU| value %.3g, "
                "gradient %.3g; max |n| %.3f\n",
                value, gradient, range);
    EXPECT_LT(value, 1e-5);
    EXPECT_LT(gradient, 5e-5);
    EXPECT_LE(range, 1.0);
    EXPECT_GT(range, 0.6); // it uses its range
}

// The GPU's analytic gradient against central differences of its own values, h = 2^-8:
// truncation h^2 |n'''| / 6 plus float rounding 2e-6 / h.
TEST_F(Noise2d, GpuGradientMatchesCentralDifferences) {
    const float h = 1.0f / 256.0f;
    const std::vector<glm::vec4> centres = randomPoints(3000, 2);
    std::vector<glm::vec4> points;
    for (const glm::vec4& c : centres)
        for (const glm::vec4 e : {glm::vec4(0.0f), glm::vec4(h, 0, 0, 0), glm::vec4(-h, 0, 0, 0),
                                  glm::vec4(0, h, 0, 0), glm::vec4(0, -h, 0, 0)})
            points.push_back(c + e);
    const std::vector<glm::vec4> gpu = evaluateOnGpu(ctx(), allocator(), points, 77);
    double worst = 0;
    for (size_t i = 0; i < centres.size(); ++i)
        for (int a = 0; a < 2; ++a) {
            const double central =
                (double(gpu[5 * i + 1 + 2 * a].x) - double(gpu[5 * i + 2 + 2 * a].x)) / (2.0 * h);
            worst = std::max(worst, std::abs(central - double(gpu[5 * i][1 + a])));
        }
    std::printf("[ measured ] 2D noise: GPU analytic gradient vs central differences (h = "
                "1/256), 3000 points: max %.3g\n",
                worst);
    EXPECT_LT(worst, 2e-3);
}

TEST_F(Noise2d, SameSeedSameBitsOtherSeedOtherField) {
    const std::vector<glm::vec4> points = randomPoints(4096, 3);
    const std::vector<glm::vec4> first = evaluateOnGpu(ctx(), allocator(), points, 5);
    const std::vector<glm::vec4> again = evaluateOnGpu(ctx(), allocator(), points, 5);
    const std::vector<glm::vec4> other = evaluateOnGpu(ctx(), allocator(), points, 6);
    EXPECT_EQ(std::memcmp(first.data(), again.data(), first.size() * sizeof(glm::vec4)), 0);
    double differ = 0;
    for (size_t i = 0; i < points.size(); ++i)
        differ += std::abs(first[i].x - other[i].x);
    std::printf("[ measured ] mean |n2(seed 5) - n2(seed 6)| over 4096 points: %.3f\n",
                differ / double(points.size()));
    EXPECT_GT(differ / double(points.size()), 0.1);
}

} // namespace
} // namespace texel::test
