# Shaders (cmake/Shaders.cmake):
# - Every <technique>/<name>.<stage>.glsl is one shader: build/shaders/<technique>/<name>.<stage>.h
#   holding `spv_<technique>_<name>_<stage>`. common/ holds includes; *.inc files are includes too.
# - A shader built in several variants is one source listed here with texel_shader_variants():
#     texel_shader_variants(<technique>/<name>.<stage>.glsl  VARIANT "DEFINES"  VARIANT "DEFINES" ...)
#   Each VARIANT is compiled with its DEFINES (a quoted list "A=1;B=x", passed as -DA=1 -DB=x;
#   "" for none) to build/shaders/<technique>/<name>_VARIANT.<stage>.h holding
#   `spv_<technique>_<name>_VARIANT_<stage>`. A listed source is compiled only as its variants,
#   never as a plain shader; its comment says which macros it expects.
# Variants by defines, not by wrapper files (STYLE.md point 13). List them before
# texel_compile_shaders().

# One mip level from the one above: box (or min/max) general path, and the plain 2x2 average for
# even sizes.
texel_shader_variants(mipgen/downsample.comp.glsl
    rgba8            "FMT=rgba8;SRGB=0;EVEN=0"
    rgba8_even       "FMT=rgba8;SRGB=0;EVEN=1"
    rgba8_srgb       "FMT=rgba8;SRGB=1;EVEN=0"
    rgba8_srgb_even  "FMT=rgba8;SRGB=1;EVEN=1"
    rgba16f          "FMT=rgba16f;SRGB=0;EVEN=0"
    rgba16f_even     "FMT=rgba16f;SRGB=0;EVEN=1"
    rgba32f          "FMT=rgba32f;SRGB=0;EVEN=0"
    rgba32f_even     "FMT=rgba32f;SRGB=0;EVEN=1")

# Three box levels per dispatch.
texel_shader_variants(mipgen/downsample_levels3.comp.glsl
    rgba8            "FMT=rgba8;SRGB=0;UNORM8=1;HALF=0"
    rgba8_srgb       "FMT=rgba8;SRGB=1;UNORM8=1;HALF=0"
    rgba16f          "FMT=rgba16f;SRGB=0;UNORM8=0;HALF=1"
    rgba32f          "FMT=rgba32f;SRGB=0;UNORM8=0;HALF=0")

# The horizontal Lanczos half, per source format.
texel_shader_variants(mipgen/lanczos_rows.comp.glsl
    rgba8            "FMT=rgba8"
    rgba16f          "FMT=rgba16f"
    rgba32f          "FMT=rgba32f")

# Integer SAT strip passes with 16-byte buffer elements: 32-bit accesses, or 64-bit ones
# (u64vec2, devices with shaderInt64).
texel_shader_variants(sat/strip_offsets_wide.comp.glsl  32 ""  64 "ACCESS_64")
texel_shader_variants(sat/strips_wide.comp.glsl         32 ""  64 "ACCESS_64")
texel_shader_variants(sat/strips_lane4.comp.glsl        32 ""  64 "ACCESS_64")

# The derived normal map: from a height image, or from a built-in height function.
texel_shader_variants(normal/derive.comp.glsl  image "IMAGE=1"  function "IMAGE=0")
# Displacement's vertex-generating stages, plain or also appending every vertex to a storage
# buffer (CAPTURE, for the conformance tests' position check).
texel_shader_variants(displacement/displace.tese.glsl  plain ""  capture "CAPTURE=1")
texel_shader_variants(displacement/displace.vert.glsl  plain ""  capture "CAPTURE=1")

# Decal patterns: the built-in functions, or an image pattern (its sampler binding).
texel_shader_variants(decal/polygon.frag.glsl    function "IMAGE=0"  image "IMAGE=1")
texel_shader_variants(decal/projected.frag.glsl  function "IMAGE=0"  image "IMAGE=1")
texel_shader_variants(pattern/pattern.frag.glsl  function "IMAGE=0"  image "IMAGE=1")

