#include "engine/graph/resource_desc.h"

namespace texel {

ExternalImage external(const Image& image) {
    ExternalImage e;
    e.image = image.handle();
    e.view = image.view();
    e.desc = image.desc(); // Image resolves mipLevels = 0 and cube layers at creation
    for (uint32_t m = 0; m < e.desc.mipLevels; ++m)
        e.mipViews.push_back(image.mipView(m));
    if (e.desc.kind == ImageKind::Cube || e.desc.kind == ImageKind::Array2D)
        e.arrayView = image.arrayView();
    if (image.hasLayerViews())
        for (uint32_t m = 0; m < e.desc.mipLevels; ++m)
            for (uint32_t l = 0; l < e.desc.layers; ++l)
                e.layerViews.push_back(image.layerView(m, l));
    if (image.hasStorageViews())
        for (uint32_t m = 0; m < e.desc.mipLevels; ++m)
            e.storageViews.push_back(image.storageView(m));
    if (image.hasStoredBytesView()) e.storedBytesView = image.storedBytesView();
    return e;
}

} // namespace texel
