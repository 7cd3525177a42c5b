#include "engine/core/error.h"
#include "engine/mesh/obj_loader.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <unistd.h>

using namespace texel;
namespace fs = std::filesystem;

namespace {

fs::path assetsDir() {
    if (const char* env = std::getenv("TEXEL_ASSETS"); env && fs::is_directory(env)) return env;
    if (const char* src = std::getenv("TEXEL_SOURCE_DIR"))
        if (fs::path p = fs::path(src) / ".." / "shared" / "assets"; fs::is_directory(p)) return p;
    return {};
}

// Writes text to a per-test temporary file and removes it afterwards.
struct TempObj {
    fs::path path;
    explicit TempObj(const std::string& text) {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path = fs::temp_directory_path() / ("texel_mesh_" + std::string(info->name()) + "_" +
                                            std::to_string(::getpid()) + ".obj");
        std::ofstream(path) << text;
    }
    ~TempObj() {
        std::error_code ec;
        fs::remove(path, ec);
    }
};

std::string errorOf(const fs::path& p) {
    try {
        loadObj(p);
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

} // namespace

TEST(MeshTestObj, QuadWithUVsIsTriangulatedWithFlippedVAndTangents) {
    // A unit quad in the XY plane facing +Z; vt t = 0 at the bottom (OBJ convention).
    TempObj f("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
              "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
              "f 1/1 2/2 3/3 4/4\n");
    Mesh m = loadObj(f.path);
    ASSERT_EQ(m.vertices.size(), 4u);
    ASSERT_EQ(m.triangleCount(), 2u);
    EXPECT_TRUE(m.hasUVs);
    EXPECT_TRUE(m.hasTangents);
    for (const Vertex& v : m.vertices) {
        EXPECT_NEAR(glm::distance(v.normal, glm::vec3(0, 0, 1)), 0.0f, 1e-6f); // generated, CCW
        EXPECT_FLOAT_EQ(v.uv.x, v.position.x);
        EXPECT_FLOAT_EQ(v.uv.y, 1.0f - v.position.y); // Vulkan: v = 0 at the top
        EXPECT_NEAR(glm::distance(glm::vec3(v.tangent), glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
        // dP/dv points down (-Y) because v grows downwards.
        glm::vec3 b = v.tangent.w * glm::cross(v.normal, glm::vec3(v.tangent));
        EXPECT_LT(b.y, -0.99f);
    }
}

TEST(MeshTestObj, FileNormalsAreKeptAndMissingOnesSmoothed) {
    // Two triangles folded along the x axis; the first has explicit (deliberately odd) normals.
    TempObj f("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 2\n"
              "f 1//1 2//1 3//1\n"
              "f 1 4 2\n");
    Mesh m = loadObj(f.path);
    EXPECT_FALSE(m.hasUVs);
    EXPECT_FALSE(m.hasTangents);
    ASSERT_EQ(m.vertices.size(), 6u); // corners with and without normals are distinct vertices
    for (size_t i = 0; i < 3; ++i)
        EXPECT_EQ(m.vertices[m.indices[i]].normal, glm::vec3(0, 0, 1)); // normalized file normal
    // Second triangle (1, 4, 2) lies in the XZ plane; CCW gives +Y. Its vertices 1 and 2 also
    // touch the first triangle (+Z, equal area), so they get the area-weighted mean.
    glm::vec3 n4 = m.vertices[m.indices[4]].normal, n1 = m.vertices[m.indices[3]].normal;
    EXPECT_LT(glm::distance(n4, glm::vec3(0, 1, 0)), 1e-6f);
    EXPECT_LT(glm::distance(n1, glm::normalize(glm::vec3(0, 1, 1))), 1e-6f);
    for (const Vertex& v : m.vertices)
        EXPECT_NEAR(glm::dot(glm::vec3(v.tangent), v.normal), 0.0f, 1e-6f);
}

TEST(MeshTestObj, Errors) {
    std::string msg = errorOf("/nonexistent/dir/missing.obj");
    EXPECT_NE(msg.find("missing.obj"), std::string::npos) << msg;
    {
        TempObj f("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
        msg = errorOf(f.path);
        EXPECT_NE(msg.find(f.path.filename().string()), std::string::npos) << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    {
        TempObj f("# nothing here\nv 0 0 0\n");
        msg = errorOf(f.path);
        EXPECT_NE(msg.find("no triangles"), std::string::npos) << msg;
    }
}

TEST(MeshTestAssets, Bunny) {
    fs::path assets = assetsDir();
    if (assets.empty()) GTEST_SKIP() << "shared assets not found (set TEXEL_ASSETS)";
    Mesh m = loadObj(assets / "meshes" / "bunny.obj");
    EXPECT_EQ(m.name, "bunny");
    EXPECT_EQ(m.vertices.size(), 1839u);
    EXPECT_EQ(m.triangleCount(), 3674u);
    EXPECT_FALSE(m.hasUVs);
    EXPECT_FALSE(m.hasTangents);
    // Generated normals are unit; for a closed outward-wound mesh most point away from the centre.
    Bounds b = computeBounds(m);
    int outward = 0;
    for (const Vertex& v : m.vertices) {
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
        outward += glm::dot(v.normal, v.position - b.center()) > 0.0f;
    }
    EXPECT_GT(outward, 0.8 * m.vertices.size());
}

TEST(MeshTestAssets, Teapot) {
    fs::path assets = assetsDir();
    if (assets.empty()) GTEST_SKIP() << "shared assets not found (set TEXEL_ASSETS)";
    Mesh m = loadObj(assets / "meshes" / "teapot.obj");
    EXPECT_EQ(m.vertices.size(), 792u);
    EXPECT_EQ(m.triangleCount(), 992u);
    for (const Vertex& v : m.vertices)
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    for (uint32_t i : m.indices)
        ASSERT_LT(i, m.vertices.size());
}