# The parallax family's fragment shader, plain or writing gl_FragDepth from the hit
# (parallax_depth: a variant, since writing depth turns early depth tests off).
# The shadow caster draws the relief into the shadow maps (its vertex stage projects for the light).
texel_shader_variants(parallax/parallax.frag.glsl  plain ""  depth "DEPTH_WRITE=1"  caster "SHADOW_CASTER=1")
texel_shader_variants(parallax/parallax.vert.glsl  plain ""  caster "SHADOW_CASTER=1")
# Measurement only: the normal technique's fragment shader with one part replaced at a time
# (texel-bench-peer's normal-mapping ablation; the macros are listed in the source).
texel_shader_variants(bench/normal_ablation.frag.glsl
    baseline       ""
    constant       "CONSTANT"
    base_only      "BASE_ONLY"
    normal_only    "NORMAL_ONLY"
    base_unorm     "BASE_UNORM"
    normal_lod0    "NORMAL_LOD0"
    no_lighting    "NO_LIGHTING"
    peer_lighting  "PEER_LIGHTING"
    no_frame       "NO_FRAME"
    peer           "PEER"
    peer_unorm     "PEER;BASE_UNORM")
# Measurement only: the parallax technique's pom on the peer's floor with one part of the march
# or the shading replaced at a time (texel-bench-peer's POM ablation; macros in the source).
texel_shader_variants(bench/pom_ablation.frag.glsl
    baseline       ""
    no_march       "NO_MARCH"
    lod0           "LOD0"
    round_lod      "ROUND_LOD"
    round_search   "ROUND_SEARCH"
    unroll2        "UNROLL2"
    peer_loop      "PEER_LOOP"
    peer_march     "PEER_MARCH"
    peer_shading   "PEER_SHADING"
    peer           "PEER")
# Measurement only: the forward pass's shader for the peer's textured quad with one part
# replaced at a time (texel-bench-peer's quad ablation; macros in the source).
texel_shader_variants(bench/quad_ablation.frag.glsl
    baseline       ""
    bias           "BIAS"
    grad           "GRAD"
    query_lod      "QUERY_LOD"
    peer           "PEER"
    peer_nobias    "PEER_NOBIAS"
    peer_own_v     "PEER;PEER_OWN_V"
    shader_aniso   "SHADER_ANISO"
    shader_aniso_spec "SHADER_ANISO;SLACK0"
    shader_aniso_k1 "SHADER_ANISO;TEXEL_ANISO_K=1"
    shader_aniso_ku "SHADER_ANISO;TEXEL_ANISO_K=(1+int(draw.shading.w))"
    constant       "CONSTANT"
    light_copy     "LIGHT_COPY"
    no_ambient     "NO_AMBIENT"
    no_continue    "NO_CONTINUE"
    dir_unit       "DIR_UNIT"
    shininess_const "SHININESS_CONST"
    shininess_squares "SHININESS_SQUARES"
    view_vs        "VIEW_VS"
    no_specular    "NO_SPECULAR"
    light_all      "NO_CONTINUE;DIR_UNIT;SHININESS_SQUARES"
    unlit          "UNLIT")
# Measurement only: the background's and embm's fragment shaders with one part replaced at a
# time (texel-bench-envmap's ablations; the macros are listed in the sources).
texel_shader_variants(bench/background_ablation.frag.glsl
    baseline       ""
    lod0           "LOD0"
    fetch          "FETCH"
    constant       "CONSTANT"
    no_output      "NO_OUTPUT"
    no_clamp       "NO_CLAMP"
    one_scale      "ONE_SCALE")
texel_shader_variants(bench/background_ray_ablation.frag.glsl
    baseline       ""
    implicit       "IMPLICIT"
    constant       "CONSTANT"
    no_select      "NO_SELECT"
    no_clamp       "NO_CLAMP")
texel_shader_variants(bench/embm_ablation.frag.glsl
    baseline       ""
    smooth_n       "SMOOTH_N"
    tap_const      "TAP_CONST"
    tap_grad       "TAP_GRAD"
    tap_lod0       "TAP_LOD0"
    tap_lod4       "TAP_LOD4"
    tap_bias2      "TAP_BIAS2"
    smooth_const   "SMOOTH_N;TAP_CONST"
    no_lights      "NO_LIGHTS"
    no_fresnel     "NO_FRESNEL"
    no_trig        "NO_TRIG"
    no_cofactor    "NO_COFACTOR"
    mirror         "MIRROR"
    mirror_smooth  "MIRROR;SMOOTH_N"
    mirror_one_face "MIRROR;ONE_FACE"
    mirror_smooth_one_face "MIRROR;SMOOTH_N;ONE_FACE"
    mirror_dir     "MIRROR;TAP_DIR"
    mirror_smooth_dir "MIRROR;SMOOTH_N;TAP_DIR"
    one_face       "ONE_FACE")
