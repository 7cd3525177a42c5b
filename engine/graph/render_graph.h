#pragma once
// RenderGraph: passes declare what they read and write; compile() culls what does not reach a
// sink, orders the rest and derives every barrier and layout transition; execute() creates the
// transient resources and records the passes with those barriers.
//
//   RenderGraph graph;
//   ImageHandle color = graph.createImage("color", {.width = 64, .height = 64});
//   struct Clear { ImageHandle out; };
//   auto& clear = graph.addPass<Clear>("clear", PassKind::Graphics,
//       [&](PassBuilder& b, Clear& d) { d.out = b.colorAttachment(color,
//       AttachmentLoad::clearColor(1, 0, 0, 1)); },
//       [](const PassResources&, const Clear&, VkCommandBuffer) {});
//   graph.exportImage(clear.out, Access::TransferSrc);
//   graph.run(ctx, allocator);
//
// Declarations name subresources: a pass may write one mip (Subresource::mip) or render into one
// layer of an array or cube (colorAttachment(img, load, mip, layer), depthAttachment(img, load,
// layer)), and barriers are derived per (mip, layer), so e.g. two shadow passes write layers 0
// and 1 of one depth array and a later pass samples the whole array.
//
// Building and compiling need no device, so tests assert culling, order and the exact barriers.
#include "engine/graph/builder.h"
#include "engine/graph/compiled.h"
#include "engine/graph/gpu_timer.h"
#include "engine/graph/handles.h"
#include "engine/graph/pass_resources.h"
#include "engine/graph/resource_desc.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace texel {

class TransientCache;

// The synchronization state an imported buffer is in when the graph begins.
struct BufferState {
    VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
    VkAccessFlags2 access = VK_ACCESS_2_NONE;
    static BufferState after(Access a) { return {accessInfo(a).stage, accessInfo(a).access}; }
};

struct RunOptions {
    bool timings = false;
    // Submit and wait for each pass on its own: slower, but each pass's time is its own even for
    // graphics work on lavapipe (see /work/shared/LAVAPIPE.md): graphics passes then report the
    // wall time of their submit-and-wait (incl. ~80 us overhead), others their timestamps.
    // Without it, graphics passes' timings are flagged approximate.
    bool submitPerPass = false;
};

class RenderGraph {
  public:
    RenderGraph();
    ~RenderGraph();
    RenderGraph(const RenderGraph&) = delete;
    RenderGraph& operator=(const RenderGraph&) = delete;

    // --- resources -------------------------------------------------------------------------
    // A transient image: created (and named) by execute(); its usage is desc.usage OR-ed with
    // what its declared accesses need. mipLevels = 0 means the full chain.
    ImageHandle createImage(const std::string& name, const ImageDesc& desc);
    ImageHandle importImage(const std::string& name, const ExternalImage& image,
                            ImageState initial = {});
    BufferHandle createBuffer(const std::string& name, const BufferDesc& desc);
    BufferHandle importBuffer(const std::string& name, VkBuffer buffer, VkDeviceSize size,
                              BufferState initial = {});
    // Marks a sink: the resource's final version is kept (with every pass it depends on) and is
    // left in `finalAccess`'s state after the graph (TransferSrc for readback, Present, ...).
    void exportImage(ImageHandle image, Access finalAccess);
    void exportBuffer(BufferHandle buffer, Access finalAccess);

    // --- passes ----------------------------------------------------------------------------
    // setup: void(PassBuilder&, Data&), run now. execute: void(const PassResources&,
    // const Data&, VkCommandBuffer), run by execute() if the pass survives culling.
    template <class Data, class Setup, class Execute>
    const Data& addPass(const std::string& name, PassKind kind, Setup&& setup, Execute&& execute);

    // --- compile ---------------------------------------------------------------------------
    // Stages: validate, cull, order, barriers, lifetimes. Throws texel::Error on misuse.
    void compile();
    bool compiled() const { return compiled_; }

    const std::vector<CompiledPass>& passes() const;
    const std::vector<std::string>& culledPasses() const;
    const std::vector<BarrierRecord>& barriersBefore(uint32_t passIndex) const;
    const std::vector<BarrierRecord>& finalBarriers() const; // to the exported states
    Lifetime lifetime(ImageHandle image) const;
    Lifetime lifetime(BufferHandle buffer) const;
    VkImageUsageFlags imageUsage(ImageHandle image) const;
    VkBufferUsageFlags bufferUsage(BufferHandle buffer) const;
    const ImageDesc& imageDesc(ImageHandle image) const; // mips and layers resolved
    const std::string& name(ImageHandle image) const;
    const std::string& name(BufferHandle buffer) const;

    std::string dump() const;     // passes, culled passes, uses, barriers, lifetimes
    std::string graphviz() const; // dot: passes as boxes, resource versions as ellipses

