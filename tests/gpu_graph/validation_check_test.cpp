// The fixtures' check at the end of a suite (tests/harness/validation_check.h) must fail when
// a Vulkan object is left alive: otherwise the "no object left" the leak attribution rests on
// (tools/sanitize/README.md) would be a check that never fires.
#include "tests/harness/validation_check.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

namespace texel::test {
namespace {

TEST(ValidationCheck, AnObjectLeftAliveFailsTheClose) {
    std::unique_ptr<Context> context = openValidatedContext();
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkSampler forgotten = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateSampler(context->device(), &info, nullptr, &forgotten), VK_SUCCESS);
    EXPECT_NONFATAL_FAILURE(closeValidatedContext(context), "has not been destroyed");
    EXPECT_EQ(context, nullptr);
}

TEST(ValidationCheck, EverythingDestroyedClosesSilently) {
    std::unique_ptr<Context> context = openValidatedContext();
    VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    VkSampler sampler = VK_NULL_HANDLE;
    ASSERT_EQ(vkCreateSampler(context->device(), &info, nullptr, &sampler), VK_SUCCESS);
    vkDestroySampler(context->device(), sampler, nullptr);
    closeValidatedContext(context); // a failure here fails this test
    EXPECT_EQ(context, nullptr);
}

} // namespace
} // namespace texel::test
