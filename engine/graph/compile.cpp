// compile(): validate -> cull -> order -> barriers (barriers.cpp) -> lifetimes.
#include "engine/graph/render_graph.h"
#include <cstdio>

#include "engine/core/error.h"

#include <algorithm>
#include <cstdio>

namespace texel {
namespace {

std::string v(uint32_t version) {
    return "v" + std::to_string(version);
}

const char* kindName(ResourceKind k) {
    return k == ResourceKind::Image ? "image" : "buffer";
}

} // namespace

void RenderGraph::compile() {
    validate();
    cull();
    order();
    deriveBarriers();
    computeLifetimes();
    compiled_ = true;
}

// --- validate -------------------------------------------------------------------------------
// Replays the declarations in order, tracking each resource's current version, so every error
// can name the pass, the resource and both versions.
void RenderGraph::validate() const {
    std::vector<uint32_t> imageVersion(images_.size(), 0), bufferVersion(buffers_.size(), 0);
    for (const PassNode& pass : nodes_) {
        if (!pass.execute)
            throw Error("render graph: pass '" + pass.name + "' has no execute function");
        for (const ResourceUse& use : pass.uses)
            validateUse(pass, use, imageVersion, bufferVersion);

        // Within one pass a subresource may be used several ways only in one layout.
        requireOneLayoutPerSubresource(pass);
        // This pass's writes make the next versions current.
        for (const ResourceUse& use : pass.uses) {
            if (!use.write) continue;
            auto& current = use.kind == ResourceKind::Image ? imageVersion[use.index]
                                                            : bufferVersion[use.index];
            current = std::max(current, use.newVersion);
        }
    }

    for (const ImageNode& image : images_) {
        if (image.versions.exported && !image.imported && image.versions.current == 0)
            throw Error("render graph: transient image '" + image.name +
                        "' is exported but no pass writes it");
    }
    for (const BufferNode& buffer : buffers_) {
        if (buffer.versions.exported && !buffer.imported && buffer.versions.current == 0)
            throw Error("render graph: transient buffer '" + buffer.name +
                        "' is exported but no pass writes it");
    }
}

// Pairs of uses of one image only, each (layout, range) once: a pass that draws thousands of
// meshes declares thousands of reads, mostly of the same few images the same way, and comparing
// every pair of them made compile() quadratic in the draw count.
void RenderGraph::requireOneLayoutPerSubresource(const PassNode& pass) const {
    std::vector<const ResourceUse*> uses;
    for (const ResourceUse& u : pass.uses)
        if (u.kind == ResourceKind::Image) uses.push_back(&u);
    std::stable_sort(uses.begin(), uses.end(), [](const ResourceUse* a, const ResourceUse* b) {
        return a->index < b->index;
    });
    auto same = [](const ResourceUse* a, const ResourceUse* b) {
        return a->index == b->index && accessInfo(a->access).layout == accessInfo(b->access).layout &&
               a->range.baseMip == b->range.baseMip && a->range.mipCount == b->range.mipCount &&
               a->range.baseLayer == b->range.baseLayer && a->range.layerCount == b->range.layerCount;
    };
    std::vector<const ResourceUse*> distinct; // one image's distinct uses, in declaration order
    for (size_t first = 0; first < uses.size();) {
        size_t last = first;
        while (last < uses.size() && uses[last]->index == uses[first]->index) ++last;
        distinct.clear();
        for (size_t i = first; i < last; ++i)
            if (std::none_of(distinct.begin(), distinct.end(),
                             [&](const ResourceUse* d) { return same(d, uses[i]); }))
                distinct.push_back(uses[i]);
        for (size_t a = 0; a < distinct.size(); ++a)
            for (size_t b = a + 1; b < distinct.size(); ++b) {
                const ResourceUse &x = *distinct[a], &y = *distinct[b];
                const ImageDesc& d = images_[x.index].desc;
                auto end = [](uint32_t base, uint32_t count, uint32_t total) {
                    return count == Subresource::ALL ? total : base + count;
                };
                const bool mipsOverlap =
                    x.range.baseMip < end(y.range.baseMip, y.range.mipCount, d.mipLevels) &&
                    y.range.baseMip < end(x.range.baseMip, x.range.mipCount, d.mipLevels);
                const bool layersOverlap =
                    x.range.baseLayer < end(y.range.baseLayer, y.range.layerCount, d.layers) &&
                    y.range.baseLayer < end(x.range.baseLayer, x.range.layerCount, d.layers);
                const AccessInfo &ix = accessInfo(x.access), &iy = accessInfo(y.access);
                if (mipsOverlap && layersOverlap && ix.layout != iy.layout)
                    throw Error("render graph: pass '" + pass.name + "' uses image '" +
                                images_[x.index].name + "' as both " + ix.name + " (" +
                                layoutName(ix.layout) + ") and " + iy.name + " (" +
                                layoutName(iy.layout) + ") on overlapping mips/layers");
            }
        first = last;
    }
}

namespace {
std::string hex(uint32_t value) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%x", value);
    return buf;
}
} // namespace

