// texel-bench-peer's BM_PeerQuadAblation (issue 24): what makes texel's textured quad under a 16x
// anisotropic sampler dearer than the peer's `texture` sample, whose own anisotropy costs it
// almost nothing. One run renders, in turn, the peer's quad (turned 15 degrees, rockwall 512^2
// with mips, 1280x720, direct display) with one thing changed at a time: the sampler (trilinear
// or anisotropic), the framing (facing the camera), the colour texture's storage (8-bit sRGB as
// texel stores it, the same bytes as 8-bit UNORM, linear RGBA16F: engine/render/
// color_texture_storage.h; texel's own is RGBA16F for anisotropic, sRGB8 otherwise) and the
// fragment shader (shaders/bench/quad_ablation.frag.glsl: the sample with a bias argument as the
// peer writes it, explicit derivatives, an explicit level, the peer's whole shader, a constant;
// the lighting one part at a time, on a copy of lighting.glsl's blinnPhongUnit).
#include "engine/render/color_texture_storage.h"
#include "peer_scenes.h"
#include "shader_ablation.h"
#include "shaders/bench/quad_ablation_baseline.frag.h"
#include "shaders/bench/quad_ablation_bias.frag.h"
#include "shaders/bench/quad_ablation_constant.frag.h"
#include "shaders/bench/quad_ablation_grad.frag.h"
#include "shaders/bench/quad_ablation_peer.frag.h"
#include "shaders/bench/quad_ablation_peer_nobias.frag.h"
#include "shaders/bench/quad_ablation_peer_own_v.frag.h"
#include "shaders/bench/quad_ablation_query_lod.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso_k1.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso_ku.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso_spec.frag.h"
#include "shaders/bench/quad_ablation_light_copy.frag.h"
#include "shaders/bench/quad_ablation_no_ambient.frag.h"
#include "shaders/bench/quad_ablation_no_continue.frag.h"
#include "shaders/bench/quad_ablation_dir_unit.frag.h"
#include "shaders/bench/quad_ablation_shininess_const.frag.h"
#include "shaders/bench/quad_ablation_shininess_squares.frag.h"
#include "shaders/bench/quad_ablation_view_vs.frag.h"
#include "shaders/bench/quad_ablation_no_specular.frag.h"
#include "shaders/bench/quad_ablation_light_all.frag.h"
#include "shaders/bench/quad_ablation_unlit.frag.h"
#include "shaders/bench/quad_ablation.vert.h"
#include "shaders/forward/mesh.frag.h"
#include "shaders/forward/mesh.vert.h"

#include <cstdio>
#include <cstdlib>
#include <regex>

