#pragma once
// Running out of memory, host or device, outside the loaders (which name their file): one line
// naming the stage that ran out -- uploading, rendering, reading back, writing -- exit 1.
#include "engine/core/error.h"

#include <new>
#include <string>
#include <string_view>

namespace texel {

// Running out of memory, host or device, where the cause is known but not the stage: vkCheck
// throws it for VK_ERROR_OUT_OF_HOST_MEMORY / VK_ERROR_OUT_OF_DEVICE_MEMORY, the device-memory
// allocator when a block cannot be had. duringStage() gives it (and std::bad_alloc) its stage.
class OutOfMemoryError : public Error {
  public:
    using Error::Error;
};

// Runs `body`. Running out of memory inside it -- std::bad_alloc, or an OutOfMemoryError --
// becomes one Error "out of memory while <stage> (<what ran out>)", exit 1 in every tool. The
// result is a plain Error, so an enclosing stage keeps the innermost name; so do the loaders'
// own "PATH: out of memory while loading ..." Errors, which pass through unchanged.
template <class Body> decltype(auto) duringStage(std::string_view stage, Body&& body) {
    try {
        return body();
    } catch (const OutOfMemoryError& e) {
        throw Error("out of memory while " + std::string(stage) + " (" + e.what() + ")");
    } catch (const std::bad_alloc&) {
        throw Error("out of memory while " + std::string(stage) + " (std::bad_alloc)");
    }
}

} // namespace texel