void RenderGraph::validateUse(const PassNode& pass, const ResourceUse& use,
                              const std::vector<uint32_t>& imageVersion,
                              const std::vector<uint32_t>& bufferVersion) const {
    const std::string where = "render graph: pass '" + pass.name + "' ";
    const char* kind = kindName(use.kind);
    const size_t count = use.kind == ResourceKind::Image ? images_.size() : buffers_.size();
    if (use.index == UINT32_MAX)
        throw Error(where + "uses an invalid (default-constructed) " + kind + " handle");
    if (use.graph != serial_)
        throw Error(where + "uses a " + kind + " handle from another RenderGraph (index " +
                    std::to_string(use.index) + ")");
    if (use.index >= count)
        throw Error(where + "uses " + kind + " handle index " + std::to_string(use.index) +
                    ", but the graph has " + std::to_string(count) + " " + kind + "s");

    const bool isImage = use.kind == ResourceKind::Image;
    const std::string& name = isImage ? images_[use.index].name : buffers_[use.index].name;
    const uint32_t current = isImage ? imageVersion[use.index] : bufferVersion[use.index];
    const std::string res = std::string(kind) + " '" + name + "'";
    const AccessInfo& info = accessInfo(use.access);

    if (isImage ? !info.images : !info.buffers)
        throw Error(where + "uses " + res + " as " + info.name + ", which is a " +
                    (isImage ? "buffer" : "image") + "-only access");
    if (use.write != info.writes)
        throw Error(where + (use.write ? "writes " : "reads ") + res + " as " + info.name +
                    ", which " + (info.writes ? "writes; use write()" : "only reads; use read()"));

    if (use.version != current) {
        // Who wrote a version is found by looking for the pass whose write produced it.
        auto writerOf = [&](uint32_t version) -> const PassNode* {
            for (const PassNode& p : nodes_)
                for (const ResourceUse& u : p.uses)
                    if (u.write && u.kind == use.kind && u.index == use.index &&
                        u.graph == serial_ && u.newVersion == version)
                        return &p;
            return nullptr;
        };
        if (use.version > current) {
            const PassNode* self = writerOf(use.version);
            if (self == &pass)
                throw Error(where + "uses " + res + " " + v(use.version) +
                            ", the version it writes itself; declare its reads with the handle "
                            "from before the write (" +
                            v(current) + ")");
            throw Error(where + "uses " + res + " " + v(use.version) +
                        ", which does not exist yet (" + v(current) +
                        " is current); is the handle from another graph?");
        }
        const PassNode* next = writerOf(use.version + 1);
        const std::string by = next ? " by pass '" + next->name + "'" : "";
        if (use.write)
            throw Error("render graph: passes '" + (next ? next->name : std::string("?")) +
                        "' and '" + pass.name + "' both write " + res + " " + v(use.version) +
                        "; a write returns a new handle, pass that one on (" + v(current) +
                        " is current)");
        throw Error(where + "reads " + res + " " + v(use.version) +
                    ", which is stale: it was "
                    "overwritten" +
                    by + " and " + v(current) + " is current");
    }

    if (isImage) {
        const ImageDesc& d = images_[use.index].desc;
        const Subresource& r = use.range;
        const uint32_t mipEnd =
            r.mipCount == Subresource::ALL ? d.mipLevels : r.baseMip + r.mipCount;
        const uint32_t layerEnd =
            r.layerCount == Subresource::ALL ? d.layers : r.baseLayer + r.layerCount;
        if (r.baseMip >= d.mipLevels || mipEnd > d.mipLevels || r.mipCount == 0)
            throw Error(where + "uses " + res + " mips [" + std::to_string(r.baseMip) + ", " +
                        std::to_string(mipEnd) + ") but it has " + std::to_string(d.mipLevels) +
                        " mips");
        if (r.baseLayer >= d.layers || layerEnd > d.layers || r.layerCount == 0)
            throw Error(where + "uses " + res + " layers [" + std::to_string(r.baseLayer) + ", " +
                        std::to_string(layerEnd) + ") but it has " + std::to_string(d.layers) +
                        " layers");
        // An imported image's usage flags are fixed: catch a missing one here, naming the pass,
        // rather than as a validation error at record time.
        const ImageNode& node = images_[use.index];
        if (node.imported && (node.external.desc.usage & info.imageUsage) != info.imageUsage)
            throw Error(where + "uses " + res + " as " + info.name +
                        ", but the image was created without the usage flags that needs (0x" +
                        hex(info.imageUsage & ~node.external.desc.usage) + ")");
        if (use.attachment && pass.kind != PassKind::Graphics)
            throw Error(where + "declares " + res +
                        " as an attachment, but it is not a Graphics pass");
        // Rendering goes through one view: a level view (all layers) or a one-layer view, so an
        // attachment range must be one of those or barriers would cover what is not rendered.
        const bool oneLayerOrAll = r.layerCount == 1 || r.layerCount == Subresource::ALL ||
                                   (r.baseLayer == 0 && r.layerCount == d.layers);
        if (use.attachment && (r.mipCount != 1 || !oneLayerOrAll))
            throw Error(where + "declares " + res +
                        " as an attachment over several mips or a part of its layers; an "
                        "attachment is one mip of one layer or of all layers");
    }
}

