#pragma once
// SurfaceBindings (passes/frame/surface_draws.h) for a technique that records its own pass
// instead of addSurfacePass (displacement: tessellation stages, patch batches): declares what
// they read in the pass's setup, and turns them into descriptor writes in its execute.
// (addSurfacePass does the same for its draws.)
#include "passes/frame/surface_draws.h"

#include <deque>
#include <vector>

namespace texel {

// In a pass's setup: reads every binding's image or buffer (fragment stage).
void readBindings(PassBuilder& b, const std::vector<SurfaceBinding>& bindings);

// In a pass's execute: the writes of `bindings`, plus any added; the infos they point at live
// as long as this object.
class BindingWrites {
  public:
    BindingWrites(const PassResources& res, const std::vector<SurfaceBinding>& bindings);
    void add(const VkWriteDescriptorSet& write) { writes_.push_back(write); }
    const std::vector<VkWriteDescriptorSet>& writes() const { return writes_; }

  private:
    std::deque<VkDescriptorImageInfo> images_; // a deque: pointers stay valid as it grows
    std::deque<VkDescriptorBufferInfo> buffers_;
    std::vector<VkWriteDescriptorSet> writes_;
};

} // namespace texel
