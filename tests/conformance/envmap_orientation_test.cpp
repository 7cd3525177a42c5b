// Orientation of the environment, impossible to pass with a flipped or turned face: a synthetic
// environment whose six faces are distinct colours, each with a white L in its picture's
// top-left corner (no symmetry of the square maps the L onto itself), written as every source
// the scene accepts (six files in each naming, both crosses, a lat-long map). The background
// seen along each axis, and a mirror sphere by each lookup (cube; lat-long, which for face
// sources is the cube -> lat-long conversion; sphere map), must show at every pixel away from
// a colour edge the colour the CPU model of the documented convention (envmap_reference.h)
// gives for that pixel's ray.
#include "engine/io/save_image.h"
#include "engine/scene/scene_loader.h"
#include "passes/frame/frame_renderer.h"
#include "tests/conformance/camera_rays.h"
#include "tests/conformance/envmap_reference.h"
#include "tests/conformance/frame_readback.h"
#include "tests/harness/gpu_test.h"

#include <cstdio>
#include <cstring>
#include <functional>

namespace texel::test {
namespace {

constexpr uint32_t kFace = 64;

glm::vec3 faceColor(CubeFace f) {
    static const glm::vec3 colors[6] = {{1, 0, 0}, {0, 1, 1}, {0, 1, 0},
                                        {1, 0, 1}, {0, 0, 1}, {1, 1, 0}};
    return colors[size_t(f)];
}

// The L: a square in the picture's top-left corner and a bar below it.
bool inMark(float a, float b) {
    const bool square = a > -0.85f && a < -0.35f && b > -0.85f && b < -0.35f;
    const bool leg = a > -0.85f && a < -0.6f && b >= -0.35f && b < 0.2f;
    return square || leg;
}

glm::vec3 envColor(glm::vec3 d) {
    const FacePoint p = facePoint(d);
    return inMark(p.a, p.b) ? glm::vec3(1) : faceColor(p.face);
}

ImageData facePicture(CubeFace f) {
    ImageData img = ImageData::make(kFace, kFace, 4, PixelType::U8, ColorSpace::SRGB);
    for (uint32_t y = 0; y < kFace; ++y)
        for (uint32_t x = 0; x < kFace; ++x) {
            const float a = (float(x) + 0.5f) / kFace * 2 - 1,
                        b = (float(y) + 0.5f) / kFace * 2 - 1;
            const glm::vec3 c = inMark(a, b) ? glm::vec3(1) : faceColor(f);
            uint8_t* p = img.data<uint8_t>() + (size_t(y) * kFace + x) * 4;
            p[0] = uint8_t(c.r * 255), p[1] = uint8_t(c.g * 255), p[2] = uint8_t(c.b * 255);
            p[3] = 255;
        }
    return img;
}

// `img` (square, RGBA8) turned a quarter clockwise `quarters` times.
ImageData turnedClockwise(ImageData img, int quarters) {
    const uint32_t n = img.width;
    for (int q = 0; q < quarters; ++q) {
        ImageData out = img;
        for (uint32_t y = 0; y < n; ++y)
            for (uint32_t x = 0; x < n; ++x)
                for (int c = 0; c < 4; ++c) // the old top row becomes the right column
                    out.data<uint8_t>()[(size_t(x) * n + (n - 1 - y)) * 4 + c] =
                        img.data<uint8_t>()[(size_t(y) * n + x) * 4 + c];
        img = std::move(out);
    }
    return img;
}

void paste(ImageData& dst, const ImageData& src, uint32_t x0, uint32_t y0) {
    for (uint32_t y = 0; y < src.height; ++y)
        std::memcpy(dst.data<uint8_t>() + (size_t(y0 + y) * dst.width + x0) * 4,
                    src.data<uint8_t>() + size_t(y) * src.width * 4, size_t(src.width) * 4);
}

// Writes the source `kind` under `dir`; returns the [environment] table's source key.
std::string writeSource(const std::string& kind, const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    const CubeFace order[6] = {CubeFace::PosX, CubeFace::NegX, CubeFace::PosY,
                               CubeFace::NegY, CubeFace::PosZ, CubeFace::NegZ};
    auto facesIn = [&](const std::array<std::string, 6>& names, const std::array<int, 6>& turns) {
        for (size_t f = 0; f < 6; ++f)
            saveImage(dir / ("sky_" + names[f] + ".png"),
                      turnedClockwise(facePicture(order[f]), turns[f]));
        return "faces_from = \"" + (dir / "sky_").string() + "\"";
    };
    if (kind == "posx") return facesIn({"posx", "negx", "posy", "negy", "posz", "negz"}, {});
    // The rt..ft skyboxes hold up turned a quarter anticlockwise, down a quarter clockwise
    // (the loader turns them back; docs/environment.md).
    if (kind == "rt") return facesIn({"rt", "lf", "up", "dn", "bk", "ft"}, {0, 0, 3, 1, 0, 0});
    if (kind == "right") return facesIn({"right", "left", "top", "bottom", "back", "front"}, {});
    if (kind == "hcross" || kind == "vcross") {
        const bool h = kind == "hcross";
        ImageData cross = ImageData::make(h ? 4 * kFace : 3 * kFace, h ? 3 * kFace : 4 * kFace, 4,
                                          PixelType::U8, ColorSpace::SRGB);
        paste(cross, facePicture(CubeFace::PosY), kFace, 0);
        paste(cross, facePicture(CubeFace::NegX), 0, kFace);
        paste(cross, facePicture(CubeFace::NegZ), kFace, kFace);
        paste(cross, facePicture(CubeFace::PosX), 2 * kFace, kFace);
        paste(cross, facePicture(CubeFace::NegY), kFace, 2 * kFace);
        if (h)
            paste(cross, facePicture(CubeFace::PosZ), 3 * kFace, kFace);
        else
            paste(cross, turnedClockwise(facePicture(CubeFace::PosZ), 2), kFace, 3 * kFace);
        saveImage(dir / "cross.png", cross);
        return "file = \"" + (dir / "cross.png").string() + "\"";
    }
    // Lat-long, 4 x 2 faces' texels, as an EXR of the exact colours.
    ImageData ll = ImageData::make(4 * kFace, 2 * kFace, 4, PixelType::F32, ColorSpace::Linear);
    for (uint32_t y = 0; y < ll.height; ++y)
        for (uint32_t x = 0; x < ll.width; ++x) {
            const glm::vec3 c = envColor(latLongDirection((float(x) + 0.5f) / float(ll.width),
                                                          (float(y) + 0.5f) / float(ll.height)));
            float* p = ll.data<float>() + (size_t(y) * ll.width + x) * 4;
            p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = 1;
        }
    saveImage(dir / "latlong.exr", ll);
    return "file = \"" + (dir / "latlong.exr").string() + "\"";
}

// Pixels that show the colour the model gives, among those whose neighbourhood (the rays a
// pixel away, `edge` pixels away) has one colour; `ray` gives a pixel's direction into the
// environment, or nothing for pixels not to check.
struct Count {
    uint32_t checked = 0, wrong = 0;
    ImageData wrongPixels; // white where wrong, grey where checked (saved when a view fails)
};
Count compare(const ImageData& hdr,
              const std::function<std::optional<glm::vec3>(float, float)>& ray, float edge = 1.5f) {
    Count n;
    n.wrongPixels = ImageData::make(hdr.width, hdr.height, 4, PixelType::U8, ColorSpace::SRGB);
    for (uint32_t y = 1; y + 1 < hdr.height; ++y)
        for (uint32_t x = 1; x + 1 < hdr.width; ++x) {
            const std::optional<glm::vec3> d = ray(float(x) + 0.5f, float(y) + 0.5f);
            if (!d) continue;
            const glm::vec3 want = envColor(*d);
            bool nearEdge = false;
            for (float dy : {-edge, 0.0f, edge})
                for (float dx : {-edge, 0.0f, edge}) {
                    const auto e = ray(float(x) + 0.5f + dx, float(y) + 0.5f + dy);
                    nearEdge = nearEdge || !e || envColor(*e) != want;
                }
            if (nearEdge) continue;
            ++n.checked;
            const glm::dvec4 got = hdrTexel(hdr, x, y);
            const double diff = std::max(
                {std::abs(got.r - want.r), std::abs(got.g - want.g), std::abs(got.b - want.b)});
            if (diff > 0.1 && n.wrong < 3)
                std::printf("  wrong at (%u, %u): direction (%.3f, %.3f, %.3f) wants (%g, %g, %g), "
                            "got (%.3f, %.3f, %.3f)\n",
                            x, y, d->x, d->y, d->z, want.r, want.g, want.b, got.r, got.g, got.b);
            n.wrong += diff > 0.1;
            uint8_t* p = n.wrongPixels.data<uint8_t>() + (size_t(y) * hdr.width + x) * 4;
            p[0] = p[1] = p[2] = diff > 0.1 ? 255 : 96;
            p[3] = 255;
        }
    return n;
}

// The ray through a sub-pixel point (the camera_rays.h model, at any point of the pixel).
glm::vec3 rayAt(const Camera& c, uint32_t w, uint32_t h, float px, float py) {
    const glm::vec3 forward = glm::normalize(c.target - c.position);
    const glm::vec3 right = glm::normalize(glm::cross(forward, c.up));
    const glm::vec3 up = glm::cross(right, forward);
    const float halfH = std::tan(glm::radians(c.fov) * 0.5f), halfW = halfH * float(w) / float(h);
    return glm::normalize(forward + (2 * px / float(w) - 1) * halfW * right +
                          (1 - 2 * py / float(h)) * halfH * up);
}

class EnvmapOrientation : public GpuTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(EnvmapOrientation, BackgroundAndMirrorSphereShowEachFaceAndMark) {
    const std::string kind = GetParam();
    const std::filesystem::path dir = testOutputDir() / "envmap_orientation" / kind;
    const std::string source = writeSource(kind, dir);

