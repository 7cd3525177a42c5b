// The planar mirror (technique = "mirror", the virtual viewpoint) against a CPU ray tracer of
// the same small scene: a mirror floor, an unlit red sphere above it, the smooth synthetic
// environment around. Each pixel's ray is followed to its first hit; on the floor it is
// reflected and followed again (to the sphere, or out to the environment, sampled bilinearly).
// Pixels within a pixel and a half of an outline are left out (rasterization and the 64 x 32
// mesh decide those). And a green sphere behind the mirror (under the floor) must change
// nothing: the oblique near plane keeps it out of the reflected view.
#include "engine/core/error.h"
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/synthetic_environment.h"
#include "tests/harness/gltf_text.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <cstring>
#include <fstream>

namespace texel::test {
namespace {

constexpr uint32_t kW = 128, kH = 96;
constexpr float kFloor = 3; // the floor's half size (plane scale)
const glm::vec3 kCenter(0, 0.6f, 0);
constexpr float kRadius = 0.5f;
const glm::vec3 kRed(1.0f, 0.2f, 0.1f);

// The mirror floor's [[mesh]] keys: the built-in plane scaled to the floor, by default.
const char* kPlaneFloor = "shape = \"plane\"\nscale = [3, 1, 3]\n";

std::string sceneText(const std::filesystem::path& env, bool hiddenSphere,
                      const std::string& floor = kPlaneFloor) {
    std::string text = R"([camera]
position = [0, 1.2, 3.5]
target = [0, 0.2, 0]
fov = 45
[environment]
file = ")" + env.string() +
                       R"("
[[mesh]]
)" + floor + R"([mesh.material]
technique = "mirror"
[[mesh]]
shape = "sphere"
translate = [0, 0.6, 0]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = "white"
color = [1, 0.2, 0.1]
ambient = 1
specular = 0
)";
    if (hiddenSphere)
        text += R"([[mesh]]
shape = "sphere"
translate = [0.8, -1.2, 0]
scale = [0.5, 0.5, 0.5]
[mesh.material]
texture = "white"
color = [0, 1, 0]
ambient = 1
specular = 0
)";
    return text + "[output]\nwidth = 128\nheight = 96\n";
}

// What the ray sees: 0 the environment, 1 the sphere, 2 the floor reflecting the environment,
// 3 the floor reflecting the sphere; and its radiance.
struct Traced {
    int what = 0;
    glm::vec3 color{0};
};
std::optional<float> sphereHit(glm::vec3 o, glm::vec3 d) {
    const glm::vec3 oc = o - kCenter;
    const float b = glm::dot(oc, d), c = glm::dot(oc, oc) - kRadius * kRadius;
    const float disc = b * b - c;
    if (disc <= 0) return std::nullopt;
    const float t = -b - std::sqrt(disc);
    return t > 1e-4f ? std::optional<float>(t) : std::nullopt;
}
Traced trace(const ImageData& env, glm::vec3 o, glm::vec3 d) {
    const std::optional<float> ts = sphereHit(o, d);
    std::optional<float> tf;
    if (d.y < 0) {
        const float t = -o.y / d.y;
        const glm::vec3 p = o + t * d;
        if (std::abs(p.x) <= kFloor && std::abs(p.z) <= kFloor) tf = t;
    }
    if (ts && (!tf || *ts < *tf)) return {1, kRed};
    if (!tf) return {0, sampleLatLong(env, latLongUV(d))};
    const glm::vec3 p = o + *tf * d, r(d.x, -d.y, d.z);
    if (sphereHit(p, r)) return {3, kRed};
    return {2, sampleLatLong(env, latLongUV(r))};
}

glm::vec3 rayAt(const Camera& c, float px, float py) {
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float halfH = std::tan(glm::radians(c.fov) * 0.5f), halfW = halfH * float(kW) / kH;
    return glm::normalize(forward + (2 * px / kW - 1) * halfW * right +
                          (1 - 2 * py / kH) * halfH * up);
}

class Mirror : public GpuTest {};

