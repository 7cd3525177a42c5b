// The views compute passes store through belong to the Image (STYLE.md point 14): a storage
// image has per-mip storage views from its constructor, an sRGB one in its UNORM twin plus a
// view of its stored bytes, the graph hands them to passes, and asking for one that does not
// exist is an Error naming the pass and the image.
#include "engine/resources/image.h"
#include "gpu_graph_fixture.h"

#include <cstdio>
#include <string>

using namespace texel;
using namespace texel::test;

namespace {

std::string errorOf(auto&& call) {
    try {
        call();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

struct Use {
    ImageHandle image;
};

} // namespace

TEST_F(GpuGraph, AStorageImageOwnsItsStorageViewsAndAnSrgbOneItsStoredBytesView) {
    ImageDesc desc{.format = VK_FORMAT_R8G8B8A8_SRGB, .width = 8, .height = 8, .mipLevels = 0};
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
    desc.mutableFormat = true;
    const Image image(allocator(), desc, "albedo");
    ASSERT_EQ(image.desc().mipLevels, 4u);
    EXPECT_EQ(storageFormat(VK_FORMAT_R8G8B8A8_SRGB), VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_EQ(storageFormat(VK_FORMAT_R16G16B16A16_SFLOAT), VK_FORMAT_R16G16B16A16_SFLOAT);
    // lavapipe cannot store to sRGB, so a storage view in the image's own format would be a
    // validation error (VkImageViewCreateInfo usage vs format features), and the fixture fails
    // on any message: silence here means the views are in the UNORM twin.
    VkFormatProperties srgb;
    vkGetPhysicalDeviceFormatProperties(ctx().physicalDevice(), desc.format, &srgb);
    if (srgb.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT)
        std::printf("note: %s stores to sRGB; the UNORM check is weaker here\n",
                    ctx().deviceName().c_str());

    ASSERT_TRUE(image.hasStorageViews());
    for (uint32_t m = 0; m < 4; ++m) {
        EXPECT_NE(image.storageView(m), VK_NULL_HANDLE) << "mip " << m;
        EXPECT_NE(image.storageView(m), image.mipView(m)) << "mip " << m;
    }
    EXPECT_NE(errorOf([&] { image.storageView(4); }).find("'albedo'"), std::string::npos);
    ASSERT_TRUE(image.hasStoredBytesView());
    EXPECT_NE(image.storedBytesView(), image.view());

    const ExternalImage e = external(image);
    ASSERT_EQ(e.storageViews.size(), 4u);
    EXPECT_EQ(e.storageViews[2], image.storageView(2));
    EXPECT_EQ(e.storedBytesView, image.storedBytesView());
}

TEST_F(GpuGraph, AnImageWithoutStorageUsageHasNoStorageViews) {
    ImageDesc desc = rgba8(4, 4);
    desc.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
    const Image image(allocator(), desc, "plain texture");
    EXPECT_FALSE(image.hasStorageViews());
    EXPECT_FALSE(image.hasStoredBytesView()); // UNORM: its own view samples its bytes
    const std::string error = errorOf([&] { image.storageView(0); });
    EXPECT_NE(error.find("'plain texture'"), std::string::npos) << error;
    EXPECT_NE(error.find("STORAGE"), std::string::npos) << error;
    const ExternalImage e = external(image);
    EXPECT_TRUE(e.storageViews.empty());
    EXPECT_EQ(e.storedBytesView, VK_NULL_HANDLE);
}

// A transient the graph gives STORAGE usage (from a declared storage access) has its views; an
// import whose ExternalImage carries none makes the accessors throw, naming pass and image.
TEST_F(GpuGraph, PassResourcesHandsOutStorageViewsAndNamesAMissingOne) {
    ImageDesc desc = rgba8(4, 4);
    desc.usage = VK_IMAGE_USAGE_STORAGE_BIT;
    const Image image(allocator(), desc, "bare import");
    ExternalImage bare = external(image);
    ASSERT_FALSE(bare.storageViews.empty());
    bare.storageViews.clear(); // as a hand-made ExternalImage would have it

    RenderGraph g;
    ImageHandle imported = g.importImage("bare import", bare);
    ImageHandle transient = g.createImage("scratch", rgba8(4, 4, 2));
    VkImageView transientViews[2] = {};
    std::string missingStorage, missingBytes;
    g.addPass<Use>(
        "store pass", PassKind::Compute,
        [&](PassBuilder& b, Use& d) {
            b.storageRead(imported);
            d.image = b.storageWrite(transient);
            b.sideEffect();
        },
        [&, imported](const PassResources& r, const Use& d, VkCommandBuffer) {
            transientViews[0] = r.storageView(d.image, 0);
            transientViews[1] = r.storageView(d.image, 1);
            missingStorage = errorOf([&] { r.storageView(imported, 0); });
            missingBytes = errorOf([&] { r.storedBytesView(d.image); });
        });
    g.run(ctx(), allocator());

    EXPECT_NE(transientViews[0], VK_NULL_HANDLE);
    EXPECT_NE(transientViews[1], VK_NULL_HANDLE);
    EXPECT_NE(transientViews[0], transientViews[1]);
    for (const char* part : {"'store pass'", "'bare import'", "ExternalImage::storageViews"})
        EXPECT_NE(missingStorage.find(part), std::string::npos) << missingStorage;
    for (const char* part : {"'store pass'", "'scratch'", "stored-bytes"})
        EXPECT_NE(missingBytes.find(part), std::string::npos) << missingBytes;
}
