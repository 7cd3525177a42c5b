#include "tests/harness/gpu_test.h"

#include "engine/core/assets_folder.h"

#include <cstdlib>

namespace texel::test {

std::unique_ptr<Context> GpuTest::context_;
std::unique_ptr<Allocator> GpuTest::allocator_;

void GpuTest::SetUpTestSuite() {
    ContextOptions options;
    options.validation = true; // always: any validation message fails the test
    options.echoValidation = false;
    context_ = std::make_unique<Context>(options);
    allocator_ = std::make_unique<Allocator>(*context_);
}

void GpuTest::TearDownTestSuite() {
    allocator_.reset();
    context_.reset();
}

void GpuTest::SetUp() {
    context_->validationLog().clear();
}

void GpuTest::TearDown() {
    vkDeviceWaitIdle(context_->device());
    const ValidationLog& log = context_->validationLog();
    if (log.anyProblems()) {
        std::string text;
        for (const std::string& m : log.messages())
            text += "\n  " + m;
        ADD_FAILURE() << "validation layer reported " << log.count(ValidationLog::Error)
                      << " error(s), " << log.count(ValidationLog::Warning)
                      << " warning(s):" << text;
    }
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
