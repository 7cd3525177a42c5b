#pragma once
// A sampled image with a full mip chain made from one decoded image: material textures, height
// and normal maps (GpuScene) and decal patterns (passes/decal) are all made this way.
#include "engine/core/image_data.h"
#include "engine/graph/render_graph.h"
#include "engine/memory/allocator.h"
#include "engine/render/upload.h"
#include "engine/resources/image.h"

#include <memory>
#include <string>

namespace texel {

// Creates `out` (sampled, every mip level) and records the upload of `data` into level 0 and
// its chain: by `mips` where it takes the format, else by blits. Returns the image's handle in
// `graph`.
ImageHandle uploadSampledImage(Allocator& allocator, Uploader& uploader, RenderGraph& graph,
                               const MipChainRecorder& mips, const ImageData& data,
                               const std::string& name, std::unique_ptr<Image>& out);

} // namespace texel