// --- cull -----------------------------------------------------------------------------------
// Walks the passes backwards from the sinks (exported resources' final versions and passes with
// side effects): a pass is kept when it produces a needed version; then what it reads, and the
// version it overwrites when that write keeps earlier contents, become needed too.
void RenderGraph::cull() {
    std::vector<std::vector<bool>> imageNeeded(images_.size()), bufferNeeded(buffers_.size());
    for (size_t i = 0; i < images_.size(); ++i) {
        const Versions& ver = images_[i].versions;
        imageNeeded[i].assign(ver.current + 1, false);
        if (ver.exported) imageNeeded[i][ver.current] = true;
    }
    for (size_t i = 0; i < buffers_.size(); ++i) {
        const Versions& ver = buffers_[i].versions;
        bufferNeeded[i].assign(ver.current + 1, false);
        if (ver.exported) bufferNeeded[i][ver.current] = true;
    }
    auto needed = [&](const ResourceUse& u) -> std::vector<bool>::reference {
        auto& list = u.kind == ResourceKind::Image ? imageNeeded[u.index] : bufferNeeded[u.index];
        return list[u.write ? u.newVersion : u.version];
    };
    auto neededBefore = [&](const ResourceUse& u) -> std::vector<bool>::reference {
        auto& list = u.kind == ResourceKind::Image ? imageNeeded[u.index] : bufferNeeded[u.index];
        return list[u.version];
    };

    for (size_t p = nodes_.size(); p-- > 0;) {
        PassNode& pass = nodes_[p];
        pass.kept = pass.sideEffect;
        for (const ResourceUse& u : pass.uses)
            if (u.write && needed(u)) pass.kept = true;
        if (!pass.kept) continue;
        for (const ResourceUse& u : pass.uses)
            if (!u.write || u.keepsPrevious) neededBefore(u) = true;
    }

    // Record who produced each version (for dump() and error messages).
    for (ImageNode& image : images_)
        image.versions.producer.assign(image.versions.current + 1, Lifetime::NONE);
    for (BufferNode& buffer : buffers_)
        buffer.versions.producer.assign(buffer.versions.current + 1, Lifetime::NONE);
    culled_.clear();
    for (size_t p = 0; p < nodes_.size(); ++p) {
        for (const ResourceUse& u : nodes_[p].uses) {
            if (!u.write) continue;
            Versions& ver = u.kind == ResourceKind::Image ? images_[u.index].versions
                                                          : buffers_[u.index].versions;
            ver.producer[u.newVersion] = uint32_t(p);
        }
        if (!nodes_[p].kept) culled_.push_back(nodes_[p].name);
    }
}

// --- order ----------------------------------------------------------------------------------
// Kept passes run in declaration order: a setup can only name versions written by passes added
// before it, so declaration order is already a valid topological order, and it is the order a
// reader of the code expects.
void RenderGraph::order() {
    passes_.clear();
    for (size_t p = 0; p < nodes_.size(); ++p) {
        const PassNode& node = nodes_[p];
        if (!node.kept) continue;
        CompiledPass cp;
        cp.declIndex = uint32_t(p);
        cp.name = node.name;
        cp.kind = node.kind;
        cp.sideEffect = node.sideEffect;
        cp.frontFace = node.frontFace;
        cp.scissor = node.scissor;
        cp.uses = node.uses;
        passes_.push_back(std::move(cp));
    }
}

// --- lifetimes and usage --------------------------------------------------------------------
void RenderGraph::computeLifetimes() {
    for (ImageNode& image : images_) {
        image.versions.life = {};
        image.usage = image.imported ? image.external.desc.usage : image.desc.usage;
    }
    for (BufferNode& buffer : buffers_) {
        buffer.versions.life = {};
        buffer.usage = buffer.desc.usage;
    }
    for (uint32_t p = 0; p < passes_.size(); ++p) {
        for (const ResourceUse& u : passes_[p].uses) {
            Lifetime& life = u.kind == ResourceKind::Image ? images_[u.index].versions.life
                                                           : buffers_[u.index].versions.life;
            if (life.first == Lifetime::NONE) life.first = p;
            life.last = p;
            if (u.kind == ResourceKind::Image)
                images_[u.index].usage |= accessInfo(u.access).imageUsage;
            else
                buffers_[u.index].usage |= accessInfo(u.access).bufferUsage;
        }
    }
    for (ImageNode& image : images_)
        if (image.versions.exported)
            image.usage |= accessInfo(image.versions.finalAccess).imageUsage;
    for (BufferNode& buffer : buffers_)
        if (buffer.versions.exported)
            buffer.usage |= accessInfo(buffer.versions.finalAccess).bufferUsage;
}

} // namespace texel