    // --- execute ---------------------------------------------------------------------------
    // Compiles if needed, creates the transients, and records every kept pass into `cmd`
    // (label, optional timestamps, barriers, dynamic rendering for graphics passes), then the
    // barriers to the exported states. `timer`, if given, is reset and gets one region per pass.
    // Views (whole, per mip, per mip and layer) are the Images' own, made with them; the
    // transient cache is trimmed of entries recent executions did not claim (TransientCache).
    void execute(Context& context, Allocator& allocator, VkCommandBuffer cmd,
                 GpuTimer* timer = nullptr);
    // execute() into its own command buffer(s), submitted and waited for. Returns per-pass
    // timings when options.timings (empty, with a one-line notice, without device timestamps).
    std::vector<PassTiming> run(Context& context, Allocator& allocator, RunOptions options = {});
    // After execute(): the Vulkan object behind a resource (e.g. an exported transient the
    // caller copies from). VK_NULL_HANDLE for a transient that no kept pass uses.
    VkImage physicalImage(ImageHandle image) const;
    VkBuffer physicalBuffer(BufferHandle buffer) const;
    // Shares physical transients with other graphs (e.g. the same graph rebuilt every frame).
    void useTransientCache(std::shared_ptr<TransientCache> cache);

  private:
    friend class PassBuilder;
    friend class PassResources;

    struct PassDataBase {
        virtual ~PassDataBase() = default;
    };
    template <class Data> struct PassData : PassDataBase { Data data{}; };
    using ExecuteFn = std::function<void(const PassResources&, VkCommandBuffer)>;

    struct PassNode {
        std::string name;
        PassKind kind;
        bool sideEffect = false;
        VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
        std::optional<VkRect2D> scissor;
        std::vector<ResourceUse> uses;
        std::unique_ptr<PassDataBase> data;
        ExecuteFn execute;
        bool kept = false;
    };
    // Per-version bookkeeping shared by images and buffers.
    struct Versions {
        uint32_t current = 0;           // while building: the newest version handed out
        std::vector<uint32_t> producer; // producer[v] = declaration index that wrote v (v >= 1)
        bool exported = false;
        Access finalAccess = Access::TransferSrc;
        Lifetime life;
    };
    struct ImageNode {
        std::string name;
        ImageDesc desc;
        bool imported = false;
        ExternalImage external;
        ImageState initial;
        Versions versions;
        VkImageUsageFlags usage = 0;
    };
    struct BufferNode {
        std::string name;
        BufferDesc desc;
        bool imported = false;
        VkBuffer external = VK_NULL_HANDLE;
        BufferState initial;
        Versions versions;
        VkBufferUsageFlags usage = 0;
    };
    // What execute() resolved each resource to.
    struct PhysicalImage {
        VkImage image = VK_NULL_HANDLE;
        VkImageView view = VK_NULL_HANDLE;
        std::vector<VkImageView> mipViews;
        VkImageView arrayView = VK_NULL_HANDLE; // cube or array: Image::arrayView
        std::vector<VkImageView> layerViews;    // [mip * layers + layer]; owned by the Image
        std::vector<VkImageView> storageViews;  // [mip], in storageFormat(); owned by the Image
        VkImageView storedBytesView = VK_NULL_HANDLE;
    };
    struct PhysicalBuffer {
        VkBuffer buffer = VK_NULL_HANDLE;
    };

    uint32_t beginPass(const std::string& name, PassKind kind);
    void endPass(uint32_t pass, std::unique_ptr<PassDataBase> data, ExecuteFn execute);
    void invalidate() { compiled_ = false; }

    // compile stages (compile.cpp, barriers.cpp)
    void validate() const;
    void requireOneLayoutPerSubresource(const PassNode& pass) const;
    void validateUse(const PassNode& pass, const ResourceUse& use,
                     const std::vector<uint32_t>& imageVersion,
                     const std::vector<uint32_t>& bufferVersion) const;
    void cull();
    void order();
    void deriveBarriers();
    void computeLifetimes();

    // execute helpers (execute.cpp)
    void createTransients(Allocator& allocator);
    void recordPass(Context& context, uint32_t passIndex, VkCommandBuffer cmd, GpuTimer* timer,
                    bool approximateTimes);
    void recordBarriers(const std::vector<BarrierRecord>& barriers, VkCommandBuffer cmd) const;
    void beginRendering(const CompiledPass& pass, VkCommandBuffer cmd) const;
    VkImageView attachmentView(const CompiledPass& pass, const ResourceUse& use) const;

    const ImageNode& imageNode(ImageHandle h, const char* what) const;
    const BufferNode& bufferNode(BufferHandle h, const char* what) const;
    void requireCompiled(const char* what) const;

    uint32_t serial_;
    std::vector<ImageNode> images_;
    std::vector<BufferNode> buffers_;
    std::vector<PassNode> nodes_; // declaration order

    bool compiled_ = false;
    std::vector<CompiledPass> passes_;
    std::vector<std::string> culled_;
    std::vector<BarrierRecord> finalBarriers_;

    std::shared_ptr<TransientCache> cache_;
    std::vector<PhysicalImage> physicalImages_;
    std::vector<PhysicalBuffer> physicalBuffers_;
};

template <class Data, class Setup, class Execute>
const Data& RenderGraph::addPass(const std::string& name, PassKind kind, Setup&& setup,
                                 Execute&& execute) {
    // Data lives on the heap so the reference returned (and the one execute sees) stays valid
    // however many passes are added later.
    auto holder = std::make_unique<PassData<Data>>();
    Data& data = holder->data;
    const uint32_t pass = beginPass(name, kind);
    PassBuilder builder(*this, pass);
    setup(builder, data);
    endPass(pass, std::move(holder),
            [exec = std::forward<Execute>(execute), &data](const PassResources& resources,
                                                           VkCommandBuffer cmd) {
                exec(resources, static_cast<const Data&>(data), cmd);
            });
    return data;
}

} // namespace texel
