#pragma once
// The Vulkan context: instance, optional validation (with synchronization validation),
// physical-device and queue choice, logical device with the features texel relies on,
// and a helper to record-submit-wait one-off command buffers.
#include "engine/vk/validation.h"

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace texel {

struct ContextOptions {
    bool validation = false;    // Khronos validation layer + synchronization validation
    std::string deviceName;     // substring of the device name; empty = best available
    bool echoValidation = true; // print validation messages as they arrive
    // For a window: the surface extensions GLFW asks for, and VK_KHR_swapchain on the device.
    std::vector<std::string> instanceExtensions;
    bool swapchain = false;
};

// Optional features: queried once, enabled when present, so passes can fall back with a notice.
struct DeviceFeatures {
    bool tessellationShader = false;
    bool geometryShader = false;
    bool vertexPipelineStoresAndAtomics = false; // storage writes before rasterization (tests)
    bool samplerAnisotropy = false;
    bool fillModeNonSolid = false;
    bool depthBiasClamp = false;   // GraphicsPipelineDesc::depthBias.clamp (shadow maps)
    bool independentBlend = false; // colour attachments with different ColorBlends
    bool shaderInt64 = false;      // 64-bit integers in shaders (passes/sat: 8-byte table stores)
    bool storageImageWriteWithoutFormat = false; // passes/mipgen's Lanczos columns
    bool timestamps = false;
    float timestampPeriodNs = 1.0f;
    float maxAnisotropy = 1.0f;
    uint32_t maxImageDimension2D = 0;
    uint32_t maxImageDimension3D = 0;
    uint32_t maxImageDimensionCube = 0;
    VkDeviceSize bufferImageGranularity = 1;
    VkDeviceSize nonCoherentAtomSize = 1;
    VkDeviceSize minUniformBufferOffsetAlignment = 1;
    VkDeviceSize minStorageBufferOffsetAlignment = 1;
    VkDeviceSize maxStorageBufferRange = 0;
};

class Context {
  public:
    explicit Context(const ContextOptions& options = {});
    ~Context();
    Context(const Context&) = delete;
    Context& operator=(const Context&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physicalDevice() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queueFamily() const { return queueFamily_; }
    const DeviceFeatures& features() const { return features_; }
    const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_; }
    const std::string& deviceName() const { return deviceName_; }
    bool validationEnabled() const { return validation_; }
    ValidationLog& validationLog() { return *log_; }
    // The same log, kept alive by the caller past this context: what the layer says while the
    // device and instance are destroyed (objects left alive) arrives after ~Context has begun.
    std::shared_ptr<ValidationLog> sharedValidationLog() const { return log_; }

    // Records `record` into a fresh primary command buffer, submits it and waits for it.
    void submitAndWait(const std::function<void(VkCommandBuffer)>& record);

    // Debug names so validation messages and captures name objects (no-op without debug utils).
    void setName(VkObjectType type, uint64_t handle, const std::string& name) const;
    void beginLabel(VkCommandBuffer cmd, const std::string& name) const;
    void endLabel(VkCommandBuffer cmd) const;

    // VK_KHR_push_descriptor entry point (descriptors are pushed per draw, no pools).
    void pushDescriptorSet(VkCommandBuffer cmd, VkPipelineBindPoint bindPoint,
                           VkPipelineLayout layout, uint32_t set, uint32_t count,
                           const VkWriteDescriptorSet* writes) const {
        cmdPushDescriptorSet_(cmd, bindPoint, layout, set, count, writes);
    }

    // Names of every physical device, for error messages and --device.
    static std::vector<std::string> listDevices();

  private:
    void createInstance(const ContextOptions& options);
    void pickPhysicalDevice(const std::string& wanted);
    void createDevice(bool swapchain);

    std::shared_ptr<ValidationLog> log_ = std::make_shared<ValidationLog>();
    bool validation_ = false;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkDevice device_ = VK_NULL_HANDLE;
    VkQueue queue_ = VK_NULL_HANDLE;
    uint32_t queueFamily_ = 0;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    DeviceFeatures features_;
    VkPhysicalDeviceMemoryProperties memory_{};
    std::string deviceName_;
    PFN_vkSetDebugUtilsObjectNameEXT setObjectName_ = nullptr;
    PFN_vkCmdBeginDebugUtilsLabelEXT cmdBeginLabel_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT cmdEndLabel_ = nullptr;
    PFN_vkCmdPushDescriptorSetKHR cmdPushDescriptorSet_ = nullptr;
};

} // namespace texel
