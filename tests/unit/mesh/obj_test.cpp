#include "engine/core/assets_folder.h"
#include "engine/core/error.h"
#include "engine/mesh/obj_loader.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sys/stat.h>
#include <unistd.h>

using namespace texel;
namespace fs = std::filesystem;

namespace {

fs::path assetsDir() {
    return existingAssetsFolder();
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

// tinyobjloader reads nan/inf as 0 and wraps indices past 32 bits: the text is checked first,
// and every such line is refused naming the file and line.
TEST(MeshTestObj, NonFiniteValuesAndIndicesPastTheVerticesAreRefusedWithTheirLine) {
    const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
    const struct {
        std::string text, mention;
    } cases[] = {
        {"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "line 1: 'v' value 'nan' is not a finite"},
        {"v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n", "line 2: 'v' value 'inf' is not a finite"},
        {tri + "vn 0 0 -infinity\nf 1//1 2//1 3//1\n", "line 4: 'vn' value '-infinity'"},
        {tri + "vt 0 NaN\nf 1/1 2/1 3/1\n", "line 4: 'vt' value 'NaN'"},
        {tri + "v 1e30 0 0\nf 1 2 3\n", "line 4: 'v' value 1e30 is beyond the limit"},
        {tri + "f 1 2 1e20\n", "line 4: face index '1e20' is not a valid index"},
        {tri + "f 1 2 4294967299\n", "line 4: face index 4294967299 refers to a missing vertex"},
        {tri + "f 1 2 99999999999999999999999\n", "line 4: face index '9999"},
        {tri + "f 1 2 0\n", "line 4: face index '0' is not a valid index"},
        {tri + "f -1 -2 -4\n", "line 4: face index -4 refers to a missing vertex"},
        {tri + "vt 0 0\nf 1/1 2/2 3/1\n", "line 5: face index 2 refers to a missing texture"},
        {tri + "f 1//1 2//1 3//1\n", "line 4: face index 1 refers to a missing normal"},
    };
    for (const auto& c : cases) {
        TempObj f(c.text);
        const std::string msg = errorOf(f.path);
        EXPECT_NE(msg.find(f.path.filename().string() + ": " + c.mention), std::string::npos)
            << msg << "\nfor\n"
            << c.text;
    }
    TempObj ok(tri + "v +0.5 -1e-3 2E2\nf -4 -3 -2\nf 1 2 4\n");
    EXPECT_EQ(loadObj(ok.path).triangleCount(), 2u);
}

// Every input path is checked before it is opened: a FIFO, a device or a folder would block
// the parser or feed it without end.
TEST(MeshTestObj, NonRegularFilesAreRefusedBeforeOpening) {
    EXPECT_NE(errorOf("/dev/zero").find("/dev/zero: is not a regular file"), std::string::npos);
    EXPECT_NE(errorOf("/tmp").find("/tmp: is a directory"), std::string::npos);
    const fs::path fifo = fs::temp_directory_path() / ("texel_fifo_" + std::to_string(::getpid()));
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(errorOf(fifo).find("is not a regular file"), std::string::npos);
    fs::remove(fifo);
}