TEST_F(Mirror, MatchesARayTracedMirrorAndHidesWhatIsBehindIt) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("mirror");
    const Scene scene = loadSceneText(sceneText(sky.file, false), "mirror", sky.dir);
    const ImageData hdr = renderHdr(ctx(), allocator(), scene);

    const char* names[4] = {"environment", "sphere", "mirror: environment", "mirror: sphere"};
    double sum[4] = {};
    uint64_t count[4] = {}, bad = 0, checked = 0;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            const Traced t = trace(sky.latLong, scene.camera.position,
                                   rayAt(scene.camera, float(x) + 0.5f, float(y) + 0.5f));
            bool edge = false;
            for (float dy : {-1.5f, 0.0f, 1.5f})
                for (float dx : {-1.5f, 0.0f, 1.5f})
                    edge = edge ||
                           trace(sky.latLong, scene.camera.position,
                                 rayAt(scene.camera, float(x) + 0.5f + dx, float(y) + 0.5f + dy))
                                   .what != t.what;
            if (edge) continue;
            const glm::dvec4 got = hdrTexel(hdr, x, y);
            const double e2 = (std::pow(got.r - t.color.r, 2) + std::pow(got.g - t.color.g, 2) +
                               std::pow(got.b - t.color.b, 2)) /
                              3;
            sum[t.what] += e2;
            ++count[t.what];
            ++checked;
            bad += std::sqrt(e2) > 0.05;
        }
    for (int k = 0; k < 4; ++k) {
        std::printf("[ measured ] mirror scene, %s: RMSE %.5f over %llu pixels\n", names[k],
                    count[k] ? std::sqrt(sum[k] / double(count[k])) : 0.0,
                    (unsigned long long)count[k]);
        EXPECT_GT(count[k], 200u) << names[k];
        EXPECT_LT(std::sqrt(sum[k] / double(std::max<uint64_t>(count[k], 1))), 0.01) << names[k];
    }
    std::printf("[ measured ] mirror scene: %llu of %llu pixels off by more than 0.05\n",
                (unsigned long long)bad, (unsigned long long)checked);
    EXPECT_LE(bad, checked / 200);

    // Behind the mirror: the green sphere under the floor changes no pixel.
    const Scene hidden = loadSceneText(sceneText(sky.file, true), "mirror", sky.dir);
    const ImageData withHidden = renderHdr(ctx(), allocator(), hidden);
    uint64_t changed = 0;
    for (size_t i = 0; i < hdr.bytes.size(); i += 8)
        changed += std::memcmp(hdr.bytes.data() + i, withHidden.bytes.data() + i, 8) != 0;
    std::printf("[ measured ] a sphere behind the mirror changes %llu pixels\n",
                (unsigned long long)changed);
    EXPECT_EQ(changed, 0u);
    if (bad > checked / 200) saveImage(sky.dir / "mirror.exr", hdr);
}

// A quad (two triangles) in the object's z = 0 plane, [-1, 1]^2, its corner (1, 1) lifted by
// `lift` along z, as OBJ text.
std::string quadObj(float lift) {
    return "v -1 -1 0\nv 1 -1 0\nv 1 1 " + std::to_string(lift) +
           "\nv -1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\nvn 0 0 1\n"
           "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n";
}

std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
    return path;
}

// Pixels of `a` and `b` (two renders of the mirror scene) that differ by more than 1e-3, and the
// largest difference.
struct Difference {
    uint64_t pixels = 0;
    double most = 0;
};
Difference difference(const ImageData& a, const ImageData& b) {
    Difference d;
    for (uint32_t y = 0; y < kH; ++y)
        for (uint32_t x = 0; x < kW; ++x) {
            const double e = glm::length(glm::dvec3(hdrTexel(a, x, y) - hdrTexel(b, x, y)));
            d.most = std::max(d.most, e);
            d.pixels += e > 1e-3;
        }
    return d;
}

