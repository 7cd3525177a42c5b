#include "engine/vk/keep_driver_mapped.h"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define TEXEL_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) // gcc's spelling
#define TEXEL_ASAN 1
#endif

#ifdef TEXEL_ASAN
#include <dlfcn.h>

#include <initializer_list>
#endif

namespace texel {

void keepDriverMapped() {
#ifdef TEXEL_ASAN
    // The libraries Debian's manifests name (/usr/share/vulkan/{icd.d,*_layer.d}); the loader
    // opens the same files by the same names, so dlopen() returns these handles to it. Flags as
    // the loader's own (lazy, local), plus NODELETE; the handles are never closed on purpose.
    static const bool once = [] {
        for (const char* lib : {"libvulkan_lvp.so", "libVkLayer_khronos_validation.so",
                                "libVkLayer_MESA_device_select.so"})
            dlopen(lib, RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
        return true;
    }();
    (void)once;
#endif
}

} // namespace texel
