// Tangents of a glTF normal-mapped mesh on lavapipe (validation on): a 3x3-vertex sheet in the
// plane z = 0 written here (.gltf + .bin + PNG), with irregular positions and a curved uv map so
// every triangle has its own dP/du, and a normal map of one tangent-space normal.
//  - Without TANGENT: texel generates MikkTSpace tangents; the normal the GPU shows
//    (normal_view = "normals") must match the frame of a CPU MikkTSpace reference written here
//    for this mesh (per vertex: the sum over its triangles of the corner angle times the face's
//    normalize(dP/du), normalized; w from the sign of the uv area), interpolated at the ray
//    cast's hit, within 1 degree. The printout says how far the previous UV-gradient
//    (area-weighted) tangents are from it, so the test is seen to tell the two apart.
//  - With TANGENT (directions unrelated to the uvs): the file's tangents, not generated ones.
// The shaded normal is n = normalize(s.x T + s.y B + s.z N), B = w_gltf (N x T) up the image
// (glTF 2.0 spec 3.9.3; texel's w is the negation, gltf_loader.h).
#include "engine/io/save_image.h"
#include "engine/mesh/tangents.h"
#include "engine/scene/scene_loader.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/mapping_raycast.h"
#include "tests/conformance/plane_normals.h"
#include "tests/harness/gpu_test.h"

#include <cstring>
#include <fstream>

namespace texel::test {
namespace {

constexpr uint32_t kSize = 96;
const glm::u8vec3 kMapTexel(210, 150, 200); // rgb = n_t * 0.5 + 0.5, strongly tilted

struct Sheet {
    std::vector<glm::vec3> positions;
    std::vector<glm::vec2> uvs;
    std::vector<uint16_t> indices;
};

// Positions on a distorted grid over [-1, 1]^2; uv = a curved function of the position (v down
// the image along -y, as glTF's), consistently oriented (every triangle's uv area < 0).
Sheet sheet() {
    Sheet s;
    for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
            glm::vec2 p(float(i - 1), float(j - 1));
            if (i == 1 && j == 1) p = glm::vec2(0.35f, -0.3f);
            if (i == 1 && j == 0) p.x = -0.3f;
            if (i == 0 && j == 1) p.y = 0.25f;
            s.positions.emplace_back(p, 0.0f);
            s.uvs.emplace_back(0.5f * (p.x + 1) + 0.35f * p.y * p.y,
                               0.5f * (1 - p.y) + 0.3f * p.x * p.x + 0.2f * p.x);
        }
    // Two triangles a cell, counter-clockwise from +z, diagonals alternating.
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
            const uint16_t a = uint16_t(j * 3 + i), b = uint16_t(a + 1), c = uint16_t(a + 3),
                           d = uint16_t(a + 4);
            if ((i + j) % 2 == 0)
                s.indices.insert(s.indices.end(), {a, b, d, a, d, c});
            else
                s.indices.insert(s.indices.end(), {a, b, c, b, d, c});
        }
    return s;
}

template <class T> void put(std::string& buf, const T* values, size_t count) {
    buf.append(reinterpret_cast<const char*>(values), count * sizeof(T));
}

