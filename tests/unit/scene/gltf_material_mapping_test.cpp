// gltfMaterial's mapping of glTF material data to texel's keys (docs/scene.md, "glTF models"),
// on a GltfModel built here: metallic-roughness to shininess and specular by the documented
// formulas, and alpha, sides, occlusion and emission to the forward technique's parameters
// only (another technique gets none of them), each set only where it differs from forward's
// default.
#include "engine/mesh/gltf_loader.h"
#include "engine/scene/gltf_mesh.h"
#include "engine/scene/model_images.h"

#include <gtest/gtest.h>

#include <cmath>

namespace texel {
namespace {

GltfModel oneMaterial(const GltfMaterial& m) {
    GltfModel model;
    model.path = "/models/m.gltf";
    model.materials = {m};
    model.images.resize(2);
    return model;
}

TEST(GltfMaterialMapping, MetallicRoughnessBecomesShininessAndSpecular) {
    GltfMaterial g;
    g.baseColorFactor = {0.2f, 0.4f, 0.6f, 1.0f};
    g.metallic = 1;
    g.roughness = 0.5f; // alpha = 0.25: n = 2 / 0.0625 - 2 = 30
    const Material m = gltfMaterial(oneMaterial(g), 0, "bump");
    EXPECT_FLOAT_EQ(m.shininess, 30.0f);
    EXPECT_FLOAT_EQ(m.specular, 0.4f); // mix(0.04, mean(0.2, 0.4, 0.6), 1)
    g.metallic = 0;
    g.roughness = 1; // n = 0, clamped to 1
    const Material d = gltfMaterial(oneMaterial(g), 0, "bump");
    EXPECT_FLOAT_EQ(d.shininess, 1.0f);
    EXPECT_FLOAT_EQ(d.specular, 0.04f);
    g.roughness = 0; // the clamp's top
    EXPECT_FLOAT_EQ(gltfMaterial(oneMaterial(g), 0, "bump").shininess, 1024.0f);
    // glTF's default material: metallic 1, roughness 1 on white.
    const Material none = gltfMaterial(oneMaterial(g), -1, "bump");
    EXPECT_FLOAT_EQ(none.specular, 1.0f);
    EXPECT_FLOAT_EQ(none.shininess, 1.0f);
}

TEST(GltfMaterialMapping, AlphaSidesOcclusionAndEmissionAreForwardsParameters) {
    GltfMaterial g;
    g.baseColorFactor = {1, 1, 1, 0.25f};
    g.alphaMode = GltfMaterial::Alpha::Blend;
    g.occlusionImage = 0;
    g.occlusionStrength = 0.5f;
    g.emissiveImage = 1;
    g.emissiveFactor = {0.5f, 0.25f, 1.0f};
    const GltfModel model = oneMaterial(g);
    const Material blend = gltfMaterial(model, 0, "forward");
    const auto& v = blend.params.values();
    EXPECT_EQ(std::get<std::string>(v.at("alpha_mode")), "blend");
    EXPECT_EQ(std::get<double>(v.at("opacity")), 0.25);
    EXPECT_EQ(v.count("alpha_cutoff"), 0u); // mask only
    EXPECT_EQ(std::get<bool>(v.at("double_sided")), false);
    EXPECT_EQ(std::get<std::string>(v.at("occlusion_map")), "gltf:/models/m.gltf#image=0");
    EXPECT_EQ(std::get<double>(v.at("occlusion_strength")), 0.5);
    EXPECT_EQ(std::get<NumberList>(v.at("emissive")).values, (std::vector<double>{0.5, 0.25, 1}));
    EXPECT_EQ(std::get<std::string>(v.at("emissive_map")), "gltf:/models/m.gltf#image=1");

    g.alphaMode = GltfMaterial::Alpha::Mask;
    g.alphaCutoff = 0.75f;
    g.doubleSided = true;
    g.emissiveFactor = glm::vec3(0.0f); // factor 0: no emission, so no map either
    const Material mask = gltfMaterial(oneMaterial(g), 0, "forward");
    const auto& w = mask.params.values(); // of a named Material: into a temporary it would dangle
    EXPECT_EQ(std::get<std::string>(w.at("alpha_mode")), "mask");
    EXPECT_EQ(std::get<double>(w.at("alpha_cutoff")), 0.75);
    EXPECT_EQ(w.count("double_sided"), 0u);
    EXPECT_EQ(w.count("emissive"), 0u);
    EXPECT_EQ(w.count("emissive_map"), 0u);

    // Another technique declares none of these.
    EXPECT_TRUE(gltfMaterial(model, 0, "bump").params.empty());
}

} // namespace
} // namespace texel

namespace texel {
namespace {

// A map's glTF filters ride in its model image name beside the wrap modes.
TEST(GltfMaterialMapping, MapFiltersRoundTripInTheImageName) {
    ModelImageName name{"/models/m.glb", 2, 1, kGlClampToEdge, kGlRepeat, "nearest"};
    const std::string text = modelImageName(name);
    EXPECT_EQ(text, "gltf:/models/m.glb#image=2&wrap=33071,10497&filter=nearest");
    const std::optional<ModelImageName> back = parseModelImageName(text);
    ASSERT_TRUE(back);
    EXPECT_EQ(back->filter, "nearest");
    EXPECT_EQ(back->wrapS, kGlClampToEdge);
    EXPECT_EQ(parseModelImageName("gltf:/m.glb#image=2&filter=bilinear")->filter, "bilinear");
    EXPECT_FALSE(parseModelImageName("gltf:/m.glb#image=2&filter=trilinear"));
    EXPECT_FALSE(parseModelImageName("gltf:/m.glb#image=2&filter=nearest&filter=nearest"));
    name.filter = "trilinear"; // the default is not written
    EXPECT_EQ(modelImageName(name), "gltf:/models/m.glb#image=2&wrap=33071,10497");
}

} // namespace
} // namespace texel
