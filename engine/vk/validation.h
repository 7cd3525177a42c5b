#pragma once
// Counts every message the validation layers send through VK_EXT_debug_utils, by severity,
// and keeps the first few texts so a failing test can show what was said.
#include <vulkan/vulkan.h>

#include <array>
#include <mutex>
#include <string>
#include <vector>

namespace texel {

class ValidationLog {
  public:
    enum Severity { Verbose, Info, Warning, Error, SeverityCount };

    void record(VkDebugUtilsMessageSeverityFlagBitsEXT severity, const char* message);
    // Warnings and errors are what "the validation layer said something" means.
    bool anyProblems() const;
    size_t count(Severity s) const;
    std::vector<std::string> messages() const;
    // "the validation layer reported W warning(s) and E error(s)", for a tool's error line.
    std::string summary() const;
    void clear();
    // When set, each warning/error is also printed to stderr as it arrives.
    void setEcho(bool echo) { echo_ = echo; }

    // Fills a create-info that routes messages into `log`.
    static VkDebugUtilsMessengerCreateInfoEXT messengerInfo(ValidationLog* log);

  private:
    mutable std::mutex mutex_;
    std::array<size_t, SeverityCount> counts_{};
    std::vector<std::string> kept_;
    bool echo_ = true;
};

} // namespace texel
