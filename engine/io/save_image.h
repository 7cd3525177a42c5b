#pragma once
// Writing ImageData to PNG (8-bit) or OpenEXR (half/float), atomically: the file is written
// under a new temporary name in the destination folder, decoded back whole, and renamed over
// the target only then (engine/io/output_files.h), so a failed or interrupted save never
// leaves a half-written file behind. Several files of one run are written all or none with
// an OutputBatch.
//
// PNG: U8 images are written byte for byte (their colorSpace only labels them). F16/F32 images
//      (linear values, see convert.h) are clamped to [0,1] and, if their colorSpace is SRGB,
//      encoded with the sRGB OETF; with Linear they are quantized as they are. To save a
//      linear-light render for viewing, set colorSpace = SRGB on it first.
// EXR: F16 is written as half, F32 as float, exactly. U8 images are decoded to linear (sRGB
//      ones with the EOTF) and written as half. Compression: ZIP (lossless).
// Channels: 1 = Y, 2 = Y,A, 3 = RGB, 4 = RGBA.
#include "engine/core/image_data.h"
#include "engine/io/output_files.h"

#include <filesystem>

namespace texel {

// The format follows the extension (.png, .exr); anything else is an InputError naming the path,
// as is a target that is not a regular file (checkOutputPath). A missing parent folder is
// created. Write failures throw Error naming the path.
void saveImage(const std::filesystem::path& path, const ImageData& image);

// The same, staged in `batch`: the target is replaced when the batch commits.
void saveImage(OutputBatch& batch, const std::filesystem::path& path, const ImageData& image);

// What saveImage checks of a path before writing: the extension and checkOutputPath. For
// checking every output of a run before the run's work.
void checkImageOutputPath(const std::filesystem::path& path);

} // namespace texel
