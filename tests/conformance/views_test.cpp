// Views (passes/frame/view.h): the scene recorded for another camera into another target inside
// the frame's graph.
//  - A second view equals a separate render of that camera, byte for byte (forward, bump,
//    relief and displacement meshes, a shadowed light), and the main view is unchanged by it.
//  - A mirrored view (the view matrix composed with a reflection, det < 0) equals the
//    horizontally flipped render of the reflected camera: the same world points along the same
//    rays, lit the same, so pixel-exact up to the flip; front faces must follow the mirroring.
//  - An oblique near plane removes exactly the geometry behind the plane: coverage against a CPU
//    ray cast of the cube (camera_rays.h, no projection matrix).
//  - A view's hidden draws are absent: it equals a separate render of the scene without them.
//  - An image a view made during the frame reaches a later draw: a stage renders a view into
//    an image and hands it to a quad's texture; the quad shows it texel for texel.
//  - Cube views: six 90-degree views into the faces of a cube image equal six separate renders
//    (flipped: a cube face is seen from inside), and markers placed in known directions land in
//    the face and texel that the specification's face-selection table gives (cubeFaceOf).
#include "engine/io/color.h"
#include "engine/render/upload.h"
#include "engine/render/view_camera.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/frame_readback.h"
#include "tests/conformance/mirror_reference.h"
#include "tests/harness/gpu_test.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace texel::test {
namespace {

class Views : public GpuTest {};

// Four techniques and a shadowed light: every kind of draw a view records.
const char* kTechniquesScene = R"(
[camera]
position = [0.5, 3.0, 6.0]
target = [0.0, 0.5, 0.0]
fov = 45
[[light]]
type = "directional"
direction = [-0.4, -1.0, -0.3]
shadow = true
shadow_map_size = 512
[[light]]
type = "point"
position = [2.0, 3.0, 2.0]
intensity = 0.6
[[mesh]]
shape = "plane"
scale = [4.0, 1.0, 4.0]
[mesh.material]
texture = "checker"
uv_scale = [4.0, 4.0]
[[mesh]]
shape = "sphere"
translate = [-1.6, 1.0, 0.0]
[mesh.material]
technique = "bump"
texture = "uv-grid"
[[mesh]]
shape = "cube"
translate = [1.6, 0.6, 0.0]
scale = [0.6, 0.6, 0.6]
rotate = [0.0, 30.0, 0.0]
[mesh.material]
technique = "relief"
texture = "checker"
[[mesh]]
shape = "torus"
translate = [0.0, 0.8, -1.6]
rotate = [60.0, 0.0, 0.0]
[mesh.material]
technique = "displacement"
texture = "uv-grid"
[output]
width = 128
height = 96
background = [0.1, 0.2, 0.3]
)";

double maxOf(glm::dvec4 v) {
    return std::max(std::max(v.x, v.y), std::max(v.z, v.w));
}
double maxOf3(glm::dvec4 v) {
    return std::max(std::max(v.x, v.y), v.z);
}

Camera secondCamera() {
    Camera c;
    c.position = {-4.0f, 2.0f, 2.5f};
    c.target = {0.0f, 0.7f, 0.0f};
    c.fov = 55.0f;
    return c;
}

float aspectOf(const Scene& s) {
    return float(s.output.width) / float(s.output.height);
}

struct Difference {
    uint32_t pixels = 0; // pixels with any channel different
    double max = 0.0;    // largest channel difference (linear radiance)
};

Difference compareHdr(const ImageData& a, const ImageData& b) {
    Difference d;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x) {
            const glm::dvec4 pa = hdrTexel(a, x, y), pb = hdrTexel(b, x, y);
            const double m = maxOf(glm::abs(pa - pb));
            if (m > 0.0) ++d.pixels;
            d.max = std::max(d.max, m);
        }
    return d;
}

uint32_t countAbove(const ImageData& a, const ImageData& b, double threshold) {
    uint32_t n = 0;
    for (uint32_t y = 0; y < a.height; ++y)
        for (uint32_t x = 0; x < a.width; ++x)
            n += maxOf(glm::abs(hdrTexel(a, x, y) - hdrTexel(b, x, y))) > threshold;
    return n;
}

