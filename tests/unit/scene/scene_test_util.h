#pragma once
// Shared helpers for the scene tests: scratch scene files and capturing InputError text.
#include "engine/core/error.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <unistd.h>

namespace texel::test {

// A per-test scratch folder, removed when the test ends.
class ScratchDir {
  public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = std::filesystem::temp_directory_path() /
                ("texel-scene-" + std::string(info->test_suite_name()) + "-" + info->name() + "-" +
                 std::to_string(::getpid()));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ScratchDir(const ScratchDir&) = delete;
    ScratchDir& operator=(const ScratchDir&) = delete;

    // Writes `text` to `relative` inside the folder and returns its full path as a string.
    std::string write(const std::string& relative, const std::string& text) const {
        std::filesystem::path p = path_ / relative;
        std::filesystem::create_directories(p.parent_path());
        std::ofstream(p, std::ios::binary) << text;
        return p.string();
    }
    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

// docs/scene.md's text, read from TEXEL_SOURCE_DIR (ctest sets it; else the working folder);
// empty when it is not there. For the tests that check the doc against the code's declarations.
inline std::string sceneDocText() {
    const char* root = std::getenv("TEXEL_SOURCE_DIR");
    std::ifstream in(std::filesystem::path(root ? root : ".") / "docs/scene.md");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The message of the InputError `fn` throws; records a failure if it throws nothing or
// something else, so a silent acceptance of bad input cannot pass.
inline std::string inputErrorOf(const std::function<void()>& fn) {
    try {
        fn();
    } catch (const InputError& e) {
        return e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "expected InputError, got other exception: " << e.what();
        return {};
    }
    ADD_FAILURE() << "expected InputError, nothing was thrown";
    return {};
}

} // namespace texel::test
