#include "tools/texel-view/frame_sync.h"

#include "engine/vk/check.h"

namespace texel {

FrameSync::FrameSync(Context& c, size_t images) : ctx(c) {
    VkCommandPoolCreateInfo p{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    p.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    p.queueFamilyIndex = c.queueFamily();
    TEXEL_VK(vkCreateCommandPool(c.device(), &p, nullptr, &pool));
    VkCommandBufferAllocateInfo a{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    a.commandPool = pool;
    a.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    a.commandBufferCount = 1;
    TEXEL_VK(vkAllocateCommandBuffers(c.device(), &a, &cmd));
    VkFenceCreateInfo f{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    f.flags = VK_FENCE_CREATE_SIGNALED_BIT;
    TEXEL_VK(vkCreateFence(c.device(), &f, nullptr, &fence));
    resize(images);
}

FrameSync::~FrameSync() {
    vkDeviceWaitIdle(ctx.device());
    destroySemaphores();
    vkDestroyFence(ctx.device(), fence, nullptr);
    vkDestroyCommandPool(ctx.device(), pool, nullptr);
}

VkSemaphore FrameSync::makeSemaphore() {
    VkSemaphoreCreateInfo s{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore sem;
    TEXEL_VK(vkCreateSemaphore(ctx.device(), &s, nullptr, &sem));
    return sem;
}

void FrameSync::resize(size_t images) {
    destroySemaphores();
    acquired = makeSemaphore();
    for (size_t i = 0; i < images; ++i)
        rendered.push_back(makeSemaphore());
}

void FrameSync::destroySemaphores() {
    if (acquired) vkDestroySemaphore(ctx.device(), acquired, nullptr);
    for (VkSemaphore s : rendered)
        vkDestroySemaphore(ctx.device(), s, nullptr);
    rendered.clear();
    acquired = VK_NULL_HANDLE;
}

} // namespace texel