// The sheet's folder: sheet.gltf, sheet.bin, normal.png; TANGENT given when `tangents` is not
// empty (glTF convention, w included).
std::filesystem::path writeSheet(const std::string& name, const Sheet& s,
                                 const std::vector<glm::vec4>& tangents) {
    const std::filesystem::path dir = testOutputDir() / name;
    std::filesystem::create_directories(dir);
    ImageData map = ImageData::make(4, 4, 4, PixelType::U8, ColorSpace::Linear);
    for (uint32_t t = 0; t < 16; ++t) {
        uint8_t* p = map.data<uint8_t>() + t * 4;
        p[0] = kMapTexel.x, p[1] = kMapTexel.y, p[2] = kMapTexel.z, p[3] = 255;
    }
    saveImage(dir / "normal.png", map);
    const std::vector<glm::vec3> normals(9, glm::vec3(0, 0, 1));
    std::string bin;
    put(bin, &s.positions[0].x, 27); // 0: 108 bytes
    put(bin, &normals[0].x, 27);     // 108: 108
    put(bin, &s.uvs[0].x, 18);       // 216: 72
    const size_t indexAt = bin.size();
    put(bin, s.indices.data(), s.indices.size()); // 288: 48
    const size_t tangentAt = bin.size();          // 336: 144
    // Always there (zeros without TANGENT), so the views and accessors stay valid; only the
    // attribute's presence differs.
    const std::vector<glm::vec4> stored = tangents.empty() ? std::vector<glm::vec4>(9) : tangents;
    put(bin, &stored[0].x, 36);
    std::ofstream(dir / "sheet.bin", std::ios::binary) << bin;
    std::ofstream(dir / "sheet.gltf")
        << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],
 "meshes":[{"primitives":[{"attributes":{"POSITION":0,"NORMAL":1,"TEXCOORD_0":2)"
        << (tangents.empty() ? "" : R"(,"TANGENT":4)") << R"(},"indices":3,"material":0}]}],
 "materials":[{"normalTexture":{"index":0}}],
 "textures":[{"source":0}],"images":[{"uri":"normal.png"}],
 "buffers":[{"uri":"sheet.bin","byteLength":)"
        << bin.size() << R"(}],
 "bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":108},{"buffer":0,"byteOffset":108,"byteLength":108},
   {"buffer":0,"byteOffset":216,"byteLength":72},{"buffer":0,"byteOffset":)"
        << indexAt << R"(,"byteLength":48},{"buffer":0,"byteOffset":)" << tangentAt
        << R"(,"byteLength":144}],
 "accessors":[{"bufferView":0,"componentType":5126,"count":9,"type":"VEC3","min":[-1,-1,0],"max":[1,1,0]},
   {"bufferView":1,"componentType":5126,"count":9,"type":"VEC3"},
   {"bufferView":2,"componentType":5126,"count":9,"type":"VEC2"},
   {"bufferView":3,"componentType":5123,"count":24,"type":"SCALAR"},
   {"bufferView":4,"componentType":5126,"count":9,"type":"VEC4"}]})";
    return dir / "sheet.gltf";
}

// The MikkTSpace reference for this sheet (one group per vertex: no mirrored uvs, no shared
// duplicates, N = +z everywhere): T = normalize(sum_t angle_t * normalize(dP/du_t)).
std::vector<glm::dvec3> mikkReference(const Sheet& s, double& uvAreaSign) {
    std::vector<glm::dvec3> sum(9, glm::dvec3(0));
    uvAreaSign = 0;
    for (size_t t = 0; t < s.indices.size(); t += 3) {
        const uint16_t c[3] = {s.indices[t], s.indices[t + 1], s.indices[t + 2]};
        const glm::dvec3 e1 = glm::dvec3(s.positions[c[1]] - s.positions[c[0]]);
        const glm::dvec3 e2 = glm::dvec3(s.positions[c[2]] - s.positions[c[0]]);
        const glm::dvec2 d1 = glm::dvec2(s.uvs[c[1]] - s.uvs[c[0]]);
        const glm::dvec2 d2 = glm::dvec2(s.uvs[c[2]] - s.uvs[c[0]]);
        const double det = d1.x * d2.y - d1.y * d2.x;
        const double sign = det > 0 ? 1 : -1;
        EXPECT_TRUE(uvAreaSign == 0 || uvAreaSign == sign) << "the sheet must not mirror";
        uvAreaSign = sign;
        const glm::dvec3 dPdu = glm::normalize((e1 * d2.y - e2 * d1.y) / det);
        for (int k = 0; k < 3; ++k) {
            const glm::dvec3 p = glm::dvec3(s.positions[c[k]]);
            const glm::dvec3 a = glm::normalize(glm::dvec3(s.positions[c[(k + 1) % 3]]) - p);
            const glm::dvec3 b = glm::normalize(glm::dvec3(s.positions[c[(k + 2) % 3]]) - p);
            sum[c[k]] += std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * dPdu;
        }
    }
    for (glm::dvec3& t : sum)
        t = glm::normalize(t);
    return sum;
}

// The shaded normal the glTF frame gives at each pixel: the vertex tangents `t` interpolated at
// the ray cast's hit (the raycast mesh carries t.xy in its uv slot: N = +z, T in the plane),
// `w` the glTF sign.
struct Expected {
    std::vector<std::optional<glm::dvec3>> normal;
};
Expected expectedNormals(const Scene& scene, const Sheet& s, const std::vector<glm::dvec3>& t,
                         double w) {
    Mesh carrier;
    for (size_t i = 0; i < 9; ++i) {
        Vertex v;
        v.position = s.positions[i];
        v.normal = glm::vec3(0, 0, 1);
        v.uv = glm::vec2(t[i]);
        carrier.vertices.push_back(v);
    }
    carrier.indices.assign(s.indices.begin(), s.indices.end());
    const MeshRaycaster caster(carrier, glm::mat4(1.0f));
    const glm::dvec3 ts = glm::dvec3(kMapTexel) / 255.0 * 2.0 - 1.0;
    const glm::dvec3 m = glm::normalize(ts);
    Expected e;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x) {
            const Hit h = caster.cast(pixelRay(scene.camera, kSize, kSize, x, y));
            // Off the sheet and within ~1.5 pixels of its border: no reference.
            if (!h.hit || std::abs(h.position.x) > 0.95 || std::abs(h.position.y) > 0.95) {
                e.normal.emplace_back();
                continue;
            }
            const glm::dvec3 T = glm::normalize(glm::dvec3(h.uv, 0.0));
            const glm::dvec3 N(0, 0, 1), B = w * glm::cross(N, T);
            e.normal.push_back(glm::normalize(m.x * T + m.y * B + m.z * N));
        }
    return e;
}