// Records the main view and then `extra` views (each read back) in one graph; returns the main
// view's HDR image and the extra views' images.
struct ViewRenders {
    ImageData main;
    std::vector<ImageData> extra;
};
ViewRenders renderViews(FrameRenderer& r, Allocator& allocator, Context& ctx,
                        const Scene& scene, const std::vector<ViewDesc>& extra) {
    RenderGraph graph;
    const VkExtent2D extent{scene.output.width, scene.output.height};
    const FrameRenderer::FrameShared shared = r.beginFrame(graph, extent);
    const ViewOutput main = r.recordView(graph, shared, r.mainView(extent));
    std::vector<std::unique_ptr<Readback>> readbacks;
    readbacks.push_back(std::make_unique<Readback>(allocator, graph, main.color,
                                                   graph.imageDesc(main.color), "main"));
    for (const ViewDesc& v : extra) {
        const ViewOutput out = r.recordView(graph, shared, v);
        readbacks.push_back(std::make_unique<Readback>(allocator, graph, out.color,
                                                       graph.imageDesc(out.color), v.name));
    }
    graph.run(ctx, allocator);
    ViewRenders result{readbacks[0]->result(), {}};
    for (size_t i = 1; i < readbacks.size(); ++i)
        result.extra.push_back(readbacks[i]->result());
    return result;
}

ImageData renderAlone(FrameRenderer& r, const Camera& camera) {
    r.setCamera(camera);
    RenderRequest request;
    request.readHdr = true;
    return r.render(request).hdr;
}

