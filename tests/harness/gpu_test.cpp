#include "tests/harness/gpu_test.h"

#include "engine/core/assets_folder.h"
#include "tests/harness/validation_check.h"

#include <cstdlib>

namespace texel::test {

std::unique_ptr<Context> GpuTest::context_;
std::unique_ptr<Allocator> GpuTest::allocator_;

void GpuTest::SetUpTestSuite() {
    context_ = openValidatedContext();
    allocator_ = std::make_unique<Allocator>(*context_);
}

void GpuTest::TearDownTestSuite() {
    closeValidatedContext(allocator_, context_);
}

void GpuTest::SetUp() {
    context_->validationLog().clear();
}

void GpuTest::TearDown() {
    vkDeviceWaitIdle(context_->device());
    expectLayerSilent(context_->validationLog(), "during the test");
}

std::filesystem::path sourceDir() {
    const char* dir = std::getenv("TEXEL_SOURCE_DIR");
    return dir ? std::filesystem::path(dir) : std::filesystem::current_path();
}

std::filesystem::path testOutputDir() {
    const char* dir = std::getenv("TEXEL_TEST_OUTPUT");
    std::filesystem::path p =
        dir ? std::filesystem::path(dir) : std::filesystem::current_path() / "test-output";
    std::filesystem::create_directories(p);
    return p;
}

std::filesystem::path assetsDir() {
    return existingAssetsFolder();
}

} // namespace texel::test
