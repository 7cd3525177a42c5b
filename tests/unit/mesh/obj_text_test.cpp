// loadObjText: the OBJ loader on text in memory (the path the OBJ fuzz target drives; cases it
// found are at the end).
#include "engine/core/error.h"
#include "engine/mesh/obj_loader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace std::string_literals;

using namespace texel;

namespace {

std::string errorOf(const std::string& text) {
    try {
        loadObjText("t.obj", text);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

} // namespace

TEST(ObjText, TriangleFromMemory) {
    const Mesh m = loadObjText("t.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    EXPECT_EQ(m.indices.size(), 3u);
    EXPECT_EQ(m.name, "t");
    EXPECT_NEAR(m.vertices[0].normal.z, 1.0f, 1e-6f);
}

TEST(ObjText, ErrorsNameTheLabel) {
    EXPECT_EQ(errorOf("v nan 0 0\n"), "t.obj: line 1: 'v' value 'nan' is not a finite number");
}

// Found by fuzz/obj_fuzzer: the check skipped "#..." as a comment, tinyobjloader (which knows
// comments only at a line's start) read "v #0 01e20" as the vertex (0, 1e20, 0), past 1e9.
TEST(ObjText, FuzzCommentMidLineIsACommentForTheParserToo) {
    const Mesh m = loadObjText("t.obj", "v 0 0 0 # 9e20\nv 1 0 0\nv #0 01e20\nf 1 2 3\n");
    ASSERT_EQ(m.vertices.size(), 3u);
    EXPECT_EQ(m.vertices[2].position, glm::vec3(0.0f)); // "v" with no numbers: the origin
    EXPECT_EQ(m.vertices[0].position, glm::vec3(0.0f));
}

// The same disagreement over line ends: tinyobjloader ends a line at a lone '\r'.
TEST(ObjText, FuzzLoneCarriageReturnEndsALineForTheCheckToo) {
    EXPECT_EQ(errorOf("v 0 0 0\nv 1 0 0\n# c\rv 0 1e20 0\nf 1 2 3\n"),
              "t.obj: line 4: 'v' value 1e20 is beyond the limit of 1e9");
    EXPECT_EQ(errorOf("v 0 0 0\0v 1e20 0 0\n"s),
              "t.obj: line 1: a NUL byte (not an OBJ text file)");
}
