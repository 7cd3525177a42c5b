// PassResources' declared-use check (engine/graph/pass_resources.cpp): a pass's execute may turn
// only the handles its setup declared into Vulkan objects, since an undeclared one has no barrier
// protecting it. The check looks a handle up in the pass's sorted (kind, index) keys. These tests
// fail if the check goes, if it takes an image for the buffer of the same index, or if a handle
// declared among many (in an order unlike the indices) is not found. PassResources only exists
// while a graph records, hence a GPU test (lavapipe, validation on) and not a unit test.
#include "gpu_graph_fixture.h"

#include <cstdio>
#include <string>
#include <vector>

using namespace texel;
using namespace texel::test;

namespace {

constexpr uint32_t kCount = 48;

struct Many {
    std::vector<ImageHandle> images;
    std::vector<BufferHandle> buffers;
};

// kCount 4 x 4 images and kCount buffers, made alternately so image i and buffer i both have
// index i, all written (cleared, filled) by one transfer pass "fill". Returns their new versions.
Many makeAndFill(RenderGraph& g) {
    Many made;
    for (uint32_t i = 0; i < kCount; ++i) {
        made.images.push_back(g.createImage("image " + std::to_string(i), rgba8(4, 4)));
        made.buffers.push_back(g.createBuffer("buffer " + std::to_string(i), {64}));
    }
    const Many& filled = g.addPass<Many>(
        "fill", PassKind::Transfer,
        [&](PassBuilder& b, Many& d) {
            for (ImageHandle h : made.images)
                d.images.push_back(b.transferDst(h));
            for (BufferHandle h : made.buffers)
                d.buffers.push_back(b.write(h, Access::TransferDst));
        },
        [](const PassResources& r, const Many& d, VkCommandBuffer cmd) {
            const VkClearColorValue black{};
            const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
            for (ImageHandle h : d.images)
                vkCmdClearColorImage(cmd, r.image(h), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black,
                                     1, &range);
            for (BufferHandle h : d.buffers)
                vkCmdFillBuffer(cmd, r.buffer(h), 0, VK_WHOLE_SIZE, 0);
        });
    return filled;
}

// The message of the texel::Error that `call` throws, or "" if it returns.
template <class Fn> std::string errorOf(Fn&& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_F(GpuGraph, PassResourcesFindsEveryDeclaredHandleAmongMany) {
    RenderGraph g;
    const Many all = makeAndFill(g);
    // Declared odd indices descending, then even ones ascending: the lookup must not depend on
    // the order of the declarations.
    std::vector<uint32_t> order;
    for (uint32_t i = kCount; i-- > 0;)
        if (i % 2) order.push_back(i);
    for (uint32_t i = 0; i < kCount; i += 2)
        order.push_back(i);
    std::vector<VkImage> images(kCount);
    std::vector<VkBuffer> buffers(kCount);
    std::vector<std::string> errors;
    g.addPass<Many>(
        "read all", PassKind::Transfer,
        [&](PassBuilder& b, Many&) {
            b.sideEffect();
            for (uint32_t i : order) {
                b.transferSrc(all.images[i]);
                b.read(all.buffers[i], Access::TransferSrc);
            }
        },
        [&](const PassResources& r, const Many&, VkCommandBuffer) {
            for (uint32_t i = 0; i < kCount; ++i) {
                const std::string e = errorOf([&] {
                    images[i] = r.image(all.images[i]);
                    buffers[i] = r.buffer(all.buffers[i]);
                    EXPECT_EQ(r.size(all.buffers[i]), 64u);
                    EXPECT_EQ(r.desc(all.images[i]).width, 4u);
                });
                if (!e.empty()) errors.push_back(e);
            }
        });
    g.run(ctx(), allocator());
    for (const std::string& e : errors)
        ADD_FAILURE() << e;
    for (uint32_t i = 0; i < kCount; ++i) {
        EXPECT_NE(images[i], VK_NULL_HANDLE) << "image " << i;
        EXPECT_EQ(images[i], g.physicalImage(all.images[i])) << "image " << i;
        EXPECT_NE(buffers[i], VK_NULL_HANDLE) << "buffer " << i;
        EXPECT_EQ(buffers[i], g.physicalBuffer(all.buffers[i])) << "buffer " << i;
    }
}

TEST_F(GpuGraph, PassResourcesRefusesAnUndeclaredHandleNamingPassCallAndResource) {
    RenderGraph g;
    const Many all = makeAndFill(g);
    // "read most" declares every resource but image 17 and buffer 30; buffer 17 and image 30 are
    // declared, so an image must not pass for the buffer of the same index (nor the reverse).
    const uint32_t noImage = 17, noBuffer = 30;
    struct Call {
        std::string name, resource, message;
    };
    std::vector<Call> calls;
    g.addPass<Many>(
        "read most", PassKind::Transfer,
        [&](PassBuilder& b, Many&) {
            b.sideEffect();
            for (uint32_t i = 0; i < kCount; ++i) {
                if (i != noImage) b.transferSrc(all.images[i]);
                if (i != noBuffer) b.read(all.buffers[i], Access::TransferSrc);
            }
        },
        [&](const PassResources& r, const Many&, VkCommandBuffer) {
            const ImageHandle image = all.images[noImage];
            const BufferHandle buffer = all.buffers[noBuffer];
            auto ask = [&](const char* name, const std::string& resource, auto&& call) {
                calls.push_back({name, resource, errorOf(call)});
            };
            const std::string img = "image 17", buf = "buffer 30";
            ask("image", img, [&] { (void)r.image(image); });
            ask("view", img, [&] { (void)r.view(image); });
            ask("mipView", img, [&] { (void)r.mipView(image, 0); });
            ask("storageView", img, [&] { (void)r.storageView(image, 0); });
            ask("storedBytesView", img, [&] { (void)r.storedBytesView(image); });
            ask("desc", img, [&] { (void)r.desc(image); });
            ask("extent", img, [&] { (void)r.extent(image); });
            ask("buffer", buf, [&] { (void)r.buffer(buffer); });
            ask("size", buf, [&] { (void)r.size(buffer); });
        });
    g.run(ctx(), allocator()); // the errors were caught inside execute: the recording completed
    ASSERT_EQ(calls.size(), 9u);
    for (const Call& c : calls) {
        SCOPED_TRACE(c.name);
        ASSERT_FALSE(c.message.empty()) << c.name << "('" << c.resource << "') was not refused";
        std::printf("[ measured ] %s\n", c.message.c_str());
        for (const std::string& part :
             {std::string("pass 'read most'"), "calls " + c.name + "('" + c.resource + "')",
              std::string("did not declare it in its setup")})
            EXPECT_NE(c.message.find(part), std::string::npos)
                << "'" << part << "' missing from: " << c.message;
    }
}