TEST_F(Views, SecondViewEqualsASeparateRenderForEveryTechnique) {
    const Scene scene = loadSceneText(kTechniquesScene, "views_techniques", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    ViewDesc second;
    second.name = "second";
    second.camera = ViewCamera::of(secondCamera(), aspectOf(scene));
    second.extent = {scene.output.width, scene.output.height};
    const ViewRenders views = renderViews(renderer, allocator(), ctx(), scene, {second});

    const ImageData mainAlone = renderAlone(renderer, scene.camera);
    const ImageData secondAlone = renderAlone(renderer, secondCamera());
    const Difference dMain = compareHdr(views.main, mainAlone);
    const Difference dSecond = compareHdr(views.extra[0], secondAlone);
    std::printf("  main view vs alone: %u pixels differ (max %.3g); second view vs a separate "
                "render: %u pixels differ (max %.3g) of %u\n",
                dMain.pixels, dMain.max, dSecond.pixels, dSecond.max,
                scene.output.width * scene.output.height);
    EXPECT_EQ(views.main.bytes, mainAlone.bytes);
    EXPECT_EQ(views.extra[0].bytes, secondAlone.bytes);
    // The two cameras see different pictures (the comparison is not vacuous).
    EXPECT_GT(compareHdr(views.extra[0], views.main).pixels, 1000u);
}

TEST_F(Views, MirroredViewIsTheFlippedRenderOfTheReflectedCamera) {
    const Scene scene = loadSceneText(kTechniquesScene, "views_mirror", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    // A tilted plane away from the origin: the reflection has a rotation and a translation.
    const glm::vec3 n = glm::normalize(glm::vec3(0.35f, 1.0f, -0.2f));
    const glm::vec4 plane(n, -0.4f);
    ViewDesc mirror;
    mirror.name = "mirror";
    mirror.camera = reflectedView(ViewCamera::of(scene.camera, aspectOf(scene)), plane);
    mirror.extent = {scene.output.width, scene.output.height};
    ASSERT_TRUE(mirror.camera.mirrored());
    const ViewRenders views = renderViews(renderer, allocator(), ctx(), scene, {mirror});

    // The reflected camera, as a Camera: eye, target and up reflected (a proper rotation: the
    // reflection's handedness becomes the image's flip).
    const glm::mat4 r = reflectionAbout(plane);
    Camera reflected = scene.camera;
    reflected.position = glm::vec3(r * glm::vec4(scene.camera.position, 1.0f));
    reflected.target = glm::vec3(r * glm::vec4(scene.camera.target, 1.0f));
    reflected.up = glm::vec3(r * glm::vec4(scene.camera.up, 0.0f));
    const ImageData reference = flippedX(renderAlone(renderer, reflected));
    const Difference d = compareHdr(views.extra[0], reference);
    const uint32_t large = countAbove(views.extra[0], reference, 1e-2);
    std::printf("  mirrored view vs flipped render of the reflected camera: %u of %u pixels "
                "differ, max %.3g; %u by more than 0.01\n",
                d.pixels, scene.output.width * scene.output.height, d.max, large);
    // The two cameras' matrices are the same up to float rounding (V R against lookAt of the
    // reflected eye), so values may differ by a unit of RGBA16F's last place; rasterization's
    // tie rule is not symmetric under a flip, so an edge pixel may change owner.
    EXPECT_LE(large, scene.output.width * scene.output.height / 1000);
    if (large == 0) EXPECT_LE(d.max, 2e-3);
    EXPECT_GT(compareHdr(views.extra[0], views.main).pixels, 1000u);
}

// The cube's first hit and exit along a ray (slab test), if it meets the box [-1, 1]^3 ahead.
std::optional<std::pair<float, float>> boxSpan(const Ray& r) {
    float t0 = 0.0f, t1 = 1e30f;
    for (int a = 0; a < 3; ++a) {
        const float inv = 1.0f / r.direction[a];
        float tn = (-1.0f - r.origin[a]) * inv, tf = (1.0f - r.origin[a]) * inv;
        if (tn > tf) std::swap(tn, tf);
        t0 = std::max(t0, tn);
        t1 = std::min(t1, tf);
        if (t0 > t1) return std::nullopt;
    }
    return std::pair{t0, t1};
}

// Where a ray meets a parallelogram o + s e1 + t e2 (s, t in [0, 1]), if ahead.
std::optional<float> hitQuad(const Ray& r, glm::vec3 o, glm::vec3 e1, glm::vec3 e2) {
    const glm::vec3 n = glm::cross(e1, e2);
    const float denom = glm::dot(n, r.direction);
    if (std::abs(denom) < 1e-12f) return std::nullopt;
    const float t = glm::dot(n, o - r.origin) / denom;
    if (t <= 0.0f) return std::nullopt;
    const glm::vec3 p = r.origin + t * r.direction - o;
    // Coordinates in the (e1, e2) basis by the dual vectors.
    const float a = glm::dot(glm::cross(p, e2), n) / glm::dot(n, n);
    const float b = glm::dot(glm::cross(e1, p), n) / glm::dot(n, n);
    if (a < 0.0f || a > 1.0f || b < 0.0f || b > 1.0f) return std::nullopt;
    return t;
}

TEST_F(Views, ObliqueNearPlaneRemovesExactlyWhatIsBehindThePlane) {
    const Scene scene = loadSceneText(R"(
[camera]
position = [2.5, 2.0, 4.0]
target = [0.3, 0.0, 0.0]
fov = 50
[[mesh]]
shape = "cube"
[mesh.material]
texture = "white"
ambient = 1.0
specular = 0.0
[[mesh]]
shape = "plane"
translate = [2.0, 0.2, 0.6]
rotate = [90.0, 50.0, 0.0]
scale = [0.9, 1.0, 0.9]
[mesh.material]
texture = "white"
ambient = 1.0
specular = 0.0
[output]
width = 160
height = 120
background = [0.0, 0.0, 0.0]
)",
                                      "views_oblique", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    // Kept: dot(n, x) + d >= 0, i.e. x + y + z <= 2.2: the plane cuts the cube's corner nearest
    // the camera and crosses the quad. The camera is on the removed side (as a mirror's
    // reflected eye is behind its mirror): the plane is a near plane.
    const glm::vec3 n = -glm::normalize(glm::vec3(1.0f));
    const glm::vec4 plane(n, 2.2f / std::sqrt(3.0f));
    ASSERT_LT(glm::dot(n, scene.camera.position) + plane.w, 0.0f);
    ViewDesc clipped;
    clipped.name = "clipped";
    clipped.camera = withObliqueNearPlane(ViewCamera::of(scene.camera, aspectOf(scene)), plane);
    clipped.extent = {scene.output.width, scene.output.height};
    const ViewRenders views = renderViews(renderer, allocator(), ctx(), scene, {clipped});

    // The quad's corners: the plane mesh's (-1, 0, -1), (1, 0, -1), (-1, 0, 1) placed by the
    // scene's transform.
    const glm::mat4 m = scene.meshes[1].transform();
    const glm::vec3 q0(m * glm::vec4(-1, 0, -1, 1)), q1(m * glm::vec4(1, 0, -1, 1)),
        q2(m * glm::vec4(-1, 0, 1, 1));
    const uint32_t w = scene.output.width, h = scene.output.height;
    // Reference coverage: a surface point on the ray (the box's entry or exit, both faces are
    // drawn; the quad's hit) on the kept side of the plane.
    std::vector<uint8_t> covered(size_t(w) * h), unclipped(size_t(w) * h);
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const Ray ray = pixelRay(scene.camera, w, h, x, y);
            std::vector<float> hits;
            if (const auto span = boxSpan(ray)) hits = {span->first, span->second};
            if (const auto t = hitQuad(ray, q0, q1 - q0, q2 - q0)) hits.push_back(*t);
            bool c = false;
            for (float t : hits)
                c = c || glm::dot(n, ray.origin + t * ray.direction) + plane.w >= 0.0f;
            covered[size_t(y) * w + x] = c;
            unclipped[size_t(y) * w + x] = !hits.empty();
        }
    // Mismatches away from the reference's edges (a pixel whose 3x3 neighbourhood is all one
    // value) are errors; on edges, rasterization against a pixel-centre test may differ.
    uint32_t interior = 0, edge = 0, removed = 0, removedRef = 0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const bool gpu = maxOf3(hdrTexel(views.extra[0], x, y)) > 0.5;
            const bool gpuFull = maxOf3(hdrTexel(views.main, x, y)) > 0.5;
            const bool ref = covered[size_t(y) * w + x];
            removed += gpuFull && !gpu;
            removedRef += unclipped[size_t(y) * w + x] && !ref;
            if (gpu == ref) continue;
            bool uniform = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int xx = std::clamp(int(x) + dx, 0, int(w) - 1);
                    const int yy = std::clamp(int(y) + dy, 0, int(h) - 1);
                    uniform = uniform && covered[size_t(yy) * w + xx] == ref;
                }
            (uniform ? interior : edge) += 1;
        }
    std::printf("  oblique near plane: %u pixels removed (reference %u); coverage mismatches: "
                "%u interior, %u on edges\n",
                removed, removedRef, interior, edge);
    EXPECT_GT(removedRef, 300u); // the plane removes a real part of the picture
    EXPECT_EQ(interior, 0u);
    EXPECT_LE(edge, removedRef / 20);
}

