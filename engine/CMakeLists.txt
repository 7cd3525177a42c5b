# One static library per engine module; each is the .cpp files below its folder.
texel_module(texel_core_cpu core)
# The shared assets' default place (engine/core/assets_folder.h): next to this source tree.
cmake_path(SET default_assets_folder NORMALIZE "${PROJECT_SOURCE_DIR}/../shared/assets")
set_source_files_properties(core/assets_folder.cpp PROPERTIES
    COMPILE_DEFINITIONS "TEXEL_DEFAULT_ASSETS_FOLDER=\"${default_assets_folder}\"")
texel_module(texel_vk vk texel_core_cpu Vulkan::Vulkan)
texel_module(texel_memory memory texel_vk)
texel_module(texel_resources resources texel_memory)
texel_module(texel_graph graph texel_resources)
texel_module(texel_io io texel_core_cpu PkgConfig::OpenImageIO)
texel_module(texel_mesh mesh texel_core_cpu texel_io glm::glm tinyobjloader::tinyobjloader
             TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json)
texel_module(texel_reference reference texel_core_cpu glm::glm)
texel_module(texel_scene scene texel_mesh texel_io tomlplusplus::tomlplusplus glm::glm)
texel_module(texel_render render texel_graph texel_scene texel_mesh texel_io)
add_library(texel_engine INTERFACE)
target_link_libraries(texel_engine INTERFACE texel_graph texel_io texel_mesh texel_reference texel_scene texel_render)

# The built-in scenes: every scenes/*.toml compiled into texel_scene (builtin_scenes.cpp), so a
# new scene is one new file.
file(GLOB builtin_scene_files CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/scenes/*.toml")
list(SORT builtin_scene_files)
set(builtin_scenes_inc "${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_scenes.inc")
add_custom_command(
    OUTPUT "${builtin_scenes_inc}"
    COMMAND "${CMAKE_COMMAND}" "-DOUT=${builtin_scenes_inc}" "-DSCENES=${builtin_scene_files}"
            -P "${PROJECT_SOURCE_DIR}/cmake/EmbedScenes.cmake"
    DEPENDS ${builtin_scene_files} "${PROJECT_SOURCE_DIR}/cmake/EmbedScenes.cmake"
    COMMENT "Embedding built-in scenes"
    VERBATIM)
target_sources(texel_scene PRIVATE "${builtin_scenes_inc}")
target_include_directories(texel_scene PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/generated")
