// The parallax family on a minified height field (issue 24's open comparison; label `assets`):
// far away, as on the peer's full-screen floor, the peer's POM reads level 0 of the field
// (textureLod 0) while texel reads the level its footprint gives (footprintLod). Which surface
// is right? The one a pixel can resolve: the field filtered to its footprint. So the reference
// here is the exact trace of that filtered field, per pixel: the box mip chain of the height
// image (engine/reference/mip_chain, Vulkan's size rule), trilinear at the pixel's level of
// detail — the level the GPU derives from s0's derivatives, which llvmpipe takes per 2x2 quad
// from its first pixel (rho = max(|ds/dx|, |ds/dy|) in texels) — traced exactly
// (engine/reference/height_trace). Beside it the trace of level 0 (the surface the peer marches).
// GPU: texel's pom at 48 layers, at 16 + 2 false-position steps, and relief. The peer's
// method (48 layers at level 0, one linear interpolation) is evaluated on the CPU from its
// published shader's steps, in doubles on the level-0 bilinear surface. A 16^2 crop of
// castell_wall's height map (level-0 texels unchanged) tiled 16 times over the plane: 256
// texels on about 110 pixels, levels 1-3.
#include "engine/io/load_image.h"
#include "engine/io/save_image.h"
#include "engine/reference/mip_chain.h"
#include "tests/conformance/parallax_reference.h"

#include <cmath>
#include <map>

