// Depth correction (parallax_depth = true): the depth pom and relief write is the hit's, and a
// relief carved below its mesh meets another surface where the exact trace says it does.
//  - The depth buffer, turned back into view distance with the documented perspective (near,
//    far from the scene; depth = far (z - near) / (z (far - near))), against the distance of the
//    reference's hit along the camera's forward axis.
//  - A flat floor at half the relief's depth (y = -0.05, forward technique, white, ambient 1)
//    under the relief plane: the floor shows wherever the reference's ray meets it before the
//    relief (the box field's carved surroundings), the relief elsewhere; without depth
//    correction the mesh at y = 0 hides the floor everywhere.
#include "tests/conformance/parallax_reference.h"

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxDepth : public GpuTest {};


TEST_F(ParallaxDepth, HitDepthAndIntersectionWithFloorMatchTrace) {
    View view;
    view.degrees = 60.0;
    view.height = "box";
    view.heightScale = 0.1;
    view.heightBias = -1.0; // carved below the mesh: the boxes' tops are at y = 0
    const std::string floor = "\n[[mesh]]\nshape = \"plane\"\ntranslate = [0.0, -0.05, 0.0]\n"
                              "[mesh.material]\ntechnique = \"forward\"\ntexture = \"white\"\n"
                              "ambient = 1.0\nspecular = 0.0\n";
    const Scene refScene =
        loadSceneText(planeScene(view, "relief", ""), "parallax_depth_ref", testOutputDir());
    const ref::HeightSurface surface = surfaceOf(view, ref::builtinHeight("box"), 1.0 / 1024.0);
    const std::vector<PixelRef> pixels = referencePixels(refScene, surface, view.uvScale);
    ASSERT_GT(pixels.size(), 4000u);
    const Camera& cam = refScene.camera;
    const glm::dvec3 forward = glm::normalize(glm::dvec3(cam.target - cam.position));
    size_t floorWins = 0;
    std::vector<bool> wantFloor;
    for (const PixelRef& p : pixels) {
        const Ray r = pixelRay(cam, kSize, kSize, p.x, p.y);
        const double tFloor = (-0.05 - double(r.origin.y)) / double(r.direction.y);
        wantFloor.push_back(tFloor < p.hit.t);
        floorWins += wantFloor.back();
    }
    for (const char* m : {"pom", "relief"})
        for (bool correct : {false, true}) {
            // The scene text ends in [output]: the floor mesh goes before it.
            std::string text =
                planeScene(view, m,
                           std::string("parallax_view = \"hit\"\nparallax_depth = ") +
                               (correct ? "true" : "false"));
            const size_t at = text.find("\n[output]");
            const std::string withFloor = text.substr(0, at) + floor + text.substr(at);
            const RenderResult alone = renderWithDepth(
                ctx(), allocator(), loadSceneText(text, "parallax_depth_alone", testOutputDir()));
            const RenderResult both =
                renderWithDepth(ctx(), allocator(),
                                loadSceneText(withFloor, "parallax_depth_floor", testOutputDir()));
            double depthErr = 0, depthMax = 0;
            size_t wrong = 0;
            for (size_t i = 0; i < pixels.size(); ++i) {
                const PixelRef& p = pixels[i];
                const double z = viewDistance(cam, alone.depth.data<float>()[p.y * kSize + p.x]);
                const double want = glm::dot(p.hit.position - glm::dvec3(cam.position), forward);
                depthErr += std::abs(z - want);
                depthMax = std::max(depthMax, std::abs(z - want));
                const bool gpuFloor = texelOf(both.hdr, p.x, p.y).r > 0.5; // white floor
                wrong += gpuFloor != wantFloor[i];
            }
            const double mean = depthErr / double(pixels.size());
            const double rate = double(wrong) / double(pixels.size());
            std::printf("[ measured ] %-6s depth correction %-3s: view-distance error mean %.5f "
                        "max %.4f (relief 0.1 deep); floor shows in %zu of %zu px in the "
                        "reference, mismatch %.2f %%\n",
                        m, correct ? "on" : "off", mean, depthMax, floorWins, pixels.size(),
                        100.0 * rate);
            if (correct) {
                EXPECT_LT(mean, 0.001) << m;
                EXPECT_LT(rate, 0.02) << m;
            } else {
                // The mesh's depth: off by up to the relief's depth, and the floor never shows.
                EXPECT_GT(rate, 0.9 * double(floorWins) / double(pixels.size())) << m;
            }
        }
}

} // namespace
} // namespace texel::test

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxCaster : public GpuTest {};

