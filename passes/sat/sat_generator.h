#pragma once
// SatGenerator: the summed-area table (Crow 1984) of an image, by compute passes in the render
// graph: S(x, y) = sum of texels (x', y') with x' <= x, y' <= y, per channel.
//
// Fast integer path (R8 with width % 4 == 0, RGBA8 UNORM/sRGB, source with TRANSFER_SRC usage,
// subgroup arithmetic): the source bytes are copied to a buffer, one pass stores each row's
// exclusive sums of 32-texel strips, and one pass walks down the strips writing each entry once.
// R8 widths % 512 == 0: a workgroup of 8 (one subgroup) per 512 texels, i.e. four 128-texel
// groups of 16 texels per invocation and row, the row prefix by a subgroup scan (strips_wide);
// other widths % 32 == 0: one
// invocation per strip, 16-byte loads and stores, no subgroup operation (strips_lane*); the
// rest: a workgroup per strip, 4 texels per invocation, a subgroup scan (strips.comp.glsl). On
// lavapipe the table's 16-byte stores are most of the time (llvmpipe runs each storage-buffer
// access as a loop over the 8 lanes, per component). With shaderInt64, strip_offsets_wide,
// strips_wide and strips_lane4 access 16 bytes as two 64-bit components, not four 32-bit ones
// (their *64 variants). Otherwise two O(n) scans: one invocation per row, then down the columns
// (uvec4 columns, 256 adjacent ones per workgroup, where the layout allows).
// - 8-bit sources (R8, R8G8, RGBA8 UNORM, RGBA8 sRGB read as its stored bytes): uint32 sums of
//   the 0..255 values, exact up to 4096x4096 (255 * 4096^2 < 2^32).
// - float sources (R16F, R32F, RGBA16F, RGBA32F): float32 sums of (texel - image mean), Hensley
//   et al. 2005; the mean (vec4) goes to its own buffer. A box sum is then
//   S(x1,y1) - S(x0,y1) - S(x1,y0) + S(x0,y0) + mean * area.
// Layout: row-major, `channels` (1 or 4; 2-channel sources use 4) 32-bit values per texel.
// A table over maxStorageBufferRange (128 MB on lavapipe: 4096^2 x4 is 256 MB) is bound as two
// ranges split at a row; record() throws InputError for tables over two ranges (large floats).
//
//   SatGenerator sat(ctx);
//   SatLayout layout = satLayout(desc);            // sizes the buffers
//   auto out = sat.record(graph, image, desc, tableHandle, meanHandle);
#include "engine/graph/render_graph.h"
#include "engine/render/pipeline.h"

namespace texel {

struct SatLayout {
    uint32_t width = 0, height = 0;
    uint32_t channels = 1; // 32-bit values per texel: 1 or 4
    bool integer = true;   // uint32 (8-bit source) or float32 minus the mean
    VkDeviceSize bytes = 0;
};

// Throws InputError naming `name` for sources SatGenerator cannot take (size 0 or over
// 4096x4096 for 8-bit sources, unsupported format, not a single-layer 2D image).
SatLayout satLayout(const ImageDesc& source, const std::string& name = "image");

struct SatSource; // sat_generator.cpp: the source as the shaders sample it
struct SatSplit;  // sat_generator.cpp: a buffer bound as two ranges

class SatGenerator {
  public:
    explicit SatGenerator(Context& ctx);
    ~SatGenerator();
    SatGenerator(const SatGenerator&) = delete;
    SatGenerator& operator=(const SatGenerator&) = delete;

    struct Result {
        BufferHandle table;
        BufferHandle mean; // float sources only
    };
    // Adds the passes reading mip 0 of `source` and writing `table` (>= satLayout().bytes, with
    // STORAGE usage) and, for float sources, `mean` (16 bytes). Returns the handles written.
    Result record(RenderGraph& graph, ImageHandle source, const ImageDesc& desc, BufferHandle table,
                  BufferHandle mean = {}, const std::string& name = "image");

    // Strip shaders with 32-bit accesses only, even with shaderInt64 (the fallback path; for tests
    // and benchmarks).
    void set32BitAccessOnly(bool only) { access32Only_ = only; }

  private:
    void createPipelines(); // once, on the first record()
    bool useStrips(const ImageDesc& desc, const SatLayout& layout) const;
    SatSplit splitFor(const SatLayout& layout, const std::string& name) const;
    BufferHandle copySourceBytes(RenderGraph& graph, const SatSource& src, const SatLayout& layout,
                                 const std::string& name);
    BufferHandle recordStrips(RenderGraph& graph, const SatSource& src, const SatLayout& layout,
                              BufferHandle table, const std::string& name);

    Context& ctx_;
    Pipeline rows_, columns_, meanRows_, meanTotal_;
    Pipeline stripOffsets_, stripOffsetsWide_, strips_, stripsWide_, stripsLane_,
        stripsLane4_; // strip path
    Pipeline stripOffsetsWide64_, stripsWide64_,
        stripsLane4_64_; // the same with 64-bit accesses (shaderInt64)
    bool pipelinesMade_ = false, stripsSupported_ = false, access32Only_ = false;
    VkDeviceSize maxStorageRange_ = 0, storageAlignment_ = 1; // limits of one storage binding
    VkSampler sampler_ = VK_NULL_HANDLE;
};

} // namespace texel
