// The device-memory sub-allocator on lavapipe: alignment, reuse of freed ranges, merging,
// dedicated blocks for large requests, no mixing of buffers and images in a block, statistics.
#include "engine/core/error.h"
#include "engine/memory/allocator.h"
#include "engine/resources/buffer.h"
#include "engine/resources/image.h"
#include "tests/harness/validation_check.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace texel {
namespace {

class AllocatorTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite() { ctx_ = test::openValidatedContext(); }
    static void TearDownTestSuite() { test::closeValidatedContext(ctx_); }
    void TearDown() override { test::expectLayerSilent(ctx_->validationLog(), "during the test"); }
    static VkMemoryRequirements requirements(VkDeviceSize size, VkDeviceSize alignment) {
        const uint32_t allTypes = (1u << ctx_->memoryProperties().memoryTypeCount) - 1;
        return {size, alignment, allTypes};
    }
    static std::unique_ptr<Context> ctx_;
};
std::unique_ptr<Context> AllocatorTest::ctx_;

TEST_F(AllocatorTest, RespectsAlignmentAndDoesNotOverlap) {
    Allocator a(*ctx_, 1 << 20);
    Allocation x = a.allocate(requirements(100, 16), MemoryUsage::DeviceLocal, true, "x");
    Allocation y = a.allocate(requirements(300, 256), MemoryUsage::DeviceLocal, true, "y");
    Allocation z = a.allocate(requirements(64, 1024), MemoryUsage::DeviceLocal, true, "z");
    EXPECT_EQ(y.offset % 256, 0u);
    EXPECT_EQ(z.offset % 1024, 0u);
    EXPECT_EQ(x.memory, y.memory); // sub-allocated from one block
    EXPECT_LE(x.offset + x.size, y.offset);
    EXPECT_LE(y.offset + y.size, z.offset);
    EXPECT_EQ(a.stats().blocks, 1u);
    EXPECT_EQ(a.stats().allocations, 3u);
    a.free(x);
    a.free(y);
    a.free(z);
    EXPECT_EQ(a.stats().allocations, 0u);
    EXPECT_EQ(a.stats().bytesUsed, 0u);
}

TEST_F(AllocatorTest, ReusesAndMergesFreedRanges) {
    Allocator a(*ctx_, 1 << 20);
    Allocation x = a.allocate(requirements(4096, 256), MemoryUsage::DeviceLocal, true, "x");
    Allocation y = a.allocate(requirements(4096, 256), MemoryUsage::DeviceLocal, true, "y");
    Allocation z = a.allocate(requirements(4096, 256), MemoryUsage::DeviceLocal, true, "z");
    const VkDeviceSize xOffset = x.offset;
    a.free(x);
    a.free(y); // merges with x's range: 8 KiB free at the start
    Allocation big = a.allocate(requirements(8192, 256), MemoryUsage::DeviceLocal, true, "big");
    EXPECT_EQ(big.offset, xOffset) << "the merged hole should be reused first-fit";
    EXPECT_EQ(a.stats().blocks, 1u);
    a.free(big);
    a.free(z);
}

TEST_F(AllocatorTest, LargeRequestsGetDedicatedBlocksThatAreReleased) {
    Allocator a(*ctx_, 1 << 20);
    Allocation big = a.allocate(requirements(3 << 20, 256), MemoryUsage::DeviceLocal, true, "big");
    EXPECT_EQ(a.stats().blocks, 1u);
    EXPECT_GE(a.stats().bytesReserved, VkDeviceSize(3 << 20));
    a.free(big);
    EXPECT_EQ(a.stats().blocks, 0u);
    EXPECT_EQ(a.stats().bytesReserved, 0u);
}

TEST_F(AllocatorTest, BuffersAndImagesNeverShareABlock) {
    // bufferImageGranularity is honoured by keeping linear and optimal resources apart.
    Allocator a(*ctx_, 1 << 20);
    Allocation buffer =
        a.allocate(requirements(1000, 16), MemoryUsage::DeviceLocal, true, "buffer");
    Allocation image = a.allocate(requirements(1000, 16), MemoryUsage::DeviceLocal, false, "image");
    EXPECT_NE(buffer.memory, image.memory);
    EXPECT_EQ(a.stats().blocks, 2u);
    a.free(buffer);
    a.free(image);
}

TEST_F(AllocatorTest, HostVisibleMemoryIsMapped) {
    Allocator a(*ctx_);
    Buffer upload(a, 256, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload, "upload");
    ASSERT_NE(upload.mapped(), nullptr);
    const uint32_t value = 0xdeadbeef;
    upload.write(&value, sizeof value, 16);
    EXPECT_EQ(std::memcmp(upload.mapped() + 16, &value, sizeof value), 0);
    EXPECT_THROW(upload.write(&value, sizeof value, 254), Error);
}

TEST_F(AllocatorTest, ImagesOverTheDeviceLimitAreInputErrors) {
    Allocator a(*ctx_);
    ImageDesc desc;
    desc.width = ctx_->features().maxImageDimension2D + 1;
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    EXPECT_THROW(Image(a, desc, "too wide"), InputError);
    desc.width = 0;
    EXPECT_THROW(Image(a, desc, "empty"), InputError);
}

TEST_F(AllocatorTest, ImagesGetAViewPerMipLevel) {
    Allocator a(*ctx_);
    ImageDesc desc;
    desc.width = 64;
    desc.height = 16;
    desc.mipLevels = 0; // full chain: 64x16 .. 1x1 = 7 levels
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    Image image(a, desc, "chain");
    EXPECT_EQ(image.desc().mipLevels, 7u);
    for (uint32_t m = 0; m < 7; ++m)
        EXPECT_NE(image.mipView(m), VK_NULL_HANDLE);
    EXPECT_EQ(image.extent(6).width, 1u);
    EXPECT_EQ(image.extent(3).height, 2u);
}

} // namespace
} // namespace texel