// A bent mesh as the mirror floor is refused with one line naming the mesh entry and its file,
// and how far its vertices stray from their plane.
void expectRefused(Context& ctx, Allocator& allocator, const Scene& scene,
                   const std::string& file) {
    try {
        FrameRenderer renderer(ctx, allocator, scene, VK_FORMAT_R8G8B8A8_SRGB);
        ADD_FAILURE() << "a bent mesh was accepted as a mirror";
    } catch (const InputError& e) {
        const std::string message = e.what();
        std::printf("[ message  ] %s\n", message.c_str());
        EXPECT_NE(message.find("'mesh.0' (" + file + ")"), std::string::npos) << message;
        EXPECT_NE(message.find("needs a planar mesh"), std::string::npos) << message;
        EXPECT_NE(message.find("up to 0.0"), std::string::npos) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

// A few outline pixels may differ between a loaded floor's mirror and the built-in plane's (the
// plane's grid and the quad's two triangles cover the same rectangle, but their edges are
// rasterized from different vertices); measured: none.
constexpr uint64_t kOutlinePixels = 16;

// A mesh file as the mirror floor (`kind` its format in messages): `planar`, written to the
// test's folder as `planarName` and placed by the [[mesh]] keys `placement`, gives the built-in
// plane's picture; `bent` (as `bentName`, placed alike) is refused, naming the file.
void expectMirrorsAsThePlane(Context& ctx, Allocator& allocator, const std::string& kind,
                             const std::string& planarName, const std::string& planar,
                             const std::string& bentName, const std::string& bent,
                             const std::string& placement) {
    const SyntheticEnvironment sky = writeSyntheticEnvironment("mirror_" + kind);
    const std::filesystem::path& dir = sky.dir;
    const std::filesystem::path& env = sky.file;
    auto floor = [&](const std::string& name, const std::string& text) {
        return "file = \"" + writeFile(dir / name, text).string() + "\"\n" + placement;
    };
    const ImageData plane =
        renderHdr(ctx, allocator, loadSceneText(sceneText(env, true), "mirror", dir));
    const ImageData loaded = renderHdr(
        ctx, allocator,
        loadSceneText(sceneText(env, true, floor(planarName, planar)), "mirror", dir));
    const Difference d = difference(loaded, plane);
    std::printf("[ measured ] %s quad mirror against the built-in plane's: %llu of %u pixels "
                "differ by more than 1e-3, largest difference %.2g\n",
                kind.c_str(), (unsigned long long)d.pixels, kW * kH, d.most);
    EXPECT_LE(d.pixels, kOutlinePixels) << "the " << kind << " mirror's picture is not the plane's";
    if (d.pixels > kOutlinePixels) saveImage(dir / (kind + "_mirror.exr"), loaded);
    expectRefused(ctx, allocator,
                  loadSceneText(sceneText(env, false, floor(bentName, bent)), "mirror", dir),
                  bentName);
}

// Any planar mesh is a mirror about the plane its vertices lie in: an OBJ quad in its own
// z = 0 plane, turned and scaled onto the floor (rotate -90 about x: z = 0 becomes y = 0), gives
// the built-in plane's picture; a quad with one corner lifted by 0.1 (the scale leaves z alone:
// the fitted plane is 0.025 from every corner, against a tolerance of 1e-3 of the mirror's 8.5
// diagonal) is refused, naming the mesh and how far it strays from its plane.
TEST_F(Mirror, APlanarObjMirrorsAsThePlaneDoesAndABentOneIsRefused) {
    expectMirrorsAsThePlane(ctx(), allocator(), "OBJ", "quad.obj", quadObj(0), "bent.obj",
                            quadObj(0.1f), "scale = [3, 3, 1]\nrotate = [-90, 0, 0]\n");
}

// The quad [0, 1]^2 in its z = 0 plane (normal +z), corner (1, 1) lifted by `lift` along z, as
// a glTF primitive under a node that places it as [-1, 1]^2 in y = 0 facing +y: scale 2 (x, y),
// rotation -90 degrees about x (z becomes y), translation (-1, 0, 1) (glTF's T * R * S).
std::string quadGltf(float lift) {
    const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {1, 1, lift}, {0, 1, 0}};
    const std::vector<glm::vec3> normals(4, glm::vec3(0, 0, 1));
    return trianglesGltf(positions, normals, {0, 1, 2, 0, 2, 3},
                         R"(,"scale":[2,2,1],"rotation":[-0.70710678,0,0,0.70710678],)"
                         R"("translation":[-1,0,1])");
}

// The same on a glTF primitive: the mirror's plane is found in the primitive's own vertices and
// carried to the world by the node's transform composed with the entry's (here the entry only
// scales it onto the floor), so a planar primitive gives the built-in plane's picture and a bent
// one (the corner's lift along the primitive's z, which the node turns into the world's y: 0.025
// from the fitted plane, as the OBJ's) is refused.
TEST_F(Mirror, APlanarGltfPrimitiveMirrorsAsThePlaneDoesAndABentOneIsRefused) {
    expectMirrorsAsThePlane(ctx(), allocator(), "glTF", "quad.gltf", quadGltf(0), "bent.gltf",
                            quadGltf(0.1f), "scale = [3, 1, 3]\n");
}

} // namespace
} // namespace texel::test