namespace texel {
namespace {

struct QuadRow {
    std::string label;
    const char* filter = "anisotropic";
    std::span<const uint32_t> shader;                        // empty: the built-in mesh.frag
    ColorTextureStorage storage = ColorTextureStorage::Auto; // texel's own choice
    double degrees = 15.0;                                   // the camera's turn about the quad
    std::span<const uint32_t> vertex;                        // empty: the built-in mesh.vert
    // FrameRendererOptions::isotropicWhenRound: production binds trilinear where the quad's
    // footprints are round (passes/material/footprint_anisotropy.h); the other rows keep the
    // sampler they name.
    bool isotropicWhenRound = false;
};

const char* kProduction =
    "production: 15 degrees, anisotropic 16x (linear RGBA16F), trilinear bound where round";
// The peer's texture.frag in texel's frame: the reference of issue 24's same-process goal.
const char* kPeerShader = "anisotropic, the peer's shader";

std::vector<QuadRow> rows() {
    using S = ColorTextureStorage;
    const auto baseline = spirvOf(spv_bench_quad_ablation_baseline_frag);
    const auto bias = spirvOf(spv_bench_quad_ablation_bias_frag);
    const auto grad = spirvOf(spv_bench_quad_ablation_grad_frag);
    const auto queryLod = spirvOf(spv_bench_quad_ablation_query_lod_frag);
    const auto peer = spirvOf(spv_bench_quad_ablation_peer_frag);
    const auto peerNoBias = spirvOf(spv_bench_quad_ablation_peer_nobias_frag);
    const auto peerOwnV = spirvOf(spv_bench_quad_ablation_peer_own_v_frag);
    const auto eyeVertex = spirvOf(spv_bench_quad_ablation_vert);
    const auto constant = spirvOf(spv_bench_quad_ablation_constant_frag);
    const auto shaderAniso = spirvOf(spv_bench_quad_ablation_shader_aniso_frag);
    const auto shaderAnisoSpec = spirvOf(spv_bench_quad_ablation_shader_aniso_spec_frag);
    const auto shaderAnisoK1 = spirvOf(spv_bench_quad_ablation_shader_aniso_k1_frag);
    const auto shaderAnisoKu = spirvOf(spv_bench_quad_ablation_shader_aniso_ku_frag);
    const auto lightCopy = spirvOf(spv_bench_quad_ablation_light_copy_frag);
    const auto noAmbient = spirvOf(spv_bench_quad_ablation_no_ambient_frag);
    const auto noContinue = spirvOf(spv_bench_quad_ablation_no_continue_frag);
    const auto dirUnit = spirvOf(spv_bench_quad_ablation_dir_unit_frag);
    const auto shininessConst = spirvOf(spv_bench_quad_ablation_shininess_const_frag);
    const auto shininessSquares = spirvOf(spv_bench_quad_ablation_shininess_squares_frag);
    const auto viewVs = spirvOf(spv_bench_quad_ablation_view_vs_frag);
    const auto noSpecular = spirvOf(spv_bench_quad_ablation_no_specular_frag);
    const auto lightAll = spirvOf(spv_bench_quad_ablation_light_all_frag);
    const auto unlit = spirvOf(spv_bench_quad_ablation_unlit_frag);
    return {
        {kProduction, "anisotropic", {}, S::Auto, 15.0, {}, true},
        {"production before quad8: the anisotropic sampler always", "anisotropic"},
        {"anisotropic from 8-bit sRGB (texel before)", "anisotropic", {}, S::Srgb8},
        {"trilinear", "trilinear"},
        {"facing the camera, anisotropic", "anisotropic", {}, S::Auto, 0.0},
        {"facing the camera, trilinear", "trilinear", {}, S::Auto, 0.0},
        {"anisotropic, the same bytes as UNORM8 (no sRGB decode; not texel's picture)",
         "anisotropic",
         {},
         S::Unorm8Raw},
        {"trilinear, UNORM8 (not texel's picture)", "trilinear", {}, S::Unorm8Raw},
        {"trilinear, linear RGBA16F", "trilinear", {}, S::LinearF16},
        {"anisotropic, linear RGBA32F (no conversion at all)", "anisotropic", {}, S::LinearF32},
        {"trilinear, linear RGBA32F", "trilinear", {}, S::LinearF32},
        {"ablation source, nothing replaced", "anisotropic", baseline},
        {"anisotropic, texture(s, uv, bias) (the peer's call)", "anisotropic", bias},
        {"trilinear, texture(s, uv, bias)", "trilinear", bias},
        {"anisotropic, textureGrad", "anisotropic", grad},
        {"anisotropic, textureLod at textureQueryLod", "anisotropic", queryLod},
        {kPeerShader, "anisotropic", peer},
        {"anisotropic, the peer's shader, sRGB8", "anisotropic", peer, S::Srgb8},
        {"trilinear, the peer's shader", "trilinear", peer},
        {"anisotropic, the peer's shader without its bias", "anisotropic", peerNoBias},
        {"anisotropic, the peer's shader with V normalized apart from L (as the peer's does)",
         "anisotropic", peerOwnV, S::Auto, 15.0, eyeVertex},
        {"anisotropic, the peer's shader, UNORM8 (its format)", "anisotropic", peer, S::Unorm8Raw},
        {"trilinear, the peer's shader, UNORM8", "trilinear", peer, S::Unorm8Raw},
        {"shader probes along the major axis (k = ceil(ratio - 0.25)), trilinear sampler",
         "trilinear", shaderAniso},
        {"shader probes, k = ceil(ratio) (the spec's count)", "trilinear", shaderAnisoSpec},
        {"shader probes, k = 1 constant (the loop unrolled away)", "trilinear", shaderAnisoK1},
        {"shader probes, k = 1 from a uniform (a loop, the same trip count in every lane)",
         "trilinear", shaderAnisoKu},
        {"facing the camera, shader probes", "trilinear", shaderAniso, S::Auto, 0.0},
        {"70 degrees, anisotropic sampler", "anisotropic", {}, S::Auto, 70.0},
        {"70 degrees, anisotropic sampler from 8-bit sRGB", "anisotropic", {}, S::Srgb8, 70.0},
        {"70 degrees, trilinear", "trilinear", {}, S::Auto, 70.0},
        {"70 degrees, shader probes", "trilinear", shaderAniso, S::Auto, 70.0},
        {"80 degrees, anisotropic sampler", "anisotropic", {}, S::Auto, 80.0},
        {"80 degrees, shader probes", "trilinear", shaderAniso, S::Auto, 80.0},
        {"constant colour (raster, depth, store, readback)", "trilinear", constant},
        // The floor of any lighting around the same tap (issue 24: production against the
        // peer's shader cannot fall below unlit against the peer's shader).
        {"unlit: the anisotropic tap alone (not texel's picture)", "anisotropic", unlit},
        {"unlit: a trilinear tap alone (not texel's picture)", "trilinear", unlit},
        // Lighting, each on the copy of blinnPhongUnit as it was (quad_ablation.frag.glsl);
        // production has the last row's three since.
        {"lighting: blinnPhongUnit before light6 (a copy), nothing replaced", "anisotropic",
         lightCopy},
        {"lighting: no ambient term (not texel's picture)", "anisotropic", noAmbient},
        {"lighting: a select for the unlit light, not `continue`", "anisotropic", noContinue},
        {"lighting: the directional light's direction as the CPU normalized it", "anisotropic",
         dirUnit},
        {"lighting: pow(x, 32.0), a constant exponent", "anisotropic", shininessConst},
        {"lighting: x^32 by five squarings", "anisotropic", shininessSquares},
        {"lighting: the vector to the eye from the vertex stage", "anisotropic", viewVs, S::Auto,
         15.0, eyeVertex},
        {"lighting: no specular term (not texel's picture)", "anisotropic", noSpecular},
        {"lighting: select + CPU-normalized direction + squarings", "anisotropic", lightAll},
    };
}

// TEXEL_QUAD_ROWS=REGEX runs only the rows whose label it finds (and production, the table's
// reference), so a part of the table can be re-measured in one short run.
bool rowSelected(const QuadRow& row) {
    const char* pattern = std::getenv("TEXEL_QUAD_ROWS");
    return !pattern || row.label == kProduction || row.label == kPeerShader ||
           std::regex_search(row.label, std::regex(pattern));
}

void BM_PeerQuadAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<bench::Case> frames;
    for (const QuadRow& row : rows()) {
        if (!rowSelected(row)) continue;
        FrameRendererOptions options;
        options.directDisplay = true;
        options.colorTextureStorage = row.storage;
        options.isotropicWhenRound = row.isotropicWhenRound;
        renderers.push_back(bench::rendererSwapping(
            bench::peerQuadScene(row.degrees, row.filter), "peer_quad_ablation",
            {{spirvOf(spv_forward_mesh_frag), row.shader},
             {spirvOf(spv_forward_mesh_vert), row.vertex}},
            kDisplayFormat, options));
        // Beside the GPU time, the process's CPU time a frame (llvmpipe's threads): on a loaded
        // machine it moves far less than the wall-clock timestamps (texel-bench-solid's quad).
        FrameRenderer& r = *renderers.back();
        const std::string key = row.label;
        frames.push_back({key, [&r, key] {
                              const double cpu0 = bench::processCpuMs();
                              RenderRequest request;
                              request.timings = true;
                              const double gpu = bench::totalMs(r.render(request).timings);
                              bench::samples()[key + " cpu"].push_back(bench::processCpuMs() -
                                                                        cpu0);
                              return gpu;
                          }});
    }
    bench::runCases(state, frames);
}

BENCHMARK(BM_PeerQuadAblation)->Iterations(9)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

namespace bench {

void printQuadAblation() {
    const double production = median(kProduction);
    if (production <= 0) return; // not run (--benchmark_filter)
    const double productionCpu = median(std::string(kProduction) + " cpu");
    const double peer = median(kPeerShader), peerCpu = median(std::string(kPeerShader) + " cpu");
    std::printf("\n| the peer's quad, 1280x720, direct display | GPU ms | / production | / the "
                "peer's shader | process CPU ms a frame | / production's | / the peer's "
                "shader's |\n|---|---|---|---|---|---|---|\n");
    for (const QuadRow& row : rows()) {
        if (!rowSelected(row)) continue;
        const double ms = median(row.label);
        const double cpu = median(row.label + " cpu");
        std::printf("| %s | %.2f | %.2fx | %.2fx | %.2f | %.2fx | %.2fx |\n", row.label.c_str(),
                    ms, ms / production, ms / peer, cpu, cpu / productionCpu, cpu / peerCpu);
    }
}

} // namespace bench
} // namespace texel
