#include "engine/scene/model_images.h"

#include "engine/scene/toml_reader.h"

#include <cstdlib>

namespace texel {

std::string modelImageName(const ModelImageName& name) {
    std::string s =
        kModelImagePrefix + name.model.string() + "#image=" + std::to_string(name.image);
    if (name.normalScale != 1) s += "&normal_scale=" + formatNumber(name.normalScale);
    if (name.wrapS != kGlRepeat || name.wrapT != kGlRepeat)
        s += "&wrap=" + std::to_string(name.wrapS) + "," + std::to_string(name.wrapT);
    if (name.filter == "nearest" || name.filter == "bilinear") s += "&filter=" + name.filter;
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
    // Options, each once at most: &normal_scale=S, &wrap=S,T, &filter=F.
    bool scaled = false, wrapped = false, filtered = false;
    while (*end != '\0') {
        const std::string rest = end;
        const std::string scaleKey = "&normal_scale=", wrapKey = "&wrap=";
        if (!scaled && rest.compare(0, scaleKey.size(), scaleKey) == 0) {
            const char* q = end + scaleKey.size();
            char* qend = nullptr;
            name.normalScale = std::strtof(q, &qend);
            if (qend == q) return std::nullopt;
            end = qend;
            scaled = true;
        } else if (!wrapped && rest.compare(0, wrapKey.size(), wrapKey) == 0) {
            auto mode = [](const char* q, char** qend) {
                const long m = std::strtol(q, qend, 10);
                return *qend != q &&
                               (m == kGlRepeat || m == kGlMirroredRepeat || m == kGlClampToEdge)
                           ? int(m)
                           : -1;
            };
            char* qend = nullptr;
            name.wrapS = mode(end + wrapKey.size(), &qend);
            if (name.wrapS < 0 || *qend != ',') return std::nullopt;
            const char* t = qend + 1;
            name.wrapT = mode(t, &qend);
            if (name.wrapT < 0) return std::nullopt;
            end = qend;
            wrapped = true;
        } else if (!filtered && rest.compare(0, 8, "&filter=") == 0) {
            const std::string value = rest.substr(8, rest.find('&', 8) - 8);
            if (value != "nearest" && value != "bilinear") return std::nullopt;
            name.filter = value;
            end += 8 + value.size();
            filtered = true;
        } else {
            return std::nullopt;
        }
    }
    return name;
}

} // namespace texel
