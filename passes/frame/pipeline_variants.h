#pragma once
// A technique's pipeline variants by key: prepare() creates them before the first frame and
// record() only looks them up, so no pipeline is ever compiled on a frame's path. A variant
// that record() asks for and prepare() did not make is a programming error, not a slow frame.
#include "engine/core/error.h"
#include "engine/render/pipeline.h"

#include <map>
#include <memory>
#include <string>

namespace texel {

template <class Key> class PipelineVariants {
  public:
    // In prepare(): the variant for `key`, made by `make()` (returning a Pipeline) if new.
    template <class Make> const Pipeline& prepare(const Key& key, Make&& make) {
        std::unique_ptr<Pipeline>& slot = pipelines_[key];
        if (!slot) slot = std::make_unique<Pipeline>(make());
        return *slot;
    }
    // In record(): the variant prepare() made.
    const Pipeline& at(const Key& key, const std::string& technique) const {
        auto it = pipelines_.find(key);
        if (it == pipelines_.end())
            throw Error(technique + ": record() needs a pipeline variant prepare() did not make");
        return *it->second;
    }
    size_t size() const { return pipelines_.size(); }

  private:
    std::map<Key, std::unique_ptr<Pipeline>> pipelines_;
};

} // namespace texel
