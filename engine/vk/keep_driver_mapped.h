#pragma once
// Sanitizer builds only: keeps the Vulkan driver (lavapipe, and the LLVM it links) and the
// layers mapped until the process exits, so LeakSanitizer can still see them then.
namespace texel {

// Opens the ICD and layer libraries with RTLD_NODELETE before the Vulkan loader does; the
// loader's dlclose() at vkDestroyInstance then leaves them mapped. Without this LSan, which
// runs at exit, sees their heap blocks after their globals are gone: those blocks show up as
// leaks whose stacks are `<unknown module>`, so no suppression can name them. A library not
// installed is skipped. Does nothing outside an AddressSanitizer build.
void keepDriverMapped();

} // namespace texel
