# Every technique's pass, plus the registry and the frame renderer, in one library.
file(GLOB_RECURSE pass_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(texel_passes STATIC ${pass_sources})
target_include_directories(texel_passes PUBLIC "${PROJECT_SOURCE_DIR}")
target_link_libraries(texel_passes PUBLIC texel_render texel_shaders)
