#include "engine/vk/validation.h"

#include <cstdio>

namespace texel {
namespace {

constexpr size_t kKeptMessages = 32;

VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                         VkDebugUtilsMessageTypeFlagsEXT,
                                         const VkDebugUtilsMessengerCallbackDataEXT* data,
                                         void* user) {
    static_cast<ValidationLog*>(user)->record(severity, data->pMessage ? data->pMessage : "");
    return VK_FALSE; // never abort the call: we count, tests decide
}

} // namespace

void ValidationLog::record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message) {
    Severity s = Verbose;
    if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT)
        s = Error;
    else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT)
        s = Warning;
    else if (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_INFO_BIT_EXT)
        s = Info;
    std::lock_guard lock(mutex_);
    counts_[s]++;
    if (s >= Warning) {
        if (kept_.size() < kKeptMessages) kept_.emplace_back(message);
        if (echo_)
            std::fprintf(stderr, "validation %s: %s\n", s == Error ? "error" : "warning", message);
    }
}

bool ValidationLog::anyProblems() const {
    std::lock_guard lock(mutex_);
    return counts_[Warning] + counts_[Error] > 0;
}

size_t ValidationLog::count(Severity s) const {
    std::lock_guard lock(mutex_);
    return counts_[s];
}

std::vector<std::string> ValidationLog::messages() const {
    std::lock_guard lock(mutex_);
    return kept_;
}

std::string ValidationLog::summary() const {
    std::lock_guard lock(mutex_);
    return "the validation layer reported " + std::to_string(counts_[Warning]) +
           " warning(s) and " + std::to_string(counts_[Error]) + " error(s)";
}

void ValidationLog::clear() {
    std::lock_guard lock(mutex_);
    counts_ = {};
    kept_.clear();
}

VkDebugUtilsMessengerCreateInfoEXT ValidationLog::messengerInfo(ValidationLog* log) {
    VkDebugUtilsMessengerCreateInfoEXT info{
        VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    info.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT |
                           VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                       VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
    info.pfnUserCallback = onMessage;
    info.pUserData = log;
    return info;
}

} // namespace texel
