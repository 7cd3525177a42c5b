// libFuzzer target: mip-layout's input handling (planMipLayout: the output, style, filter and
// --levels checks, then the input file through loadImage), and its two layouts of a chain.
// Input: NUL-separated fields: input path, -o, --levels, --style, --filter, then the bytes of
// the input file. Paths are relative to a private folder holding a folder `dir`, a FIFO `fifo`
// and a regular file `old.png`; an input path without '/' that names a supported image gets
// the file bytes written to it first.
// Contract: InputError, or a plan that matches the options (RGBA level 0 of the right type
// within 16384 texels per side, one --levels path per level of the full chain, in that folder)
// -- and either way nothing was written: the folder holds what it held before.
// An input whose header claims more than 2^16 texels (within the 16384 limit) is skipped: its
// path is that of a smaller image, but allocating and clearing up to 4 GiB takes up to seconds
// under ASan, and fuzzing would spend its time there.
#include "engine/io/load_image.h"
#include "engine/io/quiet_stderr.h"
#include "fuzz/fuzz_contract.h"
#include "tools/texel-render/mip_layout_plan.h"

#include <OpenImageIO/imageio.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <set>

namespace fs = std::filesystem;

namespace texel::fuzz {
namespace {

std::set<std::string> listing(const fs::path& dir) {
    std::set<std::string> names;
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
        names.insert(e.path().lexically_relative(dir).string() + ":" +
                     std::to_string(e.is_regular_file() ? e.file_size() : 0));
    return names;
}

bool claimsHugeImage(const fs::path& file) {
    QuietStderr quiet;
    // The reader loadImage uses, alone: ImageInput::create(filename) would try every other.
    const char* reader = imageReaderName(file);
    if (!reader) return false;
    auto in = OIIO::ImageInput::create(reader);
    OIIO::ImageSpec spec;
    if (!in || !in->open(file.string(), spec)) return false;
    const uint64_t w = uint64_t(std::max(in->spec().width, 0));
    const uint64_t h = uint64_t(std::max(in->spec().height, 0));
    return w * h > (1u << 16) && w <= 16384 && h <= 16384;
}

// Level m of a chain of level0's size (content does not matter to the layout's shape).
std::vector<ImageData> chainOf(const ImageData& level0) {
    std::vector<ImageData> levels;
    for (uint32_t w = level0.width, h = level0.height;;
         w = std::max(1u, w / 2), h = std::max(1u, h / 2)) {
        levels.push_back(ImageData::make(w, h, 4, level0.type, level0.colorSpace));
        if (w == 1 && h == 1) break;
    }
    return levels;
}

void checkLayouts(const ImageData& level0) {
    const std::vector<ImageData> levels = chainOf(level0);
    require(levels.size() == mipLevelCount(level0.width, level0.height), "mipLevelCount");
    const ImageData w = williamsLayout(levels);
    require(w.width >= 2 * level0.width && w.height >= 2 * level0.height &&
                w.width <= 2 * level0.width + uint32_t(levels.size()) &&
                w.height <= 2 * level0.height + uint32_t(levels.size()),
            "williams layout of " + std::to_string(level0.width) + "x" +
                std::to_string(level0.height) + " is " + std::to_string(w.width) + "x" +
                std::to_string(w.height));
    const ImageData p = pyramidLayout(levels);
    uint32_t sum = 0;
    for (const ImageData& l : levels)
        sum += l.width;
    require(p.width == sum && p.height == level0.height, "pyramid layout size");
}

void checkPlan(const MipLayoutCommand& cmd, const MipLayoutPlan& plan) {
    const ImageData& l0 = plan.level0;
    require(l0.channels == 4, "level 0 is not RGBA");
    require(l0.width >= 1 && l0.height >= 1 && l0.width <= 16384 && l0.height <= 16384,
            "level 0 size outside 1..16384");
    require(l0.bytes.size() == l0.byteSize(), "level 0 bytes disagree with its size");
    require(plan.floatInput ? l0.type == PixelType::F32
                            : (l0.type == PixelType::U8 && l0.colorSpace == ColorSpace::SRGB),
            "level 0 type is not the documented one");
    if (l0.type == PixelType::F32)
        for (size_t i = 0; i < size_t(l0.width) * l0.height * 4; ++i)
            requireFinite(l0.data<float>()[i], "level 0 texel", 1e300);
    if (cmd.levelsDir.empty())
        require(plan.levelPaths.empty(), "level paths without --levels");
    else {
        require(plan.levelPaths.size() == mipLevelCount(l0.width, l0.height),
                "not one --levels path per level");
        // As folders: "levels/" and "levels" name the same one (a trailing '/' once failed here).
        const auto folder = [](const fs::path& f) { return (f / "").lexically_normal(); };
        for (const fs::path& p : plan.levelPaths)
            require(folder(p.parent_path()) == folder(cmd.levelsDir) && p != fs::path(cmd.output),
                    "level path " + p.string() + " outside --levels or equal to -o");
    }
    if (size_t(l0.width) * l0.height <= (1u << 16)) checkLayouts(l0); // as the skip above
}

} // namespace
} // namespace texel::fuzz

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    using namespace texel::fuzz;
    const fs::path& dir = privateTempDir();
    fs::create_directory(dir / "dir");
    if (mkfifo((dir / "fifo").c_str(), 0600) != 0) violated("mkfifo");
    std::ofstream(dir / "old.png") << "an earlier output";
    if (chdir(dir.c_str()) != 0) violated("chdir");
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    using namespace texel;
    using namespace texel::fuzz;
    std::vector<std::string> f = splitAtNul(data, size, 6);
    f.resize(6);
    MipLayoutCommand cmd;
    cmd.input = f[0];
    cmd.output = f[1];
    cmd.levelsDir = f[2];
    if (!f[3].empty()) cmd.style = f[3];
    if (!f[4].empty()) cmd.filter = f[4];
    const fs::path& dir = privateTempDir();
    const std::set<std::string> before = listing(dir);
    // Only a plain name in the private folder is written, never a path the input chose. A name
    // the file system refuses (longer than NAME_MAX) is not written: exists() would throw.
    std::error_code ec;
    const bool writeInput = !cmd.input.empty() && cmd.input.find('/') == std::string::npos &&
                            cmd.input != "." && cmd.input != ".." &&
                            isSupportedImageExtension(cmd.input) && !fs::exists(cmd.input, ec) &&
                            !ec;
    if (writeInput) std::ofstream(dir / cmd.input, std::ios::binary) << f[5];
    const std::set<std::string> withInput = listing(dir);
    if (writeInput && claimsHugeImage(dir / cmd.input)) {
        fs::remove(dir / cmd.input);
        return 0;
    }

    inputErrorOrValid([&] { checkPlan(cmd, planMipLayout(cmd)); });

    require(listing(dir) == withInput, "planMipLayout changed the files in its folder");
    if (writeInput) fs::remove(dir / cmd.input);
    require(listing(dir) == before, "the input file was not cleaned up");
    return 0;
}