TEST_F(Views, CubeFacesEqualSeparateRendersInTheSpecsOrientation) {
    constexpr uint32_t kFace = 64;
    // Markers in known directions from the cube views' centre, lit by a light at the centre
    // (so front faces matter) over an ambient of 1: each marker has its colour's hue wherever
    // it lands.
    const glm::vec3 centre(0.0f, 1.0f, 0.0f);
    struct Marker {
        glm::vec3 direction, color;
    };
    const std::vector<Marker> markers = {
        {{1.0f, 0.35f, -0.25f}, {1, 0, 0}}, {{-1.0f, -0.2f, 0.45f}, {0, 1, 0}},
        {{0.3f, 1.0f, 0.5f}, {0, 0, 1}},    {{-0.4f, -1.0f, 0.2f}, {1, 1, 0}},
        {{0.45f, 0.3f, 1.0f}, {0, 1, 1}},   {{-0.2f, -0.4f, -1.0f}, {1, 0, 1}},
    };
    std::string text = R"(
[camera]
position = [0.0, 1.0, 0.0]
target = [0.0, 1.0, -1.0]
[[light]]
type = "point"
position = [0.0, 1.0, 0.0]
intensity = 0.5
[output]
width = 64
height = 64
background = [0.0, 0.0, 0.0]
)";
    for (const Marker& m : markers) {
        const glm::vec3 p = centre + 3.0f * glm::normalize(m.direction);
        char buf[512];
        std::snprintf(buf, sizeof buf,
                      "[[mesh]]\nshape = \"sphere\"\ntranslate = [%g, %g, %g]\nscale = [0.4, "
                      "0.4, 0.4]\n[mesh.material]\ntexture = \"white\"\ncolor = [%g, %g, %g]\n"
                      "ambient = 1.0\nspecular = 0.0\n",
                      p.x, p.y, p.z, m.color.r, m.color.g, m.color.b);
        text += buf;
    }
    const Scene scene = loadSceneText(text, "views_cube", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);

    RenderGraph graph;
    const VkExtent2D extent{kFace, kFace};
    const FrameRenderer::FrameShared shared = renderer.beginFrame(graph, extent);
    ImageDesc cubeDesc{ImageKind::Cube, kHdrFormat, kFace, kFace};
    ImageHandle cube = graph.createImage("cube", cubeDesc);
    for (int f = 0; f < 6; ++f) {
        ViewDesc face;
        face.name = "cube face " + std::to_string(f);
        face.camera = cubeFaceView(centre, f, 0.1f, 100.0f);
        face.extent = extent;
        face.color = cube;
        face.layer = uint32_t(f);
        ASSERT_TRUE(face.camera.mirrored());
        cube = renderer.recordView(graph, shared, face).color;
    }
    std::vector<std::unique_ptr<Readback>> faces;
    for (uint32_t f = 0; f < 6; ++f)
        faces.push_back(std::make_unique<Readback>(allocator(), graph, cube, graph.imageDesc(cube),
                                                   "face", 0, f));
    graph.run(ctx(), allocator());

    // The spec's table, as the separate camera of each face: looking along the major axis,
    // up = -tc's axis; its render's right is -sc's axis, hence the flip.
    const glm::vec3 axis[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    const glm::vec3 up[6] = {{0, 1, 0}, {0, 1, 0}, {0, 0, -1}, {0, 0, 1}, {0, 1, 0}, {0, 1, 0}};
    std::vector<ImageData> images;
    for (int f = 0; f < 6; ++f) {
        images.push_back(faces[f]->result());
        Camera c;
        c.position = centre;
        c.target = centre + axis[f];
        c.up = up[f];
        c.fov = 90.0f;
        const Difference d = compareHdr(images[f], flippedX(renderAlone(renderer, c)));
        std::printf("  cube face %d vs flipped separate render: %u pixels differ (max %.3g)\n", f,
                    d.pixels, d.max);
        EXPECT_LE(d.pixels, kFace * kFace / 500) << "face " << f;
    }
    for (const Marker& m : markers) {
        const CubeTexel t = cubeFaceOf(m.direction);
        const uint32_t x = std::min(uint32_t(t.st.x * kFace), kFace - 1);
        const uint32_t y = std::min(uint32_t(t.st.y * kFace), kFace - 1);
        const glm::dvec3 got(hdrTexel(images[t.face], x, y));
        std::printf("  marker (%g, %g, %g): face %d texel (%u, %u) = (%.2f, %.2f, %.2f)\n",
                    m.direction.x, m.direction.y, m.direction.z, t.face, x, y, got.r, got.g,
                    got.b);
        const double brightest = std::max(std::max(got.r, got.g), got.b);
        EXPECT_GT(brightest, 0.9) << "face " << t.face;
        EXPECT_LT(glm::length(got / brightest - glm::dvec3(m.color)), 0.02) << "face " << t.face;
    }
}

