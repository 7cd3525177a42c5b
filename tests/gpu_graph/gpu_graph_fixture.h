#pragma once
// Fixture for the render graph's GPU tests: one lavapipe context per suite with validation and
// synchronization validation on; a test fails if the layer said anything at all, the suite if
// it said anything while the context was destroyed.
#include "engine/core/error.h"
#include "engine/graph/render_graph.h"
#include "engine/memory/allocator.h"
#include "engine/resources/buffer.h"
#include "engine/vk/context.h"
#include "tests/harness/validation_check.h"

#include <gtest/gtest.h>

#include <memory>

namespace texel::test {

class GpuGraph : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        context_ = openValidatedContext();
        allocator_ = std::make_unique<Allocator>(*context_);
    }
    static void TearDownTestSuite() { closeValidatedContext(allocator_, context_); }
    void SetUp() override { context_->validationLog().clear(); }
    void TearDown() override {
        vkDeviceWaitIdle(context_->device());
        expectNoValidationMessages();
    }
    static void expectNoValidationMessages() {
        expectLayerSilent(context_->validationLog(), "during the test");
    }

    static Context& ctx() { return *context_; }
    static Allocator& allocator() { return *allocator_; }

    static std::unique_ptr<Context> context_;
    static std::unique_ptr<Allocator> allocator_;
};

inline std::unique_ptr<Context> GpuGraph::context_;
inline std::unique_ptr<Allocator> GpuGraph::allocator_;

inline ImageDesc rgba8(uint32_t w, uint32_t h, uint32_t mips = 1) {
    ImageDesc d;
    d.width = w;
    d.height = h;
    d.mipLevels = mips;
    d.format = VK_FORMAT_R8G8B8A8_UNORM;
    return d;
}

inline VkBufferImageCopy copyRegion(uint32_t w, uint32_t h, uint32_t mip = 0,
                                    VkDeviceSize offset = 0,
                                    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT) {
    VkBufferImageCopy r{};
    r.bufferOffset = offset;
    r.imageSubresource = {aspect, mip, 0, 1};
    r.imageExtent = {w, h, 1};
    return r;
}

} // namespace texel::test
