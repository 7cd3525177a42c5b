#pragma once
// The GPU side of the noise conformance tests (noise_test: noise_points.comp, noise2d_test:
// noise2d_points.comp): a compute shader run once a point over a list of points, writing
// `perPoint` vec4 (value, gradient) results a point; the random points both draw; and the
// points and the check of the GPU's analytic gradient against central differences of its own
// values.
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"
#include "engine/resources/buffer.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <span>
#include <string>
#include <vector>

namespace texel::test {

// Runs `shader` (bindings: 0 the points, 1 the results; push constants `push`) over `points`,
// 64 a group; `name` labels the pipeline, the pass and the buffers.
template <class Push>
std::vector<glm::vec4>
evaluatePointsOnGpu(Context& ctx, Allocator& allocator, const std::string& name,
                    std::span<const uint32_t> shader, const std::vector<glm::vec4>& points,
                    size_t perPoint, const Push& push) {
    const std::string pointsName = name + " points", resultsName = name + " results";
    ComputePipelineDesc cd;
    cd.name = pointsName;
    cd.shader = {shader, VK_SHADER_STAGE_COMPUTE_BIT};
    cd.bindings = {{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT},
                   {1, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_COMPUTE_BIT}};
    cd.pushConstantBytes = sizeof(Push);
    const Pipeline pipeline = createComputePipeline(ctx, cd);
    const VkDeviceSize inBytes = points.size() * sizeof(glm::vec4), outBytes = perPoint * inBytes;
    Buffer in(allocator, inBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Upload,
              pointsName);
    std::memcpy(in.mapped(), points.data(), inBytes);
    in.flush();
    Buffer out(allocator, outBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, MemoryUsage::Readback,
               resultsName);
    RenderGraph g;
    const BufferHandle inHandle = g.importBuffer(in.name(), in.handle(), inBytes);
    const BufferHandle outHandle = g.importBuffer(out.name(), out.handle(), outBytes);
    struct Data {
        BufferHandle in, out;
    };
    const Data& pass = g.addPass<Data>(
        pointsName, PassKind::Compute,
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
    std::vector<glm::vec4> results(perPoint * points.size());
    std::memcpy(results.data(), out.mapped(), outBytes);
    return results;
}

// Points in [-8, 8]^dimensions, the other components 0 (float, so the CPU evaluates exactly the
// point the GPU got).
inline std::vector<glm::vec4> randomNoisePoints(size_t n, int dimensions, uint32_t seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> u(-8.0f, 8.0f);
    std::vector<glm::vec4> points(n, glm::vec4(0.0f));
    for (glm::vec4& p : points)
        for (int a = 0; a < dimensions; ++a)
            p[a] = u(rng);
    return points;
}

// Each centre c followed by c + h e_a and c - h e_a for each axis a < dimensions: 1 + 2
// dimensions points a centre.
inline std::vector<glm::vec4> centralDifferencePoints(const std::vector<glm::vec4>& centres,
                                                      int dimensions, float h) {
    std::vector<glm::vec4> points;
    for (const glm::vec4& c : centres) {
        points.push_back(c);
        for (int a = 0; a < dimensions; ++a) {
            glm::vec4 e(0.0f);
            e[a] = h;
            points.push_back(c + e);
            points.push_back(c - e);
        }
    }
    return points;
}

// On the GPU's results at centralDifferencePoints (perPoint results a point, `f` the one
// checked): the largest |(n(c + h e_a) - n(c - h e_a)) / 2h - dn/dp_a(c)|.
inline double worstCentralDifference(const std::vector<glm::vec4>& gpu, size_t centres,
                                     int dimensions, float h, size_t perPoint, size_t f) {
    const size_t stride = 1 + 2 * size_t(dimensions);
    double worst = 0;
    for (size_t i = 0; i < centres; ++i)
        for (int a = 0; a < dimensions; ++a) {
            const size_t base = stride * i;
            const double plus = gpu[perPoint * (base + 1 + 2 * a) + f].x;
            const double minus = gpu[perPoint * (base + 2 + 2 * a) + f].x;
            const double central = (plus - minus) / (2.0 * h);
            worst = std::max(worst, std::abs(central - gpu[perPoint * base + f][1 + a]));
        }
    return worst;
}

} // namespace texel::test
