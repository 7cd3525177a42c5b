#include "engine/scene/model_images.h"

#include "engine/scene/toml_reader.h"

#include <cstdlib>

namespace texel {

std::string modelImageName(const ModelImageName& name) {
    std::string s =
        kModelImagePrefix + name.model.string() + "#image=" + std::to_string(name.image);
    if (name.normalScale != 1) s += "&normal_scale=" + formatNumber(name.normalScale);
    return s;
}

std::optional<ModelImageName> parseModelImageName(const std::string& text) {
    const std::string prefix = kModelImagePrefix;
    if (text.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
    const size_t hash = text.rfind("#image=");
    if (hash == std::string::npos || hash <= prefix.size()) return std::nullopt;
    ModelImageName name;
    name.model = text.substr(prefix.size(), hash - prefix.size());
    if (!name.model.is_absolute()) return std::nullopt;
    const char* p = text.c_str() + hash + 7;
    char* end = nullptr;
    const long image = std::strtol(p, &end, 10);
    if (end == p || image < 0 || image > 1 << 20) return std::nullopt;
    name.image = int(image);
    const std::string rest = end;
    if (rest.empty()) return name;
    const std::string scaleKey = "&normal_scale=";
    if (rest.compare(0, scaleKey.size(), scaleKey) != 0) return std::nullopt;
    const char* q = end + scaleKey.size();
    char* qend = nullptr;
    name.normalScale = std::strtof(q, &qend);
    if (qend == q || *qend != '\0') return std::nullopt;
    return name;
}

} // namespace texel
