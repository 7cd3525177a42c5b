#pragma once
// Typed, versioned references to render-graph resources.
//
// A handle names one *version* of a resource: every write returns the next version and makes
// the old handle stale, so the graph can tell "reads what pass A wrote" from "reads what pass B
// wrote" without string keys. `graph` records which RenderGraph minted the handle, so a handle
// carried over from another graph is reported instead of silently aliasing a different resource.
#include <cstdint>

namespace texel {

template <class Tag> struct Handle {
    uint32_t index = UINT32_MAX;
    uint32_t version = 0;
    uint32_t graph = 0; // serial of the RenderGraph that created it (0 = none)

    bool valid() const { return index != UINT32_MAX; }
    friend bool operator==(const Handle&, const Handle&) = default;
};

using ImageHandle = Handle<struct ImageTag>;
using BufferHandle = Handle<struct BufferTag>;

} // namespace texel