// With depth correction the relief is drawn into the shadow maps (the SHADOW_CASTER variant)
// and lit at its hit, so the shadow map shadows the relief by itself: the lit image with the
// light's shadow map over the same image without it (white, no ambient or specular: the
// light's visibility) against the reference's occlusion test from its hit. Shadow maps blur and
// offset an edge by a few of their texels (PCF 3, slope-scaled bias), so boundary pixels differ.
// A directional light 20 degrees up, and a point light 20 degrees up over the middle (its six-face
// cube map, the caster's rays diverging from the light's position; intensity 20 against its
// 1 / d^2 falloff over the 4.3 units).
TEST_F(ParallaxCaster, ReliefShadowsItselfThroughTheShadowMap) {
    View view;
    view.degrees = 40.0;
    view.height = "box";
    view.heightScale = 0.1;
    view.heightBias = -1.0;
    view.lightDirection = glm::normalize(glm::dvec3(-0.94, -0.34, 0.0)); // 20 degrees up
    const glm::dvec3 pointLight(-4.0, 4.0 * std::tan(20.0 * 3.14159265358979 / 180.0), 0.0);
    const Scene refScene =
        loadSceneText(planeScene(view, "relief", ""), "parallax_caster_ref", testOutputDir());
    const ref::HeightSurface surface = surfaceOf(view, ref::builtinHeight("box"), 1.0 / 1024.0);
    const std::vector<PixelRef> pixels = referencePixels(refScene, surface, view.uvScale);
    ASSERT_GT(pixels.size(), 4000u);
    for (bool point : {false, true})
        for (const char* m : {"pom", "relief"})
            for (bool depth : {true, false}) {
                const std::string keys = std::string("texture = \"white\"\nparallax_depth = ") +
                                         (depth ? "true" : "false");
                std::string text = planeScene(view, m, keys);
                // The base text says texture = "checker": the later key would be a duplicate.
                text.replace(text.find("texture = \"checker\"\n"), 20, "");
                if (point) {
                    char light[96];
                    std::snprintf(
                        light, sizeof light,
                        "type = \"point\"\nposition = [%.9g, %.9g, 0.0]\nintensity = 20.0\n",
                        pointLight.x, pointLight.y);
                    // The type and direction lines (a point light reads no direction).
                    const size_t type = text.find("type = \"directional\"\n");
                    const size_t end = text.find('\n', text.find("direction = ", type)) + 1;
                    text.replace(type, end - type, light);
                }
                const std::string type = point ? "type = \"point\"\n" : "type = \"directional\"\n";
                std::string shadowed = text;
                shadowed.replace(shadowed.find(type), type.size(), type + "shadow = true\n");
                const ImageData lit =
                    renderHdr(ctx(), allocator(),
                              loadSceneText(shadowed, "parallax_caster", testOutputDir()));
                const ImageData open =
                    renderHdr(ctx(), allocator(),
                              loadSceneText(text, "parallax_caster_open", testOutputDir()));
                size_t wrong = 0, counted = 0, shadowedRef = 0;
                for (const PixelRef& p : pixels) {
                    const double unshadowed = texelOf(open, p.x, p.y).r;
                    if (unshadowed < 0.05) continue; // facing away from the light: no shadow to see
                    const bool gpu = texelOf(lit, p.x, p.y).r < 0.5 * unshadowed;
                    const glm::dvec3 toLight =
                        point ? glm::normalize(pointLight - p.hit.position) : -view.lightDirection;
                    const bool want = ref::heightOccluded(surface, p.hit.position, toLight);
                    ++counted;
                    shadowedRef += want;
                    wrong += gpu != want;
                }
                const double rate = double(wrong) / double(std::max<size_t>(counted, 1));
                std::printf("[ measured ] %-6s %-11s light, depth correction %-3s: shadow-map "
                            "shadow vs the reference's occlusion: %zu of %zu lit-facing px "
                            "shadowed in the reference, mismatch %.2f %%\n",
                            m, point ? "point" : "directional", depth ? "on" : "off", shadowedRef,
                            counted, 100.0 * rate);
                if (depth) {
                    EXPECT_LT(rate, 0.05) << m << (point ? " point" : " directional");
                }
            }
}

} // namespace
} // namespace texel::test
