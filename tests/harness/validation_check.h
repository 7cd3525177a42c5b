#pragma once
// What every GPU test fixture checks of the Khronos validation layer: that it said nothing
// during a test, and nothing while the suite's context is destroyed. At vkDestroyDevice the
// layer names every Vulkan object the suite created and never destroyed, so a leak of a
// texel object is a failing suite, not just memory LeakSanitizer might blame on the driver.
#include "engine/memory/allocator.h"
#include "engine/vk/context.h"

#include <memory>
#include <string>

namespace texel::test {

// A lavapipe context with validation and synchronization validation on; messages are
// counted and kept for the checks below, not printed.
std::unique_ptr<Context> openValidatedContext();

// Adds a GoogleTest failure listing what the layer said, with `when` ("during the test"),
// and clears the log for whatever comes next.
void expectLayerSilent(ValidationLog& log, const std::string& when);

// Destroys `allocator` and then `context`, and fails (the suite, when called from
// TearDownTestSuite) if the layer said anything meanwhile.
void closeValidatedContext(std::unique_ptr<Allocator>& allocator,
                           std::unique_ptr<Context>& context);
void closeValidatedContext(std::unique_ptr<Context>& context);

} // namespace texel::test
