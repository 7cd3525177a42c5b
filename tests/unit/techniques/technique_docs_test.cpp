// A technique declares its parameters once; docs/scene.md must list each one as declared
// (name, type/range/default as describeParam() words them, and its one line of doc).
#include "engine/scene/solid_texture.h"
#include "passes/technique.h"
#include "tests/unit/scene/scene_test_util.h"

#include <gtest/gtest.h>

namespace texel {
namespace {

TEST(TechniqueDocs, SceneDocListsEveryDeclaredParameter) {
    const std::string doc = test::sceneDocText();
    ASSERT_FALSE(doc.empty()) << "docs/scene.md not found (TEXEL_SOURCE_DIR)";
    for (const TechniqueInfo& t : techniques()) {
        EXPECT_NE(doc.find("| `" + t.name + "` |"), std::string::npos)
            << "technique " << t.name << " missing from docs/scene.md";
        for (const ParamDecl& p : t.params) {
            const std::string row = "| `" + t.name + "` | `" + p.name + "` | " +
                                    describeParam(p) + " | " + p.doc + " |";
            EXPECT_NE(doc.find(row), std::string::npos) << "docs/scene.md should have the row\n"
                                                        << row;
        }
    }
}

// The solid textures' parameters are every technique's (engine/scene/solid_texture.h), listed
// once in their own table as `solid` rows.
TEST(TechniqueDocs, SceneDocListsEverySolidTextureParameter) {
    const std::string doc = test::sceneDocText();
    ASSERT_FALSE(doc.empty()) << "docs/scene.md not found (TEXEL_SOURCE_DIR)";
    for (const ParamDecl& p : solidTextureParams()) {
        const std::string row =
            "| `solid` | `" + p.name + "` | " + describeParam(p) + " | " + p.doc + " |";
        EXPECT_NE(doc.find(row), std::string::npos) << "docs/scene.md should have the row\n"
                                                    << row;
    }
}

} // namespace
} // namespace texel
