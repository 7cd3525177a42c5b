#pragma once
// A technique's per-draw choices resolved once (STYLE.md, "resolve once"): prepare() turns each
// draw's material into a typed struct -- its pipeline, numeric parameters, sampler -- and
// record() only reads them, so no string lookup, check or pipeline creation happens on a
// frame's path. prepare() may run again for some draws (a live parameter change): their
// entries are replaced, the others' kept.
#include "engine/core/error.h"

#include <cstdint>
#include <map>
#include <string>

namespace texel {

template <class T> class ResolvedDraws {
  public:
    // In prepare().
    void set(uint32_t draw, T value) { items_[draw] = std::move(value); }
    // In record(): what prepare() resolved for `draw`.
    const T& at(uint32_t draw, const std::string& technique) const {
        auto it = items_.find(draw);
        if (it == items_.end())
            throw Error(technique + ": record() needs draw " + std::to_string(draw) +
                        ", which prepare() did not resolve");
        return it->second;
    }
    size_t size() const { return items_.size(); }

  private:
    std::map<uint32_t, T> items_;
};

} // namespace texel
