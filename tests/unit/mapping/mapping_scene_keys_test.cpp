// The mapping keys of a material (docs/scene.md): defaults, parsing, --set shorthands and the
// one-line errors for unknown names, a zero axis and inverses the lecture does not give.
#include "engine/scene/scene_loader.h"
#include "tests/unit/scene/scene_test_util.h"

#include <gtest/gtest.h>

namespace texel::test {
namespace {

Scene sphereWith(const std::vector<std::string>& overrides) {
    return loadSceneText("[[mesh]]\nshape = \"sphere\"\n", "keys.toml", "/tmp", overrides);
}

TEST(MappingSceneKeys, Defaults) {
    const Material m = sphereWith({}).meshes[0].material;
    EXPECT_EQ(m.mapping, Mapping::UV);
    EXPECT_EQ(m.inverse, MappingInverse::Exact);
    EXPECT_EQ(m.seam, SeamHandling::Fixed);
    EXPECT_EQ(m.projectionAxis, glm::vec3(0, 1, 0));
    EXPECT_EQ(m.projectionCenter, glm::vec3(0));
    EXPECT_EQ(m.projectionScale, 1.0f);
}

TEST(MappingSceneKeys, ParseEveryValue) {
    for (size_t i = 0; i < mappingNames().size(); ++i)
        EXPECT_EQ(
            int(sphereWith({"material.mapping=" + mappingNames()[i]}).meshes[0].material.mapping),
            int(i));
    const Material m =
        sphereWith({"material.mapping=spherical", "material.inverse=lecture", "material.seam=naive",
                    "material.projection_axis=[0, 0, 2]", "material.projection_center=[1, 2, 3]",
                    "material.projection_scale=0.5", "material.triplanar_sharpness=8"})
            .meshes[0]
            .material;
    EXPECT_EQ(m.mapping, Mapping::Spherical);
    EXPECT_EQ(m.inverse, MappingInverse::Lecture);
    EXPECT_EQ(m.seam, SeamHandling::Naive);
    EXPECT_EQ(m.projectionAxis, glm::vec3(0, 0, 2));
    EXPECT_EQ(m.projectionCenter, glm::vec3(1, 2, 3));
    EXPECT_EQ(m.projectionScale, 0.5f);
    EXPECT_EQ(m.triplanarSharpness, 8.0f);
}

TEST(MappingSceneKeys, BadValuesAreOneLineInputErrors) {
    const std::string unknown = inputErrorOf([] { sphereWith({"material.mapping=conical"}); });
    EXPECT_NE(unknown.find("mesh.0.material.mapping"), std::string::npos) << unknown;
    EXPECT_NE(unknown.find("uv, planar, cylindrical, spherical, cube, triplanar"),
              std::string::npos)
        << unknown;
    const std::string zero =
        inputErrorOf([] { sphereWith({"material.projection_axis=[0, 0, 0]"}); });
    EXPECT_NE(zero.find("mesh.0.material.projection_axis' must not be zero"), std::string::npos)
        << zero;
    const std::string lecture = inputErrorOf([] {
        sphereWith({"material.mapping=planar", "material.inverse=lecture"});
    });
    EXPECT_NE(lecture.find("mesh.0.material.inverse"), std::string::npos) << lecture;
    EXPECT_NE(inputErrorOf([] { sphereWith({"material.seam=smart"}); }).find("fixed, naive"),
              std::string::npos);
    EXPECT_NE(
        inputErrorOf([] { sphereWith({"material.projection_scale=0"}); }).find("projection_scale"),
        std::string::npos);
    for (const std::string& e : {unknown, zero, lecture})
        EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

} // namespace
} // namespace texel::test