namespace texel::test {
namespace {

using namespace parallax;

class ParallaxMinified : public GpuTest {};

constexpr int kCrop = 16;
constexpr double kTiles = 16.0;

// The crop's box chain as exact bilinear surfaces, one per level.
struct FilteredField {
    std::vector<ref::HeightFunction> levels;
    // h at s, trilinear at `lod` (clamped to the chain), as Vulkan's LINEAR/LINEAR filter.
    double at(glm::dvec2 s, double lod) const {
        const double l = std::clamp(lod, 0.0, double(levels.size() - 1));
        const size_t d = size_t(std::floor(l));
        const double f = l - double(d);
        const double lo = levels[d](s);
        return f == 0.0 || d + 1 >= levels.size() ? lo : (1.0 - f) * lo + f * levels[d + 1](s);
    }
};

FilteredField filteredField(const ImageData& crop) {
    const MipChain chain = buildMipChain(crop);
    FilteredField field;
    for (const ImageData& level : chain.levels) {
        std::vector<float> texels(level.data<float>(),
                                  level.data<float>() + size_t(level.width) * level.height);
        field.levels.push_back(ref::bilinearHeight(texels, int(level.width), int(level.height)));
    }
    return field;
}

// Where pixel (x, y)'s ray meets the mesh (y = 0), as s, or nullopt off the plane.
std::optional<glm::dvec2> s0Of(const Scene& scene, const View& view, uint32_t x, uint32_t y) {
    const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
    if (r.direction.y >= 0.0f) return std::nullopt;
    const double t = -double(r.origin.y) / double(r.direction.y);
    const glm::dvec3 p = glm::dvec3(r.origin) + t * glm::dvec3(r.direction);
    if (std::abs(p.x) > 0.95 || std::abs(p.z) > 0.95) return std::nullopt;
    return view.uvScale * (glm::dvec2(p.x, p.z) * 0.5 + 0.5);
}

// The peer's POM (its parallax.frag, parallaxOcclusionMapping) on the CPU: depth layers of
// 1/48 from the slab's top, the first layer whose depth passes the field's, then one linear
// interpolation with the layer before; in s per unit of height `k`, on the level-0 surface.
glm::dvec2 peerPom(const ref::HeightFunction& h0, glm::dvec2 sTop, glm::dvec2 ds, int layers) {
    // Its loop step by step: depth d = 1 - h marched down from 0; a step is always taken.
    const double layerDepth = 1.0 / layers;
    double depth = 0.0;
    glm::dvec2 s = sTop;
    double fieldDepth = 1.0 - h0(s);
    for (int i = 0; i < layers; ++i) {
        depth += layerDepth;
        s += ds;
        fieldDepth = 1.0 - h0(s);
        if (fieldDepth < depth) break;
    }
    const glm::dvec2 prev = s - ds;
    const double next = fieldDepth - depth;
    const double before = (1.0 - h0(prev)) - depth + layerDepth;
    return glm::mix(s, prev, next / (next - before));
}

struct Row {
    double mean = 0, p95 = 0;
};
Row stats(std::vector<double> v) {
    Row r;
    if (v.empty()) return r;
    for (double x : v)
        r.mean += x;
    r.mean /= double(v.size());
    r.p95 = percentile(std::move(v), 0.95);
    return r;
}

TEST_F(ParallaxMinified, CastellWallAgainstTheFilteredField) {
    TEXEL_REQUIRE_ASSETS();
    LoadOptions options;
    options.colorSpace = ColorSpace::Linear;
    options.fileIsSRGB = false;
    options.type = PixelType::F32;
    options.channels = 1;
    const ImageData image =
        loadImage(assetsDir() / "castell_wall" / "castell_wall_gk_v01_hm.jpg", options);
    {
        // How deep the whole map's rays go (texel-bench-peer's POM floor marches it): a
        // layered search from the top takes about (1 - h) layers at a hit of height h.
        double sum = 0;
        const size_t n = size_t(image.width) * image.height;
        for (size_t i = 0; i < n; ++i)
            sum += image.data<float>()[i];
        std::printf("[ measured ] castell_wall height map: mean height %.3f (the peer's "
                    "stand-in rocks: 0.58, ../shared/peer/README.md)\n",
                    sum / double(n));
    }
    ImageData crop = ImageData::make(kCrop, kCrop, 1, PixelType::F32, ColorSpace::Linear);
    const uint32_t x0 = image.width / 2 - kCrop / 2, y0 = image.height / 2 - kCrop / 2;
    for (uint32_t y = 0; y < uint32_t(kCrop); ++y)
        for (uint32_t x = 0; x < uint32_t(kCrop); ++x)
            crop.data<float>()[y * kCrop + x] =
                image.data<float>()[(y0 + y) * image.width + x0 + x];
    const std::filesystem::path cropFile = testOutputDir() / "parallax_minified_castell.exr";
    saveImage(cropFile, crop);
    const FilteredField field = filteredField(crop);
    const double texelsPerTile = kCrop;

    for (double degrees : {20.0, 70.0}) {
        View view;
        view.degrees = degrees;
        view.height = cropFile.string();
        view.uvScale = kTiles;
        view.heightScale = 0.02; // 2.56 texels of the crop deep (128 texels a unit)
        view.heightBias = -1.0;  // carved, as the peer's depth map
        const Scene scene =
            loadSceneText(planeScene(view, "pom", ""), "parallax_minified", testOutputDir());
        const ref::HeightSurface level0 = surfaceOf(view, field.levels[0], 0.25 / texelsPerTile);
        struct Pixel {
            uint32_t x, y;
            glm::dvec2 s0, filtered, level0, peer;
            double lod;
        };
        std::vector<Pixel> pixels;
        double lodSum = 0;
        for (uint32_t y = 0; y + 2 < kSize; ++y)
            for (uint32_t x = 0; x + 2 < kSize; ++x) {
                const uint32_t qx = x & ~1u, qy = y & ~1u; // the quad's first pixel
                const auto s0 = s0Of(scene, view, x, y), q = s0Of(scene, view, qx, qy),
                           qdx = s0Of(scene, view, qx + 1, qy), qdy = s0Of(scene, view, qx, qy + 1);
                if (!s0 || !q || !qdx || !qdy) continue;
                const double rho =
                    std::max(glm::length(*qdx - *q), glm::length(*qdy - *q)) * texelsPerTile;
                const double lod = std::log2(std::max(rho, 1e-8));
                ref::HeightSurface filtered = level0;
                filtered.h = [&field, lod](glm::dvec2 s) { return field.at(s, lod); };
                const Ray r = pixelRay(scene.camera, kSize, kSize, x, y);
                const auto hf =
                    ref::traceHeight(filtered, glm::dvec3(r.origin), glm::dvec3(r.direction));
                const auto h0 =
                    ref::traceHeight(level0, glm::dvec3(r.origin), glm::dvec3(r.direction));
                if (!hf || !h0) continue;
                // The peer's march: the ray's s at the slab's top and per layer (the slab is
                // height_scale deep, from F = 0 at the top down to -height_scale).
                const glm::dvec3 d = glm::dvec3(r.direction);
                const glm::dvec3 o = glm::dvec3(r.origin);
                const double tTop = -o.y / d.y; // F = scale (1 + bias) = 0: the plane
                const glm::dvec3 top = o + tTop * d;
                const glm::dvec3 bottom = o + (-view.heightScale - o.y) / d.y * d;
                const glm::dvec2 sTop = level0.sFromXZ({top.x, top.z});
                const glm::dvec2 sBottom = level0.sFromXZ({bottom.x, bottom.z});
                pixels.push_back({x, y, *s0, hf->s, h0->s,
                                  peerPom(field.levels[0], sTop, (sBottom - sTop) / 48.0, 48),
                                  lod});
                lodSum += lod;
            }
        ASSERT_GT(pixels.size(), 4000u);
        std::printf("[ measured ] minified castell %2.0f deg: %zu px, mean footprint lod %.2f\n",
                    degrees, pixels.size(), lodSum / double(pixels.size()));
        // The peer's method (CPU) against both references.
        std::vector<double> peerF, peer0;
        for (const Pixel& p : pixels) {
            peerF.push_back(glm::length(p.peer - p.filtered) * texelsPerTile);
            peer0.push_back(glm::length(p.peer - p.level0) * texelsPerTile);
        }
        const Row pf = stats(peerF), p0 = stats(peer0);
        std::printf("[ measured ] minified %2.0f deg %-22s vs filtered: mean %6.3f p95 %6.3f   "
                    "vs level 0: mean %6.3f p95 %6.3f texels\n",
                    degrees, "pom 48 (peer, level 0)", pf.mean, pf.p95, p0.mean, p0.p95);
        struct Gpu {
            const char* label;
            const char* technique;
            const char* keys;
        };
        const Gpu methods[] = {
            {"pom 48 (texel)", "pom", "parallax_steps = 48\nparallax_min_steps = 48\n"},
            {"pom 16+2 (texel)", "pom",
             "parallax_steps = 16\nparallax_min_steps = 16\npom_refine = 2\n"},
            {"relief", "relief", ""},
            // Fewer layers where the view is steep (texel-bench-peer's answer to the 48).
            {"pom 16..8+2 (texel)", "pom",
             "parallax_steps = 16\nparallax_min_steps = 8\npom_refine = 2\n"},
            // pom_accel = "max": the same searches from the last layer above the max-mip bound
            // (the bound must hold for the trilinear reads of a minified field).
            {"pom 48 max (texel)", "pom",
             "parallax_steps = 48\nparallax_min_steps = 48\npom_accel = \"max\"\n"},
            {"pom 16+2 max (texel)", "pom",
             "parallax_steps = 16\nparallax_min_steps = 16\npom_refine = 2\n"
             "pom_accel = \"max\"\n"},
        };
        Row texelF;
        std::map<std::string, std::vector<glm::dvec2>> hits; // per method, per pixel (or NaN)
        for (const Gpu& m : methods) {
            const Scene hit = loadSceneText(
                planeScene(view, m.technique, std::string(m.keys) + "parallax_view = \"hit\""),
                "parallax_minified_hit", testOutputDir());
            const ImageData hdr = renderHdr(ctx(), allocator(), hit);
            std::vector<double> vsF, vs0;
            std::vector<glm::dvec2>& mine = hits[m.label];
            for (const Pixel& p : pixels) {
                const glm::dvec4 h = texelOf(hdr, p.x, p.y);
                mine.push_back(glm::dvec2(std::nan("")));
                if (h.a != 1.0) continue;
                const glm::dvec2 s = p.s0 + glm::dvec2(h.x, h.y);
                mine.back() = s;
                vsF.push_back(glm::length(s - p.filtered) * texelsPerTile);
                vs0.push_back(glm::length(s - p.level0) * texelsPerTile);
            }
            EXPECT_GT(vsF.size(), pixels.size() * 99 / 100) << m.label;
            const Row f = stats(vsF), z = stats(vs0);
            std::printf("[ measured ] minified %2.0f deg %-22s vs filtered: mean %6.3f p95 %6.3f   "
                        "vs level 0: mean %6.3f p95 %6.3f texels\n",
                        degrees, m.label, f.mean, f.p95, z.mean, z.p95);
            if (std::string(m.label) == "pom 48 (texel)") texelF = f;
        }
        // Against the surface a pixel can resolve, texel's pom is at least as close as the
        // peer's level-0 march.
        EXPECT_LE(texelF.mean, pf.mean) << degrees << " deg";
        // The max-mip start skips only layers above the field: every pixel's hit is the full
        // search's, up to float rounding of the layers' positions and the read-back's half
        // floats (an offset of ~0.5 tile has a step of 2^-12 tile, 0.004 texel here).
        for (const auto& [full, skipped] :
             {std::pair{"pom 48 (texel)", "pom 48 max (texel)"},
              std::pair{"pom 16+2 (texel)", "pom 16+2 max (texel)"}}) {
            const std::vector<glm::dvec2>&a = hits[full], &b = hits[skipped];
            double worst = 0;
            size_t compared = 0;
            for (size_t i = 0; i < a.size() && i < b.size(); ++i)
                if (!std::isnan(a[i].x) && !std::isnan(b[i].x)) {
                    worst = std::max(worst, glm::length(a[i] - b[i]) * texelsPerTile);
                    ++compared;
                }
            std::printf("[ measured ] minified %2.0f deg %s against %s: largest difference "
                        "%.5f texels (%zu px)\n",
                        degrees, skipped, full, worst, compared);
            EXPECT_GT(compared, pixels.size() * 99 / 100) << skipped;
            EXPECT_LE(worst, 0.01) << skipped << " at " << degrees << " deg";
        }
    }
}

} // namespace
} // namespace texel::test
