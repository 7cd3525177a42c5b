#pragma once
// Locating the shared test assets and scratch folders for the io tests.
#include "engine/core/assets_folder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <unistd.h>

namespace texel::test {

// The shared assets folder (engine/core/assets_folder.h); empty path when absent.
inline std::filesystem::path assetsDir() {
    return existingAssetsFolder();
}

// A fresh empty folder for one test, removed when the object goes away.
struct ScratchDir {
    std::filesystem::path path;
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = std::filesystem::temp_directory_path() /
               ("texel_io_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
                std::to_string(::getpid()));
        std::filesystem::remove_all(path);
        std::filesystem::create_directories(path);
    }
    ~ScratchDir() {
        std::error_code ec;
        std::filesystem::remove_all(path, ec);
    }
};

} // namespace texel::test

#define TEXEL_REQUIRE_ASSETS(dir)                                                                  \
    const std::filesystem::path dir = ::texel::test::assetsDir();                                  \
    if (dir.empty())                                                                               \
    GTEST_SKIP() << "shared assets not found (set TEXEL_ASSETS or place them at "                  \
                    "../shared/assets next to the source tree)"
