#include "engine/vk/context.h"

#include "engine/vk/check.h"
#include "engine/vk/keep_driver_mapped.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

namespace texel {
namespace {

constexpr const char* kValidationLayer = "VK_LAYER_KHRONOS_validation";

bool hasLayer(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceLayerProperties(&count, nullptr);
    std::vector<VkLayerProperties> layers(count);
    vkEnumerateInstanceLayerProperties(&count, layers.data());
    return std::any_of(layers.begin(), layers.end(), [&](const VkLayerProperties& l) {
        return std::strcmp(l.layerName, name) == 0;
    });
}

bool hasInstanceExtension(const char* name) {
    uint32_t count = 0;
    vkEnumerateInstanceExtensionProperties(nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateInstanceExtensionProperties(nullptr, &count, exts.data());
    return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

bool hasDeviceExtension(VkPhysicalDevice device, const char* name) {
    uint32_t count = 0;
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, nullptr);
    std::vector<VkExtensionProperties> exts(count);
    vkEnumerateDeviceExtensionProperties(device, nullptr, &count, exts.data());
    return std::any_of(exts.begin(), exts.end(), [&](const VkExtensionProperties& e) {
        return std::strcmp(e.extensionName, name) == 0;
    });
}

std::vector<VkPhysicalDevice> physicalDevices(VkInstance instance) {
    uint32_t count = 0;
    TEXEL_VK(vkEnumeratePhysicalDevices(instance, &count, nullptr));
    std::vector<VkPhysicalDevice> devices(count);
    TEXEL_VK(vkEnumeratePhysicalDevices(instance, &count, devices.data()));
    return devices;
}

int typeRank(VkPhysicalDeviceType type) {
    switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU:
        return 0;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU:
        return 1;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU:
        return 2;
    case VK_PHYSICAL_DEVICE_TYPE_CPU:
        return 3;
    default:
        return 4;
    }
}

} // namespace

Context::Context(const ContextOptions& options) {
    keepDriverMapped(); // sanitizer builds: so LeakSanitizer can name the driver's blocks
    log_->setEcho(options.echoValidation);
    createInstance(options);
    pickPhysicalDevice(options.deviceName);
    createDevice(options.swapchain);
}

Context::~Context() {
    if (device_) {
        vkDeviceWaitIdle(device_);
        vkDestroyFence(device_, fence_, nullptr);
        vkDestroyCommandPool(device_, pool_, nullptr);
        vkDestroyDevice(device_, nullptr);
    }
    if (messenger_) {
        auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
        if (destroy) destroy(instance_, messenger_, nullptr);
    }
    if (instance_) vkDestroyInstance(instance_, nullptr);
}

void Context::createInstance(const ContextOptions& options) {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "texel";
    app.pEngineName = "texel";
    app.apiVersion = VK_API_VERSION_1_3;

    std::vector<const char*> layers;
    std::vector<const char*> extensions;
    const bool debugUtils = hasInstanceExtension(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    if (debugUtils) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    for (const std::string& e : options.instanceExtensions) {
        if (!hasInstanceExtension(e.c_str()))
            throw Error("the Vulkan instance lacks " + e + " (needed for a window)");
        extensions.push_back(e.c_str());
    }
    if (options.validation) {
        if (!hasLayer(kValidationLayer))
            throw Error("validation requested but VK_LAYER_KHRONOS_validation is not installed "
                        "(Debian package vulkan-validationlayers)");
        if (!debugUtils) throw Error("validation requested but VK_EXT_debug_utils is missing");
        layers.push_back(kValidationLayer);
        validation_ = true;
    }

    // Synchronization validation is what catches a wrong barrier from the render graph.
    VkValidationFeatureEnableEXT enables[] = {
        VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo = ValidationLog::messengerInfo(log_.get());
    if (validation_) features.pNext = &messengerInfo; // also catches instance creation messages

    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    info.enabledLayerCount = uint32_t(layers.size());
    info.ppEnabledLayerNames = layers.data();
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    if (validation_) info.pNext = &features;
    VkResult result = vkCreateInstance(&info, nullptr, &instance_);
    if (result == VK_ERROR_INCOMPATIBLE_DRIVER)
        throw Error("no Vulkan 1.3 driver found (install mesa-vulkan-drivers for lavapipe)");
    TEXEL_VK(result);

    if (validation_) {
        auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
            vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
        TEXEL_VK(create(instance_, &messengerInfo, nullptr, &messenger_));
    }
    if (debugUtils) {
        setObjectName_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
            vkGetInstanceProcAddr(instance_, "vkSetDebugUtilsObjectNameEXT"));
        cmdBeginLabel_ = reinterpret_cast<PFN_vkCmdBeginDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdBeginDebugUtilsLabelEXT"));
        cmdEndLabel_ = reinterpret_cast<PFN_vkCmdEndDebugUtilsLabelEXT>(
            vkGetInstanceProcAddr(instance_, "vkCmdEndDebugUtilsLabelEXT"));
    }
}

void Context::pickPhysicalDevice(const std::string& wanted) {
    std::vector<VkPhysicalDevice> devices = physicalDevices(instance_);
    if (devices.empty())
        throw Error("no Vulkan device found (install mesa-vulkan-drivers for lavapipe)");

    std::string names;
    VkPhysicalDevice best = VK_NULL_HANDLE;
    int bestRank = 1 << 30;
    for (VkPhysicalDevice d : devices) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        names += (names.empty() ? "" : ", ") + std::string(p.deviceName);
        if (p.apiVersion < VK_API_VERSION_1_3) continue;
        if (!wanted.empty()) {
            if (std::string(p.deviceName).find(wanted) != std::string::npos && !best) best = d;
            continue;
        }
        if (typeRank(p.deviceType) < bestRank) {
            bestRank = typeRank(p.deviceType);
            best = d;
        }
    }
    if (!best) {
        if (!wanted.empty())
            throw InputError("--device " + wanted +
                             ": no Vulkan 1.3 device matches (have: " + names + ")");
        throw Error("no Vulkan 1.3 device (have: " + names + ")");
    }
    physical_ = best;

    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(physical_, &props);
    deviceName_ = props.deviceName;
    vkGetPhysicalDeviceMemoryProperties(physical_, &memory_);
    const VkPhysicalDeviceLimits& limits = props.limits;
    features_.timestampPeriodNs = limits.timestampPeriod;
    features_.maxAnisotropy = limits.maxSamplerAnisotropy;
    features_.maxImageDimension2D = limits.maxImageDimension2D;
    features_.maxImageDimension3D = limits.maxImageDimension3D;
    features_.maxImageDimensionCube = limits.maxImageDimensionCube;
    features_.bufferImageGranularity = limits.bufferImageGranularity;
    features_.nonCoherentAtomSize = limits.nonCoherentAtomSize;
    features_.minUniformBufferOffsetAlignment = limits.minUniformBufferOffsetAlignment;
    features_.minStorageBufferOffsetAlignment = limits.minStorageBufferOffsetAlignment;
    features_.maxStorageBufferRange = limits.maxStorageBufferRange;
}

void Context::createDevice(bool swapchain) {
    // One queue family that does graphics + compute (+ transfer implicitly): enough for
    // a renderer whose frames are one command buffer, and all lavapipe has.
    uint32_t count = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, nullptr);
    std::vector<VkQueueFamilyProperties> families(count);
    vkGetPhysicalDeviceQueueFamilyProperties(physical_, &count, families.data());
    bool found = false;
    for (uint32_t i = 0; i < count; ++i) {
        const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
        if ((families[i].queueFlags & need) == need) {
            queueFamily_ = i;
            features_.timestamps =
                families[i].timestampValidBits > 0 && features_.timestampPeriodNs > 0;
            found = true;
            break;
        }
    }
    if (!found) throw Error(deviceName_ + ": no queue family with graphics and compute");

