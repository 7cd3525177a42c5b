#pragma once
// The environment the envmap and mirror tests light their scenes with: syntheticLatLong
// (envmap_reference.h) saved as synthetic.exr in the test's own folder under the test-output
// folder, where the scene's [environment] file and its relative paths point.
#include "engine/io/save_image.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/harness/gpu_test.h"

#include <filesystem>
#include <string>

namespace texel::test {

struct SyntheticEnvironment {
    std::filesystem::path dir;  // the test's folder
    std::filesystem::path file; // dir / "synthetic.exr"
    ImageData latLong;          // what the file holds
};

inline SyntheticEnvironment writeSyntheticEnvironment(const std::string& folder,
                                                      uint32_t width = 512, uint32_t height = 256) {
    SyntheticEnvironment env{testOutputDir() / folder, {}, syntheticLatLong(width, height)};
    std::filesystem::create_directories(env.dir);
    env.file = env.dir / "synthetic.exr";
    saveImage(env.file, env.latLong);
    return env;
}

} // namespace texel::test
