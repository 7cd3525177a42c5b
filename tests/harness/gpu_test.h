#pragma once
// GoogleTest fixture for GPU-path tests: one lavapipe context per test suite with the Khronos
// validation layer and synchronization validation on. After every test the fixture fails the
// test if the layer said anything, and prints what it said; after the suite, if it said
// anything while the context was destroyed (a Vulkan object left alive).
#include "engine/memory/allocator.h"
#include "engine/vk/context.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

namespace texel::test {

class GpuTest : public ::testing::Test {
  protected:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    void SetUp() override;
    void TearDown() override;

    static Context& ctx() { return *context_; }
    static Allocator& allocator() { return *allocator_; }

  private:
    static std::unique_ptr<Context> context_;
    static std::unique_ptr<Allocator> allocator_;
};

// Where failing tests write their images: <build>/test-output (TEXEL_TEST_OUTPUT overrides).
std::filesystem::path testOutputDir();
// The shared assets folder (engine/core/assets_folder.h); empty when absent.
std::filesystem::path assetsDir();
// TEXEL_SOURCE_DIR (set by CTest).
std::filesystem::path sourceDir();

} // namespace texel::test

// Skips the test with a message when ../shared/assets is not present.
#define TEXEL_REQUIRE_ASSETS()                                                                     \
    if (::texel::test::assetsDir().empty())                                                        \
    GTEST_SKIP() << "assets folder not found (set TEXEL_ASSETS)"