    VkPhysicalDeviceVulkan13Features have13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceFeatures2 have{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    have.pNext = &have13;
    vkGetPhysicalDeviceFeatures2(physical_, &have);
    if (!have13.dynamicRendering) throw Error(deviceName_ + ": dynamicRendering is not supported");
    if (!have13.synchronization2) throw Error(deviceName_ + ": synchronization2 is not supported");
    // glslang's SPIR-V 1.6 (vulkan1.3 target) declares compute workgroup sizes with LocalSizeId,
    // which needs maintenance4 (a required Vulkan 1.3 feature).
    if (!have13.maintenance4) throw Error(deviceName_ + ": maintenance4 is not supported");
    if (!hasDeviceExtension(physical_, VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME))
        throw Error(deviceName_ + ": VK_KHR_push_descriptor is not supported");

    features_.tessellationShader = have.features.tessellationShader;
    features_.geometryShader = have.features.geometryShader;
    features_.vertexPipelineStoresAndAtomics = have.features.vertexPipelineStoresAndAtomics;
    features_.samplerAnisotropy = have.features.samplerAnisotropy;
    features_.fillModeNonSolid = have.features.fillModeNonSolid;
    features_.depthBiasClamp = have.features.depthBiasClamp;
    features_.independentBlend = have.features.independentBlend;
    features_.shaderInt64 = have.features.shaderInt64;
    features_.storageImageWriteWithoutFormat = have.features.shaderStorageImageWriteWithoutFormat;

    VkPhysicalDeviceVulkan13Features want13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    want13.dynamicRendering = VK_TRUE;
    want13.synchronization2 = VK_TRUE;
    want13.maintenance4 = VK_TRUE;
    VkPhysicalDeviceVulkan12Features want12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    want12.pNext = &want13;
    want12.hostQueryReset = VK_TRUE;
    VkPhysicalDeviceFeatures2 want{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    want.pNext = &want12;
    want.features.tessellationShader = have.features.tessellationShader;
    want.features.geometryShader = have.features.geometryShader;
    want.features.vertexPipelineStoresAndAtomics = have.features.vertexPipelineStoresAndAtomics;
    want.features.samplerAnisotropy = have.features.samplerAnisotropy;
    want.features.fillModeNonSolid = have.features.fillModeNonSolid;
    want.features.depthBiasClamp = have.features.depthBiasClamp;
    want.features.independentBlend = have.features.independentBlend;
    want.features.shaderInt64 = have.features.shaderInt64;
    want.features.shaderStorageImageWriteWithoutFormat =
        have.features.shaderStorageImageWriteWithoutFormat;
    want.features.shaderStorageImageReadWithoutFormat =
        have.features.shaderStorageImageReadWithoutFormat;
    // r16f / r8 storage images: a baked grey solid texture's one-channel volume
    // (passes/procedural/solid_volume.h checks the device has them).
    want.features.shaderStorageImageExtendedFormats =
        have.features.shaderStorageImageExtendedFormats;

    float priority = 1.0f;
    VkDeviceQueueCreateInfo queueInfo{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    queueInfo.queueFamilyIndex = queueFamily_;
    queueInfo.queueCount = 1;
    queueInfo.pQueuePriorities = &priority;

    std::vector<const char*> extensions = {VK_KHR_PUSH_DESCRIPTOR_EXTENSION_NAME};
    if (swapchain) {
        if (!hasDeviceExtension(physical_, VK_KHR_SWAPCHAIN_EXTENSION_NAME))
            throw Error(deviceName_ + ": VK_KHR_swapchain is not supported");
        extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
    }
    VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
    info.pNext = &want;
    info.queueCreateInfoCount = 1;
    info.pQueueCreateInfos = &queueInfo;
    info.enabledExtensionCount = uint32_t(extensions.size());
    info.ppEnabledExtensionNames = extensions.data();
    TEXEL_VK(vkCreateDevice(physical_, &info, nullptr, &device_));
    vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
    cmdPushDescriptorSet_ = reinterpret_cast<PFN_vkCmdPushDescriptorSetKHR>(
        vkGetDeviceProcAddr(device_, "vkCmdPushDescriptorSetKHR"));
    if (!cmdPushDescriptorSet_) throw Error(deviceName_ + ": vkCmdPushDescriptorSetKHR is missing");

    VkCommandPoolCreateInfo poolInfo{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    poolInfo.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    poolInfo.queueFamilyIndex = queueFamily_;
    TEXEL_VK(vkCreateCommandPool(device_, &poolInfo, nullptr, &pool_));
    VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    TEXEL_VK(vkCreateFence(device_, &fenceInfo, nullptr, &fence_));
}

void Context::submitAndWait(const std::function<void(VkCommandBuffer)>& record) {
    VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    alloc.commandPool = pool_;
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    VkCommandBuffer cmd;
    TEXEL_VK(vkAllocateCommandBuffers(device_, &alloc, &cmd));
    struct Free {
        VkDevice d;
        VkCommandPool p;
        VkCommandBuffer c;
        ~Free() { vkFreeCommandBuffers(d, p, 1, &c); }
    } freeLater{device_, pool_, cmd};

    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    TEXEL_VK(vkBeginCommandBuffer(cmd, &begin));
    record(cmd);
    TEXEL_VK(vkEndCommandBuffer(cmd));

    VkCommandBufferSubmitInfo cmdInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
    cmdInfo.commandBuffer = cmd;
    VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
    submit.commandBufferInfoCount = 1;
    submit.pCommandBufferInfos = &cmdInfo;
    TEXEL_VK(vkResetFences(device_, 1, &fence_));
    TEXEL_VK(vkQueueSubmit2(queue_, 1, &submit, fence_));
    TEXEL_VK(vkWaitForFences(device_, 1, &fence_, VK_TRUE, UINT64_MAX));
}

void Context::setName(VkObjectType type, uint64_t handle, const std::string& name) const {
    if (!setObjectName_ || !handle) return;
    VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
    info.objectType = type;
    info.objectHandle = handle;
    info.pObjectName = name.c_str();
    setObjectName_(device_, &info);
}

void Context::beginLabel(VkCommandBuffer cmd, const std::string& name) const {
    if (!cmdBeginLabel_) return;
    VkDebugUtilsLabelEXT label{VK_STRUCTURE_TYPE_DEBUG_UTILS_LABEL_EXT};
    label.pLabelName = name.c_str();
    cmdBeginLabel_(cmd, &label);
}

void Context::endLabel(VkCommandBuffer cmd) const {
    if (cmdEndLabel_) cmdEndLabel_(cmd);
}

std::vector<std::string> Context::listDevices() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    VkInstanceCreateInfo info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    info.pApplicationInfo = &app;
    VkInstance instance;
    if (vkCreateInstance(&info, nullptr, &instance) != VK_SUCCESS) return {};
    std::vector<std::string> names;
    for (VkPhysicalDevice d : physicalDevices(instance)) {
        VkPhysicalDeviceProperties p;
        vkGetPhysicalDeviceProperties(d, &p);
        names.emplace_back(p.deviceName);
    }
    vkDestroyInstance(instance, nullptr);
    return names;
}

} // namespace texel
