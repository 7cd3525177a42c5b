// Running out of memory outside the loaders is one Error naming the stage: std::bad_alloc and
// Vulkan's two out-of-memory results alike, the innermost stage's name kept, other errors and
// the loaders' own messages passed through unchanged. (The CLI suite checks the real binary.)
#include "engine/core/out_of_memory.h"
#include "engine/vk/check.h"

#include <gtest/gtest.h>

#include <functional>
#include <new>
#include <string>

namespace texel {
namespace {

// The message of the Error `f` throws, and whether it is still an OutOfMemoryError.
std::string messageOf(const std::function<void()>& f, bool* stillUnstaged = nullptr) {
    try {
        f();
    } catch (const OutOfMemoryError& e) {
        if (stillUnstaged) *stillUnstaged = true;
        return e.what();
    } catch (const Error& e) {
        if (stillUnstaged) *stillUnstaged = false;
        return e.what();
    }
    return "(no Error thrown)";
}

TEST(OutOfMemory, BadAllocNamesTheStage) {
    bool unstaged = true;
    EXPECT_EQ(
        messageOf([] { duringStage("reading the frame back", [] { throw std::bad_alloc(); }); },
                  &unstaged),
        "out of memory while reading the frame back (std::bad_alloc)");
    EXPECT_FALSE(unstaged);
}

TEST(OutOfMemory, VulkanOutOfMemoryResultsNameTheStageAndTheCall) {
    for (VkResult r : {VK_ERROR_OUT_OF_DEVICE_MEMORY, VK_ERROR_OUT_OF_HOST_MEMORY}) {
        bool unstaged = false;
        EXPECT_EQ(messageOf([&] { vkCheck(r, "vkCreateImage(device, &info, nullptr, &image)"); },
                            &unstaged),
                  std::string("vkCreateImage failed: ") + vkResultName(r));
        EXPECT_TRUE(unstaged);
        EXPECT_EQ(messageOf([&] {
                      duringStage("rendering the frame (64x64)", [&] {
                          vkCheck(r, "vkCreateImage(device, &info, nullptr, &image)");
                      });
                  }),
                  std::string("out of memory while rendering the frame (64x64) (vkCreateImage "
                              "failed: ") +
                      vkResultName(r) + ")");
    }
    // Other results stay plain errors, not out-of-memory.
    bool unstaged = true;
    EXPECT_EQ(messageOf([] { vkCheck(VK_ERROR_DEVICE_LOST, "vkQueueSubmit(q)"); }, &unstaged),
              "vkQueueSubmit failed: VK_ERROR_DEVICE_LOST");
    EXPECT_FALSE(unstaged);
}

TEST(OutOfMemory, InnermostStageIsKeptAndOtherErrorsPassThrough) {
    EXPECT_EQ(messageOf([] {
                  duringStage("rendering the scene", [] {
                      duringStage("uploading the scene's meshes and textures",
                                  [] { throw std::bad_alloc(); });
                  });
              }),
              "out of memory while uploading the scene's meshes and textures (std::bad_alloc)");
    EXPECT_EQ(messageOf([] {
                  duringStage("loading the scene", [] {
                      throw Error("wall.png: out of memory while loading an image file");
                  });
              }),
              "wall.png: out of memory while loading an image file");
    EXPECT_THROW(duringStage("x", [] { throw InputError("bad key"); }), InputError);
    EXPECT_EQ(duringStage("computing", [] { return 42; }), 42);
}

} // namespace
} // namespace texel
