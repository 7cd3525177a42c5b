// texel-bench-peer's BM_PeerQuadAblation (issue 24): what makes texel's textured quad under a 16x
// anisotropic sampler dearer than the peer's `texture` sample, whose own anisotropy costs it
// almost nothing. One run renders, in turn, the peer's quad (turned 15 degrees, rockwall 512^2
// with mips, 1280x720, direct display) with one thing changed at a time: the sampler (trilinear
// or anisotropic), the framing (facing the camera), the colour texture's storage (8-bit sRGB as
// texel stores it, the same bytes as 8-bit UNORM, linear RGBA16F: engine/render/
// color_texture_storage.h; texel's own is RGBA16F for anisotropic, sRGB8 otherwise) and the
// fragment shader (shaders/bench/quad_ablation.frag.glsl: the sample with a bias argument as the
// peer writes it, explicit derivatives, an explicit level, the peer's whole shader, a constant).
#include "engine/render/color_texture_storage.h"
#include "peer_scenes.h"
#include "shader_ablation.h"
#include "shaders/bench/quad_ablation_baseline.frag.h"
#include "shaders/bench/quad_ablation_bias.frag.h"
#include "shaders/bench/quad_ablation_constant.frag.h"
#include "shaders/bench/quad_ablation_grad.frag.h"
#include "shaders/bench/quad_ablation_peer.frag.h"
#include "shaders/bench/quad_ablation_peer_nobias.frag.h"
#include "shaders/bench/quad_ablation_query_lod.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso_k1.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso_ku.frag.h"
#include "shaders/bench/quad_ablation_shader_aniso_spec.frag.h"
#include "shaders/forward/mesh.frag.h"

#include <cstdio>

namespace texel {
namespace {

struct QuadRow {
    std::string label;
    const char* filter = "anisotropic";
    std::span<const uint32_t> shader;                        // empty: the built-in mesh.frag
    ColorTextureStorage storage = ColorTextureStorage::Auto; // texel's own choice
    double degrees = 15.0;                                   // the camera's turn about the quad
};

const char* kProduction = "production: 15 degrees, anisotropic 16x (linear RGBA16F)";

std::vector<QuadRow> rows() {
    using S = ColorTextureStorage;
    const auto baseline = spirvOf(spv_bench_quad_ablation_baseline_frag);
    const auto bias = spirvOf(spv_bench_quad_ablation_bias_frag);
    const auto grad = spirvOf(spv_bench_quad_ablation_grad_frag);
    const auto queryLod = spirvOf(spv_bench_quad_ablation_query_lod_frag);
    const auto peer = spirvOf(spv_bench_quad_ablation_peer_frag);
    const auto peerNoBias = spirvOf(spv_bench_quad_ablation_peer_nobias_frag);
    const auto constant = spirvOf(spv_bench_quad_ablation_constant_frag);
    const auto shaderAniso = spirvOf(spv_bench_quad_ablation_shader_aniso_frag);
    const auto shaderAnisoSpec = spirvOf(spv_bench_quad_ablation_shader_aniso_spec_frag);
    const auto shaderAnisoK1 = spirvOf(spv_bench_quad_ablation_shader_aniso_k1_frag);
    const auto shaderAnisoKu = spirvOf(spv_bench_quad_ablation_shader_aniso_ku_frag);
    return {
        {kProduction},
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
        {"anisotropic, the peer's shader", "anisotropic", peer},
        {"anisotropic, the peer's shader, sRGB8", "anisotropic", peer, S::Srgb8},
        {"trilinear, the peer's shader", "trilinear", peer},
        {"anisotropic, the peer's shader without its bias", "anisotropic", peerNoBias},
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
    };
}

void BM_PeerQuadAblation(benchmark::State& state) {
    std::vector<std::unique_ptr<FrameRenderer>> renderers;
    std::vector<bench::Case> frames;
    for (const QuadRow& row : rows()) {
        renderers.push_back(bench::rendererReplacing(
            bench::peerQuadScene(row.degrees, row.filter), "peer_quad_ablation",
            spirvOf(spv_forward_mesh_frag), row.shader, kDisplayFormat, true, {}, row.storage));
        frames.push_back(bench::gpuFrameCase(row.label, *renderers.back()));
    }
    bench::runCases(state, frames);
}

BENCHMARK(BM_PeerQuadAblation)->Iterations(9)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace

namespace bench {

void printQuadAblation() {
    const double production = median(kProduction);
    if (production <= 0) return; // not run (--benchmark_filter)
    std::printf("\n| the peer's quad, 1280x720, direct display | GPU ms | / production |"
                "\n|---|---|---|\n");
    for (const QuadRow& row : rows()) {
        const double ms = median(row.label);
        std::printf("| %s | %.2f | %.2fx |\n", row.label.c_str(), ms, ms / production);
    }
}

} // namespace bench
} // namespace texel
