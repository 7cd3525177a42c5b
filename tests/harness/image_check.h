#pragma once
// Comparing a GPU image with a CPU reference inside a test: prints the measured error
// (max abs, RMSE, PSNR, share of pixels over the threshold) and, on failure, writes the
// rendered, reference and difference images to the test-output folder.
#include "engine/core/image_data.h"
#include "engine/reference/compare.h"

#include <string>

namespace texel::test {

struct Tolerance {
    double threshold = 2.0 / 255.0; // a pixel "differs" when some channel is off by more
    double maxFractionOver = 0.0;   // allowed share of differing pixels
    double maxRmse = 1.0;
};

// Returns the diff; records a test failure (with images written) when out of tolerance.
ImageDiff checkImage(const std::string& name, const ImageData& gpu, const ImageData& reference,
                     const Tolerance& tolerance, const ImageData* mask = nullptr);

} // namespace texel::test
