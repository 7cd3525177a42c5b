#include "tests/harness/image_check.h"

#include "engine/io/save_image.h"
#include "tests/harness/gpu_test.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace texel::test {

ImageDiff checkImage(const std::string& name, const ImageData& gpu, const ImageData& reference,
                     const Tolerance& tol, const ImageData* mask) {
    ImageDiff diff = compareImages(gpu, reference, tol.threshold, mask);
    std::printf("[ measured ] %s: %s\n", name.c_str(), describe(diff).c_str());
    const bool ok = diff.fractionOver <= tol.maxFractionOver && diff.rmse <= tol.maxRmse;
    if (!ok) {
        const std::filesystem::path dir = testOutputDir();
        saveImage(dir / (name + "_gpu.png"), gpu);
        saveImage(dir / (name + "_reference.png"), reference);
        saveImage(dir / (name + "_diff.png"), differenceImage(gpu, reference, 8.0));
        ADD_FAILURE() << name << ": " << describe(diff) << " exceeds tolerance (over "
                      << tol.threshold << " allowed on " << tol.maxFractionOver * 100
                      << "% of pixels, RMSE <= " << tol.maxRmse << "); images in " << dir.string();
    }
    return diff;
}

} // namespace texel::test
