// Human-readable views of a compiled graph: dump() (text) and graphviz() (dot).
#include "engine/graph/render_graph.h"
#include "engine/graph/rendering_merge.h"

#include <sstream>

namespace texel {
namespace {

std::string rangeText(const Subresource& r) {
    auto part = [](uint32_t base, uint32_t count) {
        if (count == Subresource::ALL)
            return base == 0 ? std::string("all") : std::to_string(base) + "..";
        if (count == 1) return std::to_string(base);
        return std::to_string(base) + ".." + std::to_string(base + count - 1);
    };
    return "mips " + part(r.baseMip, r.mipCount) + " layers " + part(r.baseLayer, r.layerCount);
}

const char* loadText(const AttachmentLoad& load) {
    switch (load.op) {
    case AttachmentLoad::Op::Clear:
        return " (clear)";
    case AttachmentLoad::Op::Load:
        return " (load)";
    case AttachmentLoad::Op::DontCare:
        return " (dont-care)";
    }
    return "";
}

std::string quoted(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

} // namespace

std::string RenderGraph::dump() const {
    requireCompiled("dump()");
    std::ostringstream os;
    os << "render graph: " << passes_.size() << " passes kept, " << culled_.size() << " culled\n";
    for (size_t p = 0; p < passes_.size(); ++p) {
        const CompiledPass& pass = passes_[p];
        os << "pass " << p << " '" << pass.name << "' [" << passKindName(pass.kind)
           << (pass.sideEffect ? ", side effect" : "") << "]\n";
        for (const ResourceUse& u : pass.uses) {
            const bool image = u.kind == ResourceKind::Image;
            os << "  " << (u.write ? "writes " : "reads  ") << (image ? "image '" : "buffer '")
               << (image ? images_[u.index].name : buffers_[u.index].name) << "' v" << u.version;
            if (u.write) os << "->v" << u.newVersion;
            os << " " << accessName(u.access);
            if (image) os << " " << rangeText(u.range);
            if (u.attachment) os << loadText(*u.attachment);
            os << "\n";
        }
        if (p > 0 && drawsInRenderingOf(passes_[p - 1], pass)) {
            os << "  draws in the rendering of pass " << p - 1 << " (its barriers are not "
                  "recorded)\n";
        }
        for (const BarrierRecord& b : pass.barriers)
            os << "  barrier " << b.describe() << "\n";
    }
    for (const std::string& name : culled_)
        os << "culled '" << name << "'\n";
    for (const BarrierRecord& b : finalBarriers_)
        os << "final barrier " << b.describe() << "\n";
    auto lifetime = [&](const Lifetime& life) {
        if (!life.used()) return std::string("unused");
        return "passes " + std::to_string(life.first) + ".." + std::to_string(life.last);
    };
    for (const ImageNode& image : images_) {
        os << (image.imported ? "imported" : "transient") << " image '" << image.name << "' "
           << image.desc.width << "x" << image.desc.height << " mips " << image.desc.mipLevels
           << " layers " << image.desc.layers << ": " << lifetime(image.versions.life);
        if (image.versions.exported)
            os << ", exported as " << accessName(image.versions.finalAccess);
        os << "\n";
    }
    for (const BufferNode& buffer : buffers_) {
        os << (buffer.imported ? "imported" : "transient") << " buffer '" << buffer.name << "' "
           << buffer.desc.size << " bytes: " << lifetime(buffer.versions.life);
        if (buffer.versions.exported)
            os << ", exported as " << accessName(buffer.versions.finalAccess);
        os << "\n";
    }
    return os.str();
}

// Passes are boxes (culled ones dashed), resource versions are ellipses; an edge version->pass
// is a read, pass->version a write. Sinks are double ellipses.
std::string RenderGraph::graphviz() const {
    requireCompiled("graphviz()");
    std::ostringstream os;
    os << "digraph render_graph {\n  rankdir=LR;\n  node [fontname=\"monospace\"];\n";
    auto versionNode = [&](const ResourceUse& u, uint32_t version) {
        const bool image = u.kind == ResourceKind::Image;
        return quoted(std::string(image ? "image:" : "buffer:") +
                      (image ? images_[u.index].name : buffers_[u.index].name) + " v" +
                      std::to_string(version));
    };
    for (size_t p = 0; p < nodes_.size(); ++p) {
        const PassNode& pass = nodes_[p];
        const std::string id = quoted("pass:" + std::to_string(p) + " " + pass.name);
        os << "  " << id << " [shape=box, label=" << quoted(pass.name)
           << (pass.kept ? "" : ", style=dashed, color=gray") << "];\n";
        for (const ResourceUse& u : pass.uses) {
            if (!u.write || u.keepsPrevious)
                os << "  " << versionNode(u, u.version) << " -> " << id << ";\n";
            if (u.write)
                os << "  " << id << " -> " << versionNode(u, u.newVersion)
                   << " [label=" << quoted(accessName(u.access)) << "];\n";
        }
    }
    for (const ImageNode& image : images_)
        if (image.versions.exported)
            os << "  "
               << quoted("image:" + image.name + " v" + std::to_string(image.versions.current))
               << " [shape=doublecircle];\n";
    for (const BufferNode& buffer : buffers_)
        if (buffer.versions.exported)
            os << "  "
               << quoted("buffer:" + buffer.name + " v" + std::to_string(buffer.versions.current))
               << " [shape=doublecircle];\n";
    os << "}\n";
    return os.str();
}

} // namespace texel