ErrorStats compare(const ImageData& hdr, const Expected& want) {
    ErrorStats err;
    for (uint32_t y = 0; y < kSize; ++y)
        for (uint32_t x = 0; x < kSize; ++x)
            if (want.normal[y * kSize + x])
                if (const std::optional<glm::dvec3> got = gpuNormal(hdr, x, y))
                    err.add(degreesBetween(*got, *want.normal[y * kSize + x]));
    return err;
}

ErrorStats compareExpected(const Expected& a, const Expected& b) {
    ErrorStats err;
    for (size_t i = 0; i < a.normal.size(); ++i)
        if (a.normal[i] && b.normal[i]) err.add(degreesBetween(*a.normal[i], *b.normal[i]));
    return err;
}

Scene sheetScene(const std::filesystem::path& file, const std::string& name) {
    return loadSceneText(R"(technique = "normal"
[camera]
position = [0.0, 0.0, 2.8]
target = [0.0, 0.0, 0.0]
fov = 45
[[mesh]]
file = ")" + file.string() + R"("
[mesh.material]
normal_view = "normals"
[output]
width = 96
height = 96
)",
                         name, testOutputDir());
}

class GltfTangents : public GpuTest {};

TEST_F(GltfTangents, GeneratedTangentsAreMikkTSpaces) {
    const Sheet s = sheet();
    double uvSign = 0;
    const std::vector<glm::dvec3> mikk = mikkReference(s, uvSign);
    // MikkTSpace's w: +1 where the uv area is positive; glTF's w is its negation (texel's
    // bitangent along +v, glTF's up the image).
    const double gltfW = -uvSign;
    const std::filesystem::path file = writeSheet("gltf_tangent_generated", s, {});
    const Scene scene = sheetScene(file, "gltf_tangent_generated");
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const Expected want = expectedNormals(scene, s, mikk, gltfW);
    const ErrorStats err = compare(hdr, want);

    // What the previous generator (area-weighted UV gradients, computeTangents) would show.
    Mesh old;
    for (size_t i = 0; i < 9; ++i) {
        Vertex v;
        v.position = s.positions[i];
        v.normal = glm::vec3(0, 0, 1);
        v.uv = s.uvs[i];
        old.vertices.push_back(v);
    }
    old.indices.assign(s.indices.begin(), s.indices.end());
    old.hasUVs = true;
    computeTangents(old);
    std::vector<glm::dvec3> oldT;
    double oldVertexWorst = 0;
    for (size_t i = 0; i < 9; ++i) {
        oldT.push_back(glm::dvec3(glm::vec3(old.vertices[i].tangent)));
        oldVertexWorst = std::max(oldVertexWorst, degreesBetween(oldT[i], mikk[i]));
    }
    const ErrorStats oldErr = compareExpected(expectedNormals(scene, s, oldT, gltfW), want);
    std::printf("[ measured ] generated tangents: %llu pixels, shaded normal within %.3f deg of "
                "the MikkTSpace reference (mean %.3f); UV-gradient tangents differ from it by "
                "up to %.2f deg at the vertices, %.2f deg in the shaded normal\n",
                (unsigned long long)err.pixels, err.max, err.mean(), oldVertexWorst, oldErr.max);
    EXPECT_GT(err.pixels, 2000u);
    // One 8-bit map texel (exact), float interpolation and the half-float target: < 1 degree.
    EXPECT_LT(err.max, 1.0);
    EXPECT_GT(oldErr.max, 2.0) << "the sheet does not tell MikkTSpace from UV gradients";
}

TEST_F(GltfTangents, FileTangentsAreUsed) {
    const Sheet s = sheet();
    // Tangents unrelated to the uvs: directions fanning from 10 to 90 degrees, glTF w = +1.
    std::vector<glm::vec4> file;
    std::vector<glm::dvec3> directions;
    for (int i = 0; i < 9; ++i) {
        const double a = glm::radians(10.0 + 10.0 * i);
        directions.emplace_back(std::cos(a), std::sin(a), 0.0);
        file.emplace_back(glm::vec3(directions.back()), 1.0f);
    }
    const std::filesystem::path path = writeSheet("gltf_tangent_file", s, file);
    const Scene scene = sheetScene(path, "gltf_tangent_file");
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);
    const ErrorStats err = compare(hdr, expectedNormals(scene, s, directions, 1.0));
    double uvSign = 0;
    const ErrorStats mikkErr =
        compareExpected(expectedNormals(scene, s, mikkReference(s, uvSign), -uvSign),
                        expectedNormals(scene, s, directions, 1.0));
    std::printf("[ measured ] file tangents: %llu pixels, shaded normal within %.3f deg of the "
                "file's frame (mean %.3f); generated ones would be up to %.2f deg off\n",
                (unsigned long long)err.pixels, err.max, err.mean(), mikkErr.max);
    EXPECT_GT(err.pixels, 2000u);
    EXPECT_LT(err.max, 1.0);
    EXPECT_GT(mikkErr.max, 5.0);
}

} // namespace
} // namespace texel::test