TEST_F(Views, HiddenDrawsAreLeftOut) {
    // No shadows: a hidden mesh still casts into the frame's shared shadow maps (a mirror's
    // shadow stays), which a scene without it would not have.
    std::string text = kTechniquesScene;
    const std::string shadowed = "shadow = true\nshadow_map_size = 512";
    text.replace(text.find(shadowed), shadowed.size(), "shadow = false");
    const Scene scene = loadSceneText(text, "views_hidden", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    ViewDesc view;
    view.name = "without the sphere and the torus";
    view.camera = ViewCamera::of(secondCamera(), aspectOf(scene));
    view.extent = {scene.output.width, scene.output.height};
    view.hidden = {1, 3};
    const ViewRenders views = renderViews(renderer, allocator(), ctx(), scene, {view});

    Scene without = scene;
    without.meshes.erase(without.meshes.begin() + 3);
    without.meshes.erase(without.meshes.begin() + 1);
    without.camera = secondCamera();
    const ImageData reference = renderHdr(ctx(), allocator(), without);
    const Difference d = compareHdr(views.extra[0], reference);
    std::printf("  view hiding meshes 1 and 3 vs the scene without them: %u pixels differ (max "
                "%.3g)\n",
                d.pixels, d.max);
    EXPECT_EQ(views.extra[0].bytes, reference.bytes);
}

TEST_F(Views, AnImageMadeDuringTheFrameReachesADraw) {
    // A 64x64 frame looking straight down at the plane [-1, 1]^2 that fills it exactly
    // (tan(fov / 2) = 1 / height): pixel (x, y) sees uv ((x + 0.5) / 64, (y + 0.5) / 64), a texel
    // centre of a 64x64 texture, so nearest sampling shows each texel once. Unlit (ambient 1),
    // the quad's pixels are its texture's. Its texture is an image (a function texture reads
    // none), which the stage replaces with the view's.
    const Scene scene = loadSceneText(R"(
[camera]
position = [0.0, 2.414213562, 0.0]
target = [0.0, 0.0, 0.0]
up = [0.0, 0.0, -1.0]
fov = 45
[[mesh]]
shape = "plane"
[mesh.material]
texture = "baked:checker"
filter = "nearest"
ambient = 1.0
specular = 0.0
[[mesh]]
shape = "sphere"
translate = [0.0, -3.0, 0.0]
[mesh.material]
texture = "uv-grid"
ambient = 1.0
[output]
width = 64
height = 64
background = [0.2, 0.1, 0.0]
)",
                                      "views_render_to_texture", testOutputDir());
    FrameRenderer renderer(ctx(), allocator(), scene);
    // The picture on the quad: the scene (its sphere; the quad hidden) from a side camera.
    Camera side;
    side.position = {3.0f, -2.0f, 2.0f};
    side.target = {0.0f, -3.0f, 0.0f};
    const VkExtent2D extent{64, 64};
    renderer.addStage(FrameStage::Background, "picture on the quad",
                      [&](RenderGraph& graph, FrameResources& view) {
                          if (!view.recordView) return; // not inside the picture itself
                          ViewDesc picture;
                          picture.name = "picture";
                          picture.camera = ViewCamera::of(side, 1.0f);
                          picture.extent = extent;
                          picture.hidden = {0};
                          view.scene.draws[0].texture = view.recordView(graph, picture).color;
                      });
    ViewDesc alone;
    alone.name = "picture alone";
    alone.camera = ViewCamera::of(side, 1.0f);
    alone.extent = extent;
    alone.hidden = {0};
    const ViewRenders views = renderViews(renderer, allocator(), ctx(), scene, {alone});
    const ImageData& onQuad = views.main;
    const ImageData& picture = views.extra[0];
    const Difference d = compareHdr(onQuad, picture);
    std::printf("  the quad's pixels vs the picture rendered alone: %u of 4096 differ (max %.3g)\n",
                d.pixels, d.max);
    EXPECT_EQ(d.pixels, 0u);
    EXPECT_GT(compareHdr(picture, flippedX(picture)).pixels, 500u); // not a symmetric picture
}

} // namespace
} // namespace texel::test
