# mip-layout's checks and layouts need no device: a library of their own, for the fuzz target.
add_library(texel_mip_layout_plan STATIC texel-render/mip_layout_plan.cpp)
target_link_libraries(texel_mip_layout_plan PUBLIC texel_io)
add_executable(texel-render texel-render/main.cpp texel-render/render_command.cpp
               texel-render/mip_layout_command.cpp texel-render/sequence.cpp)
target_link_libraries(texel-render PRIVATE texel_passes texel_mip_layout_plan CLI11::CLI11)
# build/tools/texel-render, where tools/texel.sh looks for it.
set_target_properties(texel-render PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Benchmarks (not part of the test suite): GPU timestamps, reported as ratios in BENCHMARKS.md.
add_executable(texel-bench-frame bench/frame_bench.cpp)
target_link_libraries(texel-bench-frame PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-frame PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
# glTF load time against the OBJ path on the same geometry (issue 23).
add_executable(texel-bench-gltf bench/gltf_load_bench.cpp bench/gltf_draw_bench.cpp)
target_link_libraries(texel-bench-gltf PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-gltf PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# texel-view: the same frames in a GLFW window.
# Its panel is Dear ImGui (Debian's libimgui-dev: the core library; the GLFW backend is shipped
# as a source file under the package's examples, compiled in here; the drawing is texel's own
# graph pass, tools/texel-view/overlay_pass.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(TEXEL_IMGUI_BACKENDS "/usr/share/doc/libimgui-dev/examples/backends" CACHE PATH
    "folder holding Dear ImGui's imgui_impl_glfw.cpp (Debian libimgui-dev)")
if(NOT EXISTS "${TEXEL_IMGUI_BACKENDS}/imgui_impl_glfw.cpp")
    message(FATAL_ERROR "texel-view needs ${TEXEL_IMGUI_BACKENDS}/imgui_impl_glfw.cpp (Debian "
                        "libimgui-dev; an image that drops /usr/share/doc removes it: reinstall "
                        "the package, or set TEXEL_IMGUI_BACKENDS)")
endif()
add_library(texel_imgui_glfw STATIC "${TEXEL_IMGUI_BACKENDS}/imgui_impl_glfw.cpp")
target_link_libraries(texel_imgui_glfw PUBLIC PkgConfig::IMGUI glfw)
target_include_directories(texel_imgui_glfw PUBLIC "${IMGUI_INCLUDEDIR}/backends")
target_compile_options(texel_imgui_glfw PRIVATE -w) # not texel's code: its warnings are not ours
# The panel and its drawing, which texel-bench-panel uses too: compiled once for both.
add_library(texel_view_panel STATIC texel-view/overlay_pass.cpp texel-view/param_widgets.cpp
            texel-view/viewer_panel.cpp texel-view/technique_switch.cpp
            texel-view/viewer_keys.cpp texel-view/debug_view_pass.cpp)
target_link_libraries(texel_view_panel PUBLIC texel_passes PkgConfig::IMGUI glfw)
add_executable(texel-view texel-view/main.cpp texel-view/viewer.cpp
               texel-view/viewer_window.cpp texel-view/viewer_input.cpp
               texel-view/viewer_session.cpp texel-view/window_presenter.cpp
               texel-view/frame_sync.cpp texel-view/swapchain.cpp texel-view/frame_record.cpp
               texel-view/script_runner.cpp texel-view/panel_frame.cpp
               texel-view/hot_reload.cpp texel-view/viewer_screenshots.cpp
               texel-view/shadow_layers.cpp
               texel-view/orbit_camera.cpp texel-view/live_script.cpp
               texel-view/scene_file_watch.cpp texel-view/shader_reload.cpp)
# Shader hot reload compiles GLSL at run time with the glslang library (Debian glslang-dev);
# its CMake package needs Threads found first.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)
target_link_libraries(texel-view PRIVATE texel_view_panel texel_passes CLI11::CLI11 glfw texel_imgui_glfw
                      glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
# The folder texel-view watches for shader edits by default: this source tree's shaders/.
target_compile_definitions(texel-view PRIVATE
                           TEXEL_SHADER_SOURCE_DIR="${CMAKE_SOURCE_DIR}/shaders")
set_target_properties(texel-view PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Antialiasing benchmarks (issue 4): mip chain and summed-area table vs blit / CPU / bandwidth.
add_executable(texel-bench-mip bench/mip_bench.cpp)
target_link_libraries(texel-bench-mip PRIVATE texel_passes benchmark::benchmark)
add_executable(texel-bench-sat bench/sat_bench.cpp)
target_link_libraries(texel-bench-sat PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-mip texel-bench-sat PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Spectral synthesis (issue 20): a 1024^2 1/f^beta field by the compute FFT vs its bandwidth bound.
add_executable(texel-bench-fourier bench/fourier_bench.cpp)
target_link_libraries(texel-bench-fourier PRIVATE texel_passes texel_reference benchmark::benchmark)
set_target_properties(texel-bench-fourier PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Filter cost (issue 4): each material.filter on filter-plane at 1280x720, as a ratio to trilinear.
add_executable(texel-bench-filter bench/filter_bench.cpp)
target_link_libraries(texel-bench-filter PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-filter PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Surface techniques' frame time as ratios to forward on one scene (issue 9 onwards).
add_executable(texel-bench-techniques bench/technique_bench.cpp)
target_link_libraries(texel-bench-techniques PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-techniques PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Solid textures (issue 20): bake time against its bandwidth bound, CPU generation, the peer's
# texture3d shape (a lit quad with a 3D noise volume).
add_executable(texel-bench-solid bench/solid_bench.cpp)
target_link_libraries(texel-bench-solid PRIVATE texel_passes texel_reference texel_io benchmark::benchmark)
set_target_properties(texel-bench-solid PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
# Environment mapping (issue 19): envmap and embm against forward, the background against the
# trivial pass, making the cube and its prefiltered levels against the bandwidth bound.
add_executable(texel-bench-envmap bench/envmap_bench.cpp bench/envmap_ablation.cpp)
target_link_libraries(texel-bench-envmap PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-envmap PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Displacement (issue 9): adaptive vs uniform tessellation, cost per edge target, the frame.
add_executable(texel-bench-displacement bench/displacement_bench.cpp)
target_link_libraries(texel-bench-displacement PRIVATE texel_passes)
set_target_properties(texel-bench-displacement PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
# Parallax and relief mapping (issue 10): each method's frame time against normal mapping.
add_executable(texel-bench-parallax bench/parallax_bench.cpp)
target_link_libraries(texel-bench-parallax PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-parallax PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
# Live changes (FrameRenderer::apply) against a frame of the same scene (BENCHMARKS.md).
add_executable(texel-bench-live bench/live_bench.cpp)
target_link_libraries(texel-bench-live PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-live PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# texel's frames of the peer's texture and parallax work, beside the peer's figures (issue 24).
add_executable(texel-bench-peer bench/peer_bench.cpp bench/peer_normal_ablation.cpp
    bench/peer_pom_ablation.cpp bench/peer_frame_ablation.cpp
    bench/peer_quad_ablation.cpp)
target_link_libraries(texel-bench-peer PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-peer PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Fur (issue 21): shell counts, instancing, the shadow caster, against the bare sphere.
add_executable(texel-bench-fur bench/fur_bench.cpp)
target_link_libraries(texel-bench-fur PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-fur PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# Reflections that render the scene again (issue 19): planar mirror, dynamic cube map per face,
# a case shaped like the peer's offscreen-mirror sample.
add_executable(texel-bench-reflections bench/reflection_bench.cpp)
target_link_libraries(texel-bench-reflections PRIVATE texel_passes benchmark::benchmark)
set_target_properties(texel-bench-reflections PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")

# The viewer's panel on the GPU without a window (issue 22: the panel's cost in the frame).
add_executable(texel-bench-panel bench/panel_bench.cpp)
target_link_libraries(texel-bench-panel PRIVATE texel_view_panel benchmark::benchmark)
set_target_properties(texel-bench-panel PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/tools")
