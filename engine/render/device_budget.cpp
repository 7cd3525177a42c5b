#include "engine/render/device_budget.h"

#include "engine/core/error.h"
#include "engine/io/load_image.h"

#include <algorithm>

namespace texel {
namespace {

void checkShadowMaps(const DeviceLimits& limits, uint32_t layers, uint32_t size, size_t largest);
void checkSceneImages(const Scene& scene, const DeviceLimits& limits);

std::string mib(VkDeviceSize bytes) {
    return std::to_string((bytes + (1u << 20) - 1) >> 20) + " MiB";
}

} // namespace

DeviceLimits deviceLimits(const Context& ctx) {
    VkPhysicalDeviceMaintenance3Properties m3{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MAINTENANCE_3_PROPERTIES};
    VkPhysicalDeviceProperties2 p{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2, &m3};
    vkGetPhysicalDeviceProperties2(ctx.physicalDevice(), &p);
    DeviceLimits l;
    l.maxAllocation = m3.maxMemoryAllocationSize;
    l.maxImage2D = p.properties.limits.maxImageDimension2D;
    l.maxLayers = p.properties.limits.maxImageArrayLayers;
    return l;
}

void checkAllocation(const DeviceLimits& limits, VkDeviceSize bytes, const std::string& key,
                     const std::string& what) {
    if (limits.maxAllocation == 0 || bytes <= limits.maxAllocation) return;
    throw InputError(key + ": " + what + " would be one allocation of " + mib(bytes) +
                     ", over the device's limit of " + mib(limits.maxAllocation) +
                     " (maxMemoryAllocationSize)");
}

void checkSceneFitsDevice(const Scene& scene, const DeviceLimits& limits) {
    // The HDR colour target is RGBA16F (8 bytes a texel), the largest of the frame's images.
    const uint32_t w = scene.output.width, h = scene.output.height;
    checkAllocation(limits, VkDeviceSize(w) * h * 8, "'output.width' x 'output.height'",
                    "the " + std::to_string(w) + "x" + std::to_string(h) +
                        " HDR colour target (RGBA16F)");
    // Shadow maps: one D32 depth array, every layer at the largest shadow_map_size.
    uint32_t layers = 0, size = 0;
    size_t largest = 0;
    for (size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        if (!l.shadow) continue;
        layers += l.type == Light::Type::Point ? 6 : 1;
        if (l.shadowMapSize > size) size = l.shadowMapSize, largest = i;
    }
    if (layers > 0) checkShadowMaps(limits, layers, size, largest);
    checkSceneImages(scene, limits);
}

namespace {

void checkShadowMaps(const DeviceLimits& limits, uint32_t layers, uint32_t size, size_t largest) {
    const std::string key = "'light." + std::to_string(largest) + ".shadow_map_size'";
    if (limits.maxImage2D && size > limits.maxImage2D)
        throw InputError(key + ": " + std::to_string(size) + " is over the device's " +
                         std::to_string(limits.maxImage2D) + " texels per side");
    if (limits.maxLayers && layers > limits.maxLayers)
        throw InputError(key + ": the shadow maps need " + std::to_string(layers) +
                         " layers, over the device's " + std::to_string(limits.maxLayers));
    checkAllocation(limits, VkDeviceSize(size) * size * 4 * layers, key,
                    "the shadow maps (" + std::to_string(layers) + " layers of " +
                        std::to_string(size) + "x" + std::to_string(size) + " D32)");
}

void checkSceneImages(const Scene& scene, const DeviceLimits& limits) {
    // One image (with its mip chain, 4/3 of level 0) per file, `texelBytes` a texel; the size
    // from the file's header, before anything is loaded. A file whose header does not read is
    // left to its loader to report.
    auto check = [&](const std::filesystem::path& file, uint32_t texelBytes, const std::string& key,
                     const std::string& what) {
        const auto size = imageSize(file);
        if (!size) return;
        const VkDeviceSize bytes = VkDeviceSize(size->first) * size->second * texelBytes * 4 / 3;
        checkAllocation(limits, bytes, key,
                        what + " of " + std::to_string(size->first) + "x" +
                            std::to_string(size->second) + " (" + file.filename().string() + ")");
    };
    for (size_t i = 0; i < scene.meshes.size(); ++i) {
        const Material& m = scene.meshes[i].material;
        const std::string prefix = "'mesh." + std::to_string(i) + ".material.";
        // filter = anisotropic keeps it as linear RGBA16F (engine/render/color_texture_storage.h).
        if (!isBuiltinTexture(m.texture)) {
            if (m.filter == "anisotropic")
                check(m.texture, 8, prefix + "texture'",
                      "the RGBA16F texture (filter anisotropic) with its mip chain");
            else
                check(m.texture, 4, prefix + "texture'", "the RGBA8 texture with its mip chain");
        }
        // A solid height baked at upload (passes/procedural/procedural_height.h; height_resolution
        // is declared by the techniques that bake it): an RGBA32F image with its mip chain,
        // and relief's quadtree of it the same again.
        if (m.params.values().count("height_resolution") && m.params.choice("height") == "solid" &&
            m.texture != "spectral") {
            const auto n = uint32_t(m.params.integer("height_resolution"));
            const std::string key = prefix + "height_resolution'";
            if (limits.maxImage2D && n > limits.maxImage2D)
                throw InputError(key + ": " + std::to_string(n) + " is over the device's " +
                                 std::to_string(limits.maxImage2D) + " texels per side");
            checkAllocation(limits, VkDeviceSize(n) * n * 16 * 4 / 3, key,
                            "the baked solid height of " + std::to_string(n) + "x" +
                                std::to_string(n) + " (RGBA32F with its mip chain)");
        }
        for (const ParamImage& image : m.params.images()) {
            // Height maps are R32F, normal maps and patterns RGBA8: 4 bytes a texel each.
            check(image.path, 4, prefix + image.param + "'", "the image with its mip chain");
            // The relief quadtree and pom's max-mip start (passes/parallax/height_max.cpp): an
            // RGBA32F max-mip chain at the height image's size.
            if (image.param == "height" && m.technique == "relief" &&
                m.params.values().count("relief_accel") &&
                m.params.choice("relief_accel") == "quadtree")
                check(image.path, 16, prefix + "relief_accel' = quadtree",
                      "its RGBA32F max-mip quadtree of the height");
            if (image.param == "height" && m.technique == "pom" &&
                m.params.values().count("pom_accel") && m.params.choice("pom_accel") == "max")
                check(image.path, 16, prefix + "pom_accel' = max",
                      "its RGBA32F max-mip chain of the height");
        }
    }
    for (size_t i = 0; i < scene.decals.size(); ++i)
        if (!scene.decals[i].patternImage.empty())
            check(scene.decals[i].patternImage, 4, "'decal." + std::to_string(i) + ".pattern'",
                  "the RGBA8 pattern with its mip chain");
}

} // namespace

} // namespace texel