# Level 0 of relief's max-mip quadtree (relief_accel = "quadtree"): from a height image or a
# built-in function.
texel_shader_variants(parallax/height_max.comp.glsl  image "IMAGE=1"  function "IMAGE=0")
texel_shader_variants(displacement/height_range.comp.glsl  image "IMAGE=1"  function "IMAGE=0")

# Fur shells (passes/fur): drawn in the view, or alpha-tested into the shadow maps (CASTER); the
# base surface with vertex indices for the fins' geometry shader (FIN).
texel_shader_variants(fur/fur.vert.glsl  plain ""  caster "CASTER=1"  fin "FIN=1")
texel_shader_variants(fur/fur.frag.glsl  plain ""  caster "CASTER=1")

# texel-view's debug view of a graph image: a 2D image's mip level, an array layer, a SAT buffer.
texel_shader_variants(overlay/debug_image.frag.glsl  image "SOURCE=0"  array "SOURCE=1"  sat "SOURCE=2")

# Measurement only: the forward shader around a baked solid volume with its lighting replaced
# (texel-bench-solid's texture3d-shaped quad; macros in the source).
texel_shader_variants(bench/solid_ablation.frag.glsl
    constant       "CONSTANT"
    unlit          "UNLIT"
    peer_lighting  "PEER_LIGHTING"
    peer_shader    "PEER_SHADER"
    peer_at_y      "PEER_SHADER;PEER_AT_Y"
    peer_at_object "PEER_SHADER;PEER_AT_OBJECT"
    at_z_slice     "AT_Z_SLICE"
    replica        "REPLICA"
    no_front       "REPLICA;NO_FRONT"
    no_ambient     "REPLICA;NO_AMBIENT"
    no_emission    "REPLICA;NO_EMISSION"
    no_tint        "REPLICA;NO_TINT"
    no_light_color "REPLICA;NO_LIGHT_COLOR"
    no_spec_scale  "REPLICA;NO_SPECULAR_SCALE"
    scalar_grey    "REPLICA;SCALAR_GREY"
    grey_draw      "REPLICA;GREY_DRAW"
    grey_light     "REPLICA;GREY_LIGHT"
    grey_all       "REPLICA;GREY_DRAW;GREY_LIGHT"
    none_of_them   "REPLICA;NO_FRONT;NO_AMBIENT;NO_EMISSION;NO_TINT;NO_LIGHT_COLOR;NO_SPECULAR_SCALE;SCALAR_GREY"
    old_fetch      "OLD_FETCH")
# A baked solid texture's volume, by its format (passes/procedural/solid_volume.h): RGBA for wood
# and marble, one grey channel for the grey kinds; 16-bit float or 8-bit UNORM (solid_precision).
texel_shader_variants(procedural/bake_solid.comp.glsl
    rgba16f "VOLUME_FORMAT=rgba16f"  r16f "VOLUME_FORMAT=r16f"
    rgba8 "VOLUME_FORMAT=rgba8"  r8 "VOLUME_FORMAT=r8")
texel_shader_variants(procedural/downsample_volume.comp.glsl
    rgba16f "VOLUME_FORMAT=rgba16f"  r16f "VOLUME_FORMAT=r16f"
    rgba8 "VOLUME_FORMAT=rgba8"  r8 "VOLUME_FORMAT=r8")
texel_shader_variants(procedural/spectral_volume.comp.glsl
    rgba16f "VOLUME_FORMAT=rgba16f"  r16f "VOLUME_FORMAT=r16f"  r8 "VOLUME_FORMAT=r8")
# A solid height baked over uv (passes/procedural/procedural_height.h): a function of the point,
# or texture spectral3d's volume (VOLUME=1: the only variant that declares binding 5).
texel_shader_variants(procedural/bake_height.comp.glsl  function "VOLUME=0"  volume "VOLUME=1")
texel_shader_variants(procedural/bake_height_object.frag.glsl
    function "VOLUME=0"  volume "VOLUME=1")

texel_compile_shaders(texel_shaders "${CMAKE_CURRENT_SOURCE_DIR}")