    // The background along each axis (fov 90: one face fills the view) and one oblique view.
    {
        Scene scene =
            loadSceneText("[environment]\n" + source + "\n[output]\nwidth = 64\nheight = 64\n",
                          "envmap_orientation", dir);
        FrameRenderer renderer(ctx(), allocator(), scene);
        const glm::vec3 targets[7] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0},          {0, -1, 0},
                                      {0, 0, 1}, {0, 0, -1}, {0.7f, 0.6f, -0.4f}};
        for (const glm::vec3& t : targets) {
            Camera c;
            c.position = glm::vec3(0);
            c.target = t;
            c.up = std::abs(t.y) > 0.9f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
            c.fov = 90;
            renderer.setCamera(c);
            RenderRequest request;
            request.readHdr = true;
            const ImageData hdr = renderer.render(request).hdr;
            const Count n = compare(hdr, [&](float px, float py) -> std::optional<glm::vec3> {
                return rayAt(c, 64, 64, px, py);
            });
            std::printf("[ measured ] %s background towards (%g, %g, %g): %u of %u pixels wrong\n",
                        kind.c_str(), t.x, t.y, t.z, n.wrong, n.checked);
            EXPECT_GT(n.checked, 2500u);
            EXPECT_EQ(n.wrong, 0u)
                << kind << " background towards " << t.x << " " << t.y << " " << t.z;
        }
    }
    // A mirror sphere (radius 1 at the origin) by each lookup, seen from two sides.
    for (const char* lookup : {"cube", "latlong", "spheremap"}) {
        Scene scene = loadSceneText("[environment]\n" + source +
                                        "\nbackground = false\n[[mesh]]\nshape = \"sphere\"\n"
                                        "[mesh.material]\ntechnique = \"envmap\"\nenv_lookup = \"" +
                                        lookup +
                                        "\"\n[output]\nwidth = 96\nheight = 96\n"
                                        "background = [0, 0, 0]\n",
                                    "envmap_orientation", dir);
        FrameRenderer renderer(ctx(), allocator(), scene);
        const bool sphereMap = std::string(lookup) == "spheremap";
        // The 2D maps are resampled once more than the cube (the lat-long of a face source is
        // made from the cube) and filtered over a footprint stretched in u away from the
        // equator: their colour edges are a few pixels wide on the sphere.
        const float lookupEdge = std::string(lookup) == "cube" ? 1.5f : 3.0f;
        for (const glm::vec3& eye : {glm::vec3(0, 0.5f, 3.5f), glm::vec3(-2.5f, 1.5f, -2.0f)}) {
            Camera c;
            c.position = eye;
            c.target = glm::vec3(0);
            c.fov = 40;
            renderer.setCamera(c);
            RenderRequest request;
            request.readHdr = true;
            const ImageData hdr = renderer.render(request).hdr;
            const Count n = compare(
                hdr,
                [&](float px, float py) -> std::optional<glm::vec3> {
                    const auto hit = reflectOffUnitSphere(c.position, rayAt(c, 96, 96, px, py));
                    // Away from the silhouette (the mesh's normals are interpolated there); the
                    // sphere map's rim (-z) holds the whole neighbourhood of -z in a thin ring.
                    if (!hit || hit->cosView < 0.35f) return std::nullopt;
                    if (sphereMap && hit->reflected.z < -0.6f) return std::nullopt;
                    return hit->reflected;
                },
                lookupEdge);
            std::printf("[ measured ] %s mirror sphere, %s lookup, eye (%g, %g, %g): %u of %u "
                        "pixels wrong\n",
                        kind.c_str(), lookup, eye.x, eye.y, eye.z, n.wrong, n.checked);
            EXPECT_GT(n.checked, 600u);
            // The interpolated normals of the 64 x 32 mesh move a reflection by up to a pixel or
            // so near colour edges; a flipped or turned face is hundreds of pixels.
            EXPECT_LE(n.wrong, n.checked / 100) << kind << " " << lookup;
            if (n.wrong > n.checked / 100) {
                saveImage(dir / (std::string(lookup) + std::to_string(int(eye.x)) + "_wrong.png"),
                          n.wrongPixels);
                saveImage(dir / (std::string(lookup) + "_render.exr"), hdr);
            }
        }
    }
}

INSTANTIATE_TEST_SUITE_P(EverySource, EnvmapOrientation,
                         ::testing::Values("posx", "rt", "right", "hcross", "vcross", "latlong"));

} // namespace
} // namespace texel::test
